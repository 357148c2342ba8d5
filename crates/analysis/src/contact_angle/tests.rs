use super::*;
use crate::SplitMix64;
use std::f64::consts::PI;

const GAS: u8 = 1;
const DROP: u8 = 2;
const WALL: u8 = 3;

struct Synthetic {
    x: Vec<f64>,
    y: Vec<f64>,
    t: Vec<u8>,
    dx: f64,
    wall_y: f64,
    radius: f64,
    center: [f64; 2],
}

/// Circular cap of contact angle `theta` on a square lattice of spacing dx = 1/121 (the
/// reference's contact_angle case), 3 wall rows below (surface at y = 3dx), gas elsewhere.
/// The cap has the area of the reference's initial droplet (a half-disc of R0 = 0.1875),
/// i.e. it is the shape that droplet takes at equilibrium with angle theta: circle radius
/// R = R0 sqrt((pi/2)/(theta - sin theta cos theta)), from 0.78 (30°) to 0.135 (150°).
/// Positions are jittered by up to `jitter` dx (uniform, each axis) before the droplet is
/// cut out.
fn synthetic(theta_deg: f64, jitter: f64, seed: u64) -> Synthetic {
    let dx = 1.0 / 121.0;
    let th = theta_deg.to_radians();
    let r0 = 0.1875;
    let radius = r0 * ((PI / 2.0) / (th - th.sin() * th.cos())).sqrt();
    let wall_y = 3.0 * dx;
    // off-lattice centre so that no symmetry hides errors
    let center = [0.9 + 0.31 * dx, wall_y - radius * th.cos()];
    let nx = ((2.0 * radius + 12.0 * dx) / dx).ceil() as usize + 1;
    let top = center[1] + radius;
    let ny = ((top + 6.0 * dx) / dx).ceil() as usize;
    let x0 = center[0] - 0.5 * nx as f64 * dx;
    let mut rng = SplitMix64(seed);
    let mut s = Synthetic {
        x: vec![],
        y: vec![],
        t: vec![],
        dx,
        wall_y,
        radius,
        center,
    };
    for j in 0..ny {
        for i in 0..nx {
            let mut px = x0 + (i as f64 + 0.5) * dx;
            let mut py = (j as f64 + 0.5) * dx;
            let kind = if j < 3 {
                WALL
            } else {
                px += jitter * dx * (2.0 * rng.uniform() - 1.0);
                py += jitter * dx * (2.0 * rng.uniform() - 1.0);
                let inside = (px - center[0]).powi(2) + (py - center[1]).powi(2) < radius * radius;
                if inside && py > wall_y {
                    DROP
                } else {
                    GAS
                }
            };
            s.x.push(px);
            s.y.push(py);
            s.t.push(kind);
        }
    }
    s
}

fn params(s: &Synthetic) -> ContactAngleParams<u8> {
    ContactAngleParams {
        wall_type: Some(WALL),
        ..ContactAngleParams::new(DROP, s.dx, WallSurface::FromWallParticles)
    }
}

/// Tolerance of the circle fit, in degrees, by angle. Why these are honest: the lattice
/// resolves the interface at dx/R = 0.013 (30°), 0.028 (60°), 0.044 (90°), 0.056 (120°)
/// and 0.061 (150°). On a full disc the midpoint fit has no measurable radius bias and a
/// centre scatter of about ±0.05 dx (lattice aliasing); with the cap cut at the wall,
/// `dθ = (δh − cos(π−θ) δR)/(R sin θ)` amplifies a δ of 0.05–0.1 dx into 0.1–0.3° at 90°
/// and 0.4–0.9° at 150° (sin θ = 0.5, R = 16 dx). Measured over 8 jitter seeds: max error
/// 0.25° (30°, 60°), 0.54° (90°), 0.88° (120°), 1.0° (150°), with a systematic +0.6° at
/// 120°/150° (at 150° it falls to +0.2° with `min_height` = 4 dx: it comes from near the wall). So 0.5° holds for the exact lattice up to
/// 120°; obtuse jittered caps need 1.2° (still inside anchors.md's 3° acceptance).
fn fit_tol_deg(theta: f64, jitter: bool) -> f64 {
    match (theta > 90.0, theta > 120.0, jitter) {
        (false, _, false) => 0.5,
        (false, _, true) => 0.6,
        (true, false, false) => 0.5,
        (true, true, false) => 1.0,
        (true, _, true) => 1.2,
    }
}

/// Cap cross-check tolerance: `W` is the chord of the first layer, dx/2 above the wall,
/// so `θ_cap` errs by O(dx/R) rad times a geometry factor: measured +1.6° (30°), +1.3° (90°),
/// −3.6° (150°, where the first-layer chord under the overhang is the widest) .
const CAP_TOL_DEG: f64 = 4.0;

#[test]
fn lattice_caps_of_known_angle() {
    for theta in [30.0, 60.0, 90.0, 120.0, 150.0] {
        let s = synthetic(theta, 0.0, 1);
        let r = contact_angle(&s.x, &s.y, &s.t, &params(&s)).unwrap();
        assert!((r.wall_y - s.wall_y).abs() < 1e-12);
        let tol = fit_tol_deg(theta, false);
        assert!((r.theta_fit_deg - theta).abs() < tol, "{theta}: {r:?}");
        assert!((r.radius - s.radius).abs() < 0.5 * s.dx, "{theta}: {r:?}");
        assert!((r.center[0] - s.center[0]).abs() < 0.5 * s.dx);
        assert!(
            (r.theta_cap_deg - theta).abs() < CAP_TOL_DEG,
            "{theta}: {r:?}"
        );
        assert!(r.residual_rms < 0.5 * s.dx);
        assert!(r.points_used > 150);
    }
}

