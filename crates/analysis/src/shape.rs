//! Shape measures: gyration tensor as LAMMPS `compute gyration`, shape anisotropy, equivalent
//! radii, and the exact radii of gyration of simple shapes.
//!
//! LAMMPS `compute gyration` (doc page `compute_gyration`): with total mass `M` and centre of
//! mass `r_cm`, `Rg² = (1/M) Σ m_i |r_i − r_cm|²` (the scalar is `Rg`), and the vector is the
//! symmetric tensor `(1/M) Σ m_i Δa Δb` in the order `xx, yy, zz, xy, xz, yz`. The reference
//! fork's 2014 LAMMPS stores the *square roots* of these six entries instead
//! (reference-physics.md `contact_angle`/`droplet_grid`); [`Gyration::legacy_vector`] gives
//! that form. Coordinates must be unwrapped (LAMMPS uses image flags).

use crate::{same_len, AnalysisError, Result};

/// Mass-weighted gyration of a set of points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gyration {
    /// Radius of gyration `Rg` (LAMMPS scalar).
    pub rg: f64,
    /// Gyration tensor `(1/M) Σ m Δa Δb`, order `xx, yy, zz, xy, xz, yz` (modern LAMMPS vector).
    pub tensor: [f64; 6],
    /// Centre of mass (z = 0 for 2-D input).
    pub center: [f64; 3],
    /// Total mass `M` (the point count when no masses are given).
    pub mass: f64,
}

impl Gyration {
    /// The vector of the reference's 2014 LAMMPS: `√` of each tensor entry, NaN where the
    /// entry is negative (off-diagonal terms), as its `rg.dat`/`com.dat` files contain.
    pub fn legacy_vector(&self) -> [f64; 6] {
        self.tensor.map(f64::sqrt)
    }

    /// Principal values `(λ₁ >= λ₂)` of the in-plane (x, y) block of the tensor, i.e. the
    /// squared semi-axes-like second moments along the principal directions.
    pub fn principal_2d(&self) -> (f64, f64) {
        let [xx, yy, _, xy, _, _] = self.tensor;
        let mean = 0.5 * (xx + yy);
        let dev = (0.25 * (xx - yy).powi(2) + xy * xy).sqrt();
        (mean + dev, mean - dev)
    }
}

/// Gyration of points `(x, y[, z])` with optional per-point masses (unit masses otherwise):
/// `Rg² = Σ m |r − r_cm|² / Σ m` and the tensor of [`Gyration`] (module doc). Pass `z = None`
/// in 2-D (LAMMPS then has z = const, which contributes nothing).
///
/// # Errors
/// Unequal lengths, no points, or a non-positive total mass.
pub fn gyration(x: &[f64], y: &[f64], z: Option<&[f64]>, mass: Option<&[f64]>) -> Result<Gyration> {
    let n = x.len();
    same_len("y", y.len(), n)?;
    if let Some(z) = z {
        same_len("z", z.len(), n)?;
    }
    if let Some(m) = mass {
        same_len("mass", m.len(), n)?;
    }
    if n == 0 {
        return Err(AnalysisError::TooFewPoints {
            what: "points",
            found: 0,
            needed: 1,
        });
    }
    let m = |i: usize| mass.map_or(1.0, |m| m[i]);
    let zc = |i: usize| z.map_or(0.0, |z| z[i]);
    let total: f64 = (0..n).map(m).sum();
    if total.is_nan() || total <= 0.0 {
        return Err(AnalysisError::BadParameter {
            name: "total mass",
            value: total,
            reason: "must be > 0",
        });
    }
    let mut c = [0.0; 3];
    for i in 0..n {
        c[0] += m(i) * x[i];
        c[1] += m(i) * y[i];
        c[2] += m(i) * zc(i);
    }
    let c = c.map(|v| v / total);
    // second moments about the centre of mass (two passes: no cancellation)
    let mut t = [0.0; 6];
    for i in 0..n {
        let d = [x[i] - c[0], y[i] - c[1], zc(i) - c[2]];
        let w = m(i);
        t[0] += w * d[0] * d[0];
        t[1] += w * d[1] * d[1];
        t[2] += w * d[2] * d[2];
        t[3] += w * d[0] * d[1];
        t[4] += w * d[0] * d[2];
        t[5] += w * d[1] * d[2];
    }
    let tensor = t.map(|v| v / total);
    Ok(Gyration {
        rg: (tensor[0] + tensor[1] + tensor[2]).sqrt(),
        tensor,
        center: c,
        mass: total,
    })
}

