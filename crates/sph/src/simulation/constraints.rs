//! The post-force fixes, in definition order: `setforce`, `addforce`, `gravity`,
//! `enforce2d`, `setmeso`, `setmeso/de`.

use super::{Hooks, Simulation};
use crate::error::{Result, SphError};
use crate::fixes::{Fix, FixOutput, MesoQuantity, Value};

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
        self.fix_out.resize(fixes.len(), FixOutput::default());
        let res = (|| {
            for (k, nf) in fixes.iter().enumerate() {
                let g = nf.group;
                match &nf.fix {
                    Fix::SetForce { f, region } => {
                        let before = self.set_force(k, fixes.len(), g, f, region, hooks)?;
                        self.fix_out[k].vector = Some(before.to_array());
                    }
                    Fix::AddForce { f, region } => {
                        let (energy, before) = self.add_force(g, f, region, hooks)?;
                        self.fix_out[k] = FixOutput {
                            scalar: Some(energy),
                            vector: Some(before.to_array()),
                        };
                    }
                    Fix::Gravity {
                        magnitude,
                        direction,
                    } => {
                        let e = self.gravity(g, *magnitude, *direction, hooks)?;
                        self.fix_out[k].scalar = Some(e);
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
        self.agree(res)?;
        self.sum_fix_outputs();
        Ok(())
    }
}
