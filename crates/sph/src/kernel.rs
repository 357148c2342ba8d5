//! Smoothing kernels with compact support `h` (the cutoff of `pair_coeff`, not the classical
//! smoothing length), in 2-D and 3-D.
//!
//! Every kernel is written as `W(r, h) = C_d / h^d · w(q)`, `q = r/h`, with `∫ W dV = 1`.
//! The reference fixes which kernel each pair style uses (reference-physics.md §1):
//! Lucy for the original `meso` styles, the quadric for `sph/rhosum`, the quintic spline for
//! every multiphase style. Wendland C2 is offered as a smoother alternative.

use std::f64::consts::PI;

/// A kernel family. The dimension is a run-time property of the simulation (2 or 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kernel {
    /// Lucy (1977): `w = (1+3q)(1−q)³`.
    Lucy,
    /// "Quadric" of the reference's `sph/rhosum`: `w = (1−q²)⁴`.
    Quadric,
    /// Morris (1997) quintic spline with smoothing length `h/3`:
    /// `w = (3−s)⁵₊ − 6(2−s)⁵₊ + 15(1−s)⁵₊`, `s = 3q`.
    Quintic,
    /// Wendland (1995) C2: `w = (1−q)⁴(1+4q)`.
    WendlandC2,
}

/// A kernel bound to a dimension, with its normalisation constant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KernelFn {
    /// Which kernel.
    pub kind: Kernel,
    /// 2 or 3.
    pub dim: usize,
    /// `C_d`, the normalisation constant of `W = C_d/h^d · w(q)`.
    pub norm: f64,
}

impl Kernel {
    /// The normalisation constant `C_d` for dimension `dim` (2 or 3).
    pub fn norm(self, dim: usize) -> f64 {
        match (self, dim) {
            (Kernel::Lucy, 2) => 5.0 / PI,
            (Kernel::Lucy, _) => 105.0 / (16.0 * PI),
            (Kernel::Quadric, 2) => 5.0 / PI,
            (Kernel::Quadric, _) => 3465.0 / (512.0 * PI),
            (Kernel::Quintic, 2) => 63.0 / (478.0 * PI),
            (Kernel::Quintic, _) => 9.0 / (40.0 * PI),
            (Kernel::WendlandC2, 2) => 7.0 / PI,
            (Kernel::WendlandC2, _) => 21.0 / (2.0 * PI),
        }
    }

    /// This kernel in dimension `dim`.
    pub fn in_dim(self, dim: usize) -> KernelFn {
        KernelFn {
            kind: self,
            dim,
            norm: self.norm(dim),
        }
    }
}

impl KernelFn {
    #[inline(always)]
    fn h_pow_dim(&self, h: f64) -> f64 {
        if self.dim == 2 {
            h * h
        } else {
            h * h * h
        }
    }

    /// `C_d/h^d`, the factor of `W = C_d/h^d · w(q)`.
    #[inline(always)]
    pub fn w_norm(&self, h: f64) -> f64 {
        self.norm / self.h_pow_dim(h)
    }

    /// The quintic's factor of `F = 9 C_d/h^(d+2) · g(s)/s` (s = 3r/h, `g = dw/ds`).
    #[inline(always)]
    pub fn f_norm(&self, h: f64) -> f64 {
        9.0 * self.norm / (self.h_pow_dim(h) * h * h)
    }

    /// `W(r, h)`; zero for `r ≥ h`.
    #[inline(always)]
    pub fn w(&self, r: f64, h: f64) -> f64 {
        if self.kind == Kernel::Quintic {
            // s = 3r/h as the fused passes form it, so that both give the same bits
            return self.w_norm(h) * quintic(3.0 * r * (1.0 / h)).0;
        }
        let q = r / h;
        if q >= 1.0 {
            return 0.0;
        }
        let c = self.norm / self.h_pow_dim(h);
        c * match self.kind {
            Kernel::Lucy => {
                let a = 1.0 - q;
                (1.0 + 3.0 * q) * a * a * a
            }
            Kernel::Quadric => {
                let a = 1.0 - q * q;
                let a2 = a * a;
                a2 * a2
            }
            Kernel::Quintic => unreachable!("evaluated above"),
            Kernel::WendlandC2 => {
                let a = 1.0 - q;
                let a2 = a * a;
                a2 * a2 * (1.0 + 4.0 * q)
            }
        }
    }

