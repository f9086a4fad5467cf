//! Lives in lanes: a *life* is a sequence of individual trials run by one controller
//! whose neuron states carry from one trial to the next (a phase-1 life of 10 trials, a
//! Table 1 group of 8, the 32-trial gate of phase 2). Lives are independent, so
//! [`LANES`] of them advance together in a [`Lanes`]; when a lane's trial ends (goal,
//! wrong way, collisions, time, end of tone) the lane loads the life's next trial, or
//! the next life waiting, or goes idle. Every lane applies the §7 rules with
//! `TrialState`, the code `IndividualTrial` runs, so each trial's outcome is the same
//! bits as running it alone — whatever lane it ran in, next to whatever other lives.

use super::lanes::Lanes;
use super::rng::seed_state;
use super::LANES;
use crate::brain::{CtrnnParams, CtrnnState};
use crate::model::Model;
use crate::sim::robot::Body;
use crate::sim::world::{centroid, distance};
use crate::task::individual::{reward, RewardSettings, TrialState};
use crate::task::setup::TrialSetup;
use crate::task::{EndReason, TrialKind};

/// One trial of a life: its set-up, what it asks for, and the seed of its noise stream
/// (`rng::key(...)`, as `rng::stream` would seed it).
#[derive(Clone, Copy, Debug)]
pub struct TrialSpec {
    /// Where the robot and the light start.
    pub setup: TrialSetup,
    /// What the trial asks for.
    pub kind: TrialKind,
    /// The key of the trial's noise stream (`rng::key(...)`).
    pub noise_seed: u64,
}

/// What the caller's lives are: how many, their controllers, and their trials.
pub trait Lives: Sync {
    /// How many lives there are.
    fn count(&self) -> usize;
    /// The controller of life `life`.
    fn params(&self, life: usize) -> &CtrnnParams;
    /// How many trials life `life` has.
    fn trials(&self, life: usize) -> usize;
    /// Trial `k` of life `life`.
    fn trial(&self, life: usize, k: usize) -> TrialSpec;
}

/// How one trial ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    pub(crate) kind: TrialKind,
    /// F' (Eq. 2; 0 for tone trials).
    pub score: f64,
    pub(crate) success: bool,
    /// Why the trial ended.
    pub end: EndReason,
    /// Steps it ran.
    pub steps: u32,
    pub(crate) collisions: u64,
}

struct Slot {
    life: usize,
    k: usize,
    steps: u32,
    state: TrialState,
    /// The outcomes of this life's trials so far.
    done: Vec<Outcome>,
}

/// Runs every life of `lives` (all with `N` robots) on this thread and returns, per
/// life, the outcomes of its trials in order.
pub fn run<const N: usize, L: Lives + ?Sized>(model: &Model, lives: &L) -> Vec<Vec<Outcome>> {
    let mut out: Vec<Vec<Outcome>> = vec![vec![]; lives.count()];
    let mut next = 0..lives.count();
    drive::<N, L>(model, lives, &mut || next.next(), &mut |life, o| out[life] = o);
    out
}

/// As [`run`], on every thread of the current rayon pool: each thread's lanes take the
/// next waiting life of one shared queue, so every lane stays busy until the last lives
/// of the whole batch (with the batch cut into a task per few genomes instead, a
/// phase-1 generation's lanes were 90 % busy; with one queue 98 %). The same bits as
/// [`run`]: a life's outcomes do not depend on its lane, its thread or its neighbours.
pub(crate) fn run_shared<const N: usize, L: Lives + ?Sized>(model: &Model, lives: &L) -> Vec<Vec<Outcome>> {
    use rayon::prelude::*;
    use std::sync::atomic::{AtomicUsize, Ordering};
    let threads = rayon::current_num_threads();
    if threads <= 1 {
        return run::<N, L>(model, lives);
    }
    let count = lives.count();
    let queue = AtomicUsize::new(0);
    let parts: Vec<Vec<(usize, Vec<Outcome>)>> = (0..threads)
        .into_par_iter()
        .map(|_| {
            let mut mine = vec![];
            let mut next = || {
                let life = queue.fetch_add(1, Ordering::Relaxed);
                (life < count).then_some(life)
            };
            drive::<N, L>(model, lives, &mut next, &mut |life, o| mine.push((life, o)));
            mine
        })
        .collect();
    let mut out: Vec<Vec<Outcome>> = vec![vec![]; count];
    for (life, o) in parts.into_iter().flatten() {
        out[life] = o;
    }
    out
}

