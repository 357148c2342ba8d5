//! A 3-D sessile droplet on a flat wall (`research::wetting` with `dim = 3`): contact angle
//! against Young's law.
//!
//! `cargo run --release -p research --example wetting3d -- [key=value ...]` with `nx=30 t=0.5`,
//! `theta=60` (angle as input) or `gd=1 gw=1 dw=0.5` (pair tensions), `start=cap|ANGLE` (a
//! spherical cap of the hemisphere's volume at the target angle, default, or at ANGLE degrees),
//! `r=0.2` (hemisphere radius), `height=0.6` (distance between the wall surfaces), `side=1`
//! (lateral side of the periodic box),
//! `c=10|auto` (sound speed; auto: Morris's condition on the Laplace pressure 2α/R of the
//! equilibrium cap, density within `delta=0.02`, never below 10), `samples=20`,
//! `form=corr|summed|mirror` (the corrected model, default; or with the wall density summed
//! instead of held at ρ₀; or with the wall pushing with the fluid's own pressure instead of
//! its own, `StressForm::mirror_wall_pressure`), `pbg=P` (the pressure at ρ₀ instead of the
//! lecture's ρc²).
//! Prints at each sample the angle from the sphere fit and from 2 atan(2H/W), the largest and
//! RMS fluid speeds, the lowest fluid density and where the fastest particle is; at the end
//! the means over the second half of the run, the drift of the fit angle over that window and
//! Ca = η u_max/α_gd.
mod common;

use meniscus_analysis::contact_angle::{ContactAngleParams, WallSurface};
use meniscus_analysis::contact_angle_3d::{contact_angle_3d, ContactAngle3d};
use research::WettingCase;
use sph::*;

/// The sphere fit of the droplet (type 2) on the bottom wall (type 3, surface at `zlo`).
fn measure(sim: &Simulation, dx: f64, zlo: f64) -> std::result::Result<ContactAngle3d, String> {
    let p = &sim.particles;
    let n = p.n_local();
    let col = |k: usize| -> Vec<f64> { p.x[..n].iter().map(|x| x[k]).collect() };
    let mut params = ContactAngleParams::new(2u32, dx, WallSurface::Height(zlo));
    params.wall_type = Some(3);
    contact_angle_3d(&col(0), &col(1), &col(2), &p.kind[..n], &params).map_err(|e| e.to_string())
}

