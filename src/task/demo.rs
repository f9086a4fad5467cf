//! The demo-trial (SPEC §8): a trained demonstrator and a reset learner — two clones —
//! side by side; the learner scores by staying close (Eq. 5). Phase 2, the social
//! batteries, the demo-length sweep and the TUI all step this one type.
//!
//! Robot 0 of the world is the demonstrator, robot 1 the learner ([`DEMONSTRATOR`],
//! [`LEARNER`]); robot 0 senses (and draws its noise) first.

use super::individual::Behaviour;
use super::probe::Script;
use super::score;
use super::trial::Trial;
use crate::brain::{CtrnnParams, CtrnnState};
use crate::config::{Config, DemoLength, WrongWayRule};
use crate::model::Model;
use crate::rng::{int_incl, uniform, Rng};
use crate::sim::robot::{Body, Pose, BODY_RADIUS_CM};
use crate::sim::world::{centroid, distance, World};
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// World index of the demonstrator.
pub const DEMONSTRATOR: usize = 0;
/// World index of the learner.
pub const LEARNER: usize = 1;

/// The demonstrator of a demo-trial: as trained, or a control or probe of the batteries
/// (docs/model.md, "Controls" and "Probe demonstrators"). Every kind is placed and
/// trained as usual; the probes' wheels follow a `Script`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Demonstrator {
    /// The trained demonstrator, driving. (Written "Moving" in files, its name before
    /// the moving probes existed.)
    #[default]
    #[serde(rename = "Moving")]
    Real,
    /// §9 no-contact control: demonstrator and learner neither sense each other (IR)
    /// nor touch.
    Ghost,
    /// Its motors held at zero for the whole demo-trial: sensed by the learner, and
    /// pushed in contacts, as usual, but it never drives.
    Still,
    /// A probe: it drives as trained for the first K steps, then is still (as `Still`)
    /// for the rest of the demo-trial. `StopsAfter(0)` is `Still`.
    StopsAfter(u32),
    /// A probe that moves without showing either behaviour: it drives a circle of a
    /// random radius, speed and direction after a random delay (`Script`).
    Circle,
    /// A probe that moves without showing either behaviour: a random walk (`Script`).
    /// Never used in training (phase 2's `controls` fitness): the batteries' held-out probe.
    Walk,
}

impl Demonstrator {
    /// The steps it drives before its motors are held at zero (None: it never stops, or
    /// it is not its controller that drives).
    pub(crate) fn stops_after(self) -> Option<u32> {
        match self {
            Demonstrator::Still => Some(0),
            Demonstrator::StopsAfter(k) => Some(k),
            _ => None,
        }
    }

    /// Its name on the command line and in tables: real, ghost, still, circle, walk,
    /// stop-K.
    pub fn name(self) -> String {
        match self {
            Demonstrator::Real => "real".into(),
            Demonstrator::Ghost => "ghost".into(),
            Demonstrator::Still => "still".into(),
            Demonstrator::StopsAfter(k) => format!("stop-{k}"),
            Demonstrator::Circle => "circle".into(),
            Demonstrator::Walk => "walk".into(),
        }
    }

    /// What drives its wheels (None: its own controller, all the way), drawing any
    /// randomness from the stream keyed `key` (`task::probe`).
    pub(crate) fn script(self, key: u64) -> Option<Script> {
        match self {
            Demonstrator::Real | Demonstrator::Ghost => None,
            Demonstrator::Still => Some(Script::stops_after(0)),
            Demonstrator::StopsAfter(k) => Some(Script::stops_after(k)),
            Demonstrator::Circle => Some(Script::circle(key)),
            Demonstrator::Walk => Some(Script::walk(key)),
        }
    }

    /// What it is, in words (the lab's arena legend, trial headers).
    pub fn describe(self) -> String {
        match self {
            Demonstrator::Real => "the trained demonstrator".into(),
            Demonstrator::Ghost => "a ghost demonstrator (not sensed, no contact)".into(),
            Demonstrator::Still => "a still probe (motors at zero)".into(),
            Demonstrator::StopsAfter(k) => format!("a probe that stops after {k} steps"),
            Demonstrator::Circle => "a circling probe (shows neither behaviour)".into(),
            Demonstrator::Walk => "a random-walk probe (shows neither behaviour)".into(),
        }
    }
}

