//! Start-up plane Poiseuille flow: series solution (Morris, Fox & Zhu 1997, J. Comput. Phys.
//! 136, 214, eq. (21); reference-physics.md `poiseuille`, `poiseuille.awk`).
//!
//! Fluid at rest at `t = 0` between no-slip walls at `y = 0` and `y = L`, driven by a body
//! force (per unit mass) `F` along x, kinematic viscosity `ν`:
//!
//! `v(y,t) = F/(2ν) · y(L − y) − Σ_{n≥0} 4FL²/(νπ³(2n+1)³) · sin((2n+1)πy/L) · exp(−(2n+1)²π²νt/L²)`
//!
//! with the steady peak `v_max = F L²/(8ν)` at `y = L/2`. (Morris writes walls at `y = 0, L`
//! and the same series with the opposite sign convention for `y(y − L)`.)

use crate::{positive, Result};
use std::f64::consts::PI;

/// A plane channel of width `L` driven by body force `F`, kinematic viscosity `ν`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Poiseuille {
    /// Channel width `L` (walls at `y = 0` and `y = L`).
    pub width: f64,
    /// Body force per unit mass `F` (acceleration) along the channel.
    pub force: f64,
    /// Kinematic viscosity `ν = η/ρ`.
    pub nu: f64,
}

impl Poiseuille {
    /// Checks `width > 0`, `nu > 0` and finite `force`.
    pub fn new(width: f64, force: f64, nu: f64) -> Result<Self> {
        Ok(Poiseuille {
            width: positive("width", width)?,
            force: crate::finite("force", force)?,
            nu: positive("nu", nu)?,
        })
    }

    /// Steady profile `v(y) = F/(2ν) · y(L − y)` (0 outside `[0, L]` is *not* enforced).
    pub fn steady(&self, y: f64) -> f64 {
        self.force / (2.0 * self.nu) * y * (self.width - y)
    }

    /// Steady peak velocity `F L²/(8ν)` (at `y = L/2`).
    pub fn peak(&self) -> f64 {
        self.force * self.width * self.width / (8.0 * self.nu)
    }

    /// Velocity `v(y, t)` of the start-up flow (module doc). The series is summed until the
    /// remaining terms are below `1e−15` of the peak (at `t = 0` that needs ~10⁵ terms; the
    /// sum is then capped at 200 000 terms, leaving an error below ~1e−11 of the peak).
    /// For `t <= 0` it returns 0.
    pub fn velocity(&self, y: f64, t: f64) -> f64 {
        if t <= 0.0 {
            return 0.0;
        }
        let l = self.width;
        let decay = PI * PI * self.nu * t / (l * l);
        let amp = 4.0 * self.force * l * l / (self.nu * PI.powi(3));
        let tol = 1e-15 * self.peak().abs();
        let mut sum = 0.0;
        for n in 0..200_000u32 {
            let k = (2 * n + 1) as f64;
            let bound = amp / (k * k * k) * (-k * k * decay).exp();
            if bound < tol {
                break;
            }
            sum += bound * (k * PI * y / l).sin();
        }
        self.steady(y) - sum
    }

    /// The reference's *reverse* Poiseuille flow on a periodic strip `[0, 2L)`: force `+F` for
    /// `y < L`, `−F` above, which makes each half a channel with `v = 0` at `y = 0` and `L`
    /// (by antisymmetry). Returns `velocity(y mod 2L)` in the lower half and
    /// `−velocity(y mod 2L − L)` in the upper half. This is the velocity relative to the mean
    /// (the reference subtracts the mean `vx` before averaging, which is 0 here by symmetry).
    pub fn reverse_velocity(&self, y: f64, t: f64) -> f64 {
        let l = self.width;
        let ym = y.rem_euclid(2.0 * l);
        if ym < l {
            self.velocity(ym, t)
        } else {
            -self.velocity(ym - l, t)
        }
    }

