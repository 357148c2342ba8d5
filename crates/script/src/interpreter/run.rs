//! The run loop: the include stack, one logical line after another, `$` substitution and
//! the dispatch of each command to its family or to the [`Host`].

use std::sync::Arc;

use super::{Command, Exit, Frame, Host, Interpreter};
use crate::error::{Location, Result, ScriptError};
use crate::lexer::{self, Logical, Origin, Source};

const MAX_NESTING: usize = 64;

impl Interpreter {
    /// Run the script file `path` (relative to the working directory).
    pub fn run_file(&mut self, path: &str, host: &mut dyn Host) -> Result<Exit> {
        let bytes = std::fs::read(path)
            .map_err(|e| ScriptError::new(format!("cannot open input script '{path}': {e}")))?;
        self.run_bytes(path, bytes, host)
    }

    /// Run a script given as bytes (a file's or standard input's); bytes that are not text
    /// are an error at their line and column.
    pub fn run_bytes(&mut self, name: &str, bytes: Vec<u8>, host: &mut dyn Host) -> Result<Exit> {
        let text = super::text::script_text(name, bytes)?;
        self.run_str(name, &text, host)
    }

    /// Run a whole script given as text; `name` is used as its file name in messages.
    pub fn run_str(&mut self, name: &str, text: &str, host: &mut dyn Host) -> Result<Exit> {
        super::text::check_nul(name, text)?;
        let r = self.run_source(Arc::new(Source::new(name, text)), host);
        self.out.flush();
        r?;
        Ok(self.quit.map_or(Exit::EndOfInput, Exit::Quit))
    }

    pub(super) fn run_source(&mut self, src: Arc<Source>, host: &mut dyn Host) -> Result<()> {
        if self.frames.len() >= MAX_NESTING {
            return Err(ScriptError::new("include files nested too deeply"));
        }
        self.frames.push(Frame {
            src,
            cursor: 0,
            label: None,
        });
        let r = self.run_top(host);
        self.frames.pop();
        r
    }

    fn run_top(&mut self, host: &mut dyn Host) -> Result<()> {
        loop {
            if self.quit.is_some() {
                return Ok(());
            }
            let Some(frame) = self.frames.last_mut() else {
                return Ok(());
            };
            let Some(mut l) = lexer::next_logical(&frame.src, &mut frame.cursor) else {
                if let Some((label, loc)) = frame.label.take() {
                    return Err(ScriptError::at(
                        &loc,
                        format!("jump: label '{label}' not found in '{}'", frame.src.name),
                    ));
                }
                return Ok(());
            };
            if let Some((label, _)) = &frame.label {
                lexer::strip_comment(&mut l);
                if let Ok(w) = lexer::split_words(&l) {
                    if w.len() >= 2 && w[0].text == "label" && &w[1].text == label {
                        frame.label = None;
                    }
                }
                continue;
            }
            self.execute_logical(l, host)?;
        }
    }

    /// Execute one logical line: echo, comments, substitution, words, dispatch.
    fn execute_logical(&mut self, mut l: Logical, host: &mut dyn Host) -> Result<()> {
        let raw = l.text.clone();
        self.out.echo(&raw);
        lexer::strip_comment(&mut l);
        let (l, changed) = crate::substitute::substitute(self, &l, host)?;
        if changed {
            self.out.echo(&l.text);
        }
        let words = lexer::split_words(&l)?;
        if words.is_empty() {
            return Ok(());
        }
        let cmd = Command { words, text: raw };
        if self.nesting >= MAX_NESTING {
            return Err(ScriptError::at(cmd.loc(), "commands nested too deeply"));
        }
        self.nesting += 1;
        let r = self.dispatch(&cmd, host);
        self.nesting -= 1;
        r.map_err(|e| e.or_at(cmd.loc()))
    }

    /// Execute one command given as a string, as LAMMPS does for the strings of `if` and
    /// `run ... every`: comments, `$` substitution (now) and words are processed as for a
    /// script line. `at` is where the string starts in the input (for messages). After a
    /// `quit`, [`Interpreter::quit_requested`] is set and nothing else runs.
    pub fn execute_str(&mut self, text: &str, at: &Location, host: &mut dyn Host) -> Result<()> {
        if self.quit.is_some() {
            return Ok(());
        }
        let l = Logical::from_str(text, Origin::Derived(at.clone()));
        self.execute_logical(l, host)
    }

    /// Substitute `${name}`, `$x` and `$(expr)` in `text` now (for `fix print` strings and
    /// the like). Quoted parts are left alone, as in a script line.
    pub fn substitute(&mut self, text: &str, host: &mut dyn Host) -> Result<String> {
        let l = Logical::from_str(
            text,
            Origin::Source(Arc::new(Source::new("<string>", text))),
        );
        Ok(crate::substitute::substitute(self, &l, host)?.0.text)
    }

    /// Like [`Interpreter::substitute`], with error locations relative to `at`.
    pub fn substitute_at(
        &mut self,
        text: &str,
        at: &Location,
        host: &mut dyn Host,
    ) -> Result<String> {
        let l = Logical::from_str(text, Origin::Derived(at.clone()));
        Ok(crate::substitute::substitute(self, &l, host)?.0.text)
    }

    fn dispatch(&mut self, cmd: &Command, host: &mut dyn Host) -> Result<()> {
        match cmd.name() {
            "variable" => self.cmd_variable(cmd),
            "next" => self.cmd_next(cmd),
            "print" => self.cmd_print(cmd, host),
            "if" => self.cmd_if(cmd, host),
            "include" => self.cmd_include(cmd, host),
            "jump" => self.cmd_jump(cmd),
            "label" => cmd.expect_args(1, 1),
            "shell" => self.cmd_shell(cmd),
            "quit" => self.cmd_quit(cmd),
            "log" => self.cmd_log(cmd),
            "echo" => self.cmd_echo(cmd),
            "clear" => {
                cmd.expect_args(0, 0)?;
                host.clear(self)
            }
            _ => host.execute(self, cmd),
        }
    }
}
