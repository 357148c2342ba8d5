//! The interpreter: reads commands, runs the language-level ones itself and hands the rest
//! to a [`Host`].

use std::collections::HashMap;
use std::path::Path;
use std::rc::Rc;
use std::sync::Arc;

use crate::error::{Location, Result, ScriptError};
use crate::expr::{self, Env, Expr, ExprError, RefKind, Style, Value};
use crate::format;
use crate::lexer::{self, Logical, Origin, Source, Word};
use crate::output::Output;
use crate::variables::{valid_name, Var, VarStyle, Variables};

/// A command ready to execute: its words after substitution, each with its location.
#[derive(Clone, Debug)]
pub struct Command {
    /// All words; `words[0]` is the command name.
    pub words: Vec<Word>,
    /// The command as written (continuations joined, before comment removal and
    /// substitution).
    pub text: String,
}

impl Command {
    /// The command name.
    pub fn name(&self) -> &str {
        &self.words[0].text
    }

    /// Location of the command name.
    pub fn loc(&self) -> &Location {
        &self.words[0].loc
    }

    /// The arguments (all words after the name).
    pub fn args(&self) -> &[Word] {
        &self.words[1..]
    }

    /// Argument `i` (0-based), or an error `NAME: missing argument N (WHAT)` at the end of
    /// the command.
    pub fn arg(&self, i: usize, what: &str) -> Result<&Word> {
        self.words.get(i + 1).ok_or_else(|| {
            let last = &self.words[self.words.len() - 1];
            let end = last
                .loc
                .shifted(last.text.chars().count() + 2 * last.quoted as usize);
            ScriptError::at(
                &end,
                format!("{}: missing argument {} ({what})", self.name(), i + 1),
            )
        })
    }

    /// Check that there are between `min` and `max` arguments.
    pub fn expect_args(&self, min: usize, max: usize) -> Result<()> {
        let n = self.args().len();
        if n >= min && n <= max {
            return Ok(());
        }
        let want = if min == max {
            format!("{min}")
        } else if max == usize::MAX {
            format!("at least {min}")
        } else {
            format!("{min} to {max}")
        };
        let loc = if n > max {
            &self.words[max + 1].loc
        } else {
            self.loc()
        };
        Err(ScriptError::at(
            loc,
            format!(
                "{}: expected {want} argument{}, found {n}",
                self.name(),
                if want == "1" { "" } else { "s" }
            ),
        ))
    }

    /// An error located at argument `i` (0-based; at the command name if out of range).
    pub fn error_at(&self, i: usize, message: impl Into<String>) -> ScriptError {
        let loc = self.words.get(i + 1).map_or(self.loc(), |w| &w.loc);
        ScriptError::at(loc, message)
    }

    /// Argument `i` as a number (plain number text, as LAMMPS' `numeric()`).
    pub fn f64_arg(&self, i: usize, what: &str) -> Result<f64> {
        let w = self.arg(i, what)?;
        parse_number(&w.text).ok_or_else(|| {
            ScriptError::at(
                &w.loc,
                format!(
                    "{}: expected a number for {what}, found '{}'",
                    self.name(),
                    w.text
                ),
            )
        })
    }

    /// Argument `i` as an integer.
    pub fn i64_arg(&self, i: usize, what: &str) -> Result<i64> {
        let w = self.arg(i, what)?;
        w.text.parse::<i64>().map_err(|_| {
            ScriptError::at(
                &w.loc,
                format!(
                    "{}: expected an integer for {what}, found '{}'",
                    self.name(),
                    w.text
                ),
            )
        })
    }

    /// `unknown command 'NAME'` at the command name.
    pub fn unknown(&self) -> ScriptError {
        ScriptError::unknown_command(self.name()).or_at(self.loc())
    }

    /// `valid LAMMPS command we do not support: NAME` at the command name.
    pub fn unsupported(&self) -> ScriptError {
        ScriptError::unsupported(self.name()).or_at(self.loc())
    }
}

/// Parse a number the way LAMMPS accepts numeric arguments (decimal with optional exponent).
pub fn parse_number(s: &str) -> Option<f64> {
    let t = s.trim();
    let ok = !t.is_empty()
        && t.bytes()
            .all(|c| c.is_ascii_digit() || matches!(c, b'.' | b'e' | b'E' | b'+' | b'-'));
    if ok {
        t.parse().ok()
    } else {
        None
    }
}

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

