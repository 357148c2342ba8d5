//! The fill of the neighbour list: the points of a run of cells within range, appended
//! without a branch, in a portable and an AVX2 version that keep the same points.

use glam::DVec3;

/// One run of consecutive cells of the grid: the points' indices and coordinates.
pub(super) struct Run<'a> {
    pub(super) items: &'a [u32],
    pub(super) x: &'a [f64],
    pub(super) y: &'a [f64],
    pub(super) z: &'a [f64],
}

/// Candidates per group of the vector fill.
pub(super) const FILL_LANES: usize = 4;

/// Appends to `buf` from slot `w` the points of `run` within `r² < r2` of `xi`, other than
/// point `i` itself, in the run's order, and returns the new end. Without a branch: each
/// index is written and the end advances by the test's bit, so `buf` needs one slot past
/// the last point kept. The test is `dx² + dy² + dz² < r²` in this order in every version,
/// so every version keeps the same points.
#[inline(always)]
fn fill_run(run: &Run, xi: DVec3, r2: f64, i: u32, buf: &mut [u32], mut w: usize) -> usize {
    let m = run.items.len();
    let (x, y, z) = (&run.x[..m], &run.y[..m], &run.z[..m]);
    for (q, &j) in run.items.iter().enumerate() {
        let (dx, dy, dz) = (x[q] - xi.x, y[q] - xi.y, z[q] - xi.z);
        buf[w] = j;
        w += usize::from((dx * dx + dy * dy + dz * dz < r2) & (j != i));
    }
    w
}

/// For each 4-bit mask, the lanes whose bit is set, in order, then zeros: the shuffle that
/// packs the kept indices of a group to its front.
#[cfg(target_arch = "x86_64")]
const PACK: [[u32; 4]; 16] = {
    let mut t = [[0u32; 4]; 16];
    let mut mask = 0;
    while mask < 16 {
        let (mut lane, mut k) = (0, 0);
        while lane < 4 {
            if mask & (1 << lane) != 0 {
                t[mask][k] = lane as u32;
                k += 1;
            }
            lane += 1;
        }
        mask += 1;
    }
    t
};

/// [`fill_run`] with AVX2: four distance tests per vector, the kept indices of a group
/// packed by a shuffle and stored at once (`buf` needs [`FILL_LANES`] slots past the end).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn fill_run_avx2(run: &Run, xi: DVec3, r2: f64, i: u32, buf: &mut [u32], mut w: usize) -> usize {
    use std::arch::x86_64::*;
    let m = run.items.len();
    let (x, y, z) = (&run.x[..m], &run.y[..m], &run.z[..m]);
    let groups = m / FILL_LANES;
    assert!(buf.len() >= w + m + FILL_LANES);
    let (xv, yv, zv) = (
        _mm256_set1_pd(xi.x),
        _mm256_set1_pd(xi.y),
        _mm256_set1_pd(xi.z),
    );
    let (r2v, iv) = (_mm256_set1_pd(r2), _mm_set1_epi32(i as i32));
    for g in 0..groups {
        let q = g * FILL_LANES;
        // SAFETY: q + FILL_LANES ≤ m for each of the four slices, and w + FILL_LANES ≤
        // buf.len() (asserted: w grows by at most one per point)
        unsafe {
            let dx = _mm256_sub_pd(_mm256_loadu_pd(x.as_ptr().add(q)), xv);
            let dy = _mm256_sub_pd(_mm256_loadu_pd(y.as_ptr().add(q)), yv);
            let dz = _mm256_sub_pd(_mm256_loadu_pd(z.as_ptr().add(q)), zv);
            let d2 = _mm256_add_pd(
                _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)),
                _mm256_mul_pd(dz, dz),
            );
            let near = _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_LT_OQ>(d2, r2v)) as usize;
            let j = _mm_loadu_si128(run.items.as_ptr().add(q) as *const __m128i);
            let me = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(j, iv))) as usize;
            let keep = near & !me;
            let perm = _mm_loadu_si128(PACK[keep].as_ptr() as *const __m128i);
            let packed = _mm_permutevar_ps(_mm_castsi128_ps(j), perm);
            _mm_storeu_ps(buf.as_mut_ptr().add(w) as *mut f32, packed);
            w += keep.count_ones() as usize;
        }
    }
    let q = groups * FILL_LANES;
    let rest = Run {
        items: &run.items[q..],
        x: &x[q..],
        y: &y[q..],
        z: &z[q..],
    };
    fill_run(&rest, xi, r2, i, buf, w)
}

