//! Wetting against Young's law (docs/wetting.md): the lecture's droplet on a wall with the
//! corrected pair-tension model, the contact angle as an input, the reference's stress
//! behind its keyword, and the corrected terms equal in the fused and the general passes.
//!
//! Law: Young, `cos θ = (α_gw − α_dw)/α_gd`, θ through the droplet, measured by a circle fit
//! to the droplet surface above the wall (meniscus-analysis `contact_angle`), averaged over
//! the second half of the run. At nx = 40 (R/dx = 7.5; h = 3dx spans 40 % of the radius) the
//! measured errors for 45°–120° are below 1.5° but single snapshots scatter by ±1–2° (the
//! droplet is not at rest: capillary waves and the acoustic field of the initial relaxation,
//! c = 10), so the tolerance is 3° (mean of 10 snapshots); the 2° target belongs to nx = 121 and
//! is checked by the commands in docs/wetting.md.

mod common;
use common::{each_late_sample, tensions};
use meniscus_analysis::contact_angle::{
    contact_angle, ContactAngle, ContactAngleParams, WallSurface,
};
use meniscus_analysis::sessile::{fit_droplet_profile, ProfileFit};
use research::{WallModel, WettingCase};
use sph::*;

/// Runs `case` at `nx` to `t_end` and returns the mean circle-fit angle over the second half
/// (10 samples) and the largest fluid speed seen there.
fn angle(nx: usize, case: &WettingCase, t_end: f64) -> (f64, f64) {
    let (mut sim, ylo) = research::wetting(nx, case);
    let mut acc = Vec::new();
    let mut umax: f64 = 0.0;
    each_late_sample(&mut sim, t_end, 20, |sim| {
        acc.push(measure(sim, nx, ylo).theta_fit_deg);
        let p = &sim.particles;
        for i in 0..p.n_local() {
            if p.kind[i] != 3 {
                umax = umax.max(p.v[i].length());
            }
        }
    });
    (acc.iter().sum::<f64>() / acc.len() as f64, umax)
}

/// The particles' x and y, and the measuring parameters for the droplet (type 2) on the
/// bottom wall (type 3, surface at `ylo`).
fn droplet_on_wall(
    sim: &Simulation,
    nx: usize,
    ylo: f64,
) -> (Vec<f64>, Vec<f64>, ContactAngleParams<u32>) {
    let p = &sim.particles;
    let m = p.n_local();
    let xs: Vec<f64> = p.x[..m].iter().map(|x| x.x).collect();
    let ys: Vec<f64> = p.x[..m].iter().map(|x| x.y).collect();
    let mut params = ContactAngleParams::new(2u32, 1.0 / nx as f64, WallSurface::Height(ylo));
    params.wall_type = Some(3);
    (xs, ys, params)
}

/// The circle fit and the cap height and width of the droplet.
fn measure(sim: &Simulation, nx: usize, ylo: f64) -> ContactAngle {
    let (xs, ys, params) = droplet_on_wall(sim, nx, ylo);
    let kinds = &sim.particles.kind[..xs.len()];
    contact_angle(&xs, &ys, kinds, &params).unwrap()
}

/// The Young–Laplace profile fit (capillary length `ell`) of the droplet.
fn profile_fit(sim: &Simulation, nx: usize, ylo: f64, ell: f64) -> ProfileFit {
    let (xs, ys, params) = droplet_on_wall(sim, nx, ylo);
    let kinds = &sim.particles.kind[..xs.len()];
    fit_droplet_profile(&xs, &ys, kinds, &params, ell).unwrap()
}

/// Corrected pair tensions (default `sph/surfacetension`): three Young angles at nx = 40.
#[test]
fn pair_tensions_obey_young() {
    const TOL: f64 = 3.0; // nx = 40; see the module doc
    for (gw, dw) in [(1.0, 0.5), (1.0, 1.0), (1.0, 1.5)] {
        let young = physics::wetting::young_angle_deg(1.0, gw, dw);
        let (theta, umax) = angle(40, &tensions(1.0, gw, dw), 0.5);
        println!("pair tensions α_gw = {gw}, α_dw = {dw}: Young {young:.1}°, measured {theta:.2}°, u_max {umax:.3}");
        assert!((theta - young).abs() < TOL, "{theta} vs {young}");
    }
}

