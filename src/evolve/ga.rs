//! The generational GA of SPEC §6: elitism, roulette-wheel selection, one-point
//! crossover (C-6), Gaussian mutation, clamping to \[0,1\].

use crate::brain::{Genome, GENES};
use crate::config::Config;
use crate::rng::{normal, u01, Rng};

/// Indices of the population from best to worst (ties: lower index first).
pub fn ranking(fitness: &[f64]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..fitness.len()).collect();
    idx.sort_by(|&a, &b| fitness[b].total_cmp(&fitness[a]).then(a.cmp(&b)));
    idx
}

/// Fitness-proportional pick; uniform when every fitness is 0.
#[allow(clippy::neg_cmp_op_on_partial_ord)] // `!(a < b)` on purpose: true for NaN, where `a >= b` is not
pub(crate) fn roulette(fitness: &[f64], rng: &mut Rng) -> usize {
    let total: f64 = fitness.iter().sum();
    let u = u01(rng);
    if !(total > 0.0) {
        return ((u * fitness.len() as f64) as usize).min(fitness.len() - 1);
    }
    let target = u * total;
    let mut acc = 0.0;
    for (i, f) in fitness.iter().enumerate() {
        acc += f;
        if acc > target {
            return i;
        }
    }
    fitness.iter().rposition(|&f| f > 0.0).unwrap_or(fitness.len() - 1)
}

/// Each gene with probability p gets N(0, σ); then every gene is clamped to \[0,1\].
pub(crate) fn mutate(genes: &mut [f64], p: f64, sigma: f64, rng: &mut Rng) {
    for g in genes.iter_mut() {
        if u01(rng) < p {
            *g += sigma * normal(rng);
        }
        *g = g.clamp(0.0, 1.0);
    }
}

/// One-point crossover: genes from the cut on come from `b`.
pub(crate) fn crossover(a: &[f64], b: &[f64], rng: &mut Rng) -> Vec<f64> {
    let cut = 1 + ((u01(rng) * (GENES - 1) as f64) as usize).min(GENES - 2);
    a[..cut].iter().chain(b[cut..].iter()).copied().collect()
}

/// The next population: the elite unchanged (best first), then children.
pub(crate) fn next_generation(cfg: &Config, pop: &[Genome], fitness: &[f64], rng: &mut Rng) -> Vec<Genome> {
    let order = ranking(fitness);
    let mut next: Vec<Genome> = order.iter().take(cfg.elite).map(|&i| pop[i].clone()).collect();
    while next.len() < cfg.population {
        let a = roulette(fitness, rng);
        let mut child = if u01(rng) < cfg.crossover_prob {
            let b = roulette(fitness, rng);
            crossover(pop[a].genes(), pop[b].genes(), rng)
        } else {
            pop[a].genes().to_vec()
        };
        mutate(&mut child, cfg.mutation_prob, cfg.mutation_sigma, rng);
        next.push(checked(child));
    }
    next
}

/// `count` mutants of one genome (phase 2's generation 0).
pub(crate) fn mutants(cfg: &Config, seed: &Genome, count: usize, rng: &mut Rng) -> Vec<Genome> {
    (0..count)
        .map(|_| {
            let mut g = seed.genes().to_vec();
            mutate(&mut g, cfg.mutation_prob, cfg.mutation_sigma, rng);
            checked(g)
        })
        .collect()
}

/// A uniform random genome.
pub fn random_genome(rng: &mut Rng) -> Genome {
    checked((0..GENES).map(|_| u01(rng)).collect())
}

/// The GA's genomes through the one check: crossover keeps 69 genes and `mutate` clamps
/// into [0,1], so a refusal here is a bug in the GA.
fn checked(genes: Vec<f64>) -> Genome {
    Genome::new(genes).expect("the GA keeps 69 genes in [0,1]")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::raw;

    fn pop(n: usize, rng: &mut Rng) -> Vec<Genome> {
        (0..n).map(|_| random_genome(rng)).collect()
    }

    #[test]
    fn elite_passes_unchanged_best_first() {
        let cfg = Config::default();
        let mut r = raw(1);
        let p = pop(80, &mut r);
        let fit: Vec<f64> = (0..80).map(|i| ((i * 37) % 80) as f64 / 100.0).collect();
        let next = next_generation(&cfg, &p, &fit, &mut r);
        assert_eq!(next.len(), 80);
        let order = ranking(&fit);
        for k in 0..3 {
            assert_eq!(next[k], p[order[k]]);
        }
        assert!(fit[order[0]] >= fit[order[1]] && fit[order[1]] >= fit[order[2]]);
    }

    #[test]
    fn mutation_frequency_and_clamping() {
        let mut r = raw(2);
        let n = 200_000;
        let mut g = vec![0.5; n];
        mutate(&mut g, 0.08, 0.1, &mut r);
        let changed = g.iter().filter(|&&x| x != 0.5).count() as f64 / n as f64;
        assert!((changed - 0.08).abs() < 0.003, "{changed}");
        let mut edge = vec![1.0; 10_000];
        mutate(&mut edge, 1.0, 0.5, &mut r);
        assert!(edge.iter().all(|&x| (0.0..=1.0).contains(&x)));
        assert!(edge.iter().filter(|&&x| x == 1.0).count() > 4000, "about half clamp at 1");
        // Mutation size: the changed genes' spread is σ = 0.1.
        let d: Vec<f64> = g.iter().filter(|&&x| x != 0.5).map(|x| x - 0.5).collect();
        let sd = (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
        assert!((sd - 0.1).abs() < 0.005, "{sd}");
    }

    #[test]
    fn roulette_proportions() {
        let mut r = raw(3);
        let fit = [0.1, 0.3, 0.6, 0.0];
        let mut c = [0usize; 4];
        for _ in 0..100_000 {
            c[roulette(&fit, &mut r)] += 1;
        }
        for (i, want) in [0.1, 0.3, 0.6, 0.0].iter().enumerate() {
            assert!((c[i] as f64 / 1e5 - want).abs() < 0.01, "{c:?}");
        }
        let mut u = [0usize; 4];
        for _ in 0..40_000 {
            u[roulette(&[0.0; 4], &mut r)] += 1;
        }
        assert!(u.iter().all(|&k| (9000..11000).contains(&k)), "all zero → uniform {u:?}");
    }

    #[test]
    fn crossover_is_one_point() {
        let mut r = raw(4);
        let a = vec![0.0; GENES];
        let b = vec![1.0; GENES];
        for _ in 0..100 {
            let c = crossover(&a, &b, &mut r);
            let cut = c.iter().position(|&x| x == 1.0).unwrap();
            assert!(cut >= 1 && c[cut..].iter().all(|&x| x == 1.0) && c[..cut].iter().all(|&x| x == 0.0));
        }
    }
}
