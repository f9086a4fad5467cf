//! Handlers of the headless commands: each turns parsed flags into core calls.
pub mod bench;
pub mod evolve;
pub mod trial;
pub mod tui;

use mimic::{Error, Result};

/// Default worker threads: all cores.
pub fn default_threads() -> usize {
    std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)
}

pub fn check_threads(t: usize) -> Result<usize> {
    if t == 0 || t > 1024 {
        return Err(Error::input(format!("--threads must be in 1..=1024, not {t}")));
    }
    Ok(t)
}
