//! Capillarity: oscillation frequencies of drops, Laplace pressure, Young's law.
//!
//! * 2-D drop (a liquid cylinder, mode `n` of the boundary `r = R + ε cos nθ`), interior
//!   density `ρ_i`, exterior `ρ_e`, tension `σ` (Rayleigh 1879 for `ρ_e = 0`; two-fluid form
//!   as used by Hu & Adams 2006 §3.1 and anchors.md §5):
//!   `ω² = (n³ − n) σ / ((ρ_i + ρ_e) R³)`.
//! * 3-D drop (Lamb, *Hydrodynamics* 1932, §275):
//!   `ω² = n(n−1)(n+1)(n+2) σ / (R³ [(n+1)ρ_i + n ρ_e])`; `ρ_e = 0` gives Rayleigh's
//!   `n(n−1)(n+2)σ/(ρR³)`, `ρ_i = 0` Lamb's bubble `(n−1)(n+1)(n+2)σ/(ρ_e R³)`.
//! * Laplace pressure jump across a circle/sphere of radius `R`: `σ/R` (2-D), `2σ/R` (3-D).
//! * Young's law with the three interfacial tensions (the reference's pairwise `α`):
//!   `cos θ = (α_gw − α_dw)/α_gd`, θ measured through the droplet (liquid) phase.

use crate::{positive, AnalysisError, Result};

fn check_mode(n: u32) -> Result<()> {
    if n >= 2 {
        Ok(())
    } else {
        Err(AnalysisError::BadParameter {
            name: "n",
            value: n as f64,
            reason: "oscillation modes start at n = 2 (n = 0, 1 are volume change and translation)",
        })
    }
}

/// Angular frequency `ω` of mode `n >= 2` of a 2-D drop of radius `r`:
/// `ω² = (n³ − n) σ / ((ρ_i + ρ_e) R³)` (module doc; Rayleigh 1879).
///
/// # Errors
/// `n < 2`, non-positive `sigma`, `r` or `rho_i + rho_e`, or negative densities.
pub fn drop_frequency_2d(n: u32, sigma: f64, rho_i: f64, rho_e: f64, r: f64) -> Result<f64> {
    check_mode(n)?;
    positive("sigma", sigma)?;
    positive("r", r)?;
    nonneg("rho_i", rho_i)?;
    nonneg("rho_e", rho_e)?;
    positive("rho_i + rho_e", rho_i + rho_e)?;
    let n = n as f64;
    Ok(((n * n * n - n) * sigma / ((rho_i + rho_e) * r.powi(3))).sqrt())
}

/// Angular frequency `ω` of mode `n >= 2` of a 3-D drop of radius `r` (Lamb 1932 §275):
/// `ω² = n(n−1)(n+1)(n+2) σ / (R³ [(n+1)ρ_i + n ρ_e])`.
///
/// # Errors
/// As [`drop_frequency_2d`].
pub fn drop_frequency_3d(n: u32, sigma: f64, rho_i: f64, rho_e: f64, r: f64) -> Result<f64> {
    check_mode(n)?;
    positive("sigma", sigma)?;
    positive("r", r)?;
    nonneg("rho_i", rho_i)?;
    nonneg("rho_e", rho_e)?;
    positive("rho_i + rho_e", rho_i + rho_e)?;
    let n = n as f64;
    let inertia = (n + 1.0) * rho_i + n * rho_e;
    Ok((n * (n - 1.0) * (n + 1.0) * (n + 2.0) * sigma / (r.powi(3) * inertia)).sqrt())
}

fn nonneg(name: &'static str, v: f64) -> Result<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(AnalysisError::BadParameter {
            name,
            value: v,
            reason: "must be finite and >= 0",
        })
    }
}

/// Period `2π/ω` of an angular frequency.
pub fn period(omega: f64) -> f64 {
    std::f64::consts::TAU / omega
}

/// Laplace pressure jump `p_in − p_out = σ/R` across a circle of radius `R` (2-D).
pub fn laplace_pressure_2d(sigma: f64, r: f64) -> f64 {
    sigma / r
}

/// Laplace pressure jump `p_in − p_out = 2σ/R` across a sphere of radius `R` (3-D).
pub fn laplace_pressure_3d(sigma: f64, r: f64) -> f64 {
    2.0 * sigma / r
}

