//! SPEC §7 rules of an individual trial, checked with hand-worked numbers.
//!
//! Most tests use a *stopped* controller (every weight 0, so both motor commands are
//! exactly 0 and a body never moves by itself) and script the robots' positions before
//! every step: the light sits at (60, 0), so a robot at (x, 0) is exactly 60 − x from it,
//! and every distance, reward and end step can be worked out by hand. A few use a
//! *driver* (large inter biases, inter→motor weights ±100) whose wheels turn at exactly
//! ±1000 steps/s from the first step, to check the same rules on real motion.

use mimic::brain::ctrnn::{INTER, MOTOR_LANE, NEURONS, SENSORY};
use mimic::brain::{CtrnnParams, CtrnnState};
use mimic::config::{Config, WrongWayRule};
use mimic::rng::raw;
use mimic::sim::robot::{Pose, CM_PER_MOTOR_STEP};
use mimic::sim::world::MAX_ROBOTS;
use mimic::task::phase1;
use mimic::task::setup::TrialSetup;
use mimic::task::{EndReason, IndividualTrial, TrialKind};
use mimic::Model;

const LIGHT: (f64, f64) = (60.0, 0.0);
const EPS: f64 = 1e-12;

/// Every weight 0, every rate 1: motors y = 0 → σ = 0.5 → m = 0 exactly.
fn stopped() -> CtrnnParams {
    CtrnnParams {
        rate: [1.0; NEURONS],
        bias: [0.0; NEURONS],
        gain: 1.0,
        w_sens: [[0.0; 4]; SENSORY],
        w_inter: [[0.0; 8]; INTER],
    }
}

/// Inter rates σ(50) = 1 exactly; motor net = 3·(±100) → m = ±1000 exactly from step 1.
fn driver(forward: bool) -> CtrnnParams {
    let mut p = stopped();
    for i in 0..INTER {
        p.bias[SENSORY + i] = 50.0;
    }
    for row in p.w_inter.iter_mut() {
        row[MOTOR_LANE] = if forward { 100.0 } else { -100.0 };
        row[MOTOR_LANE + 1] = row[MOTOR_LANE];
    }
    p
}

fn setup(poses: &[(f64, f64, f64)], tone_len: u32) -> TrialSetup {
    let mut ps = [Pose::default(); MAX_ROBOTS];
    for (p, &(x, y, theta)) in ps.iter_mut().zip(poses) {
        *p = Pose { x, y, theta };
    }
    TrialSetup { n: poses.len(), poses: ps, light: LIGHT, d0: 0.0, tone_len }
}

fn trial_with(cfg: &Config, s: &TrialSetup, kind: TrialKind, p: &CtrnnParams) -> IndividualTrial {
    let model = Model::new(cfg.clone()).unwrap();
    IndividualTrial::new(cfg, model.sensors, s, kind, [CtrnnState::reset(p); MAX_ROBOTS], p, raw(1))
}

/// A stopped single robot at the origin: d0 = 60 exactly.
fn one(kind: TrialKind) -> IndividualTrial {
    one_with(&Config::default(), kind, 35)
}

fn one_with(cfg: &Config, kind: TrialKind, tone_len: u32) -> IndividualTrial {
    let t = trial_with(cfg, &setup(&[(0.0, 0.0, 0.0)], tone_len), kind, &stopped());
    assert_eq!(t.d0, 60.0);
    t
}

/// Places the robots, then steps once.
fn step_at(t: &mut IndividualTrial, pos: &[(f64, f64)]) -> Option<EndReason> {
    assert_eq!(pos.len(), t.trial.world.n);
    for (b, &(x, y)) in t.trial.world.bodies.iter_mut().zip(pos) {
        b.x = x;
        b.y = y;
    }
    t.step()
}

/// Steps a single robot through light distances `ds` (the robot at (60 − d, 0));
/// returns the end reason after each step.
fn walk(t: &mut IndividualTrial, ds: &[f64]) -> Vec<Option<EndReason>> {
    ds.iter().map(|&d| step_at(t, &[(60.0 - d, 0.0)])).collect()
}

