//! Phase 2 (SPEC §8): 96 trials per genome — the first 32 trials of phase-1 set 1
//! (the gate), then 32 demo/copy pairs: each of the 8 combinations (behaviour taught ×
//! light in front/behind × demonstrator left/right) 4 times, in a shuffled order. Under
//! `Phase2Fitness::Controls` 8 of the 16 phototaxis pairs are probe pairs instead
//! (`Pair::of`).
//!
//! C-13: every set-up (the 32 individual trials, the pair order, every training trial,
//! demo-trial and copy-trial) comes from a set-up stream keyed by (seed, generation,
//! salt, …) and is the same for every genome of a generation; sensor noise is keyed by
//! (seed, generation, genome index, …). The pairs are independent (the demonstrator is
//! reset before training, the learner before every demo-trial), so the shuffled order
//! only decides which set-up streams a combination meets.

use super::copy::{copy_setup, CopySetup};
use super::demo::{demo_setup, Condition, DemoSetup, Demonstrator};
use super::episode::{Episode, Rules, Source};
use super::individual::Behaviour;
use super::phase1;
use super::setup::{self, TrialSetup};
use crate::brain::{CtrnnParams, Genome};
use crate::config::{Config, CopyScore, Gate, Phase2Fitness};
use crate::model::Model;
use crate::rng::{int_incl, key, stream, Purpose, Rng};
use serde::{Deserialize, Serialize};

/// Individual trials (the gate), demo/copy pairs, and all trials.
pub(crate) const INDIVIDUAL: usize = 32;
pub(crate) const PAIRS: usize = 32;
pub(crate) const TRIALS: usize = INDIVIDUAL + 2 * PAIRS;

/// Parts of a genome's evaluation, the fourth key of its streams.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u64)]
pub(crate) enum Part {
    Individual = 0,
    Order = 1,
    Training = 2,
    Demo = 3,
    Copy = 4,
    /// A probe demonstrator's script (the `controls` fitness; set-up purpose).
    Probe = 5,
}

/// One demo/copy pair's combination.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Pair {
    /// What the demonstrator is taught.
    pub behaviour: Behaviour,
    /// Where the light is and which side the demonstrator starts on.
    pub condition: Condition,
    /// Who drives in the demo-trial: the taught demonstrator (always, under the paper's
    /// fitness) or a probe (`Phase2Fitness::Controls`).
    #[serde(default, skip_serializing_if = "is_real")]
    pub demonstrator: Demonstrator,
}

fn is_real(d: &Demonstrator) -> bool {
    *d == Demonstrator::Real
}

impl Pair {
    /// A pair with the taught demonstrator.
    pub fn real(behaviour: Behaviour, condition: Condition) -> Pair {
        Pair { behaviour, condition, demonstrator: Demonstrator::Real }
    }

    /// The behaviour its copy-trial is run and scored as: the one taught, or after a
    /// probe, phototaxis (`Rules::phase2_with`).
    pub fn copied_as(&self) -> Behaviour {
        Rules::phase2_with_behaviour(self.demonstrator, self.behaviour)
    }

    /// Pair `k` of 32 (before the shuffle) under `fitness`. The paper's: behaviour by k's
    /// parity, condition by (k / 2) mod 4, so each of the 8 combinations 4 times.
    /// `Controls` keeps the 16 antiphototaxis pairs (odd k) and, of the 4 even k of
    /// each condition (m = k / 8 = 0..3), keeps m = 0, 1 as phototaxis pairs and gives
    /// m = 2 a still and m = 3 a circling probe (taught antiphototaxis; copied as
    /// phototaxis).
    pub(crate) fn of(fitness: Phase2Fitness, k: usize) -> Pair {
        let behaviour = if k.is_multiple_of(2) { Behaviour::Phototaxis } else { Behaviour::Antiphototaxis };
        let condition = Condition::ALL[(k / 2) % 4];
        match (fitness, k % 2, k / 8) {
            (Phase2Fitness::Controls, 0, 2) => {
                Pair { behaviour: Behaviour::Antiphototaxis, condition, demonstrator: Demonstrator::Still }
            }
            (Phase2Fitness::Controls, 0, 3) => {
                Pair { behaviour: Behaviour::Antiphototaxis, condition, demonstrator: Demonstrator::Circle }
            }
            _ => Pair::real(behaviour, condition),
        }
    }
}

