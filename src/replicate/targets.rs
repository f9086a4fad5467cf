//! The replication's targets (issue #5: the paper's best, and above it), checked against
//! the numbers the report already holds, so the report says plainly which were met.

use crate::posteval::{individual, interval, social};
use crate::task::{Behaviour, Condition, Facing};
use std::fmt::Write;

/// How a measured number stands against its target.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Verdict {
    Met,
    /// Missed by the point value, but the 95 % interval reaches the target.
    Within,
    Missed,
}

/// One target: what it asks, what we have, and its verdict (None: not measured yet).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Check {
    pub(crate) target: &'static str,
    pub(crate) ours: String,
    pub(crate) met: Option<Verdict>,
}

/// A measured rate and its 95 % interval (None in tables written before intervals).
pub(crate) type Cell = (f64, Option<(f64, f64)>);

/// A Table 2 row as the checks need it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct T2Row {
    pub(crate) behaviour: Behaviour,
    pub(crate) condition: Condition,
    pub(crate) s: Cell,
    /// The no-contact control's S, where it was run.
    pub(crate) s_control: Option<Cell>,
}

impl T2Row {
    pub(crate) fn of(r: &social::Row) -> T2Row {
        let first = |c: &Option<social::Counts>| c.and_then(|c| c.intervals()).map(|c| c[0]);
        T2Row {
            behaviour: r.behaviour,
            condition: r.condition,
            s: (r.s, r.counts.intervals().map(|c| c[0])),
            s_control: r.s_control.map(|v| (v, first(&r.control))),
        }
    }

    /// S − S_control, with the interval from the two intervals' far ends (conservative).
    fn imitation(&self) -> Option<Cell> {
        let ((s, si), (c, ci)) = (self.s, self.s_control?);
        Some((s - c, si.zip(ci).map(|((slo, shi), (clo, chi))| (slo - chi, shi - clo))))
    }
}

/// A Table 1 row's S (F, then B).
pub(crate) fn table1_cells(t: &individual::Table1) -> [Cell; 2] {
    let cell = |r: &individual::Row| (r.s, r.counts.intervals().map(|c| c[0]));
    [cell(&t.rows[0]), cell(&t.rows[1])]
}

/// All cells against `≥ level`: met if every point is, within the interval if every
/// interval reaches it, else missed.
fn verdict_all(cells: &[Cell], level: f64) -> Verdict {
    let v: Vec<&str> = cells.iter().map(|&(x, ci)| interval::verdict(x, ci, level, true)).collect();
    if v.iter().all(|&s| s == "met") {
        Verdict::Met
    } else if v.iter().all(|&s| s != "missed") {
        Verdict::Within
    } else {
        Verdict::Missed
    }
}

fn show(name: &str, c: Option<Cell>) -> String {
    match c {
        None => format!("{name} —"),
        Some((v, None)) => format!("{name} {v:.3}"),
        Some((v, Some((lo, hi)))) => format!("{name} {v:.3} [{lo:.3}, {hi:.3}]"),
    }
}

/// The rows of behaviour `b` as "FL 0.970 [0.95, 0.98], …", with the cells (None if any
/// is missing).
fn list(rows: &[T2Row], b: Behaviour, f: impl Fn(&T2Row) -> Option<Cell>) -> (String, Option<Vec<Cell>>) {
    let mut cells = Some(vec![]);
    let mut parts = vec![];
    for r in rows.iter().filter(|r| r.behaviour == b) {
        let v = f(r);
        parts.push(show(r.condition.name(), v));
        cells = cells.zip(v).map(|(mut c, v)| {
            c.push(v);
            c
        });
    }
    (parts.join(", "), cells.filter(|c| !c.is_empty()))
}

/// `phase1_best`: each phase-1 run's best fitness; `table1_s`: the best agent's S in F and
/// B; `table2`: its Table 2 rows (both behaviours, with the no-contact control).
pub(crate) fn checks(phase1_best: &[f64], table1_s: Option<[Cell; 2]>, table2: Option<&[T2Row]>) -> Vec<Check> {
    let above = phase1_best.iter().filter(|&&f| f > 0.8).count();
    let mut v = vec![Check {
        target: "phase 1: best fitness > 0.8 in at least 3 runs",
        ours: format!("{above} of {} runs", phase1_best.len()),
        met: Some(if above >= 3 { Verdict::Met } else { Verdict::Missed }),
    }];
    v.push(match table1_s {
        Some([f, b]) => Check {
            target: "best agent, Table 1: S ≥ 0.99 in F and B",
            ours: format!("{}, {}", show(Facing::Front.name(), Some(f)), show(Facing::Behind.name(), Some(b))),
            met: Some(verdict_all(&[f, b], 0.99)),
        },
        None => Check { target: "best agent, Table 1: S ≥ 0.99 in F and B", ours: "—".into(), met: None },
    });
    let rows = table2.unwrap_or(&[]);
    let pending = table2.is_none();
    let min_check = |target, (ours, cells): (String, Option<Vec<Cell>>), level: f64| Check {
        target,
        met: if pending { None } else { Some(cells.map_or(Verdict::Missed, |c| verdict_all(&c, level))) },
        ours: if pending { "—".into() } else { ours },
    };
    v.push(min_check(
        "best agent, Table 2 antiphototaxis: S ≥ 0.95 in FL, FR, BL, BR",
        list(rows, Behaviour::Antiphototaxis, |r| Some(r.s)),
        0.95,
    ));
    v.push(min_check(
        "best agent, Table 2 phototaxis: S ≥ 0.95 in FL, FR, BL, BR",
        list(rows, Behaviour::Phototaxis, |r| Some(r.s)),
        0.95,
    ));
    v.push(min_check(
        "old rule (a presence cue passes it): antiphototaxis S − S_control ≥ 0.8 in every condition",
        list(rows, Behaviour::Antiphototaxis, |r| r.imitation()),
        0.8,
    ));
    v
}

