//! Running `fix ave/time`: global values averaged over windows of samples.

use super::ave::sample_step;
use super::OutputFix;
use crate::host::ctx::Ctx;
use lmp_script::{Interpreter, Result};
use std::fs::File;
use std::io::{BufWriter, Write};

/// `fix ave/time Nevery Nrepeat Nfreq values... [file F] [ave one|running]`.
pub struct AveTime {
    /// Sampling.
    pub(super) every: u64,
    /// Samples per average.
    pub(super) repeat: u64,
    /// Output interval.
    pub(super) freq: u64,
    /// `v_`, `c_`, `c_[i]`, `f_` values.
    pub(super) values: Vec<String>,
    /// Running sums of the current window.
    pub(super) sum: Vec<f64>,
    /// Samples in the window.
    pub(super) n: u64,
    /// `ave running`: average over all windows.
    pub(super) running: bool,
    /// Totals of running averages.
    pub(super) total: Vec<f64>,
    /// Windows so far.
    pub(super) windows: u64,
    /// Output file.
    pub(super) file: Option<BufWriter<File>>,
}

impl OutputFix for AveTime {
    fn state(&self) -> Vec<f64> {
        let mut s = vec![self.n as f64, self.windows as f64];
        s.extend(&self.sum);
        s.extend(&self.total);
        s
    }

    fn set_state(&mut self, s: &[f64]) -> bool {
        let k = self.values.len();
        if s.len() != 2 + 2 * k {
            return false;
        }
        self.n = s[0] as u64;
        self.windows = s[1] as u64;
        self.sum.copy_from_slice(&s[2..2 + k]);
        self.total.copy_from_slice(&s[2 + k..]);
        true
    }

    fn end_of_step(
        &mut self,
        id: &str,
        _group: u32,
        ctx: &mut Ctx,
        interp: &mut Interpreter,
    ) -> Result<()> {
        let step = ctx.d()?.step;
        if !sample_step(step, self.every, self.repeat, self.freq) {
            return Ok(());
        }
        for (k, v) in self.values.iter().enumerate() {
            self.sum[k] += ctx.thermo_value(interp, v)?;
        }
        self.n += 1;
        if step.is_multiple_of(self.freq) {
            let avg: Vec<f64> = self.sum.iter().map(|s| s / self.n as f64).collect();
            self.windows += 1;
            for (t, a) in self.total.iter_mut().zip(&avg) {
                *t += a;
            }
            let out: Vec<f64> = if self.running {
                self.total.iter().map(|t| t / self.windows as f64).collect()
            } else {
                avg
            };
            if let Some(w) = &mut self.file {
                let s: Vec<String> = out.iter().map(|x| meniscus_io::fmt_g(*x)).collect();
                let _ = writeln!(w, "{step} {}", s.join(" "));
                let _ = w.flush();
            }
            ctx.st.fix_values.borrow_mut().insert(id.to_string(), out);
            self.sum.iter_mut().for_each(|s| *s = 0.0);
            self.n = 0;
        }
        Ok(())
    }
}
