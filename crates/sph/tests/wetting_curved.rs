//! Wetting on a curved wall (docs/wetting-curved.md): a droplet on a rigid cylinder with the
//! contact angle as an input (`sph/contactangle`) reaches that angle.
//!
//! Law: without gravity the equilibrium droplet on a cylinder is a circular arc that meets the
//! cylinder at Young's angle (the wall's curvature does not enter the local balance at the
//! contact line), measured by meniscus-analysis `contact_angle_curved` (circle fit to the
//! droplet–gas interface farther than 2dx from the wall, intersected with the wall circle),
//! averaged over the second half of the run. Case: `cases::cylinder::droplet_on_cylinder`,
//! R_c = 0.2, the lecture's droplet area, starting at 90°, the wall on concentric rings
//! (a smooth wall surface; the square-lattice staircase wall misses Young by 10–35°, see the
//! docs: that is a known defect, not tested here).
//!
//! Tolerance 5° at nx = 48 (R_c/dx = 9.6, h = 3dx): measured with this set-up (T = 0.6,
//! `wetting_cylinder nx=48 t=0.6 theta=… wall=rings samples=20`) 56.07 ± 0.97° for 60° and
//! 120.46 ± 1.25° for 120°; the 60° error falls with resolution (−7.4° at nx = 40, −3.9° at
//! nx = 48, −2.4° at nx = 60), and single lattice snapshots at this resolution are measured
//! to about ±3° (the analysis' coarse synthetic check), so 5° is the measured error plus its
//! scatter, not a margin for a model that does nothing: a droplet that kept its initial 90°
//! would fail both angles by 30°.

use meniscus_analysis::contact_angle_curved::{
    contact_angle_on_circle, CircularWall, CurvedParams,
};
use sph::cases::cylinder::{droplet_on_cylinder, CylinderCase, WallLattice};
use sph::cases::WallModel;
use sph::*;

/// Runs the droplet on the ring cylinder with input angle `theta` at `nx` to `t_end` and
/// returns the mean whole-interface angle over the second half (10 samples) and the largest
/// fluid speed seen there.
fn angle(nx: usize, theta: f64, t_end: f64) -> (f64, f64) {
    let case = CylinderCase {
        wall: WallModel::Angle { theta, gd: 1.0 },
        wall_lattice: WallLattice::Rings,
        ..CylinderCase::default()
    };
    let (mut sim, geo) = droplet_on_cylinder(nx, &case);
    let n = (t_end / sim.dt).round() as u64;
    let samples = 20;
    let per = n / samples;
    sim.run(per, &mut NoHooks).unwrap();
    let wall = CircularWall {
        center: geo.center,
        radius: geo.radius,
    };
    let mut params = CurvedParams::new(2u32, geo.dx, wall);
    params.wall_type = Some(3);
    let (mut acc, mut umax) = (Vec::new(), 0.0f64);
    for k in 1..samples {
        for _ in 0..per {
            sim.step(&mut NoHooks).unwrap();
        }
        if k < samples / 2 {
            continue;
        }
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
    }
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
