//! `sph/taitwater`: the Tait equation of state with Monaghan's artificial viscosity in the
//! `meso` equations ([`super::meso`], Lucy kernel; reference-physics.md §3.1):
//!
//! `P = B[(ρ/ρ₀)⁷ − 1]`, `B = c₀²ρ₀/7` (Monaghan 1994).
//!
//! ρ₀ and c₀ belong to type I of the `pair_coeff` line (the last line naming a type as I
//! wins, as in the reference); α and h to the pair.

use super::{non_negative, numbers, positive, Arg, ArgError, Coeff, Needs, Style, StyleKind, ForceTerm, PairState, PairTerm, ParticleState, TaitType, meso::Viscosity};
use crate::kernel::Kernel;

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::TaitWater,
    name: "sph/taitwater",
    script: None,
    coeffs: &["rho0", "c0", "alpha", "h"],
    every: false,
    kernel: Some(Kernel::Lucy),
    needs: Needs {
        density: true,
        colour: false,
        energy: true,
    },
    doc: "Tait equation of state, Monaghan artificial viscosity, continuity and energy equations (Lucy)",
    parse,
    force: Some(ForceTerm {
        state: particle_state,
        pair,
    }),
    eos: Some(eos),
};

fn parse(args: &[Arg], _: u32, _: u32) -> Result<Coeff, ArgError> {
    let v = numbers(&STYLE, args)?;
    check_tait(&STYLE, &v)?;
    non_negative(&STYLE, 2, v[2])?;
    Ok(Coeff::TaitWater {
        rho0: v[0],
        c0: v[1],
        alpha: v[2],
        h: v[3],
    })
}

/// The checks shared by the Tait styles: ρ₀ > 0, c₀ ≥ 0, h (the fourth word) > 0.
pub(super) fn check_tait(style: &Style, v: &[f64]) -> Result<(), ArgError> {
    positive(style, 0, v[0])?;
    non_negative(style, 1, v[1])?;
    positive(style, 3, v[3])
}

/// `P = B[(ρ/ρ₀)⁷ − 1]`, `B = c₀²ρ₀/7`.
#[inline]
pub fn pressure(rho: f64, rho0: f64, c0: f64) -> f64 {
    let b = c0 * c0 * rho0 / 7.0;
    b * ((rho / rho0).powi(7) - 1.0)
}

/// The per-particle state of the `meso` equations, `[P/ρ², c₀]`.
#[inline]
pub fn state(rho: f64, rho0: f64, c0: f64) -> [f64; 2] {
    [pressure(rho, rho0, c0) / (rho * rho), c0]
}

fn particle_state(c: Option<&Coeff>, p: &ParticleState) -> [f64; 2] {
    eos_state(c.and_then(eos), p)
}

/// The `meso` state of a particle under the Tait equation of state `t` (`[0, 0]` for a type
/// without one), for both Tait styles of the `meso` family.
pub(super) fn eos_state(t: Option<TaitType>, p: &ParticleState) -> [f64; 2] {
    match t {
        Some(t) => state(p.rho, t.rho0, t.c0),
        None => [0.0, 0.0],
    }
}

/// The equation of state of the `meso` Tait styles: γ = 7, p_b = 1.
pub(super) fn seven(rho0: f64, c0: f64) -> TaitType {
    TaitType {
        rho0,
        c0,
        gamma: 7.0,
        pb: 1.0,
    }
}

fn pair(c: &Coeff, q: &PairState) -> PairTerm {
    match *c {
        Coeff::TaitWater { alpha, h, .. } => super::meso::pair_term(Viscosity::Artificial, alpha, h, q),
        _ => PairTerm::ZERO,
    }
}

fn eos(c: &Coeff) -> Option<TaitType> {
    match *c {
        Coeff::TaitWater { rho0, c0, .. } => Some(seven(rho0, c0)),
        _ => None,
    }
}
