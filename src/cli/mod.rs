//! Handlers of the headless commands: each turns parsed flags into core calls.
pub mod bench;
pub mod choose;
pub mod evolve;
pub mod merge;
pub mod posteval;
pub mod replicate;
pub mod slurm;
pub mod trial;
pub mod trial_social;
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

/// A flag set by SIGTERM or SIGINT: long commands finish the generation (or chunk) under
/// way, checkpoint, and exit with code 75 so a scheduler knows the work is not done.
pub fn stop_flag() -> std::sync::Arc<std::sync::atomic::AtomicBool> {
    let flag = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    for sig in [signal_hook::consts::SIGTERM, signal_hook::consts::SIGINT] {
        // A second signal kills at once (files are atomic, so nothing is half-written).
        let _ = signal_hook::flag::register_conditional_shutdown(sig, 130, flag.clone());
        let _ = signal_hook::flag::register(sig, flag.clone());
    }
    flag
}
