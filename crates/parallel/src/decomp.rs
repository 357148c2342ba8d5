//! The brick grid of processes: how many along each axis, and which part of the box each
//! one owns.

use glam::DVec3;
use sph::Domain;

/// Processes along x, y, z. The rank of the brick at `(i, j, k)` is `i + nx (j + ny k)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Grid {
    /// Bricks along each axis (1 along z in 2-D).
    pub n: [usize; 3],
}

impl Grid {
    /// The grid of `np` processes for a box of lengths `len` in `dim` dimensions. `fixed[a]`
    /// is the count asked for along axis `a` (`processors Px Py Pz`), 0 for `*`: the free
    /// axes are chosen to minimise the surface of a brick (the ghosts it needs), as LAMMPS
    /// does; the first such grid in the order of increasing Px, then Py, wins a tie.
    pub fn choose(np: usize, dim: usize, len: DVec3, fixed: [usize; 3]) -> Result<Grid, String> {
        if np == 0 {
            return Err("no processes".into());
        }
        if dim == 2 && fixed[2] > 1 {
            return Err(format!(
                "processors: {} processes along z in a 2-d box (it must be 1)",
                fixed[2]
            ));
        }
        let mut best: Option<(f64, [usize; 3])> = None;
        for px in 1..=np {
            if !np.is_multiple_of(px) || (fixed[0] > 0 && fixed[0] != px) {
                continue;
            }
            for py in 1..=np / px {
                let pz = np / px / py;
                if !(np / px).is_multiple_of(py)
                    || (fixed[1] > 0 && fixed[1] != py)
                    || (fixed[2] > 0 && fixed[2] != pz)
                    || (dim == 2 && pz != 1)
                {
                    continue;
                }
                let (bx, by, bz) = (len.x / px as f64, len.y / py as f64, len.z / pz as f64);
                let surface = if dim == 2 {
                    bx + by
                } else {
                    bx * by + bx * bz + by * bz
                };
                if best.is_none_or(|(s, _)| surface < s) {
                    best = Some((surface, [px, py, pz]));
                }
            }
        }
        match best {
            Some((_, n)) => Ok(Grid { n }),
            None => Err(format!(
                "processors {} {} {}: no grid of {np} processes has these counts",
                show(fixed[0]),
                show(fixed[1]),
                show(fixed[2])
            )),
        }
    }

    /// Number of bricks.
    pub fn len(&self) -> usize {
        self.n[0] * self.n[1] * self.n[2]
    }

    /// Whether the grid has no brick (never: a grid has at least one).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The rank of the brick at `c`.
    pub fn rank(&self, c: [usize; 3]) -> usize {
        c[0] + self.n[0] * (c[1] + self.n[1] * c[2])
    }

    /// The brick coordinates of `rank`.
    pub fn coords(&self, rank: usize) -> [usize; 3] {
        [
            rank % self.n[0],
            (rank / self.n[0]) % self.n[1],
            rank / (self.n[0] * self.n[1]),
        ]
    }

    /// The brick coordinate along `a` of position `x` (clamped to the grid: a particle on
    /// or just past a face belongs to the outermost brick).
    pub fn coord_of(&self, domain: &Domain, a: usize, x: f64) -> usize {
        let n = self.n[a];
        if n == 1 {
            return 0;
        }
        let f = (x - domain.lo[a]) / (domain.hi[a] - domain.lo[a]) * n as f64;
        if f.is_nan() || f < 0.0 {
            0
        } else {
            (f as usize).min(n - 1)
        }
    }

    /// The rank that owns a particle at `x`.
    pub fn owner(&self, domain: &Domain, x: DVec3) -> usize {
        self.rank([0, 1, 2].map(|a| self.coord_of(domain, a, x[a])))
    }

    /// Lower and upper faces along `a` of the bricks at coordinate `c`.
    pub fn faces(&self, domain: &Domain, a: usize, c: usize) -> (f64, f64) {
        let (lo, l, n) = (domain.lo[a], domain.hi[a] - domain.lo[a], self.n[a] as f64);
        let lo_c = if c == 0 { lo } else { lo + l * c as f64 / n };
        let hi_c = if c + 1 == self.n[a] {
            domain.hi[a]
        } else {
            lo + l * (c + 1) as f64 / n
        };
        (lo_c, hi_c)
    }
}

fn show(n: usize) -> String {
    if n == 0 {
        "*".into()
    } else {
        n.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn least_surface() {
        // a square 2-d box: 4 processes as 2×2 (perimeter 1) rather than 4×1 (1.25)
        let g = Grid::choose(4, 2, DVec3::new(1.0, 1.0, 0.002), [0; 3]).unwrap();
        assert_eq!(g.n, [2, 2, 1]);
        // a long box: along its length
        let g = Grid::choose(4, 2, DVec3::new(8.0, 1.0, 0.002), [0; 3]).unwrap();
        assert_eq!(g.n, [4, 1, 1]);
        let g = Grid::choose(8, 3, DVec3::ONE, [0; 3]).unwrap();
        assert_eq!(g.n, [2, 2, 2]);
        let g = Grid::choose(4, 3, DVec3::ONE, [1, 0, 0]).unwrap();
        assert_eq!(g.n, [1, 2, 2]);
        assert!(Grid::choose(4, 2, DVec3::ONE, [3, 0, 0]).is_err());
        assert!(Grid::choose(2, 2, DVec3::ONE, [0, 0, 2]).is_err());
    }

    #[test]
    fn ranks_and_owners() {
        let g = Grid { n: [2, 3, 1] };
        for r in 0..6 {
            assert_eq!(g.rank(g.coords(r)), r);
        }
        let d = Domain::new(
            2,
            DVec3::ZERO,
            DVec3::new(2.0, 3.0, 1.0),
            [sph::Boundary::Periodic; 3],
        );
        assert_eq!(g.owner(&d, DVec3::new(1.5, 2.5, 0.0)), g.rank([1, 2, 0]));
        assert_eq!(g.owner(&d, DVec3::new(2.0, 3.0, 0.0)), g.rank([1, 2, 0]));
        assert_eq!(g.faces(&d, 1, 1), (1.0, 2.0));
    }
}
