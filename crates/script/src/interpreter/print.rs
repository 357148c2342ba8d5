//! Output commands: `print`, `log` and `echo`.

use std::path::Path;

use super::{Command, Host, Interpreter};
use crate::error::{Result, ScriptError};

impl Interpreter {
    pub(super) fn cmd_print(&mut self, cmd: &Command, host: &mut dyn Host) -> Result<()> {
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
        if let Some((path, _)) = &file {
            let i = cmd.words.iter().rposition(|w| w.text == *path).unwrap_or(1);
            self.check_write(cmd, i.saturating_sub(1), path)?;
        }
        if screen {
            self.out.message(&text);
        }
        if let Some((path, append)) = file.filter(|_| !self.out.is_muted()) {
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

    pub(super) fn cmd_log(&mut self, cmd: &Command) -> Result<()> {
        cmd.expect_args(1, 2)?;
        let f = &cmd.words[1];
        if cmd.args().len() == 2 && cmd.words[2].text != "append" {
            return Err(cmd.error_at(1, "log: expected 'append' or nothing after the file name"));
        }
        if f.text == "none" {
            self.out.close_log();
            return Ok(());
        }
        self.check_write(cmd, 0, &f.text)?;
        self.out
            .open_log(Path::new(&f.text), cmd.args().len() == 2)
            .map_err(|e| ScriptError::at(&f.loc, format!("cannot open log file '{}': {e}", f.text)))
    }

    pub(super) fn cmd_echo(&mut self, cmd: &Command) -> Result<()> {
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
}