/// The reference's "relative shape anisotropy" of `droplet_grid`:
/// `κ² = 2(a² + b²)/(a + b)² − 1 = ((a − b)/(a + b))²`, with `a`, `b` the RMS x- and
/// y-extents (its `c_rg[1]`, `c_rg[2]`, the [`Gyration::legacy_vector`] entries 0 and 1).
/// 0 for a circle, 1 for a line. The second form is used (no cancellation near 0).
pub fn shape_anisotropy_2d(a: f64, b: f64) -> f64 {
    ((a - b) / (a + b)).powi(2)
}

/// Radius of the circle with the area `N dx²` of `n` particles of spacing `dx`:
/// `R = dx √(N/π)`.
pub fn equivalent_radius_2d(n: usize, dx: f64) -> f64 {
    dx * (n as f64 / std::f64::consts::PI).sqrt()
}

/// Radius of the sphere with the volume `N dx³` of `n` particles: `R = dx (3N/(4π))^(1/3)`.
pub fn equivalent_radius_3d(n: usize, dx: f64) -> f64 {
    dx * (3.0 * n as f64 / (4.0 * std::f64::consts::PI)).cbrt()
}

/// `Rg` of a uniform disc of radius `R`: `R/√2` (`∫ r² dA / A = R²/2`).
pub fn rg_disc(r: f64) -> f64 {
    r * std::f64::consts::FRAC_1_SQRT_2
}

/// `Rg` of a uniform ball of radius `R`: `√(3/5) R` (`∫ r² dV / V = 3R²/5`).
pub fn rg_sphere(r: f64) -> f64 {
    (0.6f64).sqrt() * r
}

/// `Rg` of a uniform square of side `a`: `a/√6` (two axes of `a²/12` each).
pub fn rg_square(a: f64) -> f64 {
    a / 6f64.sqrt()
}

