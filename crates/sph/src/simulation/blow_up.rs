//! The blow-up check (a non-finite state, or a particle far outside the box) and the copy of
//! the last good state that a blow-up leaves on disk.

use super::{Simulation, Snapshot};
use crate::error::{Result, SphError};
use crate::particles::Particles;
use glam::DVec3;
use rayon::prelude::*;

impl Simulation {
    /// The blow-up scan's test of one particle: finite state, and within two box lengths of
    /// the box. Branch-free (it runs every step and vectorises); the bounds of the axes beyond
    /// `dim` are infinite; a NaN fails every comparison.
    pub(super) fn blow_up_test(&self) -> impl Fn(DVec3, DVec3, f64, f64) -> bool + Sync {
        let (lo, hi, dim) = (self.domain.lo, self.domain.hi, self.domain.dim);
        let far = 2.0 * self.domain.length();
        let (mut min, mut max) = (DVec3::NEG_INFINITY, DVec3::INFINITY);
        for a in 0..dim {
            min[a] = lo[a] - far[a];
            max[a] = hi[a] + far[a];
        }
        move |x: DVec3, v: DVec3, rho: f64, e: f64| {
            let fin = |c: f64| c.abs() < f64::INFINITY;
            let inside = |a: usize| (x[a] >= min[a]) & (x[a] <= max[a]);
            fin(x.x)
                & fin(x.y)
                & fin(x.z)
                & fin(v.x)
                & fin(v.y)
                & fin(v.z)
                & fin(rho)
                & fin(e)
                & inside(0)
                & inside(1)
                & inside(2)
        }
    }

    /// Detects a non-finite state, or a particle more than two box lengths outside the box
    /// (a runaway velocity), naming the first such particle. `scanned`: the result of the
    /// scan when the integration already ran it ([`Simulation::final_integrate`]).
    pub(super) fn check_blow_up(&self, scanned: Option<bool>) -> Result<()> {
        let r = self.check_blow_up_here(scanned);
        self.agree(r)
    }

    /// [`Simulation::check_blow_up`] of this process's particles (the scan's verdict is
    /// shared, so that only a process with a bad particle searches for it).
    fn check_blow_up_here(&self, scanned: Option<bool>) -> Result<()> {
        let p = &self.particles;
        let n = p.n_local();
        let (lo, hi, dim) = (self.domain.lo, self.domain.hi, self.domain.dim);
        let far = 2.0 * self.domain.length();
        // A branch-free scan says whether any particle is bad; the search that names the
        // first one runs only then.
        let local_bad = scanned.unwrap_or_else(|| {
            let ok = self.blow_up_test();
            const CHUNK: usize = 2048;
            p.x[..n]
                .par_chunks(CHUNK)
                .zip(p.v[..n].par_chunks(CHUNK))
                .zip(p.rho[..n].par_chunks(CHUNK))
                .zip(p.e[..n].par_chunks(CHUNK))
                .any(|(((x, v), rho), e)| {
                    let mut all = true;
                    for k in 0..x.len().min(v.len()).min(rho.len()).min(e.len()) {
                        all &= ok(x[k], v[k], rho[k], e[k]);
                    }
                    !all
                })
        });
        if !self.halo.comm().any(local_bad) || !local_bad {
            return Ok(());
        }
        let bad = (0..n).into_par_iter().find_first(|&i| {
            let finite = p.x[i].is_finite()
                && p.v[i].is_finite()
                && p.rho[i].is_finite()
                && p.e[i].is_finite();
            !finite || (0..dim).any(|a| p.x[i][a] < lo[a] - far[a] || p.x[i][a] > hi[a] + far[a])
        });
        let Some(i) = bad else { return Ok(()) };
        let what = if p.x[i].is_finite()
            && p.v[i].is_finite()
            && p.rho[i].is_finite()
            && p.e[i].is_finite()
        {
            format!(
                "is far outside the box at {:?} with velocity {:?}",
                p.x[i].to_array(),
                p.v[i].to_array()
            )
        } else {
            format!(
                "has a non-finite state: x = {:?}, v = {:?}, rho = {}, e = {}",
                p.x[i].to_array(),
                p.v[i].to_array(),
                p.rho[i],
                p.e[i]
            )
        };
        Err(SphError::BlowUp {
            step: self.step,
            id: p.id[i],
            kind: p.kind[i],
            what,
        })
    }

    /// Keeps a copy of the owned state, reusing the previous copy's storage.
    pub(super) fn snapshot(&mut self) {
        match &mut self.last_good {
            Some(snap) => {
                self.particles.copy_state_into(&mut snap.particles);
                snap.step = self.step;
                snap.time = self.time;
                snap.domain = self.domain.clone();
            }
            None => {
                self.last_good = Some(Snapshot {
                    step: self.step,
                    time: self.time,
                    particles: {
                        let mut p = Particles::default();
                        self.particles.copy_state_into(&mut p);
                        p
                    },
                    domain: self.domain.clone(),
                })
            }
        }
    }
}
