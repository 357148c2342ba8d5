//! Spurious currents of a static droplet, free or on a wall, with an energy budget.
//!
//! `cargo run --release -p research --example spurious -- [key=value ...]` with `nx=60 t=1 r=0.25
//! alpha=1 eta=0.05 c=10 gamma=1 pb=0 samples=20 form=corr|ref|split budget=1 every=10`
//! (split: the corrected stress with the reference's isotropic part |g|I/d); `wall=θ`
//! puts a cap of angle θ (the angle as input, the cap's area that of the half-disc r = 0.1875)
//! on the lecture's wall (`research::wetting`) instead of the free droplet (`r`, `alpha`
//! then unused; `pb` and `gamma` still apply), and `profile=1` prints, for that wall case's
//! initial lattice, the discrete tension Σ dx|g| per particle row above the wall and exits.
//!
//! A 2-D periodic box of side 1 on a square lattice (dx = 1/nx), a disc of phase 2 of radius r
//! in phase 1, equal ρ = 1, c, η; h = 3dx; `fix meso`; the time step of the viscous,
//! capillary and acoustic limits (the Laplace test's set-up). The law: a circular droplet at
//! equilibrium is at rest (u = 0), so every speed is an error; Ca = η u_max/α.
//!
//! Per sample: u_max (and where the fastest particle sits: r − R in dx), u_rms, the kinetic
//! energy K = ½Σ m v², and with `budget=1` the power of each force on the current state,
//! `P = Σ_i f_i·v_i`: surface tension, viscosity and pressure (dK/dt = their sum). Each is
//! found by evaluating the forces of the same particle state three times (the full force
//! field, with α = 0 and with η = 0: the forces are linear in α and η), in a copy of the state
//! set up afresh (so ṽ = v there). A steady circulation in a viscous system needs a steady
//! power source: the work of each force over the second half of the run (powers evaluated
//! every `every` steps) says which force feeds it, and where ("near": within 2h of the free
//! interface, or within 3h of the wall surface). docs/wetting.md §6.1 has the numbers.

use research::{multiphase_stack, Phase};
use sph::lattice::{Lattice, LatticeStyle};
use sph::*;

mod common;

/// The free-droplet set-up.
#[derive(Clone, Copy)]
struct Setup {
    nx: usize,
    r: f64,
    alpha: f64,
    ph: Phase,
    reference: bool,
    /// The corrected stress with the reference's isotropic part |g|I/d (`form=split`).
    split: bool,
    /// The droplet on a wall (`research::wetting`, a cap at θ) instead of the free droplet.
    wall: Option<f64>,
}

fn domain() -> Domain {
    Domain::new(
        2,
        DVec3::new(0.0, 0.0, -1e-3),
        DVec3::new(1.0, 1.0, 1e-3),
        [Boundary::Periodic; 3],
    )
}

/// Installs the force field with tension `alpha` and viscosity `eta` (and the stress form).
fn physics(sim: &mut Simulation, s: &Setup, alpha: f64, eta: f64) {
    let dx = 1.0 / s.nx as f64;
    let ph = Phase { eta, ..s.ph };
    let a = vec![vec![0.0; 3], vec![0.0, 0.0, alpha], vec![0.0, alpha, 0.0]];
    if s.reference {
        research::multiphase_stack_with(
            sim,
            3.0 * dx,
            &[ph, ph],
            &a,
            StyleKind::SurfaceTensionReference,
            false,
        );
    } else {
        multiphase_stack(sim, 3.0 * dx, &[ph, ph], &a);
        if s.split {
            sim.forcefield
                .as_mut()
                .unwrap()
                .set_stress_form(StressForm {
                    full_isotropic: false,
                    ..StressForm::CORRECTED
                });
        }
    }
}

/// The wetting case of `wall=THETA` (a cap at θ on the lecture's wall, the angle as input)
/// with tension `alpha` (0: no surface tension at all).
fn wetting_case(s: &Setup, theta: f64, alpha: f64) -> research::WettingCase {
    research::WettingCase {
        wall: research::WallModel::Angle { theta, gd: alpha },
        reference: s.reference,
        c0: s.ph.c0,
        start_angle: Some(theta),
        ..Default::default()
    }
}

