//! criterion: one W1 trial per k (600 steps), the unit of every evaluation.
use criterion::{criterion_group, criterion_main, Criterion};
use mimic::bench::w1;
use mimic::Model;

fn bench(c: &mut Criterion) {
    let model = Model::default_model();
    for k in 1..=3 {
        c.bench_function(&format!("w1_trial_k{k}"), |b| b.iter(|| w1::run(&model, k, 1)));
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
