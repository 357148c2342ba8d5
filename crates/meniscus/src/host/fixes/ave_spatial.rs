//! Running `fix ave/spatial`: per-particle values averaged in bins along one axis.

use super::ave::sample_step;
use super::OutputFix;
use crate::host::ctx::{Ctx, Data};
use lmp_script::{Interpreter, Result, ScriptError};
use sph::region::Shape;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::sync::Arc;

/// State of `fix ave/spatial`.
pub struct Spatial {
    pub(super) every: u64,
    pub(super) repeat: u64,
    pub(super) freq: u64,
    pub(super) axis: usize,
    pub(super) origin: Origin,
    pub(super) delta: f64,
    pub(super) reduced: bool,
    pub(super) values: Vec<String>,
    pub(super) region: Option<Arc<Shape>>,
    pub(super) running: bool,
    pub(super) file: Option<BufWriter<File>>,
    // accumulators over the current window and over all windows
    pub(super) count: Vec<f64>,
    pub(super) sums: Vec<Vec<f64>>,
    pub(super) samples: u64,
    pub(super) tot_count: Vec<f64>,
    pub(super) tot_sums: Vec<Vec<f64>>,
    pub(super) tot_samples: u64,
}

#[derive(Clone, Copy)]
pub(super) enum Origin {
    Lower,
    Center,
    Upper,
    At(f64),
}

/// Appends a list of lists: their count, then each one's length and values.
fn put_nested(s: &mut Vec<f64>, v: &[Vec<f64>]) {
    s.push(v.len() as f64);
    for x in v {
        s.push(x.len() as f64);
        s.extend(x);
    }
}

/// Reads what [`put_nested`] wrote from `s[*at..]`.
fn get_nested(s: &[f64], at: &mut usize) -> Option<Vec<Vec<f64>>> {
    let n = *s.get(*at)? as usize;
    *at += 1;
    let mut out = Vec::new();
    for _ in 0..n {
        let m = *s.get(*at)? as usize;
        let part = s.get(*at + 1..*at + 1 + m)?;
        out.push(part.to_vec());
        *at += 1 + m;
    }
    Some(out)
}

impl OutputFix for Spatial {
    fn state(&self) -> Vec<f64> {
        let mut s = vec![self.samples as f64, self.tot_samples as f64];
        put_nested(&mut s, &[self.count.clone(), self.tot_count.clone()]);
        put_nested(&mut s, &self.sums);
        put_nested(&mut s, &self.tot_sums);
        s
    }

    fn set_state(&mut self, s: &[f64]) -> bool {
        let mut at = 2;
        let (Some(counts), Some(sums), Some(tot_sums)) = (
            get_nested(s, &mut at),
            get_nested(s, &mut at),
            get_nested(s, &mut at),
        ) else {
            return false;
        };
        if s.len() < 2 || at != s.len() || counts.len() != 2 {
            return false;
        }
        let [count, tot_count]: [Vec<f64>; 2] = counts.try_into().expect("two");
        self.samples = s[0] as u64;
        self.tot_samples = s[1] as u64;
        self.count = count;
        self.tot_count = tot_count;
        self.sums = sums;
        self.tot_sums = tot_sums;
        true
    }

    fn end_of_step(
        &mut self,
        _id: &str,
        group: u32,
        ctx: &mut Ctx,
        interp: &mut Interpreter,
    ) -> Result<()> {
        let data = ctx.d()?;
        let step = data.step;
        if !sample_step(step, self.every, self.repeat, self.freq) {
            return Ok(());
        }
        spatial_sample(self, group, ctx, interp)?;
        if step.is_multiple_of(self.freq) {
            spatial_output(self, step, &data);
        }
        Ok(())
    }
}

/// Bin edges (lo, number of bins) along the axis, in the units of the coordinates binned.
fn bins(sp: &Spatial, data: &Data) -> (f64, usize) {
    let a = sp.axis;
    let (blo, bhi) = if sp.reduced {
        (0.0, 1.0)
    } else {
        (data.domain.lo[a], data.domain.hi[a])
    };
    let o = match sp.origin {
        Origin::Lower => blo,
        Origin::Upper => bhi,
        Origin::Center => 0.5 * (blo + bhi),
        Origin::At(x) => x,
    };
    let d = sp.delta;
    let lo = if o < blo {
        o + ((blo - o) / d).floor() * d
    } else {
        let mut lo = o - ((o - blo) / d).floor() * d;
        if lo > blo + 1e-10 {
            lo -= d;
        }
        lo
    };
    let hi = if o > bhi {
        o - ((o - bhi) / d).floor() * d
    } else {
        let mut hi = o + ((bhi - o) / d).floor() * d;
        if hi < bhi - 1e-10 {
            hi += d;
        }
        hi
    };
    (lo, (((hi - lo) / d) + 0.5) as usize)
}

