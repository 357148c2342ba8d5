//! Contact angle of a 2-D sessile (or hanging) droplet from particle data.
//!
//! Two measurements, both through the liquid (0°..180°):
//!
//! 1. **Circle fit.** Interface particles are droplet particles with a neighbour of a third
//!    type (neither droplet nor wall, i.e. gas) within `neighbour_radius`, found with a cell
//!    grid. The fit points are by default the midpoints of all such droplet–gas pairs, where
//!    the colour function crosses ½ ([`FitPoints::Midpoints`]; every pair counts, so lattice
//!    ties do not matter), or the interface particles' own centres ([`FitPoints::ParticleCentres`], which lies about dx/2 inside the
//!    interface and so under-estimates the radius). Points closer to the wall than
//!    `min_height` are dropped (the contact-line region is distorted by the wall): first by
//!    their own height, then, after each fit, by the height of their radial foot on the
//!    fitted circle, until the selection is stable (a horizontal cut through the band of
//!    points around a slanted interface would otherwise remove more of its outer side). A circle is
//!    fitted by the algebraic method of Kasa (1976, IEEE Trans. Instrum. Meas. 25, 8:
//!    least squares of `x² + y² + Dx + Ey + F`), then refined by Gauss–Newton on the geometric
//!    residuals `|p_i − c| − R` (Chernov 2010, *Circular and Linear Regression*, §4). With the
//!    centre at height `h` above the wall line and radius `R`, the circle meets the wall at
//!    `cos θ = −h/R`: obtuse when the centre is on the droplet's side of the wall.
//! 2. **Cap height and base width** (anchors.md §5): for a circular cap `H/(W/2) = tan(θ/2)`,
//!    so `θ = 2 atan(2H/W)`. `W = x_max − x_min + dx` over the droplet particles of the first
//!    layer (less than one spacing from the wall surface), each end particle standing for half
//!    a spacing beyond its centre; `H = y_top − y_w + dx/2` with `y_top` the droplet particle
//!    farthest from the wall, again half a spacing below the free surface. `W` is the chord at
//!    the first layer (≈ dx/2 above the wall), which the formula treats as the base: an error
//!    of order `dx/R` in the angle (measured 0.3–3.6° at R/dx = 16–94), so this is a cross-check only.
//!
//! The wall surface is given as a height, or detected from the wall particles: for a bottom
//! wall the highest wall particle below the droplet's lowest particle, plus dx/2 (the
//! reference's walls are particle rows whose surface is half a spacing beyond the last row).
//! Coordinates are used as given: a droplet that straddles a periodic x boundary must be
//! unwrapped by the caller.

mod circle;
mod interface;
#[cfg(test)]
mod tests;

pub use circle::{fit_circle, Circle};
pub(crate) use interface::{droplet_above_wall, gas_pair_points};
pub use interface::{interface_points, InterfacePoints};

use crate::fit::fit_selected;
use crate::{positive, AnalysisError, Result};

/// On which side of the droplet the wall is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WallSide {
    /// Wall below, droplet sitting on it (sessile; default).
    #[default]
    Bottom,
    /// Wall above, droplet hanging from it.
    Top,
}

/// Where the wall surface is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WallSurface {
    /// The wall surface is the line `y = value`.
    Height(f64),
    /// Detect it from the particles of `wall_type` (module doc); needs
    /// [`ContactAngleParams::wall_type`].
    FromWallParticles,
}

/// Which points the circle is fitted to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FitPoints {
    /// Midpoints of every droplet–gas pair closer than the neighbour radius (default; the
    /// colour function crosses ½ there, so on average they lie on the interface).
    #[default]
    Midpoints,
    /// The interface droplet particles' own centres (about dx/2 inside the interface).
    ParticleCentres,
}

/// Parameters of [`contact_angle`]. Build with [`ContactAngleParams::new`] and change fields.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactAngleParams<T> {
    /// Type of the droplet particles.
    pub droplet_type: T,
    /// Type of the wall particles (excluded from the "gas" neighbours; used to detect the wall
    /// surface) (default: `None`: every non-droplet particle counts as gas).
    pub wall_type: Option<T>,
    /// The wall surface.
    pub wall: WallSurface,
    /// Which side the wall is on (default: [`WallSide::Bottom`]).
    pub side: WallSide,
    /// Lattice spacing `dx` (> 0; used for the half-spacing corrections and the defaults).
    pub spacing: f64,
    /// Interface detection radius (default: `1.5 dx`, which sees the 8 lattice neighbours).
    pub neighbour_radius: f64,
    /// Fit points nearer to the wall surface than this are dropped (default: `2 dx`).
    pub min_height: f64,
    /// Fit points (default: [`FitPoints::Midpoints`]).
    pub points: FitPoints,
}

