use std::path::PathBuf;

use boresight_reader::ReadError;
use boresight_reader::delimited::DelimitedError;

/// What is wrong with a file read or written, naming the file and, where one is at fault,
/// the line, column, record or key.
#[derive(Debug, thiserror::Error)]
pub enum FormatError {
    // The cause is part of the message, not a `source` (a report of the chain would
    // print it twice).
    #[error("{}: {error}", path.display())]
    /// The file could not be read or written.
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        error: std::io::Error,
    },
    /// A delimited text's line (and column) at fault.
    #[error("{}: {error}", path.display())]
    Text {
        /// The file.
        path: PathBuf,
        /// The line, column and what is wrong there.
        error: DelimitedError,
    },
    /// Anything else wrong with the file's content, said in full.
    #[error("{}: {message}", path.display())]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong, in full.
        message: String,
    },
    #[error(transparent)]
    /// A mapped file could not be read.
    Read(#[from] ReadError),
}

impl FormatError {
    pub(crate) fn invalid(path: impl Into<PathBuf>, message: impl Into<String>) -> FormatError {
        FormatError::Invalid {
            path: path.into(),
            message: message.into(),
        }
    }

    pub(crate) fn io(path: impl Into<PathBuf>, source: std::io::Error) -> FormatError {
        FormatError::Io {
            path: path.into(),
            error: source,
        }
    }

    pub(crate) fn text(path: impl Into<PathBuf>, source: DelimitedError) -> FormatError {
        FormatError::Text {
            path: path.into(),
            error: source,
        }
    }
}

/// A result whose error names the file at fault.
pub type Result<T, E = FormatError> = std::result::Result<T, E>;
