//! Wetting on curved and tilted walls (docs/wetting-curved.md): a droplet on a rigid cylinder,
//! and on a flat wall cut from the lattice at an angle, with the contact angle as an input
//! (`sph/contactangle`) reaches that angle.
//!
//! Law: without gravity the equilibrium droplet on a cylinder is a circular arc that meets the
//! cylinder at Young's angle (the wall's curvature does not enter the local balance at the
//! contact line), measured by meniscus-analysis `contact_angle_curved` (circle fit to the
//! droplet–gas interface farther than 2dx from the wall, intersected with the wall circle),
//! averaged over the second half of the run. Case: `research::cylinder::droplet_on_cylinder`,
//! R_c = 0.2, the lecture's droplet area, starting at 90°, the wall on concentric rings
//! (a smooth wall surface). A flat wall cut from the lattice at 26.57° is tested below
//! (`prescribed_angle_on_a_tilted_lattice_wall`).
//!
//! Tolerance 5° at nx = 48 (R_c/dx = 9.6, h = 3dx): measured with this set-up (T = 0.6,
//! `wetting_cylinder nx=48 t=0.6 theta=… wall=rings samples=20`) 56.07 ± 0.97° for 60° and
//! 120.46 ± 1.25° for 120°, and by this test 55.76° and 120.72° (55.90°, 120.55° with the
//! nearest-particle wall rule, which is exact on rings; 55.59° and 122.38° since the
//! contact-line force's pair-averaged band weight, docs/wetting.md §5.5); the 60° error falls with resolution (−7.4° at nx = 40, −3.9° at
//! nx = 48, −2.4° at nx = 60), and single lattice snapshots at this resolution are measured
//! to about ±3° (the analysis' coarse synthetic check), so 5° is the measured error plus its
//! scatter, not a margin for a model that does nothing: a droplet that kept its initial 90°
//! would fail both angles by 30°.

mod common;
use common::each_late_sample;
use meniscus_analysis::contact_angle_curved::{
    contact_angle_on_circle, CircularWall, CurvedParams,
};
use research::cylinder::{droplet_on_cylinder, CylinderCase, WallLattice};
use research::WallModel;
use sph::*;

/// Runs the droplet on the ring cylinder with input angle `theta` at `nx` to `t_end` and
/// returns the mean whole-interface angle over the second half (10 samples) and the largest
/// fluid speed seen there.
fn angle(nx: usize, theta: f64, t_end: f64) -> (f64, f64) {
    let case = CylinderCase {
        wall: WallModel::Angle { theta, gd: 1.0 },
        wall_lattice: WallLattice::Rows,
        ..CylinderCase::default()
    };
    let (mut sim, geo) = droplet_on_cylinder(nx, &case);
    let wall = CircularWall {
        center: geo.center,
        radius: geo.radius,
    };
    let mut params = CurvedParams::new(2u32, geo.dx, wall);
    params.wall_type = Some(3);
    let (mut acc, mut umax) = (Vec::new(), 0.0f64);
    each_late_sample(&mut sim, t_end, 20, |sim| {
        let p = &sim.particles;
        let m = p.n_local();
        let xs: Vec<f64> = p.x[..m].iter().map(|x| x.x).collect();
        let ys: Vec<f64> = p.x[..m].iter().map(|x| x.y).collect();
        let ca = contact_angle_on_circle(&xs, &ys, &p.kind[..m], &params).unwrap();
        acc.push(ca.theta_fit_deg);
        for i in 0..m {
            if p.kind[i] != 3 {
                umax = umax.max(p.v[i].length());
            }
        }
    });
    (acc.iter().sum::<f64>() / acc.len() as f64, umax)
}

/// The contact angle as an input on a cylinder: 60° and 120° from a 90° start (module doc).
#[test]
fn prescribed_angle_on_a_cylinder() {
    const TOL: f64 = 5.0; // nx = 48; see the module doc
    for theta in [60.0, 120.0] {
        let (got, umax) = angle(48, theta, 0.6);
        println!("cylinder, prescribed {theta}°: measured {got:.2}°, u_max {umax:.3}");
        assert!((got - theta).abs() < TOL, "{got} vs {theta}");
    }
}

