//! Contact angle of a 3-D sessile (or hanging) droplet on a flat wall normal to z.
//!
//! The 3-D analogue of [`crate::contact_angle`], with the same parameters
//! ([`ContactAngleParams`]: droplet and wall types, wall surface given or detected, side,
//! spacing, neighbour radius, minimum height, fit points) and the same two measurements,
//! through the liquid:
//!
//! 1. **Sphere fit.** The fit points are the midpoints of every droplet–gas pair closer than
//!    `neighbour_radius` (default 1.5 dx: the 6 face and 12 edge neighbours of a cubic
//!    lattice site), or the interface droplet particles' centres. Points nearer the wall than
//!    `min_height` are dropped, first by their own height, then by the height of their radial
//!    foot on the fitted sphere, until the selection is stable (the reason is the 2-D one: a
//!    horizontal cut through the band of points around a slanted interface removes more of
//!    its outer side). The sphere is fitted algebraically (the linear least squares of
//!    `x² + y² + z² + Dx + Ey + Fz + G`, Kasa's method in three dimensions), then by
//!    Gauss–Newton on the geometric residuals `|p_i − c| − R`. With the centre at height `h`
//!    above the wall plane, the sphere meets it at `cos θ = −h/R`.
//! 2. **Cap height and base diameter.** For a spherical cap `H/(W/2) = tan(θ/2)` as for a
//!    circular one, so `θ = 2 atan(2H/W)`. `W` is the diameter of the disc with the area of
//!    the first layer (droplet particles less than one spacing above the wall surface), each
//!    particle standing for dx² of it: `W = 2√(N dx²/π)` (the count × dx of the 2-D chord
//!    becomes a count × dx² of the base). `H = z_top − z_w + dx/2`. As in 2-D the first layer
//!    lies dx/2 above the wall, so this is a cross-check of order dx/R only.
//!
//! Coordinates are used as given: a droplet that straddles a periodic boundary must be
//! unwrapped by the caller.

use crate::contact_angle::{droplet_above_wall, ContactAngleParams, FitPoints};
use crate::fit::{fit_selected, normal_equations, refine, solve, RoundFit};
use crate::{positive, same_len, AnalysisError, Result};
use std::collections::HashMap;

/// Result of [`contact_angle_3d`]. Angles are through the liquid, in degrees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactAngle3d {
    /// Angle from the sphere fit.
    pub theta_fit_deg: f64,
    /// Angle `2 atan(2H/W)` from cap height and base diameter.
    pub theta_cap_deg: f64,
    /// Centre of the fitted sphere (original coordinates).
    pub center: [f64; 3],
    /// Radius of the fitted sphere.
    pub radius: f64,
    /// Height (z) of the wall surface used.
    pub wall_z: f64,
    /// Cap height `H`.
    pub height: f64,
    /// Base diameter `W` (of the disc with the first layer's area).
    pub base_diameter: f64,
    /// Radius of the contact circle of the fitted sphere, `√(R² − h²)`.
    pub contact_radius: f64,
    /// Number of fit points.
    pub points_used: usize,
    /// RMS geometric residual of the fit.
    pub residual_rms: f64,
}

/// A fitted sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    /// Centre.
    pub center: [f64; 3],
    /// Radius.
    pub radius: f64,
    /// RMS geometric residual `√(mean (|p − c| − R)²)`.
    pub residual_rms: f64,
    /// Number of points fitted.
    pub points: usize,
}

