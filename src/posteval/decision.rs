//! The decision table of one agent (issue #26): what a naive learner does after each kind
//! of demonstration. Per condition FL FR BL BR and per kind shown — a real phototaxis
//! demonstration, a real antiphototaxis one, a ghost, a still, a circling and a
//! random-walk probe, and a demonstrator that stops after K steps — the fraction of
//! copy-trials that end in phototaxis (the light reached), in antiphototaxis (1.5·d0
//! passed) or neither (time or collisions), each with its 95 % interval (a repetition's
//! 8 copy-trials a cluster, `interval::rate_interval`).
//!
//! Each repetition is the Social battery's (`posteval::repetition`, the same streams):
//! the demonstrator taught antiphototaxis (phototaxis for the real phototaxis row), then
//! one demo-trial by the kind shown, from that one taught demonstrator, then 8 copy-trials
//! **without the wrong-way end rule** (`Rules::neutral_copies`), so that a copy can end
//! in either behaviour: under the §9 rules an antiphototaxis copy-trial of a learner that
//! heads for the light ends as "wrong way" before it gets there. So the antiphototaxis
//! fraction after a real antiphototaxis demonstration is close to, not equal to,
//! Table 2's S. From the table, `rule` states the learnt rule in one sentence.

use super::interval::rate_interval;
use super::repetition::{episode, RepSource};
use super::{par_collect, rate, Options};
use crate::brain::CtrnnParams;
use crate::error::Result;
use crate::model::Model;
use crate::task::demo::Demonstrator;
use crate::task::episode::{Episode, Rules};
use crate::task::{Behaviour, Condition, EndReason};
use serde::{Deserialize, Serialize};
use std::sync::atomic::AtomicBool;

/// What a demo-trial shows: the behaviour the demonstrator was taught and who drives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shown {
    pub(crate) taught: Behaviour,
    pub(crate) demonstrator: Demonstrator,
}

impl Shown {
    /// "real photo", "real anti", "ghost", "still", "circle", "walk", "stop-K".
    pub(crate) fn name(&self) -> String {
        match (self.demonstrator, self.taught) {
            (Demonstrator::Real, Behaviour::Phototaxis) => "real photo".into(),
            (Demonstrator::Real, Behaviour::Antiphototaxis) => "real anti".into(),
            (d, _) => d.name(),
        }
    }
}

/// The stop-after-K probe's K of the default table.
pub const STOPS: [u32; 8] = [1, 2, 5, 10, 15, 20, 30, 60];

/// The kinds of the default table, in its order.
pub fn kinds(stops: &[u32]) -> Vec<Shown> {
    let anti = |demonstrator| Shown { taught: Behaviour::Antiphototaxis, demonstrator };
    let mut v = vec![
        Shown { taught: Behaviour::Phototaxis, demonstrator: Demonstrator::Real },
        anti(Demonstrator::Real),
        anti(Demonstrator::Ghost),
        anti(Demonstrator::Still),
        anti(Demonstrator::Circle),
        anti(Demonstrator::Walk),
    ];
    v.extend(stops.iter().map(|&k| anti(Demonstrator::StopsAfter(k))));
    v
}

/// Copy-trial counts of one cell, with per-repetition sums of squares (photo, anti, neither).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) struct Cell {
    pub(crate) copy_trials: u64,
    pub(crate) photo: u64,
    pub(crate) anti: u64,
    pub(crate) neither: u64,
    pub(crate) reps: u64,
    pub(crate) sq: [u64; 3],
}

impl Cell {
    #[allow(clippy::needless_range_loop)] // lane loops index several structure-of-arrays by one lane
    fn add(&mut self, e: &Episode<RepSource>) {
        let mut one = [0u64; 3];
        for c in &e.copies {
            let k = match c.end {
                Some(EndReason::ReachedLight) => 0,
                Some(EndReason::LeftLight) => 1,
                _ => 2,
            };
            one[k] += 1;
        }
        self.copy_trials += e.copies.len() as u64;
        self.photo += one[0];
        self.anti += one[1];
        self.neither += one[2];
        self.reps += 1;
        for k in 0..3 {
            self.sq[k] += one[k] * one[k];
        }
    }

    fn merge(&mut self, o: &Cell) {
        self.copy_trials += o.copy_trials;
        self.photo += o.photo;
        self.anti += o.anti;
        self.neither += o.neither;
        self.reps += o.reps;
        for k in 0..3 {
            self.sq[k] += o.sq[k];
        }
    }

