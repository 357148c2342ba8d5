//! Formulas and variable values: compiling and evaluating formulas, the text and value of
//! a variable, and the [`Env`] through which formulas reach the host.

use super::{parse_number, Host, Interpreter};
use crate::error::{Location, Result, ScriptError};
use crate::expr::{self, Env, Expr, ExprError, RefKind, Style, Value};
use crate::format;
use crate::variables::Var;

const MAX_VAR_NESTING: usize = 32;

impl Interpreter {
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
            Err(e) => Err(ScriptError::at(&at.shifted(e.column(formula)), e.msg)),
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
}

/// Message for an error inside a stored variable's formula.
fn in_var(name: &str, text: &str, e: &ExprError) -> String {
    format!(
        "in variable '{name}' = '{text}' at character {}: {}",
        e.column(text) + 1,
        e.msg
    )
}

/// Error for a formula given as a string.
fn formula_error(text: &str, e: ExprError) -> ScriptError {
    ScriptError::new(format!(
        "in formula '{text}' at character {}: {}",
        e.column(text) + 1,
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
