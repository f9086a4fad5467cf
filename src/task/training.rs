//! Teaching the demonstrator (SPEC §8, Choice C-9): a reset clone runs single-robot
//! §7 trials — phototaxis: phototaxis trials until one succeeds; antiphototaxis: one
//! tone trial (not a try), then antiphototaxis trials until one succeeds — at most
//! `train_tries` tries. It enters the demo-trial with the neuron state at the end of
//! the successful trial.
//!
//! Steppable: `Training::next` hands out the next [`IndividualTrial`] (the TUI steps
//! it), `Training::finish` takes it back. [`train`] drives the loop.

use super::individual::{Behaviour, IndividualTrial, TrialKind};
use super::setup::TrialSetup;
use crate::brain::{CtrnnParams, CtrnnState};
use crate::model::Model;
use crate::rng::Rng;

/// Teaching the demonstrator (SPEC §8, C-9): single-robot trials of the behaviour until one
/// succeeds or the tries run out.
#[derive(Clone, Debug)]
pub struct Training {
    pub(crate) behaviour: Behaviour,
    pub(crate) max_tries: u32,
    /// Tries (counted trials) run so far.
    pub tries: u32,
    /// Trials run so far, the tone trial included; the index of the next trial.
    pub trials: u32,
    /// The clone's neuron state after the last trial.
    pub state: CtrnnState,
    /// `Some(true)` once a try succeeded, `Some(false)` when the tries ran out.
    pub outcome: Option<bool>,
}

impl Training {
    /// The teaching of a reset clone of `params` to show `behaviour`, in at most `max_tries` tries.
    pub fn new(params: &CtrnnParams, behaviour: Behaviour, max_tries: u32) -> Training {
        Training {
            behaviour,
            max_tries,
            tries: 0,
            trials: 0,
            state: CtrnnState::reset(params),
            outcome: if max_tries == 0 { Some(false) } else { None },
        }
    }

    /// What the next trial asks for, or `None` once training is over.
    pub(crate) fn next_kind(&self) -> Option<TrialKind> {
        if self.outcome.is_some() {
            return None;
        }
        Some(match self.behaviour {
            Behaviour::Phototaxis => TrialKind::Phototaxis,
            Behaviour::Antiphototaxis if self.trials == 0 => TrialKind::Tone,
            Behaviour::Antiphototaxis => TrialKind::Antiphototaxis,
        })
    }

    /// The next training trial on `setup` (a one-robot set-up), or `None` when over.
    pub(crate) fn next(
        &self,
        model: &Model,
        params: &CtrnnParams,
        setup: &TrialSetup,
        noise: Rng,
    ) -> Option<IndividualTrial> {
        let kind = self.next_kind()?;
        Some(IndividualTrial::new(&model.cfg, model.sensors.clone(), setup, kind, [self.state; 3], params, noise))
    }

    /// Takes back a finished training trial.
    pub(crate) fn finish(&mut self, t: &IndividualTrial) {
        self.state = t.brains()[0];
        self.trials += 1;
        if t.kind == TrialKind::Tone {
            return;
        }
        self.tries += 1;
        if t.success() {
            self.outcome = Some(true);
        } else if self.tries >= self.max_tries {
            self.outcome = Some(false);
        }
    }

    /// The trained state, if training succeeded.
    pub fn trained(&self) -> Option<CtrnnState> {
        (self.outcome == Some(true)).then_some(self.state)
    }
}

/// Runs a whole training; trial `k` (0-based, the tone trial included) runs on
/// `setup_of(k)` with noise `noise_of(k)`.
pub fn train(
    model: &Model,
    params: &CtrnnParams,
    behaviour: Behaviour,
    mut setup_of: impl FnMut(u32) -> TrialSetup,
    mut noise_of: impl FnMut(u32) -> Rng,
) -> Training {
    let mut tr = Training::new(params, behaviour, model.cfg.train_tries);
    while tr.outcome.is_none() {
        let k = tr.trials;
        let mut t = tr.next(model, params, &setup_of(k), noise_of(k)).expect("training not over");
        t.run();
        tr.finish(&t);
    }
    tr
}
