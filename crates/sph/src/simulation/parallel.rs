//! The simulation over several processes: what changes when the halo spans them
//! ([`crate::halo::Halo::comm`] of size > 1). With one process every function here does what
//! the serial code did, to the bit.

use super::Simulation;
use crate::comm::Comm;
use crate::domain::Boundary;
use crate::error::{Result, SphError};
use crate::fixes::Fix;
use crate::halo::Halo;
use crate::passes::surface_stress;

impl Simulation {
    /// Replaces the halo, e.g. with one that spans several processes. The particles are
    /// handed out at the next set-up's rebuild; the lists are rebuilt then.
    pub fn set_halo(&mut self, halo: Box<dyn Halo>) {
        self.particles.clear_ghosts();
        self.halo = halo;
        self.ready = false;
    }

    /// The processes the run is spread over.
    pub fn comm(&self) -> &dyn Comm {
        self.halo.comm()
    }

    /// Bytes and messages of ghost data this process sent to others so far.
    pub fn halo_traffic(&self) -> (u64, u64) {
        self.halo.traffic()
    }

    /// Whether the run is spread over several processes.
    pub fn distributed(&self) -> bool {
        self.halo.comm().size() > 1
    }

    /// `r` on this process, made collective: every process fails where one does (the others
    /// with [`SphError::OtherProcess`]), so that none waits for the rest in the next step.
    pub(super) fn agree<T>(&self, r: Result<T>) -> Result<T> {
        if !self.distributed() {
            return r;
        }
        let failed = self.halo.comm().any(r.is_err());
        match r {
            Ok(_) if failed => Err(SphError::OtherProcess { step: self.step }),
            r => r,
        }
    }

    /// The checks before a run, on every process.
    pub(super) fn validate_everywhere(&mut self) -> Result<()> {
        let ok = self.validate().and_then(|_| self.check_distributable());
        self.agree(ok)
    }

    /// Whether the neighbour lists are stale on some process (`local`: this one's test).
    pub(super) fn stale_anywhere(&self, local: bool) -> bool {
        self.halo.comm().any(local)
    }

    /// The features that need a particle's neighbours beyond the ghosts, or the owner of a
    /// ghost in this process, and are refused over several processes.
    pub(super) fn check_distributable(&self) -> Result<()> {
        if !self.distributed() {
            return Ok(());
        }
        for nf in &self.fixes {
            match nf.fix {
                Fix::PhaseChange(_) => {
                    return Err(SphError::NotDistributed {
                        what: "fix phase_change",
                    })
                }
                Fix::MesoTransport(_) => {
                    return Err(SphError::NotDistributed {
                        what: "fix meso transport",
                    })
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// Moves the shrink-wrapped faces to the extent of the particles of all processes.
    pub(super) fn shrink_wrap(&mut self) {
        if !self.distributed() {
            self.domain.shrink_wrap(&self.particles);
            return;
        }
        let n = self.particles.n_local();
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::INFINITY; 3]);
        for x in &self.particles.x[..n] {
            for a in 0..3 {
                lo[a] = lo[a].min(x[a]);
                hi[a] = hi[a].min(-x[a]);
            }
        }
        let mut v = [lo, hi].concat();
        self.halo.comm().min(&mut v);
        if v[0] == f64::INFINITY {
            return; // no particle anywhere
        }
        for a in 0..self.domain.dim {
            if self.domain.boundary[a] == Boundary::Shrink {
                self.domain.lo[a] = v[a] - self.domain.shrink_margin[a];
                self.domain.hi[a] = -v[3 + a] + self.domain.shrink_margin[a];
            }
        }
    }

    /// The rigid walls' geometry (once per run). It reaches farther than the ghosts, so
    /// over several processes it is computed from every process's particles, gathered.
    pub(super) fn set_up_wall_geometry(&mut self) {
        let Some(ff) = self.forcefield.as_ref() else {
            return;
        };
        if !self.distributed() {
            surface_stress::set_up_wall_geometry(ff, &self.domain, &mut self.particles);
            return;
        }
        let p = &self.particles;
        let n = p.n_local();
        // x, y, z, ρ, m, type, id per particle; ids order the gathered set the same way
        // whatever the decomposition
        let mut mine = Vec::with_capacity(7 * n);
        for i in 0..n {
            let x = p.x[i];
            mine.extend_from_slice(&[x.x, x.y, x.z, p.rho[i], p.mass[i]]);
            mine.extend_from_slice(&[p.kind[i] as f64, p.id[i] as f64]);
        }
        let all = self.halo.comm().all_gather(&mine);
        let mut rows: Vec<&[f64]> = all.chunks_exact(7).collect();
        rows.sort_by(|a, b| a[6].total_cmp(&b[6]));
        let mut whole = crate::particles::Particles::new();
        for r in &rows {
            let mut q = crate::ParticleInit::new(
                glam::DVec3::new(r[0], r[1], r[2]),
                r[5] as u32,
                r[6] as u64,
            );
            (q.rho, q.mass) = (r[3], r[4]);
            whole.push(q);
        }
        surface_stress::set_up_wall_geometry(ff, &self.domain, &mut whole);
        let p = &mut self.particles;
        for i in 0..n {
            let k = rows.partition_point(|r| (r[6] as u64) < p.id[i]);
            p.wall[i] = whole.wall[k];
        }
    }

    /// The fixes' totals (forces before setforce, energies) summed over the processes.
    pub(super) fn sum_fix_outputs(&mut self) {
        if !self.distributed() {
            return;
        }
        let mut v = Vec::new();
        for o in &self.fix_out {
            v.extend(o.scalar);
            v.extend(o.vector.iter().flatten());
        }
        self.halo.comm().sum(&mut v);
        let mut it = v.into_iter();
        for o in &mut self.fix_out {
            if let Some(s) = o.scalar.as_mut() {
                *s = it.next().unwrap_or(*s);
            }
            for c in o.vector.iter_mut().flatten() {
                *c = it.next().unwrap_or(*c);
            }
        }
    }
}

/// The pair virial summed over the processes (called on the steps that sum it, the same on
/// every process).
pub(super) fn summed(comm: &dyn Comm, v: Option<(u64, glam::DVec3)>) -> Option<(u64, glam::DVec3)> {
    if comm.size() == 1 {
        return v;
    }
    let mut w = v.map_or([0.0; 3], |v| v.1.to_array());
    comm.sum(&mut w);
    v.map(|(s, _)| (s, glam::DVec3::from_array(w)))
}
