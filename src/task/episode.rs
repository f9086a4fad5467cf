//! A social-learning episode, steppable one world step at a time: teach the
//! demonstrator (C-9), run the demo-trial (retrying after demonstrator failure, C-10),
//! then the copy-trial(s). Phase 2's demo/copy pairs, the Social battery, the sweep and
//! the TUI all run this one type, so what the TUI shows is what was scored.
//!
//! Where the set-ups and noise come from is a [`Source`]: phase 2's
//! [`super::phase2::PairSource`] or the batteries' `posteval::repetition::RepSource`.

use super::copy::{CopySetup, CopyTrial};
use super::demo::{DemoEnd, DemoSetup, DemoTrial, Demonstrator, Pair};
use super::individual::{Behaviour, EndReason, IndividualTrial};
use super::record::StepRecord;
use super::setup::TrialSetup;
use super::training::Training;
use crate::brain::{CtrnnParams, CtrnnState};
use crate::config::Config;
use crate::model::Model;
use crate::rng::raw;
use serde::{Deserialize, Serialize};

/// The set-ups and noise streams of one episode. A noise stream is given by its key
/// (`rng::key(...)`, the u64 `rng::stream` seeds its generator with), so the one-trial
/// kernel and the lanes of `batch::episodes` start the same stream.
pub trait Source {
    /// Training trial `k` (0-based, a tone trial included) of demo attempt `attempt`.
    fn training(&self, cfg: &Config, attempt: u32, k: u32) -> (TrialSetup, u64);
    /// The demo-trial of attempt `attempt`.
    fn demo(&self, cfg: &Config, attempt: u32) -> (DemoSetup, u64);
    /// Copy-trial `k`.
    fn copy(&self, cfg: &Config, k: usize) -> (CopySetup, u64);
    /// The key of a probe demonstrator's own stream in the demo-trial of attempt
    /// `attempt` (`task::probe::Script`; unused for the real demonstrator).
    fn probe(&self, attempt: u32) -> u64;
}

/// How an episode runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rules {
    /// Demo-trial attempts (C-10; 1 in the batteries).
    pub(crate) attempts: u32,
    /// Copy-trials after the demo (1 in phase 2, 8 in the batteries).
    pub copies: usize,
    /// The demo-trial stops on demonstrator failure (then, if attempts remain, the
    /// demonstrator is taught again and the demo rerun with the learner reset).
    pub(crate) stop_on_failure: bool,
    /// Evolution: a demonstrator that cannot be taught, or that failed every attempt,
    /// ends the episode with both scores 0. The batteries run the copy-trials anyway
    /// (after the last attempt, with whatever state training left), so the failure
    /// shows as E4.
    pub(crate) failures_end: bool,
    /// The demonstrator as trained, or a control (a ghost, a still one).
    pub(crate) demonstrator: Demonstrator,
    /// Cut the demo-trial after this many steps (the sweep).
    pub(crate) demo_length: Option<u32>,
    /// The behaviour the copy-trials are run and scored as, when it is not the one
    /// taught (phase 2's `controls` fitness: phototaxis after a probe).
    pub(crate) copy_as: Option<Behaviour>,
    /// Copy-trials without the wrong-way end rule, so each ends at the light, past
    /// 1.5·d0, or neither (`TrialState::without_wrong_way`; the decision table).
    pub(crate) neutral_copies: bool,
}

impl Rules {
    /// Phase 2's pair.
    pub(crate) fn phase2(cfg: &Config) -> Rules {
        Rules {
            attempts: cfg.demo_attempts,
            copies: 1,
            stop_on_failure: true,
            failures_end: true,
            demonstrator: Demonstrator::Real,
            demo_length: None,
            copy_as: None,
            neutral_copies: false,
        }
    }

    /// Phase 2's pair with `demonstrator` in its demo-trial: a probe (the `controls`
    /// fitness) is not a demonstration, so the learner's copy-trial is run and scored as
    /// what it should do when shown nothing, phototaxis, and a probe cannot fail C-10.
    pub(crate) fn phase2_with(cfg: &Config, demonstrator: Demonstrator) -> Rules {
        let rules = Rules::phase2(cfg);
        if demonstrator == Demonstrator::Real {
            return rules;
        }
        Rules { demonstrator, stop_on_failure: false, copy_as: Some(Behaviour::Phototaxis), ..rules }
    }

