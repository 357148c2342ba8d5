//! Droplet on a wall (the lecture's contact_angle case): contact angle against Young's law.
//!
//! `cargo run --release -p research --example wetting_scan -- [key=value ...]` with
//! `nx=60 t=0.5 gd=1 gw=1 dw=0.5` (pair tensions) or `theta=60` (angle as input),
//! `form=corr|ref|iso|split|pi|summed|nearest|mirror|particleband` (corrected stress, the reference's
//! `sph/surfacetension/reference`, or the partial corrections of docs/wetting.md: full
//! isotropic part only / per-interface only / per-interface + full isotropic, walls a phase /
//! everything but the held wall density / the nearest-particle wall rule; or the corrected
//! stress with the wall pushing with the fluid's own pressure,
//! `StressForm::mirror_wall_pressure`; or with each particle's own band weight in the
//! contact-line force, `StressForm::pair_band` false, the earlier model), `g=0` (gravity), `c=10` (sound speed; `c=auto`:
//! Morris's condition on the Laplace pressure of the equilibrium cap, density within
//! `delta=0.01`, and `research::interface_sound_speed` at this spacing, never below 10),
//! `r=0.1875`, `samples=20`, `pbg=P|auto` (the pressure at ρ₀,
//! `WettingCase::background_pressure`; auto: `research::stable_background_pressure` of the run's
//! time step; default the lecture's p_b = 0, p = ρc²), `dtalpha=A` (capillary time-step limit
//! with tension A instead of the largest), `start=disc|cap|ANGLE` (initial shape: the
//! lecture's half-disc, default; a circular cap of the same area at the target angle θ or
//! Young's angle; or a cap at ANGLE degrees), `pitch=1` (the wall particles' spacing along
//! the wall in units of dx, `WettingCase::wall_pitch`; 1 is the lattice).
//! Prints, at each sample, the angle from the circle fit and from 2 atan(2H/W), the largest and
//! RMS fluid speeds, and the lowest gas density within 2h of a contact point; at the end the
//! means over the second half of the run.
mod common;

use meniscus_analysis::contact_angle::{contact_angle, ContactAngleParams, WallSurface};
use meniscus_analysis::sessile::fit_droplet_profile;
use research::WettingCase;
use sph::*;

