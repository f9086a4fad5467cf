//! Demo-trial, copy-trial, demonstrator training and the error classes, against SPEC §8–9,
//! with hand-built controllers (tests/social_common).
mod social_common;

use mimic::brain::{CtrnnState, Genome};
use mimic::config::{Config, DemoLength};
use mimic::evolve::ga::random_genome;
use mimic::posteval::repetition::{classify, demo_and_copies, Class, DemoOutcome, RepSource};
use mimic::rng::{raw, stream, Purpose};
use mimic::task::copy::{copy_setup, CopySetup};
use mimic::task::demo::demo_setup;
use mimic::task::demo::{Demonstrator, Pair};
use mimic::task::episode::Rules;
use mimic::task::setup;
use mimic::task::training::{train, Training};
use mimic::task::{Behaviour, Condition, CopyTrial, DemoEnd, DemoTrial, LEARNER};
use mimic::Model;
use social_common::*;

const BEHAVIOURS: [Behaviour; 2] = [Behaviour::Phototaxis, Behaviour::Antiphototaxis];

fn model(cfg: Config) -> Model {
    Model::new(cfg).unwrap()
}

fn demo(m: &Model, p: &mimic::brain::CtrnnParams, b: Behaviour, c: Condition, dem: CtrnnState, seed: u64) -> DemoTrial {
    let s = demo_setup(&m.cfg, c, 0.0, &mut raw(seed));
    let pair = Pair { demonstrator: dem, learner: CtrnnState::reset(p), who: Demonstrator::Real, probe_key: 0 };
    DemoTrial::new(m, p, b, &s, pair, raw(seed + 1000))
}

#[test]
fn demo_trial_lasts_600_steps_whatever_the_behaviour_under_c14() {
    let m = model(Config::default());
    let mut failed = 0;
    for g in 0..12u64 {
        let p = random_genome(&mut raw(100 + g)).decode(m.cfg.dt);
        for b in BEHAVIOURS {
            for c in Condition::ALL {
                let mut d = demo(&m, &p, b, c, CtrnnState::reset(&p), g);
                d.stop_on_failure = false;
                assert_eq!(d.run(), DemoEnd::Length);
                assert_eq!(d.trial.steps, 600, "{b:?} {}", c.name());
                let mut e = demo(&m, &p, b, c, CtrnnState::reset(&p), g);
                match e.run() {
                    DemoEnd::Length => assert_eq!(e.trial.steps, 600),
                    DemoEnd::DemonstratorFailed => {
                        failed += 1;
                        assert!(e.trial.steps > 25 && e.trial.steps < 600);
                        assert_eq!(e.score(), 0.0);
                    }
                    other => panic!("C-14 demo ended by {other:?}"),
                }
            }
        }
    }
    assert!(failed > 0, "random demonstrators sometimes fail");
    // Goals reached early (both robots back away together and pass 1.5·d0 by step ~40)
    // do not end it either.
    let p = follower();
    let mut d = demo(&m, &p, Behaviour::Antiphototaxis, Condition::ALL[0], CtrnnState::reset(&p), 1);
    assert_eq!(d.run(), DemoEnd::Length);
    assert!(d.demonstrator_reached_goal && d.learner_reached_goal);
    assert_eq!(d.trial.steps, 600);
}

