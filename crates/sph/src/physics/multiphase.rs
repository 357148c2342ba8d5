//! `sph/taitwater/multiphase` (reference-physics.md §3.3): Hu & Adams (2006) momentum equation
//! with the density-weighted inter-particle pressure of Adami, Hu & Adams (2012):
//!
//! `p̃_ij = (ρ_j p_i + ρ_i p_j)/(ρ_i + ρ_j)`,
//! `f_i = Σ_j (V_i² + V_j²) [−p̃_ij F_ij r_ij + η_ij F_ij ṽ_ij]`, `F = (∂W/∂r)/r`, `V = m/ρ`.
//!
//! No dρ/dt and no de/dt: density comes from `sph/rhosum/multiphase`.

use glam::DVec3;

/// Force on i from j.
#[inline(always)]
pub fn pair_force(
    vol2_sum: f64,
    rho_i: f64,
    rho_j: f64,
    p_i: f64,
    p_j: f64,
    eta: f64,
    f: f64,
    r_ij: DVec3,
    v_ij: DVec3,
) -> DVec3 {
    let p_tilde = (rho_j * p_i + rho_i * p_j) / (rho_i + rho_j);
    (vol2_sum * f) * (eta * v_ij - p_tilde * r_ij)
}
