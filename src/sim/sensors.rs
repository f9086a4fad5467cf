//! The 11 sensory inputs of one robot (SPEC §3): IR0–7 from the look-up table with
//! uniform noise, the two ambient-light sensors with noisy distance and bearing, and
//! the sound sensor.

use super::bearing::{atan2_approx, BEARING_MARGIN};
use super::ir::{IrTable, IR_COUNT};
use super::robot::{Body, BODY_RADIUS_CM};
use super::vmath;
use crate::config::{Config, Kernel};
use std::f64::consts::PI;
use std::sync::Arc;

/// Number of sensory neurons.
pub(crate) const SENSOR_COUNT: usize = 11;
/// Uniform draws per robot-step, in this order: IR0..IR7 noise, AL distance, AL bearing.
pub(crate) const DRAWS_PER_STEP: usize = 10;

/// The sensor constants of a run, precomputed for the step loop. Cloned once per trial
/// or lane set (the table is shared), never per step.
#[derive(Clone, Debug)]
pub struct SensorModel {
    pub(crate) table: Arc<IrTable>,
    pub(crate) ir_noise: f64,
    pub(crate) al_range: f64,
    pub(crate) al_half: f64,
    pub(crate) al_dnoise: f64,
    pub(crate) al_bnoise: f64,
    /// Centre distance beyond which another robot is out of IR range.
    ir_reach: f64,
    inv_gap_step: f64,
    bearing_scale: f64,
    /// Which `atan2` (and, in `Body::advance`, which `sincos`) the step uses.
    pub(crate) kernel: Kernel,
}

#[inline(always)]
pub(crate) fn wrap_pi(a: f64) -> f64 {
    if a > PI {
        a - 2.0 * PI
    } else if a <= -PI {
        a + 2.0 * PI
    } else {
        a
    }
}

impl SensorModel {
    pub(crate) fn new(cfg: &Config, table: Arc<IrTable>) -> SensorModel {
        SensorModel {
            ir_noise: cfg.ir_noise,
            al_range: cfg.al_range_cm,
            al_half: PI / (180.0 / cfg.al_half_field_deg),
            al_dnoise: cfg.al_distance_noise,
            al_bnoise: cfg.al_bearing_noise,
            ir_reach: 2.0 * BODY_RADIUS_CM + table.max_gap_cm(),
            inv_gap_step: 1.0 / table.gap_step_cm,
            bearing_scale: table.bearings as f64 / (2.0 * PI),
            kernel: cfg.kernel,
            table,
        }
    }

    /// Adds the table values for another robot at (dx, dy) from `me` into `ir`.
    /// Returns false (and adds nothing) when it is out of range.
    #[inline(always)]
    pub(crate) fn add_robot(&self, me: &Body, dx: f64, dy: f64, ir: &mut [f64; IR_COUNT]) -> bool {
        let d2 = dx * dx + dy * dy;
        if d2 > self.ir_reach * self.ir_reach {
            return false;
        }
        let lx = dx * me.cs + dy * me.sn;
        let ly = -dx * me.sn + dy * me.cs;
        self.add_table(d2, self.bearing(ly, lx), ir);
        true
    }

    /// Whether a robot at squared centre distance `d2` is within IR range.
    #[inline(always)]
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // `!(a < b)` on purpose: true for NaN, where `a >= b` is not
    pub(crate) fn in_ir_range(&self, d2: f64) -> bool {
        !(d2 > self.ir_reach * self.ir_reach)
    }

    /// atan2(y, x) of this model's kernel.
    #[inline(always)]
    pub(crate) fn bearing(&self, y: f64, x: f64) -> f64 {
        match self.kernel {
            Kernel::Scalar => y.atan2(x),
            Kernel::Batched | Kernel::BatchedF32 => vmath::atan2(y, x),
        }
    }

    /// Adds the table values for a robot in range at squared centre distance `d2` and
    /// bearing `bearing` (rad, relative to the heading) into `ir`.
    #[inline(always)]
    pub(crate) fn add_table(&self, d2: f64, bearing: f64, ir: &mut [f64; IR_COUNT]) {
        let t = &*self.table;
        let gap = (d2.sqrt() - 2.0 * BODY_RADIUS_CM).max(0.0);
        let mut fa = bearing * self.bearing_scale;
        if fa < 0.0 {
            fa += t.bearings as f64;
        }
        let mut ia = fa as usize;
        let wa = fa - ia as f64;
        if ia >= t.bearings {
            ia -= t.bearings;
        }
        let ia1 = if ia + 1 == t.bearings { 0 } else { ia + 1 };
        let fd = ((gap - t.gap0_cm) * self.inv_gap_step).max(0.0);
        let id = (fd as usize).min(t.gaps - 2);
        let wd = fd - id as f64;
        let (t00, t01) = (t.cell(id, ia), t.cell(id, ia1));
        let (t10, t11) = (t.cell(id + 1, ia), t.cell(id + 1, ia1));
        for s in 0..IR_COUNT {
            let lo = t00[s] + wa * (t01[s] - t00[s]);
            let hi = t10[s] + wa * (t11[s] - t10[s]);
            ir[s] += lo + wd * (hi - lo);
        }
    }

