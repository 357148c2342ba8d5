//! `lattice custom`: a unit cell of edge vectors a1, a2, a3 (in units of the scale) with basis
//! atoms at fractions of it, as LAMMPS defines it, and [`AnyLattice`], the lattice a session
//! holds (one of the engine's styles or a custom one).

use sph::lattice::{in_bounds, Lattice};
use sph::DVec3;

/// A `lattice custom` cell.
#[derive(Clone, Debug, PartialEq)]
pub struct CustomLattice {
    /// The lattice constant (distance units): the scale, or in lj units
    /// (n_basis / (ρ* V_cell))^(1/d).
    pub a: f64,
    /// Edge vectors a1, a2, a3 in units of `a`.
    pub edges: [DVec3; 3],
    /// Basis atoms as fractions of the edges, each in [0, 1).
    pub basis: Vec<DVec3>,
    /// Origin shift as fractions of the lattice spacings.
    pub origin: [f64; 3],
}

impl CustomLattice {
    /// The cell from the command's values.
    pub fn new(scale: f64, lj: bool, dim: usize, edges: [DVec3; 3], basis: Vec<DVec3>) -> Self {
        let a = if lj {
            let vol = if dim == 2 {
                edges[0].cross(edges[1]).z.abs()
            } else {
                edges[0].dot(edges[1].cross(edges[2])).abs()
            };
            (basis.len() as f64 / (scale * vol)).powf(1.0 / dim as f64)
        } else {
            scale
        };
        CustomLattice {
            a,
            edges,
            basis,
            origin: [0.0; 3],
        }
    }

    /// The point of fractional cell coordinates `u` (box units, before the origin shift).
    fn to_box(&self, u: DVec3) -> DVec3 {
        (self.edges[0] * u.x + self.edges[1] * u.y + self.edges[2] * u.z) * self.a
    }

    /// The spacings: the extent of the unit cell's bounding box along x, y, z (LAMMPS's
    /// xlattice, ylattice, zlattice).
    pub fn spacing(&self) -> DVec3 {
        let (mut lo, mut hi) = (DVec3::splat(f64::MAX), DVec3::splat(f64::MIN));
        for c in 0..8 {
            let u = DVec3::new((c & 1) as f64, ((c >> 1) & 1) as f64, ((c >> 2) & 1) as f64);
            let p = self.to_box(u);
            lo = lo.min(p);
            hi = hi.max(p);
        }
        hi - lo
    }

    /// Every point with `lo ≤ p < hi` per axis (`≤ hi` where `closed_hi`), as
    /// [`Lattice::points`] does for the engine's styles; in 2-D the plane k = 0.
    pub fn points(&self, lo: DVec3, hi: DVec3, dim: usize, closed_hi: [bool; 3]) -> Vec<DVec3> {
        let sp = self.spacing();
        let shift = DVec3::new(self.origin[0], self.origin[1], self.origin[2]) * sp;
        let eps = 1e-10 * sp.max_element();
        // the box's corners in cell coordinates bound the cells to visit
        let [e0, e1, e2] = self.edges.map(|e| e * self.a);
        let det = e0.dot(e1.cross(e2));
        let rows = [e1.cross(e2) / det, e2.cross(e0) / det, e0.cross(e1) / det];
        let (mut ulo, mut uhi) = (DVec3::splat(f64::MAX), DVec3::splat(f64::MIN));
        for c in 0..8 {
            let corner = DVec3::new(
                if c & 1 == 0 { lo.x } else { hi.x },
                if c & 2 == 0 { lo.y } else { hi.y },
                if c & 4 == 0 { lo.z } else { hi.z },
            );
            let v = corner - shift;
            let u = DVec3::new(rows[0].dot(v), rows[1].dot(v), rows[2].dot(v));
            ulo = ulo.min(u);
            uhi = uhi.max(u);
        }
        let range = |a: usize| -> (i64, i64) {
            if dim == 2 && a == 2 {
                return (0, 0);
            }
            (ulo[a].floor() as i64 - 1, uhi[a].ceil() as i64 + 1)
        };
        let ((i0, i1), (j0, j1), (k0, k1)) = (range(0), range(1), range(2));
        let mut out = Vec::new();
        for k in k0..=k1 {
            for j in j0..=j1 {
                for i in i0..=i1 {
                    for b in &self.basis {
                        let cell = DVec3::new(i as f64, j as f64, k as f64);
                        let p = self.to_box(cell + *b) + shift;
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

/// The lattice of a session.
#[derive(Clone, Debug, PartialEq)]
pub enum AnyLattice {
    /// sq, sq2, hex, sc, bcc, fcc.
    Style(Lattice),
    /// `lattice custom`.
    Custom(CustomLattice),
}

impl AnyLattice {
    /// Lattice spacings along x, y, z.
    pub fn spacing(&self) -> DVec3 {
        match self {
            AnyLattice::Style(l) => l.spacing(),
            AnyLattice::Custom(c) => c.spacing(),
        }
    }

    /// Basis points per unit cell that a `dim`-dimensional box holds (for the resource
    /// guard's estimate of a request; 2-D keeps the basis points of the plane z = 0).
    pub fn points_per_cell(&self, dim: usize) -> usize {
        let keep = |b: &DVec3| dim == 3 || b.z == 0.0;
        match self {
            AnyLattice::Style(l) => l
                .style
                .basis()
                .iter()
                .filter(|b| keep(&DVec3::from_array(**b)))
                .count(),
            AnyLattice::Custom(c) => c.basis.iter().filter(|b| keep(b)).count(),
        }
    }

    /// The lattice points in a box.
    pub fn points(&self, lo: DVec3, hi: DVec3, dim: usize, closed_hi: [bool; 3]) -> Vec<DVec3> {
        match self {
            AnyLattice::Style(l) => l.points(lo, hi, dim, closed_hi),
            AnyLattice::Custom(c) => c.points(lo, hi, dim, closed_hi),
        }
    }
}
