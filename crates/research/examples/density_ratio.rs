//! Static 2-D droplets (heavy inside) and bubbles (light inside) at density ratios up to 1000:
//! the Laplace jump against σ/R and the stability to t = 2 (research::RatioCase, whose doc
//! gives the set-up and its sources).
//!
//! `cargo run --release -p research --example density_ratio -- [key=value ...]` with
//! `nx=48 ratio=10 bubble=0 t=2 c=10 cexp=0.5 etaexp=1 eta=0.05 rest=1 hf=3 form=corr|ref`;
//! `ratio=10,100,1000` and `bubble=0,1` run each combination. Δp is the mean pressure inside
//! r < R − 2h minus outside r > R + 2h over the second half of the run, against σ/R with R from
//! the inner phase's particle volumes; u_max the largest speed of each phase; strays the most
//! inner particles found beyond R + 2h (0: one piece, no mixing).
use research::{run_static, RatioCase};

mod common;

fn list(kv: &common::Args, key: &str, default: &str) -> Vec<f64> {
    kv.get(key)
        .map_or(default, String::as_str)
        .split(',')
        .map(|w| w.parse().expect("a number"))
        .collect()
}

fn main() {
    let kv = common::Args::from_env();
    let t = kv.num("t", 2.0);
    for ratio in list(&kv, "ratio", "10") {
        for bubble in list(&kv, "bubble", "0") {
            let mut case = RatioCase::new(kv.num("nx", 48.0) as usize, ratio, bubble != 0.0);
            case.c_heavy = kv.num("c", case.c_heavy);
            case.c_exp = kv.num("cexp", case.c_exp);
            case.eta_heavy = kv.num("eta", case.eta_heavy);
            case.eta_exp = kv.num("etaexp", case.eta_exp);
            case.rest = kv.num("rest", case.rest);
            case.hf = kv.num("hf", case.hf);
            case.reference = kv.get("form").map(String::as_str) == Some("ref");
            let clock = std::time::Instant::now();
            let r = run_static(&case, t, kv.num("samples", 40.0) as u64);
            let ph = case.phases();
            println!(
                "{} ratio {ratio} nx {} c {:.1}/{:.1} rest {} t {t} steps {} dt {:.3e}: R {:.5} dp {:.5} σ/R {:.5} err {:+.2}% u_max heavy {:.3} light {:.3} strays {} finite {} ({:.0} s)",
                if case.bubble { "bubble" } else { "droplet" },
                case.nx,
                ph[0].c0,
                ph[1].c0,
                case.rest,
                r.steps,
                case.dt(),
                r.radius,
                r.dp,
                case.sigma / r.radius,
                100.0 * r.err,
                r.u_heavy,
                r.u_light,
                r.strays,
                r.finite,
                clock.elapsed().as_secs_f64()
            );
        }
    }
}