    /// IR readings after the sum over robots: clamp to 1, add noise, clamp to \[0,1\].
    #[inline(always)]
    pub(crate) fn finish_ir(&self, ir: &[f64; IR_COUNT], u: &[f64; DRAWS_PER_STEP], out: &mut [f64; SENSOR_COUNT]) {
        for s in 0..IR_COUNT {
            let mut v = if ir[s] < 1.0 { ir[s] } else { 1.0 };
            v += -self.ir_noise + (2.0 * self.ir_noise) * u[s];
            v = if v > 0.0 { v } else { 0.0 };
            out[s] = if v < 1.0 { v } else { 1.0 };
        }
    }

    /// AL0 (left, +90°) and AL1 (right, −90°): 1 if the noisy light lies in the 60° field
    /// and within range. One (distance, bearing) draw pair shared by both.
    ///
    /// The readings are 0/1, so the exact bearing is needed only near a field's edge:
    /// the fields are tested at both ends of a bracket around a cheap `atan2`, and libm's
    /// `atan2` is called only when the two disagree (a few steps in 10⁴). The result is
    /// always what the exact bearing gives (`ambient_exact` in the tests).
    #[inline(always)]
    pub(crate) fn ambient(&self, me: &Body, light: (f64, f64), u8: f64, u9: f64) -> (f64, f64) {
        let (dx, dy) = (light.0 - me.x, light.1 - me.y);
        let lx = dx * me.cs + dy * me.sn;
        let ly = -dx * me.sn + dy * me.cs;
        let d = (dx * dx + dy * dy).sqrt();
        let dn = d * (1.0 + (-self.al_dnoise + (2.0 * self.al_dnoise) * u8));
        if dn > self.al_range || dn.is_nan() {
            return (0.0, 0.0);
        }
        let noise = (-self.al_bnoise + (2.0 * self.al_bnoise) * u9) * PI;
        let fields = |bear: f64| {
            let bn = bear + noise;
            (wrap_pi(bn - 0.5 * PI).abs() <= self.al_half, wrap_pi(bn + 0.5 * PI).abs() <= self.al_half)
        };
        // Both ends agreeing means every bearing between them, the exact one included, gives
        // that answer — and so does the Batched kernel's `vmath::atan2`, within 4 ulp of
        // the exact one; the kernel's own `atan2` decides the rest.
        let bracket = atan2_approx(ly, lx).map(|a| (fields(a - BEARING_MARGIN), fields(a + BEARING_MARGIN)));
        let (l, r) = match bracket {
            Some((lo, hi)) if lo == hi => lo,
            _ => fields(self.bearing(ly, lx)),
        };
        (l as u8 as f64, r as u8 as f64)
    }

