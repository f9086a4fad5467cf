//! The scores of the paper's Eq. 2–6 as small pure functions (SPEC §7–8).

use crate::config::RewardRule;

/// Eq. 3 (phototaxis) per-step reward. `best` = min_{τ<t} d_τ (C-12) or d_{t−1} (literal).
#[inline(always)]
pub(crate) fn phototaxis_reward(rule: RewardRule, best: f64, prev: f64, d: f64, d0: f64, goal: f64) -> f64 {
    match rule {
        RewardRule::NewBestDistance => (best - d.max(goal)).max(0.0) / (d0 - goal),
        RewardRule::Literal => (prev - d).max(0.0) / (d0 - goal),
    }
}

/// Eq. 4 (antiphototaxis) per-step reward. `best` = max_{τ<t} d_τ (C-12) or d_{t−1}.
#[inline(always)]
pub(crate) fn antiphototaxis_reward(rule: RewardRule, best: f64, prev: f64, d: f64, d0: f64, factor: f64) -> f64 {
    let dmax = factor * d0;
    match rule {
        RewardRule::NewBestDistance => (d.min(dmax) - best).max(0.0) / (dmax - d0),
        RewardRule::Literal => (d - prev).max(0.0) / (dmax - d0),
    }
}

/// The dispersal penalty s_t (cm) from the pairwise body gaps: 0 if every robot is
/// within IR range of another; two robots: gap − range; three: the longer of the two
/// shortest gaps − range.
#[inline(always)]
pub(crate) fn dispersal(gaps: &[f64], range: f64) -> f64 {
    match gaps.len() {
        0 => 0.0,
        1 => (gaps[0] - range).max(0.0),
        _ => {
            let mut g = [gaps[0], gaps[1], gaps[2]];
            g.sort_by(|a, b| a.total_cmp(b));
            (g[1] - range).max(0.0)
        }
    }
}

/// Mean collisions per robot: every pair collision counts for both robots.
#[inline(always)]
pub(crate) fn collisions_per_robot(pair_collisions: u64, robots: usize) -> f64 {
    2.0 * pair_collisions as f64 / robots as f64
}

/// c_p = 1 − c/(2·c_max).
#[inline(always)]
pub(crate) fn collision_factor(c: f64, c_max: f64) -> f64 {
    1.0 - c / (2.0 * c_max)
}

/// Eq. 2: F' = c_p · Σ f_t (1 − tanh s_t), clamped to \[0,1\].
pub(crate) fn trial_score(cp: f64, sum: f64) -> f64 {
    (cp * sum).clamp(0.0, 1.0)
}

/// Eq. 5: F'' = c_p · (0.9 − min(ddl_max, cap)/cap + k), clamped to \[0,1\];
/// k = 0.1 if the learner reached its goal.
pub(crate) fn demo_score(cp: f64, ddl_max: f64, cap: f64, learner_reached_goal: bool) -> f64 {
    let k = if learner_reached_goal { 0.1 } else { 0.0 };
    (cp * (0.9 - ddl_max.min(cap) / cap + k)).clamp(0.0, 1.0)
}

/// Eq. 6, phototaxis: (dll0 − min dll)/(dll0 − goal), clamped.
pub fn copy_score_phototaxis(dll0: f64, min_dll: f64, goal: f64) -> f64 {
    ((dll0 - min_dll) / (dll0 - goal)).clamp(0.0, 1.0)
}