fn ends_at(ends: &[Option<EndReason>]) -> Option<(usize, EndReason)> {
    ends.iter().enumerate().find_map(|(i, e)| e.map(|e| (i + 1, e)))
}

#[test]
fn the_controllers_do_what_the_tests_assume() {
    let mut t = one(TrialKind::Phototaxis);
    t.step();
    assert_eq!((t.trial.world.bodies[0].ml, t.trial.world.bodies[0].mr), (0.0, 0.0));
    assert_eq!((t.trial.world.bodies[0].x, t.trial.world.bodies[0].y), (0.0, 0.0), "a stopped robot stays put");
    let mut d = trial_with(&Config::default(), &setup(&[(0.0, 0.0, 0.0)], 35), TrialKind::Phototaxis, &driver(true));
    d.step();
    assert_eq!((d.trial.world.bodies[0].ml, d.trial.world.bodies[0].mr), (1000.0, 1000.0));
    assert!((d.trial.world.bodies[0].x - 100.0 * CM_PER_MOTOR_STEP).abs() < EPS);
}

// ---- goals --------------------------------------------------------------------------

#[test]
fn phototaxis_goal_is_strictly_below_5_cm() {
    let mut t = one(TrialKind::Phototaxis);
    let ends = walk(&mut t, &[30.0, 5.0, 4.5, 3.0]);
    // d = 5 is not yet the goal; 4.5 is.
    assert_eq!(ends[..3], [None, None, Some(EndReason::ReachedLight)]);
    assert_eq!(t.trial.steps, 3, "a finished trial takes no more steps");
    assert_eq!(ends[3], Some(EndReason::ReachedLight));
    // f = 30/55 + 25/55 + 0 (the progress is clipped at the goal).
    assert!((t.score() - 1.0).abs() < EPS, "{}", t.score());
    assert!(t.success());
}

#[test]
fn the_goals_end_either_kind_of_trial() {
    // An antiphototaxis trial that reaches the light ends there, scoring 0, unsuccessful.
    let mut t = one(TrialKind::Antiphototaxis);
    assert_eq!(ends_at(&walk(&mut t, &[40.0, 4.0])), Some((2, EndReason::ReachedLight)));
    assert_eq!(t.score(), 0.0);
    assert!(!t.success());
    // A phototaxis trial that leaves the light ends too.
    let mut t = one(TrialKind::Phototaxis);
    assert_eq!(ends_at(&walk(&mut t, &[80.0, 91.0])), Some((2, EndReason::LeftLight)));
    assert_eq!(t.score(), 0.0);
    assert!(!t.success());
}

#[test]
fn antiphototaxis_goal_is_strictly_beyond_one_and_a_half_d0() {
    let mut t = one(TrialKind::Antiphototaxis);
    let ends = walk(&mut t, &[70.0, 90.0, 90.5]);
    assert_eq!(ends, [None, None, Some(EndReason::LeftLight)], "d = 90 = 1.5·d0 is not beyond it");
    // f = 10/30 + 20/30 + 0 (clipped at 90).
    assert!((t.score() - 1.0).abs() < EPS, "{}", t.score());
    assert!(t.success());
}

