//! Is it imitation? The causal criterion (runs/replicate-7021-controls/PLAN.md, written
//! before that replication's batteries): an agent imitates antiphototaxis in a condition
//! when its antiphototaxis S after the real demonstrator beats, by the margins below,
//! S after a ghost (no robot to sense, §9's control), S after a still probe and S after
//! the held-out moving probe (the random walk). A run imitates when its agent does in
//! all four conditions. The old rule (the ghost alone) counts a presence cue as
//! imitation, since the ghost removes the robot as well as what it does.
//! Counts of runs get Wilson 95 % intervals.

use crate::posteval::interval::wilson;
use serde::{Deserialize, Serialize};

/// S − S_control at or above which a condition passes (both rules).
pub(crate) const CONTROL_GAP: f64 = 0.8;
/// S − S_still and S − S_moving at or above which a condition passes (the causal rule).
pub(crate) const PROBE_GAP: f64 = 0.5;

/// One agent's antiphototaxis rates, FL FR BL BR: after the real demonstrator, a ghost,
/// a still probe and the random-walk probe.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct AntiRates {
    pub(crate) s: [f64; 4],
    pub(crate) s_control: [f64; 4],
    pub(crate) s_still: [f64; 4],
    pub(crate) s_moving: [f64; 4],
}

impl AntiRates {
    /// The old rule in condition `c`: S − S_control ≥ 0.8.
    pub(crate) fn old_in(&self, c: usize) -> bool {
        self.s[c] - self.s_control[c] >= CONTROL_GAP
    }

    /// The causal rule in condition `c`: the old rule, S − S_still ≥ 0.5 and S − S_moving ≥ 0.5.
    pub(crate) fn causal_in(&self, c: usize) -> bool {
        self.old_in(c) && self.s[c] - self.s_still[c] >= PROBE_GAP && self.s[c] - self.s_moving[c] >= PROBE_GAP
    }

    /// The conditions (of 4) that pass the causal rule.
    pub(crate) fn causal_conditions(&self) -> usize {
        (0..4).filter(|&c| self.causal_in(c)).count()
    }

    /// Imitates antiphototaxis: the causal rule in all four conditions.
    pub(crate) fn imitates(&self) -> bool {
        self.causal_conditions() == 4
    }

    /// The old rule in all four conditions.
    pub(crate) fn imitates_old_rule(&self) -> bool {
        (0..4).all(|c| self.old_in(c))
    }
}

/// A count of `k` of `n` runs with its Wilson 95 % interval, [lo, hi] (None for n = 0).
pub(crate) fn count_ci(k: u32, n: u32) -> Option<[f64; 2]> {
    (n > 0).then(|| {
        let (lo, hi) = wilson(k as f64 / n as f64, n as f64);
        [lo, hi]
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rates(s: f64, control: f64, still: f64, moving: f64) -> AntiRates {
        AntiRates { s: [s; 4], s_control: [control; 4], s_still: [still; 4], s_moving: [moving; 4] }
    }

    /// Seed 7021's shipped agent 1 (S ≈ 1, S_control 0, S_still ≈ 1) passes the old rule
    /// and fails the causal one: a presence cue.
    #[test]
    fn a_presence_cue_passes_the_old_rule_only() {
        let cue = AntiRates {
            s: [1.000, 0.970, 1.000, 0.972],
            s_control: [0.0; 4],
            s_still: [1.000, 0.978, 1.000, 0.970],
            s_moving: [0.9; 4],
        };
        assert!(cue.imitates_old_rule());
        assert!(!cue.imitates());
        assert_eq!(cue.causal_conditions(), 0);
    }

    #[test]
    fn each_control_can_fail_a_condition() {
        assert!(rates(0.95, 0.1, 0.3, 0.4).imitates());
        assert!(!rates(0.95, 0.2, 0.3, 0.4).imitates(), "ghost gap 0.75 < 0.8");
        assert!(!rates(0.95, 0.1, 0.5, 0.4).imitates(), "still gap 0.45 < 0.5");
        assert!(!rates(0.95, 0.1, 0.3, 0.46).imitates(), "moving gap 0.49 < 0.5");
        let mut one_short = rates(0.95, 0.1, 0.3, 0.4);
        one_short.s_still[2] = 0.9;
        assert_eq!(one_short.causal_conditions(), 3);
        assert!(!one_short.imitates());
    }

    /// Wilson's interval by hand for 0 of 12 and 3 of 12 (z = 1.96).
    #[test]
    fn wilson_intervals_of_run_counts() {
        let [lo, hi] = count_ci(0, 12).unwrap();
        // 0/12: upper = z²/(n + z²) = 3.8415/15.8415.
        assert_eq!(lo, 0.0);
        assert!((hi - 0.24249).abs() < 1e-4, "{hi}");
        let [lo, hi] = count_ci(3, 12).unwrap();
        assert!((lo - 0.0889).abs() < 1e-3 && (hi - 0.5324).abs() < 1e-3, "{lo} {hi}");
        assert_eq!(count_ci(0, 0), None);
    }
}
