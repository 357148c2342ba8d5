//! The reference's square_to_sphere case: a square (cube) relaxing to a disc (sphere).

use crate::stack::{multiphase_stack, Phase};
use sph::fixes::{Fix, NamedFix};
use sph::lattice::{Lattice, LatticeStyle};
use sph::{timestep, Boundary, DVec3, Domain, ParticleInit, Simulation};

/// The reference's square_to_sphere case: a square (2-D) or cube (3-D) of side 0.4 (type 2)
/// in a periodic unit box of type 1, ρ = 1, c = 10, η = 0.05, γ = 7, α = 0.2, h = 3dx,
/// `nx` particles per unit length (lattice without origin shift, as the reference).
pub fn square_to_sphere(nx: usize, dim: usize) -> Simulation {
    let dx = 1.0 / nx as f64;
    let h = 3.0 * dx;
    let hi = DVec3::new(1.0, 1.0, if dim == 3 { 1.0 } else { 1e-3 });
    let lo = if dim == 3 {
        DVec3::ZERO
    } else {
        DVec3::new(0.0, 0.0, -1e-3)
    };
    let domain = Domain::new(dim, lo, hi, [Boundary::Periodic; 3]);
    let mut sim = Simulation::new(domain.clone(), 2, false).expect("valid box");
    let style = if dim == 2 {
        LatticeStyle::Sq
    } else {
        LatticeStyle::Sc
    };
    let lat = Lattice::new(style, dx, false, dim);
    for x in lat.points(lo, hi, dim, [false; 3]) {
        let d = x - DVec3::new(0.5, 0.5, 0.5);
        let inside = d.x.abs() <= 0.2 && d.y.abs() <= 0.2 && (dim == 2 || d.z.abs() <= 0.2);
        let mut p = ParticleInit::new(x, if inside { 2 } else { 1 }, 0);
        p.rho = 1.0;
        p.mass = dx.powi(dim as i32);
        sim.add_particle(p).expect("valid particle");
    }
    let ph = Phase {
        rho0: 1.0,
        c0: 10.0,
        eta: 0.05,
        gamma: 7.0,
        pb: 0.0,
    };
    let a = vec![vec![0.0; 3], vec![0.0, 0.0, 0.2], vec![0.0, 0.2, 0.0]];
    multiphase_stack(&mut sim, h, &[ph, ph], &a);
    sim.add_fix(NamedFix {
        id: "integrate".into(),
        group: 1,
        fix: Fix::Meso,
    });
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, 1.0, 0.05),
        timestep::capillary(dx, 1.0, 0.2),
        timestep::acoustic(dx, 10.0),
    ]);
    sim
}
