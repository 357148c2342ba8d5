//! Equations of state, evaluated once per particle before the force pass.

/// Tait EOS of `sph/taitwater` and `sph/taitwater/morris`: `P = B[(ρ/ρ₀)⁷ − 1]`, `B = c₀²ρ₀/7`
/// (Monaghan 1994; reference-physics.md §3.1).
#[inline]
pub fn tait7(rho: f64, rho0: f64, c0: f64) -> f64 {
    let b = c0 * c0 * rho0 / 7.0;
    b * ((rho / rho0).powi(7) - 1.0)
}

/// Tait EOS of `sph/taitwater/multiphase`: `p = B[(ρ/ρ₀)^γ − p_b]`, `B = c₀²ρ₀/γ`
/// (reference-physics.md §3.3; p_b is dimensionless and subtracted inside the bracket).
#[inline]
pub fn tait_multiphase(rho: f64, rho0: f64, c0: f64, gamma: f64, pb: f64) -> f64 {
    let b = c0 * c0 * rho0 / gamma;
    let ratio = rho / rho0;
    let pow = if gamma == 1.0 {
        ratio
    } else if gamma.fract() == 0.0 && gamma.abs() < 64.0 {
        ratio.powi(gamma as i32)
    } else {
        ratio.powf(gamma)
    };
    b * (pow - pb)
}

/// Ideal gas with γ = 1.4 and per-particle energy `e` (extensive, u = e/m):
/// `P/ρ² = (γ−1) e/(m ρ)`. Returns `(P/ρ², c)` with the true adiabatic sound speed
/// `c = sqrt(γ(γ−1)u)`. The reference uses `sqrt((γ−1)u)` (a defect; docs/physics.md).
#[inline]
pub fn ideal_gas(rho: f64, e: f64, m: f64) -> (f64, f64) {
    const GAMMA: f64 = 1.4;
    let u = e / m;
    let p_over_rho2 = (GAMMA - 1.0) * u / rho;
    let c = (GAMMA * (GAMMA - 1.0) * u.max(0.0)).sqrt();
    (p_over_rho2, c)
}

/// Lennard-Jones fluid EOS of Ree (1980), reduced units, `T = e/cv`. Returns `(P, c)`.
pub fn lennard_jones(rho: f64, t: f64) -> (f64, f64) {
    let beta = 1.0 / t;
    let beta_sqrt = beta.sqrt();
    let x = rho * beta.sqrt().sqrt();
    let x2 = x * x;
    let x3 = x2 * x;
    let x4 = x2 * x2;
    let a1 = 3.629 + 7.264 * x
        - beta * (3.492 - 18.698 * x + 35.505 * x2 - 31.816 * x3 + 11.195 * x4)
        - beta_sqrt * (5.369 + 13.16 * x + 18.525 * x2 - 17.076 * x3 + 9.32 * x4)
        + 10.4925 * x2
        + 11.46 * x3
        + 2.176 * x4 * x4 * x;
    let a2 = 7.264 + 20.985 * x + beta * (18.698 - 71.01 * x + 95.448 * x2 - 44.78 * x3)
        - beta_sqrt * (13.16 + 37.05 * x - 51.228 * x2 + 37.28 * x3)
        + 34.38 * x2
        + 19.584 * x4 * x4;
    let p = rho * t * (1.0 + a1 * x);
    let c2 = t * (1.0 + 2.0 * a1 * x + a2 * x2);
    (p, if c2 > 0.0 { c2.sqrt() } else { 0.0 })
}

/// The "long-range correction" of the reference's `sph/lj`, added once per particle to P/ρ²
/// (the reference adds it once per neighbour, a defect; docs/physics.md).
#[inline]
pub fn lj_lrc(h: f64) -> f64 {
    -11.1701 * (h.powi(-9) - 1.5 * h.powi(-3))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tait_forms_agree_at_gamma_seven_and_pb_one() {
        for rho in [0.9, 1.0, 1.1] {
            let a = tait7(rho, 1.0, 10.0);
            let b = tait_multiphase(rho, 1.0, 10.0, 7.0, 1.0);
            assert!((a - b).abs() < 1e-12);
        }
        // p_b = 0 gives p ≥ 0; linear for γ = 1: p = c²(ρ − p_b ρ₀)
        assert!((tait_multiphase(1.2, 1.0, 10.0, 1.0, 0.0) - 120.0).abs() < 1e-12);
    }

    #[test]
    fn ideal_gas_pressure() {
        // ρ = 1, m = 1, e = 2.5 → u = 2.5, P = 0.4·2.5 = 1 (the shock tube's left state)
        let (p_over_rho2, c) = ideal_gas(1.0, 2.5, 1.0);
        assert!((p_over_rho2 - 1.0).abs() < 1e-14);
        assert!((c - (1.4f64).sqrt()).abs() < 1e-14);
    }
}
