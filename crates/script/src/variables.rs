//! Storage of script variables and their LAMMPS styles.

use std::collections::HashMap;
use std::rc::Rc;

use crate::expr::Expr;

/// The style of a variable, as named in the `variable` command.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarStyle {
    /// `index`, `world` and `universe`: a list of strings walked by `next`.
    Index,
    /// `loop` and `uloop`: integers N1..N2 walked by `next`.
    Loop,
    /// `string`: one string.
    String,
    /// `getenv`: the value of an environment variable, read at each use.
    Getenv,
    /// `format`: an equal-style variable printed with a C format.
    Format,
    /// `equal`: a formula giving one number, evaluated at each use.
    Equal,
    /// `atom`: a formula giving one number per atom, evaluated at each use.
    Atom,
    /// `internal`: a number set directly.
    Internal,
}

impl VarStyle {
    /// The LAMMPS name of the style.
    pub fn name(self) -> &'static str {
        match self {
            VarStyle::Index => "index",
            VarStyle::Loop => "loop",
            VarStyle::String => "string",
            VarStyle::Getenv => "getenv",
            VarStyle::Format => "format",
            VarStyle::Equal => "equal",
            VarStyle::Atom => "atom",
            VarStyle::Internal => "internal",
        }
    }
}

/// One stored variable.
#[derive(Clone, Debug)]
pub(crate) enum Var {
    Index {
        values: Vec<String>,
        at: usize,
    },
    Loop {
        last: i64,
        at: i64,
        pad: usize,
    },
    String(String),
    Getenv(String),
    Format {
        var: String,
        fmt: String,
    },
    Formula {
        atom: bool,
        text: Rc<str>,
        cache: Option<Expr>,
    },
    Internal(f64),
}

impl Var {
    pub fn style(&self) -> VarStyle {
        match self {
            Var::Index { .. } => VarStyle::Index,
            Var::Loop { .. } => VarStyle::Loop,
            Var::String(_) => VarStyle::String,
            Var::Getenv(_) => VarStyle::Getenv,
            Var::Format { .. } => VarStyle::Format,
            Var::Formula { atom: false, .. } => VarStyle::Equal,
            Var::Formula { atom: true, .. } => VarStyle::Atom,
            Var::Internal(_) => VarStyle::Internal,
        }
    }

    /// Current text of a list-like or string variable (`None` for computed styles).
    pub fn plain_text(&self) -> Option<String> {
        match self {
            Var::Index { values, at } => values.get(*at).cloned(),
            Var::Loop { at, last, pad, .. } => {
                let w = if *pad > 0 { last.to_string().len() } else { 0 };
                Some(format!("{at:0w$}"))
            }
            Var::String(s) => Some(s.clone()),
            Var::Getenv(name) => Some(std::env::var(name).unwrap_or_default()),
            _ => None,
        }
    }

    /// Advance for `next`; returns false when the variable is exhausted.
    pub fn advance(&mut self) -> bool {
        match self {
            Var::Index { values, at } => {
                *at += 1;
                *at < values.len()
            }
            Var::Loop { at, last, .. } => {
                *at += 1;
                *at <= *last
            }
            _ => true,
        }
    }
}

/// The variable table.
#[derive(Debug, Default)]
pub(crate) struct Variables {
    pub map: HashMap<String, Var>,
}

/// Whether `name` is a legal variable name (letters, digits, underscores).
pub(crate) fn valid_name(name: &str) -> bool {
    !name.is_empty() && name.bytes().all(|c| c.is_ascii_alphanumeric() || c == b'_')
}
