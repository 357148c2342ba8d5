//! Young's balance on the right half of a running droplet, split by force.
//!
//! `cargo run --release -p research --example contact_balance -- [key=value ...]` with the
//! droplet keys of `wetting_scan` (`nx=60 t=1 theta=160 r=0.3 start=cap c=auto samples=20`,
//! or `gd= gw= dw=` for the pair tensions; `form=particleband` for each particle's own band
//! weight in the contact-line force, the earlier model).
//!
//! Law. Take the fluid right of the droplet's axis: its boundary is the axis, the periodic
//! seam (gas only) and the walls, which push only along their normal. In the continuum its
//! x-force is the sum of three parts that vanish together only at Young's angle:
//! * the contact-line force `α_gw − α_dw = α_gd cos θ_Y`,
//! * the tension of the top interface across the axis, `−α_gd`,
//! * the pressure across the axis, `Δp·H = α_gd (1 − cos θ)` for a circular cap of angle θ
//!   (Laplace: `Δp = α_gd/R`; height `H = R(1 − cos θ)`).
//!
//! The example evaluates, at each sample, the forces of the current state in probes set up
//! afresh with the same positions and densities (so the split is exact: the forces are linear
//! in the tensions, and the viscous force vanishes at v = 0): pressure alone (tensions 0,
//! v = 0), surface force with the wall at θ_Y and at 90° (the difference is the contact-line
//! force), and the viscous rest of the running state. It prints each beside its continuum
//! value for the shape measured by the circle fit, and the pressure jump Δp measured from the
//! particles' densities (mean over the droplet's core minus the gas away from it) times the
//! fitted H, so that a discrete part which departs from its continuum value shows. The
//! balance is averaged over the evaluations every `every` steps (default a sixteenth of a
//! sample) within each sample, because the pressure part carries the box's acoustic modes;
//! "θ of the balance" is the angle whose continuum pressure part `1 − cos θ` the two surface
//! parts balance. A second line splits the pressure part by where its pairs act (wall pairs,
//! fluid pairs across the axis near the wall and above, across the periodic seam).
//!
//! `static=1`: one evaluation of the lattice cap at rest (`start=`) with the droplet's
//! pressure raised by the Laplace jump through its EOS, against Δp·H.
//!
//! docs/wetting.md §5.5 has the numbers.
mod common;

use meniscus_analysis::contact_angle::{contact_angle, ContactAngleParams, WallSurface};
use research::{WallModel, WettingCase};
use sph::*;

/// The x-force summed over the fluid right of `axis`, of `sim`'s state evaluated under `case`
/// (with the velocities zeroed when `at_rest`).
fn right_half_fx(sim: &Simulation, nx: usize, case: &WettingCase, axis: f64, at_rest: bool) -> f64 {
    let (mut probe, _) = research::wetting(nx, case);
    // the running simulation's stress form (`form=particleband`)
    let form = sim.forcefield.as_ref().unwrap().stress_form();
    probe.forcefield.as_mut().unwrap().set_stress_form(form);
    common::set_up_probe(&mut probe, sim, at_rest);
    let q = &probe.particles;
    (0..q.n_local())
        .filter(|&k| q.kind[k] != 3 && q.x[k].x > axis)
        .map(|k| q.f[k].x)
        .sum()
}

/// `static=1`: the lattice cap at rest (`start`), with the droplet's pressure raised by the
/// Laplace jump α_gd/R through its EOS (p = c²(ρ − p_b), p_b = −Δp/c² for the droplet only;
/// ρ = 1 everywhere on the lattice), evaluated once with the tensions and without them.
fn static_balance(
    nx: usize,
    case: &WettingCase,
    no_tension: &WettingCase,
    theta_cap: f64,
    form: StressForm,
) {
    let dx = 1.0 / nx as f64;
    let axis = 0.5 * (1.0 + 6.0 * dx);
    let (big_r, _) = research::cap_of_half_disc_area(case.radius, theta_cap);
    let gd = match case.wall {
        WallModel::Tensions { gd, .. } | WallModel::Angle { gd, .. } => gd,
    };
    let dp = gd / big_r;
    let height = big_r * (1.0 - theta_cap.to_radians().cos());
    let eval = |c: &WettingCase, jump: f64| {
        let (mut sim, _) = research::wetting(nx, c);
        let ff = sim.forcefield.as_mut().unwrap();
        ff.set_stress_form(form);
        let coeff = Coeff::TaitWaterMultiphase {
            rho0: 1.0,
            c0: c.c0,
            eta: 0.05,
            gamma: 1.0,
            h: 3.0 * dx,
            pb: -jump / (c.c0 * c.c0),
        };
        ff.set_coeff(StyleKind::TaitWaterMultiphase, 2, 2, coeff)
            .unwrap();
        sim.setup(&mut NoHooks).unwrap();
        let q = &sim.particles;
        (0..q.n_local())
            .filter(|&k| q.kind[k] != 3 && q.x[k].x > axis)
            .map(|k| q.f[k].x)
            .sum::<f64>()
    };
    let pressure = eval(no_tension, dp) - eval(no_tension, 0.0);
    let with_tension = eval(case, dp);
    println!(
        "static cap {theta_cap}°: R = {:.2} dx, Δp = {dp:.4}, H = {:.2} dx: pressure on the right \
         half {:+.5} against Δp·H = {:+.5} ({:+.3} %, a shortfall of {:.3} dx of height); with the \
         tensions the sum is {:+.5} (continuum: 0)",
        big_r / dx,
        height / dx,
        pressure / gd,
        dp * height / gd,
        100.0 * (pressure / (dp * height) - 1.0),
        (dp * height - pressure) / dp / dx,
        with_tension / gd,
    );
}

