//! `sph/lj`: the Lennard-Jones fluid equation of state of Ree (1980) in reduced units,
//! `T = e/cv`, with Monaghan's artificial viscosity in the `meso` equations
//! ([`super::meso`], Lucy kernel).
//!
//! Differs from the reference: the reference's "long-range correction" is added once per
//! particle to P/ρ² ([`lrc`]); the reference adds it once per neighbour (docs/physics.md).

use super::{non_negative, numbers, positive, Arg, ArgError, Coeff, Needs, Style, StyleKind, ForceTerm, PairState, PairTerm, ParticleState, meso::Viscosity};
use crate::kernel::Kernel;

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::Lj,
    name: "sph/lj",
    script: None,
    coeffs: &["alpha", "h"],
    every: false,
    kernel: Some(Kernel::Lucy),
    needs: Needs {
        density: true,
        colour: false,
        energy: true,
    },
    doc: "Lennard-Jones fluid equation of state of Ree (1980) with Monaghan artificial viscosity (Lucy)",
    parse,
    force: Some(ForceTerm {
        state: particle_state,
        pair,
    }),
    eos: None,
};

fn parse(args: &[Arg], _: u32, _: u32) -> Result<Coeff, ArgError> {
    let v = numbers(&STYLE, args)?;
    non_negative(&STYLE, 0, v[0])?;
    positive(&STYLE, 1, v[1])?;
    Ok(Coeff::Lj {
        alpha: v[0],
        h: v[1],
    })
}

/// Pressure and sound speed `(P, c)` at density ρ and temperature T (reduced units).
pub fn pressure(rho: f64, t: f64) -> (f64, f64) {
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

/// The reference's "long-range correction" for cutoff h, added to P/ρ² of type I.
#[inline]
pub fn lrc(h: f64) -> f64 {
    -11.1701 * (h.powi(-9) - 1.5 * h.powi(-3))
}

/// The state `[P/ρ² + lrc, c]` of a particle of density ρ at temperature T.
#[inline]
pub fn state(rho: f64, t: f64, lrc: f64) -> [f64; 2] {
    let (p, c) = pressure(rho, t);
    [p / (rho * rho) + lrc, c]
}

/// The long-range correction is that of the cutoff of the last line naming the type as I.
fn particle_state(c: Option<&Coeff>, p: &ParticleState) -> [f64; 2] {
    let lrc = match c {
        Some(&Coeff::Lj { h, .. }) => lrc(h),
        _ => 0.0,
    };
    state(p.rho, p.e / p.cv, lrc)
}

fn pair(c: &Coeff, q: &PairState) -> PairTerm {
    match *c {
        Coeff::Lj { alpha, h } => super::meso::pair_term(Viscosity::Artificial, alpha, h, q),
        _ => PairTerm::ZERO,
    }
}