/// Young's equilibrium contact angle in degrees, measured through the droplet phase:
/// `θ = acos((α_gw − α_dw)/α_gd)` (Young 1805), with `α_gw` gas–wall, `α_dw` droplet–wall and
/// `α_gd` gas–droplet tensions (reference-physics.md `contact_angle`: 1, 1.5, 1 give 120°;
/// 1, 0.5, 1 give 60°).
///
/// # Errors
/// [`AnalysisError::YoungOutOfRange`] when |cos θ| > 1 (complete wetting or drying: no
/// equilibrium angle), [`AnalysisError::BadParameter`] for `alpha_gd <= 0`.
pub fn young_angle_deg(alpha_gw: f64, alpha_dw: f64, alpha_gd: f64) -> Result<f64> {
    positive("alpha_gd", alpha_gd)?;
    let cos_theta = (alpha_gw - alpha_dw) / alpha_gd;
    if !(-1.0..=1.0).contains(&cos_theta) {
        return Err(AnalysisError::YoungOutOfRange { cos_theta });
    }
    Ok(cos_theta.acos().to_degrees())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn special_cases_of_the_frequency_laws() {
        let (s, r) = (0.7, 0.2);
        // 2-D n = 2: omega^2 = 6 sigma/((rho_i + rho_e) R^3) (anchors.md)
        let w = drop_frequency_2d(2, s, 1.0, 1e-3, r).unwrap();
        assert!((w * w - 6.0 * s / (1.001 * r.powi(3))).abs() < 1e-12 * w * w);
        // 3-D n = 2 in vacuum: 8 sigma/(rho R^3); n = 3: 3*2*5 = 30 (Rayleigh)
        let w = drop_frequency_3d(2, s, 2.0, 0.0, r).unwrap();
        assert!((w * w - 8.0 * s / (2.0 * r.powi(3))).abs() < 1e-12 * w * w);
        let w = drop_frequency_3d(3, s, 2.0, 0.0, r).unwrap();
        assert!((w * w - 30.0 * s / (2.0 * r.powi(3))).abs() < 1e-12 * w * w);
        // bubble (rho_i = 0), n = 2: (n-1)(n+1)(n+2) = 12
        let w = drop_frequency_3d(2, s, 0.0, 3.0, r).unwrap();
        assert!((w * w - 12.0 * s / (3.0 * r.powi(3))).abs() < 1e-12 * w * w);
        // droplet_grid case 1: rho 1/1, sigma 1, R 0.1875, n = 2
        let w = drop_frequency_2d(2, 1.0, 1.0, 1.0, 0.1875).unwrap();
        assert!((period(w) - 2.0 * PI / (3.0f64 / 0.1875f64.powi(3)).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn laplace_and_young() {
        // PySPH equilibrium_rod: sigma = 1, R = 0.25 -> 4.0
        assert_eq!(laplace_pressure_2d(1.0, 0.25), 4.0);
        assert_eq!(laplace_pressure_3d(1.0, 0.25), 8.0);
        assert!((young_angle_deg(1.0, 1.5, 1.0).unwrap() - 120.0).abs() < 1e-12);
        assert!((young_angle_deg(1.0, 0.5, 1.0).unwrap() - 60.0).abs() < 1e-12);
        assert!((young_angle_deg(1.0, 1.0, 1.0).unwrap() - 90.0).abs() < 1e-12);
        // bubble_on_wall: 150, 225, 150 -> 120 deg on the vapour ("droplet") side
        assert!((young_angle_deg(150.0, 225.0, 150.0).unwrap() - 120.0).abs() < 1e-12);
        let e = young_angle_deg(3.0, 0.5, 1.0).unwrap_err();
        assert_eq!(e, AnalysisError::YoungOutOfRange { cos_theta: 2.5 });
        assert!(e.to_string().contains("outside [-1, 1]"));
        assert!(young_angle_deg(1.0, 1.0, 0.0).is_err());
    }

    #[test]
    fn bad_modes_and_parameters_are_errors() {
        assert!(drop_frequency_2d(1, 1.0, 1.0, 1.0, 1.0).is_err());
        assert!(drop_frequency_3d(0, 1.0, 1.0, 1.0, 1.0).is_err());
        assert!(drop_frequency_2d(2, -1.0, 1.0, 1.0, 1.0).is_err());
        assert!(drop_frequency_2d(2, 1.0, 0.0, 0.0, 1.0).is_err());
        assert!(drop_frequency_3d(2, 1.0, -1.0, 2.0, 1.0).is_err());
    }
}