/// [`fill_run`]'s signature.
type FillRun = fn(&Run, DVec3, f64, u32, &mut [u32], usize) -> usize;

/// The widest [`fill_run`] this CPU runs.
pub(super) fn fill_run_dispatch() -> FillRun {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        return |r, x, r2, i, b, w| unsafe { fill_run_avx2(r, x, r2, i, b, w) };
    }
    fill_run
}

/// The number of points of a run (coordinates `x`, `y`, `z`) within `r² < r2` of `xi`, the
/// test of [`fill_run`] (a loop that the compiler vectorises).
#[inline(always)]
fn count_run(x: &[f64], y: &[f64], z: &[f64], xi: DVec3, r2: f64) -> u32 {
    let m = x.len();
    let (y, z) = (&y[..m], &z[..m]);
    let mut k = 0u32;
    for q in 0..m {
        let (dx, dy, dz) = (x[q] - xi.x, y[q] - xi.y, z[q] - xi.z);
        k += u32::from(dx * dx + dy * dy + dz * dz < r2);
    }
    k
}

/// [`count_run`] compiled for AVX2 (four lanes instead of SSE2's two).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn count_run_avx2(x: &[f64], y: &[f64], z: &[f64], xi: DVec3, r2: f64) -> u32 {
    count_run(x, y, z, xi, r2)
}

/// [`count_run`]'s signature.
type CountRun = fn(&[f64], &[f64], &[f64], DVec3, f64) -> u32;

/// The widest [`count_run`] this CPU runs.
pub(super) fn count_run_dispatch() -> CountRun {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        return |x, y, z, xi, r2| unsafe { count_run_avx2(x, y, z, xi, r2) };
    }
    count_run
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The AVX2 fill keeps the points the portable one keeps, in the same order: runs of
    /// every length (whole groups and a remainder), points on the range's edge, and the
    /// particle itself left out.
    #[test]
    fn simd_fill_matches_portable() {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            let r2 = 0.09_f64;
            let xi = DVec3::new(0.5, 0.4, 0.3);
            for m in [0usize, 1, 3, 4, 5, 8, 13, 64] {
                let items: Vec<u32> = (0..m as u32).map(|k| (k * 7 + 3) % 70).collect();
                let t = |k: usize, a: f64| 0.5 * (a * k as f64).sin();
                let mut x: Vec<f64> = (0..m).map(|k| xi.x + t(k, 1.3)).collect();
                let y: Vec<f64> = (0..m).map(|k| xi.y + t(k, 0.7)).collect();
                let z: Vec<f64> = (0..m).map(|k| xi.z + t(k, 2.1)).collect();
                if m > 2 {
                    // on the edge: r² = 0.09 exactly is not within range
                    x[2] = xi.x + 0.3;
                }
                let (y, z) = if m > 2 {
                    let (mut y, mut z) = (y, z);
                    (y[2], z[2]) = (xi.y, xi.z);
                    (y, z)
                } else {
                    (y, z)
                };
                let run = Run {
                    items: &items,
                    x: &x,
                    y: &y,
                    z: &z,
                };
                let me = items.get(1).copied().unwrap_or(0);
                let (mut a, mut b) = (vec![0u32; m + 8], vec![0u32; m + 8]);
                let wa = fill_run(&run, xi, r2, me, &mut a, 2);
                // SAFETY: AVX2 checked above.
                let wb = unsafe { fill_run_avx2(&run, xi, r2, me, &mut b, 2) };
                assert_eq!(wa, wb, "m = {m}");
                assert_eq!(a[..wa], b[..wb], "m = {m}");
                // the count agrees with the fill (which leaves out `me`, within range here
                // only if its own point is)
                let c = count_run(&x, &y, &z, xi, r2);
                // SAFETY: AVX2 checked above.
                assert_eq!(c, unsafe { count_run_avx2(&x, &y, &z, xi, r2) }, "m = {m}");
                let all = fill_run(&run, xi, r2, u32::MAX, &mut a, 0);
                assert_eq!(c as usize, all, "m = {m}");
            }
        }
    }
}