    /// Photo, anti, neither as fractions of the copy-trials.
    pub(crate) fn fractions(&self) -> [f64; 3] {
        [self.photo, self.anti, self.neither].map(|k| rate(k, self.copy_trials))
    }

    /// Their 95 % intervals.
    pub(crate) fn intervals(&self) -> [(f64, f64); 3] {
        let y = [self.photo, self.anti, self.neither];
        std::array::from_fn(|k| rate_interval(y[k], self.copy_trials, self.sq[k], self.reps).unwrap_or((0.0, 1.0)))
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Row {
    #[serde(with = "crate::task::demo::by_name")]
    pub(crate) condition: Condition,
    pub(crate) shown: Shown,
    pub(crate) cell: Cell,
}

/// The decision table of one agent (`mimic post-eval decision`): per condition and kind of
/// demonstration, the fractions of copy-trials that end in phototaxis, in antiphototaxis or
/// neither.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DecisionTable {
    pub(crate) reps: u32,
    pub(crate) seed: u64,
    /// Per condition FL FR BL BR, every kind in [`kinds`]' order.
    pub(crate) rows: Vec<Row>,
}

/// Repetitions per work item (each one run of the batched kernel per demonstrator rule).
const BATCH: usize = 48;

/// The decision table of `params` over `kinds` (as [`kinds`] gives them) at `opt`'s
/// repetitions and seed.
pub fn run(
    model: &Model,
    params: &CtrnnParams,
    opt: &Options,
    kinds: &[Shown],
    cancel: &AtomicBool,
    mut progress: impl FnMut(u64, u64),
) -> Result<DecisionTable> {
    opt.check()?;
    let model = &model.for_batteries();
    let n = opt.reps as usize;
    let total = 4 * n;
    let batches = total.div_ceil(BATCH);
    let in_reps = |d: u64, _: u64| progress((d * BATCH as u64).min(total as u64), total as u64);
    let parts = par_collect(opt.threads, batches, cancel, in_reps, |b| {
        let units: Vec<(Condition, u32)> =
            (b * BATCH..((b + 1) * BATCH).min(total)).map(|i| (Condition::ALL[i / n], (i % n) as u32)).collect();
        batch(model, params, opt.seed, &units, kinds)
    })?;
    let mut cells = vec![Cell::default(); 4 * kinds.len()];
    for part in parts {
        for (ci, per_kind) in part {
            for (k, c) in per_kind.iter().enumerate() {
                cells[ci * kinds.len() + k].merge(c);
            }
        }
    }
    let rows = Condition::ALL
        .iter()
        .enumerate()
        .flat_map(|(ci, &condition)| kinds.iter().enumerate().map(move |(k, &shown)| (ci, k, condition, shown)))
        .map(|(ci, k, condition, shown)| Row { condition, shown, cell: cells[ci * kinds.len() + k] })
        .collect();
    Ok(DecisionTable { reps: opt.reps, seed: opt.seed, rows })
}

/// One batch of repetitions (condition, rep): per unit, a cell per kind.
fn batch(
    model: &Model,
    params: &CtrnnParams,
    seed: u64,
    units: &[(Condition, u32)],
    kinds: &[Shown],
) -> Vec<(usize, Vec<Cell>)> {
    let neutral = |rules: Rules| Rules { neutral_copies: true, ..rules };
    let mut out: Vec<(usize, Vec<Cell>)> =
        units.iter().map(|(c, _)| (c.index(), vec![Cell::default(); kinds.len()])).collect();
    for taught in Behaviour::ALL {
        let mine: Vec<usize> = (0..kinds.len()).filter(|&k| kinds[k].taught == taught).collect();
        if mine.is_empty() {
            continue;
        }
        let src = |&(condition, rep): &(Condition, u32)| RepSource { seed, behaviour: taught, condition, rep };
        // The taught demonstrators (and the first kind's demo) with full training.
        let first = kinds[mine[0]].demonstrator;
        let mut trained: Vec<Episode<RepSource>> = units
            .iter()
            .map(|u| {
                let mut e = episode(model, params, src(u), first, None);
                e.rules = neutral(e.rules);
                e
            })
            .collect();
        crate::batch::episodes::run(model, &mut trained);
        for (u, e) in trained.iter().enumerate() {
            out[u].1[mine[0]].add(e);
        }
        // Every other kind from the same taught demonstrator; the ghosts in lanes of their own.
        for ghost in [false, true] {
            let rest: Vec<usize> = mine[1..]
                .iter()
                .copied()
                .filter(|&k| (kinds[k].demonstrator == Demonstrator::Ghost) == ghost)
                .collect();
            if rest.is_empty() {
                continue;
            }
            let mut eps = vec![];
            for &k in &rest {
                for e in &trained {
                    let tr = e.first_training.clone().expect("every battery episode is taught");
                    let rules = neutral(Rules::battery(&model.cfg, kinds[k].demonstrator));
                    eps.push(Episode::taught(model, params, rules, e.source, tr));
                }
            }
            crate::batch::episodes::run(model, &mut eps);
            for (j, &k) in rest.iter().enumerate() {
                for u in 0..units.len() {
                    out[u].1[k].add(&eps[j * units.len() + u]);
                }
            }
        }
    }
    out
}

impl DecisionTable {
    /// The cell of `shown` in condition `c`.
    pub(crate) fn cell(&self, c: Condition, shown: Shown) -> Option<&Cell> {
        self.rows.iter().find(|r| r.condition == c && r.shown == shown).map(|r| &r.cell)
    }

