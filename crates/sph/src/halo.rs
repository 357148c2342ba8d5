//! Ghost particles: the seam between a sub-domain and its surroundings.
//!
//! A [`Halo`] creates ghost copies of the particles within the interaction range of the
//! sub-domain's faces and keeps them up to date. The passes never learn whether a neighbour
//! is local, a periodic image or a particle of another process. A halo that spans processes
//! also owns their [`Comm`] and moves particles between them ([`Halo::migrate`]).

use crate::comm::{Comm, Serial};
use crate::domain::Domain;
use crate::error::Result;
use crate::particles::{Field, Particles};
use glam::DVec3;
use rayon::prelude::*;

/// Creates and refreshes ghost particles.
pub trait Halo: Send + Sync {
    /// Drops the old ghosts and creates new ones covering `range` beyond every face.
    fn rebuild(&mut self, domain: &Domain, p: &mut Particles, range: f64) -> Result<()>;
    /// Copies `field` from owners to ghosts (positions are shifted).
    fn forward(&self, p: &mut Particles, field: Field);
    /// Copies `width` values per particle from owners to ghosts: `values` holds
    /// `width * n_total` numbers, particle after particle.
    fn forward_values(&self, n_local: usize, width: usize, values: &mut [f64]);
    /// The owned source of each ghost, where every ghost's owner is in this process (the
    /// passes that copy per-particle scratch to ghosts use it); `None` otherwise.
    fn local_sources(&self) -> Option<&[u32]>;
    /// Ghosts made by the last rebuild.
    fn n_ghosts(&self) -> usize;
    /// The processes the particles are spread over.
    fn comm(&self) -> &dyn Comm {
        &Serial
    }
    /// Hands the owned particles that left this process's part of `domain` to their new
    /// owners, and takes theirs (ghosts must have been dropped). Called at each rebuild,
    /// after wrapping and shrink-wrapping, before the sort by cell.
    fn migrate(&mut self, _domain: &Domain, _p: &mut Particles) -> Result<()> {
        Ok(())
    }
    /// Bytes and messages this process sent to others so far (0 in one process).
    fn traffic(&self) -> (u64, u64) {
        (0, 0)
    }
}

/// Periodic images in a single process.
#[derive(Clone, Debug, Default)]
pub struct PeriodicHalo {
    /// For ghost `k` (index `n_local + k`): its owned source particle.
    src: Vec<u32>,
    /// For ghost `k`: position of the ghost minus position of its source.
    shift: Vec<DVec3>,
}

impl PeriodicHalo {
    /// An empty halo.
    pub fn new() -> Self {
        Self::default()
    }

    /// Source particle of each ghost.
    pub fn sources(&self) -> &[u32] {
        &self.src
    }
}

impl Halo for PeriodicHalo {
    fn rebuild(&mut self, domain: &Domain, p: &mut Particles, range: f64) -> Result<()> {
        p.clear_ghosts();
        self.src.clear();
        self.shift.clear();
        let len = domain.length();
        // Axis by axis, images of owned particles and of the ghosts made for earlier axes,
        // so edges and corners are covered. Several shifts when the box is shorter than the range.
        for a in 0..domain.dim {
            if domain.boundary[a] != crate::domain::Boundary::Periodic {
                continue;
            }
            let (lo, hi, l) = (domain.lo[a], domain.hi[a], len[a]);
            let n_before = p.n_total();
            // Most particles are farther than the range from both faces and have no image:
            // they are left out in parallel (in index order, whatever the thread count), and
            // the serial loop below appends the images of the few others in the same order
            // as a loop over all of them would.
            let near: Vec<u32> = p.x[..n_before]
                .par_iter()
                .enumerate()
                .filter(|(_, x)| x[a] + l < hi + range || x[a] - l >= lo - range)
                .map(|(i, _)| i as u32)
                .collect();
            for i in near {
                let i = i as usize;
                let xi = p.x[i][a];
                let (root, base) = if i < p.n_local() {
                    (i as u32, DVec3::ZERO)
                } else {
                    let k = i - p.n_local();
                    (self.src[k], self.shift[k])
                };
                let mut k = 1.0;
                while xi + k * l < hi + range {
                    let mut s = DVec3::ZERO;
                    s[a] = k * l;
                    p.push_ghost(i, s);
                    self.src.push(root);
                    self.shift.push(base + s);
                    k += 1.0;
                }
                let mut k = 1.0;
                while xi - k * l >= lo - range {
                    let mut s = DVec3::ZERO;
                    s[a] = -k * l;
                    p.push_ghost(i, s);
                    self.src.push(root);
                    self.shift.push(base + s);
                    k += 1.0;
                }
            }
        }
        Ok(())
    }

    fn forward(&self, p: &mut Particles, field: Field) {
        p.copy_to_ghosts(field, &self.src, &self.shift);
    }

    fn forward_values(&self, n_local: usize, width: usize, values: &mut [f64]) {
        for (k, &s) in self.src.iter().enumerate() {
            let (s, g) = (s as usize * width, (n_local + k) * width);
            values.copy_within(s..s + width, g);
        }
    }

    fn local_sources(&self) -> Option<&[u32]> {
        Some(&self.src)
    }

    fn n_ghosts(&self) -> usize {
        self.src.len()
    }
}