/// real, ghost, still, circle, walk or stop-K (K steps, then still), in either case.
impl std::str::FromStr for Demonstrator {
    type Err = String;
    fn from_str(s: &str) -> Result<Demonstrator, String> {
        let l = s.to_ascii_lowercase();
        Ok(match l.as_str() {
            "real" => Demonstrator::Real,
            "ghost" => Demonstrator::Ghost,
            "still" => Demonstrator::Still,
            "circle" => Demonstrator::Circle,
            "walk" => Demonstrator::Walk,
            _ => match l.strip_prefix("stop-").map(str::parse::<u32>) {
                Some(Ok(k)) => Demonstrator::StopsAfter(k),
                _ => return Err(format!("real, ghost, still, circle, walk or stop-K, not {s:?}")),
            },
        })
    }
}

impl std::fmt::Display for Demonstrator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(&self.name())
    }
}

/// Where the light and the demonstrator start relative to the learner (the paper's
/// evaluation groups FL, FR, BL, BR).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Condition {
    /// F: the light lies ahead of the learner on its heading axis; B: behind it.
    pub front: bool,
    /// L: the demonstrator is on the learner's left (+90° from its heading, counter-
    /// clockwise), i.e. the learner is right of the demonstrator; R: on its right.
    pub demonstrator_left: bool,
}

impl Condition {
    /// FL, FR, BL, BR in the paper's table order.
    pub const ALL: [Condition; 4] = [
        Condition { front: true, demonstrator_left: true },
        Condition { front: true, demonstrator_left: false },
        Condition { front: false, demonstrator_left: true },
        Condition { front: false, demonstrator_left: false },
    ];

    /// The condition's name: FL, FR, BL or BR (light in Front or Behind, demonstrator on the Left
    /// or Right).
    pub fn name(&self) -> &'static str {
        match (self.front, self.demonstrator_left) {
            (true, true) => "FL",
            (true, false) => "FR",
            (false, true) => "BL",
            (false, false) => "BR",
        }
    }

    /// Index in [`Condition::ALL`].
    pub fn index(&self) -> usize {
        (!self.front as usize) * 2 + (!self.demonstrator_left as usize)
    }
}

/// Its name (FL, FR, BL, BR), padded as a `str` is (`{:<6}`).
impl std::fmt::Display for Condition {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(self.name())
    }
}

/// A condition written as its name, "FL" (`#[serde(with = "by_name")]`): the tables'
/// rows (Table 2, the sweep) are keyed by `Condition` but read and write the string
/// they always did.
pub mod by_name {
    use super::Condition;
    use serde::{Deserialize, Deserializer, Serializer};

    pub(crate) fn serialize<S: Serializer>(c: &Condition, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(c.name())
    }

    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Condition, D::Error> {
        let name = String::deserialize(d)?;
        name.parse().map_err(|_| serde::de::Error::custom(format!("no condition {name:?} (FL, FR, BL or BR)")))
    }
}

/// FL, FR, BL or BR, in either case (the CLI's `--condition` reads it so).
impl std::str::FromStr for Condition {
    type Err = String;
    fn from_str(s: &str) -> Result<Condition, String> {
        Condition::ALL
            .into_iter()
            .find(|c| c.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| format!("FL, FR, BL or BR, not {s:?}"))
    }
}

/// The start of one demo-trial.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DemoSetup {
    pub(crate) condition: Condition,
    pub(crate) demonstrator: Pose,
    pub(crate) learner: Pose,
    pub(crate) light: (f64, f64),
    /// Initial learner–light distance, cm.
    pub(crate) dl0: f64,
    /// Steps the demo-trial lasts (C-14: `max_steps`; C-16: drawn).
    pub(crate) length: u32,
}

