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

mod geometry;
#[cfg(test)]
mod tests;

pub use geometry::{angle_between_circles_deg, intersect};

use crate::contact_angle::{gas_pair_points, Circle, FitPoints};
use crate::fit::fit_selected;
use crate::{finite, positive, same_len, Result};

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
    let points = gas_pair_points(
        x,
        |i| y[i],
        (0..n).filter(|&i| is_drop(i)),
        |i| !is_drop(i) && !is_wall(i),
        radius,
        params.points,
    );
    let (fx, fy) = points.into_iter().map(|p| (p[0], p[1])).unzip();
    Ok((fx, fy))
}

/// Fits a circle to the points farther than `min_height` from the wall surface (first by
/// their own distance, then by that of their radial foot on the fitted circle, until stable).
fn fit_above_wall(fx: &[f64], fy: &[f64], wall: &CircularWall, min_height: f64) -> Result<Circle> {
    let [cx, cy] = wall.center;
    let dist = |px: f64, py: f64| (px - cx).hypot(py - cy) - wall.radius;
    let points: Vec<[f64; 2]> = fx.iter().zip(fy).map(|(&px, &py)| [px, py]).collect();
    fit_selected(
        &points,
        |p| dist(p[0], p[1]) > min_height,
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
