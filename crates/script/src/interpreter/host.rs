//! [`Host`]: what the program built on this crate supplies to the interpreter.

use super::{Command, Interpreter};
use crate::error::{Result, ScriptError};
use crate::expr::{RefKind, Style, Value};

/// What the program built on this crate provides: the commands that are not part of the
/// language, and the values formulas may refer to. Every callback except `execute` has a
/// default that reports the value as unavailable.
pub trait Host {
    /// Execute a command that is not a language command (lattice, region, fix, run, ...).
    /// Return [`Command::unknown`] or [`Command::unsupported`] for names you do not handle.
    fn execute(&mut self, interp: &mut Interpreter, cmd: &Command) -> Result<()>;

    /// The `clear` command: reset the simulation (variables are kept).
    fn clear(&mut self, _interp: &mut Interpreter) -> Result<()> {
        Ok(())
    }

    /// A thermo keyword (`step`, `dt`, `time`, `atoms`, `temp`, `lx`, `xlo`, ...).
    fn thermo(&mut self, _interp: &mut Interpreter, keyword: &str) -> Result<f64> {
        Err(ScriptError::new(format!(
            "thermo keyword '{keyword}' is not available here"
        )))
    }

    /// A compute reference: `c_ID` (`index` empty), `c_ID[i]` or `c_ID[i][j]` (1-based).
    /// In [`Style::Equal`] return a scalar (for a per-atom compute, `c_ID[i]` means the atom
    /// with ID i); in [`Style::Atom`] a per-atom compute gives [`Value::PerAtom`].
    fn compute(
        &mut self,
        _interp: &mut Interpreter,
        id: &str,
        _index: &[usize],
        _style: Style,
    ) -> Result<Value> {
        Err(ScriptError::new(format!("compute '{id}' does not exist")))
    }

    /// A fix reference `f_ID`, `f_ID[i]`, `f_ID[i][j]`; same rules as [`Host::compute`].
    fn fix(
        &mut self,
        _interp: &mut Interpreter,
        id: &str,
        _index: &[usize],
        _style: Style,
    ) -> Result<Value> {
        Err(ScriptError::new(format!("fix '{id}' does not exist")))
    }

    /// The whole global vector of a compute or fix, for `sum() min() max() ave() trap()
    /// slope()`.
    fn global_vector(
        &mut self,
        _interp: &mut Interpreter,
        kind: RefKind,
        id: &str,
    ) -> Result<Vec<f64>> {
        let k = if kind == RefKind::Compute {
            "compute"
        } else {
            "fix"
        };
        Err(ScriptError::new(format!("{k} '{id}' has no global vector")))
    }

    /// One atom's value, `x[12]` (field one of id mass type mol radius q x y z vx vy vz fx
    /// fy fz, or the SPH extensions rho e cv de drho).
    fn atom_value(&mut self, _interp: &mut Interpreter, field: &str, atom_id: i64) -> Result<f64> {
        Err(ScriptError::new(format!(
            "atom value {field}[{atom_id}] is not available here"
        )))
    }

    /// A per-atom field for atom-style formulas, one entry per local atom.
    fn atom_vector(&mut self, _interp: &mut Interpreter, field: &str) -> Result<Vec<f64>> {
        Err(ScriptError::new(format!(
            "per-atom value '{field}' is not available here"
        )))
    }

    /// A group function: `count(g)`, `mass(g)`, `xcm(g,x)`, `vcm(g,y)`, `bound(g,ymin)`,
    /// ... with its raw arguments (group ID first, optional region last).
    fn group_function(
        &mut self,
        _interp: &mut Interpreter,
        name: &str,
        _args: &[&str],
    ) -> Result<f64> {
        Err(ScriptError::new(format!(
            "group function {name}() is not available here"
        )))
    }

    /// Number of local atoms: the length of per-atom results.
    fn natoms_local(&mut self) -> usize {
        0
    }
}
