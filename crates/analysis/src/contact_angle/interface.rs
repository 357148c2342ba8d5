//! Finding the interface points of a 2-D droplet and its wall surface.

use super::{ContactAngleParams, FitPoints, WallSide, WallSurface, MIN_FIT_POINTS};
use crate::{positive, same_len, AnalysisError, Result};
use std::collections::HashMap;

/// What the 2-D and 3-D measurements share before their fits: the side `s` (`1` for a bottom
/// wall, `−1` for a top one), the droplet particles and the wall surface in the frame
/// `h' = s·h` where the droplet sits above the wall, `h` the coordinate along the wall normal
/// (y in 2-D, z in 3-D). Detected from the wall particles, the surface lies half a spacing
/// above the wall's layer nearest to the droplet.
///
/// # Errors
/// No droplet particles; detection without `wall_type`, or no wall particles on the wall side.
pub(crate) fn droplet_above_wall<T: Copy + PartialEq>(
    height: &[f64],
    types: &[T],
    params: &ContactAngleParams<T>,
    dx: f64,
) -> Result<(f64, Vec<usize>, f64)> {
    let s = match params.side {
        WallSide::Bottom => 1.0,
        WallSide::Top => -1.0,
    };
    let hp = |i: usize| s * height[i];
    let n = height.len();
    let drops: Vec<usize> = (0..n)
        .filter(|&i| types[i] == params.droplet_type)
        .collect();
    if drops.is_empty() {
        return Err(AnalysisError::TooFewPoints {
            what: "droplet particles",
            found: 0,
            needed: MIN_FIT_POINTS,
        });
    }
    let wall = match params.wall {
        WallSurface::Height(h) => s * crate::finite("wall height", h)?,
        WallSurface::FromWallParticles => {
            if params.wall_type.is_none() {
                return Err(AnalysisError::Geometry(
                    "WallSurface::FromWallParticles needs params.wall_type",
                ));
            }
            let lowest = drops.iter().map(|&i| hp(i)).fold(f64::INFINITY, f64::min);
            let top_layer = (0..n)
                .filter(|&i| params.wall_type == Some(types[i]) && hp(i) < lowest)
                .map(hp)
                .fold(f64::NEG_INFINITY, f64::max);
            if top_layer == f64::NEG_INFINITY {
                return Err(AnalysisError::TooFewPoints {
                    what: "wall particles on the wall side of the droplet",
                    found: 0,
                    needed: 1,
                });
            }
            top_layer + 0.5 * dx
        }
    };
    Ok((s, drops, wall))
}

/// The droplet's interface points and wall, in the frame where the droplet sits above the
/// wall (`y' = y` for a bottom wall, `−y` for a top one): what the circle fit of
/// [`contact_angle`](super::contact_angle) and other shape fits (the Young–Laplace profile of
/// [`crate::sessile::fit_profile_angle`]) are fitted to.
#[derive(Debug, Clone, PartialEq)]
pub struct InterfacePoints {
    /// Interface points `[x, y']` (module doc, [`FitPoints`]).
    pub points: Vec<[f64; 2]>,
    /// The wall surface `y'`.
    pub wall: f64,
    /// Indices of the droplet particles.
    pub droplet: Vec<usize>,
    /// `1` for a bottom wall, `−1` for a top wall: `y' = side·y`.
    pub side: f64,
}

/// Finds the interface points of a 2-D droplet and its wall surface (module doc).
///
/// # Errors
/// Unequal slice lengths; non-positive spacing or radius; no droplet particles; no wall
/// particles below the droplet (detection).
pub fn interface_points<T: Copy + PartialEq>(
    x: &[f64],
    y: &[f64],
    types: &[T],
    params: &ContactAngleParams<T>,
) -> Result<InterfacePoints> {
    let n = x.len();
    same_len("y", y.len(), n)?;
    same_len("types", types.len(), n)?;
    let dx = positive("spacing", params.spacing)?;
    let radius = positive("neighbour_radius", params.neighbour_radius)?;
    crate::finite("min_height", params.min_height)?;
    // work in a frame where the droplet is above the wall: y' = s y
    let (s, drops, wall_p) = droplet_above_wall(y, types, params, dx)?;
    let yp = |i: usize| s * y[i];
    let is_drop = |i: usize| types[i] == params.droplet_type;
    let is_wall = |i: usize| params.wall_type == Some(types[i]);

    let points = gas_pair_points(
        x,
        yp,
        drops.iter().copied(),
        |i| !is_drop(i) && !is_wall(i),
        radius,
        params.points,
    );
    Ok(InterfacePoints {
        points,
        wall: wall_p,
        droplet: drops,
        side: s,
    })
}

/// The fit points of the droplet particles `drops` at `(x[i], y(i))`: the midpoints of every
/// pair with a gas particle (`is_gas`) closer than `radius`, or the centres of the droplet
/// particles that have such a pair (`points`). The gas particles are binned in a cell grid of
/// cell size `radius`, so only the 3×3 cells around a droplet particle are searched.
pub(crate) fn gas_pair_points(
    x: &[f64],
    y: impl Fn(usize) -> f64,
    drops: impl Iterator<Item = usize>,
    is_gas: impl Fn(usize) -> bool,
    radius: f64,
    points: FitPoints,
) -> Vec<[f64; 2]> {
    let cell = |px: f64, py: f64| ((px / radius).floor() as i64, (py / radius).floor() as i64);
    let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for i in (0..x.len()).filter(|&i| is_gas(i)) {
        grid.entry(cell(x[i], y(i))).or_default().push(i);
    }
    let r2 = radius * radius;
    let mut out = Vec::new();
    for i in drops {
        let (cx, cy) = cell(x[i], y(i));
        let mut interface = false;
        for ox in -1..=1 {
            for oy in -1..=1 {
                let Some(list) = grid.get(&(cx + ox, cy + oy)) else {
                    continue;
                };
                for &j in list {
                    if (x[j] - x[i]).powi(2) + (y(j) - y(i)).powi(2) >= r2 {
                        continue;
                    }
                    interface = true;
                    if points == FitPoints::Midpoints {
                        out.push([0.5 * (x[i] + x[j]), 0.5 * (y(i) + y(j))]);
                    }
                }
            }
        }
        if interface && points == FitPoints::ParticleCentres {
            out.push([x[i], y(i)]);
        }
    }
    out
}
