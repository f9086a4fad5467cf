//! Phase-2 evaluation (SPEC §8): the gate, the 32-pair schedule, C-9/C-10 limits,
//! the fitness sum, C-15, and run determinism across thread counts.
mod social_common;

use mimic::config::{Config, CopyScore, Gate};
use mimic::evolve::ga::random_genome;
use mimic::evolve::run::{self, RunSpec};
use mimic::evolve::store::{GenomeFile, RunDir};
use mimic::rng::raw;
use mimic::task::phase2::{self, copy_part, gate_passes, run_pair, Pair, PairOutcome, PairResult, Setups};
use mimic::task::{Behaviour, Condition};
use mimic::Model;
use social_common::*;
use std::sync::atomic::AtomicBool;

fn model(cfg: Config) -> Model {
    Model::new(cfg).unwrap()
}

#[test]
fn gate_formula_and_its_alternative() {
    assert!(!gate_passes(Gate::MeanScore(0.87), 0.87, 32), "mean ≤ 0.87 stops");
    assert!(gate_passes(Gate::MeanScore(0.87), 0.870001, 0));
    assert!(!gate_passes(Gate::Successes(25), 1.0, 24));
    assert!(gate_passes(Gate::Successes(25), 0.0, 25));
}

#[test]
fn a_genome_below_the_gate_scores_exactly_zero() {
    let m = model(Config::default());
    let s = Setups::new(&m, 1, 0, 0);
    for k in 0..6 {
        let g = random_genome(&mut raw(50 + k));
        let e = phase2::evaluate(&m, &g, &s, 1, 0, k);
        assert!(e.individual_mean <= 0.87, "a random genome is no individual learner");
        assert_eq!(e.fitness, 0.0);
        assert!(!e.gate_passed && e.pairs.is_empty());
    }
    // The hand-built latch fails the gate too (it never does phototaxis)…
    let e = phase2::evaluate_params(&m, &latch(), &s, 1, 0, 0);
    assert_eq!((e.fitness, e.gate_passed), (0.0, false));
    // …and passes a gate of 0 successes, which opens the social trials.
    let open = model(Config { gate: Gate::Successes(0), ..Config::default() });
    let e = phase2::evaluate_params(&open, &latch(), &s, 1, 0, 0);
    assert!(e.gate_passed && e.pairs.len() == 32 && e.fitness > 0.0);
}

#[test]
fn pairs_cover_the_8_combinations_4_times_in_shuffled_order() {
    let m = model(Config::default());
    let a = Setups::new(&m, 1, 0, 0);
    for b in [Behaviour::Phototaxis, Behaviour::Antiphototaxis] {
        for c in Condition::ALL {
            assert_eq!(a.pairs.iter().filter(|p| **p == Pair::real(b, c)).count(), 4);
        }
    }
    let b = Setups::new(&m, 1, 1, 0);
    assert_ne!(a.pairs, b.pairs, "a new order each generation");
    assert_eq!(a.pairs, Setups::new(&m, 1, 0, 0).pairs, "shared within a generation (C-13)");
    assert_eq!(a.individual, Setups::new(&m, 1, 0, 0).individual);
    assert_eq!(a.demo(&m, 3, 1), Setups::new(&m, 1, 0, 0).demo(&m, 3, 1));
    assert_ne!(a.demo(&m, 3, 1), a.demo(&m, 3, 2), "a new demo set-up per attempt");
    assert_ne!(a.individual, Setups::new(&m, 1, 0, 5).individual, "salt separates unshared set-ups");
}

