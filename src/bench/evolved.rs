//! The real workload, as a replication spends its time: 200 fresh phase-1 evaluations of
//! an evolved genome (the shipped seeding genome seed-0, embedded), and one phase-1
//! generation of an evolved population (seed-0 and 79 of its mutants), which stays
//! together and so within IR range far more than W1's random genome.

use crate::brain::Genome;
use crate::evolve::{ga, reevaluate, run};
use crate::model::Model;
use crate::rng::{stream, Purpose};
use std::time::Instant;

/// saved/replications/seed-2026/champions/phase1/seed-0.ron, embedded so `mimic bench`
/// runs anywhere.
const SEED0: &str = include_str!("../../saved/replications/seed-2026/champions/phase1/seed-0.ron");

/// The evolved phase-1 genome `mimic bench` times (the phase-1 champion seed-0 of the
/// shipped seed-2026 replication), embedded in the binary.
pub fn seed0() -> Genome {
    crate::evolve::store::parse_genome(SEED0).expect("the embedded seed-0 genome parses").genes
}

/// Seconds for `evals` fresh phase-1 evaluations of seed-0 on `threads` threads.
pub fn eval_seed0(model: &Model, evals: u32, threads: usize) -> crate::Result<f64> {
    let pool = run::pool(threads)?;
    let g = seed0();
    let t0 = Instant::now();
    std::hint::black_box(reevaluate::fitness_samples(model, crate::Phase::One, &g, evals, 1, &pool));
    Ok(t0.elapsed().as_secs_f64())
}

/// seed-0 and 79 of its mutants.
pub(crate) fn population(model: &Model) -> Vec<Genome> {
    let g = seed0();
    let mut pop = vec![g.clone()];
    pop.extend(ga::mutants(&model.cfg, &g, model.cfg.population - 1, &mut stream(1, Purpose::SeedMutants, &[])));
    pop
}

/// Seconds for one phase-1 generation of `population` at `threads` threads: the median
/// of `reps` runs.
pub fn generation(model: &Model, threads: usize, reps: usize) -> crate::Result<f64> {
    super::generation::time_population(model, &population(model), threads, reps)
}
