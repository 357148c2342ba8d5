//! The kernel of pass A over blocks of candidates, written so that it runs in SIMD lanes.

use crate::kernel::quintic;

/// Candidates per kernel block of pass A.
pub(super) const BLOCK: usize = 64;

/// Lanes of the widest kernel block (AVX2: four f64), to which blocks are padded.
const LANES: usize = 4;

/// One block of candidates of pass A: inputs r², 1/h, W and F normalisations, h²; the
/// kernel overwrites the normalisations with `norm·w(s)` and `norm·g(s)/s`.
pub(super) struct Block {
    pub(super) j: [u32; BLOCK],
    pub(super) r2: [f64; BLOCK],
    pub(super) ih: [f64; BLOCK],
    pub(super) w: [f64; BLOCK],
    pub(super) f: [f64; BLOCK],
    pub(super) h2: [f64; BLOCK],
}

impl Block {
    /// Pads the first `m` candidates to whole SIMD vectors and returns the padded count: a
    /// row has 18 forward candidates on average, and the scalar remainder (sqrt, division)
    /// would cost as much as the vectors. The padding lanes (s = 0, norms 0) give w = f = 0
    /// and are never read.
    pub(super) fn pad(&mut self, m: usize) -> usize {
        let mp = m.next_multiple_of(LANES).min(BLOCK);
        for q in m..mp {
            self.r2[q] = 0.0;
            self.ih[q] = 0.0;
            self.w[q] = 0.0;
            self.f[q] = 0.0;
        }
        mp
    }
}

impl Default for Block {
    fn default() -> Self {
        Block {
            j: [0; BLOCK],
            r2: [0.0; BLOCK],
            ih: [0.0; BLOCK],
            w: [0.0; BLOCK],
            f: [0.0; BLOCK],
            h2: [0.0; BLOCK],
        }
    }
}

/// `w ← w·w(s)`, `f ← f·g(s)/s` with `s = 3√r²/h` for the first `m` candidates, with the
/// numbers of each candidate or, for `uniform = Some([1/h, w norm, F norm, h²])`, the same for
/// all; the loop has no branch and no gather, so that the compiler vectorises it (sqrt and
/// division are correctly rounded in every lane width, and no operation is fused, so every
/// version gives the same bits).
#[inline(always)]
fn kernel_block(b: &mut Block, m: usize, uniform: Option<[f64; 4]>) {
    let m = m.min(BLOCK);
    match uniform {
        Some([ih, wnorm, fnorm, _]) => {
            for q in 0..m {
                let (w, gs) = quintic(3.0 * b.r2[q].sqrt() * ih);
                b.w[q] = wnorm * w;
                b.f[q] = fnorm * gs;
            }
        }
        None => {
            for q in 0..m {
                let (w, gs) = quintic(3.0 * b.r2[q].sqrt() * b.ih[q]);
                b.w[q] *= w;
                b.f[q] *= gs;
            }
        }
    }
}

/// The kernel block compiled for AVX2 (4 lanes instead of SSE2's 2).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn kernel_block_avx2(b: &mut Block, m: usize, uniform: Option<[f64; 4]>) {
    kernel_block(b, m, uniform)
}

/// The kernel block's signature.
pub(super) type KernelBlock = fn(&mut Block, usize, Option<[f64; 4]>);

/// The widest kernel block this CPU runs (AVX-512 was measured slower than AVX2 here:
/// 1.94–2.01 s against 1.69–1.77 s for the same 200 steps).
pub(super) fn kernel_block_dispatch() -> KernelBlock {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        return |b, m, u| unsafe { kernel_block_avx2(b, m, u) };
    }
    kernel_block
}