#[test]
fn c16_and_paper_early_end_are_named_alternatives() {
    let m = model(Config { demo_length: DemoLength::Random { min: 300, max: 600 }, ..Config::default() });
    let p = still();
    let mut lens = vec![];
    for seed in 0..40 {
        let mut d = demo(&m, &p, Behaviour::Antiphototaxis, Condition::ALL[1], CtrnnState::reset(&p), seed);
        assert_eq!(d.run(), DemoEnd::Length);
        assert!((300..=600).contains(&d.trial.steps));
        lens.push(d.trial.steps);
    }
    lens.sort();
    lens.dedup();
    assert!(lens.len() > 30, "lengths vary: {lens:?}");
    // Paper early end: a latched demonstrator backs away from a still learner; the
    // pair's centroid passes 1.5× its light distance (~44 steps) before they are 100 cm
    // apart (~78 steps); with the goal rules out of reach (a cap of 30 cm), apart.
    let m = model(Config { demo_length: DemoLength::PaperEarlyEnd, ..Config::default() });
    let p = latch();
    let mut d = demo(&m, &p, Behaviour::Antiphototaxis, Condition::ALL[0], latched(&p), 3);
    assert_eq!(d.run(), DemoEnd::LeftLight);
    assert!(d.trial.steps > 30 && d.trial.steps < 60, "{}", d.trial.steps);
    let m = model(Config { demo_length: DemoLength::PaperEarlyEnd, ddl_cap_cm: 30.0, ..Config::default() });
    let mut d = demo(&m, &p, Behaviour::Antiphototaxis, Condition::ALL[0], latched(&p), 3);
    assert_eq!(d.run(), DemoEnd::Apart);
    assert!(d.ddl > 30.0 && d.trial.steps < 30, "{}", d.trial.steps);
}

#[test]
fn demonstrator_failure_stops_the_demo_with_zero_score() {
    // Latched = backing away; taught phototaxis with the light in front, that is the
    // wrong way every step: more than 25 steps → failure at step 26.
    let m = model(Config::default());
    let p = latch();
    let mut d = demo(&m, &p, Behaviour::Phototaxis, Condition::ALL[0], latched(&p), 4);
    assert_eq!(d.run(), DemoEnd::DemonstratorFailed);
    assert_eq!(d.trial.steps, 26);
    assert_eq!(d.score(), 0.0);
    assert!(!d.demonstrator_reached_goal);
}

#[test]
fn eq5_demo_score_from_the_trial() {
    let m = model(Config::default());
    // A still learner beside a demonstrator that backs away 770 cm: ddl ≥ 100 → 0.
    let p = latch();
    let mut d = demo(&m, &p, Behaviour::Antiphototaxis, Condition::ALL[0], latched(&p), 5);
    d.run();
    assert!(d.ddl_max > 100.0 && !d.learner_reached_goal);
    assert_eq!(d.score(), 0.0);
    // The follower keeps ~8 cm and reaches 1.5·dl0: F'' = 1·(0.9 − ddl_max/100 + 0.1).
    let p = follower();
    let mut d = demo(&m, &p, Behaviour::Antiphototaxis, Condition::ALL[0], CtrnnState::reset(&p), 1);
    d.run();
    assert_eq!(d.trial.world.collisions, 0);
    assert!(d.learner_reached_goal && d.ddl_max < 12.0, "{}", d.ddl_max);
    assert!((d.score() - (1.0 - d.ddl_max / 100.0)).abs() < 1e-12);
}

#[test]
fn eq6_copy_score_on_a_hand_worked_path() {
    // A latched learner backs straight away from a light dead ahead at 60 cm: it passes
    // 90 cm (1.5·dll0) and the trial ends LeftLight with F''' = 1; the same learner with
    // the light behind it approaches and the wrong-way rule never fires for phototaxis.
    let m = model(Config::default());
    let p = latch();
    let pose = mimic::sim::robot::Pose { x: 10.0, y: -3.0, theta: 0.3 };
    let ahead = CopySetup { dll0: 60.0, bearing: 0.3 };
    let mut t = CopyTrial::new(&m, &p, Behaviour::Antiphototaxis, (pose, latched(&p)), &ahead, raw(1));
    assert_eq!(t.run(), mimic::task::EndReason::LeftLight);
    assert!(t.success() && t.score() == 1.0 && t.backward_steps == t.steps() && t.forward_steps == 0);
    let behind = CopySetup { dll0: 60.0, bearing: 0.3 + std::f64::consts::PI };
    let mut t = CopyTrial::new(&m, &p, Behaviour::Phototaxis, (pose, latched(&p)), &behind, raw(1));
    assert_eq!(t.run(), mimic::task::EndReason::ReachedLight);
    assert!(t.success());
    assert!((t.score() - ((60.0 - t.min_dll) / 55.0).min(1.0)).abs() < 1e-12 && t.min_dll < 5.0);
    // Stopped half-way: 60 → 40 cm in phototaxis scores 20/55; away 60 → 75 scores 15/30.
    assert!((mimic::task::score::copy_score_phototaxis(60.0, 40.0, 5.0) - 20.0 / 55.0).abs() < 1e-15);
    assert!((mimic::task::score::copy_score_antiphototaxis(60.0, 75.0, 1.5) - 0.5).abs() < 1e-15);
    // A still learner earns nothing either way.
    let s = still();
    let mut t = CopyTrial::new(&m, &s, Behaviour::Antiphototaxis, (pose, CtrnnState::reset(&s)), &ahead, raw(2));
    t.run();
    assert_eq!((t.score(), t.forward_steps, t.backward_steps), (0.0, 0, 0));
}

