//! The force fixes of `post_force` (setforce, addforce, gravity) and what they give to
//! output, as LAMMPS's fixes compute it: setforce's and addforce's total force on their
//! particles before they act, addforce's energy −Σ F·x_unwrapped, gravity's −Σ m g·x.
//!
//! The sums over particles are taken per block of [`INTEGRATE_CHUNK`] particles and the
//! blocks added in order, so they do not depend on the thread count.

use super::{Hooks, Simulation, INTEGRATE_CHUNK};
use crate::error::Result;
use crate::fixes::{Fix, FixOutput, RegionSel, Value};
use glam::DVec3;
use rayon::prelude::*;

impl Simulation {
    /// `fix setforce` (fix `k` of `nfix`); returns the total force on its particles before.
    pub(super) fn set_force(
        &mut self,
        k: usize,
        nfix: usize,
        g: u32,
        f: &[Option<Value>; 3],
        region: &Option<RegionSel>,
        hooks: &mut dyn Hooks,
    ) -> Result<DVec3> {
        let n = self.particles.n_local();
        // constant components (walls held by `setforce 0 0 0`): one pass
        let consts = f.map(|c| match c {
            Some(Value::Const(v)) => Ok(Some(v)),
            None => Ok(None),
            Some(Value::Field(_)) => Err(()),
        });
        if consts.iter().all(|c| c.is_ok()) {
            let c = consts.map(|c| c.unwrap_or(None));
            let set = |f: &mut DVec3| {
                for (a, v) in c.iter().enumerate() {
                    if let Some(v) = v {
                        f[a] = *v;
                    }
                }
            };
            if region.is_none() {
                // the group's particles change only with the list (a rebuild sorts them, a
                // run's set-up rebuilds): a list of them per list generation instead of a
                // sweep over every particle
                let gen = self.nlist.generation;
                let (lists, p) = (&mut self.fix_lists, &mut self.particles);
                lists.resize_with(nfix, Default::default);
                let (lgen, list) = &mut lists[k];
                if *lgen != Some((gen, n)) {
                    list.clear();
                    list.extend((0..n as u32).filter(|&i| p.mask[i as usize] & g != 0));
                    *lgen = Some((gen, n));
                }
                let mut before = DVec3::ZERO;
                for &i in list.iter() {
                    let f = &mut p.f[i as usize];
                    before += *f;
                    set(f);
                }
                return Ok(before);
            }
            let p = &mut self.particles;
            let (mask, x) = (&p.mask, &p.x);
            let parts: Vec<DVec3> = p.f[..n]
                .par_chunks_mut(INTEGRATE_CHUNK)
                .enumerate()
                .map(|(b, fs)| {
                    let mut before = DVec3::ZERO;
                    for (j, f) in fs.iter_mut().enumerate() {
                        let i = b * INTEGRATE_CHUNK + j;
                        if mask[i] & g != 0 && region.as_ref().is_none_or(|r| r.selects(x[i])) {
                            before += *f;
                            set(f);
                        }
                    }
                    before
                })
                .collect();
            return Ok(parts.into_iter().fold(DVec3::ZERO, |s, v| s + v));
        }
        let before = self.selected_force(g, region);
        for (a, comp) in f.iter().enumerate() {
            let Some(v) = comp else { continue };
            self.eval_value(*v, hooks)?;
            let p = &mut self.particles;
            for i in 0..n {
                if p.mask[i] & g != 0 && region.as_ref().is_none_or(|r| r.selects(p.x[i])) {
                    p.f[i][a] = self.buf[i];
                }
            }
        }
        Ok(before)
    }

