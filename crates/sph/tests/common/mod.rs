//! Builders shared by the engine's integration tests: lattice boxes, densities and masses,
//! and the multiphase stack.
#![allow(dead_code)]

use sph::lattice::{Lattice, LatticeStyle};
use sph::*;

/// A periodic box `[0, l]^d` filled with a lattice of spacing `dx` (origin ½), all of type 1.
pub fn lattice_box(
    dim: usize,
    l: [f64; 3],
    dx: f64,
    ntypes: u32,
    boundary: [Boundary; 3],
) -> Simulation {
    let hi = DVec3::new(l[0], l[1], if dim == 3 { l[2] } else { 1e-3 });
    let lo = if dim == 3 {
        DVec3::ZERO
    } else {
        DVec3::new(0.0, 0.0, -1e-3)
    };
    let domain = Domain::new(dim, lo, hi, boundary);
    let mut sim = Simulation::new(domain, ntypes, false).unwrap();
    let style = if dim == 2 {
        LatticeStyle::Sq
    } else {
        LatticeStyle::Sc
    };
    let mut lat = Lattice::new(style, dx, false, dim);
    lat.origin = [0.5, 0.5, if dim == 3 { 0.5 } else { 0.0 }];
    let closed = [false; 3];
    for x in lat.points(lo, hi, dim, closed) {
        sim.add_particle(ParticleInit::new(x, 1, 0)).unwrap();
    }
    sim
}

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

/// The reference's multiphase stack with cutoff `h` on all type pairs: with `surface`, the
/// full stack (rhosum/multiphase 1, colorgradient 1, taitwater/multiphase, surfacetension;
/// `alpha[i][j]` the tension of the i–j interface, 1-based types); without, only
/// rhosum/multiphase + taitwater/multiphase (`alpha` unused).
pub fn multiphase_stack(
    sim: &mut Simulation,
    h: f64,
    phases: &[Phase],
    alpha: &[Vec<f64>],
    surface: bool,
) {
    let nt = sim.ntypes;
    let entry = |kind, every| StyleEntry { kind, every };
    let styles = if surface {
        vec![
            entry(StyleKind::RhoSumMultiphase, 1),
            entry(StyleKind::ColorGradient, 1),
            entry(StyleKind::TaitWaterMultiphase, 0),
            entry(StyleKind::SurfaceTension, 0),
        ]
    } else {
        vec![
            entry(StyleKind::RhoSumMultiphase, 1),
            entry(StyleKind::TaitWaterMultiphase, 0),
        ]
    };
    let mut ff = ForceField::new(sim.domain.dim, nt as usize, &styles).unwrap();
    for i in 1..=nt {
        for j in i..=nt {
            let (a, b) = (phases[i as usize - 1], phases[j as usize - 1]);
            let eta = if a.eta + b.eta > 0.0 {
                2.0 * a.eta * b.eta / (a.eta + b.eta)
            } else {
                0.0
            };
            ff.set_coeff(
                StyleKind::RhoSumMultiphase,
                i,
                j,
                Coeff::RhoSumMultiphase { h },
            )
            .unwrap();
            if surface {
                let c = Coeff::ColorGradient {
                    h,
                    alpha: alpha[i as usize][j as usize],
                };
                ff.set_coeff(StyleKind::ColorGradient, i, j, c).unwrap();
            }
            let c = Coeff::TaitWaterMultiphase {
                rho0: a.rho0,
                c0: a.c0,
                eta,
                gamma: a.gamma,
                h,
                pb: a.pb,
            };
            ff.set_coeff(StyleKind::TaitWaterMultiphase, i, j, c)
                .unwrap();
            if surface {
                let c = Coeff::SurfaceTension { h };
                ff.set_coeff(StyleKind::SurfaceTension, i, j, c).unwrap();
            }
        }
    }
    sim.forcefield = Some(ff);
}

/// Sets mass = ρ dx^d and ρ for every particle of type `kind`.
pub fn set_phase_density(sim: &mut Simulation, kind: u32, rho: f64, dx: f64) {
    let dim = sim.domain.dim as i32;
    let p = &mut sim.particles;
    for i in 0..p.n_local() {
        if p.kind[i] == kind {
            p.rho[i] = rho;
            p.mass[i] = rho * dx.powi(dim);
        }
    }
}

/// `fix meso` on everything.
pub fn integrate_all(sim: &mut Simulation) {
    sim.add_fix(NamedFix {
        id: "integrate".into(),
        group: 1,
        fix: Fix::Meso,
    });
}

/// Total momentum Σ m v of owned particles.
pub fn momentum(sim: &Simulation) -> DVec3 {
    let p = &sim.particles;
    (0..p.n_local()).map(|i| p.mass[i] * p.v[i]).sum()
}

/// Largest speed.
pub fn max_speed(sim: &Simulation) -> f64 {
    let p = &sim.particles;
    (0..p.n_local())
        .map(|i| p.v[i].length())
        .fold(0.0, f64::max)
}

/// Hooks that call a closure after every step.
pub struct EachStep<F: FnMut(&Simulation)>(pub F);

impl<F: FnMut(&Simulation)> Hooks for EachStep<F> {
    fn eval(&mut self, _: FieldId, _: &View, _: &mut [f64]) -> std::result::Result<(), String> {
        Err("no fields".into())
    }
    fn end_of_step(&mut self, sim: &Simulation) -> sph::Result<Control> {
        (self.0)(sim);
        Ok(Control::Continue)
    }
}

/// A periodic box of side `l` on a lattice of spacing `dx` where the particles with
/// `inside(x)` are phase 2 and the others phase 1 (both `ph`, ρ = ρ₀), interface tension
/// `alpha`, h = 3dx, integrated by `fix` (group all), and dt from the viscous, capillary and acoustic limits.
pub fn drop_in_box(
    dim: usize,
    l: f64,
    dx: f64,
    ph: Phase,
    alpha: f64,
    fix: Fix,
    inside: impl Fn(DVec3) -> bool,
) -> Simulation {
    let mut sim = lattice_box(dim, [l, l, l], dx, 2, [Boundary::Periodic; 3]);
    for i in 0..sim.particles.n_local() {
        if inside(sim.particles.x[i]) {
            sim.particles.kind[i] = 2;
        }
    }
    let a = vec![vec![0.0; 3], vec![0.0, 0.0, alpha], vec![0.0, alpha, 0.0]];
    multiphase_stack(&mut sim, 3.0 * dx, &[ph, ph], &a, true);
    set_phase_density(&mut sim, 1, ph.rho0, dx);
    set_phase_density(&mut sim, 2, ph.rho0, dx);
    sim.add_fix(NamedFix {
        id: "integrate".into(),
        group: 1,
        fix,
    });
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, ph.rho0, ph.eta),
        timestep::capillary(dx, ph.rho0, alpha),
        timestep::acoustic(dx, ph.c0),
    ]);
    sim
}