impl<T> ContactAngleParams<T> {
    /// Parameters with the defaults listed on each field.
    pub fn new(droplet_type: T, spacing: f64, wall: WallSurface) -> Self {
        ContactAngleParams {
            droplet_type,
            wall_type: None,
            wall,
            side: WallSide::Bottom,
            spacing,
            neighbour_radius: 1.5 * spacing,
            min_height: 2.0 * spacing,
            points: FitPoints::Midpoints,
        }
    }
}

/// Result of [`contact_angle`]. Angles are through the liquid, in degrees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactAngle {
    /// Angle from the circle fit.
    pub theta_fit_deg: f64,
    /// Angle `2 atan(2H/W)` from cap height and base width.
    pub theta_cap_deg: f64,
    /// Centre of the fitted circle (original coordinates).
    pub center: [f64; 2],
    /// Radius of the fitted circle.
    pub radius: f64,
    /// Height of the wall surface used.
    pub wall_y: f64,
    /// Cap height `H` (distance from the wall surface to the top of the droplet).
    pub height: f64,
    /// Base width `W`.
    pub base_width: f64,
    /// Number of fit points.
    pub points_used: usize,
    /// RMS geometric residual `√(mean (|p − c| − R)²)` of the fit.
    pub residual_rms: f64,
}

/// Fewest fit points accepted (a circle has three parameters).
pub const MIN_FIT_POINTS: usize = 6;

/// Measures the contact angle of a 2-D droplet (module doc for the method).
///
/// # Arguments
/// * `x`, `y`, `types`: particle positions and types (equal lengths).
/// * `params`: droplet and wall description, see [`ContactAngleParams`].
///
/// # Errors
/// Unequal slice lengths; non-positive spacing or radius; no wall particles below the
/// droplet (detection); fewer than [`MIN_FIT_POINTS`] fit points; an empty first layer; a
/// fitted circle that does not reach the wall line.
pub fn contact_angle<T: Copy + PartialEq>(
    x: &[f64],
    y: &[f64],
    types: &[T],
    params: &ContactAngleParams<T>,
) -> Result<ContactAngle> {
    let dx = positive("spacing", params.spacing)?;
    let found = interface_points(x, y, types, params)?;
    let (s, wall_p, drops) = (found.side, found.wall, &found.droplet);
    let yp = |i: usize| s * y[i];
    // first selection by the height of each point, then by the height of its radial foot on
    // the current circle: a horizontal cut through the band of points around a slanted
    // interface would remove more of the band's outer side (biasing the fit inwards)
    let circle: Circle = fit_selected(
        &found.points,
        |p| p[1] - wall_p > params.min_height,
        |foot, _| foot[1] - wall_p > params.min_height,
        "interface points above the minimum height",
    )?;
    let h = circle.center[1] - wall_p;
    if h.abs() >= circle.radius {
        return Err(AnalysisError::Geometry(
            "the fitted circle does not reach the wall line",
        ));
    }
    let theta_fit_deg = (-h / circle.radius).acos().to_degrees();

    // cap height and base width
    let first: Vec<usize> = drops
        .iter()
        .copied()
        .filter(|&i| yp(i) - wall_p < dx)
        .collect();
    if first.is_empty() {
        return Err(AnalysisError::TooFewPoints {
            what: "droplet particles in the first layer above the wall",
            found: 0,
            needed: 1,
        });
    }
    let xmin = first.iter().map(|&i| x[i]).fold(f64::INFINITY, f64::min);
    let xmax = first
        .iter()
        .map(|&i| x[i])
        .fold(f64::NEG_INFINITY, f64::max);
    let top = drops
        .iter()
        .map(|&i| yp(i))
        .fold(f64::NEG_INFINITY, f64::max);
    let base_width = xmax - xmin + dx;
    let height = top - wall_p + 0.5 * dx;
    let theta_cap_deg = (2.0 * (2.0 * height / base_width).atan()).to_degrees();

    Ok(ContactAngle {
        theta_fit_deg,
        theta_cap_deg,
        center: [circle.center[0], s * circle.center[1]],
        radius: circle.radius,
        wall_y: s * wall_p,
        height,
        base_width,
        points_used: circle.points,
        residual_rms: circle.residual_rms,
    })
}