/// The contact angle as an input (`sph/contactangle`): three angles at nx = 40. Beyond 120°
/// the model is biased towards dewetting at this resolution (135° gives 138.5° at nx = 40,
/// docs/wetting.md), so the obtuse angle tested is 120°.
#[test]
fn prescribed_angle_is_reached() {
    const TOL: f64 = 3.0; // nx = 40; see the module doc
    for theta in [45.0, 90.0, 120.0] {
        let case = WettingCase {
            wall: WallModel::Angle { theta, gd: 1.0 },
            ..WettingCase::default()
        };
        let (got, umax) = angle(40, &case, 0.5);
        println!("prescribed {theta}°: measured {got:.2}°, u_max {umax:.3}");
        assert!((got - theta).abs() < TOL, "{got} vs {theta}");
    }
}

/// The angle model stays put with gravity on both fluids. Gas and droplet have the same
/// density, so the droplet's weight is balanced by buoyancy (Bond number 0): this checks
/// that the hydrostatic pressure (ρ g H ≈ 1 across the droplet) does not disturb the wall
/// model (no blow-up, the angle within 3° of the prescribed one; measured 58.1° at nx = 40,
/// 58.5° without gravity; 59.77° with the pair-averaged band weight of docs/wetting.md §5.5). The Bond-number test is `bond_number_one_drop_has_the_young_laplace_shape`.
#[test]
fn prescribed_angle_with_gravity() {
    let case = WettingCase {
        wall: WallModel::Angle {
            theta: 60.0,
            gd: 1.0,
        },
        gravity: 5.0,
        ..WettingCase::default()
    };
    let (got, umax) = angle(40, &case, 0.5);
    println!("prescribed 60° with g = 5: measured {got:.2}°, u_max {umax:.3}");
    assert!((got - 60.0).abs() < 3.0, "{got}");
}

/// The initial cap of `WettingCase::start_angle` (no run): the circle has the half-disc's
/// area and meets the wall at θ (exact), and the lattice droplet built from it keeps the area
/// and the angle as the analysis measures it. At nx = 120 the staircase of the lattice gives
/// at most 0.9° (160°) and 1.1 % area (measured for 20°–160°), hence 1.5° and 2 %; at nx = 40
/// the lattice cap alone is off by up to 5.8° (135°), which is why the runs below are compared
/// with the target, not with their own start.
#[test]
fn cap_start_has_the_area_and_the_angle() {
    const NX: usize = 120;
    const AREA_TOL: f64 = 0.02;
    const START_TOL: f64 = 1.5;
    let r = 0.1875;
    let area0 = 0.5 * std::f64::consts::PI * r * r;
    for theta in [20.0, 30.0, 45.0, 60.0, 90.0, 120.0, 135.0, 150.0, 160.0] {
        let (big_r, yc) = research::cap_of_half_disc_area(r, theta);
        let t = f64::to_radians(theta);
        assert!((big_r * big_r * (t - t.sin() * t.cos()) / area0 - 1.0).abs() < 1e-12);
        assert!(((-yc / big_r).acos() - t).abs() < 1e-12);
        let case = WettingCase {
            start_angle: Some(theta),
            ..WettingCase::default()
        };
        let (sim, ylo) = research::wetting(NX, &case);
        let p = &sim.particles;
        let m = p.n_local();
        let dx = 1.0 / NX as f64;
        let area = p.kind[..m].iter().filter(|&&k| k == 2).count() as f64 * dx * dx;
        let xs: Vec<f64> = p.x[..m].iter().map(|x| x.x).collect();
        let ys: Vec<f64> = p.x[..m].iter().map(|x| x.y).collect();
        let mut params = ContactAngleParams::new(2u32, dx, WallSurface::Height(ylo));
        params.wall_type = Some(3);
        let got = contact_angle(&xs, &ys, &p.kind[..m], &params)
            .unwrap()
            .theta_fit_deg;
        println!("cap {theta}°: lattice angle {got:.2}°, area {area:.5} (half-disc {area0:.5})");
        assert!((area / area0 - 1.0).abs() < AREA_TOL, "{area} vs {area0}");
        assert!((got - theta).abs() < START_TOL, "{got} vs {theta}");
    }
}