    /// `fix addforce`; returns its energy −Σ F·x (unwrapped positions; 0 where a component
    /// is a variable, as LAMMPS without its `energy` keyword) and the total force before.
    pub(super) fn add_force(
        &mut self,
        g: u32,
        f: &[Value; 3],
        region: &Option<RegionSel>,
        hooks: &mut dyn Hooks,
    ) -> Result<(f64, DVec3)> {
        let n = self.particles.n_local();
        let before = self.selected_force(g, region);
        let mut energy = 0.0;
        if let [Value::Const(fx), Value::Const(fy), Value::Const(fz)] = *f {
            let l = self.domain.length();
            let p = &self.particles;
            for i in 0..n {
                if p.mask[i] & g != 0 && region.as_ref().is_none_or(|r| r.selects(p.x[i])) {
                    let im = p.image[i];
                    let u = p.x[i] + DVec3::new(im[0] as f64, im[1] as f64, im[2] as f64) * l;
                    energy -= fx * u.x + fy * u.y + fz * u.z;
                }
            }
        }
        for (a, v) in f.iter().enumerate() {
            if *v == Value::Const(0.0) {
                continue;
            }
            self.eval_value(*v, hooks)?;
            let p = &mut self.particles;
            for i in 0..n {
                if p.mask[i] & g != 0 && region.as_ref().is_none_or(|r| r.selects(p.x[i])) {
                    p.f[i][a] += self.buf[i];
                }
            }
        }
        Ok((energy, before))
    }

    /// `fix gravity`: f += m g; returns the potential energy −Σ m g·x of its particles
    /// (positions as they are, relative to the origin, as LAMMPS's fix gravity).
    pub(super) fn gravity(
        &mut self,
        g: u32,
        magnitude: Value,
        direction: DVec3,
        hooks: &mut dyn Hooks,
    ) -> Result<f64> {
        let n = self.particles.n_local();
        let dir = direction.normalize_or_zero();
        if let Value::Const(gm) = magnitude {
            // a constant g: no per-particle buffer
            let acc = gm * dir;
            let p = &mut self.particles;
            let (mask, mass, x) = (&p.mask, &p.mass, &p.x);
            let parts: Vec<f64> = p.f[..n]
                .par_chunks_mut(INTEGRATE_CHUNK)
                .enumerate()
                .map(|(b, fs)| {
                    let mut e = 0.0;
                    for (j, f) in fs.iter_mut().enumerate() {
                        let i = b * INTEGRATE_CHUNK + j;
                        if mask[i] & g != 0 {
                            *f += mass[i] * gm * dir;
                            e -= mass[i] * acc.dot(x[i]);
                        }
                    }
                    e
                })
                .collect();
            return Ok(parts.into_iter().sum());
        }
        self.eval_value(magnitude, hooks)?;
        let p = &mut self.particles;
        let mut e = 0.0;
        for i in 0..n {
            if p.mask[i] & g != 0 {
                p.f[i] += p.mass[i] * self.buf[i] * dir;
                e -= p.mass[i] * (self.buf[i] * dir).dot(p.x[i]);
            }
        }
        Ok(e)
    }

    /// Fix gravity's energies from the state as it is (a continuation's set-up, which keeps
    /// the stored forces and so applies no fix); the forces before setforce and addforce are
    /// not known again until the next step.
    pub(super) fn gravity_energies(&mut self, hooks: &mut dyn Hooks) -> Result<()> {
        let fixes = std::mem::take(&mut self.fixes);
        self.fix_out.clear();
        self.fix_out.resize(fixes.len(), FixOutput::default());
        let res = (|| {
            for (k, nf) in fixes.iter().enumerate() {
                if let Fix::Gravity {
                    magnitude,
                    direction,
                } = nf.fix
                {
                    self.eval_value(magnitude, hooks)?;
                    let dir = direction.normalize_or_zero();
                    let p = &self.particles;
                    let mut e = 0.0;
                    for i in 0..p.n_local() {
                        if p.mask[i] & nf.group != 0 {
                            e -= p.mass[i] * (self.buf[i] * dir).dot(p.x[i]);
                        }
                    }
                    self.fix_out[k].scalar = Some(e);
                }
            }
            Ok(())
        })();
        self.fixes = fixes;
        self.sum_fix_outputs();
        self.agree(res)
    }

    /// The total force on the owned particles of group `g` (and `region`), in index order.
    fn selected_force(&self, g: u32, region: &Option<RegionSel>) -> DVec3 {
        let p = &self.particles;
        (0..p.n_local())
            .filter(|&i| p.mask[i] & g != 0 && region.as_ref().is_none_or(|r| r.selects(p.x[i])))
            .fold(DVec3::ZERO, |s, i| s + p.f[i])
    }
}
