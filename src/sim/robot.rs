//! An e-puck body: pose, differential drive, exact arc integration (SPEC §2).

use crate::config::Kernel;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Body radius, cm.
pub const BODY_RADIUS_CM: f64 = 3.5;
/// Wheel radius, cm.
pub(crate) const WHEEL_RADIUS_CM: f64 = 2.05;
/// Wheel-to-wheel distance, cm.
pub(crate) const AXLE_CM: f64 = 5.3;
/// cm travelled per motor step (1000 steps per wheel turn).
pub const CM_PER_MOTOR_STEP: f64 = 2.0 * PI * WHEEL_RADIUS_CM / 1000.0;
/// Motor commands lie in ±this, steps/s.
pub(crate) const MOTOR_MAX: f64 = 1000.0;
/// Below this |ω| (rad/s) the robot moves on a straight line.
pub(crate) const OMEGA_EPS: f64 = 1e-6;

/// Position (cm) and heading (rad, counter-clockwise, "forward").
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
pub struct Pose {
    /// Centre x, cm.
    pub x: f64,
    /// Centre y, cm.
    pub y: f64,
    /// Heading, radians, counter-clockwise.
    pub theta: f64,
}

/// A moving body. `sn`/`cs` cache sin/cos of the heading (one `sincos` per step).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Body {
    /// Centre x, cm.
    pub x: f64,
    /// Centre y, cm.
    pub y: f64,
    /// Heading, radians, counter-clockwise.
    pub theta: f64,
    pub(crate) sn: f64,
    pub(crate) cs: f64,
    /// Wheel commands, steps/s.
    pub ml: f64,
    /// Right wheel command, steps/s (`ml` is the left's).
    pub mr: f64,
}

#[inline(always)]
pub(crate) fn sincos(x: f64) -> (f64, f64) {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        extern "C" {
            fn sincos(x: f64, s: *mut f64, c: *mut f64);
        }
        let (mut s, mut c) = (0.0, 0.0);
        // SAFETY: glibc's sincos writes two doubles through valid pointers.
        unsafe { sincos(x, &mut s, &mut c) };
        (s, c)
    }
    #[cfg(not(all(target_os = "linux", target_env = "gnu")))]
    {
        x.sin_cos()
    }
}

impl Body {
    /// A body at pose `p`, wheels at rest.
    pub fn new(p: Pose) -> Body {
        let (sn, cs) = (p.theta.sin(), p.theta.cos());
        Body { x: p.x, y: p.y, theta: p.theta, sn, cs, ml: 0.0, mr: 0.0 }
    }

    /// Its position and heading.
    pub fn pose(&self) -> Pose {
        Pose { x: self.x, y: self.y, theta: self.theta }
    }

    /// Wheel speeds (cm/s) of the current commands.
    #[inline(always)]
    pub(crate) fn wheel_speeds(&self) -> (f64, f64) {
        (self.ml * CM_PER_MOTOR_STEP, self.mr * CM_PER_MOTOR_STEP)
    }

    /// Dudek & Jenkin: exact arc over `dt` (straight line when |ω| < OMEGA_EPS), with
    /// the `sincos` of `kernel`.
    #[inline(always)]
    pub(crate) fn advance(&mut self, dt: f64, kernel: Kernel) {
        let (vl, vr) = self.wheel_speeds();
        let v = 0.5 * (vl + vr);
        let om = (vr - vl) / AXLE_CM;
        if om.abs() < OMEGA_EPS {
            self.x += v * dt * self.cs;
            self.y += v * dt * self.sn;
        } else {
            let th2 = self.theta + om * dt;
            let (s2, c2) = match kernel {
                Kernel::Scalar => sincos(th2),
                Kernel::Batched | Kernel::BatchedF32 => crate::sim::vmath::sincos(th2),
            };
            let r = v / om;
            self.x += r * (s2 - self.sn);
            self.y -= r * (c2 - self.cs);
            self.theta = th2;
            self.sn = s2;
            self.cs = c2;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    fn body(ml: f64, mr: f64) -> Body {
        let mut b = Body::new(Pose::default());
        b.ml = ml;
        b.mr = mr;
        b
    }
    #[test]
    fn straight_line_at_full_speed() {
        let mut b = body(1000.0, 1000.0);
        for _ in 0..10 {
            b.advance(0.1, Kernel::Scalar);
        }
        // 1 s at 2π·2.05 cm/s = 12.8805 cm along +x.
        assert!((b.x - 2.0 * PI * 2.05).abs() < 1e-9, "{}", b.x);
        assert!(b.y.abs() < 1e-12 && b.theta == 0.0);
    }
    #[test]
    fn spin_in_place_keeps_position() {
        let mut b = body(-500.0, 500.0);
        b.advance(0.1, Kernel::Scalar);
        // ω = (vr − vl)/axle = 2·500·k/5.3
        let om = 2.0 * 500.0 * CM_PER_MOTOR_STEP / AXLE_CM;
        assert!((b.theta - om * 0.1).abs() < 1e-12);
        assert!(b.x.abs() < 1e-12 && b.y.abs() < 1e-12);
    }
    #[test]
    fn arc_follows_the_circle() {
        // vl = 0, vr > 0: pivot about the left wheel, radius axle/2 for the centre.
        let mut b = body(0.0, 1000.0);
        let vr = 1000.0 * CM_PER_MOTOR_STEP;
        let om = vr / AXLE_CM;
        let r = 0.5 * vr / om; // = axle/2
        let steps = 7;
        for _ in 0..steps {
            b.advance(0.1, Kernel::Scalar);
        }
        let th = om * 0.1 * steps as f64;
        // Centre of the circle at (0, r); the robot sits at angle th on it.
        assert!((b.x - r * th.sin()).abs() < 1e-9, "x {}", b.x);
        assert!((b.y - r * (1.0 - th.cos())).abs() < 1e-9, "y {}", b.y);
        assert!(((b.x).powi(2) + (b.y - r).powi(2)).sqrt() - r < 1e-9);
        assert!((r - AXLE_CM / 2.0).abs() < 1e-12);
    }
}