#[test]
fn training_retries_and_its_limit() {
    let m = model(Config::default());
    let setup_of = |k: u32| setup::individual(&m.cfg, 1, &mut stream(9, Purpose::Setups, &[k as u64]));
    let noise_of = |k: u32| stream(9, Purpose::SensorNoise, &[k as u64]);
    let s = still();
    let t = train(&m, &s, Behaviour::Phototaxis, setup_of, noise_of);
    assert_eq!((t.outcome, t.tries, t.trials), (Some(false), 5, 5));
    assert!(t.trained().is_none());
    let t = train(&m, &s, Behaviour::Antiphototaxis, setup_of, noise_of);
    assert_eq!((t.outcome, t.tries, t.trials), (Some(false), 5, 6), "the tone trial is not a try");
    let m3 = model(Config { train_tries: 3, ..Config::default() });
    let t = train(&m3, &s, Behaviour::Phototaxis, setup_of, noise_of);
    assert_eq!((t.outcome, t.tries), (Some(false), 3));
    // The latch learns antiphototaxis from the tone and backs straight away: it succeeds
    // once a trial starts with the light roughly ahead, after some failed tries.
    let p = latch();
    let mut seen_retry = false;
    for seed in 0..20u64 {
        let so = |k: u32| setup::individual(&m.cfg, 1, &mut stream(seed, Purpose::Setups, &[k as u64]));
        let no = |k: u32| stream(seed, Purpose::SensorNoise, &[k as u64]);
        let t = train(&m, &p, Behaviour::Antiphototaxis, so, no);
        assert!(t.tries >= 1 && t.tries <= 5 && t.trials == t.tries + 1);
        if let Some(st) = t.trained() {
            assert!(st.y[11] > 5.0, "trained state is the latched one: {}", st.y[11]);
            seen_retry |= t.tries > 1;
        } else {
            assert_eq!(t.tries, 5);
        }
    }
    assert!(seen_retry, "some trainings need more than one try");
}

#[test]
fn classification_order_e4_then_e3_then_e5() {
    let good = DemoOutcome { trained: true, demonstrator_reached_goal: true, end_distance: 8.0, steps: 600 };
    assert_eq!(classify(true, &good, 20.0), Class::Success);
    assert_eq!(classify(false, &good, 20.0), Class::E5);
    let far = DemoOutcome { end_distance: 20.5, ..good };
    assert_eq!(classify(false, &far, 20.0), Class::E3);
    assert_eq!(classify(false, &DemoOutcome { end_distance: 20.0, ..good }, 20.0), Class::E5, "C-11: > 20 cm");
    let bad = DemoOutcome { demonstrator_reached_goal: false, ..far };
    assert_eq!(classify(false, &bad, 20.0), Class::E4, "E4 comes first");
    assert_eq!(classify(true, &bad, 20.0), Class::Success);
}

