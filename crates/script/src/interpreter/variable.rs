//! The `variable` command: defining and deleting variables of every style.

use std::rc::Rc;

use super::{parse_number, Command, Interpreter};
use crate::error::{Result, ScriptError};
use crate::format;
use crate::variables::{valid_name, Var, VarStyle};

impl Interpreter {
    pub(super) fn cmd_variable(&mut self, cmd: &Command) -> Result<()> {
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
}
