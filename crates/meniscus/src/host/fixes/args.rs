//! [`Args`]: the words of a `fix` command and what its parser may use, with the readers the
//! styles share.

use crate::host::util::{num_or_var, NumOrVar};
use crate::host::State;
use lmp_script::{Command, Interpreter, Result};
use sph::{RegionSel, Value};
use std::fs::File;
use std::io::BufWriter;

/// What a style's parser gets: `fix ID group STYLE args...` and the session.
pub struct Args<'a> {
    /// The session (regions, lattice, the engine's variable fields).
    pub st: &'a mut State,
    /// For checking that `v_` variables exist.
    pub interp: &'a Interpreter,
    /// The command; the style's arguments start at argument 3.
    pub cmd: &'a Command,
}

impl Args<'_> {
    /// The style name, for messages.
    pub fn style(&self) -> &str {
        &self.cmd.words[3].text
    }

    /// A number, or `v_name` (registered as an engine field, evaluated by the host each time).
    pub fn value(&mut self, i: usize, what: &str) -> Result<Value> {
        let cmd = self.cmd;
        Ok(match num_or_var(cmd, i, what)? {
            NumOrVar::Num(x) => Value::Const(x),
            NumOrVar::Var(v) => {
                if self.interp.variable_style(&v).is_none() {
                    return Err(cmd.error_at(
                        i,
                        format!("fix {}: variable '{v}' does not exist", cmd.words[3].text),
                    ));
                }
                Value::Field(self.st.field(&v))
            }
        })
    }

    /// Optional `region R` / `noregion R` from word `k` on (1-based word index).
    pub fn region_keywords(&self, k: usize, allowed: &[&str]) -> Result<Option<RegionSel>> {
        let cmd = self.cmd;
        let mut out = None;
        let mut k = k;
        while k < cmd.words.len() {
            let kw = cmd.words[k].text.as_str();
            if !allowed.contains(&kw) {
                return Err(cmd.error_at(
                    k - 1,
                    format!("fix {}: unknown keyword '{kw}'", cmd.words[3].text),
                ));
            }
            let rid = cmd.arg(k, "region")?.text.clone();
            let shape = self.st.region(cmd, k, &rid)?;
            out = Some(RegionSel {
                shape,
                inside: kw == "region",
            });
            k += 2;
        }
        Ok(out)
    }

    /// `N` at argument 3: a positive step interval.
    pub fn every(&self) -> Result<u64> {
        let every = self.cmd.i64_arg(3, "N")?;
        if every < 1 {
            return Err(self
                .cmd
                .error_at(3, format!("fix {}: N must be positive", self.style())));
        }
        Ok(every as u64)
    }

    /// Opens the output file `path` named at argument `i`.
    pub fn open(&self, i: usize, path: &str, append: bool) -> Result<BufWriter<File>> {
        let cmd = self.cmd;
        crate::host::util::check_write(self.st.safe, cmd, i, path)?;
        let f = std::fs::OpenOptions::new()
            .create(true)
            .write(true)
            .append(append)
            .truncate(!append)
            .open(path)
            .map_err(|e| {
                cmd.error_at(
                    i,
                    format!("fix {}: cannot open '{path}': {e}", cmd.words[3].text),
                )
            })?;
        Ok(BufWriter::new(f))
    }
}
