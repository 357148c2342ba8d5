//! Cell-linked lists over owned and ghost particles, and full (gather) neighbour lists.
//!
//! The list holds, for every owned particle, every other particle (owned or ghost) closer than
//! `cutoff + skin` at build time. Passes test `r < h` themselves, so a list is valid until some
//! particle has moved more than `skin/2` (then two particles may have closed the gap).

use crate::domain::Domain;
use crate::particles::Particles;
use glam::DVec3;
use rayon::prelude::*;

mod fill;

use fill::{count_run_dispatch, fill_run_dispatch, Run, FILL_LANES};

/// A uniform grid of cells of edge ≥ the list range, with particles counting-sorted by cell.
#[derive(Clone, Debug, Default)]
pub struct CellGrid {
    origin: DVec3,
    inv_size: DVec3,
    dims: [usize; 3],
    /// `start[c]..start[c+1]` indexes `items` for cell `c`.
    start: Vec<u32>,
    items: Vec<u32>,
    /// Scratch of the binning, kept for the next one: each point's cell, each cell's next slot.
    cells: Vec<u32>,
    fill: Vec<u32>,
}

impl CellGrid {
    /// Bins every particle (owned and ghost) of `p` into cells of edge ≥ `range`, covering the
    /// box grown by `range` on each side.
    pub fn build(domain: &Domain, p: &Particles, range: f64) -> Self {
        Self::of_points(domain, &p.x, range)
    }

    /// Bins the points `x` (any set, e.g. one type's particles with their periodic images)
    /// into cells of edge ≥ `range`, covering the box grown by `range` on each side and every
    /// point.
    pub fn of_points(domain: &Domain, x: &[DVec3], range: f64) -> Self {
        let mut grid = Self::default();
        grid.rebin(domain, x, range);
        grid
    }

    /// [`CellGrid::of_points`] into this grid, reusing its arrays.
    pub fn rebin(&mut self, domain: &Domain, x: &[DVec3], range: f64) {
        let mut lo = domain.lo;
        let mut hi = domain.hi;
        for a in 0..3 {
            if a >= domain.dim {
                lo[a] = 0.0;
                hi[a] = 0.0;
                continue;
            }
            lo[a] -= range;
            hi[a] += range;
        }
        // also cover particles that drifted outside (between rebuilds, or on non-periodic
        // axes); min and max are exact, so the blocks' order does not change the bounds
        let dim = domain.dim;
        let (plo, phi) = x
            .par_chunks(4096)
            .map(|c| {
                let (mut lo, mut hi) = (DVec3::INFINITY, DVec3::NEG_INFINITY);
                for &x in c {
                    lo = lo.min(x);
                    hi = hi.max(x);
                }
                (lo, hi)
            })
            .reduce(
                || (DVec3::INFINITY, DVec3::NEG_INFINITY),
                |a, b| (a.0.min(b.0), a.1.max(b.1)),
            );
        for a in 0..dim {
            lo[a] = lo[a].min(plo[a]);
            hi[a] = hi[a].max(phi[a]);
        }
        // Cells of edge ≥ range, but never many more cells than particles: a tiny range in a
        // large box (or a sparse set-up) must not allocate a huge grid.
        let max_cells = (8 * x.len()).max(64) as f64;
        let mut edge = range.max(f64::MIN_POSITIVE);
        let ext: Vec<f64> = (0..dim).map(|a| (hi[a] - lo[a]).max(edge)).collect();
        let count = |e: f64| {
            ext.iter()
                .map(|x| (x / e).floor().max(1.0))
                .product::<f64>()
        };
        while count(edge) > max_cells {
            edge *= 1.5;
        }
        let mut dims = [1usize; 3];
        let mut inv = DVec3::ZERO;
        for a in 0..dim {
            let n = ((ext[a] / edge).floor() as usize).max(1);
            dims[a] = n;
            inv[a] = n as f64 / ext[a];
        }
        let ncell = dims[0] * dims[1] * dims[2];
        self.origin = lo;
        self.inv_size = inv;
        self.dims = dims;
        // each point's cell in parallel; the counting sort after it is serial (a histogram
        // and a scatter, a few instructions per point) and keeps each cell's points in index
        // order
        let mut cells = std::mem::take(&mut self.cells);
        cells.clear();
        let me = &*self;
        cells.par_extend(x.par_iter().map(|&x| me.cell_of(x) as u32));
        self.start.clear();
        self.start.resize(ncell + 1, 0);
        for &c in &cells {
            self.start[c as usize + 1] += 1;
        }
        for c in 0..ncell {
            self.start[c + 1] += self.start[c];
        }
        self.fill.clear();
        self.fill.extend_from_slice(&self.start[..ncell]);
        // every slot is written below, so the old contents need no zeroing
        self.items.resize(x.len(), 0);
        for (i, &c) in cells.iter().enumerate() {
            let slot = &mut self.fill[c as usize];
            self.items[*slot as usize] = i as u32;
            *slot += 1;
        }
        self.cells = cells;
    }

