//! `sph/idealgas`: the ideal gas with γ = 1.4 and Monaghan's artificial viscosity in the
//! `meso` equations ([`super::meso`], Lucy kernel), with per-particle energy `e` (extensive,
//! u = e/m): `P/ρ² = (γ−1) e/(m ρ)`.
//!
//! Differs from the reference: the sound speed of the viscosity is the adiabatic
//! `c = sqrt(γ(γ−1)u)`; the reference uses `sqrt((γ−1)u)` (docs/physics.md).

use super::{non_negative, numbers, positive, Arg, ArgError, Coeff, Needs, Style, StyleKind, ForceTerm, PairState, PairTerm, ParticleState, meso::Viscosity};
use crate::kernel::Kernel;

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::IdealGas,
    name: "sph/idealgas",
    script: None,
    coeffs: &["alpha", "h"],
    every: false,
    kernel: Some(Kernel::Lucy),
    needs: Needs {
        density: true,
        colour: false,
        energy: true,
    },
    doc: "ideal gas (γ = 1.4) with Monaghan artificial viscosity (Lucy)",
    parse,
    force: Some(ForceTerm {
        state: particle_state,
        pair,
    }),
    eos: None,
};

pub(super) fn parse(args: &[Arg], _: u32, _: u32) -> Result<Coeff, ArgError> {
    let v = numbers(&STYLE, args)?;
    non_negative(&STYLE, 0, v[0])?;
    positive(&STYLE, 1, v[1])?;
    Ok(Coeff::IdealGas {
        alpha: v[0],
        h: v[1],
    })
}

/// The state `[P/ρ², c]` of a particle of density ρ, energy e and mass m.
#[inline]
pub fn state(rho: f64, e: f64, m: f64) -> [f64; 2] {
    const GAMMA: f64 = 1.4;
    let u = e / m;
    let p_over_rho2 = (GAMMA - 1.0) * u / rho;
    let c = (GAMMA * (GAMMA - 1.0) * u.max(0.0)).sqrt();
    [p_over_rho2, c]
}

fn particle_state(_: Option<&Coeff>, p: &ParticleState) -> [f64; 2] {
    state(p.rho, p.e, p.mass)
}

pub(super) fn pair(c: &Coeff, q: &PairState) -> PairTerm {
    match *c {
        Coeff::IdealGas { alpha, h } => super::meso::pair_term(Viscosity::Artificial, alpha, h, q),
        _ => PairTerm::ZERO,
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn ideal_gas_pressure() {
        // ρ = 1, m = 1, e = 2.5 → u = 2.5, P = 0.4·2.5 = 1 (the shock tube's left state)
        let [p_over_rho2, c] = super::state(1.0, 2.5, 1.0);
        assert!((p_over_rho2 - 1.0).abs() < 1e-14);
        assert!((c - (1.4f64).sqrt()).abs() < 1e-14);
    }
}