/// Draws a demo-trial set-up. Geometry (a documented choice; SPEC §8 leaves it open):
/// the learner at the origin with a uniformly random heading θ; the demonstrator beside
/// it, centres `2r + gap` apart (gap U[demo_gap_min, demo_gap_max]) on the line through
/// the learner at θ + 90° (L) or θ − 90° (R); both headings θ, each then ± its own
/// U[−heading_noise_deg, +heading_noise_deg] (0 in evolution, §9's 10° in the
/// batteries); the light at dl0 ∈ U[d0_min, d0_max] from the learner on its heading axis
/// before noise, ahead (F) or behind (B). Draw order: θ, gap, dl0, learner noise,
/// demonstrator noise, then the length under C-16.
pub fn demo_setup(cfg: &Config, condition: Condition, heading_noise_deg: f64, rng: &mut Rng) -> DemoSetup {
    let theta = uniform(rng, 0.0, TAU);
    let gap = uniform(rng, cfg.demo_gap_min_cm, cfg.demo_gap_max_cm);
    let dl0 = uniform(rng, cfg.d0_min_cm, cfg.d0_max_cm);
    let nl = uniform(rng, -heading_noise_deg, heading_noise_deg).to_radians();
    let nd = uniform(rng, -heading_noise_deg, heading_noise_deg).to_radians();
    let side = theta + if condition.demonstrator_left { FRAC_PI_2 } else { -FRAC_PI_2 };
    let c = 2.0 * BODY_RADIUS_CM + gap;
    let to_light = theta + if condition.front { 0.0 } else { PI };
    let length = match cfg.demo_length {
        DemoLength::Full | DemoLength::PaperEarlyEnd => cfg.max_steps,
        DemoLength::Random { min, max } => int_incl(rng, min, max),
    };
    DemoSetup {
        condition,
        learner: Pose { x: 0.0, y: 0.0, theta: theta + nl },
        demonstrator: Pose { x: c * side.cos(), y: c * side.sin(), theta: theta + nd },
        light: (dl0 * to_light.cos(), dl0 * to_light.sin()),
        dl0,
        length,
    }
}

/// Why a demo-trial ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum DemoEnd {
    /// It ran its full length (C-14: always, unless the demonstrator failed).
    Length,
    /// Before reaching its goal the demonstrator moved the wrong way for more than
    /// `wrong_way_steps` steps (C-10): F'' = 0, the demonstrator is taught again.
    DemonstratorFailed,
    /// `DemoLength::PaperEarlyEnd` only: the pair's centroid reached the light.
    ReachedLight,
    /// `PaperEarlyEnd` only: the centroid passed 1.5× its initial light distance.
    LeftLight,
    /// `PaperEarlyEnd` only: more than c_max collisions per robot.
    Collisions,
    /// `PaperEarlyEnd` only: demonstrator and learner more than `ddl_cap_cm` apart.
    Apart,
}

/// One demo-trial (SPEC §8): the demonstrator shows the behaviour it was taught beside the learner,
/// which watches and may follow; scored by Eq. 5.
#[derive(Clone, Debug)]
pub struct DemoTrial {
    /// The world of the two robots, their brains and the sensor model it steps.
    pub trial: Trial,
    /// What the demonstrator was taught.
    pub(crate) behaviour: Behaviour,
    pub(crate) setup: DemoSetup,
    /// Steps after which the trial ends (the set-up's length, or a sweep's cut).
    pub(crate) length: u32,
    /// Stop on demonstrator failure (evolution, C-10). The batteries run the demo to
    /// its length whatever the demonstrator does and report E4 instead.
    pub stop_on_failure: bool,
    /// Initial demonstrator–light distance, cm.
    pub dd0: f64,
    /// Current demonstrator–light, learner–light, demonstrator–learner (centre) distances.
    pub(crate) dd: f64,
    /// The learner–light distance, cm.
    pub dl: f64,
    /// The demonstrator–learner distance, cm.
    pub ddl: f64,
    /// Largest demonstrator–learner centre distance so far (Eq. 5's ddl).
    pub ddl_max: f64,
    /// The demonstrator reached its own goal at some step (light < goal, or > 1.5·dd0).
    pub demonstrator_reached_goal: bool,
    /// The learner reached its goal at some step (Eq. 5's k).
    pub learner_reached_goal: bool,
    pub(crate) end: Option<DemoEnd>,
    best_dd: f64,
    streak: u32,
    centroid_d0: f64,
    /// What drives the demonstrator's wheels when it is a probe (None: its controller).
    script: Option<Script>,
    rules: Rules,
}

