//! The replication's targets (issue #5: the paper's best, and above it), checked against
//! the numbers the report already holds, so the report says plainly which were met.

use crate::task::Behaviour;
use std::fmt::Write;

/// One target: what it asks, what we have, whether it is met (None: not measured yet).
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    pub target: &'static str,
    pub ours: String,
    pub met: Option<bool>,
}

/// A Table 2 row as the checks need it: behaviour, condition, S, S_control.
pub type T2Row<'a> = (Behaviour, &'a str, f64, Option<f64>);

/// The rows of behaviour `b` as "FL 0.970, …", and their minimum (None if any is missing).
fn list(rows: &[T2Row], b: Behaviour, f: impl Fn(&T2Row) -> Option<f64>) -> (String, Option<f64>) {
    let mut min = Some(f64::INFINITY);
    let mut parts = vec![];
    for r in rows.iter().filter(|r| r.0 == b) {
        let v = f(r);
        parts.push(v.map_or(format!("{} —", r.1), |v| format!("{} {v:.3}", r.1)));
        min = min.zip(v).map(|(m, v)| m.min(v));
    }
    (parts.join(", "), min.filter(|m| m.is_finite()))
}

/// `phase1_best`: each phase-1 run's best fitness; `table1_s`: the best agent's S in F and
/// B; `table2`: its Table 2 rows (both behaviours, with the no-contact control).
pub fn checks(phase1_best: &[f64], table1_s: Option<[f64; 2]>, table2: Option<&[T2Row]>) -> Vec<Check> {
    let above = phase1_best.iter().filter(|&&f| f > 0.8).count();
    let mut v = vec![Check {
        target: "phase 1: best fitness > 0.8 in at least 3 runs",
        ours: format!("{above} of {} runs", phase1_best.len()),
        met: Some(above >= 3),
    }];
    v.push(match table1_s {
        Some([f, b]) => Check {
            target: "best agent, Table 1: S ≥ 0.99 in F and B",
            ours: format!("F {f:.3}, B {b:.3}"),
            met: Some(f >= 0.99 && b >= 0.99),
        },
        None => Check { target: "best agent, Table 1: S ≥ 0.99 in F and B", ours: "—".into(), met: None },
    });
    let rows = table2.unwrap_or(&[]);
    let pending = table2.is_none();
    let min_check = |target, (ours, min): (String, Option<f64>), level: f64| Check {
        target,
        met: if pending { None } else { Some(min.is_some_and(|m| m >= level)) },
        ours: if pending { "—".into() } else { ours },
    };
    v.push(min_check(
        "best agent, Table 2 antiphototaxis: S ≥ 0.95 in FL, FR, BL, BR",
        list(rows, Behaviour::Antiphototaxis, |r| Some(r.2)),
        0.95,
    ));
    v.push(min_check(
        "best agent, Table 2 phototaxis: S ≥ 0.95 in FL, FR, BL, BR",
        list(rows, Behaviour::Phototaxis, |r| Some(r.2)),
        0.95,
    ));
    v.push(min_check(
        "it is imitation: antiphototaxis S − S_control ≥ 0.8 in every condition",
        list(rows, Behaviour::Antiphototaxis, |r| r.3.map(|c| r.2 - c)),
        0.8,
    ));
    v
}

/// The checks as a markdown table.
pub fn markdown(checks: &[Check]) -> String {
    let mut s = String::from("| target | ours | met |\n|---|---|---|\n");
    for c in checks {
        let met = match c.met {
            Some(true) => "yes",
            Some(false) => "**no**",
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

    fn rows(anti: [f64; 4], anti_control: [f64; 4], photo: [f64; 4]) -> Vec<T2Row<'static>> {
        let c = ["FL", "FR", "BL", "BR"];
        let mut v: Vec<T2Row> = (0..4).map(|i| (Phototaxis, c[i], photo[i], Some(0.0))).collect();
        v.extend((0..4).map(|i| (Antiphototaxis, c[i], anti[i], Some(anti_control[i]))));
        v
    }

    #[test]
    fn the_reference_one_sided_learner_fails_the_imitation_targets() {
        // The SPEC's reference run: FL .97, BL .92, FR and BR 0, with a ghost scoring 0.
        let r = rows([0.97, 0.0, 0.92, 0.0], [0.0; 4], [1.0; 4]);
        let c = checks(&[0.85, 0.81, 0.45, 0.83], Some([1.0, 0.995]), Some(&r));
        let met: Vec<Option<bool>> = c.iter().map(|c| c.met).collect();
        assert_eq!(met, [Some(true), Some(true), Some(false), Some(true), Some(false)]);
        assert_eq!(c[2].ours, "FL 0.970, FR 0.000, BL 0.920, BR 0.000");
    }

    #[test]
    fn a_clock_passes_s_but_not_s_minus_control() {
        // The C-14 pilot: antiphototaxis S high, and as high with a ghost demonstrator.
        let r = rows([0.98, 0.97, 0.96, 0.96], [0.93, 0.99, 0.99, 0.97], [0.96; 4]);
        let c = checks(&[0.9; 3], Some([0.99, 0.99]), Some(&r));
        assert_eq!(c[2].met, Some(true));
        assert_eq!(c[4].met, Some(false));
        assert!(c[4].ours.starts_with("FL 0.050"), "{}", c[4].ours);
    }

    #[test]
    fn every_target_met_and_nothing_measured_yet() {
        let r = rows([0.99; 4], [0.1; 4], [0.97; 4]);
        assert!(checks(&[0.81; 3], Some([0.99, 1.0]), Some(&r)).iter().all(|c| c.met == Some(true)));
        let c = checks(&[0.81, 0.5], None, None);
        assert_eq!(c[0].met, Some(false));
        assert!(c[1..].iter().all(|c| c.met.is_none()));
        assert!(markdown(&c).contains("| phase 1: best fitness > 0.8 in at least 3 runs | 1 of 2 runs | **no** |"));
    }
}