const MAX_NESTING: usize = 64;
const MAX_VAR_NESTING: usize = 32;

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

    /// Run the script file `path` (relative to the working directory).
    pub fn run_file(&mut self, path: &str, host: &mut dyn Host) -> Result<Exit> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| ScriptError::new(format!("cannot open input script '{path}': {e}")))?;
        self.run_str(path, &text, host)
    }

    /// Run a whole script given as text; `name` is used as its file name in messages.
    pub fn run_str(&mut self, name: &str, text: &str, host: &mut dyn Host) -> Result<Exit> {
        let r = self.run_source(Arc::new(Source::new(name, text)), host);
        self.out.flush();
        r?;
        Ok(self.quit.map_or(Exit::EndOfInput, Exit::Quit))
    }

    fn run_source(&mut self, src: Arc<Source>, host: &mut dyn Host) -> Result<()> {
        if self.frames.len() >= MAX_NESTING {
            return Err(ScriptError::new("include files nested too deeply"));
        }
        self.frames.push(Frame {
            src,
            cursor: 0,
            label: None,
        });
        let r = self.run_top(host);
        self.frames.pop();
        r
    }

    fn run_top(&mut self, host: &mut dyn Host) -> Result<()> {
        loop {
            if self.quit.is_some() {
                return Ok(());
            }
            let Some(frame) = self.frames.last_mut() else {
                return Ok(());
            };
            let Some(mut l) = lexer::next_logical(&frame.src, &mut frame.cursor) else {
                if let Some((label, loc)) = frame.label.take() {
                    return Err(ScriptError::at(
                        &loc,
                        format!("jump: label '{label}' not found in '{}'", frame.src.name),
                    ));
                }
                return Ok(());
            };
            if let Some((label, _)) = &frame.label {
                lexer::strip_comment(&mut l);
                if let Ok(w) = lexer::split_words(&l) {
                    if w.len() >= 2 && w[0].text == "label" && &w[1].text == label {
                        frame.label = None;
                    }
                }
                continue;
            }
            self.execute_logical(l, host)?;
        }
    }

    /// Execute one logical line: echo, comments, substitution, words, dispatch.
    fn execute_logical(&mut self, mut l: Logical, host: &mut dyn Host) -> Result<()> {
        let raw = l.text.clone();
        self.out.echo(&raw);
        lexer::strip_comment(&mut l);
        let (l, changed) = crate::substitute::substitute(self, &l, host)?;
        if changed {
            self.out.echo(&l.text);
        }
        let words = lexer::split_words(&l)?;
        if words.is_empty() {
            return Ok(());
        }
        let cmd = Command { words, text: raw };
        if self.nesting >= MAX_NESTING {
            return Err(ScriptError::at(cmd.loc(), "commands nested too deeply"));
        }
        self.nesting += 1;
        let r = self.dispatch(&cmd, host);
        self.nesting -= 1;
        r.map_err(|e| e.or_at(cmd.loc()))
    }

    /// Execute one command given as a string, as LAMMPS does for the strings of `if` and
    /// `run ... every`: comments, `$` substitution (now) and words are processed as for a
    /// script line. `at` is where the string starts in the input (for messages). After a
    /// `quit`, [`Interpreter::quit_requested`] is set and nothing else runs.
    pub fn execute_str(&mut self, text: &str, at: &Location, host: &mut dyn Host) -> Result<()> {
        if self.quit.is_some() {
            return Ok(());
        }
        let l = Logical::from_str(text, Origin::Derived(at.clone()));
        self.execute_logical(l, host)
    }

    /// Substitute `${name}`, `$x` and `$(expr)` in `text` now (for `fix print` strings and
    /// the like). Quoted parts are left alone, as in a script line.
    pub fn substitute(&mut self, text: &str, host: &mut dyn Host) -> Result<String> {
        let l = Logical::from_str(
            text,
            Origin::Source(Arc::new(Source::new("<string>", text))),
        );
        Ok(crate::substitute::substitute(self, &l, host)?.0.text)
    }

    /// Like [`Interpreter::substitute`], with error locations relative to `at`.
    pub fn substitute_at(
        &mut self,
        text: &str,
        at: &Location,
        host: &mut dyn Host,
    ) -> Result<String> {
        let l = Logical::from_str(text, Origin::Derived(at.clone()));
        Ok(crate::substitute::substitute(self, &l, host)?.0.text)
    }

    /// Parse a formula once, to evaluate it many times with [`Interpreter::eval_expr`] or
    /// [`Interpreter::eval_expr_atom`].
    pub fn compile(&self, formula: &str) -> Result<Expr> {
        expr::parse(formula).map_err(|e| formula_error(formula, e))
    }

    /// Evaluate a formula as equal style (one number).
    pub fn evaluate(&mut self, formula: &str, host: &mut dyn Host) -> Result<f64> {
        let e = self.compile(formula)?;
        self.eval_expr(&e, host)
    }

    /// Evaluate a formula written at `at` (errors point into it).
    pub fn evaluate_at(
        &mut self,
        formula: &str,
        at: &Location,
        host: &mut dyn Host,
    ) -> Result<f64> {
        match self.eval_immediate(formula, host) {
            Ok(x) => Ok(x),
            Err(e) => Err(ScriptError::at(
                &at.shifted(formula.get(..e.off).map_or(0, |p| p.chars().count())),
                e.msg,
            )),
        }
    }

    /// Evaluate a compiled formula as equal style.
    pub fn eval_expr(&mut self, e: &Expr, host: &mut dyn Host) -> Result<f64> {
        match self.eval_node(e, Style::Equal, host) {
            Ok(Value::Scalar(x)) => Ok(x),
            Ok(Value::PerAtom(_)) => Err(ScriptError::new(format!(
                "formula '{}' gives per-atom values where one number is needed",
                e.text()
            ))),
            Err(err) => Err(formula_error(e.text(), err)),
        }
    }

    /// Evaluate a compiled formula as atom style: one value per local atom (scalars are
    /// broadcast to [`Host::natoms_local`] entries).
    pub fn eval_expr_atom(&mut self, e: &Expr, host: &mut dyn Host) -> Result<Vec<f64>> {
        match self.eval_node(e, Style::Atom, host) {
            Ok(Value::Scalar(x)) => Ok(vec![x; host.natoms_local()]),
            Ok(Value::PerAtom(v)) => Ok(v),
            Err(err) => Err(formula_error(e.text(), err)),
        }
    }

    /// The value of an equal-style (or numeric) variable, as `v_name` gives it.
    pub fn equal_variable(&mut self, name: &str, host: &mut dyn Host) -> Result<f64> {
        match self.var_value(name, Style::Equal, host) {
            Ok(Value::Scalar(x)) => Ok(x),
            Ok(Value::PerAtom(_)) => Err(ScriptError::new(format!(
                "variable '{name}' is atom-style where an equal-style value is needed"
            ))),
            Err(m) => Err(ScriptError::new(m)),
        }
    }

    /// The values of an atom-style variable (its formula is parsed once and cached until it
    /// is redefined), one per local atom. An equal-style variable is broadcast.
    pub fn atom_variable(&mut self, name: &str, host: &mut dyn Host) -> Result<Vec<f64>> {
        match self.var_value(name, Style::Atom, host) {
            Ok(Value::Scalar(x)) => Ok(vec![x; host.natoms_local()]),
            Ok(Value::PerAtom(v)) => Ok(v),
            Err(m) => Err(ScriptError::new(m)),
        }
    }

    /// The text `${name}` would give (`None` if there is no such variable).
    pub fn variable_text(&mut self, name: &str, host: &mut dyn Host) -> Result<Option<String>> {
        if !self.vars.map.contains_key(name) {
            return Ok(None);
        }
        self.retrieve(name, host).map(Some)
    }

    // ----- internals -----

    pub(crate) fn eval_immediate(
        &mut self,
        text: &str,
        host: &mut dyn Host,
    ) -> Result<f64, ExprError> {
        let e = expr::parse(text)?;
        match self.eval_node(&e, Style::Equal, host)? {
            Value::Scalar(x) => Ok(x),
            Value::PerAtom(_) => Err(ExprError {
                msg: "per-atom values where one number is needed".into(),
                off: 0,
            }),
        }
    }

    fn eval_node(
        &mut self,
        e: &Expr,
        style: Style,
        host: &mut dyn Host,
    ) -> Result<Value, ExprError> {
        let root = e.root.clone();
        let mut env = EvalEnv {
            interp: self,
            host,
            style,
        };
        expr::eval(&root, &mut env)
    }

    /// Text of a variable for `${name}` substitution.
    pub(crate) fn retrieve(&mut self, name: &str, host: &mut dyn Host) -> Result<String> {
        let Some(v) = self.vars.map.get(name) else {
            return Err(ScriptError::new(format!(
                "substitution of undefined variable '{name}'"
            )));
        };
        if let Some(t) = v.plain_text() {
            return Ok(t);
        }
        match v.clone() {
            Var::Formula { atom: true, .. } => Err(ScriptError::new(format!(
                "cannot substitute atom-style variable '{name}' (use v_{name} in a formula)"
            ))),
            Var::Internal(x) => Ok(format::g15(x)),
            Var::Format { var, fmt } => {
                let x = self
                    .var_value(&var, Style::Equal, host)
                    .map_err(ScriptError::new)?;
                let Value::Scalar(x) = x else {
                    return Err(ScriptError::new(format!(
                        "format variable '{name}': '{var}' is not equal-style"
                    )));
                };
                format::format_f64(&fmt, x).map_err(ScriptError::new)
            }
            _ => {
                let x = self
                    .var_value(name, Style::Equal, host)
                    .map_err(ScriptError::new)?;
                match x {
                    Value::Scalar(x) => Ok(format::g15(x)),
                    Value::PerAtom(_) => Err(ScriptError::new(format!(
                        "cannot substitute per-atom variable '{name}'"
                    ))),
                }
            }
        }
    }

    /// Value of `v_name` in a formula of the given style.
    fn var_value(
        &mut self,
        name: &str,
        style: Style,
        host: &mut dyn Host,
    ) -> Result<Value, String> {
        let Some(v) = self.vars.map.get_mut(name) else {
            return Err(format!("undefined variable '{name}'"));
        };
        match v {
            Var::Internal(x) => Ok(Value::Scalar(*x)),
            Var::Formula { atom, text, cache } => {
                let atom = *atom;
                if atom && style == Style::Equal {
                    return Err(format!(
                        "atom-style variable '{name}' used where one number is needed"
                    ));
                }
                let text = text.clone();
                let e = match cache {
                    Some(e) => e.clone(),
                    None => {
                        let e = expr::parse(&text).map_err(|e| in_var(name, &text, &e))?;
                        *cache = Some(e.clone());
                        e
                    }
                };
                if self.eval_stack.iter().any(|n| n == name) {
                    let mut chain = self.eval_stack.clone();
                    chain.push(name.to_string());
                    let start = chain.iter().position(|n| n == name).unwrap_or(0);
                    return Err(format!(
                        "variable '{name}' refers to itself ({})",
                        chain[start..].join(" -> ")
                    ));
                }
                if self.eval_stack.len() >= MAX_VAR_NESTING {
                    return Err("variables nested too deeply".into());
                }
                self.eval_stack.push(name.to_string());
                let r = self.eval_node(&e, if atom { Style::Atom } else { Style::Equal }, host);
                self.eval_stack.pop();
                match r {
                    // LAMMPS passes an equal-style value through its %.15g text
                    Ok(Value::Scalar(x)) if !atom => {
                        Ok(Value::Scalar(format::g15(x).parse().unwrap_or(x)))
                    }
                    Ok(v) => Ok(v),
                    Err(e) => Err(in_var(name, &text, &e)),
                }
            }
            _ => {
                let t = self.retrieve(name, host).map_err(|e| e.message)?;
                match parse_number(&t) {
                    Some(x) => Ok(Value::Scalar(x)),
                    None => Err(format!("variable '{name}' has the non-numeric value '{t}'")),
                }
            }
        }
    }

    fn next_random(&mut self, seed: f64, normal: bool) -> f64 {
        let key = seed as u64;
        let state = self
            .rng
            .entry(key)
            .or_insert(key.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0xD1B5_4A32_D192_ED03);
        let mut uniform = || {
            // splitmix64
            *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = *state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64
        };
        if normal {
            let (u1, u2) = (uniform(), uniform());
            (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
        } else {
            uniform()
        }
    }

    fn dispatch(&mut self, cmd: &Command, host: &mut dyn Host) -> Result<()> {
        match cmd.name() {
            "variable" => self.cmd_variable(cmd),
            "next" => self.cmd_next(cmd),
            "print" => self.cmd_print(cmd, host),
            "if" => self.cmd_if(cmd, host),
            "include" => self.cmd_include(cmd, host),
            "jump" => self.cmd_jump(cmd),
            "label" => cmd.expect_args(1, 1),
            "shell" => self.cmd_shell(cmd),
            "quit" => {
                cmd.expect_args(0, 1)?;
                let status = if cmd.args().is_empty() {
                    0
                } else {
                    cmd.i64_arg(0, "exit status")? as i32
                };
                self.quit = Some(status);
                Ok(())
            }
            "log" => {
                cmd.expect_args(1, 2)?;
                let f = &cmd.words[1];
                if cmd.args().len() == 2 && cmd.words[2].text != "append" {
                    return Err(
                        cmd.error_at(1, "log: expected 'append' or nothing after the file name")
                    );
                }
                if f.text == "none" {
                    self.out.close_log();
                    return Ok(());
                }
                self.out
                    .open_log(Path::new(&f.text), cmd.args().len() == 2)
                    .map_err(|e| {
                        ScriptError::at(&f.loc, format!("cannot open log file '{}': {e}", f.text))
                    })
            }
            "echo" => {
                cmd.expect_args(1, 1)?;
                let (s, l) = match cmd.words[1].text.as_str() {
                    "none" => (false, false),
                    "screen" => (true, false),
                    "log" => (false, true),
                    "both" => (true, true),
                    other => {
                        return Err(cmd.error_at(
                            0,
                            format!("echo: expected none, screen, log or both, found '{other}'"),
                        ))
                    }
                };
                self.out.echo_screen = s;
                self.out.echo_log = l;
                Ok(())
            }
            "clear" => {
                cmd.expect_args(0, 0)?;
                host.clear(self)
            }
            _ => host.execute(self, cmd),
        }
    }

    fn cmd_variable(&mut self, cmd: &Command) -> Result<()> {
        if cmd.args().len() < 2 {
            return Err(ScriptError::at(
                cmd.loc(),
                "variable: expected a name and a style (variable NAME STYLE ARGS...)",
            ));
        }
        let name = cmd.words[1].text.clone();
        let style = cmd.words[2].text.as_str();
        if !valid_name(&name) {
            return Err(cmd.error_at(
                0,
                format!("variable name '{name}' must have only letters, digits or underscores"),
            ));
        }
        let nargs = cmd.args().len() - 2;
        let exists = self.vars.map.get(&name).map(Var::style);
        let exactly = |n: usize| -> Result<()> {
            if nargs == n {
                return Ok(());
            }
            let hint = if matches!(style, "equal" | "atom") && nargs > 1 {
                " (put a formula with spaces in quotes)"
            } else {
                ""
            };
            let loc = if nargs > n {
                &cmd.words[3 + n].loc
            } else {
                cmd.loc()
            };
            Err(ScriptError::at(
                loc,
                format!(
                    "variable {style}: expected {n} value{}, found {nargs}{hint}",
                    if n == 1 { "" } else { "s" }
                ),
            ))
        };
        let values: Vec<String> = cmd.words[3..].iter().map(|w| w.text.clone()).collect();
        let new = match style {
            "delete" => {
                exactly(0)?;
                self.vars.map.remove(&name);
                return Ok(());
            }
            "index" | "universe" | "world" => {
                if exists.is_some() {
                    return Ok(());
                }
                if nargs == 0 {
                    return Err(ScriptError::at(
                        cmd.loc(),
                        format!("variable {style}: expected at least 1 value, found 0"),
                    ));
                }
                if style == "world" && nargs != 1 {
                    return Err(cmd.error_at(3, "variable world: expected 1 value (one per partition; this program runs 1 partition)"));
                }
                Var::Index { values, at: 0 }
            }
            "loop" | "uloop" => {
                if exists.is_some() {
                    return Ok(());
                }
                let pad = values.last().is_some_and(|v| v == "pad");
                let nums = &values[..values.len() - pad as usize];
                if nums.is_empty() || nums.len() > 2 {
                    return Err(ScriptError::at(
                        cmd.loc(),
                        format!("variable {style}: expected N or N1 N2 (and optional pad)"),
                    ));
                }
                let mut ints = Vec::new();
                for (k, t) in nums.iter().enumerate() {
                    ints.push(t.parse::<i64>().map_err(|_| {
                        cmd.error_at(
                            2 + k,
                            format!("variable {style}: expected an integer, found '{t}'"),
                        )
                    })?);
                }
                let (first, last) = if ints.len() == 1 {
                    (1, ints[0])
                } else {
                    (ints[0], ints[1])
                };
                if last < first || (ints.len() == 1 && last < 1) {
                    return Err(
                        cmd.error_at(2, format!("variable {style}: empty loop {first}..{last}"))
                    );
                }
                Var::Loop {
                    last,
                    at: first,
                    pad: pad as usize,
                }
            }
            "string" | "getenv" | "equal" | "atom" | "internal" | "format" => {
                exactly(if style == "format" { 2 } else { 1 })?;
                let want = match style {
                    "string" => VarStyle::String,
                    "getenv" => VarStyle::Getenv,
                    "equal" => VarStyle::Equal,
                    "atom" => VarStyle::Atom,
                    "internal" => VarStyle::Internal,
                    _ => VarStyle::Format,
                };
                if let Some(old) = exists {
                    if old != want {
                        return Err(cmd.error_at(
                            0,
                            format!(
                                "cannot redefine {} variable '{name}' as {style} style",
                                old.name()
                            ),
                        ));
                    }
                }
                let v = values[0].clone();
                match want {
                    VarStyle::String => Var::String(v),
                    VarStyle::Getenv => Var::Getenv(v),
                    VarStyle::Equal | VarStyle::Atom => Var::Formula {
                        atom: want == VarStyle::Atom,
                        text: Rc::from(v.as_str()),
                        cache: None,
                    },
                    VarStyle::Internal => Var::Internal(parse_number(&v).ok_or_else(|| {
                        cmd.error_at(
                            2,
                            format!("variable internal: expected a number, found '{v}'"),
                        )
                    })?),
                    _ => {
                        let fmt = values[1].clone();
                        format::format_f64(&fmt, 0.0).map_err(|m| cmd.error_at(3, m))?;
                        Var::Format { var: v, fmt }
                    }
                }
            }
            "file" | "atomfile" | "python" | "timer" | "vector" => {
                return Err(cmd.error_at(
                    1,
                    format!("valid LAMMPS command we do not support: variable {style}"),
                ))
            }
            other => {
                return Err(cmd.error_at(1, format!("unknown variable style '{other}'")));
            }
        };
        self.vars.map.insert(name, new);
        Ok(())
    }

    fn cmd_next(&mut self, cmd: &Command) -> Result<()> {
        cmd.expect_args(1, usize::MAX)?;
        for (k, w) in cmd.args().iter().enumerate() {
            match self.vars.map.get(&w.text).map(Var::style) {
                None => return Err(cmd.error_at(k, format!("next: undefined variable '{}'", w.text))),
                Some(VarStyle::Index | VarStyle::Loop) => {}
                Some(s) => {
                    return Err(cmd.error_at(
                        k,
                        format!("next: variable '{}' is {} style (only index and loop variables can advance)", w.text, s.name()),
                    ))
                }
            }
        }
        let mut exhausted = false;
        for w in cmd.args() {
            if let Some(v) = self.vars.map.get_mut(&w.text) {
                if !v.advance() {
                    exhausted = true;
                }
            }
        }
        if exhausted {
            for w in cmd.args() {
                self.vars.map.remove(&w.text);
            }
            self.skip_jump = true;
        }
        Ok(())
    }

    fn cmd_print(&mut self, cmd: &Command, host: &mut dyn Host) -> Result<()> {
        cmd.expect_args(1, usize::MAX)?;
        let w = &cmd.words[1];
        let text = self.substitute_at(&w.text, &w.content_loc, host)?;
        let mut screen = true;
        let mut file: Option<(String, bool)> = None;
        let mut i = 1;
        while i < cmd.args().len() {
            let key = cmd.args()[i].text.as_str();
            let val = cmd.arg(i + 1, "value of the keyword")?.text.clone();
            match key {
                "file" | "append" => file = Some((val, key == "append")),
                "screen" | "universe" => {
                    let b = match val.as_str() {
                        "yes" => true,
                        "no" => false,
                        _ => return Err(cmd.error_at(i + 1, format!("print: expected yes or no after '{key}', found '{val}'"))),
                    };
                    if key == "screen" {
                        screen = b;
                    }
                }
                _ => return Err(cmd.error_at(i, format!("print: unknown keyword '{key}' (expected file, append, screen or universe)"))),
            }
            i += 2;
        }
        if screen {
            self.out.message(&text);
        }
        if let Some((path, append)) = file {
            use std::io::Write;
            let r = std::fs::OpenOptions::new()
                .create(true)
                .write(true)
                .append(append)
                .truncate(!append)
                .open(&path)
                .and_then(|mut f| writeln!(f, "{text}"));
            r.map_err(|e| cmd.error_at(1, format!("print: cannot write '{path}': {e}")))?;
        }
        Ok(())
    }

    fn cmd_if(&mut self, cmd: &Command, host: &mut dyn Host) -> Result<()> {
        let a = cmd.args();
        if a.is_empty() {
            return Err(ScriptError::at(
                cmd.loc(),
                "if: expected a condition (if COND then CMD ...)",
            ));
        }
        if a.len() < 2 || a[1].text != "then" {
            let loc = a.get(1).map_or_else(
                || {
                    a[0].loc
                        .shifted(a[0].text.chars().count() + 2 * a[0].quoted as usize)
                },
                |w| w.loc.clone(),
            );
            return Err(ScriptError::at(
                &loc,
                "if: expected 'then' after the condition",
            ));
        }
        // branches: (condition word or None for else, commands)
        let mut branches: Vec<(Option<&Word>, Vec<&Word>)> = vec![(Some(&a[0]), Vec::new())];
        let mut i = 2;
        while i < a.len() {
            match a[i].text.as_str() {
                "elif" => {
                    let Some(c) = a.get(i + 1) else {
                        return Err(ScriptError::at(&a[i].loc, "if: 'elif' needs a condition"));
                    };
                    branches.push((Some(c), Vec::new()));
                    i += 2;
                }
                "else" => {
                    if branches.last().is_some_and(|b| b.0.is_none()) {
                        return Err(ScriptError::at(&a[i].loc, "if: a second 'else'"));
                    }
                    branches.push((None, Vec::new()));
                    i += 1;
                }
                _ => {
                    if let Some(b) = branches.last_mut() {
                        b.1.push(&a[i]);
                    }
                    i += 1;
                }
            }
        }
        for (cond, cmds) in branches {
            let take = match cond {
                None => true,
                Some(c) => {
                    let text = self.substitute_at(&c.text, &c.content_loc, host)?;
                    expr::eval_boolean(&text).map_err(|e| {
                        let col = if text == c.text {
                            text.get(..e.off).map_or(0, |p| p.chars().count())
                        } else {
                            0
                        };
                        ScriptError::at(&c.content_loc.shifted(col), format!("if: {}", e.msg))
                    })?
                }
            };
            if take {
                for w in cmds {
                    self.execute_str(&w.text, &w.content_loc, host)?;
                    if self.quit.is_some() {
                        break;
                    }
                }
                return Ok(());
            }
        }
        Ok(())
    }

    fn cmd_include(&mut self, cmd: &Command, host: &mut dyn Host) -> Result<()> {
        cmd.expect_args(1, 1)?;
        let w = &cmd.words[1];
        let text = std::fs::read_to_string(&w.text).map_err(|e| {
            ScriptError::at(
                &w.loc,
                format!("include: cannot open file '{}': {e}", w.text),
            )
        })?;
        self.run_source(Arc::new(Source::new(&w.text, &text)), host)
    }

    fn cmd_jump(&mut self, cmd: &Command) -> Result<()> {
        cmd.expect_args(1, 2)?;
        if self.skip_jump {
            self.skip_jump = false;
            return Ok(());
        }
        let target = &cmd.words[1];
        let label = cmd.words.get(2).map(|w| (w.text.clone(), w.loc.clone()));
        let Some(frame) = self.frames.last_mut() else {
            return Err(ScriptError::at(
                cmd.loc(),
                "jump: no input file is being read",
            ));
        };
        if target.text != "SELF" && target.text != *frame.src.name {
            let text = std::fs::read_to_string(&target.text).map_err(|e| {
                ScriptError::at(
                    &target.loc,
                    format!("jump: cannot open file '{}': {e}", target.text),
                )
            })?;
            frame.src = Arc::new(Source::new(&target.text, &text));
        }
        frame.cursor = 0;
        frame.label = label;
        Ok(())
    }

    fn cmd_shell(&mut self, cmd: &Command) -> Result<()> {
        cmd.expect_args(1, usize::MAX)?;
        let a: Vec<&str> = cmd.args().iter().map(|w| w.text.as_str()).collect();
        let rest = &a[1..];
        let warn = |out: &mut Output, what: String| out.warning(&what);
        match a[0] {
            "cd" => {
                if rest.len() != 1 {
                    return Err(cmd.error_at(0, "shell cd: expected one directory"));
                }
                if let Err(e) = std::env::set_current_dir(rest[0]) {
                    warn(&mut self.out, format!("shell cd {}: {e}", rest[0]));
                }
            }
            "mkdir" => {
                for d in rest {
                    if let Err(e) = std::fs::create_dir_all(d) {
                        warn(&mut self.out, format!("shell mkdir {d}: {e}"));
                    }
                }
            }
            "rm" => {
                for f in rest {
                    if let Err(e) = std::fs::remove_file(f) {
                        warn(&mut self.out, format!("shell rm {f}: {e}"));
                    }
                }
            }
            "rmdir" => {
                for d in rest {
                    if let Err(e) = std::fs::remove_dir_all(d) {
                        warn(&mut self.out, format!("shell rmdir {d}: {e}"));
                    }
                }
            }
            "mv" => {
                if rest.len() != 2 {
                    return Err(cmd.error_at(0, "shell mv: expected an old and a new name"));
                }
                if let Err(e) = std::fs::rename(rest[0], rest[1]) {
                    warn(
                        &mut self.out,
                        format!("shell mv {} {}: {e}", rest[0], rest[1]),
                    );
                }
            }
            "putenv" => {
                for (k, kv) in rest.iter().enumerate() {
                    match kv.split_once('=') {
                        Some((key, val)) if !key.is_empty() => std::env::set_var(key, val),
                        _ => {
                            return Err(cmd.error_at(
                                k + 1,
                                format!("shell putenv: expected NAME=VALUE, found '{kv}'"),
                            ))
                        }
                    }
                }
            }
            _ => {
                let line = a.join(" ");
                self.out.flush();
                match std::process::Command::new("sh")
                    .arg("-c")
                    .arg(&line)
                    .status()
                {
                    Ok(s) if s.success() => {}
                    Ok(s) => warn(
                        &mut self.out,
                        format!(
                            "shell command '{line}' returned with non-zero status {}",
                            s.code().unwrap_or(-1)
                        ),
                    ),
                    Err(e) => warn(
                        &mut self.out,
                        format!("shell command '{line}' could not run: {e}"),
                    ),
                }
            }
        }
        Ok(())
    }
}

