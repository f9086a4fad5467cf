//! An individual trial with the §7 rules: per-step reward (Eq. 2–4, C-12), the tone
//! schedule of tone trials (C-7), and the early-end rules (goals, collisions, C-8).
//! Phase 1, the first 32 trials of phase 2, demonstrator training, Table 1 and the TUI
//! all run this.

use super::score::{self, antiphototaxis_reward, phototaxis_reward};
use super::setup::TrialSetup;
use super::trial::Trial;
use crate::brain::{CtrnnParams, CtrnnState};
use crate::config::{Config, WrongWayRule};
use crate::rng::Rng;
use crate::sim::robot::Body;
use crate::sim::sensors::SensorModel;
use crate::sim::world::{centroid, distance, gap, World, MAX_ROBOTS};
use serde::{Deserialize, Serialize};

/// The behaviour a trial asks for or a demonstrator is taught: towards the light or away from it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Behaviour {
    /// Towards the light.
    Phototaxis,
    /// Away from the light.
    Antiphototaxis,
}

impl Behaviour {
    /// Both, in the order the batteries run them with `--behaviour both`.
    pub const ALL: [Behaviour; 2] = [Behaviour::Phototaxis, Behaviour::Antiphototaxis];

    /// "photo" or "anti": the one spelling of the CLI, the tables, the CSVs and reports.
    pub fn name(self) -> &'static str {
        match self {
            Behaviour::Phototaxis => "photo",
            Behaviour::Antiphototaxis => "anti",
        }
    }
}

impl std::fmt::Display for Behaviour {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// "photo" or "anti" (the CLI's `--behaviour` and `--social` read it so).
impl std::str::FromStr for Behaviour {
    type Err = String;
    fn from_str(s: &str) -> Result<Behaviour, String> {
        Behaviour::ALL.into_iter().find(|b| b.name() == s).ok_or_else(|| format!("photo or anti, not {s:?}"))
    }
}

/// Table 1's two conditions: the light in front of the robot (F) or behind it (B).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Facing {
    /// F: the light in front of the robot.
    Front,
    /// B: the light behind the robot.
    Behind,
}

impl Facing {
    /// F then B, Table 1's order.
    pub const ALL: [Facing; 2] = [Facing::Front, Facing::Behind];

    /// "F" or "B": the tables', CSVs' and files' spelling.
    pub fn name(self) -> &'static str {
        match self {
            Facing::Front => "F",
            Facing::Behind => "B",
        }
    }
}

/// Its name, padded as a `str` is.
impl std::fmt::Display for Facing {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(self.name())
    }
}

impl std::str::FromStr for Facing {
    type Err = String;
    fn from_str(s: &str) -> Result<Facing, String> {
        Facing::ALL.into_iter().find(|c| c.name() == s).ok_or_else(|| format!("F or B, not {s:?}"))
    }
}

/// Written as its name, "F" or "B", as Table 1's rows always were.
impl Serialize for Facing {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for Facing {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Facing, D::Error> {
        String::deserialize(d)?.parse().map_err(serde::de::Error::custom)
    }
}

/// What a trial asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum TrialKind {
    /// Reach the light.
    Phototaxis,
    /// Get away from the light.
    Antiphototaxis,
    /// The tone sounds once the robots are half-way to the light; scores 0.
    Tone,
}

impl TrialKind {
    /// "photo", "anti" or "tone" (segment names of a social run).
    pub(crate) fn short_name(self) -> &'static str {
        match self {
            TrialKind::Phototaxis => "photo",
            TrialKind::Antiphototaxis => "anti",
            TrialKind::Tone => "tone",
        }
    }
}

/// Why an individual trial ended (§7's rules).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum EndReason {
    /// All `max_steps` steps ran.
    Time,
    /// d_t < goal.
    ReachedLight,
    /// d_t > 1.5·d0.
    LeftLight,
    /// More than c_max collisions per robot.
    Collisions,
    /// Wrong way for more than `wrong_way_steps` steps (C-8).
    WrongWay,
    /// The tone of a tone trial ended.
    ToneEnded,
}