/// Measures the contact angle of a 3-D droplet on a wall plane `z = const` (module doc).
///
/// # Errors
/// Unequal slice lengths; non-positive spacing or radius; no droplet particles; no wall
/// particles on the wall side (detection); fewer than [`MIN_FIT_POINTS`](crate::contact_angle::MIN_FIT_POINTS) fit points; an
/// empty first layer; a fitted sphere that does not reach the wall plane.
pub fn contact_angle_3d<T: Copy + PartialEq>(
    x: &[f64],
    y: &[f64],
    z: &[f64],
    types: &[T],
    params: &ContactAngleParams<T>,
) -> Result<ContactAngle3d> {
    let dx = positive("spacing", params.spacing)?;
    let found = interface_points_3d(x, y, z, types, params)?;
    let (s, wall) = (found.side, found.wall);
    // first by each point's own height, then by that of its radial foot on the sphere
    let sphere: Sphere = fit_selected(
        &found.points,
        |p| p[2] - wall > params.min_height,
        |foot, _| foot[2] - wall > params.min_height,
        "interface points above the minimum height",
    )?;
    let h = sphere.center[2] - wall;
    if h.abs() >= sphere.radius {
        return Err(AnalysisError::Geometry(
            "the fitted sphere does not reach the wall plane",
        ));
    }
    let theta_fit_deg = (-h / sphere.radius).acos().to_degrees();

    let zp = |i: usize| s * z[i];
    let first = found.droplet.iter().filter(|&&i| zp(i) - wall < dx).count();
    if first == 0 {
        return Err(AnalysisError::TooFewPoints {
            what: "droplet particles in the first layer above the wall",
            found: 0,
            needed: 1,
        });
    }
    let base_diameter = 2.0 * (first as f64 * dx * dx / std::f64::consts::PI).sqrt();
    let top = found
        .droplet
        .iter()
        .map(|&i| zp(i))
        .fold(f64::NEG_INFINITY, f64::max);
    let height = top - wall + 0.5 * dx;
    let theta_cap_deg = (2.0 * (2.0 * height / base_diameter).atan()).to_degrees();
    let [cx, cy, cz] = sphere.center;
    Ok(ContactAngle3d {
        theta_fit_deg,
        theta_cap_deg,
        center: [cx, cy, s * cz],
        radius: sphere.radius,
        wall_z: s * wall,
        height,
        base_diameter,
        contact_radius: (sphere.radius.powi(2) - h * h).sqrt(),
        points_used: sphere.points,
        residual_rms: sphere.residual_rms,
    })
}

/// The interface points of a 3-D droplet in the frame where it sits above the wall
/// (`z' = side·z`).
#[derive(Debug, Clone, PartialEq)]
pub struct InterfacePoints3d {
    /// Interface points `[x, y, z']`.
    pub points: Vec<[f64; 3]>,
    /// The wall surface `z'`.
    pub wall: f64,
    /// Indices of the droplet particles.
    pub droplet: Vec<usize>,
    /// `1` for a bottom wall, `−1` for a top wall.
    pub side: f64,
}

/// Finds the interface points of a 3-D droplet and its wall plane (module doc).
///
/// # Errors
/// As [`contact_angle_3d`], for the parts before the fit.
pub fn interface_points_3d<T: Copy + PartialEq>(
    x: &[f64],
    y: &[f64],
    z: &[f64],
    types: &[T],
    params: &ContactAngleParams<T>,
) -> Result<InterfacePoints3d> {
    let n = x.len();
    same_len("y", y.len(), n)?;
    same_len("z", z.len(), n)?;
    same_len("types", types.len(), n)?;
    let dx = positive("spacing", params.spacing)?;
    let radius = positive("neighbour_radius", params.neighbour_radius)?;
    crate::finite("min_height", params.min_height)?;
    let (s, droplet, wall) = droplet_above_wall(z, types, params, dx)?;
    let zp = |i: usize| s * z[i];
    let is_drop = |i: usize| types[i] == params.droplet_type;
    let is_wall = |i: usize| params.wall_type == Some(types[i]);
    let cell = |i: usize| [x[i], y[i], zp(i)].map(|c| (c / radius).floor() as i64);
    let mut grid: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
    for i in (0..n).filter(|&i| !is_drop(i) && !is_wall(i)) {
        grid.entry(cell(i)).or_default().push(i);
    }
    let r2 = radius * radius;
    let mut points = Vec::new();
    for &i in &droplet {
        let c = cell(i);
        let pi = [x[i], y[i], zp(i)];
        let mut has_gas = false;
        for o in 0..27 {
            let key = [c[0] + o % 3 - 1, c[1] + (o / 3) % 3 - 1, c[2] + o / 9 - 1];
            let Some(list) = grid.get(&key) else {
                continue;
            };
            for &j in list {
                let pj = [x[j], y[j], zp(j)];
                let d2: f64 = (0..3).map(|k| (pj[k] - pi[k]).powi(2)).sum();
                if d2 >= r2 {
                    continue;
                }
                has_gas = true;
                if params.points == FitPoints::Midpoints {
                    points.push([
                        0.5 * (pi[0] + pj[0]),
                        0.5 * (pi[1] + pj[1]),
                        0.5 * (pi[2] + pj[2]),
                    ]);
                }
            }
        }
        if has_gas && params.points == FitPoints::ParticleCentres {
            points.push(pi);
        }
    }
    Ok(InterfacePoints3d {
        points,
        wall,
        droplet,
        side: s,
    })
}

