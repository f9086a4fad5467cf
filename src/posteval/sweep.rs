//! The demo-length sweep (SPEC §9, Figs. 6/7): the Social battery with the demo-trial
//! cut after L = 1…max_len steps. Per L and evaluation group: the copy-trial success
//! rate, and the fractions of copy-trial steps the learner moved forward (vl + vr > 0)
//! and backward (< 0). Every L of a repetition uses the same demonstrator and the same
//! streams as the Social battery, so the demo of L steps is the first L steps of
//! Table 2's demo and the curves differ only by the cut.

use super::repetition::{demo_and_copies, episode, outcome_of, training, RepOutcome, RepSource};
use super::{par_collect, rate, Options};
use crate::brain::CtrnnParams;
use crate::error::{Error, Result};
use crate::model::Model;
use crate::task::demo::Demonstrator;
use crate::task::episode::{Episode, Rules};
use crate::task::{Behaviour, Condition};
use serde::{Deserialize, Serialize};
use std::ops::Range;
use std::sync::atomic::AtomicBool;

/// Sums over the copy-trials of one (behaviour, group, L), with the per-repetition sums
/// of the success interval (zero in sweeps written before intervals).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counts {
    pub(crate) copy_trials: u64,
    pub(crate) successes: u64,
    pub(crate) steps: u64,
    pub(crate) forward: u64,
    pub(crate) backward: u64,
    /// Repetitions counted.
    #[serde(default)]
    pub reps: u64,
    /// Σ over repetitions of the repetition's successes².
    #[serde(default)]
    pub sq_successes: u64,
}

/// One point of the sweep: one behaviour in one group at one demo length L.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// The behaviour demonstrated.
    pub behaviour: Behaviour,
    /// Written as its name, FL … BR.
    #[serde(with = "crate::task::demo::by_name")]
    pub condition: Condition,
    /// Demo length, steps.
    pub length: u32,
    /// The copy-trials' success rate, in [0, 1] (Fig. 6).
    pub success: f64,
    /// The fraction of copy-trial steps the learner moved forward (vl + vr > 0; Fig. 7).
    pub forward: f64,
    /// The fraction of copy-trial steps the learner moved backward (vl + vr < 0; Fig. 7).
    pub backward: f64,
    /// The counts the rates are of.
    pub counts: Counts,
}

/// The demo-length sweep (SPEC §9, Figs. 6 and 7): the social battery with the demo-trial cut after
/// L = 1…max_len steps (`mimic post-eval sweep`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sweep {
    pub(crate) reps: u32,
    /// The battery's seed.
    pub seed: u64,
    /// The longest demo length swept, steps.
    pub max_len: u32,
    /// Per behaviour, per group FL FR BL BR, per L = 1..=max_len.
    pub rows: Vec<Row>,
}

impl Counts {
    pub(crate) fn add(&mut self, k: &Counts) {
        self.copy_trials += k.copy_trials;
        self.successes += k.successes;
        self.steps += k.steps;
        self.forward += k.forward;
        self.backward += k.backward;
        self.reps += k.reps;
        self.sq_successes += k.sq_successes;
    }

    /// The success rate's 95 % interval (a repetition's 8 copy-trials a cluster).
    pub fn interval(&self) -> Option<(f64, f64)> {
        super::interval::rate_interval(self.successes, self.copy_trials, self.sq_successes, self.reps)
    }
}

/// What a sweep evaluates, beside the shared [`Options`].
#[derive(Clone, Copy, Debug)]
pub struct Spec<'a> {
    /// The behaviours taught, in this order: FL FR BL BR for each.
    pub behaviours: &'a [Behaviour],
    /// The demo lengths L = 1..=max_len.
    pub max_len: u32,
}

/// Runs the sweep for L = 1..=max_len.
pub fn run(
    model: &Model,
    params: &CtrnnParams,
    opt: &Options,
    behaviours: &[Behaviour],
    max_len: u32,
    cancel: &AtomicBool,
    progress: impl FnMut(u64, u64),
) -> Result<Sweep> {
    run_with(model, params, opt, behaviours, max_len, Demonstrator::Real, cancel, progress)
}

