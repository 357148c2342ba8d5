//! `sph/idealgas reference` (table name `sph/idealgas/reference`): [`super::idealgas`] with
//! the reference's sound speed in Monaghan's viscosity, `c = sqrt((γ−1)u)` (the isothermal
//! value of the ideal gas; LAMMPS and the reference write it so), instead of the adiabatic
//! `sqrt(γ(γ−1)u)`. Same coefficients, same pressure; only Π_ij changes.

use super::{ForceTerm, Needs, ParticleState, Style, StyleKind};
use crate::kernel::Kernel;

/// The table entry.
pub const STYLE: Style = Style {
    kind: StyleKind::IdealGasReference,
    name: "sph/idealgas/reference",
    script: Some(("sph/idealgas", "reference")),
    coeffs: &["alpha", "h"],
    every: false,
    kernel: Some(Kernel::Lucy),
    needs: Needs {
        density: true,
        colour: false,
        energy: true,
    },
    doc: "the ideal gas with the reference's (and LAMMPS's) sound speed √((γ−1)u) in the viscosity",
    parse: super::idealgas::parse,
    force: Some(ForceTerm {
        state: particle_state,
        pair: super::idealgas::pair,
    }),
    eos: None,
};

/// `[P/ρ², c]` with `P/ρ² = (γ−1)u/ρ`, `c = sqrt((γ−1)u)`, u = e/m.
fn particle_state(_: Option<&super::Coeff>, p: &ParticleState) -> [f64; 2] {
    let [p_over_rho2, _] = super::idealgas::state(p.rho, p.e, p.mass);
    const GAMMA: f64 = 1.4;
    let u = p.e / p.mass;
    [p_over_rho2, ((GAMMA - 1.0) * u.max(0.0)).sqrt()]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The same pressure; the sound speed smaller by √γ than the adiabatic one.
    #[test]
    fn only_the_sound_speed_differs_by_root_gamma() {
        let p = ParticleState {
            rho: 0.8,
            e: 2.5,
            cv: 1.0,
            mass: 1.0,
        };
        let [pr, c] = particle_state(None, &p);
        let [pa, ca] = super::super::idealgas::state(p.rho, p.e, p.mass);
        assert_eq!(pr, pa);
        assert!((ca / c - 1.4f64.sqrt()).abs() < 1e-15);
        assert!((c - (0.4f64 * 2.5).sqrt()).abs() < 1e-15);
    }
}
