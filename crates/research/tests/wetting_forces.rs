//! The wall's side of wetting (docs/wetting.md): the angle input's coefficients, the rigid
//! walls found from `fix setforce`, the contact-line force against Young's balance, and the
//! sliding resistance of a wall out of step with the fluid's lattice; wetting.rs measures
//! the angles the droplets reach.

mod common;
use common::tensions;
use research::{WallModel, WettingCase};
use sph::*;

/// `sph/contactangle` sets the wall tensions from θ in any order of the pair_coeff lines, and
/// rejects angles outside (0°, 180°) and a third type equal to the other two.
#[test]
fn contact_angle_coefficients() {
    let styles = [
        StyleEntry {
            kind: StyleKind::ColorGradient,
            every: 1,
        },
        StyleEntry {
            kind: StyleKind::ContactAngle,
            every: 0,
        },
    ];
    let mut ff = ForceField::new(2, 3, &styles).unwrap();
    let ca = Coeff::ContactAngle {
        theta: 60.0,
        against: 1,
    };
    ff.set_coeff(StyleKind::ContactAngle, 2, 3, ca).unwrap();
    assert!(ff.pair(2, 3).colour.is_none(), "waits for α_gd");
    ff.set_coeff(
        StyleKind::ColorGradient,
        1,
        2,
        Coeff::ColorGradient { h: 0.1, alpha: 2.0 },
    )
    .unwrap();
    let (dw, gw) = (
        ff.pair(2, 3).colour.unwrap().1,
        ff.pair(1, 3).colour.unwrap().1,
    );
    assert!((physics::wetting::young_angle_deg(2.0, gw, dw) - 60.0).abs() < 1e-9);
    for bad in [0.0, 180.0, -5.0] {
        let c = Coeff::ContactAngle {
            theta: bad,
            against: 1,
        };
        assert!(ff.set_coeff(StyleKind::ContactAngle, 2, 3, c).is_err());
    }
    let c = Coeff::ContactAngle {
        theta: 60.0,
        against: 2,
    };
    assert!(ff.set_coeff(StyleKind::ContactAngle, 2, 3, c).is_err());
    assert_eq!(
        Coeff::from_numbers(StyleKind::ContactAngle, &[60.0, 1.0], None).unwrap(),
        ca
    );
    assert_eq!(
        StyleKind::from_name("sph/surfacetension/reference"),
        Some(StyleKind::SurfaceTensionReference)
    );
}

/// The walls of the reference's scripts (`fix ... setforce 0 0 0` on the wall group) are found
/// at set-up: the wall type is rigid and has no surface-stress pairs under the corrected
/// stress, while the reference's stress keeps the wall as a phase.
#[test]
fn rigid_walls_are_detected_from_setforce() {
    for reference in [false, true] {
        let case = WettingCase {
            reference,
            ..tensions(1.0, 1.0, 0.5)
        };
        let (mut sim, _) = research::wetting(20, &case);
        sim.run(0, &mut NoHooks).unwrap();
        let ff = sim.forcefield.as_ref().unwrap();
        assert_eq!(ff.rigid_types(), &[false, false, false, true]);
        assert!(ff.pair(1, 2).surface_h > 0.0);
        assert_eq!(ff.pair(1, 3).surface_h > 0.0, reference);
        assert_eq!(ff.pair(3, 3).surface_h > 0.0, reference);
        let rho_wall: Vec<f64> = (0..sim.particles.n_local())
            .filter(|&i| sim.particles.kind[i] == 3)
            .map(|i| sim.particles.rho[i])
            .collect();
        // held at ρ₀ = 1 by the corrected model, summed by the reference's
        assert_eq!(rho_wall.iter().all(|&r| r == 1.0), !reference);
    }
}

/// x-force on the fluid right of the droplet's axis after the set-up's force evaluation (the
/// particles at rest: no viscous force; uniform density on the lattice: no pressure force).
fn right_half_force(nx: usize, theta_model: f64, theta_cap: f64) -> f64 {
    right_half_forces(nx, theta_model, theta_cap, None)[1]
}

