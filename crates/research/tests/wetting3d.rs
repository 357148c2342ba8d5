//! Wetting in 3-D (docs/wetting.md, "3-D: a spherical cap on a flat wall"): a sessile droplet
//! with the contact angle as input reaches Young's angle.
//!
//! Law: Young, `cos θ = (α_gw − α_dw)/α_gd`, θ through the droplet, measured by a sphere fit
//! to the droplet–gas interface above the wall (meniscus-analysis `contact_angle_3d`),
//! averaged over the second half of the run. The case is small (nx = 30 in a periodic box of
//! side 0.7 and wall gap 0.4: 7938 particles; hemisphere radius 0.2 = 6 dx, so the sphere's
//! radius is 5–9 dx and h = 3dx spans a third to a half of it). Each droplet starts as a cap
//! 15° from its target and must spread to it (spreading takes t ≈ 0.15 here, dewetting over
//! 0.4), so that a droplet that stays where it starts fails, and so does one that ignores its
//! input (the other target is 60° away).
//!
//! Tolerance 6°: at this resolution the 3-D droplet settles 2–5° below Young from either side
//! (docs/wetting.md, "3-D": 55.0°/56.3° for 60° and 117.4°/118.0° for 120° at nx = 30 in the
//! full box; 56.6° from 75° and 119.8° from 135° here; 57.61° and 120.13° with the pair-averaged band
//! weight of docs/wetting.md §5.5), the sphere fit itself errs by up to 2° on lattice caps of
//! this size (meniscus-analysis `contact_angle_3d` tests), and the window mean scatters by
//! ±1°. So the test guards the 3-D path at this resolution against regressions of more than
//! about 2°; it does not show Young to better than that (nor do the nx = 45 runs of the
//! docs: the 3-D bias of 2–3° below Young remains there). With the input 120° for the first case (the tensions of the other target) it ends at
//! 113.1°, 53° off.

mod common;
use common::each_late_sample;
use meniscus_analysis::contact_angle::{ContactAngleParams, WallSurface};
use meniscus_analysis::contact_angle_3d::contact_angle_3d;
use research::{WallModel, WettingCase};
use sph::StressForm;

const NX: usize = 30;

/// Mean sphere-fit angle over the second half of a run to `t_end` of the 3-D droplet with the
/// input angle `theta`, started as a cap at `start` degrees.
fn angle_3d(theta: f64, start: f64, t_end: f64) -> f64 {
    angle_3d_with(theta, start, t_end, false)
}

/// [`angle_3d`] with the wall pushing with the fluid's own pressure when `mirror`
/// (`StressForm::mirror_wall_pressure`).
fn angle_3d_with(theta: f64, start: f64, t_end: f64, mirror: bool) -> f64 {
    let case = WettingCase {
        wall: WallModel::Angle { theta, gd: 1.0 },
        radius: 0.2,
        start_angle: Some(start),
        dim: 3,
        fluid_height: 0.4,
        side: 0.7,
        ..WettingCase::default()
    };
    let (mut sim, zlo) = research::wetting(NX, &case);
    assert!(sim.particles.n_local() < 10_000);
    if mirror {
        let ff = sim.forcefield.as_mut().unwrap();
        ff.set_stress_form(StressForm {
            mirror_wall_pressure: true,
            ..ff.stress_form()
        });
    }
    let dx = 1.0 / NX as f64;
    let mut acc = Vec::new();
    each_late_sample(&mut sim, t_end, 10, |sim| {
        let p = &sim.particles;
        let n = p.n_local();
        let col = |k: usize| -> Vec<f64> { p.x[..n].iter().map(|x| x[k]).collect() };
        let mut params = ContactAngleParams::new(2u32, dx, WallSurface::Height(zlo));
        params.wall_type = Some(3);
        let ca = contact_angle_3d(&col(0), &col(1), &col(2), &p.kind[..n], &params).unwrap();
        acc.push(ca.theta_fit_deg);
    });
    acc.iter().sum::<f64>() / acc.len() as f64
}

#[test]
fn sessile_droplet_3d_reaches_young() {
    for (theta, start) in [(60.0, 75.0), (120.0, 135.0)] {
        let got = angle_3d(theta, start, 0.3);
        eprintln!("3-D theta {theta} from {start}: {got:.2}");
        assert!(
            (got - theta).abs() < 6.0,
            "θ = {theta}° from {start}°: {got:.2}°"
        );
    }
}