    /// [`Poiseuille::velocity`] at every `y`.
    pub fn profile(&self, y: &[f64], t: f64) -> Vec<f64> {
        y.iter().map(|&yi| self.velocity(yi, t)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference() -> Poiseuille {
        // reference-physics.md poiseuille: L = 1e-3, nu = 1e-6, F = 1e-4
        Poiseuille::new(1e-3, 1e-4, 1e-6).unwrap()
    }

    #[test]
    fn reference_peak() {
        let p = reference();
        assert!((p.peak() - 1.25e-5).abs() < 1e-18);
        assert!((p.steady(0.5e-3) - 1.25e-5).abs() < 1e-18);
        // anchors.md: F = 2e-4 gives 2.5e-5
        let q = Poiseuille::new(1e-3, 2e-4, 1e-6).unwrap();
        assert!((q.peak() - 2.5e-5).abs() < 1e-18);
    }

    #[test]
    fn steady_limit() {
        // slowest mode decays as exp(-pi^2 nu t / L^2): at t = 5 (the reference's comparison
        // time) e^{-49.3}, so the series equals the parabola to machine precision
        let p = reference();
        for i in 0..=20 {
            let y = p.width * i as f64 / 20.0;
            assert!((p.velocity(y, 5.0) - p.steady(y)).abs() < 1e-15 * p.peak());
        }
        // at t = L^2/nu = 1 the first mode is e^{-pi^2} = 5.17e-5 of its amplitude
        let y = 0.5e-3;
        let first = 4.0 * p.force * 1e-6 / (p.nu * PI.powi(3)) * (-PI * PI).exp();
        assert!((p.steady(y) - p.velocity(y, 1.0) - first).abs() < 1e-6 * first);
    }

    #[test]
    fn start_is_at_rest_and_accelerates_uniformly() {
        // the Fourier sine series of y(L-y) is sum 8L^2/(pi^3 k^3) sin(k pi y/L) (k odd):
        // at t -> 0 the velocity vanishes; for short times away from the walls v = F t
        // (viscous effects have not arrived: diffusion length sqrt(nu t) << distance to wall)
        let p = reference();
        for i in 1..10 {
            let y = p.width * i as f64 / 10.0;
            assert!(p.velocity(y, 1e-12).abs() < 1e-9 * p.peak(), "y = {y}");
        }
        let t = 1e-3; // sqrt(nu t) = 3.2e-5 = 0.03 L
        let v = p.velocity(0.5e-3, t);
        assert!((v - p.force * t).abs() < 1e-9 * p.force * t, "{v}");
        assert_eq!(p.velocity(0.3e-3, 0.0), 0.0);
        assert!(p.velocity(0.0, 0.1).abs() < 1e-20);
        assert!(p.velocity(p.width, 0.1).abs() < 1e-18);
    }

    #[test]
    fn satisfies_the_momentum_equation() {
        // dv/dt = F + nu d2v/dy2 by central differences
        let p = reference();
        let t = 0.05;
        for i in 1..10 {
            let y = p.width * i as f64 / 10.0;
            let (hy, ht) = (1e-6, 1e-4);
            let dt = (p.velocity(y, t + ht) - p.velocity(y, t - ht)) / (2.0 * ht);
            let dyy = (p.velocity(y + hy, t) - 2.0 * p.velocity(y, t) + p.velocity(y - hy, t))
                / (hy * hy);
            let rhs = p.force + p.nu * dyy;
            assert!((dt - rhs).abs() < 1e-5 * p.force, "y = {y}: {dt} vs {rhs}");
        }
    }

    #[test]
    fn reverse_flow_is_antisymmetric_and_periodic() {
        let p = reference();
        let t = 0.2;
        let l = p.width;
        for i in 1..20 {
            let y = l * i as f64 / 20.0;
            let v = p.velocity(y, t);
            let tol = 1e-12 * p.peak();
            assert_eq!(p.reverse_velocity(y, t), v);
            assert!((p.reverse_velocity(y + l, t) + v).abs() < tol);
            assert!((p.reverse_velocity(y - 2.0 * l, t) - v).abs() < tol);
        }
        assert!(Poiseuille::new(0.0, 1.0, 1.0).is_err());
        assert!(Poiseuille::new(1.0, 1.0, -1.0).is_err());
        assert_eq!(p.profile(&[0.5e-3], 5.0), vec![p.velocity(0.5e-3, 5.0)]);
    }
}
