//! criterion: W1 trials per k (600 steps, the unit of every evaluation) — one trial on
//! the one-trial kernel, 8 trials (one batch) on the batched kernel, under both kernel
//! settings; and one phase-1 evaluation of the seeding genome seed-0.
use criterion::{criterion_group, criterion_main, Criterion};
use mimic::bench::{evolved, w1};
use mimic::config::Kernel;
use mimic::{Config, Model};

fn bench(c: &mut Criterion) {
    for kernel in [Kernel::Scalar, Kernel::Batched, Kernel::BatchedF32] {
        let model = Model::new(Config { kernel, ..Config::default() }).unwrap();
        let name = kernel.name();
        for k in 1..=3 {
            c.bench_function(&format!("w1_{name}_one_trial_k{k}"), |b| b.iter(|| w1::run(&model, k, 1)));
            c.bench_function(&format!("w1_{name}_lanes_8_trials_k{k}"), |b| b.iter(|| w1::run_batched(&model, k, 8)));
        }
        let pool = mimic::evolve::run::pool(1).unwrap();
        let g = evolved::seed0();
        c.bench_function(&format!("phase1_evaluation_seed0_{name}"), |b| {
            b.iter(|| mimic::evolve::reevaluate::fitness_samples(&model, mimic::Phase::One, &g, 1, 1, &pool))
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