/// The §7 rule state of one individual trial: what the rules remember between steps.
/// [`IndividualTrial`] pairs it with a [`Trial`]; the batched kernel (`crate::batch`)
/// keeps one per lane, so both apply the rules with the same code and the same bits.
#[derive(Clone, Debug)]
pub struct TrialState {
    /// What the trial asks for.
    pub kind: TrialKind,
    /// The starting light distance d0 of the robot / centroid, cm.
    pub d0: f64,
    /// Light distance of the robot / centroid after the last step.
    pub d: f64,
    best: f64,
    streak: u32,
    /// Σ f_t (1 − tanh s_t).
    sum: f64,
    /// The step the tone starts at (a tone trial's; none otherwise).
    pub tone_onset: Option<u32>,
    tone_len: u32,
    /// Why the trial ended (none while it runs).
    pub end: Option<EndReason>,
    cfg: Rules,
}

/// One individual trial (§7): a [`Trial`]'s world stepped under the rules of its [`TrialKind`],
/// steppable one step at a time.
#[derive(Clone, Debug)]
pub struct IndividualTrial {
    /// The world, the robots' brains and the sensor model it steps.
    pub trial: Trial,
    pub(crate) state: TrialState,
}

impl std::ops::Deref for IndividualTrial {
    type Target = TrialState;
    fn deref(&self) -> &TrialState {
        &self.state
    }
}

impl std::ops::DerefMut for IndividualTrial {
    fn deref_mut(&mut self) -> &mut TrialState {
        &mut self.state
    }
}

/// The §7 settings the step loop needs, copied out of `Config`.
#[derive(Clone, Copy, Debug)]
struct Rules {
    reward: crate::config::RewardRule,
    wrong_way: WrongWayRule,
    wrong_way_steps: u32,
    goal: f64,
    anti_factor: f64,
    c_max: f64,
    ir_range: f64,
    max_steps: u32,
    onset_fraction: f64,
    latest_onset: u32,
}

/// What the per-step reward depends on besides the trial: the rule (C-12), the goal
/// radius and the antiphototaxis factor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct RewardSettings {
    pub(crate) rule: crate::config::RewardRule,
    pub(crate) goal: f64,
    pub(crate) anti_factor: f64,
}

impl RewardSettings {
    pub(crate) fn of(cfg: &Config) -> RewardSettings {
        RewardSettings { rule: cfg.reward, goal: cfg.goal_cm, anti_factor: cfg.anti_goal_factor }
    }
}

/// The per-step reward f_t (Eq. 3 or 4, C-12) of a trial of `kind` whose robots now
/// stand `d` from the light, given its [`TrialState::reward_inputs`] (best distance so
/// far, previous distance, d0). Tone trials score nothing; what this gives them is not
/// used. Branch-free in `kind`, so a loop over lanes vectorises.
#[inline(always)]
pub(crate) fn reward(s: RewardSettings, kind: TrialKind, (best, prev, d0): (f64, f64, f64), d: f64) -> f64 {
    let photo = phototaxis_reward(s.rule, best, prev, d, d0, s.goal);
    let anti = antiphototaxis_reward(s.rule, best, prev, d, d0, s.anti_factor);
    if kind == TrialKind::Phototaxis {
        photo
    } else {
        anti
    }
}

/// Builds the world of a set-up.
pub(crate) fn world_of(setup: &TrialSetup, sensors: SensorModel) -> World {
    let bodies: Vec<Body> = setup.poses().iter().map(|p| Body::new(*p)).collect();
    World::new(sensors, &bodies, setup.light)
}

impl TrialState {
    /// The goal radius, cm (§7: the trial ends within it).
    pub fn goal_cm(&self) -> f64 {
        self.cfg.goal
    }
    /// How far, as a multiple of d0, an antiphototaxis trial must get (§7).
    pub fn anti_goal_factor(&self) -> f64 {
        self.cfg.anti_factor
    }
    /// No wrong-way end rule (C-8's streak) for this trial: it ends only at a goal
    /// (either: the light reached, or 1.5·d0 passed), on collisions or at `max_steps`, so
    /// where it ends tells which behaviour the robot did (the probes' decision table).
    pub(crate) fn without_wrong_way(&mut self) {
        self.cfg.wrong_way_steps = u32::MAX;
    }

