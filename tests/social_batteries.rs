//! The §9 batteries: hand-checkable rates with hand-built controllers, the rates add
//! up, cancel/progress, and the same numbers with 1 and 2 threads.
mod social_common;

use mimic::evolve::ga::random_genome;
use mimic::posteval::repetition::{demo_and_copies, training, RepSource};
use mimic::posteval::{individual, report, social, sweep, Options};
use mimic::rng::raw;
use mimic::task::demo::Demonstrator;
use mimic::task::episode::Rules;
use mimic::task::{Behaviour, Condition};
use mimic::{Config, Error, Model};
use social_common::*;
use std::sync::atomic::AtomicBool;

const BOTH: [Behaviour; 2] = [Behaviour::Phototaxis, Behaviour::Antiphototaxis];

fn spec(behaviours: &[Behaviour], control: bool) -> social::Spec<'_> {
    social::Spec { behaviours, control, ..Default::default() }
}

fn opt(reps: u32, threads: usize) -> Options {
    Options { reps, seed: 11, threads }
}

fn no() -> AtomicBool {
    AtomicBool::new(false)
}

#[test]
fn table1_of_hand_built_controllers() {
    let m = Model::default_model();
    // Never moves: fails all 28 phototaxis and all 28 antiphototaxis trials of the 8 groups.
    let t = individual::run(&m, &still(), &opt(3, 2), &no(), |_, _| {}).unwrap();
    for r in &t.rows {
        assert_eq!(r.counts.scored, 8 * 3 * 7);
        assert_eq!((r.s, r.e1, r.e2), (0.0, 0.5, 0.5), "{}", r.condition);
    }
    // The latch stands until the tone, then backs straight away: antiphototaxis works
    // facing the light (F) and fails facing away (B); phototaxis always fails.
    let t = individual::run(&m, &latch(), &opt(3, 2), &no(), |_, _| {}).unwrap();
    let (f, b) = (&t.rows[0], &t.rows[1]);
    assert_eq!((f.condition.name(), f.s, f.e1, f.e2), ("F", 0.5, 0.0, 0.5));
    assert_eq!((b.condition.name(), b.s, b.e1, b.e2), ("B", 0.0, 0.5, 0.5));
    // Group n has n phototaxis trials before its tone.
    for (n, g) in f.groups.iter().enumerate() {
        assert_eq!((g.e2, g.successes), (3 * n as u64, 3 * (7 - n as u64)));
    }
    assert!(individual::csv(&t).starts_with("condition,S,E1,E2,S_lo,S_hi,E1_lo,E1_hi,E2_lo,E2_hi\nF,0.5,0,0.5,"));
    // The 95 % interval of S in F, worked by hand (docs/model.md, "Intervals"): 24 group
    // runs (8 groups × 3 reps) of 7 scored trials, 7 − n successes in group n: Σy = 84,
    // Σy² = 420, so Σ(y − 3.5)² = 126, v = 24/23 · 126/168² and the design effect
    // deff = v / (0.25/168) ≈ 3.13: Wilson's interval over 168/deff ≈ 54 trials.
    let deff = (24.0 / 23.0 * 126.0 / (168.0f64 * 168.0)) / (0.25 / 168.0);
    assert!((deff - 3.130).abs() < 1e-3, "{deff}");
    let (lo, hi) = f.counts.intervals().unwrap()[0];
    assert_eq!((lo, hi), mimic::posteval::interval::wilson(0.5, 168.0 / deff));
    assert!(lo > 0.36 && lo < 0.38 && hi > 0.62 && hi < 0.64, "{lo} {hi}");
}

