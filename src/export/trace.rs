//! A recorded trial as arrays (`mimic trial --npz`, docs/export.md "Trial arrays"): the
//! columns of the trial CSV, one row per record (t) and robot, with the robot as an axis.
//! A social trace's segments (training, demo, copies) hold 1 or 2 robots: its arrays are
//! as wide as the widest, the missing robots NaN (and role "").

use super::npz::Npz;
use crate::brain::NEURONS;
use crate::error::Result;
use crate::task::record::StepRecord;

/// The records of a trial, in order.
#[derive(Default)]
pub struct Trace {
    rows: Vec<Row>,
}

struct Row {
    segment: String,
    roles: Vec<String>,
    record: StepRecord,
}

impl Trace {
    /// An empty trace.
    pub fn new() -> Trace {
        Trace::default()
    }

    /// Appends one record; `segment` and `roles` are a social trace's (else "" and none).
    pub fn push(&mut self, segment: &str, roles: &[&str], record: &StepRecord) {
        let roles = roles.iter().map(|r| r.to_string()).collect();
        self.rows.push(Row { segment: segment.to_string(), roles, record: record.clone() });
    }

    /// The NPZ: the arrays of docs/export.md, `verdict` (what the trial ended with, as
    /// `mimic trial` prints it) and the named scalars `scalars`.
    pub fn npz(&self, verdict: &str, scalars: &[(&str, f64)]) -> Result<Vec<u8>> {
        let t = self.rows.len();
        let r = self.rows.iter().map(|w| w.record.robots.len()).max().unwrap_or(0);
        let (t64, r64) = (t as u64, r as u64);
        // Per robot: `width` values of each robot's record, NaN for a robot not there.
        let per_robot = |width: usize, f: &dyn Fn(&crate::task::record::RobotRecord, &mut Vec<f64>)| {
            let mut v = Vec::with_capacity(t * r * width);
            for w in &self.rows {
                for k in 0..r {
                    match w.record.robots.get(k) {
                        Some(rr) => f(rr, &mut v),
                        None => v.extend(std::iter::repeat_n(f64::NAN, width)),
                    }
                }
            }
            v
        };
        let mut z = Npz::new();
        let steps: Vec<i64> = self.rows.iter().map(|w| w.record.step as i64).collect();
        z.i64s("step", &[t64], &steps)?;
        let robots: Vec<i64> = self.rows.iter().map(|w| w.record.robots.len() as i64).collect();
        z.i64s("robots", &[t64], &robots)?;
        let distance: Vec<f64> = self.rows.iter().map(|w| w.record.distance).collect();
        z.f64s("distance", &[t64], &distance)?;
        let tone: Vec<u8> = self.rows.iter().map(|w| w.record.tone as u8).collect();
        z.u8s("tone", &[t64], &tone)?;
        z.f64s("pose", &[t64, r64, 3], &per_robot(3, &|rr, v| v.extend([rr.x, rr.y, rr.theta])))?;
        z.f64s("ir", &[t64, r64, 8], &per_robot(8, &|rr, v| v.extend(&rr.inputs[..8])))?;
        z.f64s("light", &[t64, r64, 2], &per_robot(2, &|rr, v| v.extend(&rr.inputs[8..10])))?;
        z.f64s("sound", &[t64, r64], &per_robot(1, &|rr, v| v.push(rr.inputs[10])))?;
        z.f64s("neurons", &[t64, r64, NEURONS as u64], &per_robot(NEURONS, &|rr, v| v.extend(&rr.y_state)))?;
        z.f64s("motors", &[t64, r64, 2], &per_robot(2, &|rr, v| v.extend([rr.ml, rr.mr])))?;
        if self.rows.iter().any(|w| !w.segment.is_empty()) {
            let segments: Vec<&str> = self.rows.iter().map(|w| w.segment.as_str()).collect();
            z.strs("segment", &[t64], &segments)?;
            let roles: Vec<&str> =
                self.rows.iter().flat_map(|w| (0..r).map(move |k| w.roles.get(k).map_or("", |s| s.as_str()))).collect();
            z.strs("role", &[t64, r64], &roles)?;
        }
        z.str("verdict", verdict)?;
        for (name, x) in scalars {
            z.f64s(name, &[], &[*x])?;
        }
        z.finish()
    }
}