/// The checks as a markdown table.
pub(crate) fn markdown(checks: &[Check]) -> String {
    let mut s = String::from("| target | ours [95 % interval] | met |\n|---|---|---|\n");
    for c in checks {
        let met = match c.met {
            Some(Verdict::Met) => "yes",
            Some(Verdict::Within) => "within the interval",
            Some(Verdict::Missed) => "**no**",
            None => "not yet measured",
        };
        let _ = writeln!(s, "| {} | {} | {met} |", c.target, c.ours);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use Behaviour::*;

    fn rows(anti: [f64; 4], anti_control: [f64; 4], photo: [f64; 4]) -> Vec<T2Row> {
        let c = Condition::ALL;
        let row = |behaviour, i: usize, s: f64, ctl: f64| T2Row {
            behaviour,
            condition: c[i],
            s: (s, None),
            s_control: Some((ctl, None)),
        };
        let mut v: Vec<T2Row> = (0..4).map(|i| row(Phototaxis, i, photo[i], 0.0)).collect();
        v.extend((0..4).map(|i| row(Antiphototaxis, i, anti[i], anti_control[i])));
        v
    }

    #[test]
    fn the_reference_one_sided_learner_fails_the_imitation_targets() {
        // The SPEC's reference run: FL .97, BL .92, FR and BR 0, with a ghost scoring 0.
        let r = rows([0.97, 0.0, 0.92, 0.0], [0.0; 4], [1.0; 4]);
        let c = checks(&[0.85, 0.81, 0.45, 0.83], Some([(1.0, None), (0.995, None)]), Some(&r));
        let met: Vec<Option<Verdict>> = c.iter().map(|c| c.met).collect();
        let (y, n) = (Some(Verdict::Met), Some(Verdict::Missed));
        assert_eq!(met, [y, y, n, y, n]);
        assert_eq!(c[2].ours, "FL 0.970, FR 0.000, BL 0.920, BR 0.000");
    }

    #[test]
    fn a_clock_passes_s_but_not_s_minus_control() {
        // The C-14 pilot: antiphototaxis S high, and as high with a ghost demonstrator.
        let r = rows([0.98, 0.97, 0.96, 0.96], [0.93, 0.99, 0.99, 0.97], [0.96; 4]);
        let c = checks(&[0.9; 3], Some([(0.99, None), (0.99, None)]), Some(&r));
        assert_eq!(c[2].met, Some(Verdict::Met));
        assert_eq!(c[4].met, Some(Verdict::Missed));
        assert!(c[4].ours.starts_with("FL 0.050"), "{}", c[4].ours);
    }

    #[test]
    fn every_target_met_and_nothing_measured_yet() {
        let r = rows([0.99; 4], [0.1; 4], [0.97; 4]);
        let t1 = Some([(0.99, None), (1.0, None)]);
        assert!(checks(&[0.81; 3], t1, Some(&r)).iter().all(|c| c.met == Some(Verdict::Met)));
        let c = checks(&[0.81, 0.5], None, None);
        assert_eq!(c[0].met, Some(Verdict::Missed));
        assert!(c[1..].iter().all(|c| c.met.is_none()));
        assert!(markdown(&c).contains("| phase 1: best fitness > 0.8 in at least 3 runs | 1 of 2 runs | **no** |"));
    }

    /// A point that misses while its interval reaches the target is "within the
    /// interval"; S − S_control's interval spans from the far ends of the two.
    #[test]
    fn within_the_interval() {
        let mut r = rows([0.99; 4], [0.0; 4], [0.97; 4]);
        r[4].s = (0.94, Some((0.92, 0.96)));
        let c = checks(&[0.9; 3], Some([(0.985, Some((0.98, 0.99))), (1.0, None)]), Some(&r));
        assert_eq!(c[1].met, Some(Verdict::Within));
        assert_eq!(c[1].ours, "F 0.985 [0.980, 0.990], B 1.000");
        assert_eq!(c[2].met, Some(Verdict::Within));
        r[4].s = (0.90, Some((0.88, 0.92)));
        assert_eq!(checks(&[], None, Some(&r))[2].met, Some(Verdict::Missed));
        r[4].s = (0.85, Some((0.80, 0.90)));
        r[4].s_control = Some((0.06, Some((0.02, 0.11))));
        let c = checks(&[], None, Some(&r));
        assert!(c[4].ours.starts_with("FL 0.790 [0.690, 0.880]"), "{}", c[4].ours);
        assert_eq!(c[4].met, Some(Verdict::Within));
        assert!(markdown(&c).contains("| within the interval |"));
    }
}