fn main() {
    let kv = common::Args::from_env();
    let num = |k: &str, d: f64| kv.num(k, d);
    let nx = num("nx", 30.0) as usize;
    let t_end = num("t", 0.5);
    let samples = num("samples", 20.0) as usize;
    let gd = num("gd", 1.0);
    let (wall, young) = common::wall_model(&kv);
    let start = kv.get("start").cloned().unwrap_or_else(|| "cap".into());
    let start_angle = match start.as_str() {
        "cap" => young,
        a => a.parse::<f64>().expect("start=cap|ANGLE"),
    };
    let r = num("r", 0.2);
    let c0 = match kv.get("c").map(String::as_str) {
        // the droplet's Laplace pressure 2α/R compresses it by 2α/(R ρ c²): 12 % at 120° with
        // c = 10 and r = 0.2, twice the 2-D droplet's, so the sound speed follows from it
        Some("auto") => {
            let r_eq = research::cap_of_hemisphere_volume(r, young).0;
            research::laplace_sound_speed(gd, r_eq, 1.0, num("delta", 0.02), 3).max(10.0)
        }
        _ => num("c", 10.0),
    };
    let case = WettingCase {
        wall,
        radius: r,
        c0,
        start_angle: Some(start_angle),
        dim: 3,
        fluid_height: num("height", 0.6),
        side: num("side", 1.0),
        // `pbg=P`: the pressure at ρ₀ (`WettingCase::background_pressure`), for telling the
        // pressure level apart from the compressibility (a larger c changes both)
        background_pressure: kv.get("pbg").map(|v| v.parse().expect("pbg=P")),
        ..WettingCase::default()
    };
    let (mut sim, zlo) = research::wetting(nx, &case);
    // the partial forms of docs/wetting.md for diagnosis: `summed` lets the wall particles sum
    // their density like the fluid instead of holding ρ₀
    let form = kv.get("form").cloned().unwrap_or_else(|| "corr".into());
    let variant = match form.as_str() {
        "corr" => None,
        "summed" => Some(StressForm {
            hold_wall_density: false,
            ..StressForm::CORRECTED
        }),
        "mirror" => Some(StressForm {
            mirror_wall_pressure: true,
            ..StressForm::CORRECTED
        }),
        f => panic!("unknown form {f} (corr|summed|mirror)"),
    };
    if let Some(f) = variant {
        sim.forcefield.as_mut().unwrap().set_stress_form(f);
    }
    let dx = 1.0 / nx as f64;
    let n_steps = (t_end / sim.dt).round() as u64;
    let per = (n_steps / samples as u64).max(1);
    let n_drop = sim.particles.kind.iter().filter(|&&k| k == 2).count();
    println!(
        "nx={nx} form={form} wall={wall:?} c={c0:.2} young={young:.2} r={r} dt={:.4e} steps={n_steps} \
         particles={} droplet={n_drop} (volume {:.5}, hemisphere {:.5})",
        sim.dt,
        sim.particles.n_local(),
        n_drop as f64 * dx.powi(3),
        2.0 / 3.0 * std::f64::consts::PI * r.powi(3)
    );
    match measure(&sim, dx, zlo) {
        Ok(ca) => println!(
            "start={start} ({start_angle}°) initial lattice cap: fit {:.2}° cap {:.2}° R={:.4} \
             (R/dx {:.1})",
            ca.theta_fit_deg,
            ca.theta_cap_deg,
            ca.radius,
            ca.radius / dx
        ),
        Err(e) => println!("start={start} initial: no angle ({e})"),
    }
    println!("    t   fit°    cap°   u_max   u_rms  rho_min rho_drop R/dx");
    // columns: time, fit, cap, u_max, u_rms, droplet density
    let mut late = common::Window::default();
    let t0 = std::time::Instant::now();
    common::in_chunks(&mut sim, n_steps, per, |sim| {
        let p = &sim.particles;
        let fluid: Vec<usize> = (0..p.n_local()).filter(|&i| p.kind[i] != 3).collect();
        let common::FluidSpeeds {
            imax,
            umax,
            urms,
            rho_min,
        } = common::fluid_speeds(p, &fluid);
        // the droplet's mean density: its compression by the Laplace pressure
        let drop: Vec<f64> = fluid
            .iter()
            .filter(|&&i| p.kind[i] == 2)
            .map(|&i| p.rho[i])
            .collect();
        let rho_drop = drop.iter().sum::<f64>() / drop.len() as f64;
        let (fit, cap, rdx) = match measure(sim, dx, zlo) {
            Ok(ca) => (ca.theta_fit_deg, ca.theta_cap_deg, ca.radius / dx),
            Err(e) => {
                println!("   (no angle: {e})");
                (f64::NAN, f64::NAN, f64::NAN)
            }
        };
        let x = p.x[imax];
        println!(
            "{:6.3} {fit:6.2} {cap:6.2} {umax:7.4} {urms:7.4} {rho_min:7.4} {rho_drop:7.4} {rdx:5.1}  \
             u_max: type {} at ({:.3}, {:.3}, {:.3} above wall)",
            sim.time,
            p.kind[imax],
            x.x,
            x.y,
            x.z - zlo
        );
        if sim.time >= 0.5 * t_end - 1e-12 {
            late.push(vec![sim.time, fit, cap, umax, urms, rho_drop]);
        }
    });
    println!(
        "RESULT nx={nx} start={start} young={young:.2} fit={:.2}±{:.2} cap={:.2} err_fit={:+.2} \
         drift={:+.2}°/t u_max={:.4} (peak {:.4}) u_rms={:.4} Ca={:.2e} rho_drop={:.4} wall_s={:.0}",
        late.mean(1),
        late.sd(1),
        late.mean(2),
        late.mean(1) - young,
        late.slope(1, 0),
        late.mean(3),
        late.max(3),
        late.mean(4),
        0.05 * late.mean(3) / gd,
        late.mean(5),
        t0.elapsed().as_secs_f64()
    );
}
