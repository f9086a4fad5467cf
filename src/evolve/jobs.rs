//! The one way evolution's evaluations become jobs of the batched kernel: a list of
//! (genome, generation, index, set-up salt), keyed as a run keys them, turned into phase-1
//! or phase-2 jobs on set-ups drawn once per distinct (generation, salt), and evaluated
//! together. A run's generation (`run::evaluate_generation`) and the re-scoring of one
//! genome (`reevaluate`) both use it, so a re-scored evaluation r is by construction
//! what a run would give at generation r.

use crate::batch;
use crate::brain::Genome;
use crate::model::Model;
use crate::phase::Phase;
use crate::task::demo::Demonstrator;
use crate::task::{phase1, phase2};
use rayon::prelude::*;

/// One evaluation: `genome` as genome `index` of generation `generation`, on the set-ups
/// drawn with `salt` (0 when the generation's genomes share them, C-13; else its own).
pub(crate) struct Evaluation<'g> {
    pub genome: &'g Genome,
    pub generation: u64,
    pub index: u64,
    pub salt: u64,
}

/// The distinct (generation, salt) keys of `evals` in first-seen order, and each
/// evaluation's position among them.
fn setup_keys(evals: &[Evaluation]) -> (Vec<(u64, u64)>, Vec<usize>) {
    let mut keys: Vec<(u64, u64)> = vec![];
    let mut at = std::collections::HashMap::new();
    let which = evals
        .iter()
        .map(|e| {
            *at.entry((e.generation, e.salt)).or_insert_with(|| {
                keys.push((e.generation, e.salt));
                keys.len() - 1
            })
        })
        .collect();
    (keys, which)
}

/// The fitness of each of `evals` in phase `phase` of a run of seed `seed`, in order, with
/// demonstrator `who` in every phase-2 pair (`phase2::Setups::with_demonstrator`; `Real` is
/// a run's; phase 1 has none). Call it inside the pool that should run it.
pub(crate) fn fitnesses(model: &Model, phase: Phase, seed: u64, evals: &[Evaluation], who: Demonstrator) -> Vec<f64> {
    let (keys, which) = setup_keys(evals);
    match phase {
        Phase::One => {
            let setups: Vec<Vec<_>> = keys.par_iter().map(|&(g, salt)| phase1::setups(model, seed, g, salt)).collect();
            // All genomes go to the batched kernel at once; every thread's lanes take lives
            // from one queue. Each genome's fitness is its own bits, whatever the lane or
            // thread its lives ran in.
            let jobs = jobs(model, seed, evals, &which, |k| setups[k].as_slice());
            batch::phase1::evaluate(model, &jobs)
        }
        Phase::Two => {
            let setups: Vec<phase2::Setups> = keys
                .par_iter()
                .map(|&(g, salt)| phase2::Setups::new(model, seed, g, salt).with_demonstrator(who))
                .collect();
            let jobs = jobs(model, seed, evals, &which, |k| &setups[k]);
            // The gates in lanes, then the demo/copy pairs of the genomes that passed.
            batch::phase2::evaluate(model, &jobs).iter().map(|e| e.fitness).collect()
        }
    }
}

/// Each of `evals` as a job of the batched kernel, on the set-ups `setups` gives for its
/// key (`which`).
fn jobs<'s, S: ?Sized>(
    model: &Model,
    seed: u64,
    evals: &[Evaluation],
    which: &[usize],
    setups: impl Fn(usize) -> &'s S,
) -> Vec<batch::Job<'s, S>> {
    evals
        .iter()
        .zip(which)
        .map(|(e, &k)| batch::Job {
            params: e.genome.decode(model.cfg.dt),
            setups: setups(k),
            seed,
            generation: e.generation,
            index: e.index,
        })
        .collect()
}
