use super::*;
use crate::AnalysisError;
use crate::SplitMix64;
use std::f64::consts::PI;

const GAS: u8 = 1;
const DROP: u8 = 2;
const WALL: u8 = 3;

/// Area of the intersection of two discs of radii `r1`, `r2` with centres `d` apart.
fn lens(r1: f64, r2: f64, d: f64) -> f64 {
    if d >= r1 + r2 {
        return 0.0;
    }
    if d <= (r1 - r2).abs() {
        return PI * r1.min(r2).powi(2);
    }
    let a1 = ((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1)).acos();
    let a2 = ((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2)).acos();
    let k = ((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2)).sqrt();
    r1 * r1 * a1 + r2 * r2 * a2 - 0.5 * k
}

/// Distance of the droplet centre from the wall centre for contact angle θ (law of cosines).
fn distance(rc: f64, r: f64, theta: f64) -> f64 {
    (rc * rc + r * r - 2.0 * rc * r * theta.cos()).sqrt()
}

/// Radius of the droplet circle meeting a wall circle of radius `rc` at angle θ (radians)
/// whose part outside the wall has area `area` (bisection; the area grows with R).
fn radius_for_area(rc: f64, theta: f64, area: f64) -> f64 {
    let outside = |r: f64| PI * r * r - lens(r, rc, distance(rc, r, theta));
    let (mut lo, mut hi) = (1e-4, 100.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if outside(mid) < area {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The droplet of angle θ° on a wall circle of radius 0.2 centred at `wall_c`, area of the
/// lecture's initial half-disc (π 0.1875²/2), its axis at azimuth `psi` degrees.
fn drop_circle(theta: f64, wall_c: [f64; 2], psi: f64) -> (CircularWall, [f64; 2], f64) {
    let rc = 0.2;
    let th = theta.to_radians();
    let r = radius_for_area(rc, th, 0.5 * PI * 0.1875f64.powi(2));
    let d = distance(rc, r, th);
    let p = psi.to_radians();
    let wall = CircularWall {
        center: wall_c,
        radius: rc,
    };
    (wall, [wall_c[0] + d * p.cos(), wall_c[1] + d * p.sin()], r)
}

const ANGLES: [f64; 9] = [20.0, 30.0, 45.0, 60.0, 90.0, 120.0, 135.0, 150.0, 160.0];

#[test]
fn intersection_geometry_is_exact() {
    for theta in ANGLES {
        for psi in [90.0, 37.0, -120.0] {
            let (wall, c, r) = drop_circle(theta, [0.31, -0.7], psi);
            let pts = intersect(&wall, c, r).unwrap();
            for p in pts {
                // on both circles
                let [x, y] = p.position;
                let dw = (x - wall.center[0]).hypot(y - wall.center[1]);
                let dd = (x - c[0]).hypot(y - c[1]);
                assert!((dw - wall.radius).abs() < 1e-12 && (dd - r).abs() < 1e-12);
                assert!((p.theta_deg - theta).abs() < 1e-9, "{theta} {psi}: {p:?}");
                // and n_c·n_d at the point itself gives the same angle
                // the angle between the two tangent directions equals θ: tangent of the
                // wall pointing into the droplet's wetted side, tangent of the droplet
                // pointing away from the wall; their angle is the wedge through the liquid
                let nc = [(x - wall.center[0]) / dw, (y - wall.center[1]) / dw];
                let nd = [(x - c[0]) / r, (y - c[1]) / r];
                let wedge = (nc[0] * nd[1] - nc[1] * nd[0])
                    .atan2(nc[0] * nd[0] + nc[1] * nd[1])
                    .abs()
                    .to_degrees();
                assert!((wedge - theta).abs() < 1e-9, "{wedge} {theta}");
            }
            // [0] counterclockwise of the axis, [1] clockwise, symmetric about it
            let axis = psi;
            let wrap = |a: f64| (a + 540.0).rem_euclid(360.0) - 180.0;
            let (l, rr) = (
                wrap(pts[0].azimuth_deg - axis),
                wrap(pts[1].azimuth_deg - axis),
            );
            assert!(l > 0.0 && rr < 0.0 && (l + rr).abs() < 1e-9, "{l} {rr}");
        }
    }
    assert!(intersect(
        &CircularWall {
            center: [0.0, 0.0],
            radius: 1.0
        },
        [3.0, 0.0],
        1.0
    )
    .is_err());
}

#[test]
fn flat_wall_limit() {
    // a huge wall circle is a flat wall: cos θ = −h/R with h the height of the centre
    // above the wall line (crate::contact_angle's formula)
    let rc = 1e6;
    for theta in ANGLES {
        let r = 0.3;
        let h = -r * theta.to_radians().cos();
        let wall = CircularWall {
            center: [0.0, -rc],
            radius: rc,
        };
        let p = intersect(&wall, [0.1, h], r).unwrap();
        assert!((p[0].theta_deg - theta).abs() < 1e-5, "{theta}: {p:?}");
        let half = (r * r - h * h).sqrt();
        assert!((p[0].position[0] - (0.1 - half)).abs() < 1e-6);
        assert!((p[1].position[0] - (0.1 + half)).abs() < 1e-6);
    }
}

#[test]
fn exact_arcs_of_known_angle() {
    // points on the droplet arc outside the wall (spacing dx/2 along the arc), the
    // measurement drops those within 2dx of the wall
    let dx = 1.0 / 121.0;
    for theta in ANGLES {
        let (wall, c, r) = drop_circle(theta, [0.5, 0.4], 73.0);
        let n = (2.0 * PI * r / (0.5 * dx)) as usize;
        let (mut fx, mut fy) = (vec![], vec![]);
        for k in 0..n {
            let phi = 2.0 * PI * k as f64 / n as f64;
            let (x, y) = (c[0] + r * phi.cos(), c[1] + r * phi.sin());
            if (x - wall.center[0]).hypot(y - wall.center[1]) > wall.radius {
                fx.push(x);
                fy.push(y);
            }
        }
        let m = contact_angle_from_points(&fx, &fy, &wall, 2.0 * dx).unwrap();
        assert!((m.theta_fit_deg - theta).abs() < 1e-6, "{theta}: {m:?}");
        for s in m.sides {
            let s = s.unwrap();
            assert!((s.theta_deg - theta).abs() < 1e-6, "{theta}: {m:?}");
        }
        assert!((m.circle.radius - r).abs() < 1e-9);
    }
}

struct Synthetic {
    x: Vec<f64>,
    y: Vec<f64>,
    t: Vec<u8>,
    wall: CircularWall,
}

/// Particles on a square lattice of spacing dx (lattice points at (i + ½)dx, as the
/// engine's cases): wall at the sites inside the wall circle, fluid at the others, jittered
/// by up to `jitter` dx per axis, droplet where the fluid particle is inside the droplet
/// circle, gas elsewhere in a box around.
fn lattice(theta: f64, psi: f64, dx: f64, jitter: f64, seed: u64) -> Synthetic {
    // wall centre off the lattice's symmetry points
    let (wall, c, r) = drop_circle(theta, [0.5 + 0.23 * dx, 0.4 - 0.11 * dx], psi);
    let mut rng = SplitMix64(seed);
    let mut s = Synthetic {
        x: vec![],
        y: vec![],
        t: vec![],
        wall,
    };
    let reach = wall.radius + 2.0 * r + 6.0 * dx;
    let (i0, i1) = (
        ((wall.center[0] - reach) / dx).floor() as i64,
        ((wall.center[0] + reach) / dx).ceil() as i64,
    );
    let (j0, j1) = (
        ((wall.center[1] - reach) / dx).floor() as i64,
        ((wall.center[1] + reach) / dx).ceil() as i64,
    );
    for j in j0..j1 {
        for i in i0..i1 {
            let mut x = (i as f64 + 0.5) * dx;
            let mut y = (j as f64 + 0.5) * dx;
            let in_wall = (x - wall.center[0]).hypot(y - wall.center[1]) < wall.radius;
            let kind = if in_wall {
                WALL
            } else {
                // a fluid particle (its lattice site is outside the wall) jittered
                x += jitter * dx * (2.0 * rng.uniform() - 1.0);
                y += jitter * dx * (2.0 * rng.uniform() - 1.0);
                if (x - c[0]).hypot(y - c[1]) < r {
                    DROP
                } else {
                    GAS
                }
            };
            s.x.push(x);
            s.y.push(y);
            s.t.push(kind);
        }
    }
    s
}

fn measure(s: &Synthetic, dx: f64) -> CurvedContactAngle {
    let mut p = CurvedParams::new(DROP, dx, s.wall);
    p.wall_type = Some(WALL);
    contact_angle_on_circle(&s.x, &s.y, &s.t, &p).unwrap()
}

/// Lattice droplets of angle `theta` at spacing `dx`: exact and jittered by 0.1 dx, on
/// axes at azimuths 90° and 61° (the lattice is not symmetric about the latter). Returns
/// (jittered?, whole-interface error, worst half-fit error) in degrees for each.
fn lattice_errors(theta: f64, dx: f64) -> Vec<(bool, f64, f64)> {
    let k = theta as u64;
    [
        (90.0, 0.0, 1),
        (90.0, 0.1, 7),
        (61.0, 0.1, 9),
        (61.0, 0.0, 3),
    ]
    .into_iter()
    .map(|(psi, jitter, seed)| {
        let s = lattice(theta, psi, dx, jitter, seed + 100 * k);
        let m = measure(&s, dx);
        let side = |i: usize| m.sides[i].map_or(f64::INFINITY, |p| p.theta_deg - theta);
        println!(
            "θ {theta:5.1} dx 1/{:.0} ψ {psi} jitter {jitter}: error {:+.3}°, halves \
                 {:+.2}° {:+.2}° ({} points, arc {:.0}°)",
            1.0 / dx,
            m.theta_fit_deg - theta,
            side(0),
            side(1),
            m.circle.points,
            m.arc_deg
        );
        let half = side(0).abs().max(side(1).abs());
        (jitter > 0.0, m.theta_fit_deg - theta, half)
    })
    .collect()
}

/// Droplets on the lattice of the nx = 121 runs (R/dx = 16–28, R_c/dx = 24). The
/// whole-interface fit is within 0.5° from 20° to 120° on the exact lattice and from 20°
/// to 90° jittered by 0.1 dx; within 1.2° at 120° jittered and at 135°–150°; within 2° at
/// 160°. Why not 0.5° everywhere: `dθ/dR = −(R − R_c cos θ)/(R_c R sin θ)` and
/// `dθ/dD = D/(R_c R sin θ)` grow as 1/sin θ (−35 and 36 per unit length at 160°,
/// R = 0.133, D = 0.328, against −10 and 12 at 120°), so the few hundredths of dx by which
/// the best circle through a digitised (and jittered) arc differs from the generating one
/// (measured at 160°: radius −0.05 dx, centre 0.08 dx) become 1–1.6°. The half fits (each
/// sees half the arc) are a looser per-point estimate: within 4° up to 135°.
#[test]
fn lattice_droplets_of_known_angle() {
    let dx = 1.0 / 121.0;
    let (mut worst, mut worst_half): (f64, f64) = (0.0, 0.0);
    for theta in ANGLES {
        for (jittered, err, half) in lattice_errors(theta, dx) {
            let tol = match theta {
                t if t > 150.0 => 2.0,
                t if t > 120.0 => 1.2,
                t if t > 90.0 && jittered => 1.2,
                _ => 0.5,
            };
            assert!(err.abs() < tol, "θ {theta}: error {err}");
            if theta <= 120.0 && !jittered {
                worst = worst.max(err.abs());
            }
            if theta <= 135.0 {
                assert!(half < 4.0, "θ {theta}: half-fit error {half}");
                worst_half = worst_half.max(half);
            }
        }
    }
    println!(
        "dx = 1/121: worst error (exact lattice, ≤ 120°) {worst:.3}°, worst half fit \
         (≤ 135°) {worst_half:.3}°"
    );
}

/// Droplets on the lattice of the nx = 60 runs (R/dx = 8–14, R_c/dx = 12): the digitised
/// arc's best circle is off the generating one by 0.1–0.2 dx (measured centre offsets up
/// to 0.22 dx), which the same sensitivities turn into up to 2.7° for 20°–150° and 4.8°
/// at 160°, and up to 16° for the half fits; so single snapshots at nx = 60 are good to
/// about 3° (whole interface), and the time averages over moving particles are what
/// the results use.
#[test]
fn coarse_lattice_droplets() {
    let dx = 1.0 / 60.0;
    let mut worst: f64 = 0.0;
    for theta in ANGLES {
        for (_, err, _) in lattice_errors(theta, dx) {
            let tol = if theta > 150.0 { 5.0 } else { 3.0 };
            assert!(err.abs() < tol, "θ {theta}: error {err}");
            worst = worst.max(err.abs());
        }
    }
    println!("dx = 1/60: worst error {worst:.3}°");
}

#[test]
fn errors_not_panics() {
    let dx = 1.0 / 60.0;
    let s = lattice(90.0, 90.0, dx, 0.0, 1);
    let mut p = CurvedParams::new(9u8, dx, s.wall);
    p.wall_type = Some(WALL);
    assert!(matches!(
        contact_angle_on_circle(&s.x, &s.y, &s.t, &p),
        Err(AnalysisError::TooFewPoints { .. })
    ));
    p.droplet_type = DROP;
    p.min_height = 10.0;
    assert!(contact_angle_on_circle(&s.x, &s.y, &s.t, &p).is_err());
    p.min_height = 2.0 * dx;
    assert!(contact_angle_on_circle(&s.x[1..], &s.y, &s.t, &p).is_err());
    p.spacing = 0.0;
    assert!(contact_angle_on_circle(&s.x, &s.y, &s.t, &p).is_err());
    // a droplet circle that misses the wall
    let far = CircularWall {
        center: [5.0, 5.0],
        radius: 0.2,
    };
    p.spacing = dx;
    p.wall = far;
    assert!(matches!(
        contact_angle_on_circle(&s.x, &s.y, &s.t, &p),
        Err(AnalysisError::Geometry(_))
    ));
}
