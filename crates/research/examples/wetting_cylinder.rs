//! Droplet on a cylinder (curved rigid wall): contact angle against Young's law
//! (docs/wetting-curved.md).
//!
//! `cargo run --release -p research --example wetting_cylinder -- [key=value ...]` with
//! `nx=60 t=1.0 samples=20` and the wall model `theta=60` (angle input, `sph/contactangle`,
//! with `gd=1`) or `gd=1 gw=1 dw=0.5` (pair tensions; used when `theta` is absent);
//! `start=90` (angle of the initial droplet circle), `rc=0.2` (cylinder radius), `c=10`
//! (sound speed), `wall=square|rows` (wall particles on the lattice sites inside the wall, or
//! on rows that follow its surface, concentric rings on the cylinder: a smooth wall surface), `form=ref` (the reference's stress), `dump=DIR` (write `x y type` of every
//! particle at each sample to DIR/sNNN.txt).
//!
//! Prints at each sample: the angle of the circle fitted to the whole droplet–gas interface
//! (the same at both contact points), the angles at the left and right contact points from a
//! circle fitted to each half of the interface, the azimuths of the two contact points and of
//! the droplet axis (from the cylinder centre, degrees from +x), the largest and RMS fluid
//! speeds; at the end a RESULT line with the means ± standard deviations over the second half.
//! `geom=tilted lx=2 ly=1`: instead of the cylinder, a half-disc droplet on a flat lattice-cut
//! wall along the box diagonal, tilted by atan(ly/lx) (measured with the flat-wall analysis
//! in the wall's frame, whose surface line is the wall's volume surface, `TiltedGeometry::surface`).
//! There `r=0.1875` is the half-disc's radius and `start=Θ` starts from the cap of the half-disc's area at Θ (default: the half-disc).
//! `mirror=1`: the wall pushes with the fluid's own pressure
//! (`StressForm::mirror_wall_pressure`). `walls=nearest`: the wall normal and distance from
//! the nearest wall particles (the rule
//! before the wall geometry; default `walls=geometry`). `diag=1` also prints, at the start and at the end, how the rigid-wall model sees the wall
//! from the fluid particles next to it ([`wall_view`]).
mod common;

use meniscus_analysis::contact_angle::{contact_angle, ContactAngleParams, WallSurface};
use meniscus_analysis::contact_angle_curved::{
    contact_angle_on_circle, CircularWall, CurvedParams,
};
use research::cylinder::{
    droplet_on_cylinder, droplet_on_tilted_wall, CylinderCase, TiltedCase, WallLattice,
};
use research::WallModel;
use sph::wall_geometry::WallFrame;
use sph::*;
use std::io::Write;

