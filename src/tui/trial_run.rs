//! The lab's trial plumbing: what the Arena and Neurons panes are told of a trial
//! (`TrialInfo`, its `Segment`s and each robot's `Role`) and the `TrialRun` trait every
//! trial the lab steps implements — `IndividualTrial` here, the social run in
//! `social.rs`. `stepper.rs` builds one and steps it.

use mimic::task::demo::Demonstrator;
use mimic::task::record::StepRecord;
use mimic::task::{IndividualTrial, TrialKind};

/// What a robot is in the trial (drawn differently).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// One of 1–3 clones of an individual trial.
    Clone,
    Demonstrator,
    Learner,
}

/// One stretch of a run with the same robots and light: a trial, or the demo-trial
/// and each copy-trial of a social run.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    pub name: String,
    /// What each robot of the segment's records is.
    pub roles: Vec<Role>,
    /// Initial light distance (for the 1.5·d0 circle), cm.
    pub d0: f64,
}

/// The facts the panes need besides the per-step records.
#[derive(Clone, Debug, PartialEq)]
pub struct TrialInfo {
    /// e.g. "phototaxis, 2 robots".
    pub label: String,
    /// Every segment so far; `Stepper::segs` says which one each record belongs to.
    pub segments: Vec<Segment>,
    pub goal_cm: f64,
    pub far_factor: f64,
    pub max_steps: u32,
    /// How it ended and its score, once over.
    pub end: Option<String>,
    pub score: Option<f64>,
    /// A social run's demonstrator in the demo-trial (None: a trial without one).
    pub demonstrator: Option<Demonstrator>,
}

/// A trial the lab can step. Phase-2 demo and copy trials implement this over the
/// same types the phase-2 evaluation runs.
pub trait TrialRun: Send {
    /// One world step; true once the trial is over.
    fn step(&mut self) -> bool;
    fn record(&self) -> StepRecord;
    fn info(&self) -> TrialInfo;
    /// The segment the last record belongs to.
    fn segment(&self) -> usize {
        0
    }
}

impl TrialRun for IndividualTrial {
    fn step(&mut self) -> bool {
        IndividualTrial::step(self).is_some()
    }
    fn record(&self) -> StepRecord {
        StepRecord::of(&self.trial, self.d)
    }
    fn info(&self) -> TrialInfo {
        let n = self.trial.world.n;
        let what = match self.kind {
            TrialKind::Phototaxis => "phototaxis",
            TrialKind::Antiphototaxis => "antiphototaxis",
            TrialKind::Tone => "tone",
        };
        TrialInfo {
            label: format!("{what}, {n} robot{}", if n == 1 { "" } else { "s" }),
            segments: vec![Segment { name: what.into(), roles: vec![Role::Clone; n], d0: self.d0 }],
            goal_cm: self.goal_cm(),
            far_factor: self.anti_goal_factor(),
            max_steps: self.max_steps(),
            end: self.end.map(|e| format!("{e:?}")),
            score: self.end.map(|_| self.score()),
            demonstrator: None,
        }
    }
}