/// Repetition `rep` of group `c` of the antiphototaxis battery of seed `seed`.
fn rep_of(seed: u64, c: Condition, rep: u32) -> RepSource {
    RepSource { seed, behaviour: Behaviour::Antiphototaxis, condition: c, rep }
}

/// The battery's rules with the demonstrator as taught.
fn moving(m: &Model) -> Rules {
    Rules::battery(&m.cfg, Demonstrator::Real)
}

fn taught(p: &mimic::brain::CtrnnParams, state: CtrnnState) -> Training {
    let mut t = Training::new(p, Behaviour::Antiphototaxis, 5);
    t.state = state;
    t.outcome = Some(true);
    t
}

/// Battery pieces end to end (no heading noise, so parallel robots stay parallel).
#[test]
fn error_classes_of_hand_built_learners() {
    let m = model(Config { post_heading_noise_deg: 0.0, ..Config::default() });
    let follow = m.cfg.follow_cm;
    let f = Condition::ALL[0];
    let moving = moving(&m);
    let ghost = Rules::battery(&m.cfg, Demonstrator::Ghost);
    let count = |r: &mimic::posteval::repetition::RepOutcome| {
        let mut v = [0; 4];
        for c in &r.copies {
            v[classify(c.success, &r.demo, follow) as usize] += 1;
        }
        v
    };
    for rep in 0..4 {
        let src = rep_of(7, f, rep);
        // A learner that never moves, with a clone demonstrator that never moves: E4.
        let s = still();
        let r = demo_and_copies(&m, &s, src, &taught(&s, CtrnnState::reset(&s)), moving);
        assert_eq!(count(&r), [0, 0, 8, 0], "still: all E4");
        // A latched demonstrator backs away; the reset latch learner stays: E3.
        let p = latch();
        let r = demo_and_copies(&m, &p, src, &taught(&p, latched(&p)), moving);
        assert!(r.demo.demonstrator_reached_goal && r.demo.end_distance > 100.0);
        assert_eq!(count(&r), [0, 8, 0, 0], "latch: all E3");
        // The follower backs away with the demonstrator, then stands alone: E5.
        let p = follower();
        let r = demo_and_copies(&m, &p, src, &taught(&p, CtrnnState::reset(&p)), moving);
        assert!(r.demo.demonstrator_reached_goal && r.demo.end_distance <= follow, "{:?}", r.demo);
        assert_eq!(count(&r), [0, 0, 0, 8], "follower: all E5");
        // With a ghost demonstrator nobody senses anybody: nobody moves, E4.
        let g = demo_and_copies(&m, &p, src, &taught(&p, CtrnnState::reset(&p)), ghost);
        assert_eq!(count(&g), [0, 0, 8, 0], "ghost: all E4");
    }
}

#[test]
fn copy_trial_starts_where_the_demo_left_the_learner() {
    let m = model(Config::default());
    let p = follower();
    let mut d = demo(&m, &p, Behaviour::Antiphototaxis, Condition::ALL[0], CtrnnState::reset(&p), 1);
    d.run();
    let (pose, state) = d.learner();
    assert_eq!(pose, d.trial.world.bodies[LEARNER].pose());
    let cs = copy_setup(&m.cfg, &mut raw(3));
    let t = CopyTrial::new(&m, &p, Behaviour::Antiphototaxis, (pose, state), &cs, raw(4));
    let b = t.inner.trial.world.bodies[0];
    assert_eq!((b.x, b.y, b.theta), (pose.x, pose.y, pose.theta));
    assert_eq!(t.inner.trial.brains[0], state);
    assert!((t.dll0 - cs.dll0).abs() < 1e-9 && t.inner.trial.world.n == 1);
    let _ = Genome::check(&[0.5; 69]);
}