fn spatial_sample(
    sp: &mut Spatial,
    group: u32,
    ctx: &mut Ctx,
    interp: &mut Interpreter,
) -> Result<()> {
    let data = ctx.d()?;
    let (lo, nb) = bins(sp, &data);
    if sp.count.len() != nb {
        sp.count = vec![0.0; nb];
        sp.sums = vec![vec![0.0; nb]; sp.values.len()];
        sp.tot_count = vec![0.0; nb];
        sp.tot_sums = vec![vec![0.0; nb]; sp.values.len()];
    }
    let n = data.n();
    let a = sp.axis;
    let mut cols = Vec::new();
    for v in &sp.values {
        let col = if let Some(name) = v.strip_prefix("v_") {
            interp.atom_variable(name, ctx)?
        } else if let Some(c) = v.strip_prefix("c_") {
            let st = ctx.st;
            let c = st.compute(c).ok_or_else(|| {
                ScriptError::new(format!("fix ave/spatial: compute '{c}' does not exist"))
            })?;
            ctx.peratom(interp, c)?
        } else if v == "density/number" || v == "density/mass" {
            if v == "density/number" {
                vec![1.0; n]
            } else {
                (0..n).map(|i| data.mass(i)).collect()
            }
        } else {
            data.field(v)
                .ok_or_else(|| ScriptError::new(format!("fix ave/spatial: unknown value '{v}'")))?
        };
        cols.push(col);
    }
    let len = data.domain.length()[a];
    for i in 0..n {
        if data.p.mask[i] & group == 0 {
            continue;
        }
        if let Some(r) = &sp.region {
            if !r.contains(data.p.x[i]) {
                continue;
            }
        }
        let mut x = data.p.x[i][a];
        if sp.reduced {
            x = (x - data.domain.lo[a]) / len;
        }
        let b = (((x - lo) / sp.delta).floor().max(0.0) as usize).min(nb - 1);
        sp.count[b] += 1.0;
        for (k, c) in cols.iter().enumerate() {
            sp.sums[k][b] += c[i];
        }
    }
    sp.samples += 1;
    Ok(())
}

fn spatial_output(sp: &mut Spatial, step: u64, data: &Data) {
    let (lo, nb) = bins(sp, data);
    let nv = sp.values.len();
    let (count, sums, samples) = if sp.running {
        for b in 0..nb {
            sp.tot_count[b] += sp.count[b];
            for k in 0..nv {
                sp.tot_sums[k][b] += sp.sums[k][b];
            }
        }
        sp.tot_samples += sp.samples;
        (sp.tot_count.clone(), sp.tot_sums.clone(), sp.tot_samples)
    } else {
        (sp.count.clone(), sp.sums.clone(), sp.samples)
    };
    let a = sp.axis;
    let binvol = if sp.reduced {
        sp.delta * data.domain.length()[a]
    } else {
        sp.delta
    } * data.domain.volume()
        / data.domain.length()[a];
    if let Some(w) = sp.file.as_mut() {
        let _ = writeln!(w, "{step} {nb}");
        for b in 0..nb {
            let coord = lo + (b as f64 + 0.5) * sp.delta;
            let c = count[b];
            let mut line = format!(
                "  {} {} {}",
                b + 1,
                meniscus_io::fmt_g(coord),
                meniscus_io::fmt_g(c / samples.max(1) as f64)
            );
            for (k, v) in sp.values.iter().enumerate() {
                let x = if v == "density/number" || v == "density/mass" {
                    sums[k][b] / samples.max(1) as f64 / binvol
                } else if c > 0.0 {
                    sums[k][b] / c
                } else {
                    0.0
                };
                line.push(' ');
                line.push_str(&meniscus_io::fmt_g(x));
            }
            let _ = writeln!(w, "{line}");
        }
        let _ = w.flush();
    }
    sp.count.iter_mut().for_each(|c| *c = 0.0);
    sp.sums
        .iter_mut()
        .for_each(|s| s.iter_mut().for_each(|x| *x = 0.0));
    sp.samples = 0;
}
