//! Social-learning episodes in lanes: many [`Episode`]s (phase 2's demo/copy pairs, the
//! repetitions of Table 2 and of the sweep) advance together. An episode is a sequence
//! of trials of two kinds — one robot (the demonstrator's training trials, the learner's
//! copy-trials) and two (the demo-trial) — so the scheduler keeps a [`Lanes<1>`] and a
//! [`Lanes<2>`] busy: when a lane's trial ends, its episode moves on (by its own
//! `trial_over`, the code `Episode::step` runs) and queues its next trial for a lane of
//! that kind; the freed lane takes the next trial waiting.
//!
//! The episode's own trial objects hold the rules: a lane loads the trial's bodies,
//! brains, light and noise stream, runs the world steps, and after each step calls the
//! trial's rule code (`TrialState::after_step`, `DemoTrial::after_step`,
//! `CopyTrial::track`) with the lane's positions. When the trial ends its bodies, brains,
//! step and collision counts are written back, so the episode sees exactly the trial
//! `Episode::run` would have left — the same bits, whatever lane or neighbours.

use super::lanes::Lanes;
use super::lives::light_and_reward;
use super::rng::seed_state;
use super::LANES;
use crate::model::Model;
use crate::task::demo::Demonstrator;
use crate::task::episode::{Episode, Source, Stage};
use crate::task::individual::RewardSettings;
use crate::task::trial::Trial;
use std::collections::VecDeque;

/// A lane's trial: which episode, and the world steps it has run.
#[derive(Clone, Copy)]
struct Slot {
    episode: usize,
    steps: u32,
}

/// The trial of `stage` that runs in lanes of `n` robots, if any.
fn trial_mut(stage: &mut Stage) -> Option<&mut Trial> {
    match stage {
        Stage::Training(t) => Some(&mut t.trial),
        Stage::Demo(d) => Some(&mut d.trial),
        Stage::Copy(c) => Some(&mut c.inner.trial),
        Stage::Done => None,
    }
}

/// Robots of the running trial (0 once the episode is over).
fn robots(stage: &Stage) -> usize {
    match stage {
        Stage::Training(_) | Stage::Copy(_) => 1,
        Stage::Demo(_) => 2,
        Stage::Done => 0,
    }
}

/// A lane set of one kind (1 or 2 robots) with its slots.
struct Pool<const N: usize> {
    lanes: Lanes<N>,
    slots: [Option<Slot>; LANES],
    /// The model's reward settings, those of every individual trial here.
    reward: RewardSettings,
}

impl<const N: usize> Pool<N> {
    fn new(model: &Model, ghost: bool) -> Self {
        let mut lanes = Lanes::<N>::new(model.sensors.clone(), model.cfg.dt);
        lanes.ghost = ghost;
        Pool { lanes, slots: [None; LANES], reward: RewardSettings::of(&model.cfg) }
    }

    /// Free lanes take the trials waiting in `queue`, in order.
    fn fill<S: Source>(&mut self, episodes: &mut [&mut Episode<S>], queue: &mut VecDeque<usize>) {
        for l in 0..LANES {
            if self.slots[l].is_some() {
                continue;
            }
            let Some(e) = queue.pop_front() else { break };
            let ep = &mut episodes[e];
            self.lanes.params.set(l, &ep.params);
            let key = ep.noise_key;
            let t = trial_mut(&mut ep.stage).expect("a queued episode has a trial");
            debug_assert_eq!(t.world.n, N);
            debug_assert_eq!(t.steps, 0);
            for i in 0..N {
                self.lanes.set_body(l, i, &t.world.bodies[i]);
                self.lanes.set_brain(l, i, &t.brains[i]);
                self.lanes.set_held(l, i, t.world.held[i]);
            }
            let light = t.world.light_xy();
            self.lanes.light_x[l] = light.0;
            self.lanes.light_y[l] = light.1;
            self.lanes.noise.set(l, seed_state(key));
            self.lanes.collisions[l] = t.world.collisions;
            self.lanes.ir_lookups[l] = t.world.ir_lookups;
            self.lanes.live[l] = true;
            self.slots[l] = Some(Slot { episode: e, steps: 0 });
        }
    }

    /// Lane `l`'s trial ended: its state goes back into the episode's trial object.
    fn write_back(&mut self, l: usize, steps: u32, t: &mut Trial) {
        for i in 0..N {
            t.world.bodies[i] = self.lanes.body(l, i);
            t.brains[i] = self.lanes.brain(l, i);
        }
        t.steps = steps;
        t.world.collisions = self.lanes.collisions[l];
        t.world.ir_lookups = self.lanes.ir_lookups[l];
        self.lanes.live[l] = false;
        self.slots[l] = None;
    }
}