#[test]
fn battery_demo_runs_its_length_unless_post_demo_retries() {
    // A latched demonstrator with the light behind backs toward it: wrong way.
    let b_cond = Condition::ALL[2];
    let src = rep_of(3, b_cond, 0);
    let p = latch();
    let m = model(Config::default());
    let r = demo_and_copies(&m, &p, src, &taught(&p, latched(&p)), moving(&m));
    assert_eq!(r.demo.steps, 600, "the battery's demo runs on");
    let m = model(Config { post_demo_retries: true, ..Config::default() });
    let r = demo_and_copies(&m, &p, src, &taught(&p, latched(&p)), moving(&m));
    assert!(r.demo.steps < 600 && !r.demo.demonstrator_reached_goal, "{:?}", r.demo);
    for c in &r.copies {
        assert_eq!(classify(c.success, &r.demo, m.cfg.follow_cm), Class::E4);
    }
}

/// The still-demonstrator control: the demonstrator's motors are 0 for the whole
/// demo-trial, which runs its usual length; it moves only when the learner pushes it
/// (C-1), and never turns. The learner drives as usual.
#[test]
fn a_still_demonstrator_never_drives_but_is_pushed() {
    use mimic::task::DEMONSTRATOR;
    let m = model(Config::default());
    let p = follower();
    let trial = |s: &mimic::task::demo::DemoSetup, who| {
        let r = CtrnnState::reset(&p);
        DemoTrial::new(
            &m,
            &p,
            Behaviour::Antiphototaxis,
            s,
            Pair { demonstrator: r, learner: r, who, probe_key: 0 },
            raw(9),
        )
    };
    let (mut pushed, mut learner_moved) = (0, 0.0f64);
    for (k, c) in Condition::ALL.into_iter().enumerate() {
        let s = demo_setup(&m.cfg, c, 0.0, &mut raw(40 + k as u64));
        let mut d = trial(&s, Demonstrator::Still);
        d.stop_on_failure = false;
        let start = d.trial.world.bodies[LEARNER];
        loop {
            let before = (d.trial.world.bodies[DEMONSTRATOR], d.trial.world.collisions);
            let end = d.step();
            let now = &d.trial.world.bodies[DEMONSTRATOR];
            assert_eq!((now.ml, now.mr), (0.0, 0.0), "{} step {}", c.name(), d.trial.steps);
            assert_eq!(now.theta.to_bits(), before.0.theta.to_bits(), "a still demonstrator never turns");
            if d.trial.world.collisions == before.1 {
                assert_eq!((now.x.to_bits(), now.y.to_bits()), (before.0.x.to_bits(), before.0.y.to_bits()));
            } else if (now.x, now.y) != (before.0.x, before.0.y) {
                pushed += 1;
            }
            if let Some(e) = end {
                assert_eq!(e, DemoEnd::Length);
                break;
            }
        }
        assert_eq!(d.trial.steps, 600, "the demo-trial runs its usual length");
        assert!(!d.demonstrator_reached_goal);
        let l = d.trial.world.bodies[LEARNER];
        learner_moved = learner_moved.max(((l.x - start.x).powi(2) + (l.y - start.y).powi(2)).sqrt());
        // The moving demonstrator of the same set-up does drive.
        let mut moving = trial(&s, Demonstrator::Real);
        moving.step();
        assert_ne!(moving.trial.world.bodies[DEMONSTRATOR].ml, 0.0);
    }
    assert!(learner_moved > 5.0, "the learner drives ({learner_moved} cm)");
    assert_eq!(pushed, 0, "the follower backs away from a robot it sees, so never pushes");
    // A learner started overlapping the still demonstrator pushes it away (C-1), as it
    // would a moving one.
    let s = demo_setup(&m.cfg, Condition::ALL[0], 0.0, &mut raw(40));
    let mut d = trial(&s, Demonstrator::Still);
    let at = d.trial.world.bodies[DEMONSTRATOR];
    d.trial.world.bodies[LEARNER].x = at.x + 3.0;
    d.trial.world.bodies[LEARNER].y = at.y;
    d.step();
    let now = d.trial.world.bodies[DEMONSTRATOR];
    assert_eq!(d.trial.world.collisions, 1);
    assert!(now.x < at.x - 1.0, "pushed from {} to {}", at.x, now.x);
}