#[test]
fn a_driver_reaches_the_light_at_the_hand_worked_step() {
    // 1.28805… cm per step: after 42 steps d = 5.90, after 43 d = 4.61 < 5.
    let v = 1000.0 * CM_PER_MOTOR_STEP * 0.1;
    let first = (1..).find(|k| 60.0 - *k as f64 * v < 5.0).unwrap();
    assert_eq!(first, 43);
    let mut t = trial_with(&Config::default(), &setup(&[(0.0, 0.0, 0.0)], 35), TrialKind::Phototaxis, &driver(true));
    assert_eq!(t.run(), EndReason::ReachedLight);
    assert_eq!(t.trial.steps, 43);
    assert!((t.d - (60.0 - 43.0 * v)).abs() < 1e-9);
    assert!((t.score() - 1.0).abs() < EPS);
    // Facing away, antiphototaxis: 60 + 24·1.288 = 90.9 > 90 (23 steps: 89.6).
    let s = setup(&[(0.0, 0.0, std::f64::consts::PI)], 35);
    let mut t = trial_with(&Config::default(), &s, TrialKind::Antiphototaxis, &driver(true));
    assert_eq!(t.run(), EndReason::LeftLight);
    assert_eq!(t.trial.steps, 24);
    assert!((t.score() - 1.0).abs() < EPS);
    // Driving backwards while facing the light is antiphototaxis too.
    let mut t =
        trial_with(&Config::default(), &setup(&[(0.0, 0.0, 0.0)], 35), TrialKind::Antiphototaxis, &driver(false));
    assert_eq!(t.run(), EndReason::LeftLight);
    assert_eq!(t.trial.steps, 24);
}

// ---- wrong way (C-8) ----------------------------------------------------------------

/// 50, then `n` steps each 0.5 cm further from the light.
fn away_from(start: f64, n: usize) -> Vec<f64> {
    (0..=n).map(|k| start + 0.5 * k as f64).collect()
}

#[test]
fn wrong_way_for_more_than_25_steps_ends_phototaxis() {
    let mut t = one(TrialKind::Phototaxis);
    let ends = walk(&mut t, &away_from(50.0, 26));
    // Step 1 is progress; steps 2..=26 are 25 wrong steps (allowed); step 27 is the 26th.
    assert_eq!(ends_at(&ends), Some((27, EndReason::WrongWay)));
    assert!((t.score() - 10.0 / 55.0).abs() < EPS, "only the first step paid: {}", t.score());
}

#[test]
fn wrong_way_for_more_than_25_steps_ends_antiphototaxis() {
    let mut t = one(TrialKind::Antiphototaxis);
    let ds: Vec<f64> = (0..=26).map(|k| 70.0 - 0.5 * k as f64).collect();
    assert_eq!(ends_at(&walk(&mut t, &ds)), Some((27, EndReason::WrongWay)));
    assert!((t.score() - 10.0 / 30.0).abs() < EPS, "{}", t.score());
}

#[test]
fn a_driver_going_the_wrong_way_stops_after_26_steps() {
    // Perpendicular to the light at full speed: d grows every step but stays below 90.
    let s = setup(&[(0.0, 0.0, std::f64::consts::FRAC_PI_2)], 35);
    let mut t = trial_with(&Config::default(), &s, TrialKind::Phototaxis, &driver(true));
    assert_eq!(t.run(), EndReason::WrongWay);
    assert_eq!(t.trial.steps, 26);
    assert_eq!(t.score(), 0.0);
}

#[test]
fn an_equal_distance_step_breaks_the_streak() {
    // 50; 25 wrong steps (to 62.5); one equal step; 26 wrong steps (to 75.5).
    let mut ds = away_from(50.0, 25);
    ds.push(62.5);
    ds.extend((1..=26).map(|k| 62.5 + 0.5 * k as f64));
    let mut t = one(TrialKind::Phototaxis);
    let ends = walk(&mut t, &ds);
    assert_eq!(ends_at(&ends), Some((1 + 25 + 1 + 26, EndReason::WrongWay)));
    // The same walk with a wrong step where the equal one was ends at step 27.
    let mut ds2 = away_from(50.0, 25);
    ds2.push(63.0);
    let mut t = one(TrialKind::Phototaxis);
    assert_eq!(ends_at(&walk(&mut t, &ds2)), Some((27, EndReason::WrongWay)));
    // A step toward the light breaks it as well, of course.
    let mut ds3 = away_from(50.0, 25);
    ds3.push(62.0);
    ds3.extend((1..=25).map(|k| 62.0 + 0.5 * k as f64));
    let mut t = one(TrialKind::Phototaxis);
    assert_eq!(ends_at(&walk(&mut t, &ds3)), None);
}