/// Runs the half-disc droplet on the flat wall cut from the lattice at atan(1/2) = 26.57°
/// (`research::cylinder::droplet_on_tilted_wall`, box 2 × 1) with input angle `theta` at `nx` to
/// `t_end`, with the wall normal and distance from the wall geometry (`geometric`) or from the
/// nearest wall particles, the wall particles on the lattice sites of the slab or on rows
/// parallel to it (`wall`), and returns the mean angle over the second half (10 samples),
/// measured in the wall's frame from its volume surface.
fn tilted_angle(nx: usize, theta: f64, t_end: f64, geometric: bool, wall: WallLattice) -> f64 {
    use meniscus_analysis::contact_angle::{contact_angle, ContactAngleParams, WallSurface};
    use research::cylinder::{droplet_on_tilted_wall, TiltedCase};
    let case = TiltedCase {
        wall: WallModel::Angle { theta, gd: 1.0 },
        wall_lattice: wall,
        ..TiltedCase::default()
    };
    let (mut sim, geo) = droplet_on_tilted_wall(nx, &case);
    let ff = sim.forcefield.as_mut().unwrap();
    ff.set_stress_form(StressForm {
        wall_geometry: geometric,
        ..ff.stress_form()
    });
    let frame = |x: DVec3| geo.to_wall_frame(x, case.box_size);
    let mut params = ContactAngleParams::new(2u32, geo.dx, WallSurface::Height(0.0));
    params.wall_type = Some(3);
    let mut acc = Vec::new();
    each_late_sample(&mut sim, t_end, 20, |sim| {
        let p = &sim.particles;
        let m = p.n_local();
        let (xs, ys): (Vec<f64>, Vec<f64>) = p.x[..m].iter().map(|&x| frame(x)).unzip();
        acc.push(
            contact_angle(&xs, &ys, &p.kind[..m], &params)
                .unwrap()
                .theta_fit_deg,
        );
    });
    acc.iter().sum::<f64>() / acc.len() as f64
}

/// The contact angle as an input on a flat wall cut from the lattice at 26.57° (a staircase
/// of period √5 dx, as a script's `region` + `create_atoms` cuts it): 60° and 120° from the
/// half-disc (90°), with the wall normal and distance from the wall geometry
/// (`sph::wall_geometry`), and the nearest-particle rule that preceded it missing 120°.
///
/// Law: Young's angle, the input θ, on a flat wall (the circle fit in the wall's frame, from
/// the wall's volume surface). Tolerance 4° at nx = 40 (T = 0.6, 10 samples): measured
/// 58.06° and 121.53° (errors −1.9°, +1.5°; 59.11° and 121.06° since the pair-averaged band
/// weight of the contact-line force, docs/wetting.md §5.5). This start reaches 62.6° / 122.5° at nx = 60 and
/// 63.8° (60°) at nx = 121 (docs/wetting-curved.md), because the staircase pins the contact
/// line (at nx = 60 a 60° droplet stays at 53.9° from a 50° cap and at 62.7° from a 70° one),
/// so 4° is the measured error at this resolution plus that spread, not a 2° target. The
/// nearest-particle rule, whose distance is 0.4–0.6 dx too small on this wall, gives 137.7°
/// here (17.7° off; 138.67° with the pair-averaged band weight), and 39.0° / 142.9° at nx = 60: the test tells the two apart by a factor
/// of four.
#[test]
fn prescribed_angle_on_a_tilted_lattice_wall() {
    const TOL: f64 = 4.0; // nx = 40; see the doc comment
    tilted_60_and_120(WallLattice::Square, "tilted lattice wall", TOL);
    let old = tilted_angle(40, 120.0, 0.6, false, WallLattice::Square);
    println!("tilted lattice wall, nearest-particle rule, prescribed 120°: measured {old:.2}°");
    assert!(old - 120.0 > 3.0 * TOL, "the nearest rule gave {old}");
}

/// The contact angle as an input on a flat wall tilted by 26.57° whose particles lie on rows
/// parallel to it (`WallLattice::Rows`: a smooth wall surface, the fluid still on the square
/// lattice), from the half-disc (90°).
///
/// Law: Young's angle, the input θ, on a flat wall, measured as in
/// `prescribed_angle_on_a_tilted_lattice_wall`. Tolerance 3° at nx = 40 (T = 0.6, 10 samples):
/// measured 58.48° and 120.34°; the window's standard deviation is about 0.5–1° at this
/// resolution, and the 60° error is a resolution error (on this wall it falls to −0.98° at
/// nx = 60 and −0.04° at nx = 121, docs/wetting-curved.md §7). A droplet that kept its start
/// would miss by 30°. On this wall the 120° droplet lands within 0.9° of Young at nx = 60
/// (from 120° and 90°) and at nx = 121 (from 120°, 130° and 90°), where the lattice-cut wall's
/// staircase stops it anywhere in 117.0°–123.8° at nx = 121, depending on the start.
#[test]
fn prescribed_angle_on_a_tilted_wall_of_rows() {
    const TOL: f64 = 3.0; // nx = 40; see the doc comment
    tilted_60_and_120(WallLattice::Rows, "tilted wall of rows", TOL);
}

/// The tilted wall `wall` at nx = 40 (T = 0.6, the wall geometry): 60° and 120° from the
/// half-disc each within `tol` of the input.
fn tilted_60_and_120(wall: WallLattice, label: &str, tol: f64) {
    for theta in [60.0, 120.0] {
        let got = tilted_angle(40, theta, 0.6, true, wall);
        println!("{label}, prescribed {theta}°: measured {got:.2}°");
        assert!((got - theta).abs() < tol, "{label}: {got} vs {theta}");
    }
}
