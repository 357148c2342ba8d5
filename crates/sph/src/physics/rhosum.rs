//! `sph/rhosum N`: density by kernel summation with the neighbours' masses (quadric kernel;
//! reference-physics.md §3):
//!
//! `ρ_i = m_i W(0, h_ii) + Σ_{j≠i} m_j W(r_ij, h_ij)`, every N steps (0: never).
//!
//! Only particles whose type has a self-pair coefficient are summed.

use super::{numbers, positive, Arg, ArgError, Coeff, Needs, Style, StyleKind};
use crate::kernel::Kernel;

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::RhoSum,
    name: "sph/rhosum",
    script: None,
    coeffs: &["h"],
    every: true,
    kernel: Some(Kernel::Quadric),
    needs: Needs {
        density: false,
        colour: false,
        energy: false,
    },
    doc: "density by kernel summation of the neighbours' masses, every N steps (quadric kernel)",
    parse,
    force: None,
    eos: None,
};

fn parse(args: &[Arg], _: u32, _: u32) -> Result<Coeff, ArgError> {
    let v = numbers(&STYLE, args)?;
    positive(&STYLE, 0, v[0])?;
    Ok(Coeff::RhoSum { h: v[0] })
}

/// Which density summation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DensitySum {
    /// Neighbours' masses (this style).
    MassWeighted,
    /// Own mass times number density ([`super::rhosum_multiphase`]).
    NumberDensity,
}

impl DensitySum {
    /// The kernel of the sum.
    pub fn kernel(self) -> Kernel {
        match self {
            DensitySum::MassWeighted => Kernel::Quadric,
            DensitySum::NumberDensity => Kernel::Quintic,
        }
    }

    /// What one particle of mass `m` at kernel value `w` adds to the sum (the self pair too).
    #[inline(always)]
    pub fn term(self, m: f64, w: f64) -> f64 {
        match self {
            DensitySum::MassWeighted => m * w,
            DensitySum::NumberDensity => w,
        }
    }

    /// The density of particle i of mass `m_i` from its sum.
    #[inline(always)]
    pub fn density(self, m_i: f64, sum: f64) -> f64 {
        match self {
            DensitySum::MassWeighted => sum,
            DensitySum::NumberDensity => super::rhosum_multiphase::density(m_i, sum),
        }
    }
}
