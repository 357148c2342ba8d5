//! `sph/colorgradient N`: the α-weighted colour gradient (quintic; Hu & Adams 2006, eq. 23):
//!
//! `c_i = Σ_{j≠i} α_{t_i t_j} (σ_i/σ_j²) (−F_ij) r_ij`, `σ = ρ/m = 1/V`, `F = (∂W/∂r)/r`,
//! `r_ij = x_i − x_j`.
//!
//! With C = 1 for the neighbour's phase and 0 for one's own, this is σ_i Σ_j (C_j/σ_j²) ∇W_ij
//! with the opposite sign; the surface stress is quadratic in c, so the sign never matters.
//! Recomputed every N steps (0: never).

use super::{non_negative, numbers, positive, Arg, ArgError, Coeff, Needs, Style, StyleKind};
use crate::kernel::Kernel;

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::ColorGradient,
    name: "sph/colorgradient",
    script: None,
    coeffs: &["h", "alpha"],
    every: true,
    kernel: Some(Kernel::Quintic),
    needs: Needs {
        density: true,
        colour: false,
        energy: false,
    },
    doc: "colour gradient weighted by the interface tension α of each type pair, every N steps (quintic)",
    parse,
    force: None,
    eos: None,
};

fn parse(args: &[Arg], _: u32, _: u32) -> Result<Coeff, ArgError> {
    let v = numbers(&STYLE, args)?;
    positive(&STYLE, 0, v[0])?;
    non_negative(&STYLE, 1, v[1])?;
    Ok(Coeff::ColorGradient {
        h: v[0],
        alpha: v[1],
    })
}

/// The factor of `r_ij` that neighbour j adds to `c_i`: `α (σ_i/σ_j²)(−F) = −α V_j² F/V_i`,
/// with `1/V_i` passed as `inv_vol_i` (one division per particle instead of per pair).
#[inline(always)]
pub fn pair_factor(alpha: f64, vol_j: f64, inv_vol_i: f64, f: f64) -> f64 {
    -alpha * vol_j * vol_j * inv_vol_i * f
}
