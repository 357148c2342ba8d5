//! The lecture's contact-angle case (reference example contact_angle) at reduced resolution.

mod common;
use common::*;
use meniscus_analysis::contact_angle::{contact_angle, ContactAngleParams, WallSurface};
use sph::*;

/// Builds the lecture's geometry: box (1 + 6dx)², walls of 3 rows at bottom and top (type 3),
/// gas (type 1), half-disc droplet R = 0.1875 on the bottom wall (type 2); ρ = 1, c = 10,
/// η = 0.05 for all, α_gd = α_gw = 1, α_dw given.
fn lecture_case(nx: usize, alpha_dw: f64) -> (Simulation, f64) {
    let dx = 1.0 / nx as f64;
    let h = 3.0 * dx;
    let side = 1.0 + 6.0 * dx;
    let mut sim = lattice_box(2, [side, side, 0.0], dx, 3, [Boundary::Periodic; 3]);
    let (ylo, yhi) = (3.0 * dx, 1.0 + 3.0 * dx);
    let xc = 0.5 * side;
    for i in 0..sim.particles.n_local() {
        let x = sim.particles.x[i];
        if x.y < ylo || x.y > yhi {
            sim.particles.kind[i] = 3;
            sim.particles.mask[i] |= 2; // group "wall"
        } else if (x.x - xc).powi(2) + (x.y - ylo).powi(2) <= 0.1875f64.powi(2) {
            sim.particles.kind[i] = 2;
        }
    }
    let ph = Phase {
        rho0: 1.0,
        c0: 10.0,
        eta: 0.05,
        gamma: 1.0,
        pb: 0.0,
    };
    let a = vec![
        vec![0.0; 4],
        vec![0.0, 0.0, 1.0, 1.0],
        vec![0.0, 1.0, 0.0, alpha_dw],
        vec![0.0, 1.0, alpha_dw, 0.0],
    ];
    multiphase_stack(&mut sim, h, &[ph, ph, ph], &a, true);
    for k in 1..=3 {
        set_phase_density(&mut sim, k, 1.0, dx);
    }
    sim.add_fix(NamedFix {
        id: "wall".into(),
        group: 2,
        fix: Fix::SetForce {
            f: [Some(Value::Const(0.0)); 3],
            region: None,
        },
    });
    integrate_all(&mut sim);
    // the capillary limit with the largest tension (the reference leaves α_dw out)
    sim.dt = timestep::min_of(&[
        timestep::viscous(dx, 1.0, 0.05),
        timestep::capillary(dx, 1.0, 1f64.max(alpha_dw)),
        timestep::acoustic(dx, 10.0),
    ]);
    (sim, ylo)
}

/// Test 8 of the engine issue: case 1 (α_dw = 1.5, Young 120°) and case 2 (α_dw = 0.5,
/// Young 60°) at nx = 40 run to t = 0.5 without blow-up; the mass of each phase is exactly
/// conserved and the wall does not move; the measured angle is printed. The accuracy target
/// (within 2° of Young) belongs to the wetting work; here only the side of 90° is asserted,
/// which any working pair-tension model must get right.
#[test]
fn lecture_cases_run_and_wet() {
    for (alpha_dw, young) in [(1.5, 120.0), (0.5, 60.0)] {
        let nx = 40;
        let (mut sim, ylo) = lecture_case(nx, alpha_dw);
        let mass = |s: &Simulation, k: u32| -> (f64, usize) {
            let p = &s.particles;
            let sel: Vec<usize> = (0..p.n_local()).filter(|&i| p.kind[i] == k).collect();
            (sel.iter().map(|&i| p.mass[i]).sum(), sel.len())
        };
        let before: Vec<(f64, usize)> = (1..=3).map(|k| mass(&sim, k)).collect();
        let wall0: Vec<(u64, DVec3)> = {
            let p = &sim.particles;
            (0..p.n_local())
                .filter(|&i| p.kind[i] == 3)
                .map(|i| (p.id[i], p.x[i]))
                .collect()
        };
        let n = (0.5 / sim.dt).round() as u64;
        sim.run(n, &mut NoHooks).unwrap();
        let after: Vec<(f64, usize)> = (1..=3).map(|k| mass(&sim, k)).collect();
        assert_eq!(before, after);
        let p = &sim.particles;
        for (id, x0) in wall0 {
            let i = p.index_of_id(id).unwrap();
            assert_eq!(p.x[i], x0, "wall particle {id} moved");
        }
        let xs: Vec<f64> = p.x[..p.n_local()].iter().map(|x| x.x).collect();
        let ys: Vec<f64> = p.x[..p.n_local()].iter().map(|x| x.y).collect();
        let mut params = ContactAngleParams::new(2u32, 1.0 / nx as f64, WallSurface::Height(ylo));
        params.wall_type = Some(3);
        let ca = contact_angle(&xs, &ys, &p.kind[..p.n_local()], &params).unwrap();
        let umax = max_speed(&sim);
        println!(
            "contact angle nx = {nx}, α_dw = {alpha_dw}: circle fit {:.1}°, 2atan(2H/W) {:.1}°, Young {young}°; max speed {umax:.3}",
            ca.theta_fit_deg, ca.theta_cap_deg
        );
        assert!((ca.theta_fit_deg - 90.0).signum() == (young - 90.0_f64).signum());
    }
}