/// Message for an error inside a stored variable's formula.
fn in_var(name: &str, text: &str, e: &ExprError) -> String {
    format!(
        "in variable '{name}' = '{text}' at character {}: {}",
        text.get(..e.off).map_or(0, |p| p.chars().count()) + 1,
        e.msg
    )
}

/// Error for a formula given as a string.
fn formula_error(text: &str, e: ExprError) -> ScriptError {
    ScriptError::new(format!(
        "in formula '{text}' at character {}: {}",
        text.get(..e.off).map_or(0, |p| p.chars().count()) + 1,
        e.msg
    ))
}

struct EvalEnv<'a> {
    interp: &'a mut Interpreter,
    host: &'a mut dyn Host,
    style: Style,
}

impl Env for EvalEnv<'_> {
    fn style(&self) -> Style {
        self.style
    }
    fn natoms(&mut self) -> usize {
        self.host.natoms_local()
    }
    fn thermo(&mut self, name: &str) -> Result<f64, String> {
        self.host.thermo(self.interp, name).map_err(|e| e.message)
    }
    fn var(&mut self, name: &str) -> Result<Value, String> {
        self.interp.var_value(name, self.style, self.host)
    }
    fn has_var(&self, name: &str) -> bool {
        self.interp.vars.map.contains_key(name)
    }
    fn reference(&mut self, kind: RefKind, id: &str, idx: &[usize]) -> Result<Value, String> {
        match kind {
            RefKind::Compute => self.host.compute(self.interp, id, idx, self.style),
            RefKind::Fix => self.host.fix(self.interp, id, idx, self.style),
        }
        .map_err(|e| e.message)
    }
    fn atom_value(&mut self, field: &str, id: i64) -> Result<f64, String> {
        self.host
            .atom_value(self.interp, field, id)
            .map_err(|e| e.message)
    }
    fn atom_vector(&mut self, field: &str) -> Result<Vec<f64>, String> {
        self.host
            .atom_vector(self.interp, field)
            .map_err(|e| e.message)
    }
    fn group(&mut self, name: &str, args: &[&str]) -> Result<f64, String> {
        self.host
            .group_function(self.interp, name, args)
            .map_err(|e| e.message)
    }
    fn global_vector(&mut self, kind: RefKind, id: &str) -> Result<Vec<f64>, String> {
        self.host
            .global_vector(self.interp, kind, id)
            .map_err(|e| e.message)
    }
    fn random(&mut self, seed: f64, normal: bool) -> Result<f64, String> {
        Ok(self.interp.next_random(seed, normal))
    }
}