/// How the rigid-wall model sees the wall from each fluid particle within the band
/// `d < D = h − dx` of the true surface (the particles that get a contact-line force): the
/// model's wall normal `n_w` and distance d, as the engine's [`WallFrame`] gives them (from
/// the wall particles' geometry set up by the last run, or with `walls=nearest` the unit wall
/// colour gradient and `min_j n_w·(x_i − x_j) − s_j/2`), against the true normal and
/// distance (`truth(x)`), and the tangential
/// part of `Σ_j V_j ∇W_ij` over the wall particles (which the fluid's pressure turns into a
/// force along the wall) relative to its normal part. Prints rms and largest values and the
/// band sum `Σ χ V` against the continuum `ideal` = `∫χ dA` (cylinder:
/// `2π (R_c D/2 + D²/6)`; flat: `D/2` per unit length of surface).
fn wall_view(
    sim: &Simulation,
    dx: f64,
    truth: impl Fn(DVec3) -> (DVec3, f64),
    ideal: f64,
    box_len: [f64; 2],
    label: &str,
) {
    // minimum image in the periodic box
    let image = |mut e: DVec3| {
        e.x -= box_len[0] * (e.x / box_len[0]).round();
        e.y -= box_len[1] * (e.y / box_len[1]).round();
        e
    };
    let h = 3.0 * dx;
    let depth = h - dx;
    let kernel = Kernel::Quintic.in_dim(2);
    let p = &sim.particles;
    let n = p.n_local();
    let geometric = sim.forcefield.as_ref().unwrap().stress_form().wall_geometry;
    let walls: Vec<usize> = (0..n).filter(|&i| p.kind[i] == 3).collect();
    let (mut da, mut dd, mut tang) = (Vec::new(), Vec::new(), Vec::new());
    let mut band = 0.0;
    for i in (0..n).filter(|&i| p.kind[i] != 3) {
        let xi = p.x[i];
        let (nt, d_true) = truth(xi);
        if d_true >= depth {
            continue;
        }
        let vi = p.mass[i] / p.rho[i];
        let (mut g, mut sum_grad) = (DVec3::ZERO, DVec3::ZERO);
        for &j in &walls {
            let e = image(xi - p.x[j]);
            let rij = e.length();
            if rij >= h || rij == 0.0 {
                continue;
            }
            let vj = p.mass[j] / p.rho[j];
            let f = kernel.dw(rij, h) / rij; // ∂W/∂r / r ≤ 0
            g += (-vj * vj / vi * f) * e;
            sum_grad += (vj * f) * e;
        }
        if g == DVec3::ZERO {
            continue;
        }
        let mut frame = WallFrame::new(g.normalize(), geometric);
        for &j in &walls {
            let e = image(xi - p.x[j]);
            let rij = e.length();
            if rij < h {
                let vj = p.mass[j] / p.rho[j];
                frame.add(e, vj, kernel.f(rij, h), p.wall[j], 2);
            }
        }
        let (nw, dist, _) = frame.finish();
        da.push(nw.cross(nt).z.atan2(nw.dot(nt)).to_degrees());
        dd.push((dist - d_true) / dx);
        let t = DVec3::new(-nt.y, nt.x, 0.0);
        tang.push(t.dot(sum_grad) / nt.dot(sum_grad).abs());
        band += (1.0 - dist.max(0.0) / depth).max(0.0) * vi;
    }
    let rms = |v: &[f64]| (v.iter().map(|a| a * a).sum::<f64>() / v.len() as f64).sqrt();
    let amax = |v: &[f64]| v.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    println!(
        "WALLVIEW {label}: {} band particles; n_w error rms {:.2}° max {:.2}°; d − d_true mean \
         {:+.3}dx rms {:.3}dx max {:.3}dx; tangential/normal Σ V∇W rms {:.3} max {:.3}; \
         band Σ χV / ∫χ dA = {:.3}",
        da.len(),
        rms(&da),
        amax(&da),
        mean(&dd),
        rms(&dd),
        amax(&dd),
        rms(&tang),
        amax(&tang),
        band / ideal
    );
}