/// One-robot lane sets per two-robot set. An episode's one-robot trials (training and
/// copy-trials) take about three times the steps of its demo-trial, so two sets of
/// one-robot lanes keep the demo lanes fed.
const ONES: usize = 2;

/// Live lanes at which a lane set counts as full.
const FULL: usize = LANES * 3 / 4;

/// Runs every episode to its end (as `Episode::run` would, with the same bits). All
/// must share `model` and the same ghost rule (the ghost control runs in lanes of its
/// own, since a lane set is ghost or not on all its lanes; a still demonstrator is a
/// per-lane setting, loaded from the trial's world).
pub fn run<S: Source>(model: &Model, episodes: &mut [Episode<S>]) {
    let Some(ghost) = one_ghost_rule(episodes) else { return };
    drive(model, ghost, episodes.iter_mut().collect(), &mut || None);
}

/// Episodes a thread of [`run_shared`] takes from the queue at a time.
const PIECE: usize = 8;

/// As [`run`], on every thread of the current rayon pool: each thread's lanes take the
/// next few waiting episodes from one shared queue whenever their own queue runs low, so
/// the lanes stay full until the last episodes of the whole batch (instead of each task
/// of a cut-up batch draining its lanes on its own). The same bits as [`run`]: an
/// episode's outcome does not depend on its lane, its thread or its neighbours.
pub(crate) fn run_shared<S: Source + Send>(model: &Model, episodes: &mut [Episode<S>]) {
    use rayon::prelude::*;
    let Some(ghost) = one_ghost_rule(episodes) else { return };
    let threads = rayon::current_num_threads();
    if threads <= 1 {
        return drive(model, ghost, episodes.iter_mut().collect(), &mut || None);
    }
    let queue = std::sync::Mutex::new(episodes.chunks_mut(PIECE));
    (0..threads).into_par_iter().for_each(|_| {
        let mut more = || queue.lock().expect("the episode queue").next();
        drive(model, ghost, vec![], &mut more);
    });
}

/// The ghost rule every episode shares (None: no episodes).
fn one_ghost_rule<S: Source>(episodes: &[Episode<S>]) -> Option<bool> {
    let is_ghost = |e: &Episode<S>| e.rules.demonstrator == Demonstrator::Ghost;
    let ghost = is_ghost(episodes.first()?);
    assert!(episodes.iter().all(|e| is_ghost(e) == ghost), "one batch, one ghost rule");
    Some(ghost)
}

/// Trials waiting below which a thread takes more episodes from `more`: enough to fill
/// every lane of its sets.
const LOW: usize = (ONES + 1) * LANES;

/// One thread's lane sets run `episodes`, and those `more` gives while they run, to
/// their ends.
fn drive<'a, S: Source>(
    model: &Model,
    ghost: bool,
    mut episodes: Vec<&'a mut Episode<S>>,
    more: &mut dyn FnMut() -> Option<&'a mut [Episode<S>]>,
) {
    let mut ones: [Pool<1>; ONES] = std::array::from_fn(|_| Pool::<1>::new(model, ghost));
    let mut twos = Pool::<2>::new(model, ghost);
    // Episodes waiting for a lane of one and of two robots.
    let (mut q1, mut q2) = (VecDeque::new(), VecDeque::new());
    let queue = |e: usize, stage: &Stage, q1: &mut VecDeque<usize>, q2: &mut VecDeque<usize>| match robots(stage) {
        1 => q1.push_back(e),
        2 => q2.push_back(e),
        _ => {}
    };
    for (i, e) in episodes.iter().enumerate() {
        queue(i, &e.stage, &mut q1, &mut q2);
    }
    let mut next = Vec::new();
    let mut counts = super::occupancy::Counts::default();
    loop {
        while q1.len() + q2.len() < LOW {
            let Some(piece) = more() else { break };
            for e in piece {
                queue(episodes.len(), &e.stage, &mut q1, &mut q2);
                episodes.push(e);
            }
        }
        for p in ones.iter_mut() {
            p.fill(&mut episodes, &mut q1);
        }
        twos.fill(&mut episodes, &mut q2);
        // A lane set costs the same to step however few of its lanes are live, and a
        // trial waits without changing its bits: step the sets that are nearly full,
        // and only when none is, every set that has a trial.
        let live = |l: &[bool; LANES]| l.iter().filter(|&&b| b).count();
        let full = ones.iter().any(|p| live(&p.lanes.live) >= FULL) || live(&twos.lanes.live) >= FULL;
        let go = |n: usize| if full { n >= FULL } else { n > 0 };
        let mut any = false;
        for p in ones.iter_mut() {
            if go(live(&p.lanes.live)) {
                any = true;
                counts.step(1, live(&p.lanes.live));
                step_ones(p, &mut episodes, &mut next);
            }
        }
        if go(live(&twos.lanes.live)) {
            any = true;
            counts.step(2, live(&twos.lanes.live));
            step_twos(&mut twos, &mut episodes, &mut next);
        }
        if !any {
            break;
        }
        for e in next.drain(..) {
            queue(e, &episodes[e].stage, &mut q1, &mut q2);
        }
    }
    counts.publish();
    debug_assert!(episodes.iter().all(|e| e.outcome.is_some()));
}

