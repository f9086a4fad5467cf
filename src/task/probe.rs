//! Scripted demonstrators (docs/model.md, "Probe demonstrators"): what drives the
//! demonstrator's wheels in a demo-trial when it is not its own controller. A probe is
//! trained and placed as usual; its controller keeps running (so the learner meets the
//! same body, sensed and pushed in contacts as usual), but its motor commands come from
//! a `Script`:
//!
//! - **still**: held at zero for the whole demo-trial;
//! - **stops after K**: its controller drives the first K steps, then it is still;
//! - **circle**: after a delay of U{0..50} steps (still until then) it drives a circle
//!   of radius U[4, 12] cm at U[300, 600] motor steps/s (3.9–7.7 cm/s), counter-clockwise
//!   or clockwise with equal chance: it moves, but neither towards nor away from the light;
//! - **walk**: a random walk: segments of U{10..40} steps, each with a forward speed of
//!   U[0, 600] and a turn of U[−400, 400] motor steps/s (left wheel speed − turn, right
//!   wheel speed + turn), drawn afresh for every segment.
//!
//! Circle and walk draw from a stream of their own (the probe key of the demo-trial's
//! [`super::episode::Source`]), so the demo-trial's set-up and sensor noise are those of
//! the same repetition with the real demonstrator.

use crate::rng::{int_incl, raw, uniform, Rng};
use crate::sim::robot::AXLE_CM;

/// Motor commands (motor steps/s, left and right) of a scripted demonstrator.
#[derive(Clone, Debug)]
pub(crate) enum Script {
    /// Its own controller drives steps 0..k, then it is held at zero.
    StopsAfter(u32),
    /// Still until `delay`, then constant wheel speeds (a circle).
    Circle { delay: u32, ml: f64, mr: f64 },
    /// Piecewise-constant wheel speeds; `left` steps remain in the current segment.
    Walk { rng: Rng, left: u32, ml: f64, mr: f64 },
}

/// Circle: the radius of the path of the body's centre, cm.
pub(crate) const CIRCLE_RADIUS_CM: (f64, f64) = (4.0, 12.0);
/// Circle: the speed of the body's centre, motor steps/s.
pub(crate) const CIRCLE_SPEED: (f64, f64) = (300.0, 600.0);
/// Circle: the steps it stays still first.
pub(crate) const CIRCLE_DELAY: (u32, u32) = (0, 50);
/// Walk: segment length in steps, forward speed and turn (motor steps/s).
pub(crate) const WALK_SEGMENT: (u32, u32) = (10, 40);
pub(crate) const WALK_SPEED: (f64, f64) = (0.0, 600.0);
pub(crate) const WALK_TURN: f64 = 400.0;

impl Script {
    /// Still from step `k` on (its controller drives steps 0..k; `k` = 0: still throughout).
    pub(crate) fn stops_after(k: u32) -> Script {
        Script::StopsAfter(k)
    }

    /// A circle drawn from the stream keyed `key`, in order: delay, radius, speed, direction.
    pub(crate) fn circle(key: u64) -> Script {
        let mut r = raw(key);
        let delay = int_incl(&mut r, CIRCLE_DELAY.0, CIRCLE_DELAY.1);
        let radius = uniform(&mut r, CIRCLE_RADIUS_CM.0, CIRCLE_RADIUS_CM.1);
        let v = uniform(&mut r, CIRCLE_SPEED.0, CIRCLE_SPEED.1);
        let ccw = uniform(&mut r, 0.0, 1.0) < 0.5;
        let (slow, fast) = (v * (1.0 - AXLE_CM / (2.0 * radius)), v * (1.0 + AXLE_CM / (2.0 * radius)));
        let (ml, mr) = if ccw { (slow, fast) } else { (fast, slow) };
        Script::Circle { delay, ml, mr }
    }

    /// A random walk on the stream keyed `key` (each segment: length, speed, turn).
    pub(crate) fn walk(key: u64) -> Script {
        Script::Walk { rng: raw(key), left: 0, ml: 0.0, mr: 0.0 }
    }

