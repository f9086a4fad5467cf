//! Table 2 one repetition at a time (`mimic post-eval social --per-rep FILE`): beside
//! the table of [`super::social::run_with_outcomes`] (the same as [`super::social::run`]'s, bit for
//! bit), one CSV row per behaviour × group × repetition with that repetition's
//! demo-trial and the class of each of its 8 copy-trials. It tells which repetitions
//! make a table's E3, E4 or E5, so that `mimic trial --social B --condition C --rep R
//! --seed S` can trace them.

use super::repetition::{classify, Class, RepOutcome, RepOutcomes};
use super::social::Spec;
use super::Options;
use crate::task::Condition;
use std::fmt::Write;

/// The class of every copy-trial of one repetition, counted: S, E3, E4, E5.
pub fn classes(r: &RepOutcome, follow_cm: f64) -> [u32; 4] {
    let mut n = [0; 4];
    for c in &r.copies {
        n[match classify(c.success, &r.demo, follow_cm) {
            Class::Success => 0,
            Class::E3 => 1,
            Class::E4 => 2,
            Class::E5 => 3,
        }] += 1;
    }
    n
}

/// The class shared by a repetition's failed copy-trials (E3 and E4 are properties of
/// the demo-trial, and E5 is what is left, so they all share one): `none` when all 8
/// succeeded.
fn failure_class(n: &[u32; 4]) -> &'static str {
    match n {
        [_, e3, _, _] if *e3 > 0 => "E3",
        [_, _, e4, _] if *e4 > 0 => "E4",
        [_, _, _, e5] if *e5 > 0 => "E5",
        _ => "none",
    }
}

/// CSV of [`super::social::run_with_outcomes`]'s outcomes `out` (of `opt`'s repetitions of `spec`): one row per
/// behaviour × group × repetition, `behaviour,condition,rep,trained,
/// demonstrator_reached_goal,end_distance,S,E3,E4,E5,class` (S … E5 count that
/// repetition's 8 copy-trials; `class` is its failures' class, or `none`), and with the
/// controls `,S_control,S_still` (the copy-trials that succeeded with a ghost and with a
/// still demonstrator).
pub fn csv(opt: &Options, spec: Spec, out: &[RepOutcomes], follow_cm: f64) -> String {
    let mut s = String::from("behaviour,condition,rep,trained,demonstrator_reached_goal,end_distance,S,E3,E4,E5,class");
    s.push_str(if spec.control { ",S_control,S_still\n" } else { "\n" });
    let reps = 0..opt.reps;
    for (i, o) in out.iter().enumerate() {
        let src = super::repetition::rep_unit(opt.seed, spec.behaviours, &reps, i);
        let d = &o.real.demo;
        let n = classes(&o.real, follow_cm);
        let _ = write!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{}",
            src.behaviour.name(),
            src.condition.name(),
            src.rep,
            d.trained as u8,
            d.demonstrator_reached_goal as u8,
            d.end_distance,
            n[0],
            n[1],
            n[2],
            n[3],
            failure_class(&n)
        );
        if spec.control {
            let ok = |r: &Option<RepOutcome>| r.map_or(0, |r| r.copies.iter().filter(|c| c.success).count());
            let _ = write!(s, ",{},{}", ok(&o.ghost), ok(&o.still));
        }
        s.push('\n');
    }
    debug_assert_eq!(out.len(), spec.behaviours.len() * Condition::ALL.len() * opt.reps as usize);
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::posteval::repetition::{CopyOutcome, DemoOutcome};

    fn rep(reached: bool, end_distance: f64, successes: usize) -> RepOutcome {
        let demo = DemoOutcome { trained: true, demonstrator_reached_goal: reached, end_distance, steps: 600 };
        let mut r = RepOutcome { demo, ..RepOutcome::default() };
        for c in r.copies.iter_mut().take(successes) {
            *c = CopyOutcome { success: true, ..CopyOutcome::default() };
        }
        r
    }

    #[test]
    fn a_repetitions_failures_share_the_class_of_its_demo() {
        // E4 before E3 (SPEC §9): a demonstrator that never reached its goal, far away.
        let n = classes(&rep(false, 50.0, 3), 20.0);
        assert_eq!((n, failure_class(&n)), ([3, 0, 5, 0], "E4"));
        let n = classes(&rep(true, 20.5, 0), 20.0);
        assert_eq!((n, failure_class(&n)), ([0, 8, 0, 0], "E3"));
        // At exactly follow_cm the learner followed (C-11: "more than").
        let n = classes(&rep(true, 20.0, 7), 20.0);
        assert_eq!((n, failure_class(&n)), ([7, 0, 0, 1], "E5"));
        let n = classes(&rep(false, 50.0, 8), 20.0);
        assert_eq!((n, failure_class(&n)), ([8, 0, 0, 0], "none"));
    }
}
