//! Geometric regions (LAMMPS `region`): point-membership tests in box units.

use glam::DVec3;
use std::sync::Arc;

/// A region of space.
pub trait Region: Send + Sync + std::fmt::Debug {
    /// Whether `x` is inside (before `side out` is applied).
    fn contains_raw(&self, x: DVec3) -> bool;
}

/// A region shape with its `side`.
#[derive(Clone, Debug)]
pub struct Shape {
    /// The geometry.
    pub kind: ShapeKind,
    /// `side out` flips membership.
    pub outside: bool,
}

/// Region geometries.
#[derive(Clone, Debug)]
pub enum ShapeKind {
    /// `block xlo xhi ylo yhi zlo zhi` (infinite bounds allowed).
    Block {
        /// Lower corner.
        lo: DVec3,
        /// Upper corner.
        hi: DVec3,
    },
    /// `sphere x y z r`.
    Sphere {
        /// Centre.
        c: DVec3,
        /// Radius.
        r: f64,
    },
    /// `cylinder dim c1 c2 r lo hi`: axis along `axis` (0, 1, 2).
    Cylinder {
        /// Axis index.
        axis: usize,
        /// The two coordinates of the axis in the other dimensions (in x,y,z order).
        c1: f64,
        /// Second coordinate.
        c2: f64,
        /// Radius.
        r: f64,
        /// Extent along the axis.
        lo: f64,
        /// Extent along the axis.
        hi: f64,
    },
    /// `intersect N ids...`.
    Intersect(Vec<Arc<Shape>>),
    /// `union N ids...`.
    Union(Vec<Arc<Shape>>),
}

impl Shape {
    /// Membership, with `side` applied.
    pub fn contains(&self, x: DVec3) -> bool {
        self.contains_raw(x) != self.outside
    }
}

impl Region for Shape {
    fn contains_raw(&self, x: DVec3) -> bool {
        // LAMMPS counts points on the surface as inside.
        match &self.kind {
            ShapeKind::Block { lo, hi } => (0..3).all(|a| x[a] >= lo[a] && x[a] <= hi[a]),
            ShapeKind::Sphere { c, r } => (x - *c).length_squared() <= r * r,
            ShapeKind::Cylinder {
                axis,
                c1,
                c2,
                r,
                lo,
                hi,
            } => {
                let (a, b) = match axis {
                    0 => (x.y, x.z),
                    1 => (x.x, x.z),
                    _ => (x.x, x.y),
                };
                let along = x[*axis];
                let d2 = (a - c1) * (a - c1) + (b - c2) * (b - c2);
                d2 <= r * r && along >= *lo && along <= *hi
            }
            ShapeKind::Intersect(v) => v.iter().all(|s| s.contains(x)),
            ShapeKind::Union(v) => v.iter().any(|s| s.contains(x)),
        }
    }
}
