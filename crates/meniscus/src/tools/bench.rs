//! `meniscus bench CASE`: runs a named case for N steps and prints particle-steps/s,
//! neighbours per particle, threads and the time split; with `--scaling`, the thread scaling
//! and the machine's own ceiling measured side by side in one process.

use crate::warm::WarmRun;
use sph::{NoHooks, Simulation};
use std::time::Instant;

mod cases;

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
    /// Measure the scaling instead: alternate slices of `--slice` steps on 1 thread, on
    /// `--threads` threads and, for the machine's ceiling, two copies of the case stepping on
    /// 1 thread each at the same time; `--rounds` rounds of the three.
    #[arg(long)]
    scaling: bool,
    /// Steps per slice of `--scaling`.
    #[arg(long, default_value_t = 40)]
    slice: u64,
    /// Rounds of `--scaling`.
    #[arg(long, default_value_t = 15)]
    rounds: usize,
    /// With `--scaling`, print each round's four rates (particle-steps/s).
    #[arg(long)]
    per_round: bool,
}

pub fn run(a: Args) -> Result<(), String> {
    let threads = a.threads.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    });
    if a.scaling {
        return scaling(&a, threads);
    }
    let pool = pool(threads)?;
    pool.install(|| {
        let mut sim = build(&a)?;
        sim.run(10, &mut WarmRun::new()).map_err(|e| e.to_string())?;
        let (t0, r0) = (sim.timings, sim.rebuilds);
        let start = Instant::now();
        sim.run(a.steps, &mut WarmRun::new())
            .map_err(|e| e.to_string())?;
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

fn pool(threads: usize) -> Result<rayon::ThreadPool, String> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| e.to_string())
}

fn build(a: &Args) -> Result<Simulation, String> {
    // the cases' spacing is 1/nx
    if a.nx == 0 {
        return Err("--nx must be at least 1".into());
    }
    match a.case.as_str() {
        "contact-angle" => Ok(cases::contact_angle(a.nx)),
        "square-to-sphere" => Ok(cases::square_to_sphere(a.nx, 3)),
        other => Err(format!(
            "unknown case '{other}' (contact-angle, square-to-sphere)"
        )),
    }
}

/// Steps `sim` `n` times on `pool` (after its set-up) and returns the wall time.
fn slice(pool: &rayon::ThreadPool, sim: &mut Simulation, n: u64) -> Result<f64, String> {
    pool.install(|| {
        let warm = crate::warm::WarmPool::new();
        let t = Instant::now();
        for _ in 0..n {
            warm.arm();
            sim.step(&mut NoHooks).map_err(|e| e.to_string())?;
        }
        Ok(t.elapsed().as_secs_f64())
    })
}

/// The scaling, robust to a host whose speed changes from one second to the next: the
/// slices of one round follow each other within a fraction of a second, so a slow phase of
/// the host slows all three arms of a round alike, and the ratios are taken per round.
/// The two copies of the ceiling arm run the same case on 1 thread each, as two 1-thread
/// processes would (if each is X % slower than one alone, two threads can at best reach
/// 2(1 − X) times one thread on this machine at that time). Results do not depend on the
/// thread count, so alternating the pools changes no number of the run.
fn scaling(a: &Args, threads: usize) -> Result<(), String> {
    if threads < 2 {
        return Err("--scaling needs --threads of 2 or more".into());
    }
    if a.rounds == 0 || a.slice == 0 {
        return Err("--scaling needs --rounds and --slice of 1 or more".into());
    }
    let (one, other, many) = (pool(1)?, pool(1)?, pool(threads)?);
    let mut sim = build(a)?;
    let mut copy = build(a)?;
    for (p, s) in [(&one, &mut sim), (&other, &mut copy)] {
        p.install(|| s.setup(&mut NoHooks))
            .map_err(|e| e.to_string())?;
        slice(p, s, 10)?;
    }
    let n = sim.particles.n_local() as f64;
    let rate = |wall: f64| n * a.slice as f64 / wall;
    // per round: 1 thread alone, the two concurrent copies together, `threads` threads
    let mut rounds = Vec::with_capacity(a.rounds);
    for _ in 0..a.rounds {
        let r1 = rate(slice(&one, &mut sim, a.slice)?);
        let (ra, rb) = std::thread::scope(|sc| {
            let h = sc.spawn(|| slice(&other, &mut copy, a.slice));
            let ra = slice(&one, &mut sim, a.slice);
            let rb = h
                .join()
                .map_err(|_| "the second copy panicked".to_string())?;
            Ok::<_, String>((rate(ra?), rate(rb?)))
        })?;
        let rn = rate(slice(&many, &mut sim, a.slice)?);
        if a.per_round {
            println!(
                "round: 1 thread {r1:.3e}, copies {ra:.3e} + {rb:.3e}, {threads} threads {rn:.3e}"
            );
        }
        rounds.push([r1, ra + rb, rn]);
    }
    let column = |f: &dyn Fn(&[f64; 3]) -> f64| spread(rounds.iter().map(f).collect());
    println!(
        "case {} nx {} dimension {}: {n} particles, {:.1} neighbours per particle in the lists, {} rounds of {} steps per arm",
        a.case,
        a.nx,
        sim.domain.dim,
        sim.neighbor_list().mean_neighbors(),
        a.rounds,
        a.slice
    );
    println!(
        "median particle-steps/s: 1 thread {:.3e}, {threads} threads {:.3e}, two 1-thread copies at once {:.3e} (sum)",
        column(&|r| r[0]).0,
        column(&|r| r[2]).0,
        column(&|r| r[1]).0
    );
    let (s_med, s_lo, s_hi) = column(&|r| r[2] / r[0]);
    let (c_med, c_lo, c_hi) = column(&|r| r[1] / r[0]);
    // what the threads reach of what two independent copies reach in the same round
    let (e_med, e_lo, e_hi) = column(&|r| r[2] / r[1]);
    println!(
        "scaling {threads} t / 1 t per round: median {s_med:.3} (quartiles {s_lo:.3}–{s_hi:.3}); machine ceiling (two copies / one alone): median {c_med:.3} (quartiles {c_lo:.3}–{c_hi:.3})"
    );
    println!(
        "{threads} threads against the two copies together, per round: median {e_med:.3} (quartiles {e_lo:.3}–{e_hi:.3})"
    );
    Ok(())
}

/// Median and quartiles (nearest rank).
fn spread(mut v: Vec<f64>) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    let at = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
    (at(0.5), at(0.25), at(0.75))
}
