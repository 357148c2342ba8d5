//! `meniscus bench CASE`: runs a named case for N steps and prints particle-steps/s,
//! neighbours per particle, threads and the time split.

use sph::NoHooks;
use std::time::Instant;

/// Arguments of `meniscus bench`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// `contact-angle` (the lecture's case, 2-D) or `square-to-sphere` (3-D).
    #[arg(default_value = "contact-angle")]
    case: String,
    /// Particles per unit length.
    #[arg(long, default_value_t = 121)]
    nx: usize,
    /// Steps to time (after 10 warm-up steps).
    #[arg(long, default_value_t = 300)]
    steps: u64,
    /// Threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
}

pub fn run(a: Args) -> Result<(), String> {
    let threads = a.threads.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    });
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| e.to_string())?;
    pool.install(|| {
        let mut sim = match a.case.as_str() {
            "contact-angle" => sph::cases::contact_angle(a.nx, 0.5).0,
            "square-to-sphere" => sph::cases::square_to_sphere(a.nx, 3),
            other => return Err(format!("unknown case '{other}' (contact-angle, square-to-sphere)")),
        };
        sim.run(10, &mut NoHooks).map_err(|e| e.to_string())?;
        let (t0, r0) = (sim.timings, sim.rebuilds);
        let start = Instant::now();
        sim.run(a.steps, &mut NoHooks).map_err(|e| e.to_string())?;
        let wall = start.elapsed().as_secs_f64();
        let n = sim.particles.n_local();
        let t = sim.timings;
        println!(
            "case {} nx {} dimension {}: {n} particles, {} steps, {threads} threads",
            a.case, a.nx, sim.domain.dim, a.steps
        );
        println!(
            "{:.3e} particle-steps/s ({:.3} s), {:.1} neighbours per particle in the lists, {} rebuilds",
            n as f64 * a.steps as f64 / wall,
            wall,
            sim.neighbor_list().mean_neighbors(),
            sim.rebuilds - r0
        );
        println!(
            "time split (s): neighbour search {:.3}, halo {:.3}, density {:.3}, colour gradient {:.3}, eos {:.3}, forces {:.3}, integration {:.3}, output {:.3}",
            t.neighbor - t0.neighbor,
            t.halo - t0.halo,
            t.density - t0.density,
            t.colour - t0.colour,
            t.prepare - t0.prepare,
            t.force - t0.force,
            t.integrate - t0.integrate,
            t.output - t0.output
        );
        Ok(())
    })
}
