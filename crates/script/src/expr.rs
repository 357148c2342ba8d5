//! Formulas of equal- and atom-style variables: a hand-written precedence-climbing parser
//! into a small tree, and an evaluator over scalars or per-atom arrays.
//!
//! Precedence (LAMMPS, lowest first): `||` `|^`; `&&`; `==` `!=`; `<` `<=` `>` `>=`;
//! `+` `-`; `*` `/` `%`; `^`; unary `-` and `!` (so `-2^2` is 4). All binary operators,
//! `^` included, group left to right. Comparisons and logic give 1 or 0.

use std::rc::Rc;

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

const MATH1: &[&str] = &[
    "sqrt", "exp", "ln", "log", "abs", "sin", "cos", "tan", "asin", "acos", "atan", "ceil",
    "floor", "round", "sign",
];
const MATH2: &[&str] = &["atan2", "min", "max", "stagger"];
const MATH3: &[&str] = &["ternary", "random", "normal", "logfreq", "stride"];
const GROUP_FNS: &[(&str, usize, usize)] = &[
    ("count", 1, 2),
    ("mass", 1, 2),
    ("charge", 1, 2),
    ("xcm", 2, 3),
    ("vcm", 2, 3),
    ("fcm", 2, 3),
    ("bound", 2, 3),
    ("gyration", 1, 2),
    ("ke", 1, 2),
    ("angmom", 2, 3),
    ("torque", 2, 3),
    ("inertia", 2, 3),
    ("omega", 2, 3),
];
const REDUCE_FNS: &[&str] = &["sum", "min", "max", "ave", "trap", "slope"];

/// Thermo keywords of LAMMPS: a bare word with one of these names is asked from the host.
pub(crate) const THERMO_KEYWORDS: &[&str] = &[
    "step",
    "elapsed",
    "elaplong",
    "dt",
    "time",
    "cpu",
    "tpcpu",
    "spcpu",
    "cpuremain",
    "part",
    "timeremain",
    "atoms",
    "temp",
    "press",
    "pe",
    "ke",
    "etotal",
    "enthalpy",
    "evdwl",
    "ecoul",
    "epair",
    "ebond",
    "eangle",
    "edihed",
    "eimp",
    "emol",
    "elong",
    "etail",
    "vol",
    "density",
    "lx",
    "ly",
    "lz",
    "xlo",
    "xhi",
    "ylo",
    "yhi",
    "zlo",
    "zhi",
    "xy",
    "xz",
    "yz",
    "xlat",
    "ylat",
    "zlat",
    "bonds",
    "angles",
    "dihedrals",
    "impropers",
    "pxx",
    "pyy",
    "pzz",
    "pxy",
    "pxz",
    "pyz",
    "fmax",
    "fnorm",
    "nbuild",
    "ndanger",
    "cella",
    "cellb",
    "cellc",
    "cellalpha",
    "cellbeta",
    "cellgamma",
];

/// Per-atom quantities usable as `x` (atom style) or `x[ID]` (both styles). The last five are
/// SPH extensions (`rho`, `e`, `cv`, `de`, `drho`).
pub(crate) const ATOM_VECTORS: &[&str] = &[
    "id", "mass", "type", "mol", "radius", "q", "x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz",
    "rho", "e", "cv", "de", "drho",
];

const MAX_DEPTH: usize = 100;

struct Parser<'a> {
    s: &'a str,
    b: &'a [u8],
    i: usize,
    depth: usize,
}

/// Parse a formula.
pub(crate) fn parse(text: &str) -> Result<Expr, ExprError> {
    let mut p = Parser {
        s: text,
        b: text.as_bytes(),
        i: 0,
        depth: 0,
    };
    p.ws();
    if p.i >= p.b.len() {
        return err(0, "empty formula");
    }
    if let Some(k) = text.find('$') {
        return err(
            k,
            "'$' substitution cannot happen inside a formula (it was quoted at definition, or \
             nested in $(...)); use v_name instead",
        );
    }
    let root = p.expr(0)?;
    p.ws();
    if p.i < p.b.len() {
        return match p.b[p.i] {
            b')' => err(p.i, "unbalanced parentheses: ')' without '('"),
            _ => err(p.i, format!("unexpected '{}' in formula", p.peek_char())),
        };
    }
    Ok(Expr {
        text: Rc::from(text),
        root: Rc::new(root),
    })
}

