//! The mode-2 oscillation of a 2-D droplet against Lamb's period and the viscous normal mode
//! (research::oscillation, research::lamb).
//!
//! `cargo run --release -p research --example oscillation2d -- [key=value ...]` with
//! `nx=60 l=1 r=0.2 ratio=1 c=20 eta=0.02 u=0.4 eps=0 periods=3 form=corr|ref hf=3 pb=0
//! [transport=P stress=1] [trace=1]`: one line with the volume radius, the fitted period and
//! damping rate against Lamb's inviscid period and the viscous mode's, and the period from
//! the crossings; `trace=1` first prints t and D(t) at every step.
use research::oscillation::Oscillation;
use sph::Transport;

mod common;

fn main() {
    let kv = common::Args::from_env();
    let num = |k: &str, d: f64| kv.num(k, d);
    let base = Oscillation::default();
    let s = Oscillation {
        nx: num("nx", base.nx as f64) as usize,
        l: num("l", base.l),
        r0: num("r", base.r0),
        ratio: num("ratio", base.ratio),
        u: num("u", base.u),
        eps: num("eps", base.eps),
        hf: num("hf", base.hf),
        c0: num("c", base.c0),
        eta: num("eta", base.eta),
        pb: num("pb", base.pb),
        reference: kv.get("form").map(String::as_str) == Some("ref"),
        transport: kv.has("transport").then(|| Transport {
            p_bg: num("transport", 0.0),
            stress: num("stress", 1.0) != 0.0,
        }),
    };
    let m = s.run(num("periods", 3.0));
    if kv.has("trace") {
        for (t, d) in &m.trace {
            println!("{t:.6e} {d:.6e}");
        }
    }
    let dx = s.l / s.nx as f64;
    let pct = |a: f64, b: f64| 100.0 * (a / b - 1.0);
    println!(
        "form {} ratio {} c {} eta {} pb {}{} R/dx {:.1}: R {:.5} | fit period {:.5} γ {:.3} (misfit {:.3}) | Lamb {:.5}: {:+.2}% | viscous mode {:.5} γ {:.3}: period {:+.2}%, γ ×{:.2} | crossings {:.5}: {:+.2}% of the viscous mode",
        if s.reference { "ref" } else { "corr" },
        s.ratio,
        s.c0,
        s.eta,
        s.pb,
        s.transport.map_or(String::new(), |t| format!(" transport {} stress {}", t.p_bg, t.stress)),
        m.r / dx,
        m.r,
        m.period,
        m.gamma,
        m.misfit,
        m.lamb,
        pct(m.period, m.lamb),
        m.viscous,
        m.viscous_gamma,
        pct(m.period, m.viscous),
        m.gamma / m.viscous_gamma,
        m.period_crossings,
        pct(m.period_crossings, m.viscous),
    );
}
