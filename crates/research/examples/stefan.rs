//! Resolution study of the 1-D Stefan problem (research::stefan): St = 0.5, δ₀ = 0.2, run for
//! 0.5 time units (the front grows from 0.2 to about 0.69), `fix phase_change ... model
//! latent`. Prints, per resolution, the largest front error over 50 samples and the largest
//! vapour temperature error at the end.
//! `cargo run --release -p research --example stefan -- [N...]` (default 20 40 80 particles
//! per unit length).
use research::stefan::Stefan;

fn main() {
    let mut ns: Vec<u32> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    if ns.is_empty() {
        ns = vec![20, 40, 80];
    }
    println!("| 1/dx | particles | steps | δ(t_end) | exact | max front error | max T error / ΔT | time (s) |");
    println!("|---|---|---|---|---|---|---|---|");
    for n in ns {
        let case = Stefan {
            st: 0.5,
            dx: 1.0 / n as f64,
            delta0: 0.2,
            span: 0.5,
        };
        let t = std::time::Instant::now();
        let r = case.run(50);
        println!(
            "| {n} | {} | {} | {:.4} | {:.4} | {:.2} % | {:.2} % | {:.1} |",
            r.particles,
            r.steps,
            r.front,
            r.exact,
            100.0 * r.front_error,
            100.0 * r.profile_error,
            t.elapsed().as_secs_f64()
        );
    }
}