/// `phase2_fitness: Controls`: per condition 4 antiphototaxis pairs, 2 phototaxis pairs, a
/// still and a circling probe (taught antiphototaxis, copied as phototaxis), in the same
/// shuffled order as the paper's schedule; the walk probe never appears.
#[test]
fn controls_fitness_puts_a_still_and_a_circling_probe_in_each_condition() {
    use mimic::config::Phase2Fitness;
    use mimic::task::demo::Demonstrator;
    let paper = Setups::new(&model(Config::default()), 1, 0, 0);
    let m = model(Config { phase2_fitness: Phase2Fitness::Controls, ..Config::default() });
    let a = Setups::new(&m, 1, 0, 0);
    for c in Condition::ALL {
        let n = |b: Behaviour, d: Demonstrator| {
            a.pairs.iter().filter(|p| p.condition == c && p.behaviour == b && p.demonstrator == d).count()
        };
        assert_eq!(n(Behaviour::Antiphototaxis, Demonstrator::Real), 4, "{c}");
        assert_eq!(n(Behaviour::Phototaxis, Demonstrator::Real), 2, "{c}");
        assert_eq!(n(Behaviour::Antiphototaxis, Demonstrator::Still), 1, "{c}");
        assert_eq!(n(Behaviour::Antiphototaxis, Demonstrator::Circle), 1, "{c}");
    }
    let copied_photo = a.pairs.iter().filter(|p| p.copied_as() == Behaviour::Phototaxis).count();
    assert_eq!(copied_photo, 16, "half the copy-trials are judged as phototaxis");
    // Where the paper has an antiphototaxis pair, so does `controls` (the same shuffle).
    for (p, q) in paper.pairs.iter().zip(&a.pairs) {
        assert_eq!(p.condition, q.condition);
        if p.behaviour == Behaviour::Antiphototaxis {
            assert_eq!(p, q);
        }
    }
    // A probe pair runs its copy-trial as phototaxis and its demonstrator is scripted:
    // a phase-1 champion (which does phototaxis without a tone) scores well on it.
    let g = mimic::evolve::store::load_genome(std::path::Path::new(
        "saved/replications/seed-7021/champions/phase1/seed-0.ron",
    ))
    .unwrap();
    let params = g.genes.decode(m.cfg.dt);
    let probes: Vec<usize> = (0..32).filter(|&p| a.pairs[p].demonstrator != Demonstrator::Real).collect();
    assert_eq!(probes.len(), 8);
    let mut good = 0;
    for &p in &probes {
        let mut e = phase2::pair_episode(&m, &params, &a, 0, p);
        e.run();
        let r = phase2::pair_result(&e);
        assert_eq!(r.outcome, PairOutcome::Scored, "a probe cannot fail C-10");
        assert_eq!(r.attempts, 1);
        let stage_copy = e.copies.len();
        assert_eq!(stage_copy, 1);
        good += (r.copy > 0.9) as u32;
    }
    assert!(good >= 6, "phototaxis after {good} of 8 probes");
}

#[test]
fn training_and_demo_attempt_limits() {
    for attempts in [3, 1] {
        let m = model(Config { demo_attempts: attempts, ..Config::default() });
        let s = Setups::new(&m, 2, 0, 0);
        let p = latch();
        let (mut failed, mut scored) = (0, 0);
        for i in 0..32 {
            let r = run_pair(&m, &p, &s, 2, 0, 0, i);
            let pair = s.pairs[i];
            match (pair.behaviour, pair.condition.front, r.outcome) {
                // Never hears a tone: stands still in every phototaxis try.
                (Behaviour::Phototaxis, _, o) => assert_eq!((o, r.attempts), (PairOutcome::TrainingFailed, 1)),
                // Trained, it backs straight toward a light behind it: wrong way, every attempt.
                (_, false, PairOutcome::DemonstratorFailed) => {
                    assert_eq!(r.attempts, attempts);
                    failed += 1;
                }
                (_, true, PairOutcome::Scored) => {
                    scored += 1;
                    assert!(r.demo == 0.0, "the still learner is left > 100 cm behind");
                }
                (_, _, PairOutcome::TrainingFailed) => {}
                other => panic!("{other:?}"),
            }
            if r.outcome != PairOutcome::Scored {
                assert_eq!((r.demo, r.copy), (0.0, 0.0));
            }
        }
        assert!(failed > 0 && scored > 0, "failed {failed} scored {scored}");
    }
    let m = model(Config::default());
    let r = run_pair(&m, &still(), &Setups::new(&m, 2, 0, 0), 2, 0, 0, 0);
    assert_eq!((r.outcome, r.attempts), (PairOutcome::TrainingFailed, 1));
}

