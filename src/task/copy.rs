//! The copy-trial (SPEC §8): the demonstrator is gone; the learner keeps its position,
//! heading and neuron state; the light is re-placed; the §7 end rules of the behaviour
//! shown apply (it is an [`IndividualTrial`] of that kind), and it scores Eq. 6.

use super::individual::{Behaviour, EndReason, IndividualTrial, TrialKind};
use super::score;
use super::setup::TrialSetup;
use crate::brain::{CtrnnParams, CtrnnState};
use crate::config::Config;
use crate::model::Model;
use crate::rng::{uniform, Rng};
use crate::sim::robot::Pose;
use crate::sim::world::MAX_ROBOTS;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// Where the light goes for a copy-trial, relative to the learner.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CopySetup {
    /// dll0 ∈ U[d0_min, d0_max], cm.
    pub dll0: f64,
    /// World-frame bearing of the light from the learner, rad (uniform).
    pub bearing: f64,
}

/// Draws a copy-trial set-up: dll0 first, then the bearing.
pub fn copy_setup(cfg: &Config, rng: &mut Rng) -> CopySetup {
    let dll0 = uniform(rng, cfg.d0_min_cm, cfg.d0_max_cm);
    CopySetup { dll0, bearing: uniform(rng, 0.0, TAU) }
}

pub(crate) fn kind_of(b: Behaviour) -> TrialKind {
    match b {
        Behaviour::Phototaxis => TrialKind::Phototaxis,
        Behaviour::Antiphototaxis => TrialKind::Antiphototaxis,
    }
}

/// One copy-trial (SPEC §8): the learner alone after the demo, asked for the behaviour it was shown,
/// scored by Eq. 6.
#[derive(Clone, Debug)]
pub struct CopyTrial {
    /// The learner alone, under the §7 rules of `behaviour`.
    pub inner: IndividualTrial,
    pub(crate) behaviour: Behaviour,
    /// The learner–light distance at the start, cm (Eq. 6's dll0).
    pub dll0: f64,
    /// The smallest learner–light distance so far, cm.
    pub min_dll: f64,
    pub(crate) max_dll: f64,
    /// Steps with vl + vr > 0 (forward) and < 0 (backward), for Fig. 7.
    pub forward_steps: u32,
    /// Steps with vl + vr < 0 (backward), for Fig. 7.
    pub backward_steps: u32,
    goal: f64,
    anti_factor: f64,
}

impl CopyTrial {
    /// A copy-trial of `behaviour` for a learner at `pose` with neuron state `state` (as
    /// [`DemoTrial::learner`] or `CopyTrial::learner` leave them).
    ///
    /// [`DemoTrial::learner`]: super::demo::DemoTrial::learner
    pub fn new(
        model: &Model,
        params: &CtrnnParams,
        behaviour: Behaviour,
        (pose, state): (Pose, CtrnnState),
        setup: &CopySetup,
        noise: Rng,
    ) -> CopyTrial {
        let cfg = &model.cfg;
        let light = (pose.x + setup.dll0 * setup.bearing.cos(), pose.y + setup.dll0 * setup.bearing.sin());
        let mut poses = [Pose::default(); MAX_ROBOTS];
        poses[0] = pose;
        let ts = TrialSetup { n: 1, poses, light, d0: setup.dll0, tone_len: 0 };
        let inner = IndividualTrial::new(
            cfg,
            model.sensors.clone(),
            &ts,
            kind_of(behaviour),
            [state; MAX_ROBOTS],
            params,
            noise,
        );
        let d = inner.d0;
        CopyTrial {
            inner,
            behaviour,
            dll0: d,
            min_dll: d,
            max_dll: d,
            forward_steps: 0,
            backward_steps: 0,
            goal: cfg.goal_cm,
            anti_factor: cfg.anti_goal_factor,
        }
    }

    /// One step; returns the end reason once the copy-trial is over.
    pub(crate) fn step(&mut self) -> Option<EndReason> {
        if self.inner.end.is_some() {
            return self.inner.end;
        }
        let e = self.inner.step();
        let b = &self.inner.trial.world.bodies[0];
        self.track(b.ml, b.mr);
        e
    }

    /// After a step whose motor commands were `ml`, `mr` and whose §7 rules have run
    /// (`inner.state.after_step`): the Fig. 7 counts and Eq. 6's extremes. [`step`]
    /// calls it; so do the lanes of `batch::episodes`.
    ///
    /// [`step`]: CopyTrial::step
    pub(crate) fn track(&mut self, ml: f64, mr: f64) {
        let v = ml + mr;
        if v > 0.0 {
            self.forward_steps += 1;
        } else if v < 0.0 {
            self.backward_steps += 1;
        }
        self.min_dll = self.min_dll.min(self.inner.d);
        self.max_dll = self.max_dll.max(self.inner.d);
    }

    /// Steps the trial to its end and says why it ended.
    pub fn run(&mut self) -> EndReason {
        loop {
            if let Some(e) = self.step() {
                return e;
            }
        }
    }

    /// Eq. 6: F''' in [0, 1].
    pub fn score(&self) -> f64 {
        match self.behaviour {
            Behaviour::Phototaxis => score::copy_score_phototaxis(self.dll0, self.min_dll, self.goal),
            Behaviour::Antiphototaxis => score::copy_score_antiphototaxis(self.dll0, self.max_dll, self.anti_factor),
        }
    }

    /// §9: ended at the goal of the behaviour shown.
    pub fn success(&self) -> bool {
        self.inner.success()
    }

    /// Steps taken.
    pub fn steps(&self) -> u32 {
        self.inner.trial.steps
    }

    /// The learner's pose and neuron state, for the next copy-trial of a battery.
    pub(crate) fn learner(&self) -> (Pose, CtrnnState) {
        (self.inner.trial.world.bodies[0].pose(), self.inner.trial.brains[0])
    }
}