    /// What a phase-2 copy-trial after `demonstrator`, taught `taught`, is run as.
    pub(crate) fn phase2_with_behaviour(demonstrator: Demonstrator, taught: Behaviour) -> Behaviour {
        if demonstrator == Demonstrator::Real {
            taught
        } else {
            Behaviour::Phototaxis
        }
    }
    /// The batteries' repetition: a demo-trial (retried only under
    /// `Config::post_demo_retries`) with `demonstrator` in it, then 8 copy-trials.
    pub fn battery(cfg: &Config, demonstrator: Demonstrator) -> Rules {
        let retry = cfg.post_demo_retries;
        Rules {
            attempts: if retry { cfg.demo_attempts } else { 1 },
            copies: 8,
            stop_on_failure: retry,
            failures_end: false,
            demonstrator,
            demo_length: None,
            copy_as: None,
            neutral_copies: false,
        }
    }

    /// These rules with the demo-trial cut after `steps` steps (the sweep).
    pub fn cut_after(self, steps: u32) -> Rules {
        Rules { demo_length: Some(steps), ..self }
    }
}

/// What is running now.
#[derive(Clone, Debug)]
pub enum Stage {
    /// Teaching the demonstrator: one of its individual training trials.
    Training(IndividualTrial),
    /// The demo-trial: the demonstrator (or a probe) shows the behaviour beside the learner.
    Demo(DemoTrial),
    /// A copy-trial: the learner alone, scored on whether it copies the behaviour.
    Copy(CopyTrial),
    /// The episode is over (see [`Episode::outcome`]).
    Done,
}

impl Stage {
    /// The running trial's record (`None` once the episode is over). Its `distance` is
    /// the trial's own: the demonstrator's to the light in training, the learner's in
    /// the demo- and copy-trials.
    pub fn record(&self) -> Option<StepRecord> {
        match self {
            Stage::Training(t) => Some(StepRecord::of(&t.trial, t.d)),
            Stage::Demo(d) => Some(StepRecord::of(&d.trial, d.dl)),
            Stage::Copy(c) => Some(StepRecord::of(&c.inner.trial, c.inner.d)),
            Stage::Done => None,
        }
    }

    /// The role of each robot of the running trial, in world order.
    pub fn roles(&self) -> &'static [&'static str] {
        match self {
            Stage::Training(_) => &["demonstrator"],
            Stage::Demo(_) => &["demonstrator", "learner"],
            Stage::Copy(_) => &["learner"],
            Stage::Done => &[],
        }
    }
}

/// How a social-learning episode ended (phase 2's [`PairOutcome`](super::phase2::PairOutcome)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Outcome {
    /// The demo and copy-trials ran.
    Scored,
    /// Evolution: the demonstrator could not be taught in `train_tries` tries.
    TrainingFailed,
    /// Evolution: the demonstrator failed in all `attempts` demo-trials.
    DemonstratorFailed,
}

/// The demo-trial that counted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DemoSummary {
    /// The demonstrator's training succeeded.
    pub trained: bool,
    /// Eq. 5.
    pub score: f64,
    /// The demonstrator reached its own goal at some step.
    pub demonstrator_reached_goal: bool,
    /// The learner reached its goal at some step (Eq. 5's k).
    pub learner_reached_goal: bool,
    /// Demonstrator–learner centre distance at the end, cm.
    pub end_distance: f64,
    /// Steps the demo-trial ran.
    pub steps: u32,
}

/// One copy-trial: the learner alone after the demo, and whether it copied the behaviour.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct CopySummary {
    /// §9: the copy-trial ended at the goal of the behaviour shown.
    pub success: bool,
    /// Why it ended.
    pub(crate) end: Option<EndReason>,
    /// Steps the copy-trial ran.
    pub steps: u32,
    /// Steps with vl + vr > 0 (forward), for Fig. 7.
    pub forward: u32,
    /// Steps with vl + vr < 0 (backward), for Fig. 7.
    pub backward: u32,
}