/// Angles outside 45°–135° need the cap start (`WettingCase::start_angle`): from the
/// half-disc the droplet would spend the whole run spreading or dewetting. Each run starts
/// on the far side of the target, so the droplet has to move to pass: a droplet that stuck at
/// its start, went the wrong way or detached fails. Law: Young (θ = the input, or
/// cos θ = (α_gw − α_dw)/α_gd). The tolerances are the measured equilibrium bias at nx = 40
/// plus the scatter, not the 2° target: the force balance is off by a few per cent at this
/// resolution and Young's θ is ill-conditioned near 0° and 180° (dθ = −d(cos θ)/sin θ), and the
/// droplets are few particles thick (the 30° cap is 4dx high with h = 3dx; the 150° cap of
/// r = 0.3 is 8.6dx wide). Measured (docs/wetting.md §5, `wetting_scan`): 30° settles at
/// 23.3° at nx = 40 (`nx=40 t=1.5 theta=30 start=cap`, flat) but 29.7° at nx = 121; 150°
/// (r = 0.3) at 159.4° at nx = 40 (`nx=40 t=1.0 theta=150 r=0.3 start=135`).
fn from_cap(wall: WallModel, start: f64, radius: f64) -> WettingCase {
    WettingCase {
        wall,
        start_angle: Some(start),
        radius,
        ..WettingCase::default()
    }
}

/// The angle input at 30°, started as a 45° cap (measured at T = 0.5: 32.5°, still
/// spreading, 33.89° with the pair-averaged band weight; equilibrium at nx = 40 23.3°, so 8°).
#[test]
fn prescribed_30_degrees_from_a_45_degree_cap() {
    const TOL: f64 = 8.0;
    let wall = WallModel::Angle {
        theta: 30.0,
        gd: 1.0,
    };
    let (got, umax) = angle(40, &from_cap(wall, 45.0, 0.1875), 0.5);
    println!("prescribed 30° from a 45° cap: measured {got:.2}°, u_max {umax:.3}");
    assert!((got - 30.0).abs() < TOL, "{got} vs 30");
}

/// The angle input at 150° (r = 0.3), started as a 135° cap, with the sound speed of Morris's
/// condition on the equilibrium cap's Laplace pressure (density within 1 %: c = 21.5 instead of
/// the lecture's 10, under which the droplet is 5 % denser than the gas and the angle lands
/// 4–10° too high: 154.1° here, docs/wetting.md §5.1). Measured at T = 0.5: 147.4°, still
/// dewetting (+11°/t), so 5° (146.30° with the pair-averaged band weight).
#[test]
fn prescribed_150_degrees_from_a_135_degree_cap() {
    const TOL: f64 = 5.0;
    let wall = WallModel::Angle {
        theta: 150.0,
        gd: 1.0,
    };
    let mut case = from_cap(wall, 135.0, 0.3);
    let r_eq = research::cap_of_half_disc_area(0.3, 150.0).0;
    case.c0 = research::laplace_sound_speed(1.0, r_eq, 1.0, 0.01, 2);
    let (got, umax) = angle(40, &case, 0.5);
    println!(
        "prescribed 150° from a 135° cap, c = {:.1}: measured {got:.2}°, u_max {umax:.3}",
        case.c0
    );
    assert!((got - 150.0).abs() < TOL, "{got} vs 150");
}

/// Pair tensions with another gas–droplet tension, α = 0.5, 0.5, 0.933: Young 150°, reached
/// from both sides (r = 0.3; measured at T = 0.5: 143.5° from a 135° cap, still dewetting,
/// and 158.1° from a 165° cap, still spreading; 11° as for the angle input; 143.84° and
/// 156.45° with the pair-averaged band weight).
#[test]
fn pair_tensions_young_150_degrees_from_both_sides() {
    const TOL: f64 = 11.0;
    let (gd, gw, dw) = (0.5, 0.5, 0.9330127);
    let young = physics::wetting::young_angle_deg(gd, gw, dw);
    for start in [135.0, 165.0] {
        let wall = WallModel::Tensions { gd, gw, dw };
        let (got, umax) = angle(40, &from_cap(wall, start, 0.3), 0.5);
        println!(
            "α = {gd}, {gw}, {dw} (Young {young:.2}°) from a {start}° cap: measured {got:.2}°, \
             u_max {umax:.3}"
        );
        assert!((got - young).abs() < TOL, "{got} vs {young}");
    }
}

/// The reference's stress (`sph/surfacetension/reference`) keeps the reference's miss: case 2
/// (Young 60°) sits several degrees too high (the reference program gives 64.6° at nx = 60).
#[test]
fn reference_keyword_keeps_the_reference_miss() {
    let case = WettingCase {
        reference: true,
        ..tensions(1.0, 1.0, 0.5)
    };
    let (theta, _) = angle(40, &case, 0.5);
    println!("reference stress, case 2: {theta:.2}° (Young 60°)");
    assert!(theta > 62.0, "{theta}");
}