/// One step of the one-robot lanes (training and copy-trials); episodes whose trial
/// ended move on and are pushed to `next`.
#[allow(clippy::needless_range_loop)] // lane loops index several structure-of-arrays by one lane
fn step_ones<S: Source>(pool: &mut Pool<1>, episodes: &mut [&mut Episode<S>], next: &mut Vec<usize>) {
    for l in 0..LANES {
        if let Some(s) = pool.slots[l] {
            let tone = match &episodes[s.episode].stage {
                Stage::Training(t) => t.state.tone_at(s.steps),
                Stage::Copy(c) => c.inner.state.tone_at(s.steps),
                _ => unreachable!("a one-robot lane runs training or copy-trials"),
            };
            pool.lanes.tone[l] = if tone { 1.0 } else { 0.0 };
        }
    }
    pool.lanes.step();
    // Each lane's light distance and reward for all lanes at once (`batch::lives`); the
    // rest of the rules per lane (`after_step_at`).
    let (d, f) = light_and_reward(&pool.lanes, pool.reward, |l| {
        pool.slots[l].map(|s| match &episodes[s.episode].stage {
            Stage::Training(t) => &t.state,
            Stage::Copy(c) => &c.inner.state,
            _ => unreachable!("a one-robot lane runs training or copy-trials"),
        })
    });
    for l in 0..LANES {
        let Some(s) = pool.slots[l].as_mut() else { continue };
        s.steps += 1;
        let (e, steps) = (s.episode, s.steps);
        let pos = [(pool.lanes.x[0][l], pool.lanes.y[0][l])];
        let coll = pool.lanes.collisions[l];
        let ep = &mut episodes[e];
        let ended = match &mut ep.stage {
            Stage::Training(t) => t.state.after_step_at(steps, &pos, d[l], f[l], coll).is_some(),
            Stage::Copy(c) => {
                let end = c.inner.state.after_step_at(steps, &pos, d[l], f[l], coll);
                let (ml, mr) = pool.lanes.motors(l, 0);
                c.track(ml, mr);
                end.is_some()
            }
            _ => unreachable!(),
        };
        if ended {
            pool.write_back(l, steps, trial_mut(&mut ep.stage).expect("running"));
            ep.trial_over();
            next.push(e);
        }
    }
}

/// One step of the two-robot lanes (demo-trials).
fn step_twos<S: Source>(pool: &mut Pool<2>, episodes: &mut [&mut Episode<S>], next: &mut Vec<usize>) {
    pool.lanes.tone = [0.0; LANES];
    pool.lanes.step();
    for l in 0..LANES {
        let Some(s) = pool.slots[l].as_mut() else { continue };
        s.steps += 1;
        let (e, steps) = (s.episode, s.steps);
        let pos = [(pool.lanes.x[0][l], pool.lanes.y[0][l]), (pool.lanes.x[1][l], pool.lanes.y[1][l])];
        let light = (pool.lanes.light_x[l], pool.lanes.light_y[l]);
        let coll = pool.lanes.collisions[l];
        let ep = &mut episodes[e];
        let Stage::Demo(d) = &mut ep.stage else { unreachable!("a two-robot lane runs demo-trials") };
        if d.after_step(steps, pos, light, coll).is_some() {
            pool.write_back(l, steps, &mut d.trial);
            ep.trial_over();
            next.push(e);
        } else {
            // A probe's script sets its wheels for the next step (`task::probe`).
            for i in 0..2 {
                pool.lanes.set_held(l, i, d.trial.world.held[i]);
            }
        }
    }
}
