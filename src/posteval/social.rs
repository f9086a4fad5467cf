//! Table 2 and its phototaxis twin (SPEC §9): per evaluation group FL, FR, BL, BR and
//! repetition — demonstrator training (C-9), one demo-trial (its set-up length: 600
//! steps under C-14), then 8 copy-trials (light re-placed before each; the learner's
//! pose and state carried through all 8). Each failed copy-trial is E4 (the demonstrator
//! never reached its own goal in the demo), else E3 (the learner ended the demo more
//! than `follow_cm` from it, C-11), else E5. With `control`, the same repetitions are
//! run twice more from the same taught demonstrator: with a ghost demonstrator (§9
//! no-contact control), reported as S_control, and with a still one (motors held at zero
//! for the whole demo-trial, which runs its usual length), reported as S_still.
//!
//! Choices: the batteries' demo-trial does not stop on demonstrator failure (it runs
//! its length and the failure shows as E4; `Config::post_demo_retries` retries it as in
//! evolution instead); if training fails in `train_tries` tries, the demonstrator
//! enters the demo with the state its last try left.
//! Each repetition, and its streams, is `posteval::repetition`'s.

use super::interval::rate_interval;
use super::repetition::{classify, rep_outcomes_with, rep_unit, Class, Controls, RepOutcome, RepOutcomes, RepSource};
use super::{par_collect, rate, Options};
use crate::brain::CtrnnParams;
use crate::error::Result;
use crate::model::Model;
use crate::task::demo::Demonstrator;
use crate::task::{Behaviour, Condition};
use serde::{Deserialize, Serialize};
use std::ops::Range;
use std::sync::atomic::AtomicBool;

/// Copy-trial counts of one condition, with the per-repetition sums of their intervals
/// (`interval`; zero in tables written before them).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counts {
    /// Copy-trials counted.
    pub copy_trials: u64,
    /// Copy-trials the learner succeeded in.
    pub successes: u64,
    pub(crate) e3: u64,
    /// Failed copy-trials classed E4: the demonstrator never reached its own goal in the demo.
    pub e4: u64,
    pub(crate) e5: u64,
    /// Repetitions counted.
    #[serde(default)]
    pub reps: u64,
    /// Σ over repetitions of the repetition's count², for S, E3, E4, E5.
    #[serde(default)]
    pub sq: [u64; 4],
}

impl Counts {
    /// Counts one repetition's copy-trials.
    pub(crate) fn add(&mut self, r: &RepOutcome, follow_cm: f64) {
        let mut one = Counts { reps: 1, ..Counts::default() };
        for c in &r.copies {
            one.copy_trials += 1;
            match classify(c.success, &r.demo, follow_cm) {
                Class::Success => one.successes += 1,
                Class::E3 => one.e3 += 1,
                Class::E4 => one.e4 += 1,
                Class::E5 => one.e5 += 1,
            }
        }
        one.sq = one.classes().map(|x| x * x);
        self.merge(&one);
    }

    /// S, E3, E4, E5 as counts.
    pub fn classes(&self) -> [u64; 4] {
        [self.successes, self.e3, self.e4, self.e5]
    }

    /// The 95 % intervals of S, E3, E4, E5 (`interval::rate_interval`, a repetition's 8
    /// copy-trials a cluster); `None` without per-repetition sums.
    pub fn intervals(&self) -> Option<[(f64, f64); 4]> {
        let c = self.classes();
        let mut out = [(0.0, 0.0); 4];
        for k in 0..4 {
            out[k] = rate_interval(c[k], self.copy_trials, self.sq[k], self.reps)?;
        }
        Some(out)
    }
}

