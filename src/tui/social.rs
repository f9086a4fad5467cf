//! A social run to step in the lab, with the very functions the Table 2 battery runs
//! (`posteval::social::{training, demo_trial, copy_trial}`): the demonstrator is taught
//! (not shown), then the demo-trial and the 8 copy-trials are stepped as segments. Seed
//! S shows repetition 0 of `mimic post-eval --seed S`.

use super::stepper::{Role, Segment, TrialInfo, TrialRun};
use crate::brain::CtrnnParams;
use crate::model::Model;
use crate::posteval::social::{behaviour_name, copy_trial, demo_trial, training, COPIES};
use crate::task::record::StepRecord;
use crate::task::{Behaviour, Condition, CopyTrial, DemoTrial};

enum Stage {
    Demo(Box<DemoTrial>),
    Copy(usize, Box<CopyTrial>),
}

pub struct SocialRun {
    model: Model,
    params: CtrnnParams,
    seed: u64,
    behaviour: Behaviour,
    condition: Condition,
    trained: bool,
    stage: Stage,
    segments: Vec<Segment>,
    successes: u32,
    over: bool,
}

impl SocialRun {
    pub fn new(model: &Model, params: &CtrnnParams, seed: u64, b: Behaviour, c: Condition) -> SocialRun {
        let tr = training(model, params, seed, b, c, 0);
        let d = demo_trial(model, params, seed, b, c, 0, tr.state, false, None);
        let seg = Segment { name: "demo".into(), roles: vec![Role::Demonstrator, Role::Learner], d0: d.dd0 };
        SocialRun {
            model: model.clone(),
            params: params.clone(),
            seed,
            behaviour: b,
            condition: c,
            trained: tr.outcome == Some(true),
            stage: Stage::Demo(Box::new(d)),
            segments: vec![seg],
            successes: 0,
            over: false,
        }
    }
}

impl TrialRun for SocialRun {
    fn step(&mut self) -> bool {
        if self.over {
            return true;
        }
        let next = match &mut self.stage {
            Stage::Demo(d) => d.step().map(|_| (0, d.learner())),
            Stage::Copy(k, t) => match t.step() {
                Some(_) => {
                    self.successes += t.success() as u32;
                    if *k + 1 == COPIES {
                        self.over = true;
                        return true;
                    }
                    Some((*k + 1, t.learner()))
                }
                None => None,
            },
        };
        if let Some((k, (pose, state))) = next {
            let (m, p, s, b, c) = (&self.model, &self.params, self.seed, self.behaviour, self.condition);
            let t = copy_trial(m, p, s, b, c, 0, k, pose, state);
            self.segments.push(Segment { name: format!("copy {}", k + 1), roles: vec![Role::Learner], d0: t.dll0 });
            self.stage = Stage::Copy(k, Box::new(t));
        }
        false
    }

    fn record(&self) -> StepRecord {
        match &self.stage {
            Stage::Demo(d) => StepRecord::of(&d.trial, d.dl),
            Stage::Copy(_, t) => StepRecord::of(&t.inner.trial, t.inner.d),
        }
    }

    fn segment(&self) -> usize {
        self.segments.len() - 1
    }

    fn info(&self) -> TrialInfo {
        let seg = &self.segments[self.segments.len() - 1].name;
        let trained = if self.trained { "" } else { " (training failed)" };
        TrialInfo {
            label: format!("social {} {}{trained} · {seg}", behaviour_name(self.behaviour), self.condition.name()),
            segments: self.segments.clone(),
            goal_cm: self.model.cfg.goal_cm,
            far_factor: self.model.cfg.anti_goal_factor,
            max_steps: self.model.cfg.max_steps,
            end: self.over.then(|| format!("{}/{COPIES} copies succeeded", self.successes)),
            score: None,
        }
    }
}
