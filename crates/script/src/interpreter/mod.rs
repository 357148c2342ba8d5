//! The interpreter: reads commands, runs the language-level ones itself and hands the rest
//! to a [`Host`].

mod command;
mod control;
mod eval;
mod host;
mod print;
mod run;
mod shell;
mod text;
mod variable;

use std::collections::HashMap;
use std::sync::Arc;

use crate::error::{Location, Result, ScriptError};
use crate::lexer::Source;
use crate::output::Output;
use crate::variables::{valid_name, Var, VarStyle, Variables};

pub use command::{parse_number, Command};
pub use host::Host;

/// How a script ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Exit {
    /// The input was read to its end.
    EndOfInput,
    /// A `quit` command, with its status.
    Quit(i32),
}

#[derive(Debug)]
struct Frame {
    src: Arc<Source>,
    cursor: usize,
    label: Option<(String, Location)>,
}

/// The LAMMPS-language interpreter: variables, output, the include stack and control flow.
#[derive(Debug)]
pub struct Interpreter {
    vars: Variables,
    out: Output,
    frames: Vec<Frame>,
    quit: Option<i32>,
    skip_jump: bool,
    eval_stack: Vec<String>,
    nesting: usize,
    rng: HashMap<u64, u64>,
    safe: bool,
}

impl Default for Interpreter {
    fn default() -> Self {
        Interpreter::new(Output::default())
    }
}

impl Interpreter {
    /// A new interpreter writing to `out` (default echo setting `log`, as LAMMPS).
    pub fn new(out: Output) -> Self {
        Interpreter {
            vars: Variables::default(),
            out,
            frames: Vec::new(),
            quit: None,
            skip_jump: false,
            eval_stack: Vec::new(),
            nesting: 0,
            rng: HashMap::new(),
            safe: false,
        }
    }

    /// Safe mode: no program runs (`shell` is refused, but for `shell mkdir` below the
    /// working directory) and `log` and `print ... file` write only below the working
    /// directory.
    pub fn set_safe(&mut self, on: bool) {
        self.safe = on;
    }

    /// Whether safe mode is on.
    pub fn safe(&self) -> bool {
        self.safe
    }

    /// In safe mode, an error at word `i` of `cmd` when `path` is outside the working
    /// directory.
    pub fn check_write(&self, cmd: &Command, i: usize, path: &str) -> Result<()> {
        match self.safe.then(|| crate::safe::outside_cwd(path)).flatten() {
            Some(why) => Err(cmd.error_at(i, format!("{}: --safe: {why}", cmd.name()))),
            None => Ok(()),
        }
    }

    /// Screen/log output, for the host's own lines (thermo output, warnings).
    pub fn output(&mut self) -> &mut Output {
        &mut self.out
    }

    /// Define an index variable from the command line (`-var NAME V1 V2 ...`). A later
    /// `variable NAME index ...` in the script is then ignored.
    pub fn set_index_variable(&mut self, name: &str, values: &[&str]) -> Result<()> {
        if !valid_name(name) {
            return Err(ScriptError::new(format!(
                "variable name '{name}' must have only letters, digits or underscores"
            )));
        }
        if values.is_empty() {
            return Err(ScriptError::new(format!(
                "-var {name}: needs at least one value"
            )));
        }
        self.vars.map.insert(
            name.to_string(),
            Var::Index {
                values: values.iter().map(|s| s.to_string()).collect(),
                at: 0,
            },
        );
        Ok(())
    }

    /// The style of variable `name`, if it exists.
    pub fn variable_style(&self, name: &str) -> Option<VarStyle> {
        self.vars.map.get(name).map(Var::style)
    }

    /// `Some(status)` once a `quit` command ran; a host running a loop (`run ... every`)
    /// checks this after each command string it executes and stops cleanly.
    pub fn quit_requested(&self) -> Option<i32> {
        self.quit
    }
}