#[derive(Clone, Copy, Debug)]
struct Rules {
    wrong_way: WrongWayRule,
    wrong_way_steps: u32,
    goal: f64,
    anti_factor: f64,
    c_max: f64,
    ddl_cap: f64,
    paper_early_end: bool,
}

/// Who is in a demo-trial: the demonstrator's trained state, the learner's start (y = 0
/// in the model), what drives the demonstrator's body (as trained, or a control), and
/// the key of a probe's own stream (`Source::probe`).
#[derive(Clone, Copy, Debug)]
pub struct Pair {
    /// The demonstrator's neuron state as its training left it.
    pub demonstrator: CtrnnState,
    /// The learner's neuron state at the start.
    pub learner: CtrnnState,
    /// What drives the demonstrator's body: as trained, or a control.
    pub who: Demonstrator,
    /// The key of a probe's own stream (`Source::probe`).
    pub probe_key: u64,
}

impl DemoTrial {
    /// A demo-trial of `behaviour` from `setup`, with the brains and the control of `pair`.
    pub fn new(
        model: &Model,
        params: &CtrnnParams,
        behaviour: Behaviour,
        setup: &DemoSetup,
        pair: Pair,
        noise: Rng,
    ) -> DemoTrial {
        let (cfg, who) = (&model.cfg, pair.who);
        let bodies = [Body::new(setup.demonstrator), Body::new(setup.learner)];
        let mut world = World::new(model.sensors.clone(), &bodies, setup.light);
        world.ghost = who == Demonstrator::Ghost;
        let mut script = who.script(pair.probe_key);
        world.held[DEMONSTRATOR] = script.as_mut().and_then(|s| s.motors(0));
        let brains = [pair.demonstrator, pair.learner, pair.learner];
        let dd = world.light_distance((bodies[0].x, bodies[0].y));
        let dl = world.light_distance((bodies[1].x, bodies[1].y));
        let ddl = world.gap(0, 1) + 2.0 * BODY_RADIUS_CM;
        let centroid_d0 = world.light_distance(world.centroid());
        DemoTrial {
            trial: Trial::new(world, brains, params.clone(), noise, cfg.dt),
            behaviour,
            setup: *setup,
            length: setup.length,
            stop_on_failure: true,
            dd0: dd,
            dd,
            dl,
            ddl,
            ddl_max: ddl,
            demonstrator_reached_goal: false,
            learner_reached_goal: false,
            end: None,
            best_dd: dd,
            streak: 0,
            script,
            centroid_d0,
            rules: Rules {
                wrong_way: cfg.wrong_way,
                wrong_way_steps: cfg.wrong_way_steps,
                goal: cfg.goal_cm,
                anti_factor: cfg.anti_goal_factor,
                c_max: cfg.c_max,
                ddl_cap: cfg.ddl_cap_cm,
                paper_early_end: cfg.demo_length == DemoLength::PaperEarlyEnd,
            },
        }
    }

    /// Mean collisions per robot so far.
    pub(crate) fn collisions_per_robot(&self) -> f64 {
        score::collisions_per_robot(self.trial.world.collisions, 2)
    }

    fn at_goal(&self, d: f64, d0: f64) -> bool {
        match self.behaviour {
            Behaviour::Phototaxis => d < self.rules.goal,
            Behaviour::Antiphototaxis => d > self.rules.anti_factor * d0,
        }
    }

