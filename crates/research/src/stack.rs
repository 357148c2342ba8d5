//! The reference's multiphase stack of pair styles, installed on any simulation.

use sph::physics::StyleKind;
use sph::Simulation;
use sph::{Coeff, ForceField, StyleEntry};

/// Per-type parameters of the multiphase stack.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Phase {
    /// Reference density ρ₀ (also the initial density).
    pub rho0: f64,
    /// Sound speed.
    pub c0: f64,
    /// Dynamic viscosity (unlike pairs take the harmonic mean).
    pub eta: f64,
    /// Tait exponent.
    pub gamma: f64,
    /// Background pressure (dimensionless).
    pub pb: f64,
}

/// Installs the reference's multiphase stack (rhosum/multiphase 1, colorgradient 1,
/// taitwater/multiphase, surfacetension) with cutoff `h` on all type pairs; `alpha[i][j]` is
/// the tension of the i–j interface (1-based; like pairs usually 0).
pub fn multiphase_stack(sim: &mut Simulation, h: f64, phases: &[Phase], alpha: &[Vec<f64>]) {
    multiphase_stack_with(sim, h, phases, alpha, StyleKind::SurfaceTension, false);
}

/// [`multiphase_stack`] with the given surface-tension style (`SurfaceTension` or
/// `SurfaceTensionReference`) and optionally `sph/contactangle` on the `pair_style` line.
pub fn multiphase_stack_with(
    sim: &mut Simulation,
    h: f64,
    phases: &[Phase],
    alpha: &[Vec<f64>],
    surface: StyleKind,
    contact_angle: bool,
) {
    let nt = sim.ntypes;
    let mut styles = vec![
        StyleEntry {
            kind: StyleKind::RhoSumMultiphase,
            every: 1,
        },
        StyleEntry {
            kind: StyleKind::ColorGradient,
            every: 1,
        },
        StyleEntry {
            kind: StyleKind::TaitWaterMultiphase,
            every: 0,
        },
        StyleEntry {
            kind: surface,
            every: 0,
        },
    ];
    if contact_angle {
        styles.push(StyleEntry {
            kind: StyleKind::ContactAngle,
            every: 0,
        });
    }
    let mut ff = ForceField::new(sim.domain.dim, nt as usize, &styles).expect("valid styles");
    for i in 1..=nt {
        for j in i..=nt {
            let (a, b) = (phases[i as usize - 1], phases[j as usize - 1]);
            let eta = if a.eta + b.eta > 0.0 {
                2.0 * a.eta * b.eta / (a.eta + b.eta)
            } else {
                0.0
            };
            let set =
                |ff: &mut ForceField, k, c| ff.set_coeff(k, i, j, c).expect("valid coefficients");
            set(
                &mut ff,
                StyleKind::RhoSumMultiphase,
                Coeff::RhoSumMultiphase { h },
            );
            set(
                &mut ff,
                StyleKind::ColorGradient,
                Coeff::ColorGradient {
                    h,
                    alpha: alpha[i as usize][j as usize],
                },
            );
            set(
                &mut ff,
                StyleKind::TaitWaterMultiphase,
                Coeff::TaitWaterMultiphase {
                    rho0: a.rho0,
                    c0: a.c0,
                    eta,
                    gamma: a.gamma,
                    h,
                    pb: a.pb,
                },
            );
            set(&mut ff, surface, Coeff::SurfaceTension { h });
        }
    }
    sim.forcefield = Some(ff);
}
