//! The brick grid of processes: how many along each axis, and which part of the box each
//! one owns.

use glam::DVec3;
use sph::Domain;

/// Processes along x, y, z. The rank of the brick at `(i, j, k)` is `i + nx (j + ny k)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// Bricks along each axis (1 along z in 2-D).
    pub n: [usize; 3],
    /// Per axis, the inner cuts as fractions of the box length (`n - 1` increasing values),
    /// or empty for equal slices ([`Grid::balance`]).
    pub cuts: [Vec<f64>; 3],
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
            Some((_, n)) => Ok(Grid {
                n,
                cuts: Default::default(),
            }),
            None => Err(format!(
                "processors {} {} {}: no grid of {np} processes has these counts",
                show(fixed[0]),
                show(fixed[1]),
                show(fixed[2])
            )),
        }
    }

    /// Moves the cuts along the axes `axes` so that each slice holds the same number of
    /// the points `x` (LAMMPS's `balance shift`, static): the cut between slices k − 1 and k
    /// sits between the points of rank ⌊kN/n⌋ − 1 and ⌊kN/n⌋ in that axis's order.
    pub fn balance(&mut self, domain: &Domain, x: &[DVec3], axes: [bool; 3]) {
        for a in 0..3 {
            let n = self.n[a];
            if !axes[a] || n < 2 || x.is_empty() {
                continue;
            }
            let (lo, l) = (domain.lo[a], domain.hi[a] - domain.lo[a]);
            let mut c: Vec<f64> = x.iter().map(|p| (p[a] - lo) / l).collect();
            c.sort_by(f64::total_cmp);
            self.cuts[a] = (1..n)
                .map(|k| {
                    let m = (k * c.len() / n).clamp(1, c.len() - 1);
                    0.5 * (c[m - 1] + c[m])
                })
                .collect();
        }
    }

    /// Fraction of the box length below cut `k` (1..n) along `a`.
    fn cut(&self, a: usize, k: usize) -> f64 {
        match self.cuts[a].get(k - 1) {
            Some(&f) => f,
            None => k as f64 / self.n[a] as f64,
        }
    }

    /// The width of the thinnest brick along `a`.
    pub fn thinnest(&self, domain: &Domain, a: usize) -> f64 {
        (0..self.n[a])
            .map(|c| {
                let (lo, hi) = self.faces(domain, a, c);
                hi - lo
            })
            .fold(f64::INFINITY, f64::min)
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
        let f = (x - domain.lo[a]) / (domain.hi[a] - domain.lo[a]);
        if !self.cuts[a].is_empty() {
            return self.cuts[a].partition_point(|&c| c <= f);
        }
        let f = f * n as f64;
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
        let (lo, l) = (domain.lo[a], domain.hi[a] - domain.lo[a]);
        let lo_c = if c == 0 { lo } else { lo + l * self.cut(a, c) };
        let hi_c = if c + 1 == self.n[a] {
            domain.hi[a]
        } else {
            lo + l * self.cut(a, c + 1)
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
        let g = Grid {
            n: [2, 3, 1],
            cuts: Default::default(),
        };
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

    #[test]
    fn balanced_cuts_hold_equal_counts() {
        let d = Domain::new(
            2,
            DVec3::ZERO,
            DVec3::new(1.0, 1.0, 1.0),
            [sph::Boundary::Periodic; 3],
        );
        // 90 points in the left tenth, 10 spread over the rest
        let mut x: Vec<DVec3> = (0..90)
            .map(|i| DVec3::new(0.001 * i as f64, 0.5, 0.0))
            .collect();
        x.extend((0..10).map(|i| DVec3::new(0.15 + 0.08 * i as f64, 0.5, 0.0)));
        let mut g = Grid::choose(2, 2, DVec3::new(1.0, 0.1, 1.0), [2, 1, 1]).unwrap();
        g.balance(&d, &x, [true, false, false]);
        let left = x.iter().filter(|p| g.owner(&d, **p) == 0).count();
        assert_eq!(left, 50);
        let (lo, hi) = g.faces(&d, 0, 1);
        assert!(lo > 0.04 && lo < 0.05 && hi == 1.0, "{lo} {hi}");
    }
}