fn main() {
    let kv = common::Args::from_env();
    let num = |k: &str, d: f64| kv.num(k, d);
    let nx = num("nx", 60.0) as usize;
    let t_end = num("t", 0.5);
    let samples = num("samples", 20.0) as usize;
    let form = kv.get("form").cloned().unwrap_or_else(|| "corr".into());
    let gd = num("gd", 1.0);
    let (wall, young) = common::wall_model(&kv);
    let start = kv.get("start").cloned().unwrap_or_else(|| "disc".into());
    let start_angle = common::start_angle(&kv, young, "disc");
    let case = WettingCase {
        wall,
        reference: form == "ref",
        gravity: num("g", 0.0),
        weightless_gas: num("weightless", 0.0) != 0.0,
        radius: num("r", 0.1875),
        c0: common::sound_speed(&kv, nx, wall, young),
        start_angle,
        wall_pitch: num("pitch", 1.0),
        ..WettingCase::default()
    };
    let case = match kv.get("pbg").map(String::as_str) {
        None => case,
        // the largest level the time step allows (a first build gives the step)
        Some("auto") => WettingCase {
            background_pressure: Some(research::stable_background_pressure(
                1.0 / nx as f64,
                research::wetting(nx, &case).0.dt,
                1.0,
            )),
            ..case
        },
        Some(_) => WettingCase {
            background_pressure: Some(num("pbg", 0.0)),
            ..case
        },
    };
    let (mut sim, ylo) = research::wetting(nx, &case);
    let custom = |per_interface, full_isotropic, rigid_walls| StressForm {
        per_interface,
        full_isotropic,
        rigid_walls,
        hold_wall_density: false,
        wall_geometry: rigid_walls,
        mirror_wall_pressure: false,
        pair_band: rigid_walls,
    };
    let f = match form.as_str() {
        "iso" => Some(custom(false, true, false)),
        "split" => Some(custom(true, false, false)),
        "pi" => Some(custom(true, true, false)),
        "summed" => Some(custom(true, true, true)),
        "nearest" => Some(StressForm {
            wall_geometry: false,
            ..StressForm::CORRECTED
        }),
        "mirror" => Some(StressForm {
            mirror_wall_pressure: true,
            ..StressForm::CORRECTED
        }),
        "particleband" => Some(StressForm {
            pair_band: false,
            ..StressForm::CORRECTED
        }),
        "corr" | "ref" => None,
        f => panic!("unknown form {f}"),
    };
    if let Some(f) = f {
        sim.forcefield.as_mut().unwrap().set_stress_form(f);
    }
    let dx = 1.0 / nx as f64;
    let h = 3.0 * dx;
    if let Some(a) = kv.get("dtalpha") {
        // the time step with another tension in the capillary limit (the reference's script
        // uses α_gd and α_gw only)
        let a: f64 = a.parse().unwrap();
        sim.dt = timestep::min_of(&[
            timestep::viscous(dx, 1.0, 0.05),
            timestep::capillary(dx, 1.0, a),
            timestep::acoustic(dx, case.c0),
        ]);
    }
    let n_steps = (t_end / sim.dt).round() as u64;
    let per = (n_steps / samples as u64).max(1);
    println!(
        "nx={nx} form={form} wall={wall:?} g={} c={} young={young:.2} dt={:.4e} steps={n_steps} \
         p(rho0)={:.1}",
        case.gravity,
        case.c0,
        sim.dt,
        case.background_pressure.unwrap_or(case.c0 * case.c0)
    );
    {
        // the initial droplet as the lattice has it
        let p = &sim.particles;
        let n = p.n_local();
        let xs: Vec<f64> = p.x[..n].iter().map(|x| x.x).collect();
        let ys: Vec<f64> = p.x[..n].iter().map(|x| x.y).collect();
        let mut params = ContactAngleParams::new(2u32, dx, WallSurface::Height(ylo));
        params.wall_type = Some(3);
        let n_drop = p.kind[..n].iter().filter(|&&k| k == 2).count();
        let area = n_drop as f64 * dx * dx;
        let area0 = 0.5 * std::f64::consts::PI * case.radius.powi(2);
        match contact_angle(&xs, &ys, &p.kind[..n], &params) {
            Ok(ca) => println!(
                "start={start} initial: fit {:.2}° cap {:.2}°, droplet area {area:.5} (half-disc {area0:.5})",
                ca.theta_fit_deg, ca.theta_cap_deg
            ),
            Err(e) => println!("start={start} initial: no angle ({e})"),
        }
    }
    println!("    t   fit°    cap°   u_max   u_rms  rho_g,min(CL) rho_min(all)");
    let mut late: Vec<[f64; 9]> = Vec::new();
    let ell = if case.gravity != 0.0 && case.weightless_gas {
        Some((gd / case.gravity).sqrt())
    } else {
        None
    };
    let t0 = std::time::Instant::now();
    common::in_chunks(&mut sim, n_steps, per, |sim| {
        let p = &sim.particles;
        let n = p.n_local();
        let xs: Vec<f64> = p.x[..n].iter().map(|x| x.x).collect();
        let ys: Vec<f64> = p.x[..n].iter().map(|x| x.y).collect();
        let mut params = ContactAngleParams::new(2u32, dx, WallSurface::Height(ylo));
        params.wall_type = Some(3);
        let ca = contact_angle(&xs, &ys, &p.kind[..n], &params);
        let prof = ell
            .and_then(|l| fit_droplet_profile(&xs, &ys, &p.kind[..n], &params, l).ok())
            .map_or(f64::NAN, |f| f.theta_deg);
        let fluid: Vec<usize> = (0..n).filter(|&i| p.kind[i] != 3).collect();
        let common::FluidSpeeds {
            imax,
            umax,
            urms,
            rho_min,
        } = common::fluid_speeds(p, &fluid);
        let where_max = format!(
            "type {} at ({:.3}, {:.3} above wall)",
            p.kind[imax],
            p.x[imax].x,
            p.x[imax].y - ylo
        );
        let (hw, ww) = ca
            .as_ref()
            .map_or((f64::NAN, f64::NAN), |c| (c.height, c.base_width));
        let (fit, cap, rho_cl) = match ca {
            Ok(ca) => {
                let dy = ca.wall_y - ca.center[1];
                let half = (ca.radius * ca.radius - dy * dy).max(0.0).sqrt();
                let cls = [ca.center[0] - half, ca.center[0] + half];
                let rho_cl = (0..n)
                    .filter(|&i| p.kind[i] == 1)
                    .filter(|&i| {
                        let x = p.x[i];
                        x.y - ylo < 2.0 * h && cls.iter().any(|c| (x.x - c).abs() < 2.0 * h)
                    })
                    .map(|i| p.rho[i])
                    .fold(f64::INFINITY, f64::min);
                (ca.theta_fit_deg, ca.theta_cap_deg, rho_cl)
            }
            Err(e) => {
                println!("   (no angle: {e})");
                (f64::NAN, f64::NAN, f64::NAN)
            }
        };
        println!(
            "{:6.3} {fit:6.2} {cap:6.2} {umax:7.4} {urms:7.4} {rho_cl:8.4} {rho_min:8.4}  u_max: {where_max}",
            sim.time
        );
        if sim.time >= 0.5 * t_end - 1e-12 {
            late.push([fit, cap, umax, urms, rho_cl, sim.time, hw, ww, prof]);
        }
    });
    // drift of the fit angle over the window: least-squares slope, degrees per unit time
    let slope = {
        let k = late.len() as f64;
        let (mt, ma) = (
            late.iter().map(|r| r[5]).sum::<f64>() / k,
            late.iter().map(|r| r[0]).sum::<f64>() / k,
        );
        let sxy: f64 = late.iter().map(|r| (r[5] - mt) * (r[0] - ma)).sum();
        let sxx: f64 = late.iter().map(|r| (r[5] - mt).powi(2)).sum();
        sxy / sxx
    };
    let m = |k: usize| late.iter().map(|r| r[k]).sum::<f64>() / late.len() as f64;
    let sd = |k: usize| {
        let mean = m(k);
        (late.iter().map(|r| (r[k] - mean).powi(2)).sum::<f64>() / late.len() as f64).sqrt()
    };
    let mx = |k: usize| late.iter().map(|r| r[k]).fold(0.0, f64::max);
    println!(
        "RESULT nx={nx} form={form} start={start} young={young:.2} fit={:.2}±{:.2} cap={:.2} \
         err_fit={:+.2} drift={slope:+.2}°/t u_max={:.4} (peak {:.4}) u_rms={:.4} Ca={:.2e} \
         rho_g_cl={:.3} wall_s={:.0}",
        m(0),
        sd(0),
        m(1),
        m(0) - young,
        m(2),
        mx(2),
        m(3),
        0.05 * m(2) / gd,
        m(4),
        t0.elapsed().as_secs_f64()
    );
    if case.gravity != 0.0 && case.weightless_gas {
        // a drop flattened by gravity is not a circular cap: compare its height and base
        // width with the 2-D Young–Laplace profile of its area, and fit θ to its height
        use meniscus_analysis::sessile::{angle_from_height, sessile_drop_2d};
        let p = &sim.particles;
        let n_drop = p.kind[..p.n_local()].iter().filter(|&&k| k == 2).count();
        let area = n_drop as f64 * dx * dx;
        let ell = (gd / case.gravity).sqrt();
        let want = sessile_drop_2d(young, area, ell);
        let circle = sessile_drop_2d(young, area, f64::INFINITY);
        let theta_h = angle_from_height(m(6), area, ell).unwrap_or(f64::NAN);
        println!(
            "SESSILE Bo={:.3} height={:.4} (Young-Laplace {:.4}, circle {:.4}) base={:.4} \
             (Young-Laplace {:.4}, circle {:.4}) theta_from_height={theta_h:.2} \
             theta_from_profile={:.2}±{:.2}",
            case.gravity * case.radius.powi(2) / gd,
            m(6),
            want.height,
            circle.height,
            m(7),
            want.base_width,
            circle.base_width,
            m(8),
            sd(8)
        );
    }
}
