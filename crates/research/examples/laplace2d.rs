//! Static circular droplet in 2-D: the pressure jump against Laplace's σ/R and the spurious
//! speed, for either surface stress, at a chosen resolution.
//!
//! `cargo run --release -p research --example laplace2d -- [key=value ...]` with
//! `nx=60 r=0.25 t=0.3 form=corr|ref eta=0.05 c=10 pb=0 hf=3`: a periodic unit square (dx = 1/nx),
//! a disc of phase 2 of radius r in phase 1, ρ = 1 and η in both, p = c²(ρ − p_b), σ = 1,
//! h = hf·dx. Δp is the
//! mean pressure inside r < R − 2h minus that outside r > R + 2h, averaged over the second half
//! of the run, against σ/R with R from the droplet's particle volumes (it is compressed by
//! Δp/c²); u_max the largest speed over that half.
//!
//! The run ends with the force probe: the surface force alone and the pressure force alone,
//! evaluated on the final positions at rest, as Σ_i f_i·r̂_i/2π. For a purely tangential
//! stress the continuum gives −σ at any radius; a pressure jump Δp at radius R gives R·Δp.
//! `probe=1` evaluates them on the initial lattice instead and exits (`pstep=P` then gives the
//! droplet's particles the mass of a pressure P above the outside's).
//!
//! `transport=P` advects the particles with the transport velocity of a background pressure
//! P (`fix meso transport P`, sph::fixes::transport; `stress=0` leaves its extra stress out);
//! it is meant with `pb=1`, no background in the momentum equation. `general=1` runs the
//! general passes (which the transport velocity needs) without it, for a fair comparison.
use research::{multiphase_stack_with, Phase};
use sph::lattice::{Lattice, LatticeStyle};
use sph::*;
use std::f64::consts::PI;

mod common;

#[derive(Clone, Copy)]
struct Setup {
    nx: usize,
    r0: f64,
    alpha: f64,
    ph: Phase,
    hf: f64,
    reference: bool,
    pstep: f64,
    transport: Option<Transport>,
}

fn build(s: &Setup) -> Simulation {
    let dx = 1.0 / s.nx as f64;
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
    let c2 = s.ph.c0 * s.ph.c0;
    for x in lat.points(DVec3::ZERO, DVec3::new(1.0, 1.0, dx), 2, [false; 3]) {
        let kind = if (x - c).length() < s.r0 { 2 } else { 1 };
        let mut p = ParticleInit::new(x, kind, 0);
        p.rho = 1.0;
        p.mass = dx * dx * if kind == 2 { 1.0 + s.pstep / c2 } else { 1.0 };
        sim.add_particle(p).unwrap();
    }
    let a = vec![
        vec![0.0; 3],
        vec![0.0, 0.0, s.alpha],
        vec![0.0, s.alpha, 0.0],
    ];
    let surface = if s.reference {
        StyleKind::SurfaceTensionReference
    } else {
        StyleKind::SurfaceTension
    };
    multiphase_stack_with(&mut sim, s.hf * dx, &[s.ph, s.ph], &a, surface, false);
    sim.add_fix(NamedFix {
        id: "i".into(),
        group: 1,
        fix: s.transport.map_or(Fix::Meso, Fix::MesoTransport),
    });
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, 1.0, s.ph.eta),
        timestep::capillary(dx, 1.0, s.alpha),
        timestep::acoustic(dx, s.ph.c0),
    ]);
    sim
}

/// Σ f·r̂/2π about the box centre, over all particles and over the droplet's.
fn radial_force(sim: &Simulation) -> (f64, f64) {
    let p = &sim.particles;
    let c = DVec3::new(0.5, 0.5, 0.0);
    let (mut all, mut drop) = (0.0, 0.0);
    for i in 0..p.n_local() {
        let d = p.x[i] - c;
        let fr = p.f[i].dot(d / d.length()) / (2.0 * PI);
        all += fr;
        if p.kind[i] == 2 {
            drop += fr;
        }
    }
    (all, drop)
}

/// The droplet's radius from its particles' volumes m/ρ.
fn volume_radius(sim: &Simulation) -> f64 {
    let p = &sim.particles;
    let a: f64 = (0..p.n_local())
        .filter(|&i| p.kind[i] == 2)
        .map(|i| p.mass[i] / p.rho[i])
        .sum();
    (a / PI).sqrt()
}