    /// The mean over the four conditions of fraction `k` (0 photo, 1 anti, 2 neither)
    /// after `shown`.
    pub(crate) fn mean(&self, shown: Shown, k: usize) -> Option<f64> {
        let v: Vec<f64> =
            Condition::ALL.iter().filter_map(|&c| self.cell(c, shown)).map(|x| x.fractions()[k]).collect();
        (v.len() == 4).then(|| v.iter().sum::<f64>() / 4.0)
    }
}

/// CSV: `condition,shown,photo,anti,neither,photo_lo,photo_hi,anti_lo,anti_hi,neither_lo,neither_hi,copy_trials`.
pub fn csv(t: &DecisionTable) -> String {
    let mut s = String::from(
        "condition,shown,photo,anti,neither,photo_lo,photo_hi,anti_lo,anti_hi,neither_lo,neither_hi,copy_trials\n",
    );
    for r in &t.rows {
        let f = r.cell.fractions();
        let ci = r.cell.intervals();
        s.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{}\n",
            r.condition.name(),
            r.shown.name(),
            f[0],
            f[1],
            f[2],
            ci[0].0,
            ci[0].1,
            ci[1].0,
            ci[1].1,
            ci[2].0,
            ci[2].1,
            r.cell.copy_trials
        ));
    }
    s
}

/// The table as text: one block per condition, a line per kind shown.
pub fn text(t: &DecisionTable) -> String {
    let mut s =
        format!("Decision table: what the learner does after each demonstration ({} reps, seed {})\n", t.reps, t.seed);
    s.push_str("copy-trials without the wrong-way end rule; fractions ending in phototaxis / antiphototaxis / neither, 95 % intervals\n");
    for c in Condition::ALL {
        s.push_str(&format!("\n{}\n{:<12} {:>21} {:>21} {:>21}\n", c.name(), "shown", "photo", "anti", "neither"));
        for r in t.rows.iter().filter(|r| r.condition == c) {
            let f = r.cell.fractions();
            let ci = r.cell.intervals();
            let cell = |k: usize| format!("{:.2} [{:.2},{:.2}]", f[k], ci[k].0, ci[k].1);
            s.push_str(&format!("{:<12} {:>21} {:>21} {:>21}\n", r.shown.name(), cell(0), cell(1), cell(2)));
        }
    }
    s.push_str(&format!("\nWhat it learnt: {}\n", rule(t)));
    s
}

/// What the learner does in one condition, read off the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Verdict {
    /// Antiphototaxis after a real demonstration, not after a ghost (gap ≥ 0.8), a still
    /// probe or a moving one (gaps ≥ 0.5): the causal rule's thresholds.
    Imitates,
    /// Antiphototaxis after a real demonstration, not after a ghost, but also after a
    /// still or moving probe (≥ 0.5): a robot's presence cues it.
    Cued,
    /// Antiphototaxis after a ghost too (≥ 0.5): no robot needed.
    NoRobotNeeded,
    /// Antiphototaxis after a real demonstration below 0.5.
    NotLearnt,
    /// None of these cleanly.
    Partly,
}

