//! Contact angle of a 2-D droplet on a circular wall (a droplet on a cylinder) from particle
//! data.
//!
//! # Geometry
//!
//! The wall is the disc `|x − C| < R_c` (the fluid is outside), the droplet the part of a disc
//! `|x − O| < R` that lies outside the wall. The two circles meet where
//! `|O − C| = D` satisfies `|R_c − R| < D < R_c + R`, at
//!
//! `P± = C + a e ± b e⊥`,  `a = (D² + R_c² − R²)/(2D)`,  `b = √(R_c² − a²)`,
//!
//! with `e = (O − C)/D` and `e⊥` the unit vector 90° counterclockwise of `e`. At a contact
//! point P the liquid fills the wedge between the wall surface (liquid on the side of the wall's
//! outward normal `n_c = (P − C)/R_c`) and the droplet surface (liquid on the side opposite to
//! the droplet's outward normal `n_d = (P − O)/R`). The two tangent lines bound the wedge
//! `{n_c·u > 0} ∩ {n_d·u < 0}`, whose opening is the angle between `n_c` and `n_d`, so the
//! contact angle through the liquid is
//!
//! `cos θ = n_c · n_d = (R_c² + R² − D²)/(2 R_c R)`   (law of cosines in the triangle C, O, P).
//!
//! For a flat wall (`R_c → ∞`, wall line `y = y_w`, `n_c = +y`) this is `cos θ = (y_w − y_O)/R
//! = −h/R` with `h` the height of the centre above the wall: the flat-wall formula of
//! [`crate::contact_angle`]. For one circle both contact points have the same angle (the
//! triangle is the same, mirrored); the per-point angles below are therefore also measured
//! from a separate circle fitted to each half of the interface ([`CurvedContactAngle::sides`]),
//! which can differ when the droplet is not symmetric about the axis C–O.
//!
//! # Measurement
//!
//! As [`crate::contact_angle`]: the fit points are the midpoints of the droplet–gas pairs
//! closer than `neighbour_radius` (gas: every type that is neither the droplet nor the wall),
//! or the interface droplet particles' centres; points within `min_height` of the wall surface
//! are dropped, first by their own distance `|p − C| − R_c`, then (after each fit) by the
//! distance of their radial foot on the fitted circle, until the selection is stable. The
//! circle is fitted by [`crate::contact_angle::fit_circle`] (Kasa, then Gauss–Newton on the
//! geometric residuals) and intersected with the wall circle. The wall centre and radius are
//! inputs (for a disc of lattice particles the surface lies about where the disc of the
//! lattice cells ends, i.e. at the radius used to cut it out).
//!
//! The half fits: the points are split by the side of the line through C and the fitted
//! centre O on which they lie; a circle is fitted to each half (same selection rule) and
//! intersected with the wall; the intersection on that half's side is its contact point.

use crate::contact_angle::{fit_selected, Circle, FitPoints};
use crate::{finite, positive, same_len, AnalysisError, Result};
use std::collections::HashMap;

/// A circular wall (the cross-section of a cylinder): the wall is the inside of the circle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CircularWall {
    /// Centre `C`.
    pub center: [f64; 2],
    /// Radius `R_c` of the wall surface.
    pub radius: f64,
}

/// Parameters of [`contact_angle_on_circle`]. Build with [`CurvedParams::new`] and change
/// fields.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvedParams<T> {
    /// Type of the droplet particles.
    pub droplet_type: T,
    /// Type of the wall particles (excluded from the "gas" neighbours) (default `None`:
    /// every non-droplet particle counts as gas).
    pub wall_type: Option<T>,
    /// The wall surface.
    pub wall: CircularWall,
    /// Lattice spacing `dx` (> 0; used for the defaults).
    pub spacing: f64,
    /// Interface detection radius (default `1.5 dx`: the 8 lattice neighbours).
    pub neighbour_radius: f64,
    /// Fit points nearer than this to the wall surface are dropped (default `2 dx`).
    pub min_height: f64,
    /// Fit points (default [`FitPoints::Midpoints`]).
    pub points: FitPoints,
}

impl<T> CurvedParams<T> {
    /// Parameters with the defaults listed on each field.
    pub fn new(droplet_type: T, spacing: f64, wall: CircularWall) -> Self {
        CurvedParams {
            droplet_type,
            wall_type: None,
            wall,
            spacing,
            neighbour_radius: 1.5 * spacing,
            min_height: 2.0 * spacing,
            points: FitPoints::Midpoints,
        }
    }
}

/// One contact point: where a droplet circle meets the wall circle, and the angle there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPoint {
    /// Position `P`.
    pub position: [f64; 2],
    /// Azimuth of `P` seen from the wall centre, degrees, counterclockwise from +x.
    pub azimuth_deg: f64,
    /// Contact angle through the droplet, degrees (`acos(n_c·n_d)`).
    pub theta_deg: f64,
}