fn main() {
    let kv = common::Args::from_env();
    let num = |k: &str, d: f64| kv.num(k, d);
    let nx = num("nx", 60.0) as usize;
    let t_end = num("t", 1.0);
    let samples = num("samples", 20.0) as usize;
    let gd = num("gd", 1.0);
    let (wall, young) = common::wall_model(&kv);
    let form = kv.get("form").cloned().unwrap_or_else(|| "corr".into());
    let case = CylinderCase {
        wall,
        reference: form == "ref",
        cylinder_radius: num("rc", 0.2),
        start_angle: num("start", 90.0),
        c0: num("c", 10.0),
        wall_lattice: wall_lattice(&kv),
        ..CylinderCase::default()
    };
    let dump = kv.get("dump").cloned();
    if let Some(d) = &dump {
        std::fs::create_dir_all(d).unwrap();
    }
    if kv.get("geom").map(String::as_str) == Some("tilted") {
        let lx = num("lx", 2.0);
        let ly = num("ly", 1.0);
        tilted(nx, t_end, samples, wall, young, [lx, ly], case.c0, &kv);
        return;
    }
    let (mut sim, geo) = droplet_on_cylinder(nx, &case);
    let walls = set_wall_rule(&mut sim, &kv);
    let diag = kv.has("diag");
    let (c, rc, depth) = (geo.center, geo.radius, 2.0 * geo.dx);
    let truth = |x: DVec3| {
        let (rx, ry) = (x.x - c[0], x.y - c[1]);
        let r = rx.hypot(ry);
        (DVec3::new(rx / r, ry / r, 0.0), r - rc)
    };
    let ideal = 2.0 * std::f64::consts::PI * (rc * depth / 2.0 + depth * depth / 6.0);
    if diag {
        sim.run(0, &mut NoHooks).unwrap(); // set-up: the wall geometry
        wall_view(&sim, geo.dx, truth, ideal, [case.side; 2], "start");
    }
    let n_steps = (t_end / sim.dt).round() as u64;
    let per = (n_steps / samples as u64).max(1);
    println!(
        "nx={nx} form={form} walls={walls} wall={wall:?} {:?} young={young:.2} start={} Rc={} \
         c={} dt={:.4e} steps={n_steps} particles={} droplet={} (R0={:.4})",
        case.wall_lattice,
        case.start_angle,
        geo.radius,
        case.c0,
        sim.dt,
        sim.particles.n_local(),
        geo.drop_particles,
        geo.drop_radius
    );
    println!("     t    fit°   left°  right°   az_L°   az_R° axis°   u_max   u_rms  rho_min");
    let wall_c = CircularWall {
        center: geo.center,
        radius: geo.radius,
    };
    let mut params = CurvedParams::new(2u32, geo.dx, wall_c);
    params.wall_type = Some(3);
    let mut late: Vec<[f64; 6]> = Vec::new();
    let t0 = std::time::Instant::now();
    let mut k_sample = 0;
    common::in_chunks(&mut sim, n_steps, per, |sim| {
        k_sample += 1;
        let p = &sim.particles;
        let n = p.n_local();
        let xs: Vec<f64> = p.x[..n].iter().map(|x| x.x).collect();
        let ys: Vec<f64> = p.x[..n].iter().map(|x| x.y).collect();
        if let Some(d) = &dump {
            let mut f = std::io::BufWriter::new(
                std::fs::File::create(format!("{d}/s{k_sample:03}.txt")).unwrap(),
            );
            writeln!(
                f,
                "# t={} nx={nx} cx={} cy={} rc={}",
                sim.time, geo.center[0], geo.center[1], geo.radius
            )
            .unwrap();
            for i in 0..n {
                writeln!(f, "{:.9} {:.9} {}", xs[i], ys[i], p.kind[i]).unwrap();
            }
        }
        let fluid: Vec<usize> = (0..n).filter(|&i| p.kind[i] != 3).collect();
        let umax = fluid.iter().map(|&i| p.v[i].length()).fold(0.0, f64::max);
        let urms = (fluid.iter().map(|&i| p.v[i].length_squared()).sum::<f64>()
            / fluid.len() as f64)
            .sqrt();
        let rho_min = fluid
            .iter()
            .map(|&i| p.rho[i])
            .fold(f64::INFINITY, f64::min);
        let row = match contact_angle_on_circle(&xs, &ys, &p.kind[..n], &params) {
            Ok(m) => {
                let side = |k: usize| m.sides[k].map_or(f64::NAN, |c| c.theta_deg);
                let axis = (m.circle.center[1] - geo.center[1])
                    .atan2(m.circle.center[0] - geo.center[0])
                    .to_degrees();
                println!(
                    "{:6.3} {:7.2} {:7.2} {:7.2} {:7.1} {:7.1} {:5.1} {umax:7.4} {urms:7.4} {rho_min:8.4}",
                    sim.time,
                    m.theta_fit_deg,
                    side(0),
                    side(1),
                    m.contact[0].azimuth_deg,
                    m.contact[1].azimuth_deg,
                    axis
                );
                [m.theta_fit_deg, side(0), side(1), umax, urms, axis]
            }
            Err(e) => {
                println!("{:6.3}  (no angle: {e}) u_max {umax:.4}", sim.time);
                [f64::NAN, f64::NAN, f64::NAN, umax, urms, f64::NAN]
            }
        };
        if sim.time >= 0.5 * t_end - 1e-12 {
            late.push(row);
        }
    });
    if diag {
        wall_view(&sim, geo.dx, truth, ideal, [case.side; 2], "end");
    }
    let m = |k: usize| late.iter().map(|r| r[k]).sum::<f64>() / late.len() as f64;
    let sd = |k: usize| {
        let mean = m(k);
        (late.iter().map(|r| (r[k] - mean).powi(2)).sum::<f64>() / late.len() as f64).sqrt()
    };
    let mx = |k: usize| late.iter().map(|r| r[k]).fold(0.0, f64::max);
    println!(
        "RESULT nx={nx} form={form} walls={walls} wall={:?} young={young:.2} start={} fit={:.2}±{:.2} left={:.2}±{:.2} \
         right={:.2}±{:.2} err_fit={:+.2} axis={:.1} u_max={:.4} (peak {:.4}) u_rms={:.4} \
         Ca={:.2e} samples={} wall_s={:.0}",
        case.wall_lattice,
        case.start_angle,
        m(0),
        sd(0),
        m(1),
        sd(1),
        m(2),
        sd(2),
        m(0) - young,
        m(5),
        m(3),
        mx(3),
        m(4),
        0.05 * m(3) / gd,
        late.len(),
        t0.elapsed().as_secs_f64()
    );
}