/// Eq. 6, antiphototaxis: (max dll − dll0)/(0.5·dll0), clamped.
pub fn copy_score_antiphototaxis(dll0: f64, max_dll: f64, factor: f64) -> f64 {
    ((max_dll - dll0) / ((factor - 1.0) * dll0)).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    const NB: RewardRule = RewardRule::NewBestDistance;

    /// A hand-made phototaxis path, d0 = 55: 55 → 50 → 52 → 45 → 3 (goal clipped at 5).
    #[test]
    fn eq3_on_a_hand_made_path() {
        let (d0, goal) = (55.0, 5.0);
        let path = [55.0, 50.0, 52.0, 45.0, 3.0];
        let (mut best, mut sum) = (d0, 0.0);
        let mut rewards = vec![];
        for w in path.windows(2) {
            let f = phototaxis_reward(NB, best, w[0], w[1], d0, goal);
            rewards.push(f);
            sum += f;
            best = best.min(w[1]);
        }
        // 5/50, 0 (moved away), 5/50 (52 → 45 earns only from the best, 50), 40/50.
        let want = [0.1, 0.0, 0.1, 0.8];
        for (r, w) in rewards.iter().zip(want) {
            assert!((r - w).abs() < 1e-12, "{rewards:?}");
        }
        assert!((sum - 1.0).abs() < 1e-12, "a complete approach sums to 1");
        // The literal Eq. 3 pays the 52 → 45 step in full: 7/50.
        assert!((phototaxis_reward(RewardRule::Literal, 50.0, 52.0, 45.0, d0, goal) - 0.14).abs() < 1e-12);
    }

    /// Antiphototaxis, d0 = 60 (goal 90): 60 → 70 → 65 → 75 → 95 (clipped at 90).
    #[test]
    fn eq4_on_a_hand_made_path() {
        let d0 = 60.0;
        let path = [60.0, 70.0, 65.0, 75.0, 95.0];
        let (mut best, mut sum) = (d0, 0.0);
        for w in path.windows(2) {
            sum += antiphototaxis_reward(NB, best, w[0], w[1], d0, 1.5);
            best = best.max(w[1]);
        }
        assert!((sum - 1.0).abs() < 1e-12, "{sum}");
        assert!((antiphototaxis_reward(NB, 70.0, 70.0, 73.0, d0, 1.5) - 0.1).abs() < 1e-12);
    }

    #[test]
    fn circling_earns_nothing_under_c12() {
        let d0 = 60.0;
        let (mut best, mut lit) = (d0, 0.0);
        let mut nb = 0.0;
        for t in 0..600 {
            let (prev, d) = (60.0 + (t as f64).sin(), 60.0 + (t as f64 + 1.0).sin());
            nb += phototaxis_reward(NB, best, prev, d, d0, 5.0);
            lit += phototaxis_reward(RewardRule::Literal, best, prev, d, d0, 5.0);
            best = best.min(d);
        }
        assert!(nb <= 1.0 / 55.0 + 1e-12, "only the first cm of progress pays: {nb}");
        assert!(lit > 1.5, "the literal rule pays circling: {lit}");
    }

    #[test]
    fn dispersal_for_two_and_three() {
        assert_eq!(dispersal(&[], 5.0), 0.0);
        assert_eq!(dispersal(&[4.0], 5.0), 0.0);
        assert_eq!(dispersal(&[7.5], 5.0), 2.5);
        // Three: gaps AB 1, AC 10, BC 9 → C's nearest is 9 → s = 4.
        assert_eq!(dispersal(&[1.0, 10.0, 9.0], 5.0), 4.0);
        assert_eq!(dispersal(&[1.0, 10.0, 4.0], 5.0), 0.0, "a chain is within range");
        assert!((1.0 - (2.5f64).tanh()) < 0.02);
    }

    #[test]
    fn collision_penalty() {
        // 5 pair collisions among 2 robots = 5 each; c_p = 1 − 5/40.
        let c = collisions_per_robot(5, 2);
        assert_eq!(c, 5.0);
        assert_eq!(collision_factor(c, 20.0), 0.875);
        assert_eq!(collisions_per_robot(3, 3), 2.0);
        assert!((trial_score(0.875, 0.8) - 0.7).abs() < 1e-15);
        assert_eq!(trial_score(1.0, 1.3), 1.0);
    }

    #[test]
    fn eq5_and_eq6() {
        assert!((demo_score(1.0, 10.0, 100.0, true) - 0.9).abs() < 1e-12);
        assert!((demo_score(1.0, 10.0, 100.0, false) - 0.8).abs() < 1e-12);
        assert_eq!(demo_score(1.0, 150.0, 100.0, false), 0.0);
        assert!((demo_score(0.5, 0.0, 100.0, true) - 0.5).abs() < 1e-12);
        assert!((copy_score_phototaxis(55.0, 30.0, 5.0) - 0.5).abs() < 1e-12);
        assert_eq!(copy_score_phototaxis(55.0, 2.0, 5.0), 1.0);
        assert!((copy_score_antiphototaxis(60.0, 75.0, 1.5) - 0.5).abs() < 1e-12);
        assert_eq!(copy_score_antiphototaxis(60.0, 50.0, 1.5), 0.0);
    }
}