/// The set-ups of one generation (shared by all genomes under C-13).
#[derive(Clone, Debug)]
pub struct Setups {
    /// The 32 individual trials' set-ups, in order.
    pub individual: Vec<TrialSetup>,
    /// The 32 pairs in evaluation order.
    pub pairs: Vec<Pair>,
    seed: u64,
    generation: u64,
    salt: u64,
}

impl Setups {
    /// The set-ups of generation `generation` of the run seeded `seed`: salt 0 for the set-ups
    /// the generation's genomes share (C-13), salt i + 1 for genome i's own when they are
    /// not shared.
    pub fn new(model: &Model, seed: u64, generation: u64, salt: u64) -> Setups {
        let individual = (0..INDIVIDUAL)
            .map(|t| {
                let mut r = stream(seed, Purpose::Setups, &[2, generation, salt, Part::Individual as u64, t as u64]);
                setup::individual(&model.cfg, 1, &mut r)
            })
            .collect();
        let mut pairs: Vec<Pair> = (0..PAIRS).map(|k| Pair::of(model.cfg.phase2_fitness, k)).collect();
        // Fisher–Yates from the end with one set-up stream.
        let mut r = stream(seed, Purpose::Setups, &[2, generation, salt, Part::Order as u64]);
        for i in (1..PAIRS).rev() {
            let j = int_incl(&mut r, 0, i as u32) as usize;
            pairs.swap(i, j);
        }
        Setups { individual, pairs, seed, generation, salt }
    }

    /// These set-ups with demonstrator `d` in every pair's demo-trial (`mimic eval
    /// --demonstrator`): a probe or a ghost everywhere, after which each copy-trial is run
    /// and scored as phototaxis (`Rules::phase2_with`); `Real` leaves the schedule as it is.
    pub(crate) fn with_demonstrator(mut self, d: Demonstrator) -> Setups {
        if d != Demonstrator::Real {
            for p in &mut self.pairs {
                p.demonstrator = d;
            }
        }
        self
    }

    /// The set-up and noise source of pair `p` for genome `index`.
    pub(crate) fn pair_source(&self, p: usize, index: u64) -> PairSource {
        PairSource { seed: self.seed, generation: self.generation, salt: self.salt, index, p, pair: self.pairs[p] }
    }

    /// The demo-trial of pair `p`, attempt `a` (no heading noise in evolution).
    pub fn demo(&self, model: &Model, p: usize, a: u32) -> DemoSetup {
        self.pair_source(p, 0).demo(&model.cfg, a).0
    }
}

/// Set-ups (shared, keyed by seed, generation, salt, pair) and noise (keyed by genome
/// index) of one demo/copy pair. Phase 2 has one copy-trial per pair, so its key is
/// the pair alone.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PairSource {
    pub(crate) seed: u64,
    pub(crate) generation: u64,
    pub(crate) salt: u64,
    pub(crate) index: u64,
    pub(crate) p: usize,
    pub(crate) pair: Pair,
}

impl PairSource {
    fn rng(&self, part: Part, keys: &[u64]) -> Rng {
        let mut k = vec![2, self.generation, self.salt, part as u64];
        k.extend_from_slice(keys);
        stream(self.seed, Purpose::Setups, &k)
    }
}

