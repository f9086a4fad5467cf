//! A phase-2 evaluation on the batched kernel. The 32 individual trials (the gate): each
//! genome's four lives (10, 10, 10 and 2 trials, as `phase1::run_set` resets the
//! controller every 10) in lanes beside other genomes'. Then the 32 demo/copy pairs of
//! every genome that passed, as episodes in lanes (`batch::episodes`). The fitness is
//! summed as `task::phase2::finish` sums it, so every genome gets the bits of
//! `task::phase2::evaluate`, whatever batch it was in.

use super::lives::{self, Lives, TrialSpec};
use crate::brain::CtrnnParams;
use crate::model::Model;
use crate::rng::{key, Purpose};
use crate::task::phase1::{kind_of, LIFE};
use crate::task::phase2::{self, Evaluation, PairResult, Part, Setups, INDIVIDUAL, PAIRS};
use rayon::prelude::*;

/// A phase-2 job: a genome and its generation's set-ups.
pub type Job<'a> = super::Job<'a, Setups>;

const LIVES: usize = INDIVIDUAL.div_ceil(LIFE);

struct GateLives<'a, 'b> {
    jobs: &'b [Job<'a>],
}

impl Lives for GateLives<'_, '_> {
    fn count(&self) -> usize {
        self.jobs.len() * LIVES
    }
    fn params(&self, life: usize) -> &CtrnnParams {
        &self.jobs[life / LIVES].params
    }
    fn trials(&self, life: usize) -> usize {
        (INDIVIDUAL - (life % LIVES) * LIFE).min(LIFE)
    }
    fn trial(&self, life: usize, k: usize) -> TrialSpec {
        let job = &self.jobs[life / LIVES];
        let n = (life % LIVES) * LIFE + k;
        TrialSpec {
            setup: job.setups.individual[n],
            kind: kind_of(n),
            noise_seed: key(
                job.seed,
                Purpose::SensorNoise,
                &[2, job.generation, job.index, Part::Individual as u64, n as u64],
            ),
        }
    }
}

/// Per job: the 32 trial scores in order and the number of successes (on every thread of
/// the current rayon pool, `lives::run_shared`).
pub fn gate(model: &Model, jobs: &[Job]) -> Vec<(Vec<f64>, u32)> {
    let per_life = lives::run_shared::<1, _>(model, &GateLives { jobs });
    per_life
        .chunks(LIVES)
        .map(|lives| {
            let scores: Vec<f64> = lives.iter().flatten().map(|o| o.score).collect();
            let successes = lives.iter().flatten().filter(|o| o.success).count() as u32;
            (scores, successes)
        })
        .collect()
}

/// The demo/copy pairs `units` (job, pair) in lanes, on every thread of the current
/// rayon pool (`episodes::run_shared`): their results in order.
pub(crate) fn pairs(model: &Model, jobs: &[Job], units: &[(usize, usize)]) -> Vec<PairResult> {
    let mut episodes: Vec<_> = units
        .par_iter()
        .map(|&(j, p)| {
            let job = &jobs[j];
            phase2::pair_episode(model, &job.params, job.setups, job.index, p)
        })
        .collect();
    super::episodes::run_shared(model, &mut episodes);
    episodes.par_iter().map(phase2::pair_result).collect()
}

/// Every job's phase-2 evaluation, in parallel on the current rayon pool (the gates of
/// all jobs from one queue, then the pairs of the jobs that passed). The bits of
/// `task::phase2::evaluate` for each job, whatever the chunks and threads.
pub fn evaluate(model: &Model, jobs: &[Job]) -> Vec<Evaluation> {
    let gates: Vec<(Vec<f64>, u32)> = gate(model, jobs);
    let mut evs: Vec<Evaluation> = gates.iter().map(|(s, n)| phase2::gated(model, s, *n)).collect();
    let units: Vec<(usize, usize)> =
        (0..jobs.len()).filter(|&j| evs[j].gate_passed).flat_map(|j| (0..PAIRS).map(move |p| (j, p))).collect();
    let results: Vec<PairResult> = pairs(model, jobs, &units);
    let mut results = results.into_iter();
    for (j, ev) in evs.iter_mut().enumerate() {
        if ev.gate_passed {
            let mine: Vec<PairResult> = results.by_ref().take(PAIRS).collect();
            phase2::close(model, ev, &gates[j].0, mine);
        }
    }
    evs
}
