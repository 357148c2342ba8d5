//! The integrators: `fix meso` (velocity Verlet of x, v, ρ and e) and `fix meso/stationary`
//! (ρ and e only).

use super::{Args, Made};
use lmp_script::Result;
use sph::Fix;

/// `fix ID group meso`.
pub fn meso(a: &mut Args) -> Result<Made> {
    a.cmd.expect_args(3, 3)?;
    Ok(Made::Engine(Fix::Meso))
}

/// `fix ID group meso/stationary`.
pub fn stationary(a: &mut Args) -> Result<Made> {
    a.cmd.expect_args(3, 3)?;
    Ok(Made::Engine(Fix::MesoStationary))
}
