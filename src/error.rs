//! The library's errors. `Input` is the user's to fix (a bad file, flag or directory):
//! the CLI prints its one line and exits with code 2.

use std::path::Path;

#[derive(thiserror::Error, Debug)]
pub enum Error {
    /// Bad input, named in the message.
    #[error("{0}")]
    Input(String),
    /// An I/O failure on a named file.
    #[error("{path}: {source}")]
    Io { path: String, source: std::io::Error },
    /// Stopped on request (signal, TUI quit) after a completed checkpoint.
    #[error("stopped")]
    Stopped,
}

pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    pub fn input(msg: impl Into<String>) -> Error {
        Error::Input(msg.into())
    }
    pub fn io(path: &Path, source: std::io::Error) -> Error {
        Error::Io { path: path.display().to_string(), source }
    }
    /// True when the user can fix it (exit code 2).
    pub fn is_input(&self) -> bool {
        matches!(self, Error::Input(_))
    }
}