    /// `ambient` as the SPEC words it, with libm's `atan2` every time: the reference the
    /// tests hold `ambient` to.
    #[cfg(test)]
    pub(crate) fn ambient_exact(&self, me: &Body, light: (f64, f64), u8: f64, u9: f64) -> (f64, f64) {
        let (dx, dy) = (light.0 - me.x, light.1 - me.y);
        let lx = dx * me.cs + dy * me.sn;
        let ly = -dx * me.sn + dy * me.cs;
        let d = (dx * dx + dy * dy).sqrt();
        let bear = ly.atan2(lx);
        let dn = d * (1.0 + (-self.al_dnoise + (2.0 * self.al_dnoise) * u8));
        let bn = bear + (-self.al_bnoise + (2.0 * self.al_bnoise) * u9) * PI;
        let inr = dn <= self.al_range;
        let l = inr && wrap_pi(bn - 0.5 * PI).abs() <= self.al_half;
        let r = inr && wrap_pi(bn + 0.5 * PI).abs() <= self.al_half;
        (l as u8 as f64, r as u8 as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::robot::Pose;
    fn model() -> SensorModel {
        SensorModel::new(&Config { kernel: Kernel::Scalar, ..Config::default() }, IrTable::generated())
    }
    /// No noise: u = 0.5 gives zero offsets.
    fn al_at(bearing_deg: f64, dist: f64) -> (f64, f64) {
        let me = Body::new(Pose::default());
        let b = bearing_deg.to_radians();
        model().ambient(&me, (dist * b.cos(), dist * b.sin()), 0.5, 0.5)
    }
    #[test]
    fn ambient_field_edges() {
        // Left sensor axis at +90°: 29° off axis inside, 31° outside.
        assert_eq!(al_at(90.0 + 29.0, 60.0), (1.0, 0.0));
        assert_eq!(al_at(90.0 - 29.0, 60.0), (1.0, 0.0));
        assert_eq!(al_at(90.0 + 31.0, 60.0), (0.0, 0.0));
        assert_eq!(al_at(90.0 - 31.0, 60.0), (0.0, 0.0));
        assert_eq!(al_at(-90.0 + 29.0, 60.0), (0.0, 1.0));
        assert_eq!(al_at(-90.0 - 31.0, 60.0), (0.0, 0.0));
        // Range: 149 cm inside, 151 cm outside.
        assert_eq!(al_at(90.0, 149.0), (1.0, 0.0));
        assert_eq!(al_at(90.0, 151.0), (0.0, 0.0));
        // Straight ahead: neither.
        assert_eq!(al_at(0.0, 60.0), (0.0, 0.0));
    }
    #[test]
    fn ir_noise_is_bounded_and_clamped() {
        let m = model();
        let mut out = [0.0; SENSOR_COUNT];
        let mut u = [0.0; DRAWS_PER_STEP];
        m.finish_ir(&[0.0; 8], &u, &mut out);
        assert!(out[..8].iter().all(|&v| v == 0.0), "clamped at 0");
        u = [1.0; DRAWS_PER_STEP];
        m.finish_ir(&[2.0; 8], &u, &mut out);
        assert!(out[..8].iter().all(|&v| v == 1.0), "sum clamped at 1 then noise clamped");
        u = [0.75; DRAWS_PER_STEP];
        m.finish_ir(&[0.5; 8], &u, &mut out);
        assert!(out[..8].iter().all(|&v| (v - 0.6).abs() < 1e-12), "+0.1 at u=0.75");
    }
    #[test]
    fn ir_sees_only_within_range() {
        let m = model();
        let me = Body::new(Pose::default());
        let mut ir = [0.0; 8];
        assert!(!m.add_robot(&me, 12.01, 0.0, &mut ir));
        assert!(m.add_robot(&me, 7.0, 0.0, &mut ir));
        assert!(ir[0] > 0.9 && ir[7] > 0.9 && ir[3] == 0.0);
        let mut left = [0.0; 8];
        m.add_robot(&me, 0.0, 8.0, &mut left); // +90°: IR5 side
        assert!(left[5] > left[2], "{left:?}");
    }
    #[test]
    fn ambient_is_exactly_the_exact_reading() {
        use crate::rng::{stream, u01, Purpose};
        let m = model();
        let mut g = stream(3, Purpose::SingleTrial, &[]);
        let mut n_on = 0;
        let edges: Vec<f64> = [90.0 - 30.0, 90.0 + 30.0, -90.0 - 30.0, -90.0 + 30.0, 180.0, 0.0]
            .iter()
            .map(|d: &f64| d.to_radians())
            .collect();
        for i in 0..400_000 {
            let theta = 2.0 * PI * u01(&mut g) - PI;
            let me = Body::new(Pose { x: 100.0 * u01(&mut g) - 50.0, y: 100.0 * u01(&mut g) - 50.0, theta });
            // Half the lights at random, half within ±1e-3 rad of a field edge (noise
            // included), where only the exact bearing can decide.
            let (u8, u9) = (u01(&mut g), u01(&mut g));
            let dist = 160.0 * u01(&mut g);
            let b = if i % 2 == 0 {
                2.0 * PI * u01(&mut g) - PI
            } else {
                let noise = (-m.al_bnoise + 2.0 * m.al_bnoise * u9) * PI;
                edges[i % edges.len()] - noise + 2e-3 * (u01(&mut g) - 0.5) * 10f64.powi(-((i % 12) as i32))
            };
            let light = (me.x + dist * (theta + b).cos(), me.y + dist * (theta + b).sin());
            let fast = m.ambient(&me, light, u8, u9);
            assert_eq!(fast, m.ambient_exact(&me, light, u8, u9), "light {light:?} robot {me:?}");
            n_on += (fast.0 + fast.1) as u32;
        }
        assert!(n_on > 50_000, "the fields were hit {n_on} times");
        // The light on the robot: no bearing, the exact path decides.
        let me = Body::new(Pose::default());
        assert_eq!(m.ambient(&me, (0.0, 0.0), 0.5, 0.5), m.ambient_exact(&me, (0.0, 0.0), 0.5, 0.5));
    }
}