    /// The motor commands of step `step` (0-based: the step about to run); None: its
    /// controller's own. Called once per step, in order.
    pub(crate) fn motors(&mut self, step: u32) -> Option<(f64, f64)> {
        match self {
            Script::StopsAfter(k) => (step >= *k).then_some((0.0, 0.0)),
            Script::Circle { delay, ml, mr } => Some(if step < *delay { (0.0, 0.0) } else { (*ml, *mr) }),
            Script::Walk { rng, left, ml, mr } => {
                if *left == 0 {
                    *left = int_incl(rng, WALK_SEGMENT.0, WALK_SEGMENT.1);
                    let v = uniform(rng, WALK_SPEED.0, WALK_SPEED.1);
                    let turn = uniform(rng, -WALK_TURN, WALK_TURN);
                    (*ml, *mr) = (v - turn, v + turn);
                }
                *left -= 1;
                Some((*ml, *mr))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::robot::{Body, Pose};

    /// A circle probe's body comes back to where it started after one period, and
    /// every point of its path lies at the drawn radius from one centre: it moves, but
    /// goes nowhere.
    #[test]
    fn a_circle_probe_drives_a_circle_of_its_radius() {
        for key in 0..20u64 {
            let mut s = Script::circle(key);
            let Script::Circle { delay, ml, mr } = s.clone() else { panic!() };
            assert!(delay <= CIRCLE_DELAY.1);
            let (vl, vr) = (ml * crate::sim::robot::CM_PER_MOTOR_STEP, mr * crate::sim::robot::CM_PER_MOTOR_STEP);
            let radius = (AXLE_CM / 2.0) * (vr + vl) / (vr - vl);
            assert!((CIRCLE_RADIUS_CM.0..=CIRCLE_RADIUS_CM.1).contains(&radius.abs()), "{radius}");
            assert!(ml.max(mr) <= 1000.0 && ml.min(mr) > 0.0);
            let mut b = Body::new(Pose { x: 0.0, y: 0.0, theta: 0.3 });
            // The centre of the circle: `radius` to the left of the start (right if clockwise).
            let (cx, cy) = (-radius * 0.3f64.sin(), radius * 0.3f64.cos());
            for step in 0..600 {
                let (l, r) = s.motors(step).unwrap();
                if step < delay {
                    assert_eq!((l, r), (0.0, 0.0));
                }
                b.ml = l;
                b.mr = r;
                b.advance(0.1, crate::config::Kernel::Scalar);
                let d = ((b.x - cx).powi(2) + (b.y - cy).powi(2)).sqrt();
                assert!((d - radius.abs()).abs() < 1e-9, "key {key} step {step}: {d} vs {radius}");
            }
        }
    }

    /// A walk changes its wheel speeds only at segment ends, every 10 to 40 steps.
    #[test]
    fn a_walk_probe_holds_each_segment_10_to_40_steps() {
        let mut s = Script::walk(7);
        let mut last = s.motors(0).unwrap();
        let (mut run, mut runs) = (1, vec![]);
        for step in 1..2000 {
            let m = s.motors(step).unwrap();
            assert!(m.0.abs() <= 1000.0 && m.1.abs() <= 1000.0);
            if m == last {
                run += 1;
            } else {
                runs.push(run);
                run = 1;
                last = m;
            }
        }
        assert!(runs.len() > 40, "{}", runs.len());
        assert!(runs.iter().all(|&n| (WALK_SEGMENT.0..=WALK_SEGMENT.1).contains(&n)), "{runs:?}");
    }

    #[test]
    fn stops_after_k_drives_k_steps() {
        let mut s = Script::stops_after(3);
        let m: Vec<_> = (0..5).map(|k| s.motors(k)).collect();
        assert_eq!(m, [None, None, None, Some((0.0, 0.0)), Some((0.0, 0.0))]);
        assert_eq!(Script::stops_after(0).motors(0), Some((0.0, 0.0)));
    }
}