/// The simulation of `s` with tension `alpha` and viscosity `eta` (the time step of the
/// actual set-up).
fn build_with(s: &Setup, alpha: f64, eta: f64) -> Simulation {
    let Some(theta) = s.wall else {
        let mut sim = build(s);
        physics(&mut sim, s, alpha, eta);
        return sim;
    };
    let (mut sim, _) = research::wetting(s.nx, &wetting_case(s, theta, alpha));
    set_eos(&mut sim, s, eta);
    sim
}

/// The wall case's EOS and viscosity with `pb`, `gamma` of `s` and viscosity `eta` (the case
/// itself has γ = 1, p_b = 0).
fn set_eos(sim: &mut Simulation, s: &Setup, eta: f64) {
    if eta != 0.05 || s.ph.pb != 0.0 || s.ph.gamma != 1.0 {
        let h = 3.0 / s.nx as f64;
        let ff = sim.forcefield.as_mut().unwrap();
        for i in 1..=3 {
            for j in i..=3 {
                let c = Coeff::TaitWaterMultiphase {
                    rho0: 1.0,
                    c0: s.ph.c0,
                    eta,
                    gamma: s.ph.gamma,
                    h,
                    pb: s.ph.pb,
                };
                ff.set_coeff(StyleKind::TaitWaterMultiphase, i, j, c)
                    .unwrap();
            }
        }
    }
}

fn build(s: &Setup) -> Simulation {
    if let Some(theta) = s.wall {
        let mut sim = research::wetting(s.nx, &wetting_case(s, theta, s.alpha)).0;
        set_eos(&mut sim, s, s.ph.eta);
        return sim;
    }
    let dx = 1.0 / s.nx as f64;
    let mut sim = Simulation::new(domain(), 2, false).unwrap();
    let mut lat = Lattice::new(LatticeStyle::Sq, dx, false, 2);
    lat.origin = [0.5, 0.5, 0.0];
    let d = domain();
    let c = DVec3::new(0.5, 0.5, 0.0);
    for x in lat.points(d.lo, d.hi, 2, [false; 3]) {
        let kind = if (x - c).length() < s.r { 2 } else { 1 };
        let mut p = ParticleInit::new(x, kind, 0);
        p.rho = s.ph.rho0;
        p.mass = s.ph.rho0 * dx * dx;
        sim.add_particle(p).unwrap();
    }
    physics(&mut sim, s, s.alpha, s.ph.eta);
    sim.add_fix(NamedFix {
        id: "integrate".into(),
        group: 1,
        fix: Fix::Meso,
    });
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, s.ph.rho0, s.ph.eta),
        timestep::capillary(dx, s.ph.rho0, s.alpha),
        timestep::acoustic(dx, s.ph.c0),
    ]);
    sim
}

/// The forces on the owned particles of `sim`'s state under the physics with `alpha`, `eta`.
fn forces(sim: &Simulation, s: &Setup, alpha: f64, eta: f64) -> Vec<DVec3> {
    // a fresh set-up of the same particles (same ids), given the current state
    let mut probe = build_with(s, alpha, eta);
    let order = common::set_up_probe(&mut probe, sim, false);
    let mut f = vec![DVec3::ZERO; sim.particles.n_local()];
    for (k, &i) in order.iter().enumerate() {
        f[i] = probe.particles.f[k];
    }
    f
}

