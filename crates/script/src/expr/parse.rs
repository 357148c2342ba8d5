//! Parsing a formula into a [`Node`] tree (precedence climbing, one byte at a time).

use std::rc::Rc;

use super::{err, Expr, ExprError, Node, Op, RefKind, MAX_DEPTH};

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