/// One row of Table 2: one behaviour in one group, with its rates and counts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// The behaviour demonstrated.
    pub behaviour: Behaviour,
    /// Written as its name, FL, FR, BL or BR.
    #[serde(with = "crate::task::demo::by_name")]
    pub condition: Condition,
    /// S: the copy-trials' success rate, in [0, 1].
    pub s: f64,
    /// E3: the rate of failures where the learner did not follow (ended the demo more than
    /// `follow_cm` from the demonstrator).
    pub e3: f64,
    /// E4: the rate of failures where the demonstrator never reached its own goal in the demo.
    pub e4: f64,
    /// E5: the rate of the other failures (the demonstrator reached its goal and the learner
    /// followed).
    pub e5: f64,
    /// The counts the rates are of.
    pub counts: Counts,
    /// With the controls: the no-contact control's success rate and counts,
    pub s_control: Option<f64>,
    /// the ghost control's counts,
    pub control: Option<Counts>,
    /// and the still demonstrator's (absent in tables written before it existed).
    #[serde(default)]
    pub s_still: Option<f64>,
    /// and the still demonstrator's counts.
    #[serde(default)]
    pub still: Option<Counts>,
}

/// The counts of one group (behaviour × condition): with the demonstrator as trained,
/// with a ghost and with a still demonstrator (the last two zero without `control`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct GroupCounts {
    pub(crate) real: Counts,
    pub(crate) ghost: Counts,
    pub(crate) still: Counts,
}

/// Table 2 (SPEC §9), or its phototaxis twin: per behaviour asked and group FL, FR, BL, BR, the
/// copy-trials' success and error rates (`mimic post-eval social`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Table2 {
    pub(crate) reps: u32,
    /// The battery's seed.
    pub seed: u64,
    pub(crate) control: bool,
    /// The demonstrator of the demo-trials: as trained, or a probe (`--stop-after`).
    #[serde(default)]
    pub(crate) demonstrator: Demonstrator,
    /// Per behaviour asked, FL FR BL BR.
    pub rows: Vec<Row>,
}

/// What a Table 2 evaluates, beside the shared [`Options`].
#[derive(Clone, Copy, Debug, Default)]
pub struct Spec<'a> {
    /// The behaviours taught, in this order: the table has FL FR BL BR for each.
    pub behaviours: &'a [Behaviour],
    /// The demonstrator of every repetition's demo-trial: as trained, or a probe.
    pub demonstrator: Demonstrator,
    /// Also the ghost and the still controls, from the same taught demonstrators.
    pub control: bool,
}

/// Runs the battery `spec` asks: for each of its behaviours, with its demonstrator (a
/// probe, `Demonstrator::StopsAfter`, drives for the first K steps, then is still), and
/// the controls if asked.
pub fn run(
    model: &Model,
    params: &CtrnnParams,
    opt: &Options,
    spec: Spec,
    cancel: &AtomicBool,
    progress: impl FnMut(u64, u64),
) -> Result<Table2> {
    run_with_outcomes(model, params, opt, spec, cancel, progress).map(|(t, _)| t)
}

/// [`run`], and beside the table the outcome of every repetition, in `rep_unit`'s
/// order (what `mimic post-eval social --per-rep` writes: `posteval::per_rep`).
pub fn run_with_outcomes(
    model: &Model,
    params: &CtrnnParams,
    opt: &Options,
    spec: Spec,
    cancel: &AtomicBool,
    progress: impl FnMut(u64, u64),
) -> Result<(Table2, Vec<RepOutcomes>)> {
    opt.check()?;
    let out = outcomes(model, params, opt, spec, 0..opt.reps, cancel, progress)?;
    let counts = tally(&out, spec.behaviours.len(), opt.reps as usize, model.cfg.follow_cm);
    Ok((table(opt.reps, opt.seed, spec, &counts), out))
}

