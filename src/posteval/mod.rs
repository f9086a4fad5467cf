//! Post-evaluation batteries (SPEC §9): binary success, no fitness. Table 1
//! ([`individual`]), Table 2 and the no-contact control ([`social`], of repetitions run
//! by [`repetition`]), the demo-length
//! sweep of Figs. 6/7 ([`sweep`]), Table 2 one repetition at a time ([`per_rep`]), and their printing beside the paper's numbers
//! ([`report`]).
//!
//! Every trial condition is drawn from streams keyed by (seed, battery, …, repetition
//! index) — never by genome or thread — so two genomes meet the same trials and the
//! numbers do not change with the thread count. Work items are evaluated in parallel in
//! chunks, collected in order, and reduced in that order; between chunks the caller's
//! progress callback runs on the calling thread and the cancel flag is checked.

pub mod decision;
pub mod individual;
pub mod interval;
pub mod partial;
pub mod per_rep;
pub mod repetition;
pub mod report;
pub mod social;
pub mod sweep;

use crate::error::{Error, Result};
use crate::rng::{stream, Purpose, Rng};
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// Most repetitions a battery accepts (a typo guard, not a limit of the model).
pub const MAX_REPS: u32 = 1_000_000;

/// Settings shared by every battery.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Options {
    /// Repetitions per evaluation group (the paper: 1000).
    pub reps: u32,
    /// Base seed of every set-up and noise stream.
    pub seed: u64,
    /// Worker threads (results do not depend on it).
    pub threads: usize,
}

impl Options {
    pub fn check(&self) -> Result<()> {
        if self.reps == 0 || self.reps > MAX_REPS {
            return Err(Error::input(format!("--reps must be in 1..={MAX_REPS}, not {}", self.reps)));
        }
        if self.threads == 0 || self.threads > 1024 {
            return Err(Error::input(format!("--threads must be in 1..=1024, not {}", self.threads)));
        }
        Ok(())
    }
}

/// Set-up stream of one battery trial.
pub fn setup_rng(seed: u64, keys: &[u64]) -> Rng {
    stream(seed, Purpose::PostSetup, keys)
}

/// Sensor-noise stream of one battery trial.
pub fn noise_rng(seed: u64, keys: &[u64]) -> Rng {
    stream(seed, Purpose::PostNoise, keys)
}

/// The key of [`noise_rng`]`(seed, keys)` (`rng::raw` of it is that stream).
pub fn noise_key(seed: u64, keys: &[u64]) -> u64 {
    crate::rng::key(seed, Purpose::PostNoise, keys)
}

/// `f(0..total)` in parallel on `threads` workers, in order. Calls `progress(done,
/// total)` after every chunk and stops with [`Error::Stopped`] once `cancel` is set.
pub fn par_collect<T: Send>(
    threads: usize,
    total: usize,
    cancel: &AtomicBool,
    mut progress: impl FnMut(u64, u64),
    f: impl Fn(usize) -> T + Sync,
) -> Result<Vec<T>> {
    let pool = crate::evolve::run::pool(threads)?;
    let chunk = (total / 200).clamp(16 * threads, 4096).max(1);
    let mut out = Vec::with_capacity(total);
    let mut start = 0;
    progress(0, total as u64);
    while start < total {
        if cancel.load(Ordering::Relaxed) {
            return Err(Error::Stopped);
        }
        let end = (start + chunk).min(total);
        let part: Vec<T> = pool.install(|| (start..end).into_par_iter().map(&f).collect());
        out.extend(part);
        start = end;
        progress(start as u64, total as u64);
    }
    Ok(out)
}

/// A rate, 0 when nothing was counted.
pub fn rate(k: u64, n: u64) -> f64 {
    if n == 0 {
        0.0
    } else {
        k as f64 / n as f64
    }
}