    /// The trial's length limit, steps.
    pub fn max_steps(&self) -> u32 {
        self.cfg.max_steps
    }

    /// The rule state at the start of a trial whose robots (or centroid) start `d0` from
    /// the light.
    pub(crate) fn new(cfg: &Config, setup: &TrialSetup, kind: TrialKind, d0: f64) -> TrialState {
        TrialState {
            kind,
            d0,
            d: d0,
            best: d0,
            streak: 0,
            sum: 0.0,
            tone_onset: None,
            tone_len: setup.tone_len,
            end: None,
            cfg: Rules {
                reward: cfg.reward,
                wrong_way: cfg.wrong_way,
                wrong_way_steps: cfg.wrong_way_steps,
                goal: cfg.goal_cm,
                anti_factor: cfg.anti_goal_factor,
                c_max: cfg.c_max,
                ir_range: cfg.ir_range_cm,
                max_steps: cfg.max_steps,
                onset_fraction: cfg.tone_onset_fraction,
                latest_onset: cfg.tone_latest_onset,
            },
        }
    }

    /// Whether the tone sounds during the step that follows `steps` completed steps.
    #[inline(always)]
    pub(crate) fn tone_at(&self, steps: u32) -> bool {
        match self.tone_onset {
            Some(o) => steps >= o && steps < o + self.tone_len,
            None => false,
        }
    }

    /// The rules after a world step: `done` steps are complete, the robots stand at `pos`
    /// (`pos.len()` robots), the light at `light`, and `collisions` pair collisions have
    /// happened since the start. Returns the end reason once the trial is over.
    pub(crate) fn after_step(
        &mut self,
        done: u32,
        pos: &[(f64, f64)],
        light: (f64, f64),
        collisions: u64,
    ) -> Option<EndReason> {
        let d = distance(light, centroid(pos));
        let f = reward(self.reward_settings(), self.kind, self.reward_inputs(), d);
        self.after_step_at(done, pos, d, f, collisions)
    }

    /// The reward settings this trial's rules were made with.
    pub(crate) fn reward_settings(&self) -> RewardSettings {
        RewardSettings { rule: self.cfg.reward, goal: self.cfg.goal, anti_factor: self.cfg.anti_factor }
    }

    /// What [`reward`] needs of this trial besides the new distance: (best, previous
    /// distance, d0).
    #[inline(always)]
    pub(crate) fn reward_inputs(&self) -> (f64, f64, f64) {
        (self.best, self.d, self.d0)
    }

    /// [`after_step`](Self::after_step) given the step's light distance `d` (of the
    /// robots' centroid) and its [`reward`] `f`, worked out by the caller — the batched
    /// kernel does both for all its lanes at once, with the same operations.
    #[inline(always)]
    pub(crate) fn after_step_at(
        &mut self,
        done: u32,
        pos: &[(f64, f64)],
        d: f64,
        f: f64,
        collisions: u64,
    ) -> Option<EndReason> {
        let prev = self.d;
        self.d = d;
        let r = self.cfg;
        if self.kind == TrialKind::Tone {
            if self.tone_onset.is_none() && d <= r.onset_fraction * self.d0 {
                self.tone_onset = Some(done);
            }
            if self.tone_onset.is_none() && done >= r.latest_onset {
                self.tone_onset = Some(r.latest_onset);
            }
            if let Some(o) = self.tone_onset {
                if done >= o + self.tone_len {
                    self.end = Some(EndReason::ToneEnded);
                }
            }
            if self.end.is_none() && done >= r.max_steps {
                self.end = Some(EndReason::Time);
            }
            return self.end;
        }
        let photo = self.kind == TrialKind::Phototaxis;
        let st = match pos.len() {
            1 => 0.0,
            2 => score::dispersal(&[gap(pos[0], pos[1])], r.ir_range),
            _ => score::dispersal(&[gap(pos[0], pos[1]), gap(pos[0], pos[2]), gap(pos[1], pos[2])], r.ir_range),
        };
        self.sum += if st == 0.0 { f } else { f * (1.0 - st.tanh()) };
        let improved = if photo { d < self.best } else { d > self.best };
        if improved {
            self.best = d;
        }
        let wrong = match r.wrong_way {
            WrongWayRule::DistanceStreak => {
                if photo {
                    d > prev
                } else {
                    d < prev
                }
            }
            WrongWayRule::NoNewBest => !improved,
        };
        self.streak = if wrong { self.streak + 1 } else { 0 };
        self.end = if d < r.goal {
            Some(EndReason::ReachedLight)
        } else if d > r.anti_factor * self.d0 {
            Some(EndReason::LeftLight)
        } else if score::collisions_per_robot(collisions, pos.len()) > r.c_max {
            Some(EndReason::Collisions)
        } else if self.streak > r.wrong_way_steps {
            Some(EndReason::WrongWay)
        } else if done >= r.max_steps {
            Some(EndReason::Time)
        } else {
            None
        };
        self.end
    }

