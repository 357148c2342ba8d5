//! Quick throughput probe:
//! `cargo run --release -p research --example throughput -- NX STEPS THREADS [SKIN_H] [ref|sphere]`
//! on the lecture's contact-angle case (case 2); `ref` selects the reference's surface stress
//! (`sph/surfacetension reference`) instead of the corrected default, `sphere` the 3-D
//! square_to_sphere case instead (with its own skin). The line ends with the peak resident
//! memory per particle and `state`, a fingerprint of the final state.
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let nx: usize = a.get(1).and_then(|s| s.parse().ok()).unwrap_or(121);
    let steps: u64 = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(200);
    let threads: usize = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(2);
    let skin: f64 = a.get(4).and_then(|s| s.parse().ok()).unwrap_or(0.1);
    let reference = a.get(5).is_some_and(|s| s == "ref");
    let sphere = a.get(5).is_some_and(|s| s == "sphere");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let mut sim = if sphere {
            research::square_to_sphere(nx, 3)
        } else {
            let (mut sim, _) = research::wetting(
                nx,
                &research::WettingCase {
                    reference,
                    ..Default::default()
                },
            );
            sim.neighbor.skin = Some(skin * 3.0 / nx as f64);
            sim
        };
        let r0 = sim.rebuilds;
        sim.run(10, &mut sph::NoHooks).unwrap();
        let t0 = sim.timings;
        let t = std::time::Instant::now();
        sim.run(steps, &mut sph::NoHooks).unwrap();
        let wall = t.elapsed().as_secs_f64();
        let n = sim.particles.n_local();
        let tm = sim.timings;
        // a fingerprint of the final state, to check that a change keeps the results' bits
        let check = (0..n).fold(0u64, |h, i| {
            let (x, v) = (sim.particles.x[i], sim.particles.v[i]);
            [x.x, x.y, x.z, v.x, v.y, v.z, sim.particles.rho[i]]
                .iter()
                .fold(h, |h, c| (h ^ c.to_bits()).wrapping_mul(0x100000001b3))
        });
        let bytes = peak_resident_bytes().map_or("?".into(), |b| format!("{:.0}", b as f64 / n as f64));
        println!(
            "nx {nx} N {n} threads {threads} skin {skin}h: {:.3e} particle-steps/s, {:.1} list neighbours, {} rebuilds | nb {:.3} halo {:.3} rho {:.3} col {:.3} prep {:.3} force {:.3} int {:.3} s | {bytes} B/particle peak | state {check:016x}",
            n as f64 * steps as f64 / wall,
            sim.neighbor_list().mean_neighbors(),
            sim.rebuilds - r0,
            tm.neighbor - t0.neighbor, tm.halo - t0.halo, tm.density - t0.density, tm.colour - t0.colour,
            tm.prepare - t0.prepare, tm.force - t0.force, tm.integrate - t0.integrate
        );
    });
}

/// The process's peak resident memory (`VmHWM` of /proc/self/status), where the system gives it.
fn peak_resident_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}
