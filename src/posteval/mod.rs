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
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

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
    pub(crate) fn check(&self) -> Result<()> {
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
pub(crate) fn setup_rng(seed: u64, keys: &[u64]) -> Rng {
    stream(seed, Purpose::PostSetup, keys)
}

/// Sensor-noise stream of one battery trial.
pub(crate) fn noise_rng(seed: u64, keys: &[u64]) -> Rng {
    stream(seed, Purpose::PostNoise, keys)
}

/// The key of [`noise_rng`]`(seed, keys)` (`rng::raw` of it is that stream).
pub(crate) fn noise_key(seed: u64, keys: &[u64]) -> u64 {
    crate::rng::key(seed, Purpose::PostNoise, keys)
}

/// `f(0..total)` in parallel on `threads` workers, in order. Calls `progress(done,
/// total)` as items finish (polled every 50 ms on the calling thread, and once at the
/// end), and stops with [`Error::Stopped`] once `cancel` is set: items not yet begun are
/// skipped. The items are one parallel iterator, not rounds of chunks, so the progress
/// moves item by item and no worker waits for a round's slowest item; what each item
/// computes does not depend on it (the results come back in index order).
pub(crate) fn par_collect<T: Send>(
    threads: usize,
    total: usize,
    cancel: &AtomicBool,
    mut progress: impl FnMut(u64, u64),
    f: impl Fn(usize) -> T + Sync,
) -> Result<Vec<T>> {
    let pool = crate::evolve::run::pool(threads)?;
    let (done, finished) = (AtomicU64::new(0), AtomicBool::new(false));
    progress(0, total as u64);
    let caller = std::thread::current();
    let out = std::thread::scope(|s| {
        let work = s.spawn(|| {
            let out = pool.install(|| {
                (0..total)
                    .into_par_iter()
                    .map(|i| {
                        if cancel.load(Ordering::Relaxed) {
                            return None;
                        }
                        let r = f(i);
                        done.fetch_add(1, Ordering::Relaxed);
                        Some(r)
                    })
                    .collect::<Option<Vec<T>>>()
            });
            finished.store(true, Ordering::Release);
            caller.unpark();
            out
        });
        let mut shown = 0;
        while !finished.load(Ordering::Acquire) && !work.is_finished() {
            std::thread::park_timeout(std::time::Duration::from_millis(50));
            let d = done.load(Ordering::Relaxed);
            if d != shown && d < total as u64 {
                progress(d, total as u64);
                shown = d;
            }
        }
        work.join().unwrap_or_else(|p| std::panic::resume_unwind(p))
    });
    match out {
        Some(v) if !cancel.load(Ordering::Relaxed) => {
            progress(total as u64, total as u64);
            Ok(v)
        }
        _ => Err(Error::Stopped),
    }
}

/// A rate, 0 when nothing was counted.
pub(crate) fn rate(k: u64, n: u64) -> f64 {
    if n == 0 {
        0.0
    } else {
        k as f64 / n as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Progress moves item by item, not in one jump at the end (the lab's battery bar
    /// sat at 0 for most of a Table 2, then jumped): 40 items of 10 ms on 2 workers give
    /// values strictly between 0 and 40, in order, then 40. The results come back in
    /// index order.
    #[test]
    fn progress_moves_as_items_finish_and_results_keep_their_order() {
        let mut seen = vec![];
        let out = par_collect(
            2,
            40,
            &AtomicBool::new(false),
            |d, t| seen.push((d, t)),
            |i| {
                std::thread::sleep(std::time::Duration::from_millis(10));
                i * 3
            },
        )
        .unwrap();
        assert_eq!(out, (0..40).map(|i| i * 3).collect::<Vec<_>>());
        assert_eq!((seen.first(), seen.last()), (Some(&(0, 40)), Some(&(40, 40))));
        assert!(seen.windows(2).all(|w| w[0].0 < w[1].0), "{seen:?}");
        assert!(seen.iter().filter(|(d, _)| *d > 0 && *d < 40).count() >= 2, "{seen:?}");
    }

    /// A cancel set while items run stops the rest: the call returns `Stopped`, and the
    /// items not yet begun are not run.
    #[test]
    fn cancel_midway_stops_the_items_not_begun() {
        let cancel = AtomicBool::new(false);
        let ran = AtomicU64::new(0);
        let r = par_collect(
            2,
            200,
            &cancel,
            |d, _| {
                if d > 0 {
                    cancel.store(true, Ordering::Relaxed)
                }
            },
            |_| {
                std::thread::sleep(std::time::Duration::from_millis(5));
                ran.fetch_add(1, Ordering::Relaxed)
            },
        );
        assert!(matches!(r, Err(Error::Stopped)));
        assert!(ran.load(Ordering::Relaxed) < 200, "{}", ran.load(Ordering::Relaxed));
    }
}