    /// Eq. 2: the trial's score F' (0 for tone trials), given its pair collisions and
    /// robot count.
    pub(crate) fn score_with(&self, collisions: u64, robots: usize) -> f64 {
        if self.kind == TrialKind::Tone {
            return 0.0;
        }
        let cp = score::collision_factor(score::collisions_per_robot(collisions, robots), self.cfg.c_max);
        score::trial_score(cp, self.sum)
    }

    /// §9 binary success: the trial ended at its own goal.
    pub fn success(&self) -> bool {
        match self.kind {
            TrialKind::Phototaxis => self.end == Some(EndReason::ReachedLight),
            TrialKind::Antiphototaxis => self.end == Some(EndReason::LeftLight),
            TrialKind::Tone => false,
        }
    }
}

impl IndividualTrial {
    /// A trial of `kind` from `setup`: the robots driven by `params` from the neuron states
    /// `brains`, sensing through `sensors`, with the sensor and motor noise drawn from `noise`.
    pub fn new(
        cfg: &Config,
        sensors: SensorModel,
        setup: &TrialSetup,
        kind: TrialKind,
        brains: [CtrnnState; MAX_ROBOTS],
        params: &CtrnnParams,
        noise: Rng,
    ) -> IndividualTrial {
        let world = world_of(setup, sensors);
        let d = world.light_distance(world.centroid());
        IndividualTrial {
            trial: Trial::new(world, brains, params.clone(), noise, cfg.dt),
            state: TrialState::new(cfg, setup, kind, d),
        }
    }

    /// Mean collisions per robot so far.
    pub fn collisions_per_robot(&self) -> f64 {
        score::collisions_per_robot(self.trial.world.collisions, self.trial.world.n)
    }

    /// One step under the rules; returns the end reason once the trial is over.
    pub fn step(&mut self) -> Option<EndReason> {
        if self.state.end.is_some() {
            return self.state.end;
        }
        self.trial.tone = self.state.tone_at(self.trial.steps);
        self.trial.step();
        let w = &self.trial.world;
        let mut pos = [(0.0, 0.0); MAX_ROBOTS];
        for (p, b) in pos.iter_mut().zip(&w.bodies[..w.n]) {
            *p = (b.x, b.y);
        }
        self.state.after_step(self.trial.steps, &pos[..w.n], w.light_xy(), w.collisions)
    }

    /// Runs to the end.
    pub fn run(&mut self) -> EndReason {
        loop {
            if let Some(e) = self.step() {
                return e;
            }
        }
    }

    /// Eq. 2: the trial's score F' (0 for tone trials).
    pub fn score(&self) -> f64 {
        self.state.score_with(self.trial.world.collisions, self.trial.world.n)
    }

    /// The controller states, to carry into the next trial of the life.
    pub(crate) fn brains(&self) -> [CtrnnState; MAX_ROBOTS] {
        self.trial.brains
    }
}
