//! Lattices for `lattice` + `create_atoms` (LAMMPS conventions).

use glam::DVec3;

/// Lattice styles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LatticeStyle {
    /// 2-D square, 1 basis atom.
    Sq,
    /// 2-D square with a centred atom, 2 basis atoms.
    Sq2,
    /// 2-D hexagonal: a₂ = √3 a₁, 2 basis atoms.
    Hex,
    /// 3-D simple cubic.
    Sc,
    /// 3-D body-centred cubic.
    Bcc,
    /// 3-D face-centred cubic.
    Fcc,
}

impl LatticeStyle {
    /// From the LAMMPS name.
    pub fn from_name(s: &str) -> Option<Self> {
        Some(match s {
            "sq" => Self::Sq,
            "sq2" => Self::Sq2,
            "hex" => Self::Hex,
            "sc" => Self::Sc,
            "bcc" => Self::Bcc,
            "fcc" => Self::Fcc,
            _ => return None,
        })
    }

    /// Whether the style is two-dimensional.
    pub fn is_2d(self) -> bool {
        matches!(self, Self::Sq | Self::Sq2 | Self::Hex)
    }

    /// Basis positions in lattice units.
    pub fn basis(self) -> &'static [[f64; 3]] {
        match self {
            Self::Sq | Self::Sc => &[[0.0, 0.0, 0.0]],
            Self::Sq2 | Self::Hex => &[[0.0, 0.0, 0.0], [0.5, 0.5, 0.0]],
            Self::Bcc => &[[0.0, 0.0, 0.0], [0.5, 0.5, 0.5]],
            Self::Fcc => &[
                [0.0, 0.0, 0.0],
                [0.5, 0.5, 0.0],
                [0.5, 0.0, 0.5],
                [0.0, 0.5, 0.5],
            ],
        }
    }

    /// Cell edge ratios (a₁, a₂, a₃) in units of the lattice constant.
    pub fn cell(self) -> [f64; 3] {
        match self {
            Self::Hex => [1.0, 3f64.sqrt(), 1.0],
            _ => [1.0, 1.0, 1.0],
        }
    }
}

/// A lattice with its constant and origin.
#[derive(Clone, Debug, PartialEq)]
pub struct Lattice {
    /// Style.
    pub style: LatticeStyle,
    /// Lattice constant (distance units).
    pub a: f64,
    /// Origin shift in lattice units (each in [0, 1)).
    pub origin: [f64; 3],
}

impl Lattice {
    /// A lattice from the `lattice STYLE SCALE` arguments. In `lj` units the scale is a
    /// reduced density ρ* and the constant is `(n_basis/ρ*)^(1/d)`; otherwise it is the constant.
    pub fn new(style: LatticeStyle, scale: f64, lj_units: bool, dim: usize) -> Self {
        let a = if lj_units {
            let nb = style.basis().len() as f64;
            let vol_ratio: f64 = style.cell()[..dim].iter().product();
            (nb / (scale * vol_ratio)).powf(1.0 / dim as f64)
        } else {
            scale
        };
        Self {
            style,
            a,
            origin: [0.0; 3],
        }
    }

    /// Lattice spacings along x, y, z (for `units lattice`).
    pub fn spacing(&self) -> DVec3 {
        let c = self.style.cell();
        DVec3::new(c[0] * self.a, c[1] * self.a, c[2] * self.a)
    }

    /// Every lattice point `p` with `lo ≤ p < hi` on each axis (`p ≤ hi` on axes where
    /// `closed_hi` is set: LAMMPS keeps atoms on the upper face of a non-periodic box).
    /// In 2-D only the plane z = origin_z·a is filled.
    pub fn points(&self, lo: DVec3, hi: DVec3, dim: usize, closed_hi: [bool; 3]) -> Vec<DVec3> {
        let sp = self.spacing();
        let eps = 1e-10 * sp.max_element();
        let mut out = Vec::new();
        let range = |a: usize| -> (i64, i64) {
            if a >= dim {
                return (0, 0);
            }
            let l = ((lo[a] / sp[a]) - self.origin[a] - 1.0).floor() as i64;
            let h = ((hi[a] / sp[a]) - self.origin[a] + 1.0).ceil() as i64;
            (l, h)
        };
        let (i0, i1) = range(0);
        let (j0, j1) = range(1);
        let (k0, k1) = range(2);
        for k in k0..=k1 {
            for j in j0..=j1 {
                for i in i0..=i1 {
                    for b in self.style.basis() {
                        let z = if dim == 2 {
                            self.origin[2] * sp.z
                        } else {
                            (k as f64 + b[2] + self.origin[2]) * sp.z
                        };
                        if dim == 2 && b[2] != 0.0 {
                            continue;
                        }
                        let p = DVec3::new(
                            (i as f64 + b[0] + self.origin[0]) * sp.x,
                            (j as f64 + b[1] + self.origin[1]) * sp.y,
                            z,
                        );
                        if in_bounds(p, lo, hi, dim, closed_hi, eps) {
                            out.push(p);
                        }
                    }
                }
            }
        }
        out
    }
}

/// LAMMPS's rule for a lattice point `p` in the box `[lo, hi)` on each of the first `dim`
/// axes, `[lo, hi]` where `closed_hi` (a non-periodic upper face), within `eps`.
pub fn in_bounds(
    p: DVec3,
    lo: DVec3,
    hi: DVec3,
    dim: usize,
    closed_hi: [bool; 3],
    eps: f64,
) -> bool {
    (0..dim).all(|a| {
        if closed_hi[a] {
            p[a] >= lo[a] - eps && p[a] <= hi[a] + eps
        } else {
            p[a] >= lo[a] - eps && p[a] < hi[a] - eps
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The lecture's box: (1 + 6dx)² with `lattice sq dx origin 0.5 0.5` holds 127² points at nx = 121.
    #[test]
    fn contact_angle_box_count() {
        let dx = 1.0 / 121.0;
        let mut l = Lattice::new(LatticeStyle::Sq, dx, false, 2);
        l.origin = [0.5, 0.5, 0.0];
        let side = 1.0 + 6.0 * dx;
        let pts = l.points(DVec3::ZERO, DVec3::new(side, side, 0.0), 2, [false; 3]);
        assert_eq!(pts.len(), 127 * 127);
    }

    #[test]
    fn fcc_density_in_lj_units() {
        let l = Lattice::new(LatticeStyle::Fcc, 0.8, true, 3);
        let n = l
            .points(DVec3::ZERO, DVec3::splat(5.0 * l.a), 3, [false; 3])
            .len();
        assert_eq!(n, 4 * 125);
    }
}
