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
//!
//! The kind is decided where the failure happens: the lower layers return this `Error`
//! (or a typed error of their own), not a `String` the CLI would have to classify;
//! `context` names a file or flag in front of a message and keeps its kind.

use std::fmt::Display;
use std::path::Path;

/// A failure of the library, of one of four kinds (the module's head): the kind gives the CLI its
/// exit code.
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
    Io {
        /// The file, as given.
        path: String,
        /// What failed.
        source: std::io::Error,
    },
    /// Stopped on request (signal, TUI quit) after a completed checkpoint.
    #[error("stopped")]
    Stopped,
}

/// The library's result type: its error is [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// An `Input` error: bad input, the user's to fix.
    pub fn input(msg: impl Into<String>) -> Error {
        Error::Input(msg.into())
    }
    /// A `System` error: not the user's to fix by changing the command or its files.
    pub fn system(msg: impl Into<String>) -> Error {
        Error::System(msg.into())
    }
    /// An `Io` error: an I/O failure on the file at `path`.
    pub fn io(path: &Path, source: std::io::Error) -> Error {
        Error::Io { path: path.display().to_string(), source }
    }
    /// The same error with `what: ` (the file or flag it concerns) in front of its
    /// message, of the same kind (an `Io` becomes a `System` of the same text; `Stopped`
    /// stays as it is).
    pub fn context(self, what: impl Display) -> Error {
        match self {
            Error::Input(m) => Error::Input(format!("{what}: {m}")),
            Error::System(m) => Error::System(format!("{what}: {m}")),
            Error::Stopped => Error::Stopped,
            e @ Error::Io { .. } => Error::System(format!("{what}: {e}")),
        }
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
        let e = Error::input("gene 7 is 2").context("a.ron");
        assert!(matches!(&e, Error::Input(m) if m == "a.ron: gene 7 is 2"));
        let e = Error::system("no font").context("fig.svg");
        assert!(matches!(&e, Error::System(m) if m == "fig.svg: no font"));
        let e = Error::io(Path::new("t.csv"), std::io::Error::other("disk full")).context("IR table");
        assert_eq!((e.to_string().as_str(), e.exit_code()), ("IR table: t.csv: disk full", 1));
        assert!(matches!(Error::Stopped.context("x"), Error::Stopped));
    }
}
