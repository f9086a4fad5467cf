//! Phase 2 (SPEC §8): 96 trials per genome — the first 32 trials of phase-1 set 1
//! (the gate), then 32 demo/copy pairs: each of the 8 combinations (behaviour taught ×
//! light in front/behind × demonstrator left/right) 4 times, in a shuffled order.
//!
//! C-13: every set-up (the 32 individual trials, the pair order, every training trial,
//! demo-trial and copy-trial) comes from a set-up stream keyed by (seed, generation,
//! salt, …) and is the same for every genome of a generation; sensor noise is keyed by
//! (seed, generation, genome index, …). The pairs are independent (the demonstrator is
//! reset before training, the learner before every demo-trial), so the shuffled order
//! only decides which set-up streams a combination meets.

use super::copy::{copy_setup, CopySetup, CopyTrial};
use super::demo::{demo_setup, Condition, DemoEnd, DemoSetup, DemoTrial};
use super::individual::Behaviour;
use super::phase1;
use super::setup::{self, TrialSetup};
use super::training::train;
use crate::brain::{CtrnnParams, CtrnnState, Genome};
use crate::config::{CopyScore, Gate};
use crate::model::Model;
use crate::rng::{int_incl, stream, Purpose, Rng};
use serde::{Deserialize, Serialize};

/// The phase-2 evaluation exists; `evolve::run::create` accepts phase 2.
pub const IMPLEMENTED: bool = true;
/// Individual trials (the gate), demo/copy pairs, and all trials.
pub const INDIVIDUAL: usize = 32;
pub const PAIRS: usize = 32;
pub const TRIALS: usize = INDIVIDUAL + 2 * PAIRS;

/// Parts of a genome's evaluation, the fourth key of its streams.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u64)]
pub enum Part {
    Individual = 0,
    Order = 1,
    Training = 2,
    Demo = 3,
    Copy = 4,
}

/// One demo/copy pair's combination.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Pair {
    pub behaviour: Behaviour,
    pub condition: Condition,
}

/// The set-ups of one generation (shared by all genomes under C-13).
#[derive(Clone, Debug)]
pub struct Setups {
    pub individual: Vec<TrialSetup>,
    /// The 32 pairs in evaluation order.
    pub pairs: Vec<Pair>,
    seed: u64,
    generation: u64,
    salt: u64,
}

impl Setups {
    pub fn new(model: &Model, seed: u64, generation: u64, salt: u64) -> Setups {
        let individual = (0..INDIVIDUAL)
            .map(|t| {
                let mut r = stream(seed, Purpose::Setups, &[2, generation, salt, Part::Individual as u64, t as u64]);
                setup::individual(&model.cfg, 1, &mut r)
            })
            .collect();
        let mut pairs: Vec<Pair> = (0..PAIRS)
            .map(|k| Pair {
                behaviour: if k % 2 == 0 { Behaviour::Phototaxis } else { Behaviour::Antiphototaxis },
                condition: Condition::ALL[(k / 2) % 4],
            })
            .collect();
        // Fisher–Yates from the end with one set-up stream.
        let mut r = stream(seed, Purpose::Setups, &[2, generation, salt, Part::Order as u64]);
        for i in (1..PAIRS).rev() {
            let j = int_incl(&mut r, 0, i as u32) as usize;
            pairs.swap(i, j);
        }
        Setups { individual, pairs, seed, generation, salt }
    }

    fn rng(&self, part: Part, keys: &[u64]) -> Rng {
        let mut k = vec![2, self.generation, self.salt, part as u64];
        k.extend_from_slice(keys);
        stream(self.seed, Purpose::Setups, &k)
    }

    /// Training trial `k` (0-based, the tone trial included) of pair `p`, attempt `a`.
    pub fn training(&self, model: &Model, p: usize, a: u32, k: u32) -> TrialSetup {
        setup::individual(&model.cfg, 1, &mut self.rng(Part::Training, &[p as u64, a as u64, k as u64]))
    }

    /// The demo-trial of pair `p`, attempt `a` (no heading noise in evolution).
    pub fn demo(&self, model: &Model, p: usize, a: u32) -> DemoSetup {
        demo_setup(&model.cfg, self.pairs[p].condition, 0.0, &mut self.rng(Part::Demo, &[p as u64, a as u64]))
    }

