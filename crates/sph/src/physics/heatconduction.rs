//! `sph/heatconduction`: diffusion of the per-particle energy e with a diffusivity D
//! (Cleary & Monaghan 1999 form; Lucy kernel):
//!
//! `de_i/dt = Σ_j [2 m_i m_j/(m_i + m_j)] [(ρ_i + ρ_j)/(ρ_i ρ_j)] D (e_i − e_j) F_ij`,
//!
//! which for equal masses is ∂E/∂t = D∇²E. Antisymmetric in (i, j): Σ e is conserved.

use super::{non_negative, numbers, positive, Arg, ArgError, Coeff, Needs, Style, StyleKind, ForceTerm, PairState, PairTerm, ParticleState};
use crate::kernel::Kernel;

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::HeatConduction,
    name: "sph/heatconduction",
    script: None,
    coeffs: &["D", "h"],
    every: false,
    kernel: Some(Kernel::Lucy),
    needs: Needs {
        density: true,
        colour: false,
        energy: true,
    },
    doc: "diffusion of the energy e with diffusivity D (Cleary & Monaghan 1999; Lucy)",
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
    Ok(Coeff::HeatConduction { d: v[0], h: v[1] })
}

/// The conduction term of pair (i, j).
#[inline(always)]
pub fn pair_de(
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

fn particle_state(_: Option<&Coeff>, _: &ParticleState) -> [f64; 2] {
    [0.0, 0.0]
}

fn pair(c: &Coeff, q: &PairState) -> PairTerm {
    match *c {
        Coeff::HeatConduction { d, .. } => PairTerm {
            de: pair_de(q.m[0], q.m[1], q.rho[0], q.rho[1], d, q.e[0], q.e[1], q.f),
            ..PairTerm::ZERO
        },
        _ => PairTerm::ZERO,
    }
}
