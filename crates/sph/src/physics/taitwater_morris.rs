//! `sph/taitwater/morris`: the Tait equation of state of [`super::taitwater`] with the
//! laminar viscosity of Morris, Fox & Zhu (1997) in the `meso` equations ([`super::meso`],
//! Lucy kernel): the viscous force `m_i m_j 2μ/(ρ_iρ_j) F ṽ_ij` and its heating.

use super::{non_negative, numbers, Arg, ArgError, Coeff, Needs, Style, StyleKind};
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
