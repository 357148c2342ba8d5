//! The brick halo on one process gives the engine's own periodic halo's bits: the same
//! ghosts in the same order, so every per-particle sum runs in the same order.

use meniscus_mpi::BrickHalo;
use sph::comm::Serial;
use sph::{NoHooks, Simulation};

fn run(mut sim: Simulation, brick: bool, steps: u64) -> Simulation {
    if brick {
        sim.set_halo(Box::new(BrickHalo::new(Serial, [0; 3])));
    }
    sim.run(steps, &mut NoHooks).expect("the run succeeds");
    sim
}

fn same_bits(a: &Simulation, b: &Simulation) {
    let (p, q) = (&a.particles, &b.particles);
    assert_eq!(p.n_local(), q.n_local());
    for i in 0..p.n_local() {
        assert_eq!(p.id[i], q.id[i]);
        assert_eq!(p.x[i], q.x[i], "x of particle {}", p.id[i]);
        assert_eq!(p.v[i], q.v[i], "v of particle {}", p.id[i]);
        assert_eq!(p.rho[i].to_bits(), q.rho[i].to_bits());
    }
}

#[test]
fn lecture_case_bitwise() {
    let (a, _) = research::contact_angle(24, 0.5);
    let (b, _) = research::contact_angle(24, 0.5);
    same_bits(&run(a, false, 40), &run(b, true, 40));
}

#[test]
fn droplet_3d_bitwise() {
    let a = research::square_to_sphere(10, 3);
    let b = research::square_to_sphere(10, 3);
    same_bits(&run(a, false, 20), &run(b, true, 20));
}