#[test]
fn standing_still_never_ends_a_trial_under_the_default_rule() {
    let mut t = one(TrialKind::Phototaxis);
    assert_eq!(t.run(), EndReason::Time);
    assert_eq!(t.trial.steps, 600);
    assert_eq!(t.score(), 0.0);
}

#[test]
fn c8_alternative_no_new_best_counts_every_step_without_progress() {
    let cfg = Config { wrong_way: WrongWayRule::NoNewBest, ..Config::default() };
    // 50 (a new best), then back and forth between 51 and 50.5: never a new best.
    let wobble: Vec<f64> =
        std::iter::once(50.0).chain((0..600).map(|k| if k % 2 == 0 { 51.0 } else { 50.5 })).collect();
    let mut t = one_with(&cfg, TrialKind::Phototaxis, 35);
    assert_eq!(ends_at(&walk(&mut t, &wobble)), Some((27, EndReason::WrongWay)));
    // The default rule: every other step is toward the light, so the streak never passes 1.
    let mut t = one(TrialKind::Phototaxis);
    let ends = walk(&mut t, &wobble[..600]);
    assert_eq!(ends_at(&ends), Some((600, EndReason::Time)));
    // Standing still is no new best either.
    let mut t = one_with(&cfg, TrialKind::Phototaxis, 35);
    assert_eq!(t.run(), EndReason::WrongWay);
    assert_eq!(t.trial.steps, 26);
    // A new best resets it: 50, 25 × 50.5, 49 (new best), 25 × 50.5 → still running.
    let mut ds = vec![50.0];
    ds.extend([50.5; 25]);
    ds.push(49.0);
    ds.extend([50.5; 25]);
    let mut t = one_with(&cfg, TrialKind::Phototaxis, 35);
    assert_eq!(ends_at(&walk(&mut t, &ds)), None);
    assert_eq!(step_at(&mut t, &[(60.0 - 50.5, 0.0)]), Some(EndReason::WrongWay));
    // Antiphototaxis: 70, then 69 / 69.5 back and forth.
    let wob: Vec<f64> = std::iter::once(70.0).chain((0..30).map(|k| if k % 2 == 0 { 69.0 } else { 69.5 })).collect();
    let mut t = one_with(&cfg, TrialKind::Antiphototaxis, 35);
    assert_eq!(ends_at(&walk(&mut t, &wob)), Some((27, EndReason::WrongWay)));
}

// ---- tone trials (C-7) --------------------------------------------------------------

/// Steps a tone trial through `ds` (None = leave the robot where it is) and records
/// whether the sound sensor heard the tone in each step.
fn tone_walk(t: &mut IndividualTrial, ds: &[Option<f64>]) -> (Vec<bool>, Vec<Option<EndReason>>) {
    let (mut heard, mut ends) = (vec![], vec![]);
    for d in ds {
        let e = match d {
            Some(d) => step_at(t, &[(60.0 - d, 0.0)]),
            None => t.step(),
        };
        let ss = t.trial.inputs[0][10];
        assert!(ss == 0.0 || ss == 1.0);
        assert_eq!(ss == 1.0, t.trial.tone, "the SS input is the tone of the step");
        heard.push(ss == 1.0);
        ends.push(e);
    }
    (heard, ends)
}

#[test]
fn tone_sounds_from_the_step_after_half_way_and_lasts_its_length() {
    let mut t = one_with(&Config::default(), TrialKind::Tone, 35);
    // Steps 1..=9 approach (d = 57, 54, …, 33), step 10 at d = 30.5, step 11 at d = 30 = d0/2.
    let mut ds: Vec<Option<f64>> = (1..=9).map(|k| Some(60.0 - 3.0 * k as f64)).collect();
    ds.push(Some(30.5));
    ds.push(Some(30.0));
    // During the tone no other end rule applies: at the light, far beyond 1.5·d0, away.
    ds.extend((0..50).map(|k| Some([2.0, 100.0, 30.0, 200.0][k % 4])));
    let (heard, ends) = tone_walk(&mut t, &ds);
    assert_eq!(t.tone_onset, Some(11), "d ≤ d0/2 first after step 11");
    let want: Vec<bool> = (1..=46).map(|s| s >= 12).collect();
    assert_eq!(heard[..46], want[..], "heard in steps 12..=46 (1-based), 35 steps");
    assert_eq!(ends_at(&ends), Some((46, EndReason::ToneEnded)), "the trial ends when the tone ends");
    assert_eq!(t.trial.steps, 46);
    assert_eq!(t.score(), 0.0);
    assert!(!t.success());
}