#[test]
fn jittered_lattice_caps() {
    // positions jittered by up to 0.1 dx per axis, 4 fixed seeds per angle
    for (k, theta) in [30.0, 60.0, 90.0, 120.0, 150.0].into_iter().enumerate() {
        for seed in 0..4 {
            let s = synthetic(theta, 0.1, 0x5eed + 16 * k as u64 + seed);
            let r = contact_angle(&s.x, &s.y, &s.t, &params(&s)).unwrap();
            let tol = fit_tol_deg(theta, true);
            assert!((r.theta_fit_deg - theta).abs() < tol, "{theta}: {r:?}");
            assert!(
                (r.theta_cap_deg - theta).abs() < CAP_TOL_DEG,
                "{theta}: {r:?}"
            );
        }
    }
}

#[test]
fn particle_centres_sit_half_a_spacing_inside() {
    // the documented bias of FitPoints::ParticleCentres: radius smaller by ~0.5-1 dx
    let s = synthetic(90.0, 0.0, 1);
    let p = ContactAngleParams {
        points: FitPoints::ParticleCentres,
        ..params(&s)
    };
    let r = contact_angle(&s.x, &s.y, &s.t, &p).unwrap();
    let dr = (r.radius - s.radius) / s.dx;
    assert!((-1.0..-0.3).contains(&dr), "{dr}");
    assert!((r.theta_fit_deg - 90.0).abs() < 1.0);
}

#[test]
fn hanging_droplet_is_the_mirror_image() {
    for theta in [60.0, 120.0] {
        let s = synthetic(theta, 0.0, 1);
        let bottom = contact_angle(&s.x, &s.y, &s.t, &params(&s)).unwrap();
        let ym: Vec<f64> = s.y.iter().map(|v| 1.0 - v).collect();
        let p = ContactAngleParams {
            side: WallSide::Top,
            ..params(&s)
        };
        let top = contact_angle(&s.x, &ym, &s.t, &p).unwrap();
        assert!((top.theta_fit_deg - bottom.theta_fit_deg).abs() < 1e-9);
        assert!((top.theta_cap_deg - bottom.theta_cap_deg).abs() < 1e-9);
        assert!((top.wall_y - (1.0 - s.wall_y)).abs() < 1e-12);
        assert!((top.center[1] - (1.0 - bottom.center[1])).abs() < 1e-9);
        // a given wall height gives the same as detection
        let p = ContactAngleParams {
            wall: WallSurface::Height(1.0 - s.wall_y),
            ..p
        };
        let given = contact_angle(&s.x, &ym, &s.t, &p).unwrap();
        assert!((given.theta_fit_deg - top.theta_fit_deg).abs() < 1e-9);
    }
}

#[test]
fn circle_fit_recovers_an_exact_arc() {
    // 40 points on a 50° arc of a circle: Kasa alone is biased on short arcs, the
    // geometric refinement must be exact
    let (a, b, r) = (0.3, -1.2, 0.77);
    let pts: Vec<(f64, f64)> = (0..40)
        .map(|i| {
            let phi = (60.0 + 50.0 * i as f64 / 39.0f64).to_radians();
            (a + r * phi.cos(), b + r * phi.sin())
        })
        .collect();
    let x: Vec<f64> = pts.iter().map(|p| p.0).collect();
    let y: Vec<f64> = pts.iter().map(|p| p.1).collect();
    let c = fit_circle(&x, &y).unwrap();
    assert!((c.center[0] - a).abs() < 1e-10 && (c.center[1] - b).abs() < 1e-10);
    assert!((c.radius - r).abs() < 1e-10 && c.residual_rms < 1e-10);
    assert!(fit_circle(&[0.0, 1.0, 2.0], &[0.0, 1.0, 2.0]).is_err());
    assert!(fit_circle(&[0.0, 1.0], &[0.0, 1.0]).is_err());
}

#[test]
fn errors_not_panics() {
    let s = synthetic(90.0, 0.0, 1);
    // no droplet
    let p = ContactAngleParams {
        droplet_type: 9,
        ..params(&s)
    };
    assert!(matches!(
        contact_angle(&s.x, &s.y, &s.t, &p),
        Err(AnalysisError::TooFewPoints { .. })
    ));
    // offset above the whole droplet: too few points
    let p = ContactAngleParams {
        min_height: 1.0,
        ..params(&s)
    };
    assert!(matches!(
        contact_angle(&s.x, &s.y, &s.t, &p),
        Err(AnalysisError::TooFewPoints {
            needed: MIN_FIT_POINTS,
            ..
        })
    ));
    // wall detection without a wall type
    let p = ContactAngleParams {
        wall_type: None,
        ..params(&s)
    };
    assert!(contact_angle(&s.x, &s.y, &s.t, &p).is_err());
    // wall on the wrong side
    let p = ContactAngleParams {
        side: WallSide::Top,
        ..params(&s)
    };
    assert!(contact_angle(&s.x, &s.y, &s.t, &p).is_err());
    // lengths
    assert!(matches!(
        contact_angle(&s.x[1..], &s.y, &s.t, &params(&s)),
        Err(AnalysisError::LengthMismatch { .. })
    ));
    let p = ContactAngleParams {
        spacing: 0.0,
        ..params(&s)
    };
    assert!(contact_angle(&s.x, &s.y, &s.t, &p).is_err());
}
