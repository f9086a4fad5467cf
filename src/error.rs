//! The library's errors, and the rule that gives each its kind (and the CLI its exit code):
//!
//! - `Input`: the user's to fix — a bad flag or flag value, a missing, unreadable or
//!   corrupt file (genome, config, checkpoint, key map, partial result), a file written by
//!   another version, a wrong or busy directory, a stage run before the one it needs, a
//!   terminal that cannot draw the lab. The CLI prints its one line and exits with code 2.
//! - `System`: not the user's to fix by changing the command or its files — the terminal
//!   cannot be set up or drawn on, a thread or thread pool cannot start, a figure cannot be
//!   rendered, `sbatch` cannot be run or answers what it should not, a child process
//!   cannot start, the executable's own path cannot be found, an internal invariant
//!   ("cannot happen", a broken build). One line, exit code 1.
//! - `Io`: an I/O failure on a named file while mimic writes or reads what it made (a full
//!   disk, a permission changed under it): one line, exit code 1.
//! - `Stopped`: stopped on request after a completed checkpoint: exit code 75.

use std::path::Path;

#[derive(thiserror::Error, Debug)]
pub enum Error {
    /// Bad input, named in the message: the user's to fix (exit code 2).
    #[error("{0}")]
    Input(String),
    /// A failure that is not the user's (exit code 1), named in the message.
    #[error("{0}")]
    System(String),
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
    pub fn system(msg: impl Into<String>) -> Error {
        Error::System(msg.into())
    }
    pub fn io(path: &Path, source: std::io::Error) -> Error {
        Error::Io { path: path.display().to_string(), source }
    }
    /// True when the user can fix it (exit code 2).
    pub fn is_input(&self) -> bool {
        matches!(self, Error::Input(_))
    }
    /// The binary's exit code: 2 for the user's mistakes, 75 for a stop, 1 for the rest.
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::Input(_) => 2,
            Error::Stopped => 75,
            Error::System(_) | Error::Io { .. } => 1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_and_exit_codes() {
        assert_eq!(Error::input("x").exit_code(), 2);
        assert_eq!(Error::system("x").exit_code(), 1);
        assert_eq!(Error::io(Path::new("f"), std::io::Error::other("disk full")).exit_code(), 1);
        assert_eq!(Error::Stopped.exit_code(), 75);
    }
}