/// Result of [`contact_angle_on_circle`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvedContactAngle {
    /// Angle of the circle fitted to the whole interface (the same at both of its contact
    /// points, module doc).
    pub theta_fit_deg: f64,
    /// The contact points of the whole-interface circle: `[0]` counterclockwise of the
    /// droplet axis C → O (the left one for a droplet on top), `[1]` clockwise (right).
    pub contact: [ContactPoint; 2],
    /// The fitted circle of the whole interface.
    pub circle: Circle,
    /// Per contact point, from a circle fitted to that half of the interface (`[0]` left,
    /// `[1]` right as in [`CurvedContactAngle::contact`]); `None` where the half has fewer
    /// than [`MIN_FIT_POINTS`](crate::contact_angle::MIN_FIT_POINTS) points or its circle misses the wall.
    pub sides: [Option<ContactPoint>; 2],
    /// Arc of the droplet surface spanned by the fit points seen from the fitted centre,
    /// degrees (a short arc makes the fit, and the angle, sensitive to noise).
    pub arc_deg: f64,
}

/// The two points where the droplet circle (`center`, `radius`) meets the wall circle, with
/// the contact angle through the droplet at each (module doc): `[0]` counterclockwise of the
/// axis from the wall centre to the droplet centre, `[1]` clockwise.
///
/// # Errors
/// Non-positive radii; circles that do not intersect (one inside the other, apart, or
/// concentric).
pub fn intersect(wall: &CircularWall, center: [f64; 2], radius: f64) -> Result<[ContactPoint; 2]> {
    let rc = positive("wall radius", wall.radius)?;
    let r = positive("droplet radius", radius)?;
    let [cx, cy] = wall.center;
    let (ex, ey) = (center[0] - cx, center[1] - cy);
    let d = ex.hypot(ey);
    if !(d > (rc - r).abs() && d < rc + r) || d == 0.0 {
        return Err(AnalysisError::Geometry(
            "the droplet circle does not cross the wall circle",
        ));
    }
    let (ex, ey) = (ex / d, ey / d);
    // with δ = D − R_c (no cancellation for a large, nearly flat wall):
    // R_c − a = (R² − δ²)/(2D), b² = (R_c − a)(R_c + a), cos θ = (R² − δ(D + R_c))/(2 R_c R)
    let delta = d - rc;
    let rc_minus_a = (r - delta) * (r + delta) / (2.0 * d);
    let a = rc - rc_minus_a;
    let b = (rc_minus_a * (rc + a)).max(0.0).sqrt();
    let cos = ((r * r - delta * (d + rc)) / (2.0 * rc * r)).clamp(-1.0, 1.0);
    let theta_deg = cos.acos().to_degrees();
    let point = |sgn: f64| {
        // e⊥ = (−e_y, e_x), 90° counterclockwise of e
        let p = [cx + a * ex - sgn * b * ey, cy + a * ey + sgn * b * ex];
        ContactPoint {
            position: p,
            azimuth_deg: (a * ey + sgn * b * ex)
                .atan2(a * ex - sgn * b * ey)
                .to_degrees(),
            theta_deg,
        }
    };
    Ok([point(1.0), point(-1.0)])
}

/// Contact angle through the droplet where a circle of radius `radius` whose centre is at
/// distance `distance` from the centre of a wall circle of radius `wall_radius` meets it:
/// `acos((R_c² + R² − D²)/(2 R_c R))`, degrees (module doc).
pub fn angle_between_circles_deg(wall_radius: f64, radius: f64, distance: f64) -> f64 {
    ((wall_radius * wall_radius + radius * radius - distance * distance)
        / (2.0 * wall_radius * radius))
        .clamp(-1.0, 1.0)
        .acos()
        .to_degrees()
}

/// The fit points of [`contact_angle_on_circle`] (droplet–gas pair midpoints or interface
/// droplet centres), before any selection by distance from the wall.
///
/// # Errors
/// Unequal slice lengths; non-positive spacing or neighbour radius.
pub fn interface_points<T: Copy + PartialEq>(
    x: &[f64],
    y: &[f64],
    types: &[T],
    params: &CurvedParams<T>,
) -> Result<(Vec<f64>, Vec<f64>)> {
    let n = x.len();
    same_len("y", y.len(), n)?;
    same_len("types", types.len(), n)?;
    positive("spacing", params.spacing)?;
    let radius = positive("neighbour_radius", params.neighbour_radius)?;
    let is_drop = |i: usize| types[i] == params.droplet_type;
    let is_wall = |i: usize| params.wall_type == Some(types[i]);
    let cell = |px: f64, py: f64| ((px / radius).floor() as i64, (py / radius).floor() as i64);
    let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for i in (0..n).filter(|&i| !is_drop(i) && !is_wall(i)) {
        grid.entry(cell(x[i], y[i])).or_default().push(i);
    }
    let r2 = radius * radius;
    let (mut fx, mut fy) = (Vec::new(), Vec::new());
    for i in (0..n).filter(|&i| is_drop(i)) {
        let (cx, cy) = cell(x[i], y[i]);
        let mut interface = false;
        for ox in -1..=1 {
            for oy in -1..=1 {
                let Some(list) = grid.get(&(cx + ox, cy + oy)) else {
                    continue;
                };
                for &j in list {
                    if (x[j] - x[i]).powi(2) + (y[j] - y[i]).powi(2) >= r2 {
                        continue;
                    }
                    interface = true;
                    if params.points == FitPoints::Midpoints {
                        fx.push(0.5 * (x[i] + x[j]));
                        fy.push(0.5 * (y[i] + y[j]));
                    }
                }
            }
        }
        if interface && params.points == FitPoints::ParticleCentres {
            fx.push(x[i]);
            fy.push(y[i]);
        }
    }
    Ok((fx, fy))
}