/// The wall pushing with the fluid's own pressure (`StressForm::mirror_wall_pressure`, an
/// option) removes the 3-D bias towards wetting: the same case as
/// [`sessile_droplet_3d_reaches_young`], 90° from a 105° cap and 60° from a 75° cap. Law:
/// Young (at 90° the wall tensions are equal and the equilibrium is the hemisphere).
/// Measured 90.98° and 59.16° (59.52° with the pair-averaged band weight; with the wall's own pressure, the default: 56.62° at 60°, and
/// 87.0° at 90° in the full box, docs/wetting.md §5.3). Tolerance 3°: the sphere fit errs by up
/// to 1.9° on lattice caps of this size and the window mean scatters by about ±1°; the
/// default's 3.4° miss at 60° fails it, so the test shows what the option changes. 120° is
/// left out: at this spacing it overshoots by 3.6° (the bias away from 90° of coarse
/// resolution, as in 2-D; 2.2° at nx = 45, 0.5° at nx = 60).
#[test]
fn mirrored_wall_pressure_lifts_the_3d_bias() {
    for (theta, start) in [(90.0, 105.0), (60.0, 75.0)] {
        let got = angle_3d_with(theta, start, 0.3, true);
        eprintln!("3-D, wall at the fluid's pressure, θ {theta} from {start}: {got:.2}");
        assert!(
            (got - theta).abs() < 3.0,
            "θ = {theta}° from {start}°: {got:.2}°"
        );
    }
}

/// The x-force on the fluid right of the axis (x > 0.5) of a 3-D cap at `theta_cap` degrees
/// with the wall model of angle `theta_model`, from one force evaluation at rest (uniform
/// density, so no pressure force; periodic box, so the far cut carries nothing).
fn right_half_force_3d(nx: usize, theta_model: f64, theta_cap: f64) -> f64 {
    let case = WettingCase {
        wall: WallModel::Angle {
            theta: theta_model,
            gd: 1.0,
        },
        radius: 0.2,
        start_angle: Some(theta_cap),
        dim: 3,
        fluid_height: 0.6,
        ..WettingCase::default()
    };
    let (mut sim, _) = research::wetting(nx, &case);
    sim.setup(&mut sph::NoHooks).unwrap();
    let p = &sim.particles;
    (0..p.n_local())
        .filter(|&i| p.kind[i] != 3 && p.x[i].x > 0.5)
        .map(|i| p.f[i].x)
        .sum()
}

/// Diagnostic (docs/wetting.md §5.3, not a CI test: 21 600 and 66 825 particles): the 3-D
/// analogue of `contact_line_force_integrates_to_young`. On a cap at rest the fluid right of
/// the axis feels the tension of the free surface across the axis, −α_gd·2θR (the arc of the
/// sphere of radius R in the symmetry plane), and the contact-line force on its half of the
/// contact circle, α_gd cos θ · 2a (a = R sin θ the contact radius). Measured against the
/// nominal cap (the lattice cap's radius differs by up to dx/2): contact-line force 0.895 /
/// 1.136 of 2a cos θ at 60° / 120° for nx = 30, 0.961 / 1.053 for nx = 45; tension 0.93–0.96
/// of 2θR at nx = 30, 0.963–0.978 at 45. Neither pushes the contact line outwards at 90°,
/// where the measured droplets sit 1–3° low. Asserts only the signs and 20 %.
/// `cargo test -p research --test wetting3d -- --ignored --nocapture`
#[test]
#[ignore = "diagnostic, 21k-67k particles"]
fn force_balance_of_a_3d_cap_at_rest() {
    for nx in [30, 45] {
        for theta in [60.0f64, 90.0, 120.0] {
            let (r, _) = research::cap_of_hemisphere_volume(0.2, theta);
            let t = theta.to_radians();
            let at_90 = right_half_force_3d(nx, 90.0, theta);
            let cl = right_half_force_3d(nx, theta, theta) - at_90;
            let want_cl = 2.0 * r * t.sin() * t.cos();
            let want_tension = 2.0 * t * r;
            println!(
                "nx={nx} θ={theta}: contact-line {cl:.5} vs 2a cosθ {want_cl:.5} (ratio {:.4}); \
                 tension across the axis {:.5} vs 2θR {want_tension:.5} (ratio {:.4})",
                cl / want_cl,
                -at_90,
                -at_90 / want_tension
            );
            if theta != 90.0 {
                assert!((cl / want_cl - 1.0).abs() < 0.2, "{cl} vs {want_cl}");
            }
            assert!((-at_90 / want_tension - 1.0).abs() < 0.2);
        }
    }
}