/// One social-learning episode, steppable a world step at a time: teach the demonstrator, run the
/// demo-trial (retrying after a demonstrator failure), then the copy-trials. Phase 2, the social
/// batteries, the sweep and the lab all run this type.
#[derive(Clone, Debug)]
pub struct Episode<S: Source> {
    pub(crate) model: Model,
    pub(crate) params: CtrnnParams,
    pub(crate) behaviour: Behaviour,
    /// What the episode runs: demo attempts, copy-trials, the demonstrator, a demo cut.
    pub rules: Rules,
    pub(crate) source: S,
    /// What is running now.
    pub stage: Stage,
    /// The demonstrator's teaching (individual learning, C-9) of the current attempt.
    pub training: Training,
    /// Attempts begun (each: teach, then demo); the current attempt's index is
    /// `attempts − 1`.
    pub attempts: u32,
    /// The demo-trial that counted (none before one has ended).
    pub demo: Option<DemoSummary>,
    /// The copy-trials run so far, in order.
    pub copies: Vec<CopySummary>,
    /// Eq. 6 scores of the copy-trials.
    pub copy_scores: Vec<f64>,
    /// How it ended (none while it runs).
    pub outcome: Option<Outcome>,
    /// The noise key of the running trial (what its stream was seeded with).
    pub(crate) noise_key: u64,
    /// The demonstrator as the first attempt's training left it (the batteries run
    /// their ghost control and the sweep's other lengths from it).
    pub(crate) first_training: Option<Training>,
}

impl<S: Source> Episode<S> {
    /// An episode that starts by teaching the demonstrator.
    pub(crate) fn new(
        model: &Model,
        params: &CtrnnParams,
        behaviour: Behaviour,
        rules: Rules,
        source: S,
    ) -> Episode<S> {
        let training = Training::new(params, behaviour, model.cfg.train_tries);
        let mut e = Episode::bare(model, params, rules, source, training);
        e.next_training_trial();
        e
    }

    /// An episode whose demonstrator was already taught (`training` is over): it
    /// starts with the demo-trial. The sweep reuses one training for every L.
    pub fn taught(model: &Model, params: &CtrnnParams, rules: Rules, source: S, training: Training) -> Episode<S> {
        let mut e = Episode::bare(model, params, rules, source, training);
        e.training_over();
        e
    }

    fn bare(model: &Model, params: &CtrnnParams, rules: Rules, source: S, training: Training) -> Episode<S> {
        Episode {
            model: model.clone(),
            params: params.clone(),
            behaviour: training.behaviour,
            rules,
            source,
            stage: Stage::Done,
            training,
            attempts: 1,
            demo: None,
            copies: Vec::with_capacity(rules.copies),
            copy_scores: Vec::with_capacity(rules.copies),
            outcome: None,
            noise_key: 0,
            first_training: None,
        }
    }

    fn next_training_trial(&mut self) {
        if self.training.outcome.is_some() {
            return self.training_over();
        }
        let (setup, key) = self.source.training(&self.model.cfg, self.attempts - 1, self.training.trials);
        self.noise_key = key;
        match self.training.next(&self.model, &self.params, &setup, raw(key)) {
            Some(t) => self.stage = Stage::Training(t),
            None => self.training_over(),
        }
    }

    fn training_over(&mut self) {
        if self.attempts == 1 {
            self.first_training = Some(self.training.clone());
        }
        let trained = self.training.outcome == Some(true);
        if !trained && self.rules.failures_end {
            self.outcome = Some(Outcome::TrainingFailed);
            self.stage = Stage::Done;
            return;
        }
        let cfg = &self.model.cfg;
        let (setup, key) = self.source.demo(cfg, self.attempts - 1);
        self.noise_key = key;
        let learner = CtrnnState::reset(&self.params);
        // A probe shows no behaviour: its demo-trial's goal (Eq. 5's k) is the one the
        // copy-trial is judged by.
        let shown = self.rules.copy_as.unwrap_or(self.behaviour);
        let probe_key = self.source.probe(self.attempts - 1);
        let pair = Pair { demonstrator: self.training.state, learner, who: self.rules.demonstrator, probe_key };
        let mut d = DemoTrial::new(&self.model, &self.params, shown, &setup, pair, raw(key));
        d.stop_on_failure = self.rules.stop_on_failure;
        if let Some(l) = self.rules.demo_length {
            d.length = l;
        }
        self.stage = Stage::Demo(d);
    }

