//! Conservation laws and determinism of the multiphase stack.

mod common;
use common::*;
use sph::*;

/// A periodic box with a square droplet of a second, lighter phase (ρ ratio 2) and surface
/// tension, plus a small random velocity field (fixed seed).
fn two_phase_box(dim: usize, nx: usize) -> Simulation {
    let dx = 1.0 / nx as f64;
    let h = 3.0 * dx;
    let mut sim = lattice_box(dim, [1.0, 1.0, 1.0], dx, 2, [Boundary::Periodic; 3]);
    let mut s: u64 = 7;
    for i in 0..sim.particles.n_local() {
        let x = sim.particles.x[i];
        if (x.x - 0.5).abs() < 0.2
            && (x.y - 0.4).abs() < 0.15
            && (dim == 2 || (x.z - 0.5).abs() < 0.2)
        {
            sim.particles.kind[i] = 2;
        }
        let mut r = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        sim.particles.v[i] = DVec3::new(r(), r(), if dim == 3 { r() } else { 0.0 }) * 0.1;
    }
    let gas = Phase {
        rho0: 1.0,
        c0: 10.0,
        eta: 0.05,
        gamma: 1.0,
        pb: 0.0,
    };
    let drop = Phase {
        rho0: 2.0,
        c0: 10.0,
        eta: 0.1,
        gamma: 7.0,
        pb: 1.0,
    };
    let a = vec![vec![0.0; 3], vec![0.0, 0.0, 1.0], vec![0.0, 1.0, 0.0]];
    multiphase_stack(&mut sim, h, &[gas, drop], &a, true);
    set_phase_density(&mut sim, 1, 1.0, dx);
    set_phase_density(&mut sim, 2, 2.0, dx);
    integrate_all(&mut sim);
    sim.dt = 0.25
        * timestep::min_of(&[
            timestep::capillary(dx, 1.0, 1.0),
            timestep::acoustic(dx, 10.0),
        ]);
    sim
}

/// Law: with pairwise antisymmetric forces (f_ij = −f_ji for every term of the stack) the
/// total momentum Σ m v is constant, and the mass of each phase is constant (no particle is
/// created or lost, masses never change). Tolerance: round-off, 1e−13 of Σ m|v|, since each
/// step adds N·n_neighbours forces whose cancellation leaves ~ε relative error.
#[test]
fn momentum_and_mass_are_conserved() {
    for dim in [2, 3] {
        let mut sim = two_phase_box(dim, if dim == 2 { 40 } else { 12 });
        let mass_of = |s: &Simulation, k: u32| -> f64 {
            let p = &s.particles;
            (0..p.n_local())
                .filter(|&i| p.kind[i] == k)
                .map(|i| p.mass[i])
                .sum()
        };
        let (m1, m2) = (mass_of(&sim, 1), mass_of(&sim, 2));
        let p0 = momentum(&sim);
        let scale: f64 = (0..sim.particles.n_local())
            .map(|i| sim.particles.mass[i] * sim.particles.v[i].length())
            .sum();
        sim.run(60, &mut NoHooks).unwrap();
        let p1 = momentum(&sim);
        println!(
            "dim {dim}: |ΔP| = {:.3e} of Σm|v| = {scale:.3e}",
            (p1 - p0).length()
        );
        assert!(
            (p1 - p0).length() < 1e-13 * scale,
            "dim {dim}: ΔP = {:?}",
            p1 - p0
        );
        assert_eq!(mass_of(&sim, 1), m1);
        assert_eq!(mass_of(&sim, 2), m2);
    }
}

/// The state (id, position, velocity, density of every owned particle, by id) after `steps`
/// steps of the simulation `build` makes, run in a pool of `threads` threads.
fn state_on_threads(
    threads: usize,
    steps: u64,
    build: impl Fn() -> Simulation + Send + Sync,
) -> Vec<(u64, [f64; 3], [f64; 3], f64)> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let mut sim = build();
        sim.run(steps, &mut NoHooks).unwrap();
        let p = &sim.particles;
        let mut v: Vec<_> = (0..p.n_local())
            .map(|i| (p.id[i], p.x[i].to_array(), p.v[i].to_array(), p.rho[i]))
            .collect();
        v.sort_by_key(|t| t.0);
        v
    })
}

/// Whether `build` gives the same bits on 1, 2 and 3 threads.
fn same_on_1_2_3_threads(steps: u64, build: impl Fn() -> Simulation + Send + Sync) -> bool {
    let a = state_on_threads(1, steps, &build);
    a == state_on_threads(2, steps, &build) && a == state_on_threads(3, steps, &build)
}

/// Contract: the same input gives the same numbers, bit for bit, whatever the thread count
/// (every pass is a gather in a fixed neighbour order).
#[test]
fn results_do_not_depend_on_thread_count() {
    assert!(
        same_on_1_2_3_threads(40, || two_phase_box(2, 40)),
        "results differ between thread counts"
    );
}

/// The same contract in 3-D, and with particles that are never sorted by cell (the bands of
/// the fused passes then follow whatever order the particles have).
#[test]
fn three_d_and_unsorted_results_do_not_depend_on_thread_count() {
    for (dim, nx, sort_every) in [(3, 12, 1), (2, 40, 0)] {
        let build = || {
            let mut sim = two_phase_box(dim, nx);
            sim.neighbor.sort_every = sort_every;
            sim
        };
        assert!(
            same_on_1_2_3_threads(30, build),
            "dim {dim}, sort_every {sort_every}: results differ"
        );
    }
}

/// The fused multiphase passes and the general passes implement the same equations: after
/// 40 steps of the two-phase box the states agree to round-off amplification (1e−9 of the
/// box; the sums are reassociated differently, and 40 steps of a chaotic particle system
/// amplify ε ≈ 1e−16 by a few orders of magnitude).
#[test]
fn fused_passes_match_general_passes() {
    let run = |fused: bool| {
        let mut sim = two_phase_box(2, 40);
        sim.fused_enabled = fused;
        sim.run(40, &mut NoHooks).unwrap();
        let p = &sim.particles;
        let mut v: Vec<(u64, DVec3, f64)> = (0..p.n_local())
            .map(|i| (p.id[i], p.x[i], p.rho[i]))
            .collect();
        v.sort_by_key(|t| t.0);
        v
    };
    let a = run(true);
    let b = run(false);
    let mut worst: f64 = 0.0;
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.0, y.0);
        worst = worst.max((x.1 - y.1).length()).max((x.2 - y.2).abs());
    }
    println!("fused vs general: largest difference {worst:.2e}");
    assert!(worst < 1e-9);
}
