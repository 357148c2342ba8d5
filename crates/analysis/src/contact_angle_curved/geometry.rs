//! Where a droplet circle meets the wall circle, and the contact angle there.

use super::{CircularWall, ContactPoint};
use crate::{positive, AnalysisError, Result};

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
