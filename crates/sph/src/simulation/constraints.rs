//! The post-force fixes, in definition order: `setforce`, `addforce`, `gravity`,
//! `enforce2d`, `setmeso`, `setmeso/de`.

use super::{Hooks, Simulation};
use crate::error::{Result, SphError};
use crate::fixes::{Fix, MesoQuantity, Value};
use rayon::prelude::*;

impl Simulation {
    /// Evaluates a [`Value`] per owned particle into `self.buf`.
    pub(super) fn eval_value(&mut self, v: Value, hooks: &mut dyn Hooks) -> Result<()> {
        let n = self.particles.n_local();
        let mut buf = std::mem::take(&mut self.buf);
        buf.resize(n, 0.0);
        match v {
            Value::Const(c) => buf.iter_mut().for_each(|b| *b = c),
            Value::Field(id) => hooks
                .eval(id, &self.view(), &mut buf)
                .map_err(SphError::Host)?,
        }
        self.buf = buf;
        Ok(())
    }

    /// Post-force fixes, in definition order.
    pub(super) fn post_force(&mut self, hooks: &mut dyn Hooks) -> Result<()> {
        let n = self.particles.n_local();
        let fixes = std::mem::take(&mut self.fixes);
        let res = (|| {
            for (k, nf) in fixes.iter().enumerate() {
                let g = nf.group;
                match &nf.fix {
                    Fix::SetForce { f, region } => {
                        // constant components (walls held by `setforce 0 0 0`): one pass
                        let consts = f.map(|c| match c {
                            Some(Value::Const(v)) => Ok(Some(v)),
                            None => Ok(None),
                            Some(Value::Field(_)) => Err(()),
                        });
                        if consts.iter().all(|c| c.is_ok()) {
                            let c = consts.map(|c| c.unwrap_or(None));
                            if region.is_none() {
                                // the group's particles change only with the list (a rebuild
                                // sorts them, a run's set-up rebuilds): a list of them per
                                // list generation instead of a sweep over every particle
                                let gen = self.nlist.generation;
                                let (lists, p) = (&mut self.fix_lists, &mut self.particles);
                                lists.resize_with(fixes.len(), Default::default);
                                let (lgen, list) = &mut lists[k];
                                if *lgen != Some((gen, n)) {
                                    list.clear();
                                    list.extend(
                                        (0..n as u32).filter(|&i| p.mask[i as usize] & g != 0),
                                    );
                                    *lgen = Some((gen, n));
                                }
                                for &i in list.iter() {
                                    let f = &mut p.f[i as usize];
                                    for (a, v) in c.iter().enumerate() {
                                        if let Some(v) = v {
                                            f[a] = *v;
                                        }
                                    }
                                }
                                continue;
                            }
                            let p = &mut self.particles;
                            let (mask, x) = (&p.mask, &p.x);
                            p.f[..n].par_iter_mut().enumerate().for_each(|(i, f)| {
                                if mask[i] & g != 0
                                    && region.as_ref().is_none_or(|r| r.selects(x[i]))
                                {
                                    for (a, v) in c.iter().enumerate() {
                                        if let Some(v) = v {
                                            f[a] = *v;
                                        }
                                    }
                                }
                            });
                            continue;
                        }
                        for (a, comp) in f.iter().enumerate() {
                            let Some(v) = comp else { continue };
                            self.eval_value(*v, hooks)?;
                            let p = &mut self.particles;
                            for i in 0..n {
                                if p.mask[i] & g != 0
                                    && region.as_ref().is_none_or(|r| r.selects(p.x[i]))
                                {
                                    p.f[i][a] = self.buf[i];
                                }
                            }
                        }
                    }
                    Fix::AddForce { f, region } => {
                        for (a, v) in f.iter().enumerate() {
                            if *v == Value::Const(0.0) {
                                continue;
                            }
                            self.eval_value(*v, hooks)?;
                            let p = &mut self.particles;
                            for i in 0..n {
                                if p.mask[i] & g != 0
                                    && region.as_ref().is_none_or(|r| r.selects(p.x[i]))
                                {
                                    p.f[i][a] += self.buf[i];
                                }
                            }
                        }
                    }
                    Fix::Gravity {
                        magnitude,
                        direction,
                    } => {
                        let dir = direction.normalize_or_zero();
                        if let Value::Const(gm) = magnitude {
                            // a constant g: no per-particle buffer
                            let p = &mut self.particles;
                            let (mask, mass) = (&p.mask, &p.mass);
                            p.f[..n].par_iter_mut().enumerate().for_each(|(i, f)| {
                                if mask[i] & g != 0 {
                                    *f += mass[i] * gm * dir;
                                }
                            });
                            continue;
                        }
                        self.eval_value(*magnitude, hooks)?;
                        let p = &mut self.particles;
                        for i in 0..n {
                            if p.mask[i] & g != 0 {
                                p.f[i] += p.mass[i] * self.buf[i] * dir;
                            }
                        }
                    }
                    Fix::Enforce2d => {
                        let p = &mut self.particles;
                        for i in 0..n {
                            if p.mask[i] & g != 0 {
                                p.f[i].z = 0.0;
                                p.v[i].z = 0.0;
                                p.vest[i].z = 0.0;
                            }
                        }
                    }
                    Fix::SetMeso {
                        quantity,
                        value,
                        region,
                    } => {
                        self.eval_value(*value, hooks)?;
                        let p = &mut self.particles;
                        for i in 0..n {
                            if p.mask[i] & g != 0
                                && region.as_ref().is_none_or(|r| r.selects(p.x[i]))
                            {
                                match quantity {
                                    MesoQuantity::Rho => p.rho[i] = self.buf[i],
                                    MesoQuantity::E => p.e[i] = self.buf[i],
                                    MesoQuantity::T => p.e[i] = p.cv[i] * self.buf[i],
                                }
                            }
                        }
                    }
                    Fix::SetMesoDe {
                        value: Some(v),
                        region,
                    } => {
                        self.zero_rates.de = false;
                        self.eval_value(*v, hooks)?;
                        let p = &mut self.particles;
                        for i in 0..n {
                            if p.mask[i] & g != 0
                                && region.as_ref().is_none_or(|r| r.selects(p.x[i]))
                            {
                                p.de[i] = self.buf[i];
                            }
                        }
                    }
                    _ => {}
                }
            }
            Ok(())
        })();
        self.fixes = fixes;
        res
    }
}
