//! Table 1 (SPEC §9): 8 evaluation groups of 8 one-robot trials; in group n the tone
//! sounds in trial n; phototaxis before it, antiphototaxis after; the controller is
//! reset before each group. Done with the robot facing the light (F) and away (B),
//! heading ± U[−10°, 10°]. Tone trials are not scored. E1: an antiphototaxis trial
//! failed; E2: a phototaxis trial failed.
//!
//! Streams: set-up `PostSetup [1, F/B, group, rep, trial]`, noise `PostNoise [1, F/B,
//! group, rep, trial]`.

use super::{noise_rng, par_collect, rate, setup_rng, Options};
use crate::batch::lives::{self, Lives, TrialSpec};
use crate::brain::{CtrnnParams, CtrnnState};
use crate::error::Result;
use crate::model::Model;
use crate::task::setup::facing;
use crate::task::{Facing, IndividualTrial, TrialKind};
use serde::{Deserialize, Serialize};
use std::ops::Range;
use std::sync::atomic::AtomicBool;

pub(crate) const GROUPS: usize = 8;
pub(crate) const GROUP_TRIALS: usize = 8;
const BATTERY: u64 = 1;

/// Counts over scored trials, with the per-group-run sums of their intervals (zero in
/// tables written before them).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counts {
    /// Trials scored (tone trials are not).
    pub scored: u64,
    /// Trials that succeeded.
    pub successes: u64,
    /// Failed antiphototaxis trials (did phototaxis instead).
    pub(crate) e1: u64,
    /// Failed phototaxis trials.
    pub e2: u64,
    /// Group runs counted (one controller carried through 8 trials: a cluster).
    #[serde(default)]
    pub runs: u64,
    /// Σ over group runs of the run's count², for S, E1, E2.
    #[serde(default)]
    pub sq: [u64; 3],
}

impl Counts {
    pub(crate) fn add(&mut self, o: &Counts) {
        self.scored += o.scored;
        self.successes += o.successes;
        self.e1 += o.e1;
        self.e2 += o.e2;
        self.runs += o.runs;
        for k in 0..3 {
            self.sq[k] += o.sq[k];
        }
    }

    /// The counts of one group run, as a cluster of its own.
    fn one_run(mut self) -> Counts {
        self.runs = 1;
        self.sq = self.classes().map(|x| x * x);
        self
    }

    /// S, E1, E2 as counts.
    pub(crate) fn classes(&self) -> [u64; 3] {
        [self.successes, self.e1, self.e2]
    }

    /// The 95 % intervals of S, E1, E2 (`interval::rate_interval`, the 7 scored trials of
    /// a group run a cluster); `None` without per-run sums.
    pub fn intervals(&self) -> Option<[(f64, f64); 3]> {
        let c = self.classes();
        let mut out = [(0.0, 0.0); 3];
        for k in 0..3 {
            out[k] = super::interval::rate_interval(c[k], self.scored, self.sq[k], self.runs)?;
        }
        Some(out)
    }
}

/// One row of Table 1.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// F or B (written "F", "B").
    pub condition: Facing,
    /// S: the scored trials' success rate, in [0, 1].
    pub s: f64,
    /// E1: the rate of failed antiphototaxis trials (the robot did phototaxis instead).
    pub e1: f64,
    /// E2: the rate of failed phototaxis trials.
    pub e2: f64,
    /// The counts the rates are of.
    pub counts: Counts,
    /// The same counts per evaluation group (tone in trial 1…8).
    pub groups: Vec<Counts>,
}

/// Table 1 (SPEC §9): per condition F and B, the individual trials' success and error rates (`mimic
/// post-eval individual`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Table1 {
    pub(crate) reps: u32,
    /// The battery's seed.
    pub seed: u64,
    /// F then B.
    pub rows: Vec<Row>,
}

/// What trial `t` of group `g` asks for.
pub(crate) fn kind_of(group: usize, t: usize) -> TrialKind {
    use std::cmp::Ordering::*;
    match t.cmp(&group) {
        Less => TrialKind::Phototaxis,
        Equal => TrialKind::Tone,
        Greater => TrialKind::Antiphototaxis,
    }
}

/// One repetition of one group: 8 trials from a reset controller.
pub fn group_run(model: &Model, params: &CtrnnParams, seed: u64, front: bool, group: usize, rep: u32) -> Counts {
    let mut brains = [CtrnnState::reset(params); 3];
    let mut c = Counts::default();
    for t in 0..GROUP_TRIALS {
        let keys = [BATTERY, front as u64, group as u64, rep as u64, t as u64];
        let s = facing(&model.cfg, front, &mut setup_rng(seed, &keys));
        let kind = kind_of(group, t);
        let mut tr =
            IndividualTrial::new(&model.cfg, model.sensors.clone(), &s, kind, brains, params, noise_rng(seed, &keys));
        tr.run();
        brains = tr.brains();
        if kind == TrialKind::Tone {
            continue;
        }
        c.scored += 1;
        if tr.success() {
            c.successes += 1;
        } else if kind == TrialKind::Antiphototaxis {
            c.e1 += 1;
        } else {
            c.e2 += 1;
        }
    }
    c.one_run()
}