    /// One world step; returns the end once the demo-trial is over.
    pub fn step(&mut self) -> Option<DemoEnd> {
        if self.end.is_some() {
            return self.end;
        }
        self.trial.tone = false;
        self.trial.step();
        let w = &self.trial.world;
        let (d, l) = (&w.bodies[DEMONSTRATOR], &w.bodies[LEARNER]);
        let pos = [(d.x, d.y), (l.x, l.y)];
        self.after_step(self.trial.steps, pos, w.light_xy(), w.collisions)
    }

    /// The rules after a world step: `done` steps are complete, demonstrator and learner
    /// stand at `pos`, the light at `light`, and `collisions` pair collisions have
    /// happened since the start. Returns the end once the demo-trial is over. [`step`]
    /// calls it on its own world; the lanes of `batch::episodes` call it on theirs.
    ///
    /// [`step`]: DemoTrial::step
    pub(crate) fn after_step(
        &mut self,
        done: u32,
        pos: [(f64, f64); 2],
        light: (f64, f64),
        collisions: u64,
    ) -> Option<DemoEnd> {
        // A probe's wheels for the next step (one that stops after K steps is still
        // from step K + 1 on).
        if let Some(s) = self.script.as_mut() {
            self.trial.world.held[DEMONSTRATOR] = s.motors(done);
        }
        let (d, l) = (pos[DEMONSTRATOR], pos[LEARNER]);
        let prev = self.dd;
        self.dd = distance(light, d);
        self.dl = distance(light, l);
        self.ddl = ((d.0 - l.0).powi(2) + (d.1 - l.1).powi(2)).sqrt();
        self.ddl_max = self.ddl_max.max(self.ddl);
        if self.at_goal(self.dl, self.setup.dl0) {
            self.learner_reached_goal = true;
        }
        let r = self.rules;
        let failed = if self.demonstrator_reached_goal {
            false
        } else if self.at_goal(self.dd, self.dd0) {
            self.demonstrator_reached_goal = true;
            false
        } else {
            let photo = self.behaviour == Behaviour::Phototaxis;
            let improved = if photo { self.dd < self.best_dd } else { self.dd > self.best_dd };
            if improved {
                self.best_dd = self.dd;
            }
            let wrong = match r.wrong_way {
                WrongWayRule::DistanceStreak => {
                    if photo {
                        self.dd > prev
                    } else {
                        self.dd < prev
                    }
                }
                WrongWayRule::NoNewBest => !improved,
            };
            self.streak = if wrong { self.streak + 1 } else { 0 };
            self.streak > r.wrong_way_steps
        };
        self.end = if failed && self.stop_on_failure {
            Some(DemoEnd::DemonstratorFailed)
        } else if r.paper_early_end {
            let dc = distance(light, centroid(&pos));
            if dc < r.goal {
                Some(DemoEnd::ReachedLight)
            } else if dc > r.anti_factor * self.centroid_d0 {
                Some(DemoEnd::LeftLight)
            } else if score::collisions_per_robot(collisions, 2) > r.c_max {
                Some(DemoEnd::Collisions)
            } else if self.ddl > r.ddl_cap {
                Some(DemoEnd::Apart)
            } else {
                None
            }
        } else {
            None
        };
        if self.end.is_none() && done >= self.length {
            self.end = Some(DemoEnd::Length);
        }
        self.end
    }

    /// Runs to the end.
    pub fn run(&mut self) -> DemoEnd {
        loop {
            if let Some(e) = self.step() {
                return e;
            }
        }
    }

    /// Eq. 5: F'' (0 after a demonstrator failure).
    pub fn score(&self) -> f64 {
        if self.end == Some(DemoEnd::DemonstratorFailed) {
            return 0.0;
        }
        let cp = score::collision_factor(self.collisions_per_robot(), self.rules.c_max);
        score::demo_score(cp, self.ddl_max, self.rules.ddl_cap, self.learner_reached_goal)
    }

    /// The learner's pose and neuron state, for the copy-trial.
    pub fn learner(&self) -> (Pose, CtrnnState) {
        (self.trial.world.bodies[LEARNER].pose(), self.trial.brains[LEARNER])
    }
}
