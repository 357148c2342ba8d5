//! Resolution study of bubble growth in superheated liquid (research::scriven, the 2-D
//! equal-density Scriven problem): Ja = 0.5, the bubble grows from R = 0.5 to 1 (α = 1).
//! Prints, per resolution, the largest radius error over 50 samples and the liquid
//! temperature error at the end.
//! `cargo run --release -p research --example scriven -- [plain|latent] [series] [N...]`
//! (N: spacings per final radius; default 10 20 40). By default `model enthalpy capillary
//! 0.05dx front 0.17` with the cutoff 1.01dx (the regularised variant of docs/validation.md);
//! `plain`: `model enthalpy` alone with the cutoff 1.5dx; `latent`: `model latent`. `series`
//! prints R(t) (t, R, exact) for the first N instead. D0 (over dx), REACH (cutoff over dx) and
//! FRONT in the environment override the variant's parameters, for scans.
use research::scriven::Scriven;
use sph::fixes::phase_change::Model;

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let env = |k: &str, d: f64| {
        std::env::var(k)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(d)
    };
    let (mut model, mut d0, mut reach, mut front) = (Model::Enthalpy, 0.05, 1.01, 0.17);
    let mut series = false;
    while let Some(a) = args.first().cloned() {
        match a.as_str() {
            "latent" => (model, d0, reach, front) = (Model::Latent, 0.0, 1.5, 0.0),
            "plain" => (d0, reach, front) = (0.0, 1.5, 0.0),
            "series" => series = true,
            _ => break,
        }
        args.remove(0);
    }
    let (d0, reach, front) = (env("D0", d0), env("REACH", reach), env("FRONT", front));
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
        front,
    };
    if series {
        let r = case(ns[0]).run(50);
        println!("# t R R_exact");
        for (t, m, e) in r.series {
            println!("{t:.6} {m:.6} {e:.6}");
        }
        return;
    }
    println!("| R_end/dx | particles | seed R₀/dx | steps | R(t_end) | exact | max R error | max T error / ΔT | ring-mean T error / ΔT | time (s) |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for n in ns {
        let c = case(n);
        let t = std::time::Instant::now();
        let r = c.run(50);
        println!(
            "| {n} | {} | {:.2} | {} | {:.4} | {:.4} | {:.2} % | {:.2} % | {:.2} % | {:.1} |",
            r.particles,
            r.seed_radius / c.dx,
            r.steps,
            r.radius,
            r.exact,
            100.0 * r.radius_error,
            100.0 * r.profile_error,
            100.0 * r.ring_error,
            t.elapsed().as_secs_f64()
        );
    }
}