/// [`right_half_force`] of the droplet's particles and of all fluid particles, `[droplet,
/// all]`, with the stress form `form` (default: the case's).
fn right_half_forces(
    nx: usize,
    theta_model: f64,
    theta_cap: f64,
    form: Option<StressForm>,
) -> [f64; 2] {
    let case = WettingCase {
        wall: WallModel::Angle {
            theta: theta_model,
            gd: 1.0,
        },
        start_angle: Some(theta_cap),
        ..WettingCase::default()
    };
    let (mut sim, _) = research::wetting(nx, &case);
    if let Some(form) = form {
        sim.forcefield.as_mut().unwrap().set_stress_form(form);
    }
    sim.setup(&mut NoHooks).unwrap();
    let p = &sim.particles;
    let axis = 0.5 * (1.0 + 6.0 / nx as f64);
    let mut sums = [0.0; 2];
    for i in (0..p.n_local()).filter(|&i| p.kind[i] != 3 && p.x[i].x > axis) {
        if p.kind[i] == 2 {
            sums[0] += p.f[i].x;
        }
        sums[1] += p.f[i].x;
    }
    sums
}

/// Young's balance, integrated: the contact-line force summed over one contact is
/// α_gw − α_dw = α_gd cos θ, and the droplet's free surface pulls across the axis with α_gd.
/// Both come out of one force evaluation on a cap of angle θ: with the wall at 90° (α_gw =
/// α_dw) the right half feels only the top interface's tension, −α_gd; the difference to the
/// same cap with the wall at θ is the contact-line force. Measured at nx = 40: ratios within
/// 0.1 % for every θ (the band weights sum exactly on lattice rows, and the gradient
/// correction restores the kernel the wall cuts off), α_gd within 0.1–0.7 % (the colour
/// gradient's lattice sum, which depends on where the interface lies between particle rows).
/// Tolerance 0.5 % for the contact-line force and 1 % for α_gd: a force balance off by 1 %
/// moves θ by less than 0.6°/sin θ, so it cannot hide the 2° target, while a wrong band
/// weight, a missing gradient correction or a wrong sign misses by 10–100 % (the contact-line
/// force spread with the weight of the wall's reaction instead of the band, tried, gives 0.797).
#[test]
fn contact_line_force_integrates_to_young() {
    let nx = 40;
    for theta in [30.0f64, 45.0, 60.0, 120.0, 135.0, 150.0, 160.0] {
        let at_90 = right_half_force(nx, 90.0, theta);
        let cl = right_half_force(nx, theta, theta) - at_90;
        let want = theta.to_radians().cos();
        println!(
            "θ = {theta}°: contact-line force {cl:.5} vs α_gd cos θ = {want:.5} ({:+.3} %), \
             tension across the axis {:.5}",
            100.0 * (cl / want - 1.0),
            -at_90
        );
        assert!((cl / want - 1.0).abs() < 5e-3, "{cl} vs {want}");
        assert!((-at_90 - 1.0).abs() < 1e-2, "tension {}", -at_90);
    }
}

/// The two sides of the interface share the contact-line force (nearly) equally. Law: each
/// side of a fluid interface holds half of ∫|∇C| = 1, so in the continuum the droplet's
/// particles and the gas's carry half of α_gd cos θ each, at every angle. Measured on the caps
/// of `contact_line_force_integrates_to_young` (nx = 40), the droplet's share: with the
/// pair-averaged band weight (the default) 0.470–0.532 from 30° to 160°, the phase in the
/// acute wedge carrying 0.516–0.532; with each particle's own weight (`pair_band` false) the
/// wedge carries 0.574–0.607. The pair weight's residue is the gradient correction L_i⁻¹,
/// which differs between the two particles of a pair at different heights (a static lattice,
/// so the numbers are exact and the tolerance only needs to separate the two weights): the
/// wedge's share within 0.035 of ½ for the default, and above 0.56 for the old weight.
#[test]
fn both_sides_carry_half_of_the_contact_line_force() {
    let nx = 40;
    for theta in [30.0f64, 60.0, 120.0, 150.0, 160.0] {
        // the contact-line force on the droplet's particles over that on all fluid particles
        let share = |form: StressForm| {
            let at_theta = right_half_forces(nx, theta, theta, Some(form));
            let at_90 = right_half_forces(nx, 90.0, theta, Some(form));
            (at_theta[0] - at_90[0]) / (at_theta[1] - at_90[1])
        };
        let pair = share(StressForm::CORRECTED);
        let own = share(StressForm {
            pair_band: false,
            ..StressForm::CORRECTED
        });
        let wedge = if theta < 90.0 { own } else { 1.0 - own };
        println!(
            "θ = {theta}°: droplet's share {pair:.4} (pair weight), {own:.4} (own weight; \
             the acute wedge carries {wedge:.4})"
        );
        assert!((pair - 0.5).abs() < 0.035, "{theta}: {pair}");
        assert!(wedge > 0.56, "{theta}: {wedge}");
    }
}