fn is_word(c: u8) -> bool {
    c.is_ascii_alphanumeric() || c == b'_'
}

impl Parser<'_> {
    fn ws(&mut self) {
        while self.i < self.b.len() && self.b[self.i].is_ascii_whitespace() {
            self.i += 1;
        }
    }

    fn peek_char(&self) -> char {
        self.s
            .get(self.i..)
            .and_then(|r| r.chars().next())
            .unwrap_or(' ')
    }

    fn eat(&mut self, t: &str) -> bool {
        if self.s.as_bytes()[self.i..].starts_with(t.as_bytes()) {
            self.i += t.len();
            true
        } else {
            false
        }
    }

    fn binop(&mut self) -> Option<(Op, usize)> {
        self.ws();
        let at = self.i;
        let ops: [(&str, Op); 15] = [
            ("||", Op::Or),
            ("|^", Op::Xor),
            ("&&", Op::And),
            ("==", Op::Eq),
            ("!=", Op::Ne),
            ("<=", Op::Le),
            (">=", Op::Ge),
            ("<", Op::Lt),
            (">", Op::Gt),
            ("+", Op::Add),
            ("-", Op::Sub),
            ("*", Op::Mul),
            ("/", Op::Div),
            ("%", Op::Mod),
            ("^", Op::Pow),
        ];
        for (t, op) in ops {
            if self.s.as_bytes()[self.i..].starts_with(t.as_bytes()) {
                return Some((op, at));
            }
        }
        None
    }

    fn expr(&mut self, min: u8) -> Result<Node, ExprError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return err(self.i, "formula nested too deeply");
        }
        let mut lhs = self.unary()?;
        while let Some((op, at)) = self.binop() {
            if op.prec() < min {
                break;
            }
            let len = if matches!(
                op,
                Op::Or | Op::Xor | Op::And | Op::Eq | Op::Ne | Op::Le | Op::Ge
            ) {
                2
            } else {
                1
            };
            self.i += len;
            let rhs = self.expr(op.prec() + 1)?;
            lhs = Node::Bin(op, Box::new(lhs), Box::new(rhs), at);
        }
        self.depth -= 1;
        Ok(lhs)
    }

    fn unary(&mut self) -> Result<Node, ExprError> {
        self.ws();
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return err(self.i, "formula nested too deeply");
        }
        let n = if self.eat("-") {
            Node::Neg(Box::new(self.unary()?))
        } else if self.b.get(self.i) == Some(&b'!') && self.b.get(self.i + 1) != Some(&b'=') {
            self.i += 1;
            Node::Not(Box::new(self.unary()?))
        } else if self.eat("+") {
            self.unary()?
        } else {
            self.primary()?
        };
        self.depth -= 1;
        Ok(n)
    }

    fn number(&mut self) -> Result<Node, ExprError> {
        let start = self.i;
        let b = self.b;
        let mut i = self.i;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        if i < b.len() && b[i] == b'.' {
            i += 1;
            while i < b.len() && b[i].is_ascii_digit() {
                i += 1;
            }
        }
        if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
            let mut j = i + 1;
            if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
                j += 1;
            }
            if j < b.len() && b[j].is_ascii_digit() {
                while j < b.len() && b[j].is_ascii_digit() {
                    j += 1;
                }
                i = j;
            }
        }
        // a number must not run into letters, digits or dots
        if i < b.len() && (is_word(b[i]) || b[i] == b'.') {
            let mut j = i;
            while j < b.len() && (is_word(b[j]) || b[j] == b'.') {
                j += 1;
            }
            return err(start, format!("invalid number '{}'", &self.s[start..j]));
        }
        let t = &self.s[start..i];
        match t.parse::<f64>() {
            Ok(v) if t != "." => {
                self.i = i;
                Ok(Node::Num(v))
            }
            _ => err(start, format!("invalid number '{t}'")),
        }
    }

    fn ident(&mut self) -> String {
        let start = self.i;
        while self.i < self.b.len() && is_word(self.b[self.i]) {
            self.i += 1;
        }
        self.s[start..self.i].to_string()
    }

    /// `[expr]` indices after a name.
    fn brackets(&mut self, max: usize) -> Result<Vec<Node>, ExprError> {
        let mut idx = Vec::new();
        while self.b.get(self.i) == Some(&b'[') {
            let open = self.i;
            if idx.len() == max {
                return err(open, "too many [] indices");
            }
            self.i += 1;
            let e = self.expr(0)?;
            self.ws();
            if self.b.get(self.i) != Some(&b']') {
                return err(open, "unbalanced brackets: '[' without ']'");
            }
            self.i += 1;
            idx.push(e);
        }
        Ok(idx)
    }

    /// Raw comma-separated arguments up to the matching ')', for group/reduce functions.
    fn raw_args(&mut self, open: usize) -> Result<Vec<String>, ExprError> {
        let mut depth = 0usize;
        let mut args = Vec::new();
        let mut start = self.i;
        while self.i < self.b.len() {
            match self.b[self.i] {
                b'(' => depth += 1,
                b')' if depth == 0 => {
                    args.push(self.s[start..self.i].trim().to_string());
                    self.i += 1;
                    return Ok(args);
                }
                b')' => depth -= 1,
                b',' if depth == 0 => {
                    args.push(self.s[start..self.i].trim().to_string());
                    start = self.i + 1;
                }
                _ => {}
            }
            self.i += 1;
        }
        err(open, "unbalanced parentheses: '(' without ')'")
    }

    fn primary(&mut self) -> Result<Node, ExprError> {
        self.ws();
        let start = self.i;
        let Some(&c) = self.b.get(self.i) else {
            return err(self.i, "formula ends where a value was expected");
        };
        if c.is_ascii_digit() || c == b'.' {
            return self.number();
        }
        if c == b'(' {
            self.i += 1;
            let e = self.expr(0)?;
            self.ws();
            if self.b.get(self.i) != Some(&b')') {
                return err(start, "unbalanced parentheses: '(' without ')'");
            }
            self.i += 1;
            return Ok(e);
        }
        if !is_word(c) {
            return match c {
                b')' => err(start, "unexpected ')' where a value was expected"),
                _ => err(
                    start,
                    format!(
                        "unexpected '{}' where a value was expected",
                        self.peek_char()
                    ),
                ),
            };
        }
        let name = self.ident();
        // references
        for (prefix, kind) in [
            ("c_", Some(RefKind::Compute)),
            ("f_", Some(RefKind::Fix)),
            ("v_", None),
        ] {
            if let Some(id) = name.strip_prefix(prefix) {
                if id.is_empty() {
                    return err(start, format!("'{prefix}' must be followed by a name"));
                }
                let idx = self.brackets(2)?;
                return Ok(match kind {
                    Some(k) => Node::Ref(k, id.to_string(), idx, start),
                    None if idx.is_empty() => Node::Var(id.to_string(), start),
                    None => {
                        return err(start, "vector-style variables v_name[i] are not supported")
                    }
                });
            }
        }
        self.ws();
        if self.b.get(self.i) == Some(&b'(') {
            let open = self.i;
            self.i += 1;
            return self.call(name, start, open);
        }
        if self.b.get(self.i) == Some(&b'[') {
            let open = self.i;
            self.i += 1;
            let e = self.expr(0)?;
            self.ws();
            if self.b.get(self.i) != Some(&b']') {
                return err(open, "unbalanced brackets: '[' without ']'");
            }
            self.i += 1;
            return Ok(Node::AtomValue(name, Box::new(e), start));
        }
        Ok(Node::Name(name, start))
    }

    fn call(&mut self, name: String, start: usize, open: usize) -> Result<Node, ExprError> {
        if let Some(&(_, lo, hi)) = GROUP_FNS.iter().find(|(n, _, _)| *n == name) {
            let args = self.raw_args(open)?;
            if args.len() < lo || args.len() > hi {
                let want = if lo == hi {
                    format!("{lo}")
                } else {
                    format!("{lo} or {hi}")
                };
                return err(
                    start,
                    format!("{name}() takes {want} arguments, got {}", args.len()),
                );
            }
            if args.iter().any(String::is_empty) {
                return err(start, format!("{name}(): empty argument"));
            }
            return Ok(Node::Group(name, args, start));
        }
        if let Some(&f) = REDUCE_FNS.iter().find(|n| **n == name) {
            // one argument that is a c_/f_ reference: reduction of a global vector
            let save = self.i;
            let args = self.raw_args(open)?;
            if args.len() == 1 {
                let a = &args[0];
                let kind = if a.starts_with("c_") {
                    Some(RefKind::Compute)
                } else if a.starts_with("f_") {
                    Some(RefKind::Fix)
                } else {
                    None
                };
                if let Some(k) = kind {
                    let id = &a[2..];
                    if id.is_empty() || !id.bytes().all(is_word) {
                        return err(start, format!("{f}(): bad reference '{a}'"));
                    }
                    return Ok(Node::Reduce(f, k, id.to_string(), start));
                }
            }
            if f != "min" && f != "max" {
                return err(
                    start,
                    format!("{f}() takes one c_ID or f_ID argument (a global vector)"),
                );
            }
            self.i = save;
        }
        let (fname, arity) = if let Some(f) = MATH1.iter().find(|n| **n == name) {
            (*f, 1)
        } else if let Some(f) = MATH2.iter().find(|n| **n == name) {
            (*f, 2)
        } else if let Some(f) = MATH3.iter().find(|n| **n == name) {
            (*f, 3)
        } else {
            return err(start, format!("unknown function '{name}()'"));
        };
        let mut args = Vec::new();
        self.ws();
        if self.b.get(self.i) == Some(&b')') {
            self.i += 1;
        } else {
            loop {
                args.push(self.expr(0)?);
                self.ws();
                match self.b.get(self.i) {
                    Some(b',') => self.i += 1,
                    Some(b')') => {
                        self.i += 1;
                        break;
                    }
                    _ => return err(open, "unbalanced parentheses: '(' without ')'"),
                }
            }
        }
        if args.len() != arity {
            return err(
                start,
                format!(
                    "{fname}() takes {arity} argument{}, got {}",
                    if arity == 1 { "" } else { "s" },
                    args.len()
                ),
            );
        }
        Ok(Node::Call(fname, args, start))
    }
}

