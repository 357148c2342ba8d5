//! The lecture's contact-angle case (reference example contact_angle) at reduced resolution.

mod common;
use common::max_speed;
use meniscus_analysis::contact_angle::{contact_angle, ContactAngleParams, WallSurface};
use sph::*;

/// Test 8 of the engine issue: case 1 (α_dw = 1.5, Young 120°) and case 2 (α_dw = 0.5,
/// Young 60°) at nx = 40 run to t = 0.5 without blow-up; the mass of each phase is exactly
/// conserved and the wall does not move; the measured angle is printed. The accuracy target
/// (within 2° of Young) belongs to the wetting work; here only the side of 90° is asserted,
/// which any working pair-tension model must get right.
#[test]
fn lecture_cases_run_and_wet() {
    for (alpha_dw, young) in [(1.5, 120.0), (0.5, 60.0)] {
        let nx = 40;
        let (mut sim, ylo) = research::contact_angle(nx, alpha_dw);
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