/// The corrected stress, the rigid-wall terms and the held wall density give the same
/// trajectory in the fused and in the general passes, with and without the mirrored wall
/// pressure.
#[test]
fn corrected_wetting_fused_matches_general() {
    // also with the option `mirror_wall_pressure`, which both paths implement
    let run = |fused: bool, mirror: bool| {
        let (mut sim, _) = research::wetting(30, &tensions(1.0, 1.0, 0.5));
        sim.fused_enabled = fused;
        let ff = sim.forcefield.as_mut().unwrap();
        ff.set_stress_form(StressForm {
            mirror_wall_pressure: mirror,
            ..ff.stress_form()
        });
        sim.run(60, &mut NoHooks).unwrap();
        let p = &sim.particles;
        let mut v: Vec<(u64, DVec3, f64)> = (0..p.n_local())
            .map(|i| (p.id[i], p.x[i], p.rho[i]))
            .collect();
        v.sort_by_key(|t| t.0);
        v
    };
    let largest = |a: &[(u64, DVec3, f64)], b: &[(u64, DVec3, f64)]| {
        let mut worst: f64 = 0.0;
        for (x, y) in a.iter().zip(b) {
            assert_eq!(x.0, y.0);
            worst = worst.max((x.1 - y.1).length()).max((x.2 - y.2).abs());
        }
        worst
    };
    let runs: Vec<_> = [false, true]
        .into_iter()
        .map(|mirror| (run(true, mirror), run(false, mirror)))
        .collect();
    for (mirror, (a, b)) in [false, true].iter().zip(&runs) {
        let worst = largest(a, b);
        println!("fused vs general (wetting, mirror {mirror}): largest difference {worst:.2e}");
        assert!(worst < 1e-9);
    }
    // the option changes the result (in both paths alike)
    let moved = largest(&runs[0].0, &runs[1].0);
    println!("mirrored wall pressure moves the state by {moved:.2e}");
    assert!(moved > 1e-6);
}

/// Bond number 1: gravity on the droplet only (a weightless gas), g = α/(ρR²) with R the
/// half-disc's radius 0.1875, θ = 90° as input, started as a cap at 90°, T = 1 (10 samples over
/// the second half). Law: the 2-D Young–Laplace profile under gravity with the droplet's area
/// and θ (meniscus-analysis `sessile`), which is 11 % lower and 13 % wider than the circular
/// cap of the same area. Measured at nx = 40: height +0.3 %, base width +1.6 % of the
/// profile's. Tolerance 4 %: the height and width come from the outermost particles ± dx/2,
/// uncertain by about a quarter spacing (0.006, 4 % of the height at nx = 40), and a drop that
/// kept its circular shape misses by 11–13 %. Sound speed 25, so that the hydrostatic and
/// Laplace pressures compress the droplet by under 2 %. The angle of the Young–Laplace profile
/// fitted to the whole interface (`sessile::fit_droplet_profile`; the circle fit reads 72° on
/// this drop) must be within the 2° of the input: measured 89.69°; the fit itself is
/// good to 0.5° at 90° on lattice drops of known angle (its own test).
#[test]
fn bond_number_one_drop_has_the_young_laplace_shape() {
    use meniscus_analysis::sessile::sessile_drop_2d;
    let nx = 40;
    let g = 1.0 / 0.1875f64.powi(2);
    let case = WettingCase {
        wall: WallModel::Angle {
            theta: 90.0,
            gd: 1.0,
        },
        gravity: g,
        weightless_gas: true,
        c0: 25.0,
        start_angle: Some(90.0),
        ..WettingCase::default()
    };
    let (mut sim, ylo) = research::wetting(nx, &case);
    let dx = 1.0 / nx as f64;
    let ell = (1.0 / g).sqrt();
    let (mut height, mut width, mut theta, mut k) = (0.0, 0.0, 0.0, 0.0);
    each_late_sample(&mut sim, 1.0, 20, |sim| {
        let ca = measure(sim, nx, ylo);
        height += ca.height;
        width += ca.base_width;
        theta += profile_fit(sim, nx, ylo, ell).theta_deg;
        k += 1.0;
    });
    let (height, width, theta) = (height / k, width / k, theta / k);
    let p = &sim.particles;
    let area = p.kind[..p.n_local()].iter().filter(|&&t| t == 2).count() as f64 * dx * dx;
    let want = sessile_drop_2d(90.0, area, ell);
    let circle = sessile_drop_2d(90.0, area, f64::INFINITY);
    println!(
        "Bond 1, 90°: height {height:.4} (Young–Laplace {:.4}, circle {:.4}), base {width:.4} \
         (Young–Laplace {:.4}, circle {:.4}), angle of the fitted profile {theta:.2}°",
        want.height, circle.height, want.base_width, circle.base_width
    );
    assert!(
        (theta - 90.0).abs() < 2.0,
        "profile-fit angle {theta} vs 90"
    );
    assert!(
        (height / want.height - 1.0).abs() < 0.04,
        "height {height} vs {}",
        want.height
    );
    assert!(
        (width / want.base_width - 1.0).abs() < 0.04,
        "base {width} vs {}",
        want.base_width
    );
}