/// The antiphototaxis fractions of condition `c` after a real demonstration, a ghost, a
/// still probe and the moving probes (circle, walk).
fn anti_of(t: &DecisionTable, c: Condition) -> Option<(f64, f64, f64, [Option<f64>; 2])> {
    let anti = |d| t.cell(c, Shown { taught: Behaviour::Antiphototaxis, demonstrator: d }).map(|x| x.fractions()[1]);
    let moving = [Demonstrator::Circle, Demonstrator::Walk].map(anti);
    Some((anti(Demonstrator::Real)?, anti(Demonstrator::Ghost)?, anti(Demonstrator::Still)?, moving))
}

/// The verdict of condition `c` (None without the real, ghost and still rows).
pub(crate) fn verdict(t: &DecisionTable, c: Condition) -> Option<Verdict> {
    let (a, g, st, moving) = anti_of(t, c)?;
    let m = moving.iter().flatten().copied().fold(0.0, f64::max);
    Some(if a < 0.5 {
        Verdict::NotLearnt
    } else if g >= 0.5 {
        Verdict::NoRobotNeeded
    } else if a - g >= 0.8 && a - st >= 0.5 && a - m >= 0.5 {
        Verdict::Imitates
    } else if st >= 0.5 || m >= 0.5 {
        Verdict::Cued
    } else {
        Verdict::Partly
    })
}

/// The verdict in a few words, for the lab's status line: "imitating" (all four
/// conditions), "imitating in N of 4", or else "cued, not imitating" (a robot's presence
/// cues it somewhere), "no robot needed", "not learnt" or "not imitating".
pub fn label(t: &DecisionTable) -> String {
    let v: Vec<Verdict> = Condition::ALL.iter().filter_map(|&c| verdict(t, c)).collect();
    let n = v.iter().filter(|&&x| x == Verdict::Imitates).count();
    let any = |x: Verdict| v.contains(&x);
    match n {
        4 => "imitating".into(),
        n if n > 0 => format!("imitating in {n} of 4"),
        _ if any(Verdict::Cued) => "cued, not imitating".into(),
        _ if any(Verdict::NoRobotNeeded) => "no robot needed".into(),
        _ if v.iter().all(|&x| x == Verdict::NotLearnt) => "not learnt".into(),
        _ => "not imitating".into(),
    }
}