/// [`run`] with demonstrator `who` in every demo-trial (a control or a probe).
#[allow(clippy::too_many_arguments)] // the battery's inputs, as run and count take them, plus the demonstrator
pub fn run_with(
    model: &Model,
    params: &CtrnnParams,
    opt: &Options,
    behaviours: &[Behaviour],
    max_len: u32,
    who: Demonstrator,
    cancel: &AtomicBool,
    progress: impl FnMut(u64, u64),
) -> Result<Sweep> {
    opt.check()?;
    let counts = count_with(model, params, opt, Spec { behaviours, max_len }, 0..opt.reps, who, cancel, progress)?;
    Ok(table(opt.reps, opt.seed, max_len, behaviours, &counts))
}

/// The counts of repetitions `reps` (a slice of the sweep) of what `spec` asks: per
/// behaviour, per group FL FR BL BR, per L = 1..=max_len.
pub fn count(
    model: &Model,
    params: &CtrnnParams,
    opt: &Options,
    spec: Spec,
    reps: Range<u32>,
    cancel: &AtomicBool,
    progress: impl FnMut(u64, u64),
) -> Result<Vec<Vec<Counts>>> {
    count_with(model, params, opt, spec, reps, Demonstrator::Real, cancel, progress)
}

/// [`count`] with demonstrator `who`.
#[allow(clippy::too_many_arguments)] // the battery's inputs, as run and count take them, plus the demonstrator
pub(crate) fn count_with(
    model: &Model,
    params: &CtrnnParams,
    opt: &Options,
    spec: Spec,
    reps: Range<u32>,
    who: Demonstrator,
    cancel: &AtomicBool,
    progress: impl FnMut(u64, u64),
) -> Result<Vec<Vec<Counts>>> {
    let Spec { behaviours, max_len } = spec;
    let model = &model.for_batteries();
    if max_len == 0 || max_len > model.cfg.max_steps {
        return Err(Error::input(format!("--max-len must be in 1..={}, not {max_len}", model.cfg.max_steps)));
    }
    let n = reps.len();
    let per_b = 4 * n;
    let total = behaviours.len() * per_b;
    let unit = |i: usize| super::repetition::rep_unit(opt.seed, behaviours, &reps, i);
    // Batches of repetitions, each one run of the batched kernel (`lengths_in_lanes`);
    // the counts are `lengths`', bit for bit.
    let batches = total.div_ceil(SWEEP_BATCH);
    let mut progress = progress;
    let in_reps = |d: u64, _: u64| progress((d * SWEEP_BATCH as u64).min(total as u64), total as u64);
    let out: Vec<Vec<Counts>> = par_collect(opt.threads, batches, cancel, in_reps, |k| {
        let units: Vec<RepSource> = (k * SWEEP_BATCH..((k + 1) * SWEEP_BATCH).min(total)).map(unit).collect();
        lengths_in_lanes_with(model, params, &units, max_len, who)
    })?
    .into_iter()
    .flatten()
    .collect();
    let mut counts = vec![];
    for bi in 0..behaviours.len() {
        for ci in 0..Condition::ALL.len() {
            let base = bi * per_b + ci * n;
            counts.push(
                (0..max_len as usize)
                    .map(|l| {
                        let mut sum = Counts::default();
                        out[base..base + n].iter().for_each(|rep| sum.add(&rep[l]));
                        sum
                    })
                    .collect(),
            );
        }
    }
    Ok(counts)
}

/// Repetitions per run of the batched kernel (each brings `max_len` episodes).
const SWEEP_BATCH: usize = 8;

