//! Values for formulas and output: thermo keywords, computes, fix values, per-atom fields,
//! single atoms and group functions. A [`Ctx`] reads a [`Data`] view of the engine state, so
//! it works both between commands and inside a step (where the engine only lends a view).
//! [`data`] holds the view, [`computes`] the values of computes, [`group_fn`] the group
//! functions of formulas; thermo keywords and fix values are answered here.

mod computes;
mod data;
mod group_fn;

pub use data::Data;

use super::State;
use lmp_script::{Command, Interpreter, RefKind, Result, ScriptError, Style, Value};
use sph::Fix;

/// Formula context: a view of the engine state plus the session state.
pub struct Ctx<'a> {
    /// The engine view; `None` before the box exists.
    pub data: Option<Data<'a>>,
    /// Session state (computes, fix values, units).
    pub st: &'a State,
}

fn no_box() -> ScriptError {
    ScriptError::new("variable evaluation before the simulation box is defined")
}

impl<'a> Ctx<'a> {
    /// The data view or an error.
    pub fn d(&self) -> Result<Data<'a>> {
        self.data.ok_or_else(no_box)
    }

    /// Temperature of a group: 2 KE / (dof k_B), dof = dim (N − 1).
    pub fn temperature(&self, mask: u32) -> Result<f64> {
        let d = self.d()?;
        let n = d.count(mask) as f64;
        let dim = d.domain.dim as f64;
        let dof = dim * n - dim;
        if dof <= 0.0 {
            return Ok(0.0);
        }
        Ok(2.0 * d.kinetic(mask) / (dof * self.st.units.boltz()))
    }

    /// A thermo keyword, or `v_`, `c_`, `f_` reference as thermo_style writes them.
    pub fn thermo_value(&mut self, interp: &mut Interpreter, kw: &str) -> Result<f64> {
        if let Some(v) = kw.strip_prefix("v_") {
            return interp.equal_variable(v, self);
        }
        for (prefix, kind) in [("c_", RefKind::Compute), ("f_", RefKind::Fix)] {
            if let Some(rest) = kw.strip_prefix(prefix) {
                let (id, idx) = split_index(rest)?;
                let v = match kind {
                    RefKind::Compute => self.compute_ref(interp, id, &idx, Style::Equal)?,
                    RefKind::Fix => self.fix_ref(interp, id, &idx)?,
                };
                return match v {
                    Value::Scalar(x) => Ok(x),
                    Value::PerAtom(_) => {
                        Err(ScriptError::new(format!("thermo keyword {kw} is per-atom")))
                    }
                };
            }
        }
        self.keyword(kw)
    }

    fn keyword(&self, kw: &str) -> Result<f64> {
        let d = self.d()?;
        let l = d.domain.length();
        let vol = d.domain.volume();
        let ke = d.kinetic(1);
        Ok(match kw {
            "step" => d.step as f64,
            "elapsed" | "elaps" => d.step.saturating_sub(self.st.run_start_step) as f64,
            "dt" => d.dt,
            "time" => d.time,
            "cpu" => self.st.run_start.elapsed().as_secs_f64(),
            "atoms" => d.n() as f64,
            "temp" => self.temperature(1)?,
            "ke" => ke,
            "pe" | "evdwl" | "ecoul" | "epair" | "emol" | "elong" | "etail" | "ebond"
            | "eangle" | "edihed" | "eimp" => 0.0,
            "etotal" | "enthalpy" => ke,
            "press" => {
                // LAMMPS: (N_dof k_B T + W_xx + W_yy [+ W_zz]) / (d V), N_dof k_B T = 2 KE
                let dim = d.domain.dim;
                let w = d.virial.unwrap_or_default();
                let trace = if dim == 2 { w.x + w.y } else { w.x + w.y + w.z };
                (2.0 * ke + trace) / (dim as f64 * vol)
            }
            "vol" => vol,
            "lx" => l.x,
            "ly" => l.y,
            "lz" => l.z,
            "xlo" => d.domain.lo.x,
            "xhi" => d.domain.hi.x,
            "ylo" => d.domain.lo.y,
            "yhi" => d.domain.hi.y,
            "zlo" => d.domain.lo.z,
            "zhi" => d.domain.hi.z,
            "density" => (0..d.n()).map(|i| d.mass(i)).sum::<f64>() / vol,
            "xlat" => self.st.lattice_spacing()[0],
            "ylat" => self.st.lattice_spacing()[1],
            "zlat" => self.st.lattice_spacing()[2],
            _ => return Err(ScriptError::new(format!("unknown thermo keyword '{kw}'"))),
        })
    }

    /// Whether a thermo keyword is extensive (divided by the atom count with `norm yes`).
    pub fn extensive(&self, kw: &str) -> bool {
        if let Some(rest) = kw.strip_prefix("c_") {
            let id = rest.split('[').next().unwrap_or(rest);
            return self.st.compute(id).is_some_and(|c| c.extensive());
        }
        if let Some(rest) = kw.strip_prefix("f_") {
            return self.fix_extensive(rest);
        }
        matches!(
            kw,
            "ke" | "pe" | "etotal" | "enthalpy" | "evdwl" | "ecoul" | "epair" | "emol" | "elong"
        )
    }

    fn fix_ref(&mut self, _interp: &mut Interpreter, id: &str, index: &[usize]) -> Result<Value> {
        if let Some(v) = self.st.fix_values.borrow().get(id) {
            return match index {
                [] if v.len() == 1 => Ok(Value::Scalar(v[0])),
                [] => Err(ScriptError::new(format!(
                    "fix '{id}' gives a vector: use f_{id}[I]"
                ))),
                [k] if *k >= 1 && *k <= v.len() => Ok(Value::Scalar(v[k - 1])),
                _ => Err(ScriptError::new(format!("f_{id}: index out of range"))),
            };
        }
        if self.st.hfixes.iter().any(|f| f.id == id) {
            return Err(ScriptError::new(format!(
                "fix '{id}' has not produced a value yet"
            )));
        }
        let d = self.d()?;
        let Some(k) = d.fixes.iter().position(|f| f.id == id) else {
            return Err(ScriptError::new(format!("fix '{id}' does not exist")));
        };
        if let Fix::DtReset { last_change, .. } = d.fixes[k].fix {
            return match index {
                [] => Ok(Value::Scalar(last_change as f64)),
                _ => Err(ScriptError::new(format!(
                    "fix '{id}' gives a scalar, not a vector: use f_{id}"
                ))),
            };
        }
        if let Fix::PhaseChange(pc) = &d.fixes[k].fix {
            // the running totals: events, vapour mass made, latent heat charged, and the mass
            // whose latent heat interface particles hold (`model enthalpy`)
            let s = &pc.state;
            let v = [
                s.events as f64,
                s.mass_created,
                s.latent,
                if pc.hwv > 0.0 {
                    s.held_total() / pc.hwv
                } else {
                    0.0
                },
            ];
            return match index {
                [i] if (1..=4).contains(i) => Ok(Value::Scalar(v[i - 1])),
                [] => Err(ScriptError::new(format!(
                    "fix '{id}' gives a vector: use f_{id}[I]"
                ))),
                _ => Err(ScriptError::new(format!("f_{id}: index out of range"))),
            };
        }
        let (scalar, vector) = match d.fixes[k].fix {
            Fix::Gravity { .. } => (true, false),
            Fix::SetForce { .. } => (false, true),
            Fix::AddForce { .. } => (true, true),
            _ => {
                return Err(ScriptError::new(format!(
                    "fix '{id}' has no value to use in a formula"
                )))
            }
        };
        let out = d.outputs.get(k).copied().unwrap_or_default();
        let not_yet = || {
            ScriptError::new(format!(
                "fix '{id}' has not produced a value yet (its value is set during a run)"
            ))
        };
        match index {
            [] if scalar => out.scalar.map(Value::Scalar).ok_or_else(not_yet),
            [] => Err(ScriptError::new(format!(
                "fix '{id}' gives a vector: use f_{id}[I]"
            ))),
            [i] if vector && (1..=3).contains(i) => out
                .vector
                .map(|v| Value::Scalar(v[i - 1]))
                .ok_or_else(not_yet),
            [_] if vector => Err(ScriptError::new(format!("f_{id}: index out of range"))),
            _ => Err(ScriptError::new(format!(
                "fix '{id}' gives a scalar, not a vector: use f_{id}"
            ))),
        }
    }

    /// Whether `f_ID`/`f_ID[i]` is extensive: the energies and total forces of gravity,
    /// setforce and addforce are (LAMMPS's extscalar/extvector), and phase_change's totals.
    fn fix_extensive(&self, rest: &str) -> bool {
        let id = rest.split('[').next().unwrap_or(rest);
        self.data.is_some_and(|d| {
            d.fixes.iter().any(|f| {
                f.id == id
                    && matches!(
                        f.fix,
                        Fix::Gravity { .. }
                            | Fix::SetForce { .. }
                            | Fix::AddForce { .. }
                            | Fix::PhaseChange(_)
                    )
            })
        })
    }
}

