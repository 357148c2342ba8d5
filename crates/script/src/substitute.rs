//! `$` substitution: `${name}`, `$x`, `$(expr)` and `$(expr:%fmt)`, skipped inside quotes.

use crate::error::ScriptError;
use crate::format;
use crate::interpreter::{Host, Interpreter};
use crate::lexer::{char_len, Logical, Quote};

/// Substitute every unquoted `$` reference of `l`. Returns the new line and whether anything
/// was replaced. Replaced text is not scanned again; each inserted byte is mapped to the
/// position of its `$`.
pub(crate) fn substitute(
    interp: &mut Interpreter,
    l: &Logical,
    host: &mut dyn Host,
) -> Result<(Logical, bool), ScriptError> {
    let s = l.text.as_str();
    let b = s.as_bytes();
    let mut out = Logical {
        text: String::with_capacity(s.len()),
        pos: Vec::with_capacity(s.len()),
        origin: l.origin.clone(),
    };
    let mut q = Quote::None;
    let mut changed = false;
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'$' && q == Quote::None {
            let here = l.pos[i];
            let (value, next) = match b.get(i + 1) {
                None => {
                    return Err(ScriptError::at(
                        &l.loc(i),
                        "'$' at the end of the line must be followed by a variable name",
                    ))
                }
                Some(b'{') => {
                    let Some(rel) = s[i + 2..].find('}') else {
                        return Err(ScriptError::at(&l.loc(i), "'${' without a closing '}'"));
                    };
                    let name = &s[i + 2..i + 2 + rel];
                    let v = interp
                        .retrieve(name, host)
                        .map_err(|e| e.or_at(&l.loc(i)))?;
                    (v, i + 3 + rel)
                }
                Some(b'(') => {
                    let mut depth = 0usize;
                    let mut j = i + 1;
                    let mut close = None;
                    while j < b.len() {
                        match b[j] {
                            b'(' => depth += 1,
                            b')' => {
                                depth -= 1;
                                if depth == 0 {
                                    close = Some(j);
                                    break;
                                }
                            }
                            _ => {}
                        }
                        j += 1;
                    }
                    let Some(close) = close else {
                        return Err(ScriptError::at(&l.loc(i), "'$(' without a closing ')'"));
                    };
                    let mut expr = &s[i + 2..close];
                    let mut fmt = None;
                    if let Some(k) = expr.rfind(':') {
                        if expr[k + 1..].starts_with('%') {
                            fmt = Some(&expr[k + 1..]);
                            expr = &expr[..k];
                        }
                    }
                    let x = interp
                        .eval_immediate(expr, host)
                        .map_err(|e| ScriptError::at(&l.loc(i + 2 + e.off), e.msg))?;
                    let text = match fmt {
                        None => format::g20(x),
                        Some(f) => format::format_f64(f, x)
                            .map_err(|m| ScriptError::at(&l.loc(i + 2 + expr.len() + 1), m))?,
                    };
                    (text, close + 1)
                }
                Some(_) => {
                    let n = char_len(s, i + 1);
                    let name = &s[i + 1..i + 1 + n];
                    let v = interp
                        .retrieve(name, host)
                        .map_err(|e| e.or_at(&l.loc(i)))?;
                    (v, i + 1 + n)
                }
            };
            for c in value.chars() {
                out.push(c, here);
            }
            changed = true;
            i = next;
            continue;
        }
        let n = q.step(s, i);
        let n = if n > 0 { n } else { char_len(s, i) };
        out.text.push_str(&s[i..i + n]);
        out.pos.extend_from_slice(&l.pos[i..i + n]);
        i += n;
    }
    Ok((out, changed))
}
