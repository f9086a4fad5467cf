//! Phase 1 (SPEC §7): 120 trials per genome — sets of 40 with 1, 2 and 3 clones; a life
//! is 10 trials; one tone per life; phototaxis before it, antiphototaxis after.

use super::individual::{IndividualTrial, TrialKind};
use super::setup::{self, TrialSetup};
use crate::brain::{CtrnnParams, CtrnnState, Genome};
use crate::model::Model;
use crate::rng::{stream, Purpose};

pub(crate) const SET_SIZE: usize = 40;
pub(crate) const LIFE: usize = 10;
/// Tone trials of a set, 0-based (the paper's 1, 15, 26, 40).
pub const TONE_TRIALS: [usize; 4] = [0, 14, 25, 39];
pub(crate) const TRIALS: usize = 3 * SET_SIZE;

/// What trial `n` (0-based, within a set) asks for.
pub fn kind_of(n: usize) -> TrialKind {
    if TONE_TRIALS.contains(&n) {
        return TrialKind::Tone;
    }
    let life = n / LIFE;
    let tone = TONE_TRIALS[life];
    if tone < n {
        TrialKind::Antiphototaxis
    } else {
        TrialKind::Phototaxis
    }
}

/// The 120 set-ups of one generation (C-13: shared by every genome). `salt` separates
/// unshared set-ups (C-13 off) and other users of the same schedule.
pub fn setups(model: &Model, seed: u64, generation: u64, salt: u64) -> Vec<TrialSetup> {
    (0..TRIALS)
        .map(|t| {
            let mut r = stream(seed, Purpose::Setups, &[1, generation, salt, t as u64]);
            setup::individual(&model.cfg, t / SET_SIZE + 1, &mut r)
        })
        .collect()
}

/// Runs the first `count` trials of one set (robots = `set + 1`) and returns their scores.
/// Used by phase 1 (count 40 per set) and by phase 2's gate (set 0, count 32).
pub fn run_set(
    model: &Model,
    params: &CtrnnParams,
    setups: &[TrialSetup],
    count: usize,
    noise_key: &[u64],
    mut each: impl FnMut(usize, &IndividualTrial),
) -> Vec<f64> {
    let mut brains = [CtrnnState::reset(params); 3];
    let mut scores = Vec::with_capacity(count);
    for (n, s) in setups.iter().take(count).enumerate() {
        if n % LIFE == 0 {
            brains = [CtrnnState::reset(params); 3];
        }
        let mut key = noise_key.to_vec();
        key.push(n as u64);
        let noise = stream(key[0], Purpose::SensorNoise, &key[1..]);
        let mut t = IndividualTrial::new(&model.cfg, model.sensors.clone(), s, kind_of(n), brains, params, noise);
        t.run();
        scores.push(t.score());
        each(n, &t);
        brains = t.brains();
    }
    scores
}

/// Phase-1 fitness of one genome: the mean of its 120 trial scores (max 108/120 = 0.9).
pub fn evaluate(model: &Model, genome: &Genome, setups: &[TrialSetup], seed: u64, generation: u64, index: u64) -> f64 {
    let params = genome.decode(model.cfg.dt);
    let mut sum = 0.0;
    for set in 0..3 {
        let s = &setups[set * SET_SIZE..(set + 1) * SET_SIZE];
        let key = [seed, 1, generation, index, set as u64];
        for v in run_set(model, &params, s, SET_SIZE, &key, |_, _| {}) {
            sum += v;
        }
    }
    sum / TRIALS as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn schedule_has_one_tone_per_life_and_18_of_each() {
        let kinds: Vec<TrialKind> = (0..SET_SIZE).map(kind_of).collect();
        for life in 0..4 {
            let tones = kinds[life * 10..life * 10 + 10].iter().filter(|k| **k == TrialKind::Tone).count();
            assert_eq!(tones, 1, "life {life}");
        }
        assert_eq!(kinds.iter().filter(|k| **k == TrialKind::Phototaxis).count(), 18);
        assert_eq!(kinds.iter().filter(|k| **k == TrialKind::Antiphototaxis).count(), 18);
        assert_eq!(kind_of(1), TrialKind::Antiphototaxis);
        assert_eq!(kind_of(13), TrialKind::Phototaxis);
        assert_eq!(kind_of(15), TrialKind::Antiphototaxis);
        assert_eq!(kind_of(38), TrialKind::Phototaxis);
    }
}