impl Source for PairSource {
    fn training(&self, cfg: &Config, a: u32, k: u32) -> (TrialSetup, u64) {
        let keys = [self.p as u64, a as u64, k as u64];
        let s = setup::individual(cfg, 1, &mut self.rng(Part::Training, &keys));
        (s, noise_key(self.seed, self.generation, self.index, Part::Training, &keys))
    }
    fn demo(&self, cfg: &Config, a: u32) -> (DemoSetup, u64) {
        let keys = [self.p as u64, a as u64];
        let s = demo_setup(cfg, self.pair.condition, 0.0, &mut self.rng(Part::Demo, &keys));
        (s, noise_key(self.seed, self.generation, self.index, Part::Demo, &keys))
    }
    fn copy(&self, cfg: &Config, _k: usize) -> (CopySetup, u64) {
        let keys = [self.p as u64];
        let s = copy_setup(cfg, &mut self.rng(Part::Copy, &keys));
        (s, noise_key(self.seed, self.generation, self.index, Part::Copy, &keys))
    }
    fn probe(&self, a: u32) -> u64 {
        key(self.seed, Purpose::Setups, &[2, self.generation, self.salt, Part::Probe as u64, self.p as u64, a as u64])
    }
}

/// The key of genome `index`'s sensor-noise stream for one trial of its evaluation
/// (`rng::raw` of it is the stream).
pub(crate) fn noise_key(seed: u64, generation: u64, index: u64, part: Part, keys: &[u64]) -> u64 {
    let mut k = vec![2, generation, index, part as u64];
    k.extend_from_slice(keys);
    key(seed, Purpose::SensorNoise, &k)
}

/// Scored, TrainingFailed (both trials 0) or DemonstratorFailed (both 0).
pub use super::episode::Outcome as PairOutcome;

/// One demo/copy pair of a phase-2 evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PairResult {
    /// The pair's combination.
    pub pair: Pair,
    /// How its episode ended.
    pub outcome: PairOutcome,
    /// Demo-trials run (1..=demo_attempts).
    pub attempts: u32,
    /// F'' of the last attempt, and F'''.
    pub demo: f64,
    /// F''' (Eq. 6): the copy-trials' score.
    pub copy: f64,
}

/// A phase-2 genome's evaluation: its fitness and what it is made of.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// The fitness the GA ranks by (the configured `phase2_fitness`).
    pub fitness: f64,
    /// Mean F' of the 32 individual trials and how many succeeded (of 29 scored).
    pub individual_mean: f64,
    pub(crate) individual_successes: u32,
    /// The genome passed the gate of individual trials, so its pairs were run.
    pub gate_passed: bool,
    /// Empty when the gate stopped the evaluation.
    pub pairs: Vec<PairResult>,
}

/// Whether the 32 individual trials open the social trials.
pub fn gate_passes(gate: Gate, mean: f64, successes: u32) -> bool {
    match gate {
        Gate::MeanScore(t) => mean > t,
        Gate::Successes(n) => successes >= n,
    }
}

/// The steppable episode of pair `p` for genome `index` (what [`run_pair`] runs).
pub fn pair_episode(model: &Model, params: &CtrnnParams, setups: &Setups, index: u64, p: usize) -> Episode<PairSource> {
    let source = setups.pair_source(p, index);
    let rules = Rules::phase2_with(&model.cfg, source.pair.demonstrator);
    Episode::new(model, params, source.pair.behaviour, rules, source)
}

/// One demo/copy pair: teach (C-9), demo (C-10 attempts), copy.
pub fn run_pair(
    model: &Model,
    params: &CtrnnParams,
    setups: &Setups,
    seed: u64,
    generation: u64,
    index: u64,
    p: usize,
) -> PairResult {
    debug_assert!(setups.seed == seed && setups.generation == generation);
    let mut e = pair_episode(model, params, setups, index, p);
    e.run();
    pair_result(&e)
}

