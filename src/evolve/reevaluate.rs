//! Re-scoring one genome over fresh evaluations (`mimic eval`): a recorded best fitness
//! is one lucky draw of set-ups and noise; its mean over N evaluations, each with its own
//! set-ups, is what the genome is worth. Evaluation r is the evaluation a run of seed
//! `seed` would give genome index 0 at generation r (shared set-ups, C-13), so every
//! number is reproducible and the same at any thread count.

use super::jobs::{self, Evaluation};
use crate::brain::Genome;
use crate::model::Model;
use crate::phase::Phase;
use crate::task::demo::Demonstrator;

/// The fitness of `genome` in `reps` fresh phase-`phase` evaluations, in order.
pub fn fitness_samples(
    model: &Model,
    phase: Phase,
    genome: &Genome,
    reps: u32,
    seed: u64,
    pool: &rayon::ThreadPool,
) -> Vec<f64> {
    fitness_samples_with(model, phase, genome, reps, seed, Demonstrator::Real, pool)
}

/// [`fitness_samples`] with demonstrator `who` in every phase-2 pair
/// (`phase2::Setups::with_demonstrator`; phase 1 has no demonstrator).
pub fn fitness_samples_with(
    model: &Model,
    phase: Phase,
    genome: &Genome,
    reps: u32,
    seed: u64,
    who: Demonstrator,
    pool: &rayon::ThreadPool,
) -> Vec<f64> {
    // Genome 0's set-ups: shared (salt 0), or its own (salt 1) without C-13.
    let salt = if model.cfg.shared_setups { 0 } else { 1 };
    let evals: Vec<Evaluation> =
        (0..reps as u64).map(|r| Evaluation { genome, generation: r, index: 0, salt }).collect();
    pool.install(|| jobs::fitnesses(model, phase, seed, &evals, who))
}

/// Mean, sample standard deviation and standard error of the mean.
pub fn summary(v: &[f64]) -> (f64, f64, f64) {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let var = if v.len() > 1 { v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0) } else { 0.0 };
    let sd = var.sqrt();
    (mean, sd, sd / n.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::evolve::ga;
    use crate::rng::{stream, Purpose};
    use crate::task::{phase1, phase2};

    /// Evaluation r is generation r's fitness of genome 0 in a run of the same seed.
    #[test]
    fn evaluation_r_is_a_runs_generation_r() {
        let model = Model::default_model();
        let g = ga::random_genome(&mut stream(4, Purpose::InitialPopulation, &[0]));
        let pool = crate::evolve::run::pool(1).unwrap();
        let v = fitness_samples(&model, Phase::One, &g, 3, 9, &pool);
        for (r, f) in v.iter().enumerate() {
            let want = phase1::evaluate(&model, &g, &phase1::setups(&model, 9, r as u64, 0), 9, r as u64, 0);
            assert_eq!(f.to_bits(), want.to_bits());
        }
        assert_ne!(v[0], v[1], "fresh set-ups give another draw");
        let shipped = crate::evolve::store::parse_genome(include_str!(
            "../../saved/replications/seed-2026/champions/phase2/agent-0.ron"
        ))
        .unwrap();
        let v2 = fitness_samples(&model, Phase::Two, &shipped.genes, 2, 9, &pool);
        for (r, f) in v2.iter().enumerate() {
            let s = phase2::Setups::new(&model, 9, r as u64, 0);
            assert_eq!(f.to_bits(), phase2::evaluate(&model, &shipped.genes, &s, 9, r as u64, 0).fitness.to_bits());
        }
        assert!(v2[0] > 0.5, "agent 0 passes the gate ({})", v2[0]);
        let (m, sd, se) = summary(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(m, 2.5);
        assert!((sd - (5.0f64 / 3.0).sqrt()).abs() < 1e-15 && (se - sd / 2.0).abs() < 1e-15);
    }
}
