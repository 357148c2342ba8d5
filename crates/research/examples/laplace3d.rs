//! Static spherical droplet in 3-D: pressure jump against 2σ/R at a chosen resolution.
//! `cargo run --release -p research --example laplace3d -- NX [T_END]`
use sph::lattice::{Lattice, LatticeStyle};
use sph::*;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let nx: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(20);
    let t_end: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(0.3);
    let cube = args.get(3).map(|s| s == "cube").unwrap_or(false);
    let eta: f64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(0.05);
    let l = 0.8;
    let dx = l / nx as f64;
    let h = 3.0 * dx;
    let r0 = 0.25;
    let alpha = 0.2;
    let domain = Domain::new(3, DVec3::ZERO, DVec3::splat(l), [Boundary::Periodic; 3]);
    let mut sim = Simulation::new(domain, 2, false).unwrap();
    let mut lat = Lattice::new(LatticeStyle::Sc, dx, false, 3);
    lat.origin = [0.5; 3];
    let c = DVec3::splat(l / 2.0);
    for x in lat.points(DVec3::ZERO, DVec3::splat(l), 3, [false; 3]) {
        let d = x - c;
        let inside = if cube {
            d.abs().max_element() < 0.2
        } else {
            d.length() < r0
        };
        let kind = if inside { 2 } else { 1 };
        let mut p = ParticleInit::new(x, kind, 0);
        p.rho = 1.0;
        p.mass = dx.powi(3);
        sim.add_particle(p).unwrap();
    }
    let n2 = sim.particles.kind.iter().filter(|&&k| k == 2).count();
    let r0 = if cube {
        (3.0 * n2 as f64 * dx.powi(3) / (4.0 * std::f64::consts::PI)).cbrt()
    } else {
        r0
    };
    let ph = research::Phase {
        rho0: 1.0,
        c0: 10.0,
        eta,
        gamma: 1.0,
        pb: 0.0,
    };
    let a = vec![vec![0.0; 3], vec![0.0, 0.0, alpha], vec![0.0, alpha, 0.0]];
    research::multiphase_stack(&mut sim, h, &[ph, ph], &a);
    sim.add_fix(NamedFix {
        id: "i".into(),
        group: 1,
        fix: Fix::Meso,
    });
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, 1.0, eta),
        timestep::capillary(dx, 1.0, alpha),
        timestep::acoustic(dx, 10.0),
    ]);
    let n = (t_end / sim.dt).round() as u64;
    let t0 = std::time::Instant::now();
    struct Avg {
        c: DVec3,
        r0: f64,
        h: f64,
        half: u64,
        sum: f64,
        k: f64,
    }
    /// Mean pressure p = c²ρ (c = 10) of the particles whose distance r from the centre
    /// satisfies `sel(r)`, and their number.
    fn mean_p(sim: &Simulation, c: DVec3, sel: impl Fn(f64) -> bool) -> (f64, f64) {
        let p = &sim.particles;
        let (mut s, mut n) = (0.0, 0.0);
        for i in 0..p.n_local() {
            if sel((p.x[i] - c).length()) {
                s += 100.0 * p.rho[i];
                n += 1.0;
            }
        }
        (s / n, n)
    }
    impl Hooks for Avg {
        fn eval(&mut self, _: FieldId, _: &View, _: &mut [f64]) -> std::result::Result<(), String> {
            Err("none".into())
        }
        fn end_of_step(&mut self, sim: &Simulation) -> sph::Result<Control> {
            let (r0, h) = (self.r0, self.h);
            let (pin, nin) = mean_p(sim, self.c, |r| r < r0 - h);
            let (pout, _) = mean_p(sim, self.c, |r| r > r0 + h);
            if sim.step > self.half {
                self.sum += pin - pout;
                self.k += 1.0;
            }
            if sim.step.is_multiple_of(100) {
                let (pfar, nfar) = mean_p(sim, self.c, |r| r > r0 + 2.0 * h);
                eprintln!(
                    "t {:.3} dp(R±h) {:.4} dp(out R+2h) {:.4} (inside n={nin}, far n={nfar})",
                    sim.time,
                    pin - pout,
                    pin - pfar
                );
            }
            Ok(Control::Continue)
        }
    }
    let mut avg = Avg {
        c,
        r0,
        h,
        half: n / 2,
        sum: 0.0,
        k: 0.0,
    };
    sim.run(n, &mut avg).unwrap();
    let wall = t0.elapsed().as_secs_f64();
    let p = &sim.particles;
    let dp = avg.sum / avg.k;
    let exact = 2.0 * alpha / r0;
    println!("nx {nx} R/dx {:.1} N {} steps {n}: dp {dp:.4} exact {exact:.4} err {:.2}% | {:.3e} particle-steps/s, {:.1} neighbours",
        r0 / dx, p.n_local(), 100.0 * (dp - exact) / exact, p.n_local() as f64 * n as f64 / wall, sim.neighbor_list().mean_neighbors());
}