    /// Integer cell coordinates of a position (clamped to the grid).
    #[inline]
    pub fn coords(&self, x: DVec3) -> [usize; 3] {
        let mut c = [0usize; 3];
        for a in 0..3 {
            let k = ((x[a] - self.origin[a]) * self.inv_size[a]).floor();
            c[a] = (k.max(0.0) as usize).min(self.dims[a] - 1);
        }
        c
    }

    /// Linear cell index of a position.
    #[inline]
    pub fn cell_of(&self, x: DVec3) -> usize {
        let c = self.coords(x);
        c[0] + self.dims[0] * (c[1] + self.dims[1] * c[2])
    }

    /// Particles of cell `(cx, cy, cz)`.
    #[inline]
    pub fn cell(&self, c: [usize; 3]) -> &[u32] {
        let k = c[0] + self.dims[0] * (c[1] + self.dims[1] * c[2]);
        &self.items[self.start[k] as usize..self.start[k + 1] as usize]
    }

    /// Number of cells along each axis.
    pub fn dims(&self) -> [usize; 3] {
        self.dims
    }

    /// The cells around `x` (as [`CellGrid::visit`] visits them) that may hold points closer
    /// than `range`, as runs of indices into [`CellGrid::items`]: the cells cx−1..=cx+1 of
    /// one row are consecutive in the linear index, so each row of the stencil is one run (at
    /// most 3 runs in 2-D, 9 in 3-D). A row, or the end cell of a row, whose nearest point
    /// lies `range` or farther from `x` is left out: every point in it would fail the test
    /// r² < range² (a cell of edge ≥ range reaches a corner of the stencil only from the
    /// corner of its own cell, so about a quarter of the 3-D stencil's cells go). The
    /// distances to the cell faces are shrunk by 1e-9 range, so that rounding never leaves
    /// out a cell with a point within range. Returns the runs and their number.
    #[inline]
    pub fn runs(&self, x: DVec3, dim: usize, range: f64) -> ([(usize, usize); 9], usize) {
        let c = self.coords(x);
        let d = self.dims;
        let r2 = range * range;
        let eps = 1e-9 * range;
        // squared distance from x to the slab of cells k = c − 1, c, c + 1 along axis a
        let gap2 = |a: usize, k: usize| -> f64 {
            if k == c[a] {
                return 0.0;
            }
            let size = 1.0 / self.inv_size[a];
            let g = if k < c[a] {
                x[a] - (self.origin[a] + c[a] as f64 * size)
            } else {
                self.origin[a] + (c[a] + 1) as f64 * size - x[a]
            };
            let g = (g - eps).max(0.0);
            g * g
        };
        let zr = if dim == 3 {
            c[2].saturating_sub(1)..=(c[2] + 1).min(d[2] - 1)
        } else {
            0..=0
        };
        let (x0, x1) = (c[0].saturating_sub(1), (c[0] + 1).min(d[0] - 1));
        let (gl, gr) = (gap2(0, x0), gap2(0, x1));
        let mut out = [(0, 0); 9];
        let mut m = 0;
        for cz in zr {
            let gz = gap2(2, cz);
            for cy in c[1].saturating_sub(1)..=(c[1] + 1).min(d[1] - 1) {
                let gyz = gap2(1, cy) + gz;
                if gyz >= r2 {
                    continue;
                }
                let a = if gl + gyz >= r2 { c[0] } else { x0 };
                let b = if gr + gyz >= r2 { c[0] } else { x1 };
                let row = d[0] * (cy + d[1] * cz);
                out[m] = (
                    self.start[row + a] as usize,
                    self.start[row + b + 1] as usize,
                );
                m += 1;
            }
        }
        (out, m)
    }

    /// The binned particles, cell after cell (indices into the points given to the build).
    pub fn items(&self) -> &[u32] {
        &self.items
    }

    /// Calls `f` with every item of the cells around `x` (its own and the adjacent ones, in
    /// cell order): every item closer than the cell edge, and some farther ones.
    pub fn visit(&self, x: DVec3, dim: usize, mut f: impl FnMut(u32)) {
        let c = self.coords(x);
        let d = self.dims;
        let zr = if dim == 3 {
            c[2].saturating_sub(1)..=(c[2] + 1).min(d[2] - 1)
        } else {
            0..=0
        };
        for cz in zr {
            for cy in c[1].saturating_sub(1)..=(c[1] + 1).min(d[1] - 1) {
                for cx in c[0].saturating_sub(1)..=(c[0] + 1).min(d[0] - 1) {
                    for &j in self.cell([cx, cy, cz]) {
                        f(j);
                    }
                }
            }
        }
    }
}

