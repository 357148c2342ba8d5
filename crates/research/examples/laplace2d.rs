//! Static circular droplet in 2-D: the pressure jump against Laplace's σ/R and the spurious
//! speed, for either surface stress, at a chosen resolution.
//!
//! `cargo run --release -p research --example laplace2d -- [key=value ...]` with
//! `nx=60 r=0.25 t=0.3 form=corr|ref eta=0.05 c=10`: a periodic unit square (dx = 1/nx), a disc
//! of phase 2 of radius r in phase 1, ρ = 1 and η in both, σ = 1, h = 3dx. Δp is the mean
//! pressure inside r < R − 2h minus that outside r > R + 2h, averaged over the second half of
//! the run; u_max the largest speed over that half.
use research::{multiphase_stack_with, Phase};
use sph::lattice::{Lattice, LatticeStyle};
use sph::*;
use std::collections::HashMap;

fn main() {
    let kv: HashMap<String, String> = std::env::args()
        .skip(1)
        .filter_map(|a| {
            a.split_once('=')
                .map(|(k, v)| (k.to_string(), v.to_string()))
        })
        .collect();
    let get = |k: &str, d: f64| kv.get(k).and_then(|v| v.parse().ok()).unwrap_or(d);
    let nx = get("nx", 60.0) as usize;
    let r0 = get("r", 0.25);
    let t_end = get("t", 0.3);
    let eta = get("eta", 0.05);
    let c0 = get("c", 10.0);
    let reference = kv.get("form").map(String::as_str) == Some("ref");
    let dx = 1.0 / nx as f64;
    let h = get("hf", 3.0) * dx;
    let alpha = 1.0;
    let domain = Domain::new(
        2,
        DVec3::ZERO,
        DVec3::new(1.0, 1.0, dx),
        [Boundary::Periodic; 3],
    );
    let mut sim = Simulation::new(domain, 2, false).unwrap();
    let mut lat = Lattice::new(LatticeStyle::Sq, dx, false, 2);
    lat.origin = [0.5; 3];
    let c = DVec3::new(0.5, 0.5, 0.0);
    for x in lat.points(DVec3::ZERO, DVec3::new(1.0, 1.0, dx), 2, [false; 3]) {
        let kind = if (x - c).length() < r0 { 2 } else { 1 };
        let mut p = ParticleInit::new(x, kind, 0);
        p.rho = 1.0;
        p.mass = dx * dx;
        sim.add_particle(p).unwrap();
    }
    let ph = Phase {
        rho0: 1.0,
        c0,
        eta,
        gamma: 1.0,
        pb: 0.0,
    };
    let a = vec![vec![0.0; 3], vec![0.0, 0.0, alpha], vec![0.0, alpha, 0.0]];
    let surface = if reference {
        StyleKind::SurfaceTensionReference
    } else {
        StyleKind::SurfaceTension
    };
    multiphase_stack_with(&mut sim, h, &[ph, ph], &a, surface, false);
    sim.add_fix(NamedFix {
        id: "i".into(),
        group: 1,
        fix: Fix::Meso,
    });
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, 1.0, eta),
        timestep::capillary(dx, 1.0, alpha),
        timestep::acoustic(dx, c0),
    ]);
    if kv.contains_key("probe") {
        // Σ f·r̂ of the set-up force over all particles: for a purely tangential stress the
        // continuum gives ∫∇·Π·r̂ dA = −2πσ∫|∇C|dr = −2πσ at any radius
        sim.setup(&mut NoHooks).unwrap();
        let p = &sim.particles;
        let (mut fr, mut fin) = (0.0, 0.0);
        for i in 0..p.n_local() {
            let d = p.x[i] - c;
            let fr_i = p.f[i].dot(d / d.length());
            fr += fr_i;
            if p.kind[i] == 2 {
                fin += fr_i;
            }
        }
        println!(
            "probe form {} R/dx {:.1}: Σ f·r̂ / 2πσ = {:.5} (drop particles {:.5})",
            if reference { "ref" } else { "corr" },
            r0 / dx,
            fr / (2.0 * std::f64::consts::PI * alpha),
            fin / (2.0 * std::f64::consts::PI * alpha)
        );
        return;
    }
    let n = (t_end / sim.dt).round() as u64;
    struct Avg {
        c: DVec3,
        r0: f64,
        h: f64,
        c2: f64,
        half: u64,
        sum: f64,
        k: f64,
        umax: f64,
        rsum: f64,
    }
    fn mean_p(sim: &Simulation, c: DVec3, c2: f64, sel: impl Fn(f64) -> bool) -> f64 {
        let p = &sim.particles;
        let (mut s, mut n) = (0.0, 0.0);
        for i in 0..p.n_local() {
            if sel((p.x[i] - c).length()) {
                s += c2 * p.rho[i];
                n += 1.0;
            }
        }
        s / n
    }
    impl Hooks for Avg {
        fn eval(&mut self, _: FieldId, _: &View, _: &mut [f64]) -> std::result::Result<(), String> {
            Err("none".into())
        }
        fn end_of_step(&mut self, sim: &Simulation) -> sph::Result<Control> {
            if sim.step > self.half {
                let (r0, h) = (self.r0, self.h);
                let pin = mean_p(sim, self.c, self.c2, |r| r < r0 - 2.0 * h);
                let pout = mean_p(sim, self.c, self.c2, |r| r > r0 + 2.0 * h);
                self.sum += pin - pout;
                self.k += 1.0;
                let p = &sim.particles;
                // the droplet's radius from its particles' volumes m/ρ: it is compressed by
                // Δp/c², so the law's R is not the initial one
                let a: f64 = (0..p.n_local())
                    .filter(|&i| p.kind[i] == 2)
                    .map(|i| p.mass[i] / p.rho[i])
                    .sum();
                self.rsum += (a / std::f64::consts::PI).sqrt();
                for i in 0..p.n_local() {
                    self.umax = self.umax.max(p.v[i].length());
                }
            }
            Ok(Control::Continue)
        }
    }
    let mut avg = Avg {
        c,
        r0,
        h,
        c2: c0 * c0,
        half: n / 2,
        sum: 0.0,
        k: 0.0,
        umax: 0.0,
        rsum: 0.0,
    };
    sim.run(n, &mut avg).unwrap();
    let dp = avg.sum / avg.k;
    let r = avg.rsum / avg.k;
    let exact = alpha / r;
    println!(
        "form {} c {c0} R/dx {:.1} steps {n}: R {r:.5} dp {dp:.5} σ/R {exact:.5} err {:+.3}% (against σ/R0 {:+.3}%) umax {:.3e} Ca {:.2e}",
        if reference { "ref" } else { "corr" },
        r / dx,
        100.0 * (dp - exact) / exact,
        100.0 * (dp * r0 / alpha - 1.0),
        avg.umax,
        eta * avg.umax / alpha
    );
}
