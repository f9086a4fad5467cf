//! How full the lanes ran, for `mimic bench`: every lane set stepped counts [`LANES`]
//! lane-steps, of which those of lanes running a trial are *live*, and each live lane of
//! a set of N robots is N robot-steps. The schedulers (`lives`, `episodes`) add their
//! counts once per call, so counting costs nothing per step; the totals are process-wide
//! and `take` reads and clears them.

use super::LANES;
use std::sync::atomic::{AtomicU64, Ordering::Relaxed};

static STEPPED: AtomicU64 = AtomicU64::new(0);
static LIVE: AtomicU64 = AtomicU64::new(0);
static ROBOT_STEPS: AtomicU64 = AtomicU64::new(0);

/// Lane-steps stepped, of them live, and robot-steps, since the last `take`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    pub(crate) stepped: u64,
    pub(crate) live: u64,
    pub(crate) robot_steps: u64,
}

impl Counts {
    /// Live lane-steps over lane-steps stepped (1: no lane ever idle).
    pub fn occupancy(&self) -> f64 {
        self.live as f64 / self.stepped.max(1) as f64
    }

    /// One step of a set of `robots`-robot lanes with `live` of its lanes running a trial.
    pub(crate) fn step(&mut self, robots: usize, live: usize) {
        self.stepped += LANES as u64;
        self.live += live as u64;
        self.robot_steps += (robots * live) as u64;
    }

    /// Adds these counts to the process-wide totals.
    pub(crate) fn publish(self) {
        STEPPED.fetch_add(self.stepped, Relaxed);
        LIVE.fetch_add(self.live, Relaxed);
        ROBOT_STEPS.fetch_add(self.robot_steps, Relaxed);
    }
}

/// The totals since the last call, cleared.
pub(crate) fn take() -> Counts {
    Counts { stepped: STEPPED.swap(0, Relaxed), live: LIVE.swap(0, Relaxed), robot_steps: ROBOT_STEPS.swap(0, Relaxed) }
}