/// Splits `data`, laid out in rows by `offsets` (row `i` is `offsets[i]..offsets[i+1]`),
/// into one slice per block of `chunk` consecutive rows, with the block's first row index,
/// so that blocks can be filled in parallel.
pub fn row_blocks<'a, T>(
    offsets: &[u32],
    chunk: usize,
    data: &'a mut [T],
) -> Vec<(usize, &'a mut [T])> {
    let n = offsets.len().saturating_sub(1);
    let mut out = Vec::with_capacity(n.div_ceil(chunk.max(1)));
    let mut rest = data;
    let mut s = 0;
    while s < n {
        let e = (s + chunk).min(n);
        let (a, b) = std::mem::take(&mut rest).split_at_mut((offsets[e] - offsets[s]) as usize);
        out.push((s, a));
        rest = b;
        s = e;
    }
    out
}

/// Full neighbour lists of the owned particles in compressed rows.
#[derive(Clone, Debug, Default)]
pub struct NeighborList {
    /// `offsets[i]..offsets[i+1]` indexes `neighbors` for owned particle `i`.
    pub offsets: Vec<u32>,
    /// Neighbour indices (owned or ghost).
    pub neighbors: Vec<u32>,
    /// Owned positions when the list was built.
    x_built: Vec<DVec3>,
    /// The `cutoff + skin` used.
    pub range: f64,
    /// The skin used.
    pub skin: f64,
    /// Counts the rebuilds, so that a pass keeping a layout derived from the rows (the fused
    /// half rows) knows when to derive it again.
    pub generation: u64,
}

/// Particles per parallel work item when building lists.
const CHUNK: usize = 512;

impl NeighborList {
    /// Builds the lists with range `cutoff + skin`; neighbours appear in cell order, which is
    /// deterministic and independent of the thread count.
    pub fn build(domain: &Domain, p: &Particles, cutoff: f64, skin: f64) -> Self {
        let mut nl = Self::default();
        nl.rebuild(domain, p, cutoff, skin);
        nl
    }

    /// Rebuilds the lists in place, reusing their storage: one pass counts each particle's
    /// neighbours, a prefix sum gives the rows, a second pass fills them (so no second copy
    /// of the list is ever held).
    pub fn rebuild(&mut self, domain: &Domain, p: &Particles, cutoff: f64, skin: f64) {
        let range = cutoff + skin;
        let n = p.n_local();
        self.generation += 1;
        self.range = range;
        self.skin = skin;
        self.x_built.resize(n, DVec3::ZERO);
        self.x_built
            .par_iter_mut()
            .zip(&p.x[..n])
            .for_each(|(b, &x)| *b = x);
        self.offsets.clear();
        self.offsets.resize(n + 1, 0);
        if range <= 0.0 {
            // no interactions: every row is empty
            self.neighbors.clear();
            return;
        }
        // the grid and the sorted positions are built anew each time (kept between the
        // builds they would add some 0.7 MB to the peak memory at nx = 121, for a gain too
        // small to measure)
        let grid = CellGrid::build(domain, p, range);
        let r2 = range * range;
        let dim = domain.dim;
        let x = &p.x;
        let items = grid.items();
        // The positions in the grid's order, one array per axis: the distance tests of a run
        // of cells then read consecutive memory, without an index per candidate, and the
        // count vectorises. r² = dx² + dy² + dz² in this order, as `length_squared`.
        let (mut ox, mut oy, mut oz) = (
            vec![0.0; items.len()],
            vec![0.0; items.len()],
            vec![0.0; items.len()],
        );
        ox.par_iter_mut()
            .zip(oy.par_iter_mut())
            .zip(oz.par_iter_mut())
            .zip(items.par_iter())
            .for_each(|(((a, b), c), &j)| {
                let q = x[j as usize];
                (*a, *b, *c) = (q.x, q.y, q.z);
            });
        let (sx, sy, sz) = (&ox[..], &oy[..ox.len()], &oz[..ox.len()]);
        let count = count_run_dispatch();
        self.offsets[1..]
            .par_iter_mut()
            .enumerate()
            .for_each(|(i, o)| {
                let xi = x[i];
                let (runs, m) = grid.runs(xi, dim, range);
                let mut k = 0u32;
                for &(a, b) in &runs[..m] {
                    k += count(&sx[a..b], &sy[a..b], &sz[a..b], xi, r2);
                }
                // i itself, at distance 0 in its own cell, is no neighbour
                *o = k.saturating_sub(1);
            });
        for i in 0..n {
            self.offsets[i + 1] += self.offsets[i];
        }
        let total = self.offsets[n] as usize;
        // the fill writes every slot: only a list longer than the last one needs new
        // (zeroed) storage, and a serial memset of the whole list is saved
        self.neighbors.resize(total, 0);
        // fill: split the list into the rows of CHUNK particles and fill them in parallel;
        // the candidates within range go to a buffer without a branch (the index advances by
        // the test's bit), in cell order, which is deterministic whatever the thread count
        let rows = row_blocks(&self.offsets, CHUNK, &mut self.neighbors);
        let fill = fill_run_dispatch();
        rows.into_par_iter().for_each(|(s, out)| {
            let mut buf: Vec<u32> = Vec::new();
            let mut k = 0;
            for (i, &xi) in x.iter().enumerate().take((s + CHUNK).min(n)).skip(s) {
                let (runs, m) = grid.runs(xi, dim, range);
                let len: usize = runs[..m].iter().map(|&(a, b)| b - a).sum();
                // the vector fill stores whole groups of FILL_LANES past the last kept one
                buf.resize((len + FILL_LANES).max(buf.len()), 0);
                let mut w = 0;
                for &(a, b) in &runs[..m] {
                    let run = Run {
                        items: &items[a..b],
                        x: &sx[a..b],
                        y: &sy[a..b],
                        z: &sz[a..b],
                    };
                    w = fill(&run, xi, r2, i as u32, &mut buf[..], w);
                }
                out[k..k + w].copy_from_slice(&buf[..w]);
                k += w;
            }
        });
    }