#[test]
fn tone_trials_score_zero_even_after_a_perfect_approach() {
    // The driver heads for the light: d ≤ 30 first after step 24 (60 − 24·1.288 = 29.09);
    // the tone sounds in steps 25..=24+len and the trial ends with it, well past the light.
    for len in [30, 40] {
        let s = setup(&[(0.0, 0.0, 0.0)], len);
        let mut t = trial_with(&Config::default(), &s, TrialKind::Tone, &driver(true));
        let (heard, ends) = tone_walk(&mut t, &vec![None; 100]);
        assert_eq!(t.tone_onset, Some(24));
        assert_eq!(ends_at(&ends), Some((24 + len as usize, EndReason::ToneEnded)));
        assert_eq!(heard.iter().take(24 + len as usize).filter(|h| **h).count(), len as usize);
        assert!(!heard[23] && heard[24]);
        assert!(t.trial.world.bodies[0].x > 60.0, "it drove past the light without ending there");
        assert_eq!(t.score(), 0.0);
    }
}

#[test]
fn c7_tone_starts_at_step_560_at_the_latest() {
    for len in [30u32, 40] {
        let mut t = one_with(&Config::default(), TrialKind::Tone, len);
        let (heard, ends) = tone_walk(&mut t, &vec![None; 600]);
        assert_eq!(t.tone_onset, Some(560));
        let first = heard.iter().position(|h| *h).unwrap();
        assert_eq!(first, 560, "0-based step 560 (the 561st) is the first with the tone");
        let end = 560 + len as usize;
        assert_eq!(heard[..end].iter().filter(|h| **h).count(), len as usize);
        assert_eq!(ends_at(&ends), Some((end, EndReason::ToneEnded)), "with len 40 the tone ends the trial at 600");
        assert_eq!(t.score(), 0.0);
    }
}

#[test]
fn tone_lengths_are_30_to_40_steps() {
    let model = Model::default_model();
    let mut seen = [0usize; 11];
    for g in 0..5 {
        for s in phase1::setups(&model, 7, g, 0) {
            assert!((30..=40).contains(&s.tone_len), "{}", s.tone_len);
            seen[(s.tone_len - 30) as usize] += 1;
        }
    }
    assert!(seen.iter().all(|&c| c > 0), "every length from 30 to 40 occurs: {seen:?}");
}

#[test]
fn collisions_do_not_end_a_tone_trial() {
    // Two stopped robots made to overlap in every step: 590 collisions, no early end.
    let s = setup(&[(0.0, 3.5, 0.0), (0.0, -3.5, 0.0)], 30);
    let mut t = trial_with(&Config::default(), &s, TrialKind::Tone, &stopped());
    let mut end = None;
    while end.is_none() {
        end = step_at(&mut t, &[(0.0, 3.0), (0.0, -3.0)]);
    }
    assert_eq!(end, Some(EndReason::ToneEnded));
    assert_eq!(t.trial.steps, 590);
    assert_eq!(t.trial.world.collisions, 590);
    assert_eq!(t.score(), 0.0);
}

#[test]
fn phase1_tone_trials_score_zero() {
    let model = Model::default_model();
    let setups = phase1::setups(&model, 3, 0, 0);
    let p = driver(true);
    let mut kinds = vec![];
    let scores = phase1::run_set(&model, &p, &setups[..40], 40, &[3, 1, 0, 0, 0], |_, t| kinds.push(t.kind));
    for n in 0..40 {
        assert_eq!(kinds[n], phase1::kind_of(n));
        if phase1::TONE_TRIALS.contains(&n) {
            assert_eq!(scores[n], 0.0, "trial {n}");
        }
    }
    assert!(scores.iter().all(|s| (0.0..=1.0).contains(s)));
}

