//! The one error type of the crate: a message, optionally pinned to a source location.

use std::fmt;
use std::sync::Arc;

/// A position in an input source: file name, 1-based line and 1-based column (in characters),
/// plus the text of that physical line so that an error can be shown with a caret.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    /// File name as given to `include`/`run_file` (or the name passed to `run_str`).
    pub file: Arc<str>,
    /// 1-based line number of the physical line.
    pub line: usize,
    /// 1-based column, counted in characters.
    pub col: usize,
    /// The physical source line (without its newline).
    pub line_text: Arc<str>,
}

impl Location {
    /// A location `n` characters to the right of this one on the same line.
    pub fn shifted(&self, n: usize) -> Location {
        Location {
            col: self.col + n,
            ..self.clone()
        }
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file, self.line, self.col)
    }
}

/// An error of the script layer: a message and, where known, the place in the input it
/// points at.
///
/// `Display` prints `FILE:LINE:COL: error: MESSAGE`, then the source line, then a caret under
/// the column. Without a location only `error: MESSAGE` is printed.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub struct ScriptError {
    /// What went wrong, without location prefix.
    pub message: String,
    /// Where it went wrong, if known.
    pub loc: Option<Location>,
}

impl ScriptError {
    /// An error with a message and no location yet (the interpreter attaches the location
    /// of the command that was running when it sees the error).
    pub fn new(message: impl Into<String>) -> Self {
        ScriptError {
            message: message.into(),
            loc: None,
        }
    }

    /// An error located at `loc`.
    pub fn at(loc: &Location, message: impl Into<String>) -> Self {
        ScriptError {
            message: message.into(),
            loc: Some(loc.clone()),
        }
    }

    /// Attach `loc` if the error has no location yet.
    pub fn or_at(mut self, loc: &Location) -> Self {
        if self.loc.is_none() {
            self.loc = Some(loc.clone());
        }
        self
    }

    /// `unknown command 'NAME'` (for a word that is no LAMMPS command at all).
    pub fn unknown_command(name: &str) -> Self {
        ScriptError::new(format!("unknown command '{name}'"))
    }

    /// `valid LAMMPS command we do not support: NAME` (for real LAMMPS commands or styles
    /// that this program does not implement).
    pub fn unsupported(name: &str) -> Self {
        ScriptError::new(format!("valid LAMMPS command we do not support: {name}"))
    }
}

impl fmt::Display for ScriptError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.loc {
            None => write!(f, "error: {}", self.message),
            Some(loc) => {
                writeln!(f, "{loc}: error: {}", self.message)?;
                writeln!(f, "{}", loc.line_text)?;
                // Keep tabs so that the caret lines up with the printed line.
                let pad: String = loc
                    .line_text
                    .chars()
                    .take(loc.col.saturating_sub(1))
                    .map(|c| if c == '\t' { '\t' } else { ' ' })
                    .collect();
                write!(f, "{pad}^")
            }
        }
    }
}

/// Result alias of this crate.
pub type Result<T, E = ScriptError> = std::result::Result<T, E>;
