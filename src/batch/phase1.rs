//! Phase-1 evaluation on the batched kernel: the 12 lives of each genome (4 per robot
//! count) run in lanes next to the lives of the other genomes of the batch. Fitness is
//! summed per genome in the order `task::phase1::evaluate` sums it, so every genome gets
//! the same bits as there, whatever batch it was in.

use super::lives::{self, Lives, TrialSpec};
use crate::brain::CtrnnParams;
use crate::model::Model;
use crate::rng::{key, Purpose};
use crate::task::phase1::{kind_of, LIFE, SET_SIZE, TRIALS};
use crate::task::setup::TrialSetup;

/// A phase-1 job: a genome and its generation's 120 trial set-ups.
pub type Job<'a> = super::Job<'a, [TrialSetup]>;

/// The lives of set `set` (set + 1 robots) of every job: job-major, 4 lives a job.
struct SetLives<'a, 'b> {
    jobs: &'b [Job<'a>],
    set: usize,
}

const LIVES_PER_SET: usize = SET_SIZE / LIFE;

impl Lives for SetLives<'_, '_> {
    fn count(&self) -> usize {
        self.jobs.len() * LIVES_PER_SET
    }
    fn params(&self, life: usize) -> &CtrnnParams {
        &self.jobs[life / LIVES_PER_SET].params
    }
    fn trials(&self, _life: usize) -> usize {
        LIFE
    }
    fn trial(&self, life: usize, k: usize) -> TrialSpec {
        let job = &self.jobs[life / LIVES_PER_SET];
        let n = (life % LIVES_PER_SET) * LIFE + k;
        TrialSpec {
            setup: job.setups[self.set * SET_SIZE + n],
            kind: kind_of(n),
            noise_seed: key(job.seed, Purpose::SensorNoise, &[1, job.generation, job.index, self.set as u64, n as u64]),
        }
    }
}

/// The 120 trial scores of every job, in trial order (set-major), on every thread of the
/// current rayon pool (`lives::run_shared`).
pub(crate) fn scores(model: &Model, jobs: &[Job]) -> Vec<[f64; TRIALS]> {
    let mut out = vec![[0.0; TRIALS]; jobs.len()];
    for set in 0..3 {
        let lives = SetLives { jobs, set };
        let per_life = match set {
            0 => lives::run_shared::<1, _>(model, &lives),
            1 => lives::run_shared::<2, _>(model, &lives),
            _ => lives::run_shared::<3, _>(model, &lives),
        };
        for (life, outcomes) in per_life.iter().enumerate() {
            let (job, j) = (life / LIVES_PER_SET, life % LIVES_PER_SET);
            for (k, o) in outcomes.iter().enumerate() {
                out[job][set * SET_SIZE + j * LIFE + k] = o.score;
            }
        }
    }
    out
}

/// Phase-1 fitness of every job (the mean of its 120 scores, summed in trial order).
pub fn evaluate(model: &Model, jobs: &[Job]) -> Vec<f64> {
    scores(model, jobs)
        .iter()
        .map(|s| {
            let mut sum = 0.0;
            for v in s {
                sum += v;
            }
            sum / TRIALS as f64
        })
        .collect()
}
