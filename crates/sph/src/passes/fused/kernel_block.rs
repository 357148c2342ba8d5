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
}
