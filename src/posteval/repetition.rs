//! One repetition of the Social battery (SPEC §9), the unit Table 2, its controls, the
//! sweep, `--per-rep`, `mimic trial --social` and the lab all run: demonstrator training
//! (C-9), one demo-trial, then 8 copy-trials (light re-placed before each; the learner's
//! pose and state carried through all 8), on the one-trial kernel ([`rep_outcome`]) or
//! in lanes ([`rep_outcomes`]), and how each copy-trial is classed ([`classify`]).
//! Streams: set-up `PostSetup [2, behaviour, group, rep, part, k]`, noise `PostNoise`
//! with the same keys; part 0 = training trial k, 1 = demo-trial, 2 = copy-trial k, 3 = a
//! probe demonstrator's script (`task::probe`, set-up purpose).
//! They do not depend on the demo's length, so the sweep's demo of L steps is the first
//! L steps of this battery's demo.

use super::{noise_key, setup_rng};
use crate::brain::CtrnnParams;
use crate::config::Config;
use crate::model::Model;
use crate::task::copy::{copy_setup, CopySetup};
use crate::task::demo::{demo_setup, DemoSetup, Demonstrator};
use crate::task::episode::{Episode, Rules, Source};
use crate::task::setup::{self, TrialSetup};
use crate::task::training::{train, Training};
use crate::task::{Behaviour, Condition};
use serde::Serialize;
use std::ops::Range;

/// Copy-trials after each demo-trial.
pub(crate) const COPIES: usize = 8;
const BATTERY: u64 = 2;

fn keys(b: Behaviour, c: Condition, rep: u32, part: u64, k: u64) -> [u64; 6] {
    [BATTERY, (b == Behaviour::Antiphototaxis) as u64, c.index() as u64, rep as u64, part, k]
}

/// Set-ups and noise of one repetition of one evaluation group.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RepSource {
    /// The battery's seed.
    pub seed: u64,
    /// The behaviour the demonstrator is taught.
    pub behaviour: Behaviour,
    /// The evaluation group: light in front or behind, demonstrator on the left or right.
    pub condition: Condition,
    /// The repetition (0-based).
    pub rep: u32,
}

/// A retry (`post_demo_retries`, attempt > 0) appends its attempt to the keys.
fn with_attempt(k: [u64; 6], attempt: u32) -> Vec<u64> {
    let mut v = k.to_vec();
    if attempt > 0 {
        v.push(attempt as u64);
    }
    v
}

impl Source for RepSource {
    fn training(&self, cfg: &Config, attempt: u32, k: u32) -> (TrialSetup, u64) {
        let key = with_attempt(keys(self.behaviour, self.condition, self.rep, 0, k as u64), attempt);
        (setup::individual(cfg, 1, &mut setup_rng(self.seed, &key)), noise_key(self.seed, &key))
    }
    fn demo(&self, cfg: &Config, attempt: u32) -> (DemoSetup, u64) {
        let key = with_attempt(keys(self.behaviour, self.condition, self.rep, 1, 0), attempt);
        let s = demo_setup(cfg, self.condition, cfg.post_heading_noise_deg, &mut setup_rng(self.seed, &key));
        (s, noise_key(self.seed, &key))
    }
    fn copy(&self, cfg: &Config, k: usize) -> (CopySetup, u64) {
        let key = keys(self.behaviour, self.condition, self.rep, 2, k as u64);
        (copy_setup(cfg, &mut setup_rng(self.seed, &key)), noise_key(self.seed, &key))
    }
    fn probe(&self, attempt: u32) -> u64 {
        let key = with_attempt(keys(self.behaviour, self.condition, self.rep, 3, 0), attempt);
        crate::rng::key(self.seed, crate::rng::Purpose::PostSetup, &key)
    }
}

/// The steppable episode of one repetition: training, a demo-trial (by `who`: the
/// demonstrator or a control; cut after `length` steps for the sweep), 8 copy-trials.
pub fn episode(
    model: &Model,
    params: &CtrnnParams,
    src: RepSource,
    who: Demonstrator,
    length: Option<u32>,
) -> Episode<RepSource> {
    let rules = Rules::battery(&model.cfg, who);
    Episode::new(model, params, src.behaviour, Rules { demo_length: length, ..rules }, src)
}

/// The demonstrator of one repetition, taught with the battery's streams.
pub fn training(model: &Model, params: &CtrnnParams, src: RepSource) -> Training {
    train(
        model,
        params,
        src.behaviour,
        |k| src.training(&model.cfg, 0, k).0,
        |k| crate::rng::raw(src.training(&model.cfg, 0, k).1),
    )
}

/// One repetition's demo-trial, as the social battery saw it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct DemoOutcome {
    /// The demonstrator's training succeeded.
    pub trained: bool,
    /// The demonstrator reached its own goal at some step of the demo-trial.
    pub demonstrator_reached_goal: bool,
    /// Demonstrator–learner centre distance at the end of the demo-trial, cm.
    pub end_distance: f64,
    /// Steps the demo-trial ran.
    pub steps: u32,
}

/// One copy-trial of a repetition.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct CopyOutcome {
    /// It ended at the goal of the behaviour shown (§9).
    pub success: bool,
    /// Steps it ran.
    pub steps: u32,
    pub(crate) forward: u32,
    pub(crate) backward: u32,
}

/// One repetition of one group: its demo-trial and its copy-trials.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct RepOutcome {
    /// The demo-trial.
    pub demo: DemoOutcome,
    /// The copy-trials, in order (the learner carried through all of them).
    pub copies: [CopyOutcome; COPIES],
}