// ---- collisions and c_p -------------------------------------------------------------

#[test]
fn more_than_20_collisions_per_robot_end_a_two_robot_trial() {
    // Overlap in every step; the centroid stays at the origin, so d = 60 (equal steps).
    let s = setup(&[(0.0, 3.5, 0.0), (0.0, -3.5, 0.0)], 35);
    let mut t = trial_with(&Config::default(), &s, TrialKind::Phototaxis, &stopped());
    for k in 1..=20 {
        assert_eq!(step_at(&mut t, &[(0.0, 3.0), (0.0, -3.0)]), None, "step {k}");
        assert_eq!(t.trial.world.collisions, k);
        assert_eq!(t.collisions_per_robot(), k as f64, "a pair collision counts for both robots");
        assert_eq!(t.trial.world.bodies[0].y, 3.5, "pushed apart to touching");
    }
    assert_eq!(step_at(&mut t, &[(0.0, 3.0), (0.0, -3.0)]), Some(EndReason::Collisions));
    assert_eq!(t.trial.steps, 21);
    // Touching is not a collision.
    let mut t = trial_with(&Config::default(), &s, TrialKind::Phototaxis, &stopped());
    for _ in 0..30 {
        assert_eq!(step_at(&mut t, &[(0.0, 3.5), (0.0, -3.5)]), None);
    }
    assert_eq!(t.trial.world.collisions, 0);
}

#[test]
fn more_than_20_collisions_per_robot_end_a_three_robot_trial() {
    // Only pair (0,1) overlaps: c = 2·k/3, so k = 30 gives exactly 20 and k = 31 ends it.
    let s = setup(&[(0.0, 3.5, 0.0), (0.0, -3.5, 0.0), (-8.0, 0.0, 0.0)], 35);
    let mut t = trial_with(&Config::default(), &s, TrialKind::Antiphototaxis, &stopped());
    let pos = [(0.0, 3.0), (0.0, -3.0), (-8.0, 0.0)];
    for k in 1..=30 {
        assert_eq!(step_at(&mut t, &pos), None, "step {k}");
    }
    assert_eq!(t.collisions_per_robot(), 20.0);
    assert_eq!(step_at(&mut t, &pos), Some(EndReason::Collisions));
    assert_eq!(t.trial.world.collisions, 31);
}

/// Two robots whose centroid walks to the light on the x axis: 11, 22, 33, 44, 55 (d =
/// 49 … 5), then 56 (d = 4, the goal). `half_gap(k)` is each robot's |y| in step k.
fn two_robot_approach(half_gap: impl Fn(usize) -> f64) -> IndividualTrial {
    let s = setup(&[(0.0, 3.75, 0.0), (0.0, -3.75, 0.0)], 35);
    let mut t = trial_with(&Config::default(), &s, TrialKind::Phototaxis, &stopped());
    for (k, cx) in [11.0, 22.0, 33.0, 44.0, 55.0, 56.0].into_iter().enumerate() {
        let h = half_gap(k + 1);
        let e = step_at(&mut t, &[(cx, h), (cx, -h)]);
        assert_eq!(e, if k == 5 { Some(EndReason::ReachedLight) } else { None }, "step {}", k + 1);
    }
    t
}

#[test]
fn collisions_in_a_trial_cost_c_p() {
    // Overlapping (|y| = 3) in steps 1–5: 5 collisions each → c_p = 1 − 5/40 = 0.875.
    let t = two_robot_approach(|k| if k <= 5 { 3.0 } else { 3.75 });
    assert_eq!(t.trial.world.collisions, 5);
    assert_eq!(t.collisions_per_robot(), 5.0);
    assert!((t.score() - 0.875).abs() < EPS, "{}", t.score());
    assert!(t.success(), "collisions cost score, not success");
    // Without contact the same path scores 1.
    let t = two_robot_approach(|_| 3.75);
    assert!((t.score() - 1.0).abs() < EPS, "{}", t.score());
}