    fn demo_over(&mut self, d: &DemoTrial, end: DemoEnd) {
        if end == DemoEnd::DemonstratorFailed {
            if self.attempts < self.rules.attempts {
                self.attempts += 1;
                self.training = Training::new(&self.params, self.behaviour, self.model.cfg.train_tries);
                self.next_training_trial();
                return;
            }
            if self.rules.failures_end {
                self.outcome = Some(Outcome::DemonstratorFailed);
                self.stage = Stage::Done;
                return;
            }
        }
        self.demo = Some(DemoSummary {
            trained: self.training.outcome == Some(true),
            score: d.score(),
            demonstrator_reached_goal: d.demonstrator_reached_goal,
            learner_reached_goal: d.learner_reached_goal,
            end_distance: d.ddl,
            steps: d.trial.steps,
        });
        let (pose, state) = d.learner();
        self.start_copy(pose, state);
    }

    fn start_copy(&mut self, pose: crate::sim::robot::Pose, state: CtrnnState) {
        if self.copies.len() >= self.rules.copies {
            self.outcome = Some(Outcome::Scored);
            self.stage = Stage::Done;
            return;
        }
        let cfg = &self.model.cfg;
        let (setup, key) = self.source.copy(cfg, self.copies.len());
        self.noise_key = key;
        let behaviour = self.rules.copy_as.unwrap_or(self.behaviour);
        let mut t = CopyTrial::new(&self.model, &self.params, behaviour, (pose, state), &setup, raw(key));
        if self.rules.neutral_copies {
            t.inner.state.without_wrong_way();
        }
        self.stage = Stage::Copy(t);
    }

    /// The running trial's name: "training K (tone|photo|anti)", "demo" or "copy K"; a
    /// demo attempt after the first (C-10 retries) adds " (attempt N)" to its training
    /// and demo. `None` once the episode is over.
    pub fn trial_name(&self) -> Option<String> {
        let again = if self.attempts > 1 { format!(" (attempt {})", self.attempts) } else { String::new() };
        Some(match &self.stage {
            Stage::Training(t) => format!("training {} ({}){again}", self.training.trials + 1, t.kind.short_name()),
            Stage::Demo(_) => format!("demo{again}"),
            Stage::Copy(_) => format!("copy {}", self.copies.len() + 1),
            Stage::Done => return None,
        })
    }

    /// One world step of whatever runs now (moving on to the next trial when it ends).
    /// Returns false once the episode is over.
    #[inline]
    pub fn step(&mut self) -> bool {
        self.step_seen(|_| {})
    }

    /// [`Episode::step`], showing `seen` the running trial after its step and before
    /// the episode moves on, so a trial's last step can be recorded (`mimic trial
    /// --social`).
    #[inline]
    pub fn step_seen(&mut self, mut seen: impl FnMut(&Stage)) -> bool {
        let ended = match &mut self.stage {
            Stage::Training(t) => t.step().is_some(),
            Stage::Demo(d) => d.step().is_some(),
            Stage::Copy(c) => c.step().is_some(),
            Stage::Done => return false,
        };
        seen(&self.stage);
        if ended {
            self.trial_over();
        }
        self.outcome.is_none()
    }

    /// The running trial ended: record it and start the next one.
    pub(crate) fn trial_over(&mut self) {
        match std::mem::replace(&mut self.stage, Stage::Done) {
            Stage::Training(t) => {
                self.training.finish(&t);
                self.next_training_trial();
            }
            Stage::Demo(d) => {
                let end = d.end.expect("demo over");
                self.demo_over(&d, end);
            }
            Stage::Copy(c) => {
                self.copies.push(CopySummary {
                    success: c.success(),
                    end: c.inner.end,
                    steps: c.steps(),
                    forward: c.forward_steps,
                    backward: c.backward_steps,
                });
                self.copy_scores.push(c.score());
                let (pose, state) = c.learner();
                self.start_copy(pose, state);
            }
            Stage::Done => {}
        }
    }

    /// Runs to the end.
    pub fn run(&mut self) -> Outcome {
        while self.step() {}
        self.outcome.expect("episode over")
    }
}
