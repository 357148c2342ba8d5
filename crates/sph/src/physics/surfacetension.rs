//! `sph/surfacetension`: the divergence of the surface stress (quintic; Hu & Adams 2006,
//! eqs. 25–27), by default with the corrected per-interface stress and the rigid-wall model
//! of [`super::wetting`] (Young-consistent walls); `sph/surfacetension reference` is the
//! reference's stress ([`super::surfacetension_reference`]).
//!
//! `f_i = Σ_j (V_i² Π_i + V_j² Π_j) · ∇_i W_ij`, `∇_i W_ij = F_ij r_ij`, `V = m/ρ`: pairwise
//! antisymmetric, so it conserves momentum. α enters only through the stress Π.

use super::{numbers, positive, Arg, ArgError, Coeff, Needs, Style, StyleKind};
use crate::kernel::Kernel;
use glam::DVec3;

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::SurfaceTension,
    name: "sph/surfacetension",
    script: None,
    coeffs: &["h"],
    every: false,
    kernel: Some(Kernel::Quintic),
    needs: Needs {
        density: true,
        colour: true,
        energy: false,
    },
    doc: "surface-stress force, corrected per-interface stress and Young-consistent rigid walls (quintic); `sph/surfacetension reference`: the reference's stress",
    parse,
    force: None,
    eos: None,
};

/// The parser of both forms.
pub(super) fn parse(args: &[Arg], _: u32, _: u32) -> Result<Coeff, ArgError> {
    let v = numbers(&STYLE, args)?;
    positive(&STYLE, 0, v[0])?;
    Ok(Coeff::SurfaceTension { h: v[0] })
}

/// A symmetric 3×3 tensor stored as xx, yy, zz, xy, xz, yz.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sym3(pub [f64; 6]);

impl Sym3 {
    /// `T · v`.
    #[inline(always)]
    pub fn mul(&self, v: DVec3) -> DVec3 {
        let t = &self.0;
        DVec3::new(
            t[0] * v.x + t[3] * v.y + t[4] * v.z,
            t[3] * v.x + t[1] * v.y + t[5] * v.z,
            t[4] * v.x + t[5] * v.y + t[2] * v.z,
        )
    }

    /// `a T + b U`.
    #[inline(always)]
    pub fn combine(a: f64, t: &Sym3, b: f64, u: &Sym3) -> Sym3 {
        Sym3(std::array::from_fn(|k| a * t.0[k] + b * u.0[k]))
    }

    /// Whether any component is non-zero.
    #[inline(always)]
    pub fn is_nonzero(&self) -> bool {
        self.0.iter().any(|&c| c != 0.0)
    }
}

/// The force on i from j, `F (V_i² Π_i + V_j² Π_j)·r_ij`, where `stressed_i`/`stressed_j`
/// say which stresses may be non-zero (most particles, away from interfaces, have none, and
/// a zero stress adds nothing).
#[inline(always)]
pub fn pair_force(
    vol_i2: f64,
    pi_i: &Sym3,
    stressed_i: bool,
    vol_j2: f64,
    pi_j: &Sym3,
    stressed_j: bool,
    f: f64,
    r_ij: DVec3,
) -> DVec3 {
    if !(stressed_i || stressed_j) {
        return DVec3::ZERO;
    }
    let mut t = DVec3::ZERO;
    if stressed_i {
        t += vol_i2 * pi_i.mul(r_ij);
    }
    if stressed_j {
        t += vol_j2 * pi_j.mul(r_ij);
    }
    f * t
}