/// A demo-length's copy-trial counts of one repetition.
fn counts_of(r: &RepOutcome) -> Counts {
    let mut n = Counts::default();
    for k in &r.copies {
        n.copy_trials += 1;
        n.successes += k.success as u64;
        n.steps += k.steps as u64;
        n.forward += k.forward as u64;
        n.backward += k.backward as u64;
    }
    n.reps = 1;
    n.sq_successes = n.successes * n.successes;
    n
}

/// One repetition on the one-trial kernel: the demonstrator taught once, then for every
/// L = 1..=max_len a demo-trial cut after L steps and its 8 copy-trials.
/// [`lengths_in_lanes`] gives the same bits.
pub fn lengths(model: &Model, params: &CtrnnParams, src: RepSource, max_len: u32) -> Vec<Counts> {
    let tr = training(model, params, src);
    let rules = Rules::battery(&model.cfg, Demonstrator::Real);
    (1..=max_len).map(|l| counts_of(&demo_and_copies(model, params, src, &tr, rules.cut_after(l)))).collect()
}

/// [`lengths`] of every repetition `units` in the lanes of the batched kernel: the
/// L = 1 episodes (training included) first, then every other L from each one's taught
/// demonstrator.
pub fn lengths_in_lanes(model: &Model, params: &CtrnnParams, units: &[RepSource], max_len: u32) -> Vec<Vec<Counts>> {
    lengths_in_lanes_with(model, params, units, max_len, Demonstrator::Real)
}

/// [`lengths_in_lanes`] with demonstrator `who` in every demo-trial.
pub(crate) fn lengths_in_lanes_with(
    model: &Model,
    params: &CtrnnParams,
    units: &[RepSource],
    max_len: u32,
    who: Demonstrator,
) -> Vec<Vec<Counts>> {
    let mut first: Vec<Episode<RepSource>> = units.iter().map(|&s| episode(model, params, s, who, Some(1))).collect();
    crate::batch::episodes::run(model, &mut first);
    let mut rest: Vec<Episode<RepSource>> = Vec::with_capacity(units.len() * (max_len as usize - 1));
    for e in &first {
        let tr = e.first_training.as_ref().expect("every battery episode is taught");
        for l in 2..=max_len {
            let rules = Rules::battery(&model.cfg, who).cut_after(l);
            rest.push(Episode::taught(model, params, rules, e.source, tr.clone()));
        }
    }
    crate::batch::episodes::run(model, &mut rest);
    let per = max_len as usize - 1;
    first
        .iter()
        .enumerate()
        .map(|(k, e)| {
            std::iter::once(e).chain(&rest[k * per..(k + 1) * per]).map(|e| counts_of(&outcome_of(e))).collect()
        })
        .collect()
}

/// The sweep from its counts (as [`count`] gives them) over `reps` repetitions.
pub(crate) fn table(reps: u32, seed: u64, max_len: u32, behaviours: &[Behaviour], counts: &[Vec<Counts>]) -> Sweep {
    let mut rows = vec![];
    let mut it = counts.iter();
    for &b in behaviours {
        for c in Condition::ALL.iter() {
            let Some(per_l) = it.next() else { break };
            for (l, n) in per_l.iter().enumerate() {
                rows.push(Row {
                    behaviour: b,
                    condition: *c,
                    length: l as u32 + 1,
                    success: rate(n.successes, n.copy_trials),
                    forward: rate(n.forward, n.steps),
                    backward: rate(n.backward, n.steps),
                    counts: *n,
                });
            }
        }
    }
    Sweep { reps, seed, max_len, rows }
}

/// CSV: `behaviour,condition,L,S,forward,backward`.
pub fn csv(s: &Sweep) -> String {
    let mut out = String::from("behaviour,condition,L,S,forward,backward,S_lo,S_hi\n");
    for r in &s.rows {
        out.push_str(&format!(
            "{},{},{},{},{},{}",
            r.behaviour.name(),
            r.condition,
            r.length,
            r.success,
            r.forward,
            r.backward
        ));
        super::interval::csv_cells(&mut out, r.counts.interval().as_ref().map(std::slice::from_ref), 1);
        out.push('\n');
    }
    out
}