/// Gathers one block of a uniform row (`uniform = [1/h, w norm, F norm, h²]` for every
/// pair): `j` and r² of each candidate `src[q]` from the packed positions `xk` (x, y, z, type
/// bits) against `xi`, then the kernel over the block. r² is `(dx² + dy²) + dz²` in every
/// version, so every version gives the same bits.
#[inline(always)]
fn uniform_block(xk: &[[f64; 4]], xi: [f64; 4], src: &[u32], b: &mut Block, uniform: [f64; 4]) {
    let m = src.len().min(BLOCK);
    let [xi, yi, zi, _] = xi;
    let (bj, br) = (&mut b.j[..m], &mut b.r2[..m]);
    for q in 0..m {
        let j = src[q];
        let [xj, yj, zj, _] = xk[j as usize];
        let (dx, dy, dz) = (xi - xj, yi - yj, zi - zj);
        bj[q] = j;
        br[q] = dx * dx + dy * dy + dz * dz;
    }
    let mp = b.pad(m);
    kernel_block(b, mp, Some(uniform));
}

/// [`uniform_block`] with AVX2: four candidates' differences, squares and sums in 4-lane
/// vectors, the last few each in one vector (the type lane zeroed first: its bits are a
/// subnormal number), summed in the scalar order; the kernel inlined in 4 lanes.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn uniform_block_avx2(
    xk: &[[f64; 4]],
    xi: [f64; 4],
    src: &[u32],
    b: &mut Block,
    uniform: [f64; 4],
) {
    use std::arch::x86_64::*;
    let m = src.len().min(BLOCK);
    let (bj, br) = (&mut b.j[..m], &mut b.r2[..m]);
    let zero = _mm256_setzero_pd();
    // SAFETY: each load reads the four numbers of one `[f64; 4]`
    let xi4 = _mm256_blend_pd::<0b1000>(unsafe { _mm256_loadu_pd(xi.as_ptr()) }, zero);
    // Four candidates at a time: their records transposed into x, y and z vectors, so
    // that the differences, squares and sums of four candidates take one instruction each.
    let (xiv, yiv, ziv) = (
        _mm256_set1_pd(xi[0]),
        _mm256_set1_pd(xi[1]),
        _mm256_set1_pd(xi[2]),
    );
    let whole = m - m % 4;
    let quads = src[..whole]
        .chunks_exact(4)
        .zip(bj[..whole].chunks_exact_mut(4))
        .zip(br[..whole].chunks_exact_mut(4));
    for ((js, oj), or) in quads {
        let (p0, p1, p2, p3) = (
            &xk[js[0] as usize],
            &xk[js[1] as usize],
            &xk[js[2] as usize],
            &xk[js[3] as usize],
        );
        // SAFETY: each load reads the four numbers of one `[f64; 4]`, the store four f64
        let d2 = unsafe {
            let (r0, r1) = (_mm256_loadu_pd(p0.as_ptr()), _mm256_loadu_pd(p1.as_ptr()));
            let (r2, r3) = (_mm256_loadu_pd(p2.as_ptr()), _mm256_loadu_pd(p3.as_ptr()));
            // (x0 x1 z0 z1), (y0 y1 t0 t1), and the same for candidates 2 and 3
            let (a01, b01) = (_mm256_unpacklo_pd(r0, r1), _mm256_unpackhi_pd(r0, r1));
            let (a23, b23) = (_mm256_unpacklo_pd(r2, r3), _mm256_unpackhi_pd(r2, r3));
            let dx = _mm256_sub_pd(xiv, _mm256_permute2f128_pd::<0x20>(a01, a23));
            let dy = _mm256_sub_pd(yiv, _mm256_permute2f128_pd::<0x20>(b01, b23));
            let dz = _mm256_sub_pd(ziv, _mm256_permute2f128_pd::<0x31>(a01, a23));
            _mm256_add_pd(
                _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)),
                _mm256_mul_pd(dz, dz),
            )
        };
        oj.copy_from_slice(js);
        // SAFETY: `or` holds four f64
        unsafe { _mm256_storeu_pd(or.as_mut_ptr(), d2) };
    }
    for q in whole..m {
        let j = src[q];
        let xj = &xk[j as usize];
        let xj4 = _mm256_blend_pd::<0b1000>(unsafe { _mm256_loadu_pd(xj.as_ptr()) }, zero);
        let d = _mm256_sub_pd(xi4, xj4);
        let sq = _mm256_mul_pd(d, d);
        let xy = _mm256_castpd256_pd128(sq);
        let z = _mm256_extractf128_pd::<1>(sq);
        let r2 = _mm_add_sd(_mm_add_sd(xy, _mm_unpackhi_pd(xy, xy)), z);
        bj[q] = j;
        br[q] = _mm_cvtsd_f64(r2);
    }
    let mp = b.pad(m);
    kernel_block(b, mp, Some(uniform));
}

