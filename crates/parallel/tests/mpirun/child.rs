//! One case on the processes of `mpirun`, compared on rank 0 with a run on one process.

use glam::DVec3;
use meniscus_mpi::mpi_transport::Mpi;
use meniscus_mpi::BrickHalo;
use sph::comm::Comm;
use sph::fixes::{Fix, NamedFix, Value};
use sph::lattice::{Lattice, LatticeStyle};
use sph::{timestep, Boundary, Domain, NoHooks, ParticleInit, Simulation};

/// Relative bound of every per-particle difference (module doc of the test).
const BOUND: f64 = 1e-12;

fn case(name: &str) -> Simulation {
    match name {
        "lecture" => research::contact_angle(24, 0.5).0,
        "droplet3d" => research::square_to_sphere(10, 3),
        "poiseuille" => poiseuille(20),
        _ => panic!("unknown case {name}"),
    }
}

/// examples/poiseuille: a periodic strip 2 L high with the body force +F in its lower half
/// and −F in its upper half (by group, fixed at the start), ρ = 1000, η = 10⁻³.
fn poiseuille(ny: usize) -> Simulation {
    let ly = 2.0e-3;
    let dx = ly / ny as f64;
    let (lo, hi) = (DVec3::new(0.0, 0.0, -1e-3), DVec3::new(8.0 * dx, ly, 1e-3));
    let domain = Domain::new(2, lo, hi, [Boundary::Periodic; 3]);
    let mut sim = Simulation::new(domain, 1, false).expect("valid box");
    let mut lat = Lattice::new(LatticeStyle::Sq, dx, false, 2);
    lat.origin = [0.5, 0.5, 0.0];
    let lower = sim.groups.find_or_create("lower").expect("group");
    let upper = sim.groups.find_or_create("upper").expect("group");
    for x in lat.points(lo, hi, 2, [false; 3]) {
        let mut p = ParticleInit::new(x, 1, 0);
        (p.rho, p.mass) = (1000.0, 1000.0 * dx * dx);
        sim.add_particle(p).expect("valid particle");
    }
    for i in 0..sim.particles.n_local() {
        sim.particles.mask[i] |= if sim.particles.x[i].y < 0.5 * ly {
            lower
        } else {
            upper
        };
    }
    let ph = research::Phase {
        rho0: 1000.0,
        c0: 1.25e-4,
        eta: 1.0e-3,
        gamma: 1.0,
        pb: 0.0,
    };
    research::multiphase_stack(&mut sim, 3.0 * dx, &[ph], &[vec![0.0; 2], vec![0.0; 2]]);
    let f = 1.0e-4 * 1000.0 * dx * dx;
    for (id, group, sign) in [("push_lo", lower, 1.0), ("push_hi", upper, -1.0)] {
        sim.add_fix(NamedFix {
            id: id.into(),
            group,
            fix: Fix::AddForce {
                f: [Value::Const(sign * f), Value::Const(0.0), Value::Const(0.0)],
                region: None,
            },
        });
    }
    sim.add_fix(NamedFix {
        id: "integrate".into(),
        group: 1,
        fix: Fix::Meso,
    });
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, 1000.0, 1.0e-3),
        timestep::acoustic(dx, 1.25e-4),
    ]);
    sim
}

/// id, x, v, ρ of the owned particles: 8 numbers each.
fn rows(sim: &Simulation) -> Vec<f64> {
    let p = &sim.particles;
    let mut out = Vec::with_capacity(8 * p.n_local());
    for i in 0..p.n_local() {
        out.push(p.id[i] as f64);
        out.extend_from_slice(&[p.x[i].x, p.x[i].y, p.x[i].z]);
        out.extend_from_slice(&[p.v[i].x, p.v[i].y, p.v[i].z, p.rho[i]]);
    }
    out
}

fn sorted(mut r: Vec<&[f64]>) -> Vec<&[f64]> {
    r.sort_by(|a, b| a[0].total_cmp(&b[0]));
    r
}

pub fn main(name: &str, steps: &str) -> i32 {
    let steps: u64 = steps.parse().expect("a step count");
    let (_universe, mpi) = Mpi::init().expect("MPI starts");
    let (rank, np) = (mpi.rank(), mpi.size());
    let reference = (rank == 0).then(|| {
        let mut s = case(name);
        s.run(steps, &mut NoHooks).expect("the serial run");
        rows(&s)
    });
    let mut sim = case(name);
    let halo = BrickHalo::new(mpi.duplicate(), [0; 3]);
    sim.set_halo(Box::new(halo));
    if let Err(e) = sim.run(steps, &mut NoHooks) {
        eprintln!("rank {rank}: {e}");
        return 1;
    }
    let all = sim.comm().all_gather(&rows(&sim));
    let Some(reference) = reference else {
        return 0;
    };
    let (a, b) = (
        sorted(all.chunks_exact(8).collect()),
        sorted(reference.chunks_exact(8).collect()),
    );
    if a.len() != b.len() {
        println!("{name} np {np}: {} particles, serial {}", a.len(), b.len());
        return 1;
    }
    let d = &sim.domain;
    let len = d.length().max_element();
    let vmax = b
        .iter()
        .map(|r| DVec3::new(r[4], r[5], r[6]).length())
        .fold(0.0, f64::max)
        .max(1e-300);
    let rho = b.iter().map(|r| r[7].abs()).fold(0.0, f64::max);
    let (mut dx, mut dv, mut drho, mut same) = (0.0f64, 0.0f64, 0.0f64, 0usize);
    for (p, q) in a.iter().zip(&b) {
        if p[0] != q[0] {
            println!("{name} np {np}: ids differ ({} vs {})", p[0], q[0]);
            return 1;
        }
        // positions compared as minimum images (a particle may have wrapped on one side)
        let sx = d.min_image(DVec3::new(p[1] - q[1], p[2] - q[2], p[3] - q[3]));
        dx = dx.max(sx.abs().max_element() / len);
        for k in 4..7 {
            dv = dv.max((p[k] - q[k]).abs() / vmax);
        }
        drho = drho.max((p[7] - q[7]).abs() / rho);
        same += p[1..]
            .iter()
            .zip(&q[1..])
            .all(|(u, w)| u.to_bits() == w.to_bits()) as usize;
    }
    let (bytes, messages) = sim.halo_traffic();
    let t = format!(
        "; rank 0 sent {:.0} halo bytes in {:.1} messages per step",
        bytes as f64 / steps as f64,
        messages as f64 / steps as f64
    );
    println!(
        "{name} np {np}: {} particles, {same} bitwise equal; max relative difference x {dx:.2e} v {dv:.2e} rho {drho:.2e}{t}",
        a.len()
    );
    (dx.max(dv).max(drho) > BOUND) as i32
}