    /// Neighbours of owned particle `i`.
    #[inline(always)]
    pub fn of(&self, i: usize) -> &[u32] {
        &self.neighbors[self.offsets[i] as usize..self.offsets[i + 1] as usize]
    }

    /// The owned positions at the build and the squared displacement beyond which the list
    /// is stale: a particle at `x` with `(x - built[i]).length_squared() > lim` makes
    /// [`NeighborList::stale`] true (for a loop that tests this on the way).
    pub fn built(&self) -> (&[DVec3], f64) {
        (&self.x_built, 0.25 * self.skin * self.skin)
    }

    /// Whether some owned particle moved more than half the skin since the build (or the
    /// particle count changed), so that the list may miss a pair.
    pub fn stale(&self, p: &Particles) -> bool {
        if self.x_built.len() != p.n_local() {
            return true;
        }
        let lim = self.built().1;
        p.x[..p.n_local()]
            .par_iter()
            .zip(self.x_built.par_iter())
            .any(|(a, b)| (*a - *b).length_squared() > lim)
    }

    /// Mean number of neighbours per owned particle within the list range.
    pub fn mean_neighbors(&self) -> f64 {
        let n = self.offsets.len().saturating_sub(1);
        if n == 0 {
            0.0
        } else {
            self.neighbors.len() as f64 / n as f64
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::Boundary;
    use crate::halo::{Halo, PeriodicHalo};
    use crate::particles::ParticleInit;

    /// The cell list finds exactly the pairs that brute force over all periodic images finds.
    #[test]
    fn matches_brute_force_with_periodic_images() {
        for dim in [2usize, 3] {
            let domain = Domain::new(
                dim,
                DVec3::ZERO,
                DVec3::new(1.0, 0.7, if dim == 3 { 0.9 } else { 0.01 }),
                [Boundary::Periodic, Boundary::Fixed, Boundary::Periodic],
            );
            let mut p = Particles::new();
            let mut s: u64 = 12345;
            let mut rnd = || {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (s >> 11) as f64 / (1u64 << 53) as f64
            };
            for id in 1..=300u64 {
                let x = DVec3::new(rnd(), rnd() * 0.7, if dim == 3 { rnd() * 0.9 } else { 0.0 });
                p.push(ParticleInit::new(x, 1, id));
            }
            let rc = 0.16;
            let mut halo = PeriodicHalo::new();
            halo.rebuild(&domain, &mut p, rc).unwrap();
            let nl = NeighborList::build(&domain, &p, rc, 0.0);
            for i in 0..p.n_local() {
                let mut got: Vec<(u64, i64)> = nl
                    .of(i)
                    .iter()
                    .map(|&j| (p.id[j as usize], (p.x[j as usize].x * 1e9) as i64))
                    .collect();
                got.sort();
                let mut want = Vec::new();
                for j in 0..p.n_local() {
                    for sx in -1..=1 {
                        for sz in -1..=1 {
                            if dim == 2 && sz != 0 {
                                continue;
                            }
                            let sh = DVec3::new(sx as f64, 0.0, sz as f64 * 0.9);
                            let xj = p.x[j] + sh;
                            if (i != j || sx != 0 || sz != 0) && (xj - p.x[i]).length() < rc {
                                want.push((p.id[j], (xj.x * 1e9) as i64));
                            }
                        }
                    }
                }
                want.sort();
                assert_eq!(got, want, "dim {dim}, particle {i}");
            }
        }
    }
}