/// The learnt rule in one sentence, from the per-condition [`verdict`]s and the means
/// over the four conditions of antiphototaxis after a real antiphototaxis demonstration
/// (A), a ghost (G), a still probe (St), a circling probe and a random walk, and of
/// phototaxis after a real phototaxis demonstration. It says "imitates" only for the
/// conditions whose verdict is `Imitates`.
pub(crate) fn rule(t: &DecisionTable) -> String {
    let verdicts: Vec<Option<Verdict>> = Condition::ALL.iter().map(|&c| verdict(t, c)).collect();
    if verdicts.iter().any(Option::is_none) {
        return "the table lacks the real, ghost or still rows".into();
    }
    let verdicts: Vec<Verdict> = verdicts.into_iter().flatten().collect();
    let anti = |d| t.mean(Shown { taught: Behaviour::Antiphototaxis, demonstrator: d }, 1).unwrap_or(f64::NAN);
    let (a, g, st) = (anti(Demonstrator::Real), anti(Demonstrator::Ghost), anti(Demonstrator::Still));
    let opt = |d: Demonstrator, what: &str| {
        t.mean(Shown { taught: Behaviour::Antiphototaxis, demonstrator: d }, 1)
            .map(|x| format!(", {what} {x:.2}"))
            .unwrap_or_default()
    };
    let moving = format!(
        "{}{}",
        opt(Demonstrator::Circle, "after a circling probe"),
        opt(Demonstrator::Walk, "after a random walk")
    );
    let photo = t.mean(Shown { taught: Behaviour::Phototaxis, demonstrator: Demonstrator::Real }, 0);
    let photo = photo
        .map(|p| format!("; after a real phototaxis demonstration it does phototaxis in {p:.2}"))
        .unwrap_or_default();
    let names = |v: Verdict| -> Vec<&str> {
        Condition::ALL.iter().zip(&verdicts).filter(|(_, &x)| x == v).map(|(c, _)| c.name()).collect()
    };
    let imitating = names(Verdict::Imitates);
    let means = format!("means over FL FR BL BR: after a real demonstration {a:.2}, a still probe {st:.2}{moving}, no robot to sense {g:.2}");
    let sentence = match imitating.len() {
        4 => format!("imitates antiphototaxis in all four conditions ({means})"),
        n if n > 0 => {
            let rest: Vec<String> = Condition::ALL
                .iter()
                .zip(&verdicts)
                .filter(|(_, &x)| x != Verdict::Imitates)
                .map(|(c, &x)| {
                    let (ca, cg, cst, cm) = anti_of(t, *c).expect("checked");
                    let m = cm.iter().flatten().copied().fold(0.0, f64::max);
                    let what = match x {
                        Verdict::Cued => "cued by a robot's presence",
                        Verdict::NoRobotNeeded => "done with no robot to sense",
                        Verdict::NotLearnt => "not learnt",
                        _ => "only partly tied to what is shown",
                    };
                    format!("in {} antiphototaxis is {what} (real {ca:.2}, still {cst:.2}, moving {m:.2}, ghost {cg:.2})", c.name())
                })
                .collect();
            format!("imitates antiphototaxis in {n} of 4 conditions ({}); {} ({means})", imitating.join(", "), rest.join("; "))
        }
        _ if a < 0.5 => format!("antiphototaxis is not learnt from a demonstrator ({means})"),
        _ if g >= 0.5 => format!("antiphototaxis needs no robot to sense ({means})"),
        _ if !names(Verdict::Cued).is_empty() => format!(
            "antiphototaxis is cued by a robot's presence in {} of 4 conditions, imitated in none (after a still demonstrator: {st:.2}{moving}; with no robot to sense: {g:.2}; after a real demonstration: {a:.2})",
            names(Verdict::Cued).len()
        ),
        _ => format!("antiphototaxis after a real demonstration depends on what is shown only in part ({means})"),
    };
    format!("{sentence}{photo}.")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A table whose antiphototaxis fractions per condition are given for the real
    /// demonstrator, the ghost, the still and the walk probe (the circle as the walk).
    fn table(per: [[f64; 4]; 4]) -> DecisionTable {
        let mut rows = vec![];
        for (ci, &condition) in Condition::ALL.iter().enumerate() {
            for (k, d) in
                [Demonstrator::Real, Demonstrator::Ghost, Demonstrator::Still, Demonstrator::Walk, Demonstrator::Circle]
                    .into_iter()
                    .enumerate()
            {
                let anti = (per[ci][k.min(3)] * 100.0).round() as u64;
                let cell = Cell { copy_trials: 100, photo: 100 - anti, anti, neither: 0, reps: 100, sq: [0; 3] };
                rows.push(Row { condition, shown: Shown { taught: Behaviour::Antiphototaxis, demonstrator: d }, cell });
            }
        }
        DecisionTable { reps: 100, seed: 1, rows }
    }

    #[test]
    fn the_sentence_says_imitates_only_where_each_condition_does() {
        let imitator = [0.95, 0.0, 0.1, 0.2];
        let cue = [0.98, 0.0, 0.97, 0.8];
        let all = rule(&table([imitator; 4]));
        assert!(all.starts_with("imitates antiphototaxis in all four conditions"), "{all}");
        let three = rule(&table([imitator, imitator, cue, imitator]));
        assert!(
            three
                .starts_with("imitates antiphototaxis in 3 of 4 conditions (FL, FR, BR); in BL antiphototaxis is cued"),
            "{three}"
        );
        let none = rule(&table([cue; 4]));
        assert!(
            none.starts_with("antiphototaxis is cued by a robot's presence in 4 of 4 conditions, imitated in none"),
            "{none}"
        );
        let clock = rule(&table([[0.9, 0.8, 0.9, 0.9]; 4]));
        assert!(clock.starts_with("antiphototaxis needs no robot to sense"), "{clock}");
        assert!(rule(&table([[0.1, 0.0, 0.0, 0.0]; 4])).starts_with("antiphototaxis is not learnt"));
        // The ghost gap is the causal rule's 0.8: 0.95 − 0.2 = 0.75 is not imitation.
        assert_eq!(verdict(&table([[0.95, 0.2, 0.1, 0.1]; 4]), Condition::ALL[0]), Some(Verdict::Partly));
        assert_eq!(label(&table([imitator; 4])), "imitating");
        assert_eq!(label(&table([imitator, imitator, cue, imitator])), "imitating in 3 of 4");
        assert_eq!(label(&table([cue; 4])), "cued, not imitating");
    }
}
