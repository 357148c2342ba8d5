//! `sph/taitwater/morris`: the Tait equation of state of [`super::taitwater`] with the
//! laminar viscosity of Morris, Fox & Zhu (1997) in the `meso` equations ([`super::meso`],
//! Lucy kernel): the viscous force `m_i m_j 2μ/(ρ_iρ_j) F ṽ_ij` and its heating.

use super::{non_negative, numbers, Arg, ArgError, Coeff, Needs, Style, StyleKind, ForceTerm, PairState, PairTerm, ParticleState, TaitType, meso::Viscosity};
use crate::kernel::Kernel;

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::TaitWaterMorris,
    name: "sph/taitwater/morris",
    script: None,
    coeffs: &["rho0", "c0", "mu", "h"],
    every: false,
    kernel: Some(Kernel::Lucy),
    needs: Needs {
        density: true,
        colour: false,
        energy: true,
    },
    doc: "Tait equation of state, Morris (1997) laminar viscosity μ (Lucy)",
    parse,
    force: Some(ForceTerm {
        state: particle_state,
        pair,
    }),
    eos: Some(eos),
};

fn parse(args: &[Arg], _: u32, _: u32) -> Result<Coeff, ArgError> {
    let v = numbers(&STYLE, args)?;
    super::taitwater::check_tait(&STYLE, &v)?;
    non_negative(&STYLE, 2, v[2])?;
    Ok(Coeff::TaitWaterMorris {
        rho0: v[0],
        c0: v[1],
        mu: v[2],
        h: v[3],
    })
}

fn particle_state(c: Option<&Coeff>, p: &ParticleState) -> [f64; 2] {
    super::taitwater::eos_state(c.and_then(eos), p)
}

fn pair(c: &Coeff, q: &PairState) -> PairTerm {
    match *c {
        Coeff::TaitWaterMorris { mu, h, .. } => super::meso::pair_term(Viscosity::Laminar, mu, h, q),
        _ => PairTerm::ZERO,
    }
}

fn eos(c: &Coeff) -> Option<TaitType> {
    match *c {
        Coeff::TaitWaterMorris { rho0, c0, .. } => Some(super::taitwater::seven(rho0, c0)),
        _ => None,
    }
}
