//! The one error type of this crate.

use std::path::PathBuf;

/// Everything that can go wrong while writing or reading an output file.
///
/// Messages name the file (and the line for readers) so that the program can print them
/// as they are.
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    /// The operating system refused to open, create, write or read a file.
    #[error("{path}: {source}")]
    Io {
        /// The file involved.
        path: PathBuf,
        /// What the OS said.
        #[source]
        source: std::io::Error,
    },
    /// A file being read is not in the expected format.
    #[error("{path}:{line}: {message}")]
    Parse {
        /// The file (or the source name given to an in-memory reader).
        path: String,
        /// 1-based line number.
        line: usize,
        /// What was wrong and what was expected.
        message: String,
    },
    /// The columns of one frame do not all have the same length.
    #[error("column '{name}' has {found} values, but the frame has {expected} particles")]
    ColumnLength {
        /// Column name.
        name: String,
        /// Particle count of the frame (length of the first column).
        expected: usize,
        /// Length of this column.
        found: usize,
    },
    /// A column that the writer needs is not in the frame.
    #[error("{what} needs a column named '{name}'")]
    MissingColumn {
        /// Which writer or option needs it.
        what: &'static str,
        /// The column name.
        name: String,
    },
    /// A column has the wrong kind of values (e.g. `sort id` on a float column).
    #[error("column '{name}': {message}")]
    BadColumn {
        /// Column name.
        name: String,
        /// What is wrong.
        message: String,
    },
    /// An option or argument value is out of range.
    #[error("invalid {what}: {message}")]
    Invalid {
        /// Which option.
        what: &'static str,
        /// Why, with the value.
        message: String,
    },
    /// The file name ending does not select a supported format.
    #[error("{path}: unsupported file type '{ext}' (supported: {supported})")]
    UnsupportedFormat {
        /// The file.
        path: PathBuf,
        /// The ending found.
        ext: String,
        /// The endings that work.
        supported: &'static str,
    },
    /// An encoder (PNG, GIF) failed.
    #[error("{path}: {format} encoder: {message}")]
    Encode {
        /// The file.
        path: PathBuf,
        /// "PNG" or "GIF".
        format: &'static str,
        /// The encoder's message.
        message: String,
    },
}

impl IoError {
    /// Wraps an OS error with the path it concerns.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        IoError::Io {
            path: path.into(),
            source,
        }
    }

    pub(crate) fn invalid(what: &'static str, message: impl Into<String>) -> Self {
        IoError::Invalid {
            what,
            message: message.into(),
        }
    }
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, IoError>;