/// The total force along the wall on the whole fluid when the fluid's lattice is slid rigidly
/// by `shift` (in units of dx) over the wall, at rest, with no droplet (gas only, the wall at
/// the lecture's pressure level ρc²), for the wall on the lattice (`pitch` 1) or out of step
/// with it; per unit length of the two walls, in units of α_gd = 1.
fn sliding_force(nx: usize, pitch: f64, shift: f64) -> f64 {
    let case = WettingCase {
        wall: WallModel::Angle {
            theta: 90.0,
            gd: 1.0,
        },
        radius: 0.0,
        wall_pitch: pitch,
        ..WettingCase::default()
    };
    let (mut sim, _) = research::wetting(nx, &case);
    let dx = 1.0 / nx as f64;
    let side = sim.domain.hi.x - sim.domain.lo.x;
    let p = &mut sim.particles;
    for i in 0..p.n_local() {
        if p.kind[i] != 3 {
            p.x[i].x = (p.x[i].x + shift * dx).rem_euclid(side);
        }
    }
    sim.setup(&mut NoHooks).unwrap();
    let p = &sim.particles;
    let f: f64 = (0..p.n_local())
        .filter(|&i| p.kind[i] != 3)
        .map(|i| p.f[i].x)
        .sum();
    f / (2.0 * side)
}

/// Why a wall on the fluid's lattice holds a contact line and one out of step with it does
/// not (docs/wetting.md §5.6): slid rigidly over a wall whose particles repeat with the fluid's
/// spacing, the fluid meets a periodic resistance, because every fluid particle next to the
/// wall sits at the same place in the wall's corrugation and their forces add. Over a wall of
/// another spacing (`WettingCase::wall_pitch` 0.93: 49 wall particles per row against 46 fluid
/// columns at nx = 40) the particles sample every phase of the corrugation and the forces
/// cancel.
///
/// Law: the total force along the wall on a rigid periodic lattice sliding over a periodic
/// wall is a periodic function of the offset whose Fourier components are those the two
/// periods share; with coprime particle counts the first shared one is the (46 × 49)-th
/// harmonic of the box, where the kernel's transform is nil, so the force vanishes to
/// round-off. Measured at nx = 40 (per unit length of wall, α = 1, the lecture's level
/// p(ρ₀) = ρc² = 100): the lattice wall ±0.0395, ±0.0598, ±0.0460 at shifts of ⅛, ¼, ⅜ dx
/// (and their mirror images; zero at 0 and ½ dx by symmetry), 4× that at c = 20, so it grows
/// with the pressure level as the pinning does (§5.5); the wall out of step at most 4.9·10⁻¹⁰.
/// Tolerance: the lattice wall's resistance above 0.01 (a shift that did not reach the
/// forces, or a wall that did not resist, fails), the pitched wall's below 10⁻⁶ of it (a wall
/// whose count shared a factor with the fluid's would resist like the lattice wall).
#[test]
fn a_wall_out_of_step_with_the_fluid_lattice_does_not_resist_sliding() {
    let nx = 40;
    let mut lattice = 0.0f64;
    let mut pitched = 0.0f64;
    for k in 0..8 {
        let s = k as f64 / 8.0;
        let a = sliding_force(nx, 1.0, s);
        let b = sliding_force(nx, 0.93, s);
        println!("shift {s:.3} dx: lattice wall {a:+.4e}, wall out of step {b:+.4e}");
        lattice = lattice.max(a.abs());
        pitched = pitched.max(b.abs());
    }
    assert!(lattice > 0.01, "the lattice wall's resistance {lattice}");
    assert!(pitched < 1e-6 * lattice, "the pitched wall's {pitched}");
}
