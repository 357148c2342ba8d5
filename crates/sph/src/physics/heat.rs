//! Heat conduction.
//!
//! * `sph/heatconduction` (Cleary & Monaghan 1999 form with a diffusivity D, per-particle e):
//!   `de_i/dt = Σ_j [2 m_i m_j/(m_i + m_j)] [(ρ_i + ρ_j)/(ρ_i ρ_j)] D (e_i − e_j) F_ij`,
//!   which for equal masses is ∂E/∂t = D∇²E.
//! * `sph/heatconduction/multiphase` (specific e, T = e/cv):
//!   `de_i/dt = Σ_j m_j 2k_ij (T_i − T_j) F_ij/(ρ_i ρ_j)`, continuum limit ρ de/dt = k∇²T.
//!   With k_ij the harmonic mean this is Cleary & Monaghan's 4k_ak_b/(k_a+k_b).
//! * `sph/heatconduction/phasechange`: the same, where a clamped type receiving heat is
//!   computed as if it were at the saturation temperature (reference-physics.md §3.12).

use super::Clamp;

/// The `meso` conduction term for pair (i, j).
#[inline(always)]
pub fn diffusion_meso(
    m_i: f64,
    m_j: f64,
    rho_i: f64,
    rho_j: f64,
    d: f64,
    e_i: f64,
    e_j: f64,
    f: f64,
) -> f64 {
    2.0 * m_i * m_j / (m_i + m_j) * ((rho_i + rho_j) / (rho_i * rho_j)) * d * (e_i - e_j) * f
}

/// The multiphase conduction term `m_j 2k (T_i − T_j) F/(ρ_i ρ_j)` for pair (i, j), with the
/// optional clamp of the phase-change style.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn conduction_multiphase(
    m_j: f64,
    rho_i: f64,
    rho_j: f64,
    k: f64,
    mut t_i: f64,
    mut t_j: f64,
    kind_i: u32,
    kind_j: u32,
    clamp: Option<Clamp>,
    f: f64,
) -> f64 {
    if let Some(c) = clamp {
        if kind_i == c.kind && t_i < t_j {
            t_i = c.tc;
        }
        if kind_j == c.kind && t_j < t_i {
            t_j = c.tc;
        }
    }
    m_j * 2.0 * k * (t_i - t_j) * f / (rho_i * rho_j)
}
