//! Conservation contracts on the research cases: the results of the lecture's contact-angle
//! case do not depend on the thread count.

use sph::*;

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

/// Contract: the same input gives the same numbers, bit for bit, whatever the thread count,
/// on the lecture's contact-angle case (walls, the per-interface stress and its contact-line
/// force, and the reference's stress with its colour pass), whose fused passes split each
/// pair's work between the two particles' sums.
#[test]
fn contact_angle_case_does_not_depend_on_thread_count() {
    for reference in [false, true] {
        let build = || {
            let case = research::WettingCase {
                reference,
                ..Default::default()
            };
            research::wetting(40, &case).0
        };
        assert!(
            same_on_1_2_3_threads(30, build),
            "reference {reference}: results differ"
        );
    }
}