/// `name[3]` → ("name", [3]).
pub fn split_index(s: &str) -> Result<(&str, Vec<usize>)> {
    match s.find('[') {
        None => Ok((s, vec![])),
        Some(k) => {
            let inner = s[k + 1..].strip_suffix(']').unwrap_or(&s[k + 1..]);
            let i: usize = inner
                .parse()
                .map_err(|_| ScriptError::new(format!("bad index in '{s}'")))?;
            Ok((&s[..k], vec![i]))
        }
    }
}

impl lmp_script::Host for Ctx<'_> {
    fn execute(&mut self, _interp: &mut Interpreter, cmd: &Command) -> Result<()> {
        Err(ScriptError::at(
            cmd.loc(),
            format!(
                "{}: commands cannot run inside a formula or an output string",
                cmd.name()
            ),
        ))
    }

    fn thermo(&mut self, _interp: &mut Interpreter, keyword: &str) -> Result<f64> {
        self.keyword(keyword)
    }

    fn compute(
        &mut self,
        interp: &mut Interpreter,
        id: &str,
        index: &[usize],
        style: Style,
    ) -> Result<Value> {
        self.compute_ref(interp, id, index, style)
    }

    fn fix(
        &mut self,
        interp: &mut Interpreter,
        id: &str,
        index: &[usize],
        _style: Style,
    ) -> Result<Value> {
        self.fix_ref(interp, id, index)
    }

    fn global_vector(
        &mut self,
        interp: &mut Interpreter,
        kind: RefKind,
        id: &str,
    ) -> Result<Vec<f64>> {
        match kind {
            RefKind::Compute => {
                let st = self.st;
                let c = st
                    .compute(id)
                    .ok_or_else(|| ScriptError::new(format!("compute '{id}' does not exist")))?;
                if c.is_peratom() {
                    return self.peratom(interp, c);
                }
                let v = self.global(interp, c)?;
                let off = if c.has_scalar() && c.vector_len() > 0 {
                    1
                } else {
                    0
                };
                Ok(v[off..].to_vec())
            }
            RefKind::Fix => self
                .st
                .fix_values
                .borrow()
                .get(id)
                .cloned()
                .ok_or_else(|| ScriptError::new(format!("fix '{id}' has no global vector"))),
        }
    }

    fn atom_value(&mut self, _interp: &mut Interpreter, field: &str, atom_id: i64) -> Result<f64> {
        let d = self.d()?;
        let v = d
            .field(field)
            .ok_or_else(|| ScriptError::new(format!("unknown atom value '{field}'")))?;
        let i = d.p.index_of_id(atom_id as u64).ok_or_else(|| {
            ScriptError::new(format!(
                "{field}[{atom_id}]: there is no atom with ID {atom_id}"
            ))
        })?;
        Ok(v[i])
    }

    fn atom_vector(&mut self, _interp: &mut Interpreter, field: &str) -> Result<Vec<f64>> {
        self.d()?
            .field(field)
            .ok_or_else(|| ScriptError::new(format!("unknown per-atom value '{field}'")))
    }

    fn group_function(
        &mut self,
        _interp: &mut Interpreter,
        name: &str,
        args: &[&str],
    ) -> Result<f64> {
        self.group_value(name, args)
    }

    fn natoms_local(&mut self) -> usize {
        self.data.map_or(0, |d| d.n())
    }
}