    /// `W(0, h)`, the self-contribution of density sums.
    #[inline]
    pub fn w0(&self, h: f64) -> f64 {
        self.w(0.0, h)
    }

    /// `∂W/∂r (r, h)` (≤ 0); zero for `r ≥ h`.
    #[inline(always)]
    pub fn dw(&self, r: f64, h: f64) -> f64 {
        let q = r / h;
        if q >= 1.0 {
            return 0.0;
        }
        let c = self.norm / (self.h_pow_dim(h) * h);
        c * match self.kind {
            // d/dq (1+3q)(1−q)³ = −12 q (1−q)²
            Kernel::Lucy => {
                let a = 1.0 - q;
                -12.0 * q * a * a
            }
            // d/dq (1−q²)⁴ = −8 q (1−q²)³
            Kernel::Quadric => {
                let a = 1.0 - q * q;
                -8.0 * q * a * a * a
            }
            // d/dq = 3 d/ds = 3 s·(g/s)
            Kernel::Quintic => {
                let s = 3.0 * q;
                3.0 * s * quintic(s).1
            }
            // d/dq (1−q)⁴(1+4q) = −20 q (1−q)³
            Kernel::WendlandC2 => {
                let a = 1.0 - q;
                -20.0 * q * a * a * a
            }
        }
    }

    /// `F = (∂W/∂r)/r`, so that `∇_i W_ij = F · (x_i − x_j)`. Finite at `r → 0` for every kernel here.
    #[inline(always)]
    pub fn f(&self, r: f64, h: f64) -> f64 {
        if self.kind == Kernel::Quintic {
            // the fused passes' form, so that both give the same bits
            return self.f_norm(h) * quintic(3.0 * r * (1.0 / h)).1;
        }
        let q = r / h;
        if q >= 1.0 {
            return 0.0;
        }
        let c = self.norm / (self.h_pow_dim(h) * h * h);
        c * match self.kind {
            Kernel::Lucy => {
                let a = 1.0 - q;
                -12.0 * a * a
            }
            Kernel::Quadric => {
                let a = 1.0 - q * q;
                -8.0 * a * a * a
            }
            Kernel::Quintic => unreachable!("evaluated above"),
            Kernel::WendlandC2 => {
                let a = 1.0 - q;
                -20.0 * a * a * a
            }
        }
    }
}

