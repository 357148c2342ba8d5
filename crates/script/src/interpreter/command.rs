//! [`Command`]: the words of one command, with argument accessors that report errors at
//! the right place.

use crate::error::{Location, Result, ScriptError};
use crate::lexer::Word;

/// A command ready to execute: its words after substitution, each with its location.
#[derive(Clone, Debug)]
pub struct Command {
    /// All words; `words[0]` is the command name.
    pub words: Vec<Word>,
    /// The command as written (continuations joined, before comment removal and
    /// substitution).
    pub text: String,
}

impl Command {
    /// The command name.
    pub fn name(&self) -> &str {
        &self.words[0].text
    }

    /// Location of the command name.
    pub fn loc(&self) -> &Location {
        &self.words[0].loc
    }

    /// The arguments (all words after the name).
    pub fn args(&self) -> &[Word] {
        &self.words[1..]
    }

    /// Argument `i` (0-based), or an error `NAME: missing argument N (WHAT)` at the end of
    /// the command.
    pub fn arg(&self, i: usize, what: &str) -> Result<&Word> {
        self.words.get(i + 1).ok_or_else(|| {
            ScriptError::at(
                &end_of(&self.words[self.words.len() - 1]),
                format!("{}: missing argument {} ({what})", self.name(), i + 1),
            )
        })
    }

    /// Check that there are between `min` and `max` arguments.
    pub fn expect_args(&self, min: usize, max: usize) -> Result<()> {
        let n = self.args().len();
        if n >= min && n <= max {
            return Ok(());
        }
        let want = if min == max {
            format!("{min}")
        } else if max == usize::MAX {
            format!("at least {min}")
        } else {
            format!("{min} to {max}")
        };
        let loc = if n > max {
            &self.words[max + 1].loc
        } else {
            self.loc()
        };
        Err(ScriptError::at(
            loc,
            format!(
                "{}: expected {want} argument{}, found {n}",
                self.name(),
                if want == "1" { "" } else { "s" }
            ),
        ))
    }

    /// An error located at argument `i` (0-based; at the command name if out of range).
    pub fn error_at(&self, i: usize, message: impl Into<String>) -> ScriptError {
        let loc = self.words.get(i + 1).map_or(self.loc(), |w| &w.loc);
        ScriptError::at(loc, message)
    }

    /// Argument `i` as a number (plain number text, as LAMMPS' `numeric()`).
    pub fn f64_arg(&self, i: usize, what: &str) -> Result<f64> {
        let w = self.arg(i, what)?;
        parse_number(&w.text).ok_or_else(|| {
            ScriptError::at(
                &w.loc,
                format!(
                    "{}: expected a number for {what}, found '{}'",
                    self.name(),
                    w.text
                ),
            )
        })
    }

    /// Argument `i` as an integer.
    pub fn i64_arg(&self, i: usize, what: &str) -> Result<i64> {
        let w = self.arg(i, what)?;
        w.text.parse::<i64>().map_err(|_| {
            ScriptError::at(
                &w.loc,
                format!(
                    "{}: expected an integer for {what}, found '{}'",
                    self.name(),
                    w.text
                ),
            )
        })
    }

    /// `unknown command 'NAME'` at the command name.
    pub fn unknown(&self) -> ScriptError {
        ScriptError::unknown_command(self.name()).or_at(self.loc())
    }

    /// `valid LAMMPS command we do not support: NAME` at the command name.
    pub fn unsupported(&self) -> ScriptError {
        ScriptError::unsupported(self.name()).or_at(self.loc())
    }
}

/// Where the text after word `w` would start (past its closing quote, if any).
pub(super) fn end_of(w: &Word) -> Location {
    w.loc
        .shifted(w.text.chars().count() + 2 * w.quoted as usize)
}

/// Parse a number the way LAMMPS accepts numeric arguments (decimal with optional exponent).
pub fn parse_number(s: &str) -> Option<f64> {
    let t = s.trim();
    let ok = !t.is_empty()
        && t.bytes()
            .all(|c| c.is_ascii_digit() || matches!(c, b'.' | b'e' | b'E' | b'+' | b'-'));
    if ok {
        t.parse().ok()
    } else {
        None
    }
}