/// `Rg` of a uniform cube of side `a`: `a/2` (three axes of `a²/12` each).
pub fn rg_cube(a: f64) -> f64 {
    0.5 * a
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Midpoint-rule lattice filling a shape: the centres of the cells of side h inside it.
    fn lattice(dim: usize, half: f64, h: f64, inside: impl Fn(&[f64; 3]) -> bool) -> [Vec<f64>; 3] {
        let n = (2.0 * half / h).round() as i64;
        let mut out = [Vec::new(), Vec::new(), Vec::new()];
        let nz = if dim == 3 { n } else { 1 };
        for k in 0..nz {
            for j in 0..n {
                for i in 0..n {
                    let p = [
                        -half + (i as f64 + 0.5) * h,
                        -half + (j as f64 + 0.5) * h,
                        if dim == 3 {
                            -half + (k as f64 + 0.5) * h
                        } else {
                            0.0
                        },
                    ];
                    if inside(&p) {
                        for d in 0..3 {
                            out[d].push(p[d]);
                        }
                    }
                }
            }
        }
        out
    }

    #[test]
    fn two_point_example_by_hand() {
        // masses 1 at (0,0,0) and 3 at (4,0,0): cm x = 3, Rg^2 = (9 + 3)/4 = 3
        let g = gyration(
            &[0.0, 4.0],
            &[0.0, 0.0],
            Some(&[0.0, 0.0]),
            Some(&[1.0, 3.0]),
        )
        .unwrap();
        assert_eq!(g.center, [3.0, 0.0, 0.0]);
        assert!((g.rg * g.rg - 3.0).abs() < 1e-15);
        assert_eq!(g.tensor, [3.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        assert_eq!(g.mass, 4.0);
        // a tilted pair: xy term negative -> legacy sqrt is NaN, as the reference's c_rg[4]
        let g = gyration(&[0.0, 1.0], &[1.0, 0.0], None, None).unwrap();
        assert!((g.tensor[3] + 0.25).abs() < 1e-15);
        assert!(g.legacy_vector()[3].is_nan());
        assert!((g.legacy_vector()[0] - 0.5).abs() < 1e-15);
        let (l1, l2) = g.principal_2d();
        assert!((l1 - 0.5).abs() < 1e-15 && l2.abs() < 1e-15);
    }

    #[test]
    fn exact_rg_of_shapes_by_numerical_integration() {
        let h = 1.0 / 200.0;
        let (r, a) = (0.8, 1.3);
        let disc = lattice(2, 1.0, h, |p| p[0] * p[0] + p[1] * p[1] < r * r);
        let g = gyration(&disc[0], &disc[1], None, None).unwrap();
        assert!(
            (g.rg - rg_disc(r)).abs() < 2e-4 * r,
            "{} vs {}",
            g.rg,
            rg_disc(r)
        );
        let square = lattice(2, 0.5 * a, h * a, |_| true);
        let g = gyration(&square[0], &square[1], None, None).unwrap();
        // midpoint rule for x^2 on n cells: a^2/12 (1 - 1/n^2)
        assert!((g.rg - rg_square(a)).abs() < 1e-4 * a);
        let h = 1.0 / 60.0;
        let ball = lattice(3, 1.0, h, |p| {
            p[0] * p[0] + p[1] * p[1] + p[2] * p[2] < r * r
        });
        let g = gyration(&ball[0], &ball[1], Some(&ball[2]), None).unwrap();
        assert!(
            (g.rg - rg_sphere(r)).abs() < 1e-3 * r,
            "{} vs {}",
            g.rg,
            rg_sphere(r)
        );
        let cube = lattice(3, 0.5 * a, h * a, |_| true);
        let g = gyration(&cube[0], &cube[1], Some(&cube[2]), None).unwrap();
        assert!((g.rg - rg_cube(a)).abs() < 1e-3 * a);
        // isotropic shapes: equal diagonal entries, zero off-diagonal
        assert!((g.tensor[0] - g.tensor[2]).abs() < 1e-12 && g.tensor[5].abs() < 1e-12);
    }

    #[test]
    fn reference_square_to_sphere_numbers() {
        // reference-physics.md: cube side 0.4 -> Rg 0.2000; square 0.1633; equal-volume sphere
        // R = 0.2481, Rg = 0.1922; equal-area circle Rg = 0.1596. 4096 particles at dx = 1/40.
        assert!((rg_cube(0.4) - 0.2).abs() < 1e-15);
        assert!((rg_square(0.4) - 0.1633).abs() < 5e-5);
        let r3 = equivalent_radius_3d(4096, 1.0 / 40.0);
        assert!((r3 - 0.2481).abs() < 5e-5 && (rg_sphere(r3) - 0.1922).abs() < 5e-5);
        let r2 = equivalent_radius_2d(256, 1.0 / 40.0); // 16 x 16 square of side 0.4
        assert!((rg_disc(r2) - 0.1596).abs() < 5e-5);
        // N dx^d = pi R^2 and 4/3 pi R^3
        let pi = std::f64::consts::PI;
        assert!((pi * r2 * r2 - 0.16).abs() < 1e-14);
        assert!((4.0 / 3.0 * pi * r3.powi(3) - 0.064).abs() < 1e-14);
    }

    #[test]
    fn anisotropy() {
        for (a, b) in [(1.0, 1.0), (0.3, 0.2), (1.0, 0.0), (0.05, 0.07)] {
            let form = 2.0 * (a * a + b * b) / ((a + b) * (a + b)) - 1.0;
            assert!((shape_anisotropy_2d(a, b) - form).abs() < 1e-14);
        }
        assert_eq!(shape_anisotropy_2d(0.2, 0.2), 0.0);
        assert_eq!(shape_anisotropy_2d(1.0, 0.0), 1.0);
        // an ellipse with semi-axes 2:1 has RMS extents 2:1 -> kappa^2 = 1/9
        let el = lattice(2, 1.0, 1.0 / 300.0, |p| {
            (p[0] / 0.8).powi(2) + (p[1] / 0.4).powi(2) < 1.0
        });
        let g = gyration(&el[0], &el[1], None, None).unwrap();
        let v = g.legacy_vector();
        assert!((shape_anisotropy_2d(v[0], v[1]) - 1.0 / 9.0).abs() < 1e-3);
    }

    #[test]
    fn errors() {
        assert!(gyration(&[], &[], None, None).is_err());
        assert!(gyration(&[1.0], &[1.0, 2.0], None, None).is_err());
        assert!(gyration(&[1.0], &[1.0], None, Some(&[0.0])).is_err());
    }
}
