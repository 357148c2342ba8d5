//! The transport-velocity formulation of Adami, Hu & Adams, "A transport-velocity
//! formulation for smoothed particle hydrodynamics", J. Comput. Phys. 241 (2013) 292–307:
//! `fix meso transport P_BG [stress yes|no]`, off unless the keyword is given.
//!
//! Why: in a uniform pressure P the pressure term `−Σ_j (V_i² + V_j²) P ∇W_ij` vanishes only
//! on a regular lattice, so a large absolute pressure acts through particle disorder, and
//! a small one lets the particles cluster (tensile instability). The formulation keeps the
//! physical pressure in the momentum equation (no background, `p_b = 1` in
//! `sph/taitwater/multiphase`) and applies a constant background pressure `p_bg` to the
//! particle *motion* only, where its disorder-made force pushes particles back towards a
//! uniform arrangement instead of accelerating the fluid.
//!
//! With `V = m/ρ`, `∇W_ij = F_ij (x_i − x_j)`, `F = (∂W/∂r)/r`:
//!
//! - the background acceleration (per particle, from the current positions)
//!   `ã_i = −(p_bg/m_i) Σ_j (V_i² + V_j²) ∇W_ij`,
//!   with the kernel and cutoff of the pair's first force term (the pressure style of the
//!   multiphase lines);
//! - the transport velocity, with which the particles are advected,
//!   `ṽ_i = v_i + ½Δt ã_i`;
//! - the momentum equation, `m_i dv_i/dt` = the force styles' terms (pressure without
//!   background, viscosity, surface stress) `+ Σ_j (V_i² + V_j²) ½(A_i + A_j)·∇W_ij` with the
//!   extra stress `A = ρ v ⊗ (ṽ − v)` (the momentum carried by the difference between the
//!   advection and the material velocity; `stress no` leaves it out, as it is of the order
//!   of Δt·p_bg);
//! - the step, kick–drift–kick as in Adami et al.:
//!   `v^{n+½} = v^n + ½Δt a^n`, `ṽ^{n+½} = v^{n+½} + ½Δt ã^n`,
//!   `x^{n+1} = x^n + Δt ṽ^{n+½}`, then the forces and `ã^{n+1}` at `x^{n+1}`, and
//!   `v^{n+1} = v^{n+½} + ½Δt a^{n+1}`.
//!
//! Here `v` in `A` is the velocity the force pass uses (`fix meso`'s extrapolated velocity
//! estimate, which is *not* the transport velocity), and `ṽ − v` is `½Δt ã` of the current
//! positions. ρ, e, and the viscous velocity differences are as without the option. The
//! terms are summed after the general force pass only (`passes::transport`): a run with
//! this fix does not use the fused passes ([`uses_general_passes`]). `ã` is not stored in a
//! restart: a run with this fix is set up afresh from a restored state (forces and
//! `ã` recomputed, as LAMMPS does for every restart), so such a continuation is not bit for
//! bit the uninterrupted run.

use crate::fixes::{Fix, NamedFix};

/// The parameters of `fix meso transport`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transport {
    /// The background pressure `p_bg` of the particle transport (pressure units, > 0).
    pub p_bg: f64,
    /// Whether the extra stress `A = ρ v ⊗ (ṽ − v)` is added to the momentum equation.
    pub stress: bool,
}

/// Whether some fix asks for the transport velocity, which only the general passes sum.
pub fn uses_general_passes(fixes: &[NamedFix]) -> bool {
    fixes
        .iter()
        .any(|nf| matches!(nf.fix, Fix::MesoTransport(_)))
}