fn main() {
    let kv = common::Args::from_env();
    let num = |k: &str, d: f64| kv.num(k, d);
    let s = Setup {
        nx: num("nx", 60.0) as usize,
        r: num("r", 0.25),
        alpha: num("alpha", 1.0),
        ph: Phase {
            rho0: 1.0,
            c0: num("c", 10.0),
            eta: num("eta", 0.05),
            gamma: num("gamma", 1.0),
            pb: num("pb", 0.0),
        },
        reference: kv.get("form").map(String::as_str) == Some("ref"),
        split: kv.get("form").map(String::as_str) == Some("split"),
        wall: kv.has("wall").then(|| kv.num("wall", 90.0)),
    };
    let t_end = num("t", 1.0);
    let samples = num("samples", 20.0) as u64;
    let budget = num("budget", 0.0) != 0.0;
    // steps between power evaluations of the work integrals (second half of the run)
    let every = num("every", 10.0) as u64;
    let mut sim = build(&s);
    if kv.has("profile") && s.wall.is_some() {
        tension_profile(&sim, s.nx);
        return;
    }
    let n_steps = (t_end / sim.dt).round() as u64;
    let per = (n_steps / samples).max(1);
    let dx = 1.0 / s.nx as f64;
    let h = 3.0 * dx;
    println!(
        "{} nx={} r={} alpha={} eta={} c={} gamma={} pb={} form={} dt={:.3e} steps={n_steps}",
        match s.wall {
            Some(t) => format!("wall droplet theta={t}"),
            None => "free droplet".into(),
        },
        s.nx,
        s.r,
        s.alpha,
        s.ph.eta,
        s.ph.c0,
        s.ph.gamma,
        s.ph.pb,
        if s.reference {
            "ref"
        } else if s.split {
            "split"
        } else {
            "corr"
        },
        sim.dt
    );
    // "near": within 2h of the interface (free droplet) or within 3h of the wall surface
    let ylo = 3.0 * dx;
    let centre = DVec3::new(0.5, 0.5, 0.0);
    let near = |x: DVec3| match s.wall {
        Some(_) => x.y - ylo < 3.0 * h,
        None => ((x - centre).length() - s.r).abs() < 2.0 * h,
    };
    println!("     t    u_max  where      u_rms        K   | work since T/2: W_st (near)  W_visc (near)  W_p (near)");
    let mut late: Vec<[f64; 3]> = Vec::new();
    // work of surface tension, viscosity, pressure: [all, near]
    let mut work = [[0.0f64; 2]; 3];
    let mut k_half = f64::NAN;
    let t0 = std::time::Instant::now();
    let fluid = |p: &Particles, i: usize| s.wall.is_none() || p.kind[i] != 3;
    let mut done = 0;
    let mut next_sample = per;
    sim.run(0, &mut NoHooks).unwrap();
    while done < n_steps {
        let k = every.min(n_steps - done).min(next_sample - done);
        for _ in 0..k {
            sim.step(&mut NoHooks).unwrap();
        }
        done += k;
        let p = &sim.particles;
        let n = p.n_local();
        let late_half = 2 * done >= n_steps;
        if budget && late_half {
            let kin: f64 = (0..n)
                .map(|i| 0.5 * p.mass[i] * p.v[i].length_squared())
                .sum();
            if k_half.is_nan() {
                k_half = kin;
            } else {
                let all = forces(&sim, &s, s.alpha, s.ph.eta);
                let no_st = forces(&sim, &s, 0.0, s.ph.eta);
                let no_visc = forces(&sim, &s, s.alpha, 0.0);
                let dt = k as f64 * sim.dt;
                for i in (0..n).filter(|&i| fluid(p, i)) {
                    let (st, visc) = (all[i] - no_st[i], all[i] - no_visc[i]);
                    let pr = no_st[i] + no_visc[i] - all[i];
                    for (w, f) in work.iter_mut().zip([st, visc, pr]) {
                        let pw = f.dot(p.v[i]) * dt;
                        w[0] += pw;
                        if near(p.x[i]) {
                            w[1] += pw;
                        }
                    }
                }
            }
        }
        if done == next_sample || done == n_steps {
            next_sample += per;
            let ids: Vec<usize> = (0..n).filter(|&i| fluid(p, i)).collect();
            let common::FluidSpeeds {
                imax, umax, urms, ..
            } = common::fluid_speeds(p, &ids);
            // where the fastest particle is: r − R (free) or height above the wall, in dx
            let where_max = match s.wall {
                Some(_) => (p.x[imax].y - ylo) / dx,
                None => ((p.x[imax] - centre).length() - s.r) / dx,
            };
            let kin: f64 = ids
                .iter()
                .map(|&i| 0.5 * p.mass[i] * p.v[i].length_squared())
                .sum();
            println!(
                "{:6.3} {umax:8.4} {where_max:+6.1}dx {urms:8.4} {kin:10.3e} | {:+.3e} ({:+.3e}) {:+.3e} ({:+.3e}) {:+.3e} ({:+.3e})",
                sim.time, work[0][0], work[0][1], work[1][0], work[1][1], work[2][0], work[2][1]
            );
            if late_half {
                late.push([umax, urms, kin]);
            }
        }
    }
    let m = |k: usize| late.iter().map(|r| r[k]).sum::<f64>() / late.len() as f64;
    let peak = late.iter().map(|r| r[0]).fold(0.0, f64::max);
    let k_end = late.last().map_or(f64::NAN, |r| r[2]);
    println!(
        "RESULT {} nx={} c={} pb={} form={} u_max={:.4} (peak {peak:.4}) u_rms={:.4} K={:.3e} \
         Ca={:.2e} | over the second half: dK={:+.3e} W_st={:+.3e} ({:+.3e} near) \
         W_visc={:+.3e} ({:+.3e} near) W_p={:+.3e} ({:+.3e} near) wall_s={:.0}",
        if s.wall.is_some() { "wall" } else { "free" },
        s.nx,
        s.ph.c0,
        s.ph.pb,
        if s.reference {
            "ref"
        } else if s.split {
            "split"
        } else {
            "corr"
        },
        m(0),
        m(1),
        m(2),
        s.ph.eta * m(0) / s.alpha,
        k_end - k_half,
        work[0][0],
        work[0][1],
        work[1][0],
        work[1][1],
        work[2][0],
        work[2][1],
        t0.elapsed().as_secs_f64()
    );
}

