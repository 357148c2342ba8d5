//! `sph/heatconduction/multiphase`: conduction with the specific energy e and T = e/cv
//! (quintic kernel):
//!
//! `de_i/dt = Σ_j m_j 2k_ij (T_i − T_j) F_ij/(ρ_i ρ_j)`, continuum limit ρ de/dt = k∇²T.
//!
//! With k_ij the harmonic mean this is Cleary & Monaghan's 4k_ak_b/(k_a+k_b).

use super::{non_negative, numbers, positive, Arg, ArgError, Clamp, Coeff, Needs, Style, StyleKind, ForceTerm, PairState, PairTerm, ParticleState};
use crate::kernel::Kernel;

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::HeatConductionMultiphase,
    name: "sph/heatconduction/multiphase",
    script: None,
    coeffs: &["k", "h"],
    every: false,
    kernel: Some(Kernel::Quintic),
    needs: Needs {
        density: true,
        colour: false,
        energy: true,
    },
    doc: "heat conduction with T = e/cv and conductivity k of the pair (quintic)",
    parse,
    force: Some(ForceTerm {
        state: particle_state,
        pair,
    }),
    eos: None,
};

fn parse(args: &[Arg], _: u32, _: u32) -> Result<Coeff, ArgError> {
    let v = numbers(&STYLE, args)?;
    check(&STYLE, &v)?;
    Ok(Coeff::HeatConductionMultiphase {
        k: v[0],
        h: v[1],
        clamp: None,
    })
}

/// k ≥ 0, h > 0.
pub(super) fn check(style: &Style, v: &[f64]) -> Result<(), ArgError> {
    non_negative(style, 0, v[0])?;
    positive(style, 1, v[1])
}

/// The conduction term `m_j 2k (T_i − T_j) F/(ρ_i ρ_j)` of pair (i, j), with the optional
/// clamp of [`super::heatconduction_phasechange`].
#[inline(always)]
pub fn pair_de(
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
        (t_i, t_j) = super::heatconduction_phasechange::clamped(c, t_i, t_j, kind_i, kind_j);
    }
    m_j * 2.0 * k * (t_i - t_j) * f / (rho_i * rho_j)
}

fn particle_state(_: Option<&Coeff>, _: &ParticleState) -> [f64; 2] {
    [0.0, 0.0]
}

/// Also the force term of [`super::heatconduction_phasechange`], whose coefficients carry the
/// clamp.
pub(super) fn pair(c: &Coeff, q: &PairState) -> PairTerm {
    match *c {
        Coeff::HeatConductionMultiphase { k, clamp, .. } => PairTerm {
            de: pair_de(
                q.m[1],
                q.rho[0],
                q.rho[1],
                k,
                q.e[0] / q.cv[0],
                q.e[1] / q.cv[1],
                q.kind[0],
                q.kind[1],
                clamp,
                q.f,
            ),
            ..PairTerm::ZERO
        },
        _ => PairTerm::ZERO,
    }
}