/// The counts of repetitions `reps` (a slice of the battery) of what `spec` asks: per
/// behaviour, per group FL FR BL BR.
pub fn count(
    model: &Model,
    params: &CtrnnParams,
    opt: &Options,
    spec: Spec,
    reps: Range<u32>,
    cancel: &AtomicBool,
    progress: impl FnMut(u64, u64),
) -> Result<Vec<GroupCounts>> {
    let out = outcomes(model, params, opt, spec, reps.clone(), cancel, progress)?;
    Ok(tally(&out, spec.behaviours.len(), reps.len(), model.cfg.follow_cm))
}

/// The outcome of every repetition `reps` of what `spec` asks, in [`rep_unit`]'s order
/// (behaviour, then group FL FR BL BR, then repetition): what [`count`] counts.
pub(crate) fn outcomes(
    model: &Model,
    params: &CtrnnParams,
    opt: &Options,
    spec: Spec,
    reps: Range<u32>,
    cancel: &AtomicBool,
    progress: impl FnMut(u64, u64),
) -> Result<Vec<RepOutcomes>> {
    let Spec { behaviours, demonstrator: who, control } = spec;
    let model = &model.for_batteries();
    let total = behaviours.len() * 4 * reps.len();
    let unit = |i: usize| rep_unit(opt.seed, behaviours, &reps, i);
    // Work items are batches of repetitions, each batch one run of the batched kernel
    // (`rep_outcomes`); the outcomes are `rep_outcome`'s, bit for bit.
    let batches = total.div_ceil(REP_BATCH);
    let mut progress = progress;
    let in_reps = |d: u64, _: u64| progress((d * REP_BATCH as u64).min(total as u64), total as u64);
    Ok(par_collect(opt.threads, batches, cancel, in_reps, |k| {
        let units: Vec<RepSource> = (k * REP_BATCH..((k + 1) * REP_BATCH).min(total)).map(unit).collect();
        rep_outcomes_with(model, params, &units, who, Controls::of(control))
    })?
    .into_iter()
    .flatten()
    .collect())
}

/// The counts per behaviour and group of `out` ([`outcomes`] of `behaviours` behaviours
/// × 4 groups × `n` repetitions), each copy-trial classed with `follow_cm` (C-11).
pub(crate) fn tally(out: &[RepOutcomes], behaviours: usize, n: usize, follow_cm: f64) -> Vec<GroupCounts> {
    let mut counts = vec![];
    for bi in 0..behaviours {
        for ci in 0..Condition::ALL.len() {
            let mut g = GroupCounts::default();
            let base = (bi * Condition::ALL.len() + ci) * n;
            for o in &out[base..base + n] {
                g.real.add(&o.real, follow_cm);
                if let Some(x) = &o.ghost {
                    g.ghost.add(x, follow_cm);
                }
                if let Some(x) = &o.still {
                    g.still.add(x, follow_cm);
                }
            }
            counts.push(g);
        }
    }
    counts
}

/// Repetitions per run of the batched kernel: enough episodes to keep its 24 lanes busy
/// to near the end of the batch.
const REP_BATCH: usize = 96;

/// Table 2 of `spec` from its counts (as [`count`] gives them) over `reps` repetitions.
pub(crate) fn table(reps: u32, seed: u64, spec: Spec, counts: &[GroupCounts]) -> Table2 {
    let Spec { behaviours, demonstrator, control } = spec;
    let mut rows = vec![];
    let mut it = counts.iter();
    for &b in behaviours {
        for c in Condition::ALL.iter() {
            let Some(&GroupCounts { real: n, ghost: g, still: st }) = it.next() else { break };
            let t = n.copy_trials;
            rows.push(Row {
                behaviour: b,
                condition: *c,
                s: rate(n.successes, t),
                e3: rate(n.e3, t),
                e4: rate(n.e4, t),
                e5: rate(n.e5, t),
                counts: n,
                s_control: control.then(|| rate(g.successes, g.copy_trials)),
                control: control.then_some(g),
                s_still: control.then(|| rate(st.successes, st.copy_trials)),
                still: control.then_some(st),
            });
        }
    }
    Table2 { reps, seed, control, demonstrator, rows }
}

