//! The time of one phase-1 generation of 80 random genomes (seed 1) on a thread pool.

use crate::evolve::{ga, run, store::RunInfo};
use crate::model::Model;
use crate::rng::{stream, Purpose};
use std::time::Instant;

/// Seconds for one generation at `threads` threads: the median of `reps` runs.
pub fn time(model: &Model, threads: usize, reps: usize) -> crate::Result<f64> {
    let pop: Vec<_> = (0..model.cfg.population)
        .map(|k| ga::random_genome(&mut stream(1, Purpose::InitialPopulation, &[k as u64])))
        .collect();
    time_population(model, &pop, threads, reps)
}

/// Seconds for one phase-1 generation of `pop` at `threads` threads: the median of
/// `reps` runs.
pub(crate) fn time_population(
    model: &Model,
    pop: &[crate::brain::Genome],
    threads: usize,
    reps: usize,
) -> crate::Result<f64> {
    time_generation(model, crate::phase::Phase::One, pop, threads, reps)
}

/// Seconds for one generation of phase `phase` of `pop` at `threads` threads: the median
/// of `reps` runs.
pub(crate) fn time_generation(
    model: &Model,
    phase: crate::phase::Phase,
    pop: &[crate::brain::Genome],
    threads: usize,
    reps: usize,
) -> crate::Result<f64> {
    let info = RunInfo {
        format: 0,
        mimic_version: String::new(),
        phase,
        seed: 1,
        generations: 1,
        seed_genome: None,
        config: model.cfg.clone(),
    };
    let pool = run::pool(threads)?;
    let mut t: Vec<f64> = (0..reps.max(1))
        .map(|_| {
            let t0 = Instant::now();
            std::hint::black_box(run::evaluate_generation(model, &info, pop, 0, &pool));
            t0.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    Ok(t[t.len() / 2])
}
