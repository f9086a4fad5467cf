//! A per-step record of a trial: positions, sensor readings, neuron states and motor
//! commands of every robot. Used by `mimic trial --csv` and by the TUI's rewind.

use super::trial::Trial;
use crate::brain::NEURONS;
use crate::sim::sensors::SENSOR_COUNT;
use serde::{Deserialize, Serialize};

/// One robot at one step of a recorded trial.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RobotRecord {
    /// Centre x, cm.
    pub x: f64,
    /// Centre y, cm.
    pub y: f64,
    /// Heading, radians.
    pub theta: f64,
    pub(crate) inputs: [f64; SENSOR_COUNT],
    /// The CTRNN's 16 cell potentials y.
    pub y_state: [f64; NEURONS],
    /// The CTRNN's 16 firing rates σ(y + β).
    pub rate: [f64; NEURONS],
    pub(crate) ml: f64,
    pub(crate) mr: f64,
}

/// One step of a recorded trial: the tone, the light and every robot (`mimic trial --csv`, the
/// lab's rewind).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StepRecord {
    /// Steps taken when the record was made (0 = the set-up).
    pub step: u32,
    /// The tone sounds at this step.
    pub tone: bool,
    /// Light distance the trial's rules use (robot or centroid), cm.
    pub distance: f64,
    /// The light's position (x, y), cm.
    pub light: (f64, f64),
    /// Every robot at this step, in world order.
    pub robots: Vec<RobotRecord>,
}

impl StepRecord {
    /// The record of trial `t` now; `distance` is the light distance its rules use.
    pub fn of(t: &Trial, distance: f64) -> StepRecord {
        let robots = (0..t.world.n)
            .map(|i| {
                let b = &t.world.bodies[i];
                RobotRecord {
                    x: b.x,
                    y: b.y,
                    theta: b.theta,
                    inputs: t.inputs[i],
                    y_state: t.brains[i].y,
                    rate: t.brains[i].rate,
                    ml: b.ml,
                    mr: b.mr,
                }
            })
            .collect();
        StepRecord { step: t.steps, tone: t.tone, distance, light: t.world.light_xy(), robots }
    }

    /// CSV header for one row per step per robot.
    pub fn csv_header() -> String {
        let mut h = String::from("step,robot,x,y,theta,distance,tone");
        for i in 0..8 {
            h.push_str(&format!(",ir{i}"));
        }
        h.push_str(",al0,al1,ss");
        for i in 0..NEURONS {
            h.push_str(&format!(",y{i}"));
        }
        h.push_str(",ml,mr");
        h
    }

    /// CSV rows, one per robot.
    pub fn csv_rows(&self) -> Vec<String> {
        self.robots
            .iter()
            .enumerate()
            .map(|(i, r)| {
                let mut s =
                    format!("{},{},{},{},{},{},{}", self.step, i, r.x, r.y, r.theta, self.distance, self.tone as u8);
                for v in r.inputs.iter().chain(r.y_state.iter()) {
                    s.push_str(&format!(",{v}"));
                }
                s.push_str(&format!(",{},{}", r.ml, r.mr));
                s
            })
            .collect()
    }
}