/// Least-squares sphere through points: the algebraic fit (`|p|² = 2 c·p + k`, linear in
/// `c` and `k = R² − |c|²`) as the start, then Gauss–Newton with step halving on the geometric
/// residuals `d_i − R` (Jacobian rows `(−(p_i − c)/d_i, −1)`). Coordinates are centred on
/// the mean point first, for conditioning.
///
/// # Errors
/// Fewer than 4 points, or points on one plane or circle (singular algebraic fit).
pub fn fit_sphere(points: &[[f64; 3]]) -> Result<Sphere> {
    let n = points.len();
    if n < 4 {
        return Err(AnalysisError::TooFewPoints {
            what: "points for a sphere fit",
            found: n,
            needed: 4,
        });
    }
    let nf = n as f64;
    let mut mean = [0.0; 3];
    for p in points {
        for k in 0..3 {
            mean[k] += p[k] / nf;
        }
    }
    let u: Vec<[f64; 3]> = points
        .iter()
        .map(|p| [p[0] - mean[0], p[1] - mean[1], p[2] - mean[2]])
        .collect();
    let (m, rhs) = normal_equations(u.iter().map(|q| {
        (
            [2.0 * q[0], 2.0 * q[1], 2.0 * q[2], 1.0],
            q[0] * q[0] + q[1] * q[1] + q[2] * q[2],
        )
    }));
    let [a, b, c, k] =
        solve(m, rhs).ok_or(AnalysisError::Geometry("points lie on a plane or a circle"))?;
    let r0 = k + a * a + b * b + c * c;
    if r0.is_nan() || r0 <= 0.0 {
        return Err(AnalysisError::Geometry("algebraic sphere fit failed"));
    }
    let dist = |q: &[f64; 3], p: &[f64; 4]| {
        ((q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) + (q[2] - p[2]).powi(2)).sqrt()
    };
    let (p, f) = refine(
        n,
        [a, b, c, r0.sqrt()],
        |i, p| dist(&u[i], p),
        |i, p, d| {
            let q = &u[i];
            [
                -(q[0] - p[0]) / d,
                -(q[1] - p[1]) / d,
                -(q[2] - p[2]) / d,
                -1.0,
            ]
        },
    );
    Ok(Sphere {
        center: [p[0] + mean[0], p[1] + mean[1], p[2] + mean[2]],
        radius: p[3].abs(),
        residual_rms: (f / nf).sqrt(),
        points: n,
    })
}

impl RoundFit<3> for Sphere {
    fn fit(points: &[[f64; 3]]) -> Result<Self> {
        fit_sphere(points)
    }

