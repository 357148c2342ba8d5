//! Formulas of equal- and atom-style variables: a hand-written precedence-climbing parser
//! into a small tree, and an evaluator over scalars or per-atom arrays.
//!
//! Precedence (LAMMPS, lowest first): `||` `|^`; `&&`; `==` `!=`; `<` `<=` `>` `>=`;
//! `+` `-`; `*` `/` `%`; `^`; unary `-` and `!` (so `-2^2` is 4). All binary operators,
//! `^` included, group left to right. Comparisons and logic give 1 or 0.

mod boolean;
mod eval;
mod functions;
mod parse;

use std::rc::Rc;

pub(crate) use boolean::eval_boolean;
pub(crate) use eval::{eval, Env};
pub(crate) use parse::parse;

/// A value in a formula: one number, or one number per local atom.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A single number.
    Scalar(f64),
    /// One number per atom, in the host's local atom order.
    PerAtom(Vec<f64>),
}

/// Whether a formula is evaluated once (equal style) or per atom (atom style).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// One number (equal-style variables, `$()`, `v_name` in thermo output).
    Equal,
    /// One number per atom (atom-style variables).
    Atom,
}

/// A formula error: a message and the byte offset in the formula where it went wrong.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct ExprError {
    pub msg: String,
    pub off: usize,
}

impl ExprError {
    /// Characters of `text` before the error (0 if the offset does not fall in `text`).
    pub(crate) fn column(&self, text: &str) -> usize {
        text.get(..self.off).map_or(0, |p| p.chars().count())
    }
}

fn err<T>(off: usize, msg: impl Into<String>) -> Result<T, ExprError> {
    Err(ExprError {
        msg: msg.into(),
        off,
    })
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Op {
    Or,
    Xor,
    And,
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
    Add,
    Sub,
    Mul,
    Div,
    Mod,
    Pow,
}

impl Op {
    fn prec(self) -> u8 {
        match self {
            Op::Or | Op::Xor => 1,
            Op::And => 2,
            Op::Eq | Op::Ne => 3,
            Op::Lt | Op::Le | Op::Gt | Op::Ge => 4,
            Op::Add | Op::Sub => 5,
            Op::Mul | Op::Div | Op::Mod => 6,
            Op::Pow => 7,
        }
    }
}

/// Kind of a `c_`/`f_` reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RefKind {
    /// `c_ID`: a compute.
    Compute,
    /// `f_ID`: a fix.
    Fix,
}

#[derive(Clone, Debug)]
pub(crate) enum Node {
    Num(f64),
    Neg(Box<Node>),
    Not(Box<Node>),
    Bin(Op, Box<Node>, Box<Node>, usize),
    /// math function, evaluated arguments
    Call(&'static str, Vec<Node>, usize),
    /// group function with raw word arguments
    Group(String, Vec<String>, usize),
    /// sum()/min()/max()/ave()/trap()/slope() of a global vector
    Reduce(&'static str, RefKind, String, usize),
    /// bare name: constant, thermo keyword, atom vector or (extension) variable
    Name(String, usize),
    /// atom value such as `x[12]`
    AtomValue(String, Box<Node>, usize),
    /// `v_name`
    Var(String, usize),
    /// `c_ID`, `c_ID[i]`, `f_ID[i][j]`
    Ref(RefKind, String, Vec<Node>, usize),
}

/// A parsed formula, ready to be evaluated many times (see
/// [`Interpreter::eval_expr`](crate::Interpreter::eval_expr)).
#[derive(Clone, Debug)]
pub struct Expr {
    pub(crate) text: Rc<str>,
    pub(crate) root: Rc<Node>,
}

impl Expr {
    /// The formula text.
    pub fn text(&self) -> &str {
        &self.text
    }
}

/// Deepest nesting of a formula or an `if` condition: the parsers recurse, so this keeps
/// hostile input off the stack limit.
const MAX_DEPTH: usize = 100;
