//! A social run to step in the lab: the very `Episode` the Table 2 battery scores
//! (`posteval::repetition::episode`). The demonstrator's training trials (C-9), the
//! demo-trial and the 8 copy-trials are stepped as segments (`[`/`]` jump between them).
//! Seed S shows repetition 0 of `mimic post-eval social --seed S`; with a demonstrator
//! other than the real one (the ghost or a probe, picked in the trial form), repetition 0
//! of `mimic trial --social B --demonstrator KIND --seed S`.

use super::trial_run::{Role, Segment, TrialInfo, TrialRun};
use mimic::brain::CtrnnParams;
use mimic::model::Model;
use mimic::posteval::repetition::{episode, RepSource};
use mimic::task::demo::Demonstrator;
use mimic::task::episode::{Episode, Stage};
use mimic::task::record::StepRecord;
use mimic::task::{Behaviour, Condition};

pub struct SocialRun {
    model: Model,
    behaviour: Behaviour,
    condition: Condition,
    who: Demonstrator,
    ep: Episode<RepSource>,
    segments: Vec<Segment>,
    /// The last record of a demo- or copy-trial (shown once the episode is over).
    last: StepRecord,
}

impl SocialRun {
    /// Repetition 0 of seed `seed`, teaching `b` in condition `c`, with `who` in the
    /// demo-trial.
    pub fn new(
        model: &Model,
        params: &CtrnnParams,
        seed: u64,
        (b, c): (Behaviour, Condition),
        who: Demonstrator,
    ) -> SocialRun {
        // The battery's model, as `mimic trial --social` runs it (full-length demos).
        let model = model.for_batteries();
        let src = RepSource { seed, behaviour: b, condition: c, rep: 0 };
        let ep = episode(&model, params, src, who, None);
        let mut run = SocialRun {
            model,
            behaviour: b,
            condition: c,
            who,
            last: record_of(&ep).expect("an episode starts with training"),
            ep,
            segments: vec![],
        };
        run.push_segment();
        run
    }

    fn push_segment(&mut self) {
        let Some(name) = self.ep.trial_name() else { return };
        let (roles, d0) = match &self.ep.stage {
            Stage::Training(t) => (vec![Role::Demonstrator], t.d0),
            Stage::Demo(d) => (vec![Role::Demonstrator, Role::Learner], d.dd0),
            Stage::Copy(t) => (vec![Role::Learner], t.dll0),
            Stage::Done => return,
        };
        self.segments.push(Segment { name, roles, d0 });
    }
}

fn record_of(ep: &Episode<RepSource>) -> Option<StepRecord> {
    ep.stage.record()
}

impl TrialRun for SocialRun {
    fn step(&mut self) -> bool {
        if matches!(self.ep.stage, Stage::Done) {
            return true;
        }
        self.ep.step();
        // A trial that ended has been replaced by the next one, at its set-up (step 0).
        if let Some(r) = record_of(&self.ep) {
            let moved_on = r.step == 0;
            self.last = r;
            if moved_on {
                self.push_segment();
            }
        }
        matches!(self.ep.stage, Stage::Done)
    }

    fn record(&self) -> StepRecord {
        record_of(&self.ep).unwrap_or_else(|| self.last.clone())
    }

    fn segment(&self) -> usize {
        self.segments.len() - 1
    }

    fn info(&self) -> TrialInfo {
        let trained = match self.ep.demo {
            Some(d) if !d.trained => " (training failed)",
            _ => "",
        };
        let over = matches!(self.ep.stage, Stage::Done);
        let successes = self.ep.copies.iter().filter(|c| c.success).count();
        // A demonstrator other than the real one is named in the label, all through the run.
        let who = if self.who == Demonstrator::Real { String::new() } else { format!(" · {}", self.who.name()) };
        TrialInfo {
            // The Arena adds the name of the segment shown (`[`/`]` move between them).
            label: format!("social {} {}{who}{trained}", self.behaviour.name(), self.condition.name()),
            segments: self.segments.clone(),
            goal_cm: self.model.cfg.goal_cm,
            far_factor: self.model.cfg.anti_goal_factor,
            max_steps: self.model.cfg.max_steps,
            end: over.then(|| format!("{successes}/{} copies succeeded", self.ep.rules.copies)),
            score: None,
            demonstrator: Some(self.who),
        }
    }
}
