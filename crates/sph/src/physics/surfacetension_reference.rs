//! `sph/surfacetension reference` (table name `sph/surfacetension/reference`): the
//! reference's surface stress exactly (Hu & Adams 2006, eq. 26, of the summed colour
//! gradient), with walls as an ordinary phase:
//!
//! `Π_i = (1/|c_i|) (|c_i|²/d · I − c_i ⊗ c_i)` for `|c_i| > 1e−12`, else 0.
//!
//! The force is [`super::surfacetension::pair_force`]. Its wetting misses Young's law
//! (docs/wetting.md), which is why it is not the default.

use super::surfacetension::Sym3;
use super::{Needs, Style, StyleKind};
use crate::kernel::Kernel;
use glam::DVec3;

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::SurfaceTensionReference,
    name: "sph/surfacetension/reference",
    script: Some(("sph/surfacetension", "reference")),
    coeffs: &["h"],
    every: false,
    kernel: Some(Kernel::Quintic),
    needs: Needs {
        density: true,
        colour: true,
        energy: false,
    },
    doc: "the reference's surface stress |c|(I/d − nn) of the summed colour gradient, walls as a phase",
    parse: super::surfacetension::parse,
    force: None,
    eos: None,
};

/// The surface stress Π of a particle with colour gradient `c` in dimension `dim`.
#[inline]
pub fn stress(c: DVec3, dim: usize) -> Sym3 {
    super::wetting::stress_of(c, dim, false)
}