/// The lanes of one thread: each takes a life from `next`, runs its trials in order
/// (the brain carried from one to the next), gives its outcomes to `finish`, and takes
/// the next life, until `next` has none. A life with no trials is finished at once.
#[allow(clippy::needless_range_loop)] // lane loops index several structure-of-arrays by one lane
fn drive<const N: usize, L: Lives + ?Sized>(
    model: &Model,
    lives: &L,
    next: &mut dyn FnMut() -> Option<usize>,
    finish: &mut dyn FnMut(usize, Vec<Outcome>),
) {
    let mut lanes = Lanes::<N>::new(model.sensors.clone(), model.cfg.dt);
    let settings = RewardSettings::of(&model.cfg);
    let mut slots: Vec<Option<Slot>> = (0..LANES).map(|_| None).collect();
    let start_life = |lanes: &mut Lanes<N>,
                      l: usize,
                      next: &mut dyn FnMut() -> Option<usize>,
                      finish: &mut dyn FnMut(usize, Vec<Outcome>)|
     -> Option<Slot> {
        while let Some(life) = next() {
            if lives.trials(life) == 0 {
                finish(life, vec![]);
                continue;
            }
            let p = lives.params(life);
            lanes.params.set(l, p);
            let reset = CtrnnState::reset(p);
            for i in 0..N {
                lanes.set_brain(l, i, &reset);
            }
            return Some(load(model, lanes, l, life, 0, lives, Vec::with_capacity(lives.trials(life))));
        }
        None
    };
    for (l, slot) in slots.iter_mut().enumerate() {
        *slot = start_life(&mut lanes, l, next, finish);
        lanes.live[l] = slot.is_some();
    }
    let mut counts = super::occupancy::Counts::default();
    while lanes.live.iter().any(|&b| b) {
        counts.step(N, lanes.live.iter().filter(|&&b| b).count());
        for (l, slot) in slots.iter().enumerate() {
            if let Some(s) = slot {
                lanes.tone[l] = if s.state.tone_at(s.steps) { 1.0 } else { 0.0 };
            }
        }
        lanes.step();
        let (d, f) = light_and_reward(&lanes, settings, |l| slots[l].as_ref().map(|s| &s.state));
        for l in 0..LANES {
            let Some(s) = slots[l].as_mut() else { continue };
            s.steps += 1;
            let pos: [(f64, f64); N] = std::array::from_fn(|i| (lanes.x[i][l], lanes.y[i][l]));
            let Some(end) = s.state.after_step_at(s.steps, &pos, d[l], f[l], lanes.collisions[l]) else { continue };
            s.done.push(Outcome {
                kind: s.state.kind,
                score: s.state.score_with(lanes.collisions[l], N),
                success: s.state.success(),
                end,
                steps: s.steps,
                collisions: lanes.collisions[l],
            });
            let (life, k) = (s.life, s.k + 1);
            slots[l] = if k < lives.trials(life) {
                let done = std::mem::take(&mut s.done);
                Some(load(model, &mut lanes, l, life, k, lives, done))
            } else {
                let s = slots[l].take().expect("the lane's slot");
                finish(s.life, s.done);
                start_life(&mut lanes, l, next, finish)
            };
            lanes.live[l] = slots[l].is_some();
        }
    }
    counts.publish();
}

/// The rules' arithmetic after a step, for every lane at once, in loops that vectorise:
/// each lane's light distance `d` (of its robots' centroid) and reward `f`, as
/// `TrialState::after_step` works them out, from the trial `state` gives for the lane
/// (None: an idle lane, whose values are not used). The rest of the rules runs per lane
/// (`TrialState::after_step_at`). The one pass of both lane engines: [`drive`] here and
/// `batch::episodes`' one-robot lanes.
#[inline(always)]
#[allow(clippy::needless_range_loop)] // lane loops index several structure-of-arrays by one lane
pub(super) fn light_and_reward<'a, const N: usize>(
    lanes: &Lanes<N>,
    settings: RewardSettings,
    state: impl Fn(usize) -> Option<&'a TrialState>,
) -> ([f64; LANES], [f64; LANES]) {
    let mut inputs = [(0.0, 0.0, 0.0); LANES];
    let mut kind = [TrialKind::Tone; LANES];
    for l in 0..LANES {
        if let Some(s) = state(l) {
            debug_assert_eq!(s.reward_settings(), settings);
            inputs[l] = s.reward_inputs();
            kind[l] = s.kind;
        }
    }
    let mut d = [0.0; LANES];
    for l in 0..LANES {
        let pos: [(f64, f64); N] = std::array::from_fn(|i| (lanes.x[i][l], lanes.y[i][l]));
        d[l] = distance((lanes.light_x[l], lanes.light_y[l]), centroid(&pos));
    }
    let mut f = [0.0; LANES];
    for l in 0..LANES {
        f[l] = reward(settings, kind[l], inputs[l], d[l]);
    }
    (d, f)
}

/// Lane `l` starts trial `k` of `life` (bodies, light, noise, rules; the brains stay).
fn load<const N: usize, L: Lives + ?Sized>(
    model: &Model,
    lanes: &mut Lanes<N>,
    l: usize,
    life: usize,
    k: usize,
    lives: &L,
    done: Vec<Outcome>,
) -> Slot {
    let spec = lives.trial(life, k);
    let s = &spec.setup;
    assert_eq!(s.n, N, "a life's trials all have {N} robots");
    let mut pos = [(0.0, 0.0); N];
    for (i, p) in s.poses().iter().enumerate() {
        lanes.set_body(l, i, &Body::new(*p));
        pos[i] = (p.x, p.y);
    }
    lanes.light_x[l] = s.light.0;
    lanes.light_y[l] = s.light.1;
    lanes.noise.set(l, seed_state(spec.noise_seed));
    lanes.collisions[l] = 0;
    lanes.ir_lookups[l] = 0;
    let d0 = distance(s.light, centroid(&pos));
    Slot { life, k, steps: 0, state: TrialState::new(&model.cfg, s, spec.kind, d0), done }
}
