//! Stepping one trial for the Arena and Neurons panes. The trial is the core's own type
//! (`IndividualTrial`, or a social run: any `trial_run::TrialRun`), built here and
//! stepped one world step at a time; every step's `StepRecord` is kept, so stepping
//! back is instant and both panes read the same step.

use super::trial_run::{TrialInfo, TrialRun};
use mimic::brain::CtrnnState;
use mimic::evolve::store::GenomeFile;
use mimic::model::Model;
use mimic::rng::{stream, Purpose};
use mimic::task::demo::Demonstrator;
use mimic::task::record::StepRecord;
use mimic::task::{setup, Behaviour, Condition, IndividualTrial, TrialKind};

/// Why an individual trial ended, in plain words.
pub fn end_words(e: mimic::task::individual::EndReason) -> String {
    use mimic::task::individual::EndReason as E;
    match e {
        E::Time => "time up",
        E::ReachedLight => "reached the light",
        E::LeftLight => "went too far from the light",
        E::Collisions => "too many collisions",
        E::WrongWay => "went the wrong way too long",
        E::ToneEnded => "the tone ended",
    }
    .to_string()
}

/// `TrialInfo::end` in plain words: an `EndReason`'s name (what the info keeps, as the
/// kernels' tests compare it) becomes its words; anything else (`8/8 copies succeeded`)
/// is already words.
pub fn end_text(end: &str) -> String {
    use mimic::task::individual::EndReason as E;
    let all = [E::Time, E::ReachedLight, E::LeftLight, E::Collisions, E::WrongWay, E::ToneEnded];
    all.into_iter().find(|e| format!("{e:?}") == end).map_or_else(|| end.to_string(), end_words)
}

/// Where the light starts relative to a single robot's heading.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightPlace {
    /// The §7 set-up: a random bearing.
    Random,
    /// §9: the robot faces the light (± 10°).
    Front,
    /// §9: the robot faces away from it.
    Behind,
}

/// Which trial to step.
#[derive(Clone, Debug, PartialEq)]
pub struct TrialSpec {
    /// Index into the lab's genome list.
    pub genome: usize,
    pub robots: usize,
    pub kind: TrialKind,
    pub light: LightPlace,
    pub seed: u64,
    /// A social run (demonstrator training, demo-trial, 8 copy-trials) instead.
    pub social: Option<(Behaviour, Condition)>,
    /// A social run's demonstrator in the demo-trial: as trained (`Real`), the ghost, or
    /// a probe (`mimic trial --social --demonstrator KIND`).
    pub demonstrator: Demonstrator,
}

impl Default for TrialSpec {
    fn default() -> Self {
        TrialSpec {
            genome: 0,
            robots: 1,
            kind: TrialKind::Phototaxis,
            light: LightPlace::Random,
            seed: 1,
            social: None,
            demonstrator: Demonstrator::Real,
        }
    }
}

/// Builds the trial of a spec with the streams `mimic trial` uses, so
/// `mimic trial --seed S` records the same trial the lab shows.
pub fn build(model: &Model, genome: &GenomeFile, spec: &TrialSpec) -> Box<dyn TrialRun> {
    let params = genome.genes.decode(model.cfg.dt);
    if let Some((b, c)) = spec.social {
        return Box::new(super::social::SocialRun::new(model, &params, spec.seed, (b, c), spec.demonstrator));
    }
    let n = spec.robots.clamp(1, 3);
    let mut rng = stream(spec.seed, Purpose::SingleTrial, &[n as u64, 0]);
    let s = match (n, spec.light) {
        (1, LightPlace::Front) => setup::facing(&model.cfg, true, &mut rng),
        (1, LightPlace::Behind) => setup::facing(&model.cfg, false, &mut rng),
        _ => setup::individual(&model.cfg, n, &mut rng),
    };
    let noise = stream(spec.seed, Purpose::SingleTrial, &[n as u64, 1]);
    let brains = [CtrnnState::reset(&params); 3];
    Box::new(IndividualTrial::new(&model.cfg, model.sensors.clone(), &s, spec.kind, brains, &params, noise))
}