/// The discrete tension profile of the initial state along the wall (`profile=1`, wall case):
/// per particle row above the wall, `T = Σ_row dx·|g_ib|` over the fluid particles (each side
/// of the interface holds half of ∫|∇C| = 1, so T = 1 where the kernel is full), from the raw
/// Hu–Adams gradient and from the wall-corrected `L⁻¹g`, and the mean tilt of the normal.
fn tension_profile(sim: &Simulation, nx: usize) {
    let dx = 1.0 / nx as f64;
    let h = 3.0 * dx;
    let ylo = 3.0 * dx;
    let p = &sim.particles;
    let n = p.n_local();
    // (no ghosts before set-up: the droplet is far from the periodic faces, and the wall
    // rows below y = 3dx hold every wall neighbour of the rows above the wall)
    let nl = sph::neighbors::NeighborList::build(&sim.domain, p, h, 0.0);
    let k = Kernel::Quintic.in_dim(2);
    let rows = 12;
    let mut t = vec![[0.0f64; 6]; rows];
    for i in 0..n {
        let ti = p.kind[i];
        if ti == 3 {
            continue;
        }
        let row = ((p.x[i].y - ylo) / dx).floor() as usize;
        if row >= rows {
            continue;
        }
        let mut g = DVec3::ZERO;
        let mut l = glam::DMat3::ZERO;
        // Shepard sum over the fluid: S = V_i W(0) + Σ_{j fluid} V_j W_ij (1 for a full kernel)
        let mut shep = dx * dx * k.w(0.0, h);
        for &j in nl.of(i) {
            let j = j as usize;
            let d = p.x[i] - p.x[j];
            let r = d.length();
            if r >= h || j == i {
                continue;
            }
            let f = -k.f(r, h) * dx * dx;
            let tj = p.kind[j];
            if tj != 3 {
                shep += dx * dx * k.w(r, h);
                l += glam::DMat3::from_cols(f * d.x * d, f * d.y * d, f * d.z * d);
                if tj != ti {
                    g += f * d;
                }
            }
        }
        l.z_axis = DVec3::Z;
        let gc = l.inverse() * g;
        t[row][0] += dx * g.length();
        t[row][1] += dx * gc.length();
        t[row][2] += dx * g.length() / shep;
        let tilt = |v: DVec3| {
            if v.length() > 0.0 {
                dx * v.length() * (v.y / v.length()).asin().to_degrees().abs()
            } else {
                0.0
            }
        };
        t[row][3] += tilt(g);
        t[row][4] += tilt(gc);
    }
    println!("row  T(raw g)  T(L⁻¹g)  T(g/S)  |tilt| of n, raw and L⁻¹g (°, |g|-weighted)");
    for (r, v) in t.iter().enumerate() {
        println!(
            "{r:3} {:8.4} {:8.4} {:8.4} {:8.2} {:8.2}",
            v[0],
            v[1],
            v[2],
            v[3] / v[0],
            v[4] / v[1]
        );
    }
}