    fn foot(&self, p: &[f64; 3]) -> [f64; 3] {
        let c = self.center;
        let d = (0..3).map(|k| (p[k] - c[k]).powi(2)).sum::<f64>().sqrt();
        if d > 0.0 {
            std::array::from_fn(|k| c[k] + self.radius * (p[k] - c[k]) / d)
        } else {
            *p
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact_angle::{WallSide, WallSurface};
    use crate::SplitMix64;

    const GAS: u8 = 1;
    const DROP: u8 = 2;
    const WALL: u8 = 3;

    struct Synthetic {
        x: Vec<f64>,
        y: Vec<f64>,
        z: Vec<f64>,
        t: Vec<u8>,
        dx: f64,
        wall_z: f64,
        radius: f64,
        center: [f64; 3],
    }

    /// Spherical cap of contact angle `theta` with the volume of a hemisphere of radius `r0`
    /// on a cubic lattice of spacing `dx`, 3 wall layers below (surface at z = 3dx), gas
    /// around; positions jittered by up to `jitter` dx per axis before the cap is cut out.
    /// The centre is off-lattice so that no symmetry hides errors.
    fn synthetic(theta_deg: f64, r0: f64, dx: f64, jitter: f64, seed: u64) -> Synthetic {
        let c = theta_deg.to_radians().cos();
        let radius = r0 * (2.0 / ((2.0 + c) * (1.0 - c).powi(2))).cbrt();
        let wall_z = 3.0 * dx;
        let base = if theta_deg < 90.0 {
            radius * theta_deg.to_radians().sin()
        } else {
            radius
        };
        let n = ((2.0 * base + 8.0 * dx) / dx).ceil() as usize;
        let center = [
            0.5 * n as f64 * dx + 0.31 * dx,
            0.5 * n as f64 * dx - 0.17 * dx,
            wall_z - radius * c,
        ];
        let nz = ((center[2] + radius + 4.0 * dx) / dx).ceil() as usize;
        let mut rng = SplitMix64(seed);
        let mut s = Synthetic {
            x: vec![],
            y: vec![],
            z: vec![],
            t: vec![],
            dx,
            wall_z,
            radius,
            center,
        };
        for k in 0..nz {
            for j in 0..n {
                for i in 0..n {
                    let mut p = [i, j, k].map(|v| (v as f64 + 0.5) * dx);
                    let kind = if k < 3 {
                        WALL
                    } else {
                        for v in &mut p {
                            *v += jitter * dx * (2.0 * rng.uniform() - 1.0);
                        }
                        let d2: f64 = (0..3).map(|a| (p[a] - center[a]).powi(2)).sum();
                        if d2 < radius * radius && p[2] > wall_z {
                            DROP
                        } else {
                            GAS
                        }
                    };
                    s.x.push(p[0]);
                    s.y.push(p[1]);
                    s.z.push(p[2]);
                    s.t.push(kind);
                }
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

    fn measure(s: &Synthetic) -> ContactAngle3d {
        contact_angle_3d(&s.x, &s.y, &s.z, &s.t, &params(s)).unwrap()
    }

    #[test]
    fn sphere_fit_recovers_an_exact_cap() {
        // points on a 40° cap of a sphere: the algebraic start is biased on a small cap, the
        // geometric refinement must be exact
        let (c, r) = ([0.3, -1.2, 0.5], 0.77);
        let mut pts = Vec::new();
        for i in 0..12 {
            for j in 0..20 {
                let pol = (5.0 + 35.0 * i as f64 / 11.0f64).to_radians();
                let az = (18.0 * j as f64).to_radians();
                pts.push([
                    c[0] + r * pol.sin() * az.cos(),
                    c[1] + r * pol.sin() * az.sin(),
                    c[2] + r * pol.cos(),
                ]);
            }
        }
        let s = fit_sphere(&pts).unwrap();
        for (got, want) in s.center.iter().zip(c) {
            assert!((got - want).abs() < 1e-9, "{s:?}");
        }
        assert!((s.radius - r).abs() < 1e-9 && s.residual_rms < 1e-9);
        // coplanar points and too few points are errors
        let flat: Vec<[f64; 3]> = (0..10).map(|i| [i as f64, (i * i) as f64, 0.0]).collect();
        assert!(fit_sphere(&flat).is_err());
        assert!(fit_sphere(&pts[..3]).is_err());
    }

    /// Tolerances (degrees) of the sphere fit and of the cap cross-check on a lattice cap of
    /// the volume of a hemisphere of radius 0.2 (the simulated droplets), by spacing. Why these
    /// are honest: the sphere radius is 5–12 dx at dx = 1/30 (R/dx 5.1 at 135°, 8.8 at 60°),
    /// 7.6–17 dx at 1/45 and 10–23 dx at 1/60, and a lattice sphere's midpoints scatter about
    /// the true surface by a lattice aliasing of ±0.1–0.4 dx in the radius at the coarsest
    /// spacing, which `dθ = (δh − cos(π−θ) δR)/(R sin θ)` turns into degrees growing like dx/R.
    /// Measured over 45°–135°, the exact lattice and three jitters of 0.1 dx: largest fit
    /// errors 1.91° (1/30), 0.75° (1/45), 0.48° (1/60), i.e. the 2-D circle fit's 0.5° is
    /// reached at R/dx ≈ 12–23, comparable to the 2-D test's R/dx = 16; the cap formula errs
    /// by up to 8.1° (1/30), 4.9° (1/45), 2.4° (1/60): its base is the first layer's area,
    /// which the lattice quantises in rings of sites, so it is a coarse cross-check only.
    fn tolerances(dx: f64) -> (f64, f64) {
        match (1.0 / dx).round() as u32 {
            30 => (2.0, 8.5),
            45 => (0.8, 5.0),
            _ => (0.5, 2.5),
        }
    }

    #[test]
    fn lattice_caps_of_known_angle() {
        for dx in [1.0 / 30.0, 1.0 / 45.0, 1.0 / 60.0] {
            let (fit_tol, cap_tol) = tolerances(dx);
            for theta in [45.0, 60.0, 75.0, 90.0, 105.0, 120.0, 135.0] {
                for (jitter, seed) in [(0.0, 1), (0.1, 7), (0.1, 8), (0.1, 9)] {
                    let s = synthetic(theta, 0.2, dx, jitter, seed);
                    let r = measure(&s);
                    let what = format!("dx=1/{:.0} {theta}° jitter {jitter}: {r:?}", 1.0 / dx);
                    assert!((r.wall_z - s.wall_z).abs() < 1e-12, "{what}");
                    assert!((r.theta_fit_deg - theta).abs() < fit_tol, "{what}");
                    assert!((r.theta_cap_deg - theta).abs() < cap_tol, "{what}");
                    assert!((r.radius - s.radius).abs() < 0.7 * dx, "{what}");
                    for k in 0..2 {
                        assert!((r.center[k] - s.center[k]).abs() < 0.5 * dx, "{what}");
                    }
                    assert!(r.residual_rms < 0.5 * dx, "{what}");
                }
            }
        }
    }

    #[test]
    fn hanging_droplet_is_the_mirror_image() {
        let s = synthetic(120.0, 0.2, 1.0 / 30.0, 0.0, 1);
        let bottom = measure(&s);
        let zm: Vec<f64> = s.z.iter().map(|v| 1.0 - v).collect();
        let p = ContactAngleParams {
            side: WallSide::Top,
            ..params(&s)
        };
        let top = contact_angle_3d(&s.x, &s.y, &zm, &s.t, &p).unwrap();
        assert!((top.theta_fit_deg - bottom.theta_fit_deg).abs() < 1e-9);
        assert!((top.theta_cap_deg - bottom.theta_cap_deg).abs() < 1e-9);
        assert!((top.wall_z - (1.0 - s.wall_z)).abs() < 1e-12);
        assert!((top.center[2] - (1.0 - bottom.center[2])).abs() < 1e-9);
    }

    #[test]
    fn errors_not_panics() {
        let s = synthetic(90.0, 0.2, 1.0 / 30.0, 0.0, 1);
        let run = |p: &ContactAngleParams<u8>| contact_angle_3d(&s.x, &s.y, &s.z, &s.t, p);
        assert!(run(&ContactAngleParams {
            droplet_type: 9,
            ..params(&s)
        })
        .is_err());
        assert!(matches!(
            run(&ContactAngleParams {
                min_height: 1.0,
                ..params(&s)
            }),
            Err(AnalysisError::TooFewPoints { .. })
        ));
        assert!(run(&ContactAngleParams {
            wall_type: None,
            ..params(&s)
        })
        .is_err());
        assert!(matches!(
            contact_angle_3d(&s.x[1..], &s.y, &s.z, &s.t, &params(&s)),
            Err(AnalysisError::LengthMismatch { .. })
        ));
    }
}