/// Steps per tick (a tick is 0.1 s, one world step is 0.1 s: speed 1 is real time).
pub const SPEEDS: &[u32] = &[1, 2, 5, 10, 25];

pub struct Stepper {
    pub spec: TrialSpec,
    run: Box<dyn TrialRun>,
    pub records: Vec<StepRecord>,
    /// The segment of each record.
    pub segs: Vec<usize>,
    pub info: TrialInfo,
    /// The record shown.
    pub cursor: usize,
    pub playing: bool,
    pub speed: usize,
    /// Start the next seed by itself when a played trial ends (the opening screen).
    pub auto_next: bool,
    /// Ticks left to show a finished trial before `auto_next` moves on.
    hold: u32,
}

impl Stepper {
    pub fn new(spec: TrialSpec, run: Box<dyn TrialRun>) -> Stepper {
        let records = vec![run.record()];
        let segs = vec![run.segment()];
        let info = run.info();
        Stepper { spec, run, records, segs, info, cursor: 0, playing: false, speed: 0, auto_next: false, hold: 10 }
    }

    pub fn shown(&self) -> &StepRecord {
        &self.records[self.cursor]
    }

    pub fn over(&self) -> bool {
        self.info.end.is_some()
    }

    /// One step forward: replays a kept record, or computes the next step.
    pub fn forward(&mut self) -> bool {
        if self.cursor + 1 < self.records.len() {
            self.cursor += 1;
            return true;
        }
        if self.over() {
            return false;
        }
        let ended = self.run.step();
        self.records.push(self.run.record());
        self.segs.push(self.run.segment());
        if ended || self.run.segment() != self.segs[self.segs.len() - 2] {
            self.info = self.run.info();
        }
        self.cursor += 1;
        true
    }

    pub fn back(&mut self) -> bool {
        if self.cursor == 0 {
            return false;
        }
        self.cursor -= 1;
        true
    }

    /// Forward to the first step of the next segment (computing steps as needed), or to
    /// the end of the last one.
    pub fn next_segment(&mut self) {
        self.playing = false;
        let here = self.segs[self.cursor];
        while self.forward() {
            if self.segs[self.cursor] != here {
                break;
            }
        }
    }

    /// Back to the first step of this segment, or of the previous one when already there.
    pub fn prev_segment(&mut self) {
        self.playing = false;
        let start = |s: &Stepper, seg: usize| s.segs.iter().position(|&x| x == seg).unwrap_or(0);
        let here = start(self, self.segs[self.cursor]);
        self.cursor = if here < self.cursor || here == 0 { here } else { start(self, self.segs[here - 1]) };
    }

    pub fn at_end(&self) -> bool {
        self.over() && self.cursor + 1 == self.records.len()
    }

    /// Called every tick; returns whether the shown step changed. `next` builds the
    /// trial of a new seed when `auto_next` moves on.
    pub fn tick(&mut self, next: impl FnOnce(&TrialSpec) -> Box<dyn TrialRun>) -> bool {
        if !self.playing {
            return false;
        }
        if self.at_end() {
            if !self.auto_next {
                self.playing = false;
                return true;
            }
            if self.hold > 0 {
                self.hold -= 1;
                return false;
            }
            let mut spec = self.spec.clone();
            spec.seed += 1;
            let run = next(&spec);
            self.replace(spec, run);
            self.playing = true;
            return true;
        }
        let mut changed = false;
        for _ in 0..SPEEDS[self.speed] {
            changed |= self.forward();
        }
        changed
    }

    /// Swaps in a new trial, keeping play state and speed.
    pub fn replace(&mut self, spec: TrialSpec, run: Box<dyn TrialRun>) {
        let (playing, speed, auto) = (self.playing, self.speed, self.auto_next);
        *self = Stepper::new(spec, run);
        self.playing = playing;
        self.speed = speed;
        self.auto_next = auto;
    }
}