/// Fits a circle to the points farther than `min_height` from the wall surface (first by
/// their own distance, then by that of their radial foot on the fitted circle, until stable).
fn fit_above_wall(fx: &[f64], fy: &[f64], wall: &CircularWall, min_height: f64) -> Result<Circle> {
    let [cx, cy] = wall.center;
    let dist = |px: f64, py: f64| (px - cx).hypot(py - cy) - wall.radius;
    fit_selected(
        fx,
        fy,
        |px, py| dist(px, py) > min_height,
        // the foot decides; the point itself must also be clear of the wall (a droplet–gas
        // pair lying along the wall surface has its foot far away)
        |foot, p| dist(foot[0], foot[1]) > min_height && dist(p[0], p[1]) > 0.5 * min_height,
        "interface points farther than the minimum height from the wall",
    )
}

/// The contact angle from given interface points (module doc): fit above `min_height`,
/// intersect with the wall, then the half fits.
///
/// # Errors
/// Non-positive wall radius, non-finite `min_height`, fewer than [`MIN_FIT_POINTS`](crate::contact_angle::MIN_FIT_POINTS) points
/// left, collinear points, a circle that does not cross the wall.
pub fn contact_angle_from_points(
    fx: &[f64],
    fy: &[f64],
    wall: &CircularWall,
    min_height: f64,
) -> Result<CurvedContactAngle> {
    same_len("fy", fy.len(), fx.len())?;
    positive("wall radius", wall.radius)?;
    finite("min_height", min_height)?;
    let circle = fit_above_wall(fx, fy, wall, min_height)?;
    let contact = intersect(wall, circle.center, circle.radius)?;
    // the half fits: sides of the axis C → O; e⊥·(p − C) > 0 is the counterclockwise side
    let [cx, cy] = wall.center;
    let [ox, oy] = circle.center;
    let d = (ox - cx).hypot(oy - cy);
    let (ex, ey) = ((ox - cx) / d, (oy - cy) / d);
    let side_of = |px: f64, py: f64| -ey * (px - cx) + ex * (py - cy);
    let mut sides = [None, None];
    for (k, sgn) in [(0usize, 1.0), (1, -1.0)] {
        let (hx, hy): (Vec<f64>, Vec<f64>) = fx
            .iter()
            .zip(fy)
            .filter(|(&px, &py)| sgn * side_of(px, py) > 0.0)
            .map(|(&px, &py)| (px, py))
            .unzip();
        let Ok(c) = fit_above_wall(&hx, &hy, wall, min_height) else {
            continue;
        };
        if let Ok(pts) = intersect(wall, c.center, c.radius) {
            // the intersection on this half's side of the main axis
            sides[k] = pts
                .into_iter()
                .find(|p| sgn * side_of(p.position[0], p.position[1]) > 0.0);
        }
    }
    // arc spanned by the selected points, seen from the fitted centre, measured from the
    // outward axis direction of the droplet (C → O continued), in (−180°, 180°]
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let dist = |px: f64, py: f64| (px - cx).hypot(py - cy) - wall.radius;
    for (&px, &py) in fx.iter().zip(fy) {
        let (ux, uy) = (px - ox, py - oy);
        let dd = ux.hypot(uy);
        if dd == 0.0 {
            continue;
        }
        let foot = (ox + circle.radius * ux / dd, oy + circle.radius * uy / dd);
        if dist(foot.0, foot.1) <= min_height {
            continue;
        }
        let phi = (ex * uy - ey * ux).atan2(ex * ux + ey * uy);
        lo = lo.min(phi);
        hi = hi.max(phi);
    }
    Ok(CurvedContactAngle {
        theta_fit_deg: contact[0].theta_deg,
        contact,
        circle,
        sides,
        arc_deg: (hi - lo).max(0.0).to_degrees(),
    })
}

/// Measures the contact angle of a 2-D droplet on a circular wall from particle positions and
/// types (module doc).
///
/// # Errors
/// Unequal slice lengths, non-positive spacing or radii, no droplet particles, too few fit
/// points, a fitted circle that does not cross the wall.
pub fn contact_angle_on_circle<T: Copy + PartialEq>(
    x: &[f64],
    y: &[f64],
    types: &[T],
    params: &CurvedParams<T>,
) -> Result<CurvedContactAngle> {
    let (fx, fy) = interface_points(x, y, types, params)?;
    contact_angle_from_points(&fx, &fy, &params.wall, params.min_height)
}

#[cfg(test)]
mod tests {
    use super::*;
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
}