/// What the evaluator needs from the outside world. Errors are plain messages; the evaluator
/// adds the position.
pub(crate) trait Env {
    fn style(&self) -> Style;
    fn natoms(&mut self) -> usize;
    fn thermo(&mut self, name: &str) -> Result<f64, String>;
    fn var(&mut self, name: &str) -> Result<Value, String>;
    fn has_var(&self, name: &str) -> bool;
    fn reference(&mut self, kind: RefKind, id: &str, idx: &[usize]) -> Result<Value, String>;
    fn atom_value(&mut self, field: &str, id: i64) -> Result<f64, String>;
    fn atom_vector(&mut self, field: &str) -> Result<Vec<f64>, String>;
    fn group(&mut self, name: &str, args: &[&str]) -> Result<f64, String>;
    fn global_vector(&mut self, kind: RefKind, id: &str) -> Result<Vec<f64>, String>;
    fn random(&mut self, seed: f64, normal: bool) -> Result<f64, String>;
}

/// Evaluate a parsed formula.
pub(crate) fn eval(node: &Node, env: &mut dyn Env) -> Result<Value, ExprError> {
    let v = ev(node, env)?;
    Ok(v)
}

fn scalar(v: &Value) -> Option<f64> {
    match v {
        Value::Scalar(x) => Some(*x),
        Value::PerAtom(_) => None,
    }
}

