//! `sph/rhosum/multiphase N`: density as the particle's own mass times its number density
//! (quintic kernel; Hu & Adams 2006, eq. 4):
//!
//! `ρ_i = m_i [W(0, h_ii) + Σ_{j≠i} W(r_ij, h_ij)] = m_i σ_i`,
//!
//! which keeps density jumps sharp at interfaces between phases of different density.

use super::{numbers, positive, Arg, ArgError, Coeff, Needs, Style, StyleKind};
use crate::kernel::Kernel;

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::RhoSumMultiphase,
    name: "sph/rhosum/multiphase",
    script: None,
    coeffs: &["h"],
    every: true,
    kernel: Some(Kernel::Quintic),
    needs: Needs {
        density: false,
        colour: false,
        energy: false,
    },
    doc: "density as own mass times number density, every N steps (quintic; Hu & Adams 2006)",
    parse,
    force: None,
    eos: None,
};

fn parse(args: &[Arg], _: u32, _: u32) -> Result<Coeff, ArgError> {
    let v = numbers(&STYLE, args)?;
    positive(&STYLE, 0, v[0])?;
    Ok(Coeff::RhoSumMultiphase { h: v[0] })
}

/// `ρ_i = m_i σ_i` from the number density `σ_i = Σ_j W_ij` (the self pair included).
#[inline(always)]
pub fn density(m_i: f64, sigma_i: f64) -> f64 {
    m_i * sigma_i
}