#[test]
fn fitness_is_the_96_trial_mean_and_c15_takes_the_worse_behaviour() {
    let cfg = Config { gate: Gate::Successes(0), ..Config::default() };
    let m = model(cfg.clone());
    let s = Setups::new(&m, 3, 0, 0);
    let p = follower();
    let e = phase2::evaluate_params(&m, &p, &s, 3, 0, 1);
    let demo: f64 = e.pairs.iter().map(|r| r.demo).sum();
    let copy: f64 = e.pairs.iter().map(|r| r.copy).sum();
    let want = (32.0 * e.individual_mean + demo + copy) / 96.0;
    assert!((e.fitness - want).abs() < 1e-12, "{} vs {want}", e.fitness);
    assert!(e.fitness <= (29.0 + 64.0) / 96.0);
    let m15 = model(Config { copy_score: CopyScore::MinOfBehaviours, ..cfg });
    let e15 = phase2::evaluate_params(&m15, &p, &s, 3, 0, 1);
    assert_eq!(e15.pairs, e.pairs, "C-15 changes only the sum");
    assert!(
        (e15.fitness - (32.0 * e.individual_mean + demo + copy_part(CopyScore::MinOfBehaviours, &e.pairs)) / 96.0)
            .abs()
            < 1e-12
    );
    // Hand-worked C-15: photo copies 1, 1; anti 0, 0.5 → sum 2.5, min form 4 × 0.25.
    let pr = |b, copy| PairResult {
        pair: Pair::real(b, Condition::ALL[0]),
        outcome: PairOutcome::Scored,
        attempts: 1,
        demo: 0.0,
        copy,
    };
    let v = [
        pr(Behaviour::Phototaxis, 1.0),
        pr(Behaviour::Phototaxis, 1.0),
        pr(Behaviour::Antiphototaxis, 0.0),
        pr(Behaviour::Antiphototaxis, 0.5),
    ];
    assert_eq!(copy_part(CopyScore::Sum, &v), 2.5);
    assert_eq!(copy_part(CopyScore::MinOfBehaviours, &v), 1.0);
}

#[test]
fn evaluation_depends_on_genome_index_only_through_noise() {
    let m = model(Config { gate: Gate::Successes(0), ..Config::default() });
    let s = Setups::new(&m, 4, 2, 0);
    let p = follower();
    let a = phase2::evaluate_params(&m, &p, &s, 4, 2, 7);
    assert_eq!(a, phase2::evaluate_params(&m, &p, &s, 4, 2, 7));
    assert_ne!(a, phase2::evaluate_params(&m, &p, &s, 4, 2, 8), "other noise");
}

fn phase2_run(threads: usize, dir: &std::path::Path) -> (String, Vec<(f64, f64, f64)>) {
    let config = Config { population: 8, elite: 2, gate: Gate::Successes(0), ..Config::default() };
    let seed_genome = GenomeFile {
        genes: random_genome(&mut raw(77)),
        fitness: None,
        generation: None,
        phase: Some(mimic::Phase::One),
        note: String::new(),
    };
    let rd = RunDir::new(dir);
    run::create(
        &rd,
        &RunSpec { phase: mimic::Phase::Two, seed: 5, generations: 2, config, seed_genome: Some(seed_genome) },
    )
    .unwrap();
    run::run(&rd, threads, None, &AtomicBool::new(false), |_| {}).unwrap();
    let cp = std::fs::read_to_string(rd.file("checkpoint.ron")).unwrap();
    let h = rd.read_history().unwrap().iter().map(|r| (r.best, r.mean, r.worst)).collect();
    (cp, h)
}

#[test]
fn phase2_run_is_the_same_with_1_and_2_threads() {
    let t = tempfile::tempdir().unwrap();
    let a = phase2_run(1, &t.path().join("a"));
    let b = phase2_run(2, &t.path().join("b"));
    assert_eq!(a, b);
    assert_eq!(a.1.len(), 2);
    assert!(a.1.iter().any(|r| r.0 > 0.0), "the open gate lets genomes score: {:?}", a.1);
}

#[test]
fn a_pair_stepped_one_world_step_at_a_time_is_the_scored_pair() {
    use mimic::task::episode::Stage;
    let m = model(Config::default());
    let s = Setups::new(&m, 6, 0, 0);
    let p = latch();
    let mut checked = 0;
    for i in 0..32 {
        let want = run_pair(&m, &p, &s, 6, 0, 4, i);
        let mut e = phase2::pair_episode(&m, &p, &s, 4, i);
        let mut seen = [false; 3];
        let mut steps = 0u64;
        loop {
            match &e.stage {
                Stage::Training(t) => {
                    seen[0] = true;
                    assert_eq!(t.trial.world.n, 1);
                }
                Stage::Demo(d) => {
                    seen[1] = true;
                    assert_eq!(d.trial.world.n, 2);
                    let l = d.trial.world.bodies[mimic::task::LEARNER];
                    assert!((d.dl - d.trial.world.light_distance((l.x, l.y))).abs() < 1e-12);
                }
                Stage::Copy(_) => seen[2] = true,
                Stage::Done => break,
            }
            e.step();
            steps += 1;
        }
        assert!(steps > 0 && seen[0]);
        assert_eq!(e.outcome, Some(want.outcome));
        assert_eq!(e.attempts, want.attempts);
        if want.outcome == PairOutcome::Scored {
            assert!(seen[1] && seen[2]);
            assert_eq!(e.demo.unwrap().score, want.demo);
            assert_eq!(e.copy_scores, vec![want.copy]);
            checked += 1;
        }
    }
    assert!(checked > 0);
}