/// Adds `o` into `self` (merging slices of a battery).
impl Counts {
    pub(crate) fn merge(&mut self, o: &Counts) {
        self.copy_trials += o.copy_trials;
        self.successes += o.successes;
        self.e3 += o.e3;
        self.e4 += o.e4;
        self.e5 += o.e5;
        self.reps += o.reps;
        for k in 0..4 {
            self.sq[k] += o.sq[k];
        }
    }
}

impl Table2 {
    /// `f` of behaviour `b`'s row in each condition FL FR BL BR (None where the row or
    /// its value is missing).
    pub(crate) fn per_condition(&self, b: Behaviour, f: impl Fn(&Row) -> Option<f64>) -> [Option<f64>; 4] {
        crate::task::Condition::ALL
            .map(|c| self.rows.iter().find(|r| r.behaviour == b && r.condition == c).and_then(&f))
    }

    /// [`Table2::per_condition`] when all four are there.
    pub(crate) fn four(&self, b: Behaviour, f: impl Fn(&Row) -> Option<f64>) -> Option<[f64; 4]> {
        let v = self.per_condition(b, f);
        v.iter().all(Option::is_some).then(|| v.map(|x| x.unwrap_or_default()))
    }
}

/// Table 2 as CSV: `behaviour,condition,S,E3,E4,E5` (+ `,S_control,S_still`), then the 95 %
/// intervals of S, E3, E4, E5 (+ S_control, S_still) as `_lo,_hi` pairs.
pub fn csv(t: &Table2) -> String {
    let mut s = String::from("behaviour,condition,S,E3,E4,E5");
    s.push_str(if t.control { ",S_control,S_still" } else { "" });
    s.push_str(",S_lo,S_hi,E3_lo,E3_hi,E4_lo,E4_hi,E5_lo,E5_hi");
    s.push_str(if t.control { ",S_control_lo,S_control_hi,S_still_lo,S_still_hi\n" } else { "\n" });
    for r in &t.rows {
        s.push_str(&format!("{},{},{},{},{},{}", r.behaviour.name(), r.condition, r.s, r.e3, r.e4, r.e5));
        if let Some(sc) = r.s_control {
            s.push_str(&format!(",{sc}"));
        }
        if let Some(st) = r.s_still {
            s.push_str(&format!(",{st}"));
        }
        super::interval::csv_cells(&mut s, r.counts.intervals().as_ref().map(|c| &c[..]), 4);
        if t.control {
            for c in [&r.control, &r.still] {
                let ci = c.and_then(|c| c.intervals()).map(|c| c[0]);
                super::interval::csv_cells(&mut s, ci.as_ref().map(std::slice::from_ref), 1);
            }
        }
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A row keyed by `Condition` writes the name it always wrote ("FR") in RON and JSON,
    /// reads files written when it was a string, and names a bad one.
    #[test]
    fn a_row_keeps_its_condition_on_disk_as_the_name() {
        let row = Row {
            behaviour: Behaviour::Antiphototaxis,
            condition: Condition::ALL[1],
            s: 0.5,
            e3: 0.25,
            e4: 0.0,
            e5: 0.25,
            counts: Counts::default(),
            s_control: None,
            control: None,
            s_still: None,
            still: None,
        };
        let text = ron::to_string(&row).unwrap();
        assert!(text.contains("condition:\"FR\""), "{text}");
        assert!(serde_json::to_string(&row).unwrap().contains("\"condition\":\"FR\""));
        assert_eq!(ron::from_str::<Row>(&text).unwrap(), row);
        let e = ron::from_str::<Row>(&text.replace("\"FR\"", "\"XR\"")).unwrap_err().to_string();
        assert!(e.contains("no condition \"XR\""), "{e}");
        assert_eq!(format!("{:<6}|{}", row.condition, row.condition), "FR    |FR");
    }
}
