//! Time-step limits (reference-physics.md §8; Morris et al. 1997, Brackbill et al. 1992).

/// Viscous limit `dt = dx² ρ/(8η)` (= dx²/(8ν)); infinite when η = 0.
pub fn viscous(dx: f64, rho: f64, eta: f64) -> f64 {
    if eta > 0.0 {
        dx * dx * rho / (8.0 * eta)
    } else {
        f64::INFINITY
    }
}

/// Capillary limit of the reference scripts: `dt = ¼ sqrt(ρ dx³/(6α))` (the reference uses 6
/// where Brackbill's bound has 2π); infinite when α = 0.
pub fn capillary(dx: f64, rho: f64, alpha: f64) -> f64 {
    if alpha > 0.0 {
        0.25 * (rho * dx * dx * dx / (6.0 * alpha)).sqrt()
    } else {
        f64::INFINITY
    }
}

/// Acoustic (CFL) limit `dt = ¼ dx/c`.
pub fn acoustic(dx: f64, c: f64) -> f64 {
    if c > 0.0 {
        0.25 * dx / c
    } else {
        f64::INFINITY
    }
}

/// Thermal limit of bubble_growth: `dt = 0.1 · 1.44 ρ cv dx²/k`.
pub fn thermal(dx: f64, rho: f64, cv: f64, k: f64) -> f64 {
    if k > 0.0 {
        0.1 * 1.44 * rho * cv * dx * dx / k
    } else {
        f64::INFINITY
    }
}

/// The smallest of the given limits.
pub fn min_of(limits: &[f64]) -> f64 {
    limits.iter().copied().fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reference's contact-angle case at nx = 121 is capillary-limited at dt = 7.668e−5.
    #[test]
    fn contact_angle_case_dt() {
        let dx = 1.0 / 121.0;
        let dt = min_of(&[
            viscous(dx, 1.0, 0.05),
            capillary(dx, 1.0, 1.0),
            acoustic(dx, 10.0),
        ]);
        assert!((dt - 7.668e-5).abs() < 1e-8, "{dt}");
    }
}