/// `wall=square` (default: the lattice sites inside the wall) or `wall=rows` (rows that
/// follow its surface; `rings` is the same on the cylinder).
fn wall_lattice(kv: &common::Args) -> WallLattice {
    match kv.get("wall").map(String::as_str) {
        None | Some("square") => WallLattice::Square,
        Some("rows" | "rings") => WallLattice::Rows,
        Some(w) => panic!("unknown wall={w} (square|rows)"),
    }
}

/// `walls=geometry` (default: the wall normal and distance from the wall particles'
/// geometry) or `walls=nearest` (from the nearest wall particles, the rule before the wall
/// geometry); returns the name.
fn set_wall_rule(sim: &mut Simulation, kv: &common::Args) -> String {
    let rule = kv
        .get("walls")
        .cloned()
        .unwrap_or_else(|| "geometry".into());
    let geometric = match rule.as_str() {
        "geometry" => true,
        "nearest" => false,
        r => panic!("unknown walls={r} (geometry|nearest)"),
    };
    let ff = sim.forcefield.as_mut().unwrap();
    let form = ff.stress_form();
    if form.rigid_walls {
        ff.set_stress_form(StressForm {
            wall_geometry: geometric,
            mirror_wall_pressure: kv
                .get("mirror")
                .map_or(form.mirror_wall_pressure, |m| m == "1"),
            ..form
        });
    }
    rule
}