/// Apply `f` element by element.
fn map2(
    a: Value,
    b: Value,
    off: usize,
    f: &dyn Fn(f64, f64) -> Result<f64, String>,
) -> Result<Value, ExprError> {
    let wrap = |r: Result<f64, String>| r.map_err(|m| ExprError { msg: m, off });
    match (a, b) {
        (Value::Scalar(x), Value::Scalar(y)) => Ok(Value::Scalar(wrap(f(x, y))?)),
        (Value::Scalar(x), Value::PerAtom(ys)) => ys
            .into_iter()
            .map(|y| wrap(f(x, y)))
            .collect::<Result<_, _>>()
            .map(Value::PerAtom),
        (Value::PerAtom(xs), Value::Scalar(y)) => xs
            .into_iter()
            .map(|x| wrap(f(x, y)))
            .collect::<Result<_, _>>()
            .map(Value::PerAtom),
        (Value::PerAtom(xs), Value::PerAtom(ys)) => {
            if xs.len() != ys.len() {
                return err(
                    off,
                    format!(
                        "per-atom arrays of different lengths ({} and {})",
                        xs.len(),
                        ys.len()
                    ),
                );
            }
            xs.into_iter()
                .zip(ys)
                .map(|(x, y)| wrap(f(x, y)))
                .collect::<Result<_, _>>()
                .map(Value::PerAtom)
        }
    }
}

