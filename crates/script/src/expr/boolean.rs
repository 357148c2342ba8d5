//! The Boolean of an `if` command.

use super::functions::{b2f, binary};
use super::{err, ExprError, Op, MAX_DEPTH};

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