/// The flat wall tilted by `atan(L_y/L_x)` (`geom=tilted lx=2 ly=1`): the flat-wall
/// measurement (meniscus-analysis `contact_angle`) in the wall's frame.
#[allow(clippy::too_many_arguments)]
fn tilted(
    nx: usize,
    t_end: f64,
    samples: usize,
    wall: WallModel,
    young: f64,
    box_size: [f64; 2],
    c0: f64,
    kv: &common::Args,
) {
    let diag = kv.has("diag");
    let case = TiltedCase {
        wall,
        box_size,
        c0,
        start_angle: kv.get("start").map(|a| a.parse().expect("start=ANGLE")),
        wall_lattice: wall_lattice(kv),
        radius: kv.num("r", TiltedCase::default().radius),
    };
    let (mut sim, geo) = droplet_on_tilted_wall(nx, &case);
    let walls = set_wall_rule(&mut sim, kv);
    let [lx, ly] = box_size;
    let period = lx * ly / lx.hypot(ly);
    let thick = geo.thickness;
    let (o, nrm) = (geo.surface, geo.normal);
    // wall frame: x' along the wall, y' along the normal, from the surface point
    let frame = |x: DVec3| geo.to_wall_frame(x, box_size);
    let truth = |x: DVec3| {
        let s = (nrm[0] * (x.x - o[0]) + nrm[1] * (x.y - o[1])).rem_euclid(period);
        let n = DVec3::new(nrm[0], nrm[1], 0.0);
        let below = period - thick - s;
        if s <= below {
            (n, s)
        } else {
            (-n, below)
        }
    };
    let depth = 2.0 * geo.dx;
    let ideal = 2.0 * (0.5 * depth) * lx.hypot(ly);
    let tilt = ly.atan2(lx).to_degrees();
    println!(
        "nx={nx} tilted wall {tilt:.2}° box {lx}x{ly} walls={walls} wall={wall:?} \
         young={young:.2} dt={:.4e} particles={}",
        sim.dt,
        sim.particles.n_local()
    );
    if diag {
        sim.run(0, &mut NoHooks).unwrap(); // set-up: the wall geometry
        wall_view(&sim, geo.dx, truth, ideal, box_size, "start");
    }
    let n_steps = (t_end / sim.dt).round() as u64;
    let per = (n_steps / samples as u64).max(1);
    println!("     t    fit°    cap°   left°  right°   x_c/dx   u_max");
    let mut params = ContactAngleParams::new(2u32, geo.dx, WallSurface::Height(0.0));
    params.wall_type = Some(3);
    // the two contact points separately: the curved analysis with the wall line as a circle
    // of radius 10⁶ (its flat limit is checked to 10⁻⁵°), half fits split at the axis
    let flat = CircularWall {
        center: [0.0, -1e6],
        radius: 1e6,
    };
    let mut halves = CurvedParams::new(2u32, geo.dx, flat);
    halves.wall_type = Some(3);
    let mut late: Vec<[f64; 6]> = Vec::new();
    let t0 = std::time::Instant::now();
    common::in_chunks(&mut sim, n_steps, per, |sim| {
        let p = &sim.particles;
        let n = p.n_local();
        let (xs, ys): (Vec<f64>, Vec<f64>) = p.x[..n].iter().map(|&x| frame(x)).unzip();
        let umax = (0..n)
            .filter(|&i| p.kind[i] != 3)
            .map(|i| p.v[i].length())
            .fold(0.0, f64::max);
        let (fit, cap, xc) = match contact_angle(&xs, &ys, &p.kind[..n], &params) {
            Ok(ca) => (ca.theta_fit_deg, ca.theta_cap_deg, ca.center[0] / geo.dx),
            Err(e) => {
                println!("   (no angle: {e})");
                (f64::NAN, f64::NAN, f64::NAN)
            }
        };
        let (left, right) = match contact_angle_on_circle(&xs, &ys, &p.kind[..n], &halves) {
            Ok(m) => {
                let side = |k: usize| m.sides[k].map_or(f64::NAN, |c| c.theta_deg);
                (side(0), side(1))
            }
            Err(_) => (f64::NAN, f64::NAN),
        };
        println!(
            "{:6.3} {fit:7.2} {cap:7.2} {left:7.2} {right:7.2} {xc:8.2} {umax:7.4}",
            sim.time
        );
        if sim.time >= 0.5 * t_end - 1e-12 {
            late.push([fit, cap, umax, left, right, xc]);
        }
    });
    if diag {
        wall_view(&sim, geo.dx, truth, ideal, box_size, "end");
    }
    let m = |k: usize| late.iter().map(|r| r[k]).sum::<f64>() / late.len() as f64;
    let sd = |k: usize| {
        let mean = m(k);
        (late.iter().map(|r| (r[k] - mean).powi(2)).sum::<f64>() / late.len() as f64).sqrt()
    };
    println!(
        "RESULT nx={nx} tilted={tilt:.2} walls={walls} young={young:.2} fit={:.2}±{:.2} cap={:.2} \
         left={:.2}±{:.2} right={:.2}±{:.2} x_c={:.1}dx err_fit={:+.2} u_max={:.4} samples={} \
         wall_s={:.0}",
        m(0),
        sd(0),
        m(1),
        m(3),
        sd(3),
        m(4),
        sd(4),
        m(5),
        m(0) - young,
        m(2),
        late.len(),
        t0.elapsed().as_secs_f64()
    );
}
