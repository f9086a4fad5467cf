//! The 32 individual trials of a phase-2 evaluation (the gate) on the batched kernel:
//! each genome's four lives (10, 10, 10 and 2 trials, as `phase1::run_set` resets the
//! controller every 10) in lanes beside other genomes'. The demo/copy pairs that follow
//! run on the one-trial kernel (`task::phase2::finish`).

use super::lives::{self, Lives, TrialSpec};
use crate::brain::CtrnnParams;
use crate::model::Model;
use crate::rng::{key, Purpose};
use crate::task::phase1::{kind_of, LIFE};
use crate::task::phase2::{Part, Setups, INDIVIDUAL};

/// One genome's gate: its controller, its generation's set-ups and its noise keys.
pub struct Job<'a> {
    pub params: CtrnnParams,
    pub setups: &'a Setups,
    pub seed: u64,
    pub generation: u64,
    pub index: u64,
}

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

/// Per job: the 32 trial scores in order and the number of successes.
pub fn gate(model: &Model, jobs: &[Job]) -> Vec<(Vec<f64>, u32)> {
    let per_life = lives::run::<1, _>(model, &GateLives { jobs });
    per_life
        .chunks(LIVES)
        .map(|lives| {
            let scores: Vec<f64> = lives.iter().flatten().map(|o| o.score).collect();
            let successes = lives.iter().flatten().filter(|o| o.success).count() as u32;
            (scores, successes)
        })
        .collect()
}