/// Groups per run of the batched kernel.
const BATCH: usize = 32;

/// The groups `units` (front, group, rep) in the lanes of the batched kernel: the counts
/// `group_run` gives each.
pub fn group_runs(model: &Model, params: &CtrnnParams, seed: u64, units: &[(bool, usize, u32)]) -> Vec<Counts> {
    struct Groups<'a> {
        cfg: &'a crate::config::Config,
        params: &'a CtrnnParams,
        seed: u64,
        units: &'a [(bool, usize, u32)],
    }
    impl Lives for Groups<'_> {
        fn count(&self) -> usize {
            self.units.len()
        }
        fn params(&self, _life: usize) -> &CtrnnParams {
            self.params
        }
        fn trials(&self, _life: usize) -> usize {
            GROUP_TRIALS
        }
        fn trial(&self, life: usize, t: usize) -> TrialSpec {
            let (front, group, rep) = self.units[life];
            let keys = [BATTERY, front as u64, group as u64, rep as u64, t as u64];
            TrialSpec {
                setup: facing(self.cfg, front, &mut setup_rng(self.seed, &keys)),
                kind: kind_of(group, t),
                noise_seed: crate::rng::key(self.seed, crate::rng::Purpose::PostNoise, &keys),
            }
        }
    }
    let lives = Groups { cfg: &model.cfg, params, seed, units };
    lives::run::<1, _>(model, &lives)
        .iter()
        .map(|outcomes| {
            let mut c = Counts::default();
            for o in outcomes.iter().filter(|o| o.kind != TrialKind::Tone) {
                c.scored += 1;
                if o.success {
                    c.successes += 1;
                } else if o.kind == TrialKind::Antiphototaxis {
                    c.e1 += 1;
                } else {
                    c.e2 += 1;
                }
            }
            c.one_run()
        })
        .collect()
}

/// Runs Table 1: 2 conditions × 8 groups × `reps` repetitions.
pub fn run(
    model: &Model,
    params: &CtrnnParams,
    opt: &Options,
    cancel: &AtomicBool,
    progress: impl FnMut(u64, u64),
) -> Result<Table1> {
    opt.check()?;
    Ok(table(opt.reps, opt.seed, &count(model, params, opt, 0..opt.reps, cancel, progress)?))
}

/// The counts of repetitions `reps` (a slice of the battery): per condition F, B, per group.
pub fn count(
    model: &Model,
    params: &CtrnnParams,
    opt: &Options,
    reps: Range<u32>,
    cancel: &AtomicBool,
    progress: impl FnMut(u64, u64),
) -> Result<Vec<Vec<Counts>>> {
    let n = reps.len();
    let per_cond = GROUPS * n;
    // Work items are batches of groups, each batch one run of the batched kernel (a
    // group is a life of 8 trials); the counts are those of `group_run`, bit for bit.
    let unit = |i: usize| {
        let (front, rest) = (i / per_cond == 0, i % per_cond);
        (front, rest / n, reps.start + (rest % n) as u32)
    };
    let total = 2 * per_cond;
    let batches = total.div_ceil(BATCH);
    let mut progress = progress;
    let in_groups = |d: u64, _: u64| progress((d * BATCH as u64).min(total as u64), total as u64);
    let counts: Vec<Counts> = par_collect(opt.threads, batches, cancel, in_groups, |b| {
        let units: Vec<_> = (b * BATCH..((b + 1) * BATCH).min(total)).map(unit).collect();
        group_runs(model, params, opt.seed, &units)
    })?
    .into_iter()
    .flatten()
    .collect();
    Ok((0..2)
        .map(|ci| {
            let mut groups = vec![Counts::default(); GROUPS];
            for (k, c) in counts[ci * per_cond..(ci + 1) * per_cond].iter().enumerate() {
                groups[k / n].add(c);
            }
            groups
        })
        .collect())
}

/// Table 1 from its counts (per condition F, B, per group) over `reps` repetitions.
pub(crate) fn table(reps: u32, seed: u64, counts: &[Vec<Counts>]) -> Table1 {
    let rows = Facing::ALL
        .into_iter()
        .zip(counts)
        .map(|(condition, groups)| {
            let mut all = Counts::default();
            groups.iter().for_each(|g| all.add(g));
            Row {
                condition,
                s: rate(all.successes, all.scored),
                e1: rate(all.e1, all.scored),
                e2: rate(all.e2, all.scored),
                counts: all,
                groups: groups.clone(),
            }
        })
        .collect();
    Table1 { reps, seed, rows }
}

/// CSV: `condition,S,E1,E2`, then each one's 95 % interval (`S_lo,S_hi,…`).
pub fn csv(t: &Table1) -> String {
    let mut s = String::from("condition,S,E1,E2,S_lo,S_hi,E1_lo,E1_hi,E2_lo,E2_hi\n");
    for r in &t.rows {
        s.push_str(&format!("{},{},{},{}", r.condition, r.s, r.e1, r.e2));
        super::interval::csv_cells(&mut s, r.counts.intervals().as_ref().map(|c| &c[..]), 3);
        s.push('\n');
    }
    s
}