/// Spurious currents (issue 4, item 5; docs/wetting.md §5.5, §6.1). Law: a droplet at its
/// equilibrium shape is at rest, u = 0, so every speed is an error; measured as the capillary
/// number Ca = η u_max/α_gd of the mean over the second half of the per-sample largest fluid
/// speed (10 samples of t ∈ [0.3, 0.6]). Case 2 (Young 60°) from a cap at 60°, nx = 40, c = 10:
/// with each particle's own band weight (the earlier model) Ca = 1.14e-2 (58.97°);
/// with the pair-averaged weight (the default) 8.49e-3 (59.02°); with that and the largest
/// background pressure the time step allows (`stable_background_pressure`: 614) 6.93e-3
/// (61.75°). The bounds (the default at most 0.85 of the old weight's, measured 0.745; the
/// background pressure below 8e-3 and at most 0.95 of the default's, measured 0.82) are those
/// measurements with a margin for the scatter of a 10-sample mean (±10 %): regression bounds
/// on a model error that does not vanish with resolution, not a convergence check. The option
/// pins the contact line (hysteresis ±3° at nx = 60) and so moves the angle (+2.7° here): the
/// angle is checked within 4° only.
#[test]
fn pair_band_and_background_pressure_lower_the_spurious_currents() {
    let nx = 40;
    let run = |case: &WettingCase, form: StressForm| {
        let (mut sim, ylo) = research::wetting(nx, case);
        sim.forcefield.as_mut().unwrap().set_stress_form(form);
        let (mut u, mut theta, mut k) = (0.0, 0.0, 0.0);
        each_late_sample(&mut sim, 0.6, 20, |sim| {
            let p = &sim.particles;
            u += (0..p.n_local())
                .filter(|&i| p.kind[i] != 3)
                .map(|i| p.v[i].length())
                .fold(0.0, f64::max);
            theta += measure(sim, nx, ylo).theta_fit_deg;
            k += 1.0;
        });
        (0.05 * u / k, theta / k)
    };
    let lecture = WettingCase {
        start_angle: Some(60.0),
        ..tensions(1.0, 1.0, 0.5)
    };
    let dt = research::wetting(nx, &lecture).0.dt;
    let p_bg = research::stable_background_pressure(1.0 / nx as f64, dt, 1.0);
    let damped = WettingCase {
        background_pressure: Some(p_bg),
        ..lecture
    };
    let own_weight = StressForm {
        pair_band: false,
        ..StressForm::CORRECTED
    };
    let (ca_own, theta_own) = run(&lecture, own_weight);
    let (ca0, theta0) = run(&lecture, StressForm::CORRECTED);
    let (ca, theta) = run(&damped, StressForm::CORRECTED);
    println!(
        "case 2 from a 60° cap, nx = {nx}: Ca = {ca_own:.2e} ({theta_own:.2}°) with the \
         particles' own band weight, {ca0:.2e} ({theta0:.2}°) with the pair weight at \
         p(ρ₀) = 100, {ca:.2e} ({theta:.2}°) at p(ρ₀) = {p_bg:.0}"
    );
    assert!(ca0 < 0.85 * ca_own, "Ca = {ca0} against {ca_own}");
    assert!(ca < 8e-3, "Ca = {ca}");
    assert!(ca < 0.95 * ca0, "Ca = {ca} against {ca0}");
    assert!((theta0 - 60.0).abs() < 2.0, "{theta0} vs 60");
    assert!((theta - 60.0).abs() < 4.0, "{theta} vs 60");
}