/// The surface force alone (sound speed ~0) and the pressure force alone (σ = 0) on `sim`'s
/// positions at rest.
fn probe(sim: &Simulation, s: &Setup) -> ((f64, f64), (f64, f64)) {
    let mut only_surface = *s;
    only_surface.ph.c0 = 1e-9;
    only_surface.ph.eta = 0.0;
    let mut only_pressure = *s;
    only_pressure.alpha = 0.0;
    only_pressure.ph.eta = 0.0;
    let mut out = [(0.0, 0.0); 2];
    for (k, set) in [only_surface, only_pressure].iter().enumerate() {
        let mut q = build(set);
        common::set_up_probe(&mut q, sim, true);
        out[k] = radial_force(&q);
    }
    (out[0], out[1])
}

fn main() {
    let kv = common::Args::from_env();
    let num = |k: &str, d: f64| kv.num(k, d);
    let s = Setup {
        nx: num("nx", 60.0) as usize,
        r0: num("r", 0.25),
        alpha: num("alpha", 1.0),
        ph: Phase {
            rho0: 1.0,
            c0: num("c", 10.0),
            eta: num("eta", 0.05),
            gamma: 1.0,
            pb: num("pb", 0.0),
        },
        hf: num("hf", 3.0),
        reference: kv.get("form").map(String::as_str) == Some("ref"),
        pstep: num("pstep", 0.0),
        transport: kv.has("transport").then(|| Transport {
            p_bg: num("transport", 0.0),
            stress: num("stress", 1.0) != 0.0,
        }),
    };
    let form = if s.reference { "ref" } else { "corr" };
    let dx = 1.0 / s.nx as f64;
    let mut sim = build(&s);
    sim.fused_enabled = !kv.has("general");
    if kv.has("probe") {
        sim.setup(&mut NoHooks).unwrap();
        let (all, drop) = radial_force(&sim);
        let r = volume_radius(&sim);
        println!(
            "set-up probe form {form} R/dx {:.1}: Σ f·r̂/2π {all:.5} (droplet {drop:.5}); σ_eff = −that + R·Δp = {:.5}",
            r / dx,
            -all + r * s.pstep
        );
        return;
    }
    let n = (num("t", 0.3) / sim.dt).round() as u64;
    let h = s.hf * dx;
    let c = DVec3::new(0.5, 0.5, 0.0);
    let c2 = s.ph.c0 * s.ph.c0;
    let mean_p = |sim: &Simulation, sel: &dyn Fn(f64) -> bool| {
        let p = &sim.particles;
        let (mut sum, mut k) = (0.0, 0.0);
        for i in 0..p.n_local() {
            if sel((p.x[i] - c).length()) {
                sum += c2 * (p.rho[i] - s.ph.pb);
                k += 1.0;
            }
        }
        sum / k
    };
    let (mut dp, mut rsum, mut k, mut umax) = (0.0, 0.0, 0.0, 0.0f64);
    common::in_chunks(&mut sim, n, 1, |sim| {
        if sim.step > n / 2 {
            let r0 = s.r0;
            dp += mean_p(sim, &|r| r < r0 - 2.0 * h) - mean_p(sim, &|r| r > r0 + 2.0 * h);
            rsum += volume_radius(sim);
            k += 1.0;
            let p = &sim.particles;
            for i in 0..p.n_local() {
                umax = umax.max(p.v[i].length());
            }
        }
    });
    let (dp, r) = (dp / k, rsum / k);
    let exact = s.alpha / r;
    let ((st, st_drop), (pr, pr_drop)) = probe(&sim, &s);
    let (total, _) = radial_force(&sim);
    println!(
        "form {form} c {} pb {}{} R/dx {:.1} steps {n}: R {r:.5} dp {dp:.5} σ/R {exact:.5} err {:+.3}% (against σ/R0 {:+.3}%) umax {:.3e} Ca {:.2e}",
        s.ph.c0,
        s.ph.pb,
        s.transport.map_or(String::new(), |t| format!(
            " transport {} stress {}",
            t.p_bg, t.stress
        )),
        r / dx,
        100.0 * (dp - exact) / exact,
        100.0 * (dp * s.r0 / s.alpha - 1.0),
        umax,
        s.ph.eta * umax / s.alpha
    );
    println!(
        "  final-state probe: surface Σ f·r̂/2π {st:.5} (droplet {st_drop:.5}), pressure {pr:.5} (droplet {pr_drop:.5}) = R·Δp_eff with Δp_eff {:.5}; the last step's whole force {total:.5}",
        pr / r
    );
}