/// The result of a finished pair episode.
pub fn pair_result(e: &Episode<PairSource>) -> PairResult {
    let outcome = e.outcome.expect("episode over");
    let scored = outcome == PairOutcome::Scored;
    PairResult {
        pair: e.source.pair,
        outcome,
        attempts: e.attempts,
        demo: if scored { e.demo.map(|d| d.score).unwrap_or(0.0) } else { 0.0 },
        copy: if scored { e.copy_scores.first().copied().unwrap_or(0.0) } else { 0.0 },
    }
}

/// Phase-2 fitness of genome `index` (maximum (29 + 32 + 32)/96 ≈ 0.97).
pub fn evaluate(model: &Model, genome: &Genome, setups: &Setups, seed: u64, generation: u64, index: u64) -> Evaluation {
    let params = genome.decode(model.cfg.dt);
    evaluate_params(model, &params, setups, seed, generation, index)
}

/// [`evaluate`] on decoded parameters (tests build controllers by hand).
pub fn evaluate_params(
    model: &Model,
    params: &CtrnnParams,
    setups: &Setups,
    seed: u64,
    generation: u64,
    index: u64,
) -> Evaluation {
    let mut successes = 0;
    let key = [seed, 2, generation, index, Part::Individual as u64];
    let scores = phase1::run_set(model, params, &setups.individual, INDIVIDUAL, &key, |_, t| {
        successes += t.success() as u32;
    });
    debug_assert!(setups.seed == seed && setups.generation == generation);
    finish(model, params, setups, index, &scores, successes)
}

/// The rest of [`evaluate_params`] once the 32 individual trials have scored `scores`
/// with `successes` successes: the gate, then the 32 demo/copy pairs.
pub fn finish(
    model: &Model,
    params: &CtrnnParams,
    setups: &Setups,
    index: u64,
    scores: &[f64],
    successes: u32,
) -> Evaluation {
    let (seed, generation) = (setups.seed, setups.generation);
    let mut ev = gated(model, scores, successes);
    if ev.gate_passed {
        let pairs = (0..PAIRS).map(|p| run_pair(model, params, setups, seed, generation, index, p)).collect();
        close(model, &mut ev, scores, pairs);
    }
    ev
}

/// The evaluation after its 32 individual trials: their mean and successes, and whether
/// they open the pairs (fitness 0 until [`close`]).
pub(crate) fn gated(model: &Model, scores: &[f64], successes: u32) -> Evaluation {
    let ind_sum: f64 = scores.iter().sum();
    let mean = ind_sum / INDIVIDUAL as f64;
    Evaluation {
        fitness: 0.0,
        individual_mean: mean,
        individual_successes: successes,
        gate_passed: gate_passes(model.cfg.gate, mean, successes),
        pairs: vec![],
    }
}

/// A gated evaluation takes its 32 pair results (in pair order) and its fitness.
pub(crate) fn close(model: &Model, ev: &mut Evaluation, scores: &[f64], pairs: Vec<PairResult>) {
    debug_assert!(ev.gate_passed && pairs.len() == PAIRS);
    let ind_sum: f64 = scores.iter().sum();
    ev.pairs = pairs;
    let demo_sum: f64 = ev.pairs.iter().map(|r| r.demo).sum();
    let copy_part = copy_part(model.cfg.copy_score, &ev.pairs);
    ev.fitness = (ind_sum + demo_sum + copy_part) / TRIALS as f64;
}

/// The copy-trials' contribution to the fitness sum (C-15).
pub fn copy_part(rule: CopyScore, pairs: &[PairResult]) -> f64 {
    match rule {
        CopyScore::Sum => pairs.iter().map(|r| r.copy).sum(),
        CopyScore::MinOfBehaviours => {
            let mean = |b: Behaviour| {
                let v: Vec<f64> = pairs.iter().filter(|r| r.pair.copied_as() == b).map(|r| r.copy).collect();
                if v.is_empty() {
                    0.0
                } else {
                    v.iter().sum::<f64>() / v.len() as f64
                }
            };
            pairs.len() as f64 * mean(Behaviour::Phototaxis).min(mean(Behaviour::Antiphototaxis))
        }
    }
}