/// The pressure x-force on the fluid right of `axis` (the state of `sim`, v = 0, no tension),
/// by where its pairs act: `[wall pairs, fluid pairs across the axis within h of the wall,
/// across the axis above, across the periodic seam]` (Hu–Adams pairs with
/// p = c²(ρ/ρ₀)·ρ₀, γ = 1, p_b = 0; the rigid wall at ρ₀).
fn pressure_split(sim: &Simulation, c0: f64, dx: f64, ylo: f64, axis: f64) -> [f64; 4] {
    let p = &sim.particles;
    let n = p.n_local();
    let h = 3.0 * dx;
    let side = 1.0 + 6.0 * dx;
    let kernel = sph::kernel::Kernel::Quintic.in_dim(2);
    let rho = |i: usize| if p.kind[i] == 3 { 1.0 } else { p.rho[i] };
    let pres = |i: usize| c0 * c0 * rho(i);
    // cells of side h over x, by column only (rows are cheap to scan)
    let ncol = (side / h).floor() as usize;
    let mut cols: Vec<Vec<usize>> = vec![Vec::new(); ncol];
    for i in 0..n {
        let c = ((p.x[i].x.rem_euclid(side) / side) * ncol as f64) as usize;
        cols[c.min(ncol - 1)].push(i);
    }
    let mut out = [0.0; 4];
    for i in (0..n).filter(|&i| p.kind[i] != 3 && p.x[i].x > axis) {
        let ci = ((p.x[i].x.rem_euclid(side) / side) * ncol as f64) as usize;
        for dc in [ncol - 1, 0, 1] {
            for &j in &cols[(ci.min(ncol - 1) + dc) % ncol] {
                if j == i {
                    continue;
                }
                let mut r = p.x[i] - p.x[j];
                r.x -= side * (r.x / side).round();
                let len = r.length();
                if len >= h {
                    continue;
                }
                let (vi, vj) = (p.mass[i] / rho(i), p.mass[j] / rho(j));
                let pt = (rho(j) * pres(i) + rho(i) * pres(j)) / (rho(i) + rho(j));
                let fx = -(vi * vi + vj * vj) * kernel.f(len, h) * pt * r.x;
                let k = if p.kind[j] == 3 {
                    0
                } else if p.x[j].x > axis {
                    continue; // internal to the right half: cancels
                } else if (p.x[j].x - axis).abs() < 2.0 * h {
                    if p.x[i].y - ylo < h {
                        1
                    } else {
                        2
                    }
                } else {
                    3
                };
                out[k] += fx;
            }
        }
    }
    out
}