#[test]
fn three_robot_collisions_count_per_robot() {
    // Pair (0,1) overlaps in steps 1–3: 3 pair collisions, c = 2·3/3 = 2, c_p = 0.95.
    let s = setup(&[(-3.0, 3.75, 0.0), (-3.0, -3.75, 0.0), (6.0, 0.0, 0.0)], 35);
    let mut t = trial_with(&Config::default(), &s, TrialKind::Phototaxis, &stopped());
    for (k, cx) in [11.0, 22.0, 33.0, 44.0, 55.0, 56.0].into_iter().enumerate() {
        let h = if k < 3 { 3.0 } else { 3.75 };
        let e = step_at(&mut t, &[(cx - 3.0, h), (cx - 3.0, -h), (cx + 6.0, 0.0)]);
        assert_eq!(e.is_some(), k == 5, "step {}", k + 1);
    }
    assert_eq!(t.end, Some(EndReason::ReachedLight));
    assert_eq!(t.trial.world.collisions, 3);
    assert!((t.collisions_per_robot() - 2.0).abs() < EPS);
    assert!((t.score() - 0.95).abs() < EPS, "{}", t.score());
}

// ---- dispersal s_t ------------------------------------------------------------------

#[test]
fn dispersal_penalty_in_a_two_robot_trial() {
    // Step 1 with a 7.5 cm gap (|y| = 7.25): s = 2.5, f = 0.2 pays 0.2·(1 − tanh 2.5).
    // Step 2 with a gap of exactly 5 cm (|y| = 6): within range, no penalty.
    let t = two_robot_approach(|k| match k {
        1 => 7.25,
        2 => 6.0,
        _ => 3.75,
    });
    let want = 0.2 * (1.0 - 2.5f64.tanh()) + 0.8;
    assert!((t.score() - want).abs() < EPS, "{} vs {want}", t.score());
    assert!(t.score() < 0.81);
}

#[test]
fn dispersal_penalty_in_a_three_robot_trial() {
    // On a vertical line: y = −10, −2, 12 → gaps 1 (AB), 7 (BC), 15 (AC): the two shortest
    // are 1 and 7, so s = 7 − 5 = 2. Then y = −9, −1, 10 → gaps 1, 4, 12: a chain within
    // range, s = 0. The centroid is (cx, 0) in both.
    let s = setup(&[(0.0, -9.0, 0.0), (0.0, -1.0, 0.0), (0.0, 10.0, 0.0)], 35);
    let mut t = trial_with(&Config::default(), &s, TrialKind::Phototaxis, &stopped());
    for (k, cx) in [11.0, 22.0, 33.0, 44.0, 55.0, 56.0].into_iter().enumerate() {
        let ys = if k == 0 { [-10.0, -2.0, 12.0] } else { [-9.0, -1.0, 10.0] };
        let e = step_at(&mut t, &[(cx, ys[0]), (cx, ys[1]), (cx, ys[2])]);
        assert_eq!(e.is_some(), k == 5, "step {}", k + 1);
    }
    assert_eq!(t.trial.world.collisions, 0);
    let want = 0.2 * (1.0 - 2f64.tanh()) + 0.8;
    assert!((t.score() - want).abs() < EPS, "{} vs {want}", t.score());
}

#[test]
fn dispersal_does_not_touch_a_single_robot() {
    // Set 1: s_t = 0 and c_p = 1 whatever happens.
    let mut t = one(TrialKind::Phototaxis);
    walk(&mut t, &[49.0, 38.0, 27.0, 16.0, 5.0, 4.0]);
    assert_eq!(t.end, Some(EndReason::ReachedLight));
    assert!((t.score() - 1.0).abs() < EPS);
}
