//! Control flow: `if`, `include`, `jump` (with `label`), `next` and `quit`.

use std::sync::Arc;

use super::command::end_of;
use super::{Command, Host, Interpreter};
use crate::error::{Result, ScriptError};
use crate::expr;
use crate::lexer::{Source, Word};
use crate::variables::{Var, VarStyle};

impl Interpreter {
    pub(super) fn cmd_next(&mut self, cmd: &Command) -> Result<()> {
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

    pub(super) fn cmd_if(&mut self, cmd: &Command, host: &mut dyn Host) -> Result<()> {
        let a = cmd.args();
        if a.is_empty() {
            return Err(ScriptError::at(
                cmd.loc(),
                "if: expected a condition (if COND then CMD ...)",
            ));
        }
        if a.len() < 2 || a[1].text != "then" {
            let loc = a.get(1).map_or_else(|| end_of(&a[0]), |w| w.loc.clone());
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
                        let col = if text == c.text { e.column(&text) } else { 0 };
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

    pub(super) fn cmd_include(&mut self, cmd: &Command, host: &mut dyn Host) -> Result<()> {
        cmd.expect_args(1, 1)?;
        let w = &cmd.words[1];
        let bytes = std::fs::read(&w.text).map_err(|e| {
            ScriptError::at(
                &w.loc,
                format!("include: cannot open file '{}': {e}", w.text),
            )
        })?;
        let text = super::text::script_text(&w.text, bytes)?;
        self.run_source(Arc::new(Source::new(&w.text, &text)), host)
    }

    pub(super) fn cmd_jump(&mut self, cmd: &Command) -> Result<()> {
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
            let bytes = std::fs::read(&target.text).map_err(|e| {
                ScriptError::at(
                    &target.loc,
                    format!("jump: cannot open file '{}': {e}", target.text),
                )
            })?;
            let text = super::text::script_text(&target.text, bytes)?;
            frame.src = Arc::new(Source::new(&target.text, &text));
        }
        frame.cursor = 0;
        frame.label = label;
        Ok(())
    }

    pub(super) fn cmd_quit(&mut self, cmd: &Command) -> Result<()> {
        cmd.expect_args(0, 1)?;
        let status = if cmd.args().is_empty() {
            0
        } else {
            cmd.i64_arg(0, "exit status")? as i32
        };
        self.quit = Some(status);
        Ok(())
    }
}