fn main() {
    let kv = common::Args::from_env();
    let num = |k: &str, d: f64| kv.num(k, d);
    let nx = num("nx", 60.0) as usize;
    let t_end = num("t", 1.0);
    let samples = num("samples", 20.0) as u64;
    let (wall, young) = common::wall_model(&kv);
    let gd = num("gd", 1.0);
    let start_angle = common::start_angle(&kv, young, "cap");
    let radius = num("r", 0.1875);
    let c0 = common::sound_speed(&kv, nx, wall, young);
    // `form=particleband`: each particle's own band weight (the earlier model)
    let form = match kv.get("form").map(String::as_str) {
        None | Some("corr") => StressForm::CORRECTED,
        Some("particleband") => StressForm {
            pair_band: false,
            ..StressForm::CORRECTED
        },
        Some(f) => panic!("unknown form {f} (corr|particleband)"),
    };
    let case = WettingCase {
        wall,
        radius,
        c0,
        start_angle,
        ..WettingCase::default()
    };
    // the probes: no tension at all; the wall at 90° (no contact-line force)
    let no_tension = WettingCase {
        wall: WallModel::Angle {
            theta: 90.0,
            // not 0: the same styles (and so the same rigid-wall treatment) with a vanishing
            // tension; the surface forces are linear in it
            gd: 1e-12,
        },
        ..case
    };
    let at_90 = WettingCase {
        wall: WallModel::Angle { theta: 90.0, gd },
        ..case
    };
    if kv.has("static") {
        static_balance(nx, &case, &no_tension, start_angle.unwrap_or(90.0), form);
        return;
    }
    let (mut sim, ylo) = research::wetting(nx, &case);
    sim.forcefield.as_mut().unwrap().set_stress_form(form);
    let dx = 1.0 / nx as f64;
    let h = 3.0 * dx;
    let axis = 0.5 * (1.0 + 6.0 * dx);
    let n_steps = (t_end / sim.dt).round() as u64;
    let per = (n_steps / samples).max(1);
    let cos_y = young.to_radians().cos();
    println!(
        "nx={nx} wall={wall:?} c={c0:.2} young={young:.2} dt={:.3e} steps={n_steps}",
        sim.dt
    );
    println!(
        "# forces on the right half (x), in units of α_gd; continuum values in brackets\n\
         #     t   fit°   R/dx |  contact line [cos θY] | top tension [−1] | pressure [1−cos θ] \
         (Δp·H) | viscous | sum [cos θY − cos θ]"
    );
    // the balance is averaged over `every`-step evaluations within each sample: the pressure
    // part carries the box's acoustic modes (period about L/c), which single snapshots alias
    let every = (num("every", 0.0) as u64).max(1);
    let every = if kv.has("every") {
        every
    } else {
        (per / 16).max(1)
    };
    let mut acc = [0.0f64; 13];
    let mut k_acc = 0.0;
    let mut done = 0;
    let mut next_print = per;
    sim.run(0, &mut NoHooks).unwrap();
    while done < n_steps {
        let k = every.min(n_steps - done);
        for _ in 0..k {
            sim.step(&mut NoHooks).unwrap();
        }
        done += k;
        let p = &sim.particles;
        let n = p.n_local();
        let xs: Vec<f64> = p.x[..n].iter().map(|x| x.x).collect();
        let ys: Vec<f64> = p.x[..n].iter().map(|x| x.y).collect();
        let mut params = ContactAngleParams::new(2u32, dx, WallSurface::Height(ylo));
        params.wall_type = Some(3);
        let Ok(ca) = contact_angle(&xs, &ys, &p.kind[..n], &params) else {
            println!("{:7.3} no angle", sim.time);
            continue;
        };
        let full = right_half_fx(&sim, nx, &case, axis, false);
        let rest = right_half_fx(&sim, nx, &case, axis, true);
        let pressure = right_half_fx(&sim, nx, &no_tension, axis, true);
        let split = pressure_split(&sim, c0, dx, ylo, axis);
        let wall90 = right_half_fx(&sim, nx, &at_90, axis, true);
        let (surface, top) = (rest - pressure, wall90 - pressure);
        let contact = surface - top;
        let viscous = full - rest;
        // Δp from the densities (γ = 1, p_b = 0: p = c²ρ): the droplet's core against the gas
        // more than 2h away from the droplet and the walls
        let c = DVec3::new(ca.center[0], ca.center[1], 0.0);
        let mean = |sel: &dyn Fn(usize) -> bool| {
            let (s, k) = (0..n)
                .filter(|&i| sel(i))
                .fold((0.0, 0.0), |(s, k), i| (s + p.rho[i], k + 1.0));
            s / k
        };
        let rho_d = mean(&|i| p.kind[i] == 2 && (p.x[i] - c).length() < ca.radius - 2.0 * h);
        let top_y = ys.iter().cloned().fold(f64::MIN, f64::max) - 3.0 * dx;
        let rho_g = mean(&|i| {
            p.kind[i] == 1
                && (p.x[i] - c).length() > ca.radius + 2.0 * h
                && p.x[i].y - ylo > 2.0 * h
                && top_y - p.x[i].y > 2.0 * h
        });
        let dp_h = c0 * c0 * (rho_d - rho_g) * ca.height / gd;
        let cos_m = ca.theta_fit_deg.to_radians().cos();
        let row = [
            ca.theta_fit_deg,
            ca.radius / dx,
            contact / gd,
            top / gd,
            pressure / gd,
            1.0 - cos_m,
            dp_h,
            viscous / gd,
            full / gd,
            split[0] / gd,
            split[1] / gd,
            split[2] / gd,
            split[3] / gd,
        ];
        for (a, r) in acc.iter_mut().zip(row) {
            *a += r;
        }
        k_acc += 1.0;
        if done >= next_print || done == n_steps {
            next_print += per;
            let m: Vec<f64> = acc.iter().map(|a| a / k_acc).collect();
            let cos_fit = m[0].to_radians().cos();
            println!(
                "{:7.3} {:6.2} {:6.2} | {:+.4} [{:+.4}] | {:+.4} | {:+.4} [{:+.4}] ({:+.4}) | {:+.4} | {:+.4} [{:+.4}] | θ of the balance {:.2}° (n = {k_acc})",
                sim.time,
                m[0],
                m[1],
                m[2],
                cos_y,
                m[3],
                m[4],
                m[5],
                m[6],
                m[7],
                m[8],
                cos_y - cos_fit,
                // the angle whose continuum pressure part 1 − cos θ the surface parts balance
                (1.0 + m[2] + m[3]).clamp(-1.0, 1.0).acos().to_degrees(),
            );
            println!(
                "        pressure by pairs: wall {:+.4}, axis near the wall {:+.4}, axis above {:+.4}, seam {:+.4}; sum {:+.4}",
                m[9], m[10], m[11], m[12], m[9] + m[10] + m[11] + m[12]
            );
            acc = [0.0; 13];
            k_acc = 0.0;
        }
    }
}
