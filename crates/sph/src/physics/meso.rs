//! The original `meso` momentum, continuity and energy equations (Monaghan 1992; lecture
//! slides "SPH approximation of momentum and energy equations"), shared by `sph/taitwater`,
//! `sph/taitwater/morris`, `sph/idealgas` and `sph/lj` (Lucy kernel):
//!
//! `f_i = −Σ_j m_i m_j (P_i/ρ_i² + P_j/ρ_j² + Π_ij) ∇_i W_ij`,
//! `dρ_i/dt = Σ_j m_j ṽ_ij · ∇_i W_ij`,
//! `de_i/dt = ½ Σ_j m_i m_j (P_i/ρ_i² + P_j/ρ_j² + Π_ij) ṽ_ij · ∇_i W_ij`,
//!
//! with the von Neumann–Richtmyer/Monaghan artificial viscosity (lecture: ε = 0.01, β = 0)
//! `Π_ij = −α (c_i + c_j) μ_ij/(ρ_i + ρ_j)`, `μ_ij = h ṽ_ij·r_ij/(r² + 0.01h²)` when
//! `ṽ_ij·r_ij < 0`, else 0. Morris (1997) replaces Π by the laminar viscous force
//! `m_i m_j 2μ/(ρ_iρ_j) F ṽ_ij` and adds its heating `−½ m_i m_j 2μ/(ρ_iρ_j) F |ṽ_ij|²` to de.
//!
//! Each style's equation of state gives, per particle, `[P/ρ², c]` before the force pass.

use glam::DVec3;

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

/// Which viscosity a `meso` style uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Viscosity {
    /// Monaghan's artificial viscosity with coefficient α.
    Artificial,
    /// Morris' laminar viscosity with dynamic viscosity μ.
    Laminar,
}

/// The contributions `(f_i, dρ_i/dt, de_i/dt)` of pair (i, j): `a` is α or μ (as `visc`
/// says), `state_i`/`state_j` the particles' `[P/ρ², c]`, `f` the Lucy `F_ij`, `d = r_ij`,
/// `v = ṽ_ij`.
#[inline(always)]
pub fn pair_terms(
    visc: Viscosity,
    a: f64,
    h: f64,
    m_i: f64,
    m_j: f64,
    rho_i: f64,
    rho_j: f64,
    state_i: [f64; 2],
    state_j: [f64; 2],
    f: f64,
    d: DVec3,
    v: DVec3,
    r2: f64,
) -> (DVec3, f64, f64) {
    let vr = v.dot(d);
    let [pi, ci] = state_i;
    let [pj, cj] = state_j;
    let mm = m_i * m_j;
    let (pi_ij, visc_force, visc_heat) = match visc {
        Viscosity::Laminar => {
            let k = mm * 2.0 * a / (rho_i * rho_j) * f;
            (0.0, k * v, -0.5 * k * v.length_squared())
        }
        Viscosity::Artificial => (
            artificial_viscosity(a, h, ci, cj, rho_i, rho_j, vr, r2),
            DVec3::ZERO,
            0.0,
        ),
    };
    let coef = mm * (pi + pj + pi_ij);
    (
        visc_force - coef * f * d,
        m_j * vr * f,
        0.5 * coef * vr * f + visc_heat,
    )
}

/// [`pair_terms`] of a pair of the general force pass.
#[inline(always)]
pub fn pair_term(visc: Viscosity, a: f64, h: f64, q: &super::PairState) -> super::PairTerm {
    let (f, drho, de) = pair_terms(
        visc, a, h, q.m[0], q.m[1], q.rho[0], q.rho[1], q.state[0], q.state[1], q.f, q.d, q.v, q.r2,
    );
    super::PairTerm { f, drho, de }
}
