//! The simulation box and its boundaries.

use crate::particles::Particles;
use glam::DVec3;

/// Boundary kind of one axis, as in the LAMMPS `boundary` command.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Boundary {
    /// `p`: periodic.
    Periodic,
    /// `f`: fixed faces; a particle outside is lost (an error here).
    Fixed,
    /// `s`: shrink-wrapped: the faces follow the extent of the particles.
    Shrink,
}

impl Boundary {
    /// The LAMMPS letter.
    pub fn letter(self) -> char {
        match self {
            Boundary::Periodic => 'p',
            Boundary::Fixed => 'f',
            Boundary::Shrink => 's',
        }
    }
}

/// An axis-aligned box with per-axis boundaries.
#[derive(Clone, Debug, PartialEq)]
pub struct Domain {
    /// 2 or 3. In 2-D the z axis is ignored by neighbour search and halos.
    pub dim: usize,
    /// Lower corner.
    pub lo: DVec3,
    /// Upper corner.
    pub hi: DVec3,
    /// Boundary of x, y, z.
    pub boundary: [Boundary; 3],
    /// LAMMPS's margin of the shrink-wrapped faces: 10⁻⁴ of the box length at creation, per
    /// axis (the faces sit that far beyond the outermost particles).
    pub shrink_margin: DVec3,
}

impl Domain {
    /// A box from `lo` to `hi`.
    pub fn new(dim: usize, lo: DVec3, hi: DVec3, boundary: [Boundary; 3]) -> Self {
        Self {
            dim,
            lo,
            hi,
            boundary,
            shrink_margin: 1e-4 * (hi - lo),
        }
    }

    /// Box lengths.
    pub fn length(&self) -> DVec3 {
        self.hi - self.lo
    }

    /// Whether axis `a` is periodic and active in this dimension.
    #[inline]
    pub fn periodic(&self, a: usize) -> bool {
        a < self.dim && self.boundary[a] == Boundary::Periodic
    }

    /// Box volume (area in 2-D).
    pub fn volume(&self) -> f64 {
        let l = self.length();
        if self.dim == 2 {
            l.x * l.y
        } else {
            l.x * l.y * l.z
        }
    }

    /// Wraps owned particles into the box along periodic axes, counting images.
    pub fn wrap(&self, p: &mut Particles) {
        let n = p.n_local();
        let len = self.length();
        for a in 0..self.dim {
            if self.boundary[a] != Boundary::Periodic {
                continue;
            }
            let (lo, hi, l) = (self.lo[a], self.hi[a], len[a]);
            for i in 0..n {
                let mut x = p.x[i][a];
                if x < lo || x >= hi {
                    let k = ((x - lo) / l).floor();
                    x -= k * l;
                    // guard the round-off case x == hi after the shift
                    if x >= hi {
                        x -= l;
                    }
                    if x < lo {
                        x = lo;
                    }
                    p.x[i][a] = x;
                    // saturating: a runaway particle must not overflow the counter (the
                    // blow-up check reports it before this matters)
                    p.image[i][a] = p.image[i][a]
                        .saturating_add(k.clamp(i32::MIN as f64, i32::MAX as f64) as i32);
                }
            }
        }
    }

    /// Moves shrink-wrapped faces to the extent of the owned particles, with LAMMPS's margin
    /// [`Domain::shrink_margin`] (so that no particle sits on a face, and the volume is
    /// LAMMPS's).
    pub fn shrink_wrap(&mut self, p: &Particles) {
        let n = p.n_local();
        if n == 0 {
            return;
        }
        for a in 0..self.dim {
            if self.boundary[a] != Boundary::Shrink {
                continue;
            }
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for x in &p.x[..n] {
                lo = lo.min(x[a]);
                hi = hi.max(x[a]);
            }
            self.lo[a] = lo - self.shrink_margin[a];
            self.hi[a] = hi + self.shrink_margin[a];
        }
    }

    /// The first owned particle outside a fixed face, if any.
    pub fn first_outside(&self, p: &Particles) -> Option<usize> {
        let n = p.n_local();
        (0..n).find(|&i| {
            (0..self.dim).any(|a| {
                self.boundary[a] == Boundary::Fixed
                    && (p.x[i][a] < self.lo[a] || p.x[i][a] > self.hi[a])
            })
        })
    }

    /// Minimum-image separation `a − b`.
    pub fn min_image(&self, mut d: DVec3) -> DVec3 {
        let len = self.length();
        for a in 0..self.dim {
            if self.boundary[a] == Boundary::Periodic {
                d[a] -= len[a] * (d[a] / len[a]).round();
            }
        }
        d
    }
}
