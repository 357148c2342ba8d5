//! The original `meso` momentum/continuity/energy equations (Monaghan 1992; lecture slides
//! "SPH approximation of momentum and energy equations"), shared by `sph/taitwater`,
//! `sph/taitwater/morris`, `sph/idealgas` and `sph/lj`:
//!
//! `f_i = −Σ_j m_i m_j (P_i/ρ_i² + P_j/ρ_j² + Π_ij) ∇_i W_ij`,
//! `dρ_i/dt = Σ_j m_j ṽ_ij · ∇_i W_ij`,
//! `de_i/dt = ½ Σ_j m_i m_j (P_i/ρ_i² + P_j/ρ_j² + Π_ij) ṽ_ij · ∇_i W_ij`,
//!
//! with the von Neumann–Richtmyer/Monaghan artificial viscosity (lecture: ε = 0.01, β = 0)
//! `Π_ij = −α (c_i + c_j) μ_ij/(ρ_i + ρ_j)`, `μ_ij = h ṽ_ij·r_ij/(r² + 0.01h²)` when
//! `ṽ_ij·r_ij < 0`, else 0. Morris (1997) replaces Π by the laminar viscous force
//! `m_i m_j 2μ/(ρ_iρ_j) F ṽ_ij` and adds its heating `−½ m_i m_j 2μ/(ρ_iρ_j) F |ṽ_ij|²` to de.

/// Monaghan's artificial viscosity Π_ij.
#[inline(always)]
pub fn artificial_viscosity(
    alpha: f64,
    h: f64,
    c_i: f64,
    c_j: f64,
    rho_i: f64,
    rho_j: f64,
    vr: f64,
    r2: f64,
) -> f64 {
    if vr >= 0.0 {
        return 0.0;
    }
    let mu = h * vr / (r2 + 0.01 * h * h);
    -alpha * (c_i + c_j) * mu / (rho_i + rho_j)
}