#[test]
fn batteries_give_the_same_numbers_with_1_and_2_threads() {
    let m = Model::default_model();
    let p = random_genome(&mut raw(8)).decode(m.cfg.dt);
    let a = individual::run(&m, &p, &opt(6, 1), &no(), |_, _| {}).unwrap();
    let b = individual::run(&m, &p, &opt(6, 2), &no(), |_, _| {}).unwrap();
    assert_eq!(a, b);
    for r in &a.rows {
        assert!((r.s + r.e1 + r.e2 - 1.0).abs() < 1e-12);
    }
    let a = social::run(&m, &p, &opt(3, 1), spec(&BOTH, true), &no(), |_, _| {}).unwrap();
    let b = social::run(&m, &p, &opt(3, 2), spec(&BOTH, true), &no(), |_, _| {}).unwrap();
    assert_eq!(a, b);
    assert_eq!(a.rows.len(), 8);
    for r in &a.rows {
        assert_eq!(r.counts.copy_trials, 3 * 8);
        assert!((r.s + r.e3 + r.e4 + r.e5 - 1.0).abs() < 1e-12);
        assert!(r.s_control.is_some());
    }
    let a = sweep::run(&m, &p, &opt(2, 1), &BOTH, 4, &no(), |_, _| {}).unwrap();
    let b = sweep::run(&m, &p, &opt(2, 2), &BOTH, 4, &no(), |_, _| {}).unwrap();
    assert_eq!(a, b);
    assert_eq!(a.rows.len(), 2 * 4 * 4);
    for r in &a.rows {
        assert!(r.forward + r.backward <= 1.0 + 1e-12);
    }
}

#[test]
fn the_control_separates_a_follower_from_a_loner() {
    // No heading noise so that the follower pair stays side by side.
    let m = Model::new(Config { post_heading_noise_deg: 0.0, ..Config::default() }).unwrap();
    let t =
        social::run(&m, &follower(), &opt(2, 2), spec(&[Behaviour::Antiphototaxis], true), &no(), |_, _| {}).unwrap();
    for r in &t.rows {
        // It follows (no E3) but forgets alone (E5); with a ghost nobody moves.
        assert_eq!((r.s, r.e3), (0.0, 0.0), "{}", r.condition);
        let c = r.control.unwrap();
        assert_eq!(c.e4, c.copy_trials, "ghost demonstrator never moves: all E4");
    }
    assert!(social::csv(&t).starts_with(
        "behaviour,condition,S,E3,E4,E5,S_control,S_still,S_lo,S_hi,E3_lo,E3_hi,E4_lo,E4_hi,E5_lo,E5_hi,S_control_lo,S_control_hi,S_still_lo,S_still_hi\nanti,FL,"
    ));
}

#[test]
fn sweep_cuts_the_social_batterys_demo() {
    let m = Model::default_model();
    let p = random_genome(&mut raw(9)).decode(m.cfg.dt);
    let (b, c) = (Behaviour::Antiphototaxis, Condition::ALL[2]);
    let src = RepSource { seed: 11, behaviour: b, condition: c, rep: 0 };
    let tr = training(&m, &p, src);
    let rules = Rules::battery(&m.cfg, Demonstrator::Real);
    let full = demo_and_copies(&m, &p, src, &tr, rules);
    assert_eq!(full.demo.steps, 600);
    assert_eq!(full, demo_and_copies(&m, &p, src, &tr, rules.cut_after(600)));
    let cut = demo_and_copies(&m, &p, src, &tr, rules.cut_after(7));
    assert_eq!(cut.demo.steps, 7);
    assert!(sweep::run(&m, &p, &opt(1, 1), &[b], 0, &no(), |_, _| {}).is_err());
}

#[test]
fn progress_and_cancel() {
    let m = Model::default_model();
    let p = still();
    let mut seen = vec![];
    individual::run(&m, &p, &opt(5, 2), &no(), |d, t| seen.push((d, t))).unwrap();
    assert_eq!(seen.first(), Some(&(0, 80)));
    assert_eq!(seen.last(), Some(&(80, 80)));
    assert!(seen.windows(2).all(|w| w[0].0 <= w[1].0));
    let stop = AtomicBool::new(true);
    assert!(matches!(individual::run(&m, &p, &opt(5, 2), &stop, |_, _| {}), Err(Error::Stopped)));
    for reps in [0, 2_000_000] {
        let e = individual::run(&m, &p, &opt(reps, 1), &no(), |_, _| {}).unwrap_err();
        assert!(e.is_input() && e.to_string().contains("--reps"), "{e}");
    }
}