fn map1(a: Value, off: usize, f: &dyn Fn(f64) -> Result<f64, String>) -> Result<Value, ExprError> {
    map2(a, Value::Scalar(0.0), off, &|x, _| f(x))
}

fn b2f(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

/// LAMMPS rounds half up: `x - floor(x) >= 0.5` goes to `ceil(x)`.
fn lmp_round(x: f64) -> f64 {
    if x - x.floor() >= 0.5 {
        x.ceil()
    } else {
        x.floor()
    }
}

fn binary(op: Op, x: f64, y: f64) -> Result<f64, String> {
    Ok(match op {
        Op::Add => x + y,
        Op::Sub => x - y,
        Op::Mul => x * y,
        Op::Div => {
            if y == 0.0 {
                return Err("division by zero".into());
            }
            x / y
        }
        Op::Mod => {
            if y == 0.0 {
                return Err("modulo by zero".into());
            }
            x % y
        }
        Op::Pow => {
            if y == 0.0 {
                1.0
            } else if x == 0.0 && y < 0.0 {
                return Err("zero raised to a negative power".into());
            } else {
                x.powf(y)
            }
        }
        Op::Eq => b2f(x == y),
        Op::Ne => b2f(x != y),
        Op::Lt => b2f(x < y),
        Op::Le => b2f(x <= y),
        Op::Gt => b2f(x > y),
        Op::Ge => b2f(x >= y),
        Op::And => b2f(x != 0.0 && y != 0.0),
        Op::Or => b2f(x != 0.0 || y != 0.0),
        Op::Xor => b2f((x != 0.0) != (y != 0.0)),
    })
}

fn math1(f: &str, x: f64) -> Result<f64, String> {
    Ok(match f {
        "sqrt" => {
            if x < 0.0 {
                return Err("sqrt() of a negative value".into());
            }
            x.sqrt()
        }
        "exp" => x.exp(),
        "ln" | "log" => {
            if x <= 0.0 {
                return Err(format!("{f}() of zero or a negative value"));
            }
            if f == "ln" {
                x.ln()
            } else {
                x.log10()
            }
        }
        "abs" => x.abs(),
        "sin" => x.sin(),
        "cos" => x.cos(),
        "tan" => x.tan(),
        "asin" | "acos" => {
            if !(-1.0..=1.0).contains(&x) {
                return Err(format!("{f}() of a value outside [-1, 1]"));
            }
            if f == "asin" {
                x.asin()
            } else {
                x.acos()
            }
        }
        "atan" => x.atan(),
        "ceil" => x.ceil(),
        "floor" => x.floor(),
        "round" => lmp_round(x),
        "sign" => {
            if x >= 0.0 {
                1.0
            } else {
                -1.0
            }
        }
        _ => return Err(format!("unknown function '{f}()'")),
    })
}

fn index_of(v: Value, off: usize, what: &str) -> Result<usize, ExprError> {
    match v {
        Value::Scalar(x) if x >= 1.0 && x.fract() == 0.0 && x < 1e15 => Ok(x as usize),
        Value::Scalar(x) => err(
            off,
            format!("{what} index must be a positive integer, got {x}"),
        ),
        Value::PerAtom(_) => err(off, format!("{what} index must be a single number")),
    }
}

fn ev(node: &Node, env: &mut dyn Env) -> Result<Value, ExprError> {
    let host = |off: usize| move |m: String| ExprError { msg: m, off };
    Ok(match node {
        Node::Num(x) => Value::Scalar(*x),
        Node::Neg(a) => map1(ev(a, env)?, 0, &|x| Ok(-x))?,
        Node::Not(a) => map1(ev(a, env)?, 0, &|x| Ok(b2f(x == 0.0)))?,
        Node::Bin(op, a, b, off) => {
            let x = ev(a, env)?;
            let y = ev(b, env)?;
            let op = *op;
            map2(x, y, *off, &|x, y| binary(op, x, y))?
        }
        Node::Call(f, args, off) => {
            let f = *f;
            match f {
                "ternary" => {
                    let c = ev(&args[0], env)?;
                    let a = ev(&args[1], env)?;
                    let b = ev(&args[2], env)?;
                    match (c, a, b) {
                        (Value::Scalar(c), a, b) => {
                            if c != 0.0 {
                                a
                            } else {
                                b
                            }
                        }
                        (Value::PerAtom(c), a, b) => {
                            let n = c.len();
                            let pick = |v: &Value, i: usize| match v {
                                Value::Scalar(x) => Some(*x),
                                Value::PerAtom(xs) => xs.get(i).copied(),
                            };
                            let mut out = Vec::with_capacity(n);
                            for (i, ci) in c.iter().enumerate() {
                                let v = if *ci != 0.0 { pick(&a, i) } else { pick(&b, i) };
                                match v {
                                    Some(v) => out.push(v),
                                    None => {
                                        return err(
                                            *off,
                                            "per-atom arrays of different lengths in ternary()",
                                        )
                                    }
                                }
                            }
                            Value::PerAtom(out)
                        }
                    }
                }
                "random" | "normal" => {
                    let lo = ev(&args[0], env)?;
                    let hi = ev(&args[1], env)?;
                    let seed = ev(&args[2], env)?;
                    let (Some(lo), Some(hi), Some(seed)) =
                        (scalar(&lo), scalar(&hi), scalar(&seed))
                    else {
                        return err(*off, format!("{f}() arguments must be single numbers"));
                    };
                    if seed <= 0.0 {
                        return err(*off, format!("{f}() seed must be a positive integer"));
                    }
                    let normal = f == "normal";
                    let n = if env.style() == Style::Atom {
                        Some(env.natoms())
                    } else {
                        None
                    };
                    let one = |env: &mut dyn Env| -> Result<f64, ExprError> {
                        let u = env.random(seed, normal).map_err(host(*off))?;
                        Ok(if normal {
                            lo + hi * u
                        } else {
                            lo + (hi - lo) * u
                        })
                    };
                    match n {
                        None => Value::Scalar(one(env)?),
                        Some(n) => {
                            Value::PerAtom((0..n).map(|_| one(env)).collect::<Result<_, _>>()?)
                        }
                    }
                }
                "stagger" | "logfreq" | "stride" => {
                    let mut a = [0.0; 3];
                    for (k, n) in args.iter().enumerate() {
                        a[k] = scalar(&ev(n, env)?).ok_or_else(|| ExprError {
                            msg: format!("{f}() arguments must be single numbers"),
                            off: *off,
                        })?;
                    }
                    let step = env.thermo("step").map_err(host(*off))?;
                    Value::Scalar(timestep_fn(f, step, a).map_err(host(*off))?)
                }
                _ if args.len() == 1 => {
                    let x = ev(&args[0], env)?;
                    map1(x, *off, &|x| math1(f, x))?
                }
                _ => {
                    let x = ev(&args[0], env)?;
                    let y = ev(&args[1], env)?;
                    map2(x, y, *off, &|x, y| {
                        Ok(match f {
                            "atan2" => x.atan2(y),
                            "min" => x.min(y),
                            _ => x.max(y),
                        })
                    })?
                }
            }
        }
        Node::Group(name, args, off) => {
            let a: Vec<&str> = args.iter().map(String::as_str).collect();
            Value::Scalar(env.group(name, &a).map_err(host(*off))?)
        }
        Node::Reduce(f, kind, id, off) => {
            let v = env.global_vector(*kind, id).map_err(host(*off))?;
            Value::Scalar(reduce(f, &v).map_err(host(*off))?)
        }
        Node::Name(name, off) => name_value(name, *off, env)?,
        Node::AtomValue(field, idx, off) => {
            if !ATOM_VECTORS.contains(&field.as_str()) {
                return err(*off, format!("unknown atom value '{field}[]'"));
            }
            let i = index_of(ev(idx, env)?, *off, "atom ID")?;
            Value::Scalar(env.atom_value(field, i as i64).map_err(host(*off))?)
        }
        Node::Var(name, off) => env.var(name).map_err(host(*off))?,
        Node::Ref(kind, id, idx, off) => {
            let mut ii = Vec::new();
            for n in idx {
                ii.push(index_of(ev(n, env)?, *off, "reference")?);
            }
            env.reference(*kind, id, &ii).map_err(host(*off))?
        }
    })
}

fn name_value(name: &str, off: usize, env: &mut dyn Env) -> Result<Value, ExprError> {
    let c = match name {
        "PI" => Some(std::f64::consts::PI),
        "version" => Some(20140101.0),
        "on" | "true" | "yes" => Some(1.0),
        "off" | "false" | "no" => Some(0.0),
        _ => None,
    };
    if let Some(c) = c {
        return Ok(Value::Scalar(c));
    }
    if THERMO_KEYWORDS.contains(&name) {
        return env
            .thermo(name)
            .map(Value::Scalar)
            .map_err(|m| ExprError { msg: m, off });
    }
    let is_atom_vec = ATOM_VECTORS.contains(&name);
    if is_atom_vec && env.style() == Style::Atom {
        return env
            .atom_vector(name)
            .map(Value::PerAtom)
            .map_err(|m| ExprError { msg: m, off });
    }
    if env.has_var(name) {
        return env.var(name).map_err(|m| ExprError { msg: m, off });
    }
    if is_atom_vec {
        return err(
            off,
            format!(
                "per-atom value '{name}' in an equal-style formula (use {name}[ID] for one atom)"
            ),
        );
    }
    err(
        off,
        format!("unknown name '{name}' in formula (not a thermo keyword, constant or variable)"),
    )
}

fn reduce(f: &str, v: &[f64]) -> Result<f64, String> {
    if v.is_empty() && f != "sum" {
        return Err(format!("{f}() of an empty vector"));
    }
    Ok(match f {
        "sum" => v.iter().sum(),
        "min" => v.iter().copied().fold(f64::INFINITY, f64::min),
        "max" => v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        "ave" => v.iter().sum::<f64>() / v.len() as f64,
        "trap" => {
            let s: f64 = v.iter().sum();
            s - 0.5 * (v[0] + v[v.len() - 1])
        }
        _ => {
            // slope of a least-squares line through (i, v[i])
            let n = v.len() as f64;
            if v.len() < 2 {
                return Err("slope() needs at least 2 values".into());
            }
            let (mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0);
            for (i, y) in v.iter().enumerate() {
                let x = i as f64;
                sx += x;
                sy += y;
                sxx += x * x;
                sxy += x * y;
            }
            (n * sxy - sx * sy) / (n * sxx - sx * sx)
        }
    })
}

/// `stagger(x,y)`, `logfreq(x,y,z)`, `stride(x,y,z)`: next output timestep rules of LAMMPS.
fn timestep_fn(f: &str, step: f64, a: [f64; 3]) -> Result<f64, String> {
    let s = step as i64;
    let (x, y, z) = (a[0] as i64, a[1] as i64, a[2] as i64);
    match f {
        "stagger" => {
            if x <= 0 || y <= 0 || y >= x {
                return Err("stagger(x,y) needs 0 < y < x".into());
            }
            let lower = s / x * x;
            Ok((if s - lower < y { lower + y } else { lower + x }) as f64)
        }
        "logfreq" => {
            if x <= 0 || y <= 0 || z <= 0 || y >= z {
                return Err("logfreq(x,y,z) needs x, y, z > 0 and y < z".into());
            }
            if s < x {
                return Ok(x as f64);
            }
            let mut lower = x;
            while s >= z.saturating_mul(lower) && lower < i64::MAX / z {
                lower *= z;
            }
            let m = s / lower;
            Ok((if m < y { (m + 1) * lower } else { lower * z }) as f64)
        }
        _ => {
            if x < 0 || y < 0 || z <= 0 || x > y {
                return Err("stride(x,y,z) needs 0 <= x <= y and z > 0".into());
            }
            if s < x {
                return Ok(x as f64);
            }
            if s < y {
                let v = x + (s - x) / z * z + z;
                return Ok(if v > y { 9.0e18 } else { v as f64 });
            }
            Ok(9.0e18)
        }
    }
}

/// Evaluate the Boolean of an `if` command (LAMMPS rules: operands are numbers or strings,
/// operators `== != < <= > >= && || |^ !` and parentheses; no arithmetic). Returns the
/// truth value or an error with a byte offset.
pub(crate) fn eval_boolean(text: &str) -> Result<bool, ExprError> {
    #[derive(Clone, Debug)]
    enum B {
        Num(f64),
        Str(String),
    }
    struct P<'a> {
        s: &'a str,
        i: usize,
        depth: usize,
    }
    const SPECIAL: &[u8] = b"()!=<>&|";
    impl P<'_> {
        fn ws(&mut self) {
            while self.i < self.s.len() && self.s.as_bytes()[self.i].is_ascii_whitespace() {
                self.i += 1;
            }
        }
        fn op(&mut self) -> Option<(Op, usize, usize)> {
            self.ws();
            let r = &self.s.as_bytes()[self.i..];
            let t: [(&[u8], Op); 9] = [
                (b"||", Op::Or),
                (b"|^", Op::Xor),
                (b"&&", Op::And),
                (b"==", Op::Eq),
                (b"!=", Op::Ne),
                (b"<=", Op::Le),
                (b">=", Op::Ge),
                (b"<", Op::Lt),
                (b">", Op::Gt),
            ];
            t.iter()
                .find(|(p, _)| r.starts_with(p))
                .map(|(p, o)| (*o, self.i, p.len()))
        }
        fn expr(&mut self, min: u8) -> Result<B, ExprError> {
            self.depth += 1;
            if self.depth > MAX_DEPTH {
                return err(self.i, "condition nested too deeply");
            }
            let mut lhs = self.unary()?;
            while let Some((op, at, len)) = self.op() {
                if op.prec() < min {
                    break;
                }
                self.i += len;
                let rhs = self.expr(op.prec() + 1)?;
                lhs = apply(op, lhs, rhs, at)?;
            }
            self.depth -= 1;
            Ok(lhs)
        }
        fn unary(&mut self) -> Result<B, ExprError> {
            self.ws();
            let at = self.i;
            let b = self.s.as_bytes();
            if at >= b.len() {
                return err(at, "condition ends where a value was expected");
            }
            if b[at] == b'!' {
                self.i += 1;
                self.depth += 1;
                if self.depth > MAX_DEPTH {
                    return err(self.i, "condition nested too deeply");
                }
                let v = self.unary()?;
                self.depth -= 1;
                return match v {
                    B::Num(x) => Ok(B::Num(b2f(x == 0.0))),
                    B::Str(s) => err(at, format!("'!' cannot be applied to the string '{s}'")),
                };
            }
            if b[at] == b'(' {
                self.i += 1;
                let v = self.expr(0)?;
                self.ws();
                if self.s.as_bytes().get(self.i) != Some(&b')') {
                    return err(at, "unbalanced parentheses: '(' without ')'");
                }
                self.i += 1;
                return Ok(v);
            }
            let start = self.i;
            while self.i < b.len()
                && !b[self.i].is_ascii_whitespace()
                && !SPECIAL.contains(&b[self.i])
            {
                self.i += 1;
            }
            if self.i == start {
                let c = self.s[start..].chars().next().unwrap_or(' ');
                return err(start, format!("unexpected '{c}' in condition"));
            }
            let w = &self.s[start..self.i];
            let numeric = w
                .starts_with(|c: char| c.is_ascii_digit() || matches!(c, '.' | '-' | '+'))
                && !w.chars().any(|c| c.is_alphabetic() && c != 'e' && c != 'E');
            Ok(match w.parse::<f64>() {
                Ok(x) if numeric => B::Num(x),
                _ => B::Str(w.to_string()),
            })
        }
    }
    fn apply(op: Op, a: B, b: B, at: usize) -> Result<B, ExprError> {
        match (a, b) {
            (B::Num(x), B::Num(y)) => Ok(B::Num(binary(op, x, y).unwrap_or(0.0))),
            (a, b) => {
                let s = |v: &B| match v {
                    B::Num(x) => crate::format::g15(*x),
                    B::Str(s) => s.clone(),
                };
                let (x, y) = (s(&a), s(&b));
                match op {
                    Op::Eq => Ok(B::Num(b2f(x == y))),
                    Op::Ne => Ok(B::Num(b2f(x != y))),
                    _ => err(
                        at,
                        format!(
                            "strings can only be compared with == or != (here '{x}' and '{y}'); \
                             use $(...) for arithmetic"
                        ),
                    ),
                }
            }
        }
    }
    let mut p = P {
        s: text,
        i: 0,
        depth: 0,
    };
    let v = p.expr(0)?;
    p.ws();
    if p.i < text.len() {
        let c = text[p.i..].chars().next().unwrap_or(' ');
        return err(p.i, format!("unexpected '{c}' in condition"));
    }
    match v {
        B::Num(x) => Ok(x != 0.0),
        B::Str(s) => err(
            0,
            format!("condition '{s}' is a string, not a number or comparison"),
        ),
    }
}