/// [`uniform_block`]'s signature.
pub(super) type UniformBlock = fn(&[[f64; 4]], [f64; 4], &[u32], &mut Block, [f64; 4]);

/// The widest [`uniform_block`] this CPU runs.
pub(super) fn uniform_block_dispatch() -> UniformBlock {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        return |xk, xi, src, b, u| unsafe { uniform_block_avx2(xk, xi, src, b, u) };
    }
    uniform_block
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The AVX2 kernel block gives the same bits as the portable one, with per-candidate
    /// numbers and with the uniform ones, for distances inside and beyond the support and
    /// coincident particles.
    #[test]
    fn simd_kernel_block_matches_portable_bit_for_bit() {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            let h = 0.03_f64;
            let fill = |b: &mut Block| {
                for q in 0..BLOCK {
                    let r = h * (q as f64 / 40.0) * (1.0 + 1e-3 * (q as f64 * 1.7).sin());
                    b.r2[q] = r * r;
                    b.ih[q] = if q % 7 == 3 { 1e300 } else { 1.0 / h };
                    b.w[q] = 1.0 + q as f64;
                    b.f[q] = 2.0 - q as f64;
                }
            };
            for uniform in [None, Some([1.0 / h, 3.0, -5.0, h * h])] {
                for m in [1, 5, 37, BLOCK] {
                    let (mut a, mut b) = (Block::default(), Block::default());
                    fill(&mut a);
                    fill(&mut b);
                    kernel_block(&mut a, m, uniform);
                    // SAFETY: AVX2 checked above.
                    unsafe { kernel_block_avx2(&mut b, m, uniform) };
                    for q in 0..BLOCK {
                        assert_eq!(a.w[q].to_bits(), b.w[q].to_bits(), "w[{q}], m = {m}");
                        assert_eq!(a.f[q].to_bits(), b.f[q].to_bits(), "f[{q}], m = {m}");
                    }
                }
            }
        }
    }

    /// The AVX2 gather of uniform rows gives the bits of the portable one: the same j, r², w
    /// and F for candidates at every distance up to beyond the support, coincident ones
    /// included, with the type bits in the fourth number.
    #[test]
    fn simd_uniform_block_matches_portable_bit_for_bit() {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            let h = 0.03_f64;
            let xk: Vec<[f64; 4]> = (0..100)
                .map(|k| {
                    let t = k as f64;
                    let kind = f64::from_bits(1 + k % 3);
                    [
                        0.4 + h * (0.37 * t).sin(),
                        0.1 + h * (0.91 * t).cos(),
                        1e-3 * t,
                        kind,
                    ]
                })
                .collect();
            let xi = [0.4, 0.1, 0.02, f64::from_bits(2)];
            let u = [1.0 / h, 3.0, -5.0, h * h];
            for m in [1, 7, 33, BLOCK] {
                let src: Vec<u32> = (0..m as u32).map(|q| (q * 37) % 100).collect();
                let (mut a, mut b) = (Block::default(), Block::default());
                uniform_block(&xk, xi, &src, &mut a, u);
                // SAFETY: AVX2 checked above.
                unsafe { uniform_block_avx2(&xk, xi, &src, &mut b, u) };
                for q in 0..m {
                    assert_eq!(a.j[q], b.j[q]);
                    assert_eq!(a.r2[q].to_bits(), b.r2[q].to_bits(), "r2[{q}], m = {m}");
                    assert_eq!(a.w[q].to_bits(), b.w[q].to_bits(), "w[{q}], m = {m}");
                    assert_eq!(a.f[q].to_bits(), b.f[q].to_bits(), "f[{q}], m = {m}");
                }
            }
        }
    }
}