/// A copy-trial's class in Table 2.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Class {
    /// The learner ended the copy-trial at the goal of the behaviour shown.
    Success,
    /// The learner did not follow (ended the demo more than `follow_cm` away).
    E3,
    /// The demonstrator did not reach its own goal in the demo-trial.
    E4,
    /// Followed a good demonstration but did not do it alone.
    E5,
}

/// SPEC §9: E4 first, then E3, else E5.
pub fn classify(success: bool, demo: &DemoOutcome, follow_cm: f64) -> Class {
    if success {
        Class::Success
    } else if !demo.demonstrator_reached_goal {
        Class::E4
    } else if demo.end_distance > follow_cm {
        Class::E3
    } else {
        Class::E5
    }
}

/// Repetition `src`'s demo-trial from the taught `demonstrator`, then its 8 copy-trials
/// (an [`Episode`] that skips the training), under `rules` (`Rules::battery`: a control,
/// a cut demo).
pub fn demo_and_copies(
    model: &Model,
    params: &CtrnnParams,
    src: RepSource,
    demonstrator: &Training,
    rules: Rules,
) -> RepOutcome {
    let mut e = Episode::taught(model, params, rules, src, demonstrator.clone());
    e.run();
    outcome_of(&e)
}

/// A finished battery episode's outcome.
pub(crate) fn outcome_of(e: &Episode<RepSource>) -> RepOutcome {
    let d = e.demo.unwrap_or_default();
    let demo = DemoOutcome {
        trained: d.trained,
        demonstrator_reached_goal: d.demonstrator_reached_goal,
        end_distance: d.end_distance,
        steps: d.steps,
    };
    let mut copies = [CopyOutcome::default(); COPIES];
    for (o, c) in copies.iter_mut().zip(&e.copies) {
        *o = CopyOutcome { success: c.success, steps: c.steps, forward: c.forward, backward: c.backward };
    }
    RepOutcome { demo, copies }
}

/// One repetition with the demonstrator as trained, and (with `control`) the same
/// repetition with each control from the same taught demonstrator.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct RepOutcomes {
    /// The repetition with the demonstrator as trained.
    pub real: RepOutcome,
    pub(crate) ghost: Option<RepOutcome>,
    pub(crate) still: Option<RepOutcome>,
}

/// Work item `i` of a battery over `behaviours` × FL FR BL BR × `reps`, in that order.
pub(crate) fn rep_unit(seed: u64, behaviours: &[Behaviour], reps: &Range<u32>, i: usize) -> RepSource {
    let n = reps.len();
    RepSource {
        seed,
        behaviour: behaviours[i / (4 * n)],
        condition: Condition::ALL[(i % (4 * n)) / n],
        rep: reps.start + (i % n) as u32,
    }
}

/// Whether a repetition also runs the ghost and the still controls.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Controls {
    /// Only the demonstrator as trained.
    Without,
    /// Also the ghost and the still demonstrator, from the same taught one.
    GhostAndStill,
}

impl Controls {
    /// As a `social::Spec`'s `control` asks.
    pub(crate) fn of(control: bool) -> Controls {
        if control {
            Controls::GhostAndStill
        } else {
            Controls::Without
        }
    }
    fn on(self) -> bool {
        self == Controls::GhostAndStill
    }
}

/// One repetition on the one-trial kernel: the demonstrator taught, the demo-trial and
/// its 8 copy-trials, and with `Controls::GhostAndStill` the same from the same taught demonstrator with
/// a ghost and with a still demonstrator. [`rep_outcomes`] gives the same bits in lanes.
pub fn rep_outcome(model: &Model, params: &CtrnnParams, src: RepSource, controls: Controls) -> RepOutcomes {
    let control = controls.on();
    let tr = training(model, params, src);
    let run = |who| demo_and_copies(model, params, src, &tr, Rules::battery(&model.cfg, who));
    RepOutcomes {
        real: run(Demonstrator::Real),
        ghost: control.then(|| run(Demonstrator::Ghost)),
        still: control.then(|| run(Demonstrator::Still)),
    }
}

/// [`rep_outcome`] of every repetition `units`, in the lanes of the batched kernel: the
/// repetitions' episodes (training included) together, then each control from each
/// one's taught demonstrator (the ghosts in lanes of their own).
pub fn rep_outcomes(model: &Model, params: &CtrnnParams, units: &[RepSource], controls: Controls) -> Vec<RepOutcomes> {
    rep_outcomes_with(model, params, units, Demonstrator::Real, controls)
}

/// [`rep_outcomes`] with demonstrator `who` in the first demo-trial of each repetition
/// (its `real` outcome).
pub(crate) fn rep_outcomes_with(
    model: &Model,
    params: &CtrnnParams,
    units: &[RepSource],
    who: Demonstrator,
    controls: Controls,
) -> Vec<RepOutcomes> {
    let control = controls.on();
    let mut real: Vec<Episode<RepSource>> = units.iter().map(|&s| episode(model, params, s, who, None)).collect();
    crate::batch::episodes::run(model, &mut real);
    let from_taught = |who| {
        let rules = Rules::battery(&model.cfg, who);
        let mut g: Vec<Episode<RepSource>> = real
            .iter()
            .map(|e| {
                let tr = e.first_training.clone().expect("every battery episode is taught");
                Episode::taught(model, params, rules, e.source, tr)
            })
            .collect();
        crate::batch::episodes::run(model, &mut g);
        g
    };
    let ghosts = control.then(|| from_taught(Demonstrator::Ghost));
    let stills = control.then(|| from_taught(Demonstrator::Still));
    real.iter()
        .enumerate()
        .map(|(k, e)| RepOutcomes {
            real: outcome_of(e),
            ghost: ghosts.as_ref().map(|g| outcome_of(&g[k])),
            still: stills.as_ref().map(|g| outcome_of(&g[k])),
        })
        .collect()
}