    /// The copy-trial of pair `p`.
    pub fn copy(&self, model: &Model, p: usize) -> CopySetup {
        copy_setup(&model.cfg, &mut self.rng(Part::Copy, &[p as u64]))
    }
}

/// The sensor-noise stream of genome `index` for one trial of its evaluation.
pub fn noise(seed: u64, generation: u64, index: u64, part: Part, keys: &[u64]) -> Rng {
    let mut k = vec![2, generation, index, part as u64];
    k.extend_from_slice(keys);
    stream(seed, Purpose::SensorNoise, &k)
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum PairOutcome {
    /// Both trials ran and scored.
    Scored,
    /// The demonstrator could not be taught in `train_tries` tries: both trials score 0.
    TrainingFailed,
    /// The demonstrator failed in all `demo_attempts` demo-trials: both score 0.
    DemonstratorFailed,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PairResult {
    pub pair: Pair,
    pub outcome: PairOutcome,
    /// Demo-trials run (1..=demo_attempts).
    pub attempts: u32,
    /// F'' of the last attempt, and F'''.
    pub demo: f64,
    pub copy: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    pub fitness: f64,
    /// Mean F' of the 32 individual trials and how many succeeded (of 29 scored).
    pub individual_mean: f64,
    pub individual_successes: u32,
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
    let pair = setups.pairs[p];
    let cfg = &model.cfg;
    let (pk, g) = (p as u64, generation);
    let mut result = PairResult { pair, outcome: PairOutcome::DemonstratorFailed, attempts: 0, demo: 0.0, copy: 0.0 };
    for a in 0..cfg.demo_attempts {
        result.attempts = a + 1;
        let tr = train(
            model,
            params,
            pair.behaviour,
            |k| setups.training(model, p, a, k),
            |k| noise(seed, g, index, Part::Training, &[pk, a as u64, k as u64]),
        );
        let Some(trained) = tr.trained() else {
            result.outcome = PairOutcome::TrainingFailed;
            return result;
        };
        let ds = setups.demo(model, p, a);
        let dn = noise(seed, g, index, Part::Demo, &[pk, a as u64]);
        let learner = CtrnnState::reset(params);
        let mut demo = DemoTrial::new(cfg, model.sensors, params, pair.behaviour, &ds, trained, learner, dn, false);
        if demo.run() == DemoEnd::DemonstratorFailed {
            continue;
        }
        let (pose, state) = demo.learner();
        let cn = noise(seed, g, index, Part::Copy, &[pk]);
        let mut copy =
            CopyTrial::new(cfg, model.sensors, params, pair.behaviour, pose, state, &setups.copy(model, p), cn);
        copy.run();
        result.outcome = PairOutcome::Scored;
        result.demo = demo.score();
        result.copy = copy.score();
        return result;
    }
    result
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
    let ind_sum: f64 = scores.iter().sum();
    let mean = ind_sum / INDIVIDUAL as f64;
    let mut ev = Evaluation {
        fitness: 0.0,
        individual_mean: mean,
        individual_successes: successes,
        gate_passed: false,
        pairs: vec![],
    };
    if !gate_passes(model.cfg.gate, mean, successes) {
        return ev;
    }
    ev.gate_passed = true;
    ev.pairs = (0..PAIRS).map(|p| run_pair(model, params, setups, seed, generation, index, p)).collect();
    let demo_sum: f64 = ev.pairs.iter().map(|r| r.demo).sum();
    let copy_part = copy_part(model.cfg.copy_score, &ev.pairs);
    ev.fitness = (ind_sum + demo_sum + copy_part) / TRIALS as f64;
    ev
}

/// The copy-trials' contribution to the fitness sum (C-15).
pub fn copy_part(rule: CopyScore, pairs: &[PairResult]) -> f64 {
    match rule {
        CopyScore::Sum => pairs.iter().map(|r| r.copy).sum(),
        CopyScore::MinOfBehaviours => {
            let mean = |b: Behaviour| {
                let v: Vec<f64> = pairs.iter().filter(|r| r.pair.behaviour == b).map(|r| r.copy).collect();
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