/// The quintic spline in `s = 3q ∈ [0, 3)`, without branches: returns `(w(s), g(s)/s)`,
/// `g = dw/ds`, with `w = a⁵ − 6b⁵ + 15c⁵`, `g = −5a⁴ + 30b⁴ − 75c⁴`, a = (3−s)₊,
/// b = (2−s)₊, c = (1−s)₊ (Morris 1997). Zero for s ≥ 3. Every quintic evaluation of the
/// engine, general and fused, goes through this function.
#[inline(always)]
pub fn quintic(s: f64) -> (f64, f64) {
    let a = (3.0 - s).max(0.0);
    let b = (2.0 - s).max(0.0);
    let c = (1.0 - s).max(0.0);
    let (a2, b2, c2) = (a * a, b * b, c * c);
    let (a4, b4, c4) = (a2 * a2, b2 * b2, c2 * c2);
    let w = a4 * a - 6.0 * (b4 * b) + 15.0 * (c4 * c);
    // g/s: the s < 1 branch is written as its exact polynomial −50s³ + 120s² − 120 so that
    // coincident particles (s → 0) get the finite limit −120.
    let inner = (-50.0 * s + 120.0) * s * s - 120.0;
    let g = -5.0 * a4 + 30.0 * b4 - 75.0 * c4;
    let outer = g / s.max(1.0);
    (w, if s < 1.0 { inner } else { outer })
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL: [Kernel; 4] = [
        Kernel::Lucy,
        Kernel::Quadric,
        Kernel::Quintic,
        Kernel::WendlandC2,
    ];

    /// ∫W dV = 1 by the radial integral ∫₀ʰ W(r) S_d r^{d−1} dr (S_2 = 2π, S_3 = 4π),
    /// Simpson's rule with 20 000 intervals: error ~1e-12 for these piecewise polynomials
    /// (the quintic's kinks at s = 1, 2 fall on interval boundaries).
    #[test]
    fn kernels_are_normalised() {
        for dim in [2usize, 3] {
            for k in ALL {
                let kf = k.in_dim(dim);
                let h = 0.37;
                let n = 20_000;
                let dr = h / n as f64;
                let shell = if dim == 2 { 2.0 * PI } else { 4.0 * PI };
                let g = |r: f64| kf.w(r, h) * shell * r.powi(dim as i32 - 1);
                let mut s = g(0.0) + g(h);
                for i in 1..n {
                    s += g(i as f64 * dr) * if i % 2 == 1 { 4.0 } else { 2.0 };
                }
                let integral = s * dr / 3.0;
                assert!(
                    (integral - 1.0).abs() < 1e-9,
                    "{k:?} d={dim}: ∫W = {integral}"
                );
            }
        }
    }

    /// dW/dr against a centred finite difference, δ = 1e-6 h: truncation error O(δ²) ≈ 1e-12
    /// relative, round-off ~ ε/δ ≈ 1e-10 relative, so 1e-6 of the kernel's scale is honest.
    #[test]
    fn derivative_matches_finite_difference() {
        for dim in [2usize, 3] {
            for k in ALL {
                let kf = k.in_dim(dim);
                let h: f64 = 1.3;
                let scale = kf.norm / h.powi(dim as i32 + 1);
                for i in 1..200 {
                    let r = h * i as f64 / 200.0 + 1e-4;
                    if r >= h - 1e-5 {
                        continue;
                    }
                    let d = 1e-6 * h;
                    let fd = (kf.w(r + d, h) - kf.w(r - d, h)) / (2.0 * d);
                    let an = kf.dw(r, h);
                    assert!(
                        (fd - an).abs() < 1e-6 * scale,
                        "{k:?} d={dim} r={r}: fd {fd} analytic {an}"
                    );
                    assert!((kf.f(r, h) * r - an).abs() < 1e-12 * scale);
                }
            }
        }
    }

    /// The reference's quoted constants (reference-physics.md §1).
    #[test]
    fn constants_match_reference() {
        assert!((Kernel::Quintic.norm(2) - 0.04195297663).abs() < 1e-10);
        assert!((Kernel::Quintic.norm(3) - 0.07161972439).abs() < 1e-10);
        assert!((Kernel::Lucy.norm(3) - 2.0889086).abs() < 1e-6);
        assert!((Kernel::Quadric.norm(3) - 2.1541870).abs() < 1e-6);
        // W(0) = 66 C_d / h^d for the quintic
        let k = Kernel::Quintic.in_dim(2);
        assert!((k.w0(1.0) - 66.0 * k.norm).abs() < 1e-12);
        // Lucy F = −12 C (h−r)²/h^(d+4)
        let l = Kernel::Lucy.in_dim(2);
        let (r, h) = (0.3, 0.7);
        assert!((l.f(r, h) + 12.0 * l.norm * (h - r).powi(2) / h.powi(6)).abs() < 1e-12);
        // quintic F continuous at r → 0
        let q = Kernel::Quintic.in_dim(3);
        assert!((q.f(1e-9, 1.0) - q.f(0.0, 1.0)).abs() < 1e-4 * q.f(0.0, 1.0).abs());
    }

    /// ∫∇W dV = 0: sum of ∇W over a symmetric lattice around a particle is zero, and the
    /// sum of m/ρ (x_i−x_j)⊗∇W approximates −I (first-moment consistency) to within a few %.
    #[test]
    fn gradient_integrates_to_zero() {
        for dim in [2usize, 3] {
            for k in ALL {
                let kf = k.in_dim(dim);
                let dx: f64 = 0.1;
                let h = 3.0 * dx;
                let n = 4i32;
                let mut g = [0.0f64; 3];
                let mut m_xx: f64 = 0.0;
                let vol = dx.powi(dim as i32);
                let zr = if dim == 3 { -n..=n } else { 0..=0 };
                for i in -n..=n {
                    for j in -n..=n {
                        for l in zr.clone() {
                            // shifted by a quarter spacing so the point is not a lattice site
                            let d = [
                                i as f64 * dx + 0.25 * dx,
                                j as f64 * dx + 0.1 * dx,
                                l as f64 * dx,
                            ];
                            let r = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                            let f = kf.f(r, h);
                            for c in 0..3 {
                                g[c] += vol * f * d[c];
                            }
                            m_xx += vol * f * d[0] * d[0];
                        }
                    }
                }
                for c in g {
                    assert!(c.abs() < 0.05 / h, "{k:?} d={dim}: Σ∇W = {g:?}");
                }
                assert!((m_xx + 1.0).abs() < 0.05, "{k:?} d={dim}: moment {m_xx}");
            }
        }
    }
}
