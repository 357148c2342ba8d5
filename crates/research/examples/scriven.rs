//! Resolution study of bubble growth in superheated liquid (research::scriven, the 2-D
//! equal-density Scriven problem): Ja = 0.5, the bubble grows from R = 0.5 to 1 (α = 1),
//! `fix phase_change ... model enthalpy`. Prints, per resolution, the largest radius error
//! over 50 samples and the liquid temperature error at the end; with `latent` as the first
//! argument the same for `model latent` (the interface not held at saturation).
//! `cargo run --release -p research --example scriven -- [latent] [N...]` (N: spacings per
//! final radius; default 10 20 40). `series` as the first argument prints R(t) (t, R, exact)
//! for the first N instead.
use research::scriven::Scriven;
use sph::fixes::phase_change::Model;

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let mut model = Model::Enthalpy;
    let mut series = false;
    let env = |k: &str, d: f64| {
        std::env::var(k)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(d)
    };
    let (d0, reach) = (env("D0", 0.0), env("REACH", 1.5));
    while let Some(a) = args.first().cloned() {
        match a.as_str() {
            "latent" => model = Model::Latent,
            "series" => series = true,
            _ => break,
        }
        args.remove(0);
    }
    let mut ns: Vec<u32> = args.iter().filter_map(|a| a.parse().ok()).collect();
    if ns.is_empty() {
        ns = vec![10, 20, 40];
    }
    let case = |n: u32| Scriven {
        ja: 0.5,
        dx: 1.0 / n as f64,
        r0: 0.5,
        r1: 1.0,
        model,
        capillary: d0 / n as f64,
        reach,
    };
    if let Ok(path) = std::env::var("DUMP") {
        // the particles at the end: x y type T
        let c = case(ns[0]);
        let mut sim = c.build();
        let steps = ((c.time_of(1.0) - c.time_of(c.r0)) / sim.dt).round() as u64;
        sim.setup(&mut sph::NoHooks).unwrap();
        for _ in 0..steps {
            sim.step(&mut sph::NoHooks).unwrap();
        }
        let p = &sim.particles;
        let mut out = String::new();
        for i in 0..p.n_local() {
            let (x, k, t) = (p.x[i], p.kind[i], p.e[i] / p.cv[i]);
            out += &format!("{} {} {k} {t}\n", x.x, x.y);
        }
        std::fs::write(path, out).unwrap();
        return;
    }
    if series {
        let r = case(ns[0]).run(50);
        println!("# t R R_exact");
        for (t, m, e) in r.series {
            println!("{t:.6} {m:.6} {e:.6}");
        }
        return;
    }
    println!("| R_end/dx | particles | seed R₀/dx | steps | R(t_end) | exact | max R error | max T error / ΔT | time (s) |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for n in ns {
        let c = case(n);
        let t = std::time::Instant::now();
        let r = c.run(50);
        println!(
            "| {n} | {} | {:.2} | {} | {:.4} | {:.4} | {:.2} % | {:.2} % | {:.1} |",
            r.particles,
            r.seed_radius / c.dx,
            r.steps,
            r.radius,
            r.exact,
            100.0 * r.radius_error,
            100.0 * r.profile_error,
            t.elapsed().as_secs_f64()
        );
    }
}