#[test]
fn batteries_use_full_length_demos_under_c16() {
    // C-16 draws the demo length in training; the batteries (SPEC §9) always run the
    // 600-step demo-trial, so an agent's tables are the same under either setting.
    use mimic::config::DemoLength;
    let full = Model::default_model();
    let c16 =
        Model::new(Config { demo_length: DemoLength::Random { min: 300, max: 600 }, ..Config::default() }).unwrap();
    assert_eq!(c16.for_batteries().cfg, full.cfg);
    // Random genomes: whatever they do depends on how long the demo lasted.
    for g in [8, 9, 10] {
        let p = random_genome(&mut raw(g)).decode(full.cfg.dt);
        let a = social::run(&full, &p, &opt(4, 2), spec(&BOTH, true), &no(), |_, _| {}).unwrap();
        let b = social::run(&c16, &p, &opt(4, 2), spec(&BOTH, true), &no(), |_, _| {}).unwrap();
        assert_eq!(a, b, "genome {g}");
    }
    // The sweep cuts the same full-length demo.
    let p = random_genome(&mut raw(8)).decode(full.cfg.dt);
    let a = sweep::run(&full, &p, &opt(2, 2), &BOTH, 3, &no(), |_, _| {}).unwrap();
    let b = sweep::run(&c16, &p, &opt(2, 2), &BOTH, 3, &no(), |_, _| {}).unwrap();
    assert_eq!(a, b);
}

/// The stop-after probe spans the two ends it lies between: a demonstrator that stops
/// after 0 steps is the still-demonstrator control (S = S_still, count for count), and one
/// that stops after the demo-trial's last step is the demonstrator as trained.
#[test]
fn the_stop_after_probe_spans_still_and_moving() {
    let m = Model::default_model();
    let p = random_genome(&mut raw(8)).decode(m.cfg.dt);
    let both = [Behaviour::Phototaxis, Behaviour::Antiphototaxis];
    let usual = social::run(&m, &p, &opt(6, 2), spec(&both, true), &no(), |_, _| {}).unwrap();
    let probe = |k| {
        let spec = social::Spec { behaviours: &both, demonstrator: Demonstrator::StopsAfter(k), control: false };
        social::run(&m, &p, &opt(6, 2), spec, &no(), |_, _| {}).unwrap()
    };
    let (still, moving) = (probe(0), probe(m.cfg.max_steps));
    for ((u, s), mv) in usual.rows.iter().zip(&still.rows).zip(&moving.rows) {
        assert_eq!(Some(s.counts), u.still, "{:?} {}", u.behaviour, u.condition);
        assert_eq!(mv.counts, u.counts, "{:?} {}", u.behaviour, u.condition);
    }
    assert!(report::table2(&probe(15)).contains("probe: the demonstrator drives for 15 steps"));
}

/// `--per-rep`: the battery one repetition at a time gives the same Table 2, bit for bit,
/// as the plain battery (with the controls, and with a probe), and its per-repetition
/// classes add up to the table's counts, condition by condition.
#[test]
fn the_per_repetition_outcomes_add_up_to_the_same_table() {
    use mimic::posteval::per_rep;
    let m = Model::default_model();
    let p = random_genome(&mut raw(8)).decode(m.cfg.dt);
    let follow = m.cfg.follow_cm;
    for control in [false, true] {
        let spec = social::Spec { behaviours: &BOTH, control, ..Default::default() };
        let plain = social::run(&m, &p, &opt(5, 2), spec, &no(), |_, _| {}).unwrap();
        let (t, out) = social::run_with_outcomes(&m, &p, &opt(5, 1), spec, &no(), |_, _| {}).unwrap();
        assert_eq!(t, plain);
        assert_eq!(social::csv(&t), social::csv(&plain));
        assert_eq!(out.len(), 2 * 4 * 5);
        for (k, r) in t.rows.iter().enumerate() {
            let mut sum = [0u64; 4];
            for o in &out[k * 5..(k + 1) * 5] {
                for (s, n) in sum.iter_mut().zip(per_rep::classes(&o.real, follow)) {
                    *s += n as u64;
                }
            }
            assert_eq!(sum, r.counts.classes(), "{:?} {}", r.behaviour, r.condition);
        }
        let text = per_rep::csv(&opt(5, 1), spec, &out, follow);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 1 + 2 * 4 * 5);
        assert_eq!(lines[0].ends_with(",class,S_control,S_still"), control, "{}", lines[0]);
        assert!(lines[1].starts_with("photo,FL,0,"), "{}", lines[1]);
        assert!(lines[40].starts_with("anti,BR,4,"), "{}", lines[40]);
    }
    let who = Demonstrator::StopsAfter(15);
    let spec = social::Spec { behaviours: &BOTH, demonstrator: who, control: false };
    let probe = social::run(&m, &p, &opt(5, 2), spec, &no(), |_, _| {}).unwrap();
    assert_eq!(social::run_with_outcomes(&m, &p, &opt(5, 2), spec, &no(), |_, _| {}).unwrap().0, probe);
}
