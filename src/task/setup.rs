//! Trial set-ups: where the robots start, their headings, the light, the tone length.
//! Drawn from set-up streams only, so all genomes of a generation can share them (C-13).

use crate::config::Config;
use crate::rng::{int_incl, uniform, Rng};
use crate::sim::robot::{Pose, BODY_RADIUS_CM};
use crate::sim::world::MAX_ROBOTS;
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// Where a trial's robots and light start (SPEC §7), drawn from a set-up stream.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrialSetup {
    /// Robots in the trial (1 to 3).
    pub n: usize,
    /// The robots' start poses (the first `n` are used).
    pub poses: [Pose; MAX_ROBOTS],
    /// The light's position (x, y), cm.
    pub light: (f64, f64),
    /// Initial light distance of the robot (or group centroid), cm.
    pub d0: f64,
    /// Tone length in steps, used if the trial is a tone trial.
    pub tone_len: u32,
}

impl TrialSetup {
    pub(crate) fn poses(&self) -> &[Pose] {
        &self.poses[..self.n]
    }
}

/// SPEC §7: `n` robots around the origin with every pair's body gap below
/// `group_gap_max_cm` (two: side by side on a random axis; three: an equilateral
/// triangle of random orientation), random headings, the light at d0 ∈ U\[55,65\] from the
/// centroid at a uniformly random bearing, and a tone length U{30..40}.
pub fn individual(cfg: &Config, n: usize, rng: &mut Rng) -> TrialSetup {
    let mut poses = [Pose::default(); MAX_ROBOTS];
    let gap = uniform(rng, 0.0, cfg.group_gap_max_cm);
    let axis = uniform(rng, 0.0, TAU);
    let side = 2.0 * BODY_RADIUS_CM + gap;
    match n {
        1 => {}
        2 => {
            for (i, p) in poses.iter_mut().take(2).enumerate() {
                let s = if i == 0 { -0.5 } else { 0.5 };
                p.x = s * side * axis.cos();
                p.y = s * side * axis.sin();
            }
        }
        3 => {
            let rho = side / 3f64.sqrt();
            for (i, p) in poses.iter_mut().take(3).enumerate() {
                let a = axis + i as f64 * (2.0 * PI / 3.0);
                p.x = rho * a.cos();
                p.y = rho * a.sin();
            }
        }
        _ => panic!("1 to 3 robots"),
    }
    for p in poses.iter_mut().take(n) {
        p.theta = uniform(rng, 0.0, TAU);
    }
    let d0 = uniform(rng, cfg.d0_min_cm, cfg.d0_max_cm);
    let psi = uniform(rng, 0.0, TAU);
    let tone_len = int_incl(rng, cfg.tone_len_min, cfg.tone_len_max);
    TrialSetup { n, poses, light: (d0 * psi.cos(), d0 * psi.sin()), d0, tone_len }
}

/// SPEC §9 (Table 1): one robot facing the light (`front`) or away from it, heading
/// ± U[−10°, 10°].
pub fn facing(cfg: &Config, front: bool, rng: &mut Rng) -> TrialSetup {
    let mut s = individual(cfg, 1, rng);
    let to_light = s.light.1.atan2(s.light.0);
    let noise = uniform(rng, -cfg.post_heading_noise_deg, cfg.post_heading_noise_deg).to_radians();
    s.poses[0].theta = to_light + if front { 0.0 } else { PI } + noise;
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::raw;
    #[test]
    fn groups_start_within_one_cm_around_the_light_distance() {
        let cfg = Config::default();
        let mut r = raw(5);
        for n in 1..=3 {
            for _ in 0..200 {
                let s = individual(&cfg, n, &mut r);
                let (cx, cy) = s.poses().iter().fold((0.0, 0.0), |a, p| (a.0 + p.x, a.1 + p.y));
                let (cx, cy) = (cx / n as f64, cy / n as f64);
                assert!(cx.abs() < 1e-9 && cy.abs() < 1e-9);
                let d = ((s.light.0 - cx).powi(2) + (s.light.1 - cy).powi(2)).sqrt();
                assert!((d - s.d0).abs() < 1e-9 && (55.0..=65.0).contains(&s.d0));
                assert!((30..=40).contains(&s.tone_len));
                for i in 0..n {
                    for j in i + 1..n {
                        let (a, b) = (s.poses[i], s.poses[j]);
                        let gap = ((a.x - b.x).powi(2) + (a.y - b.y).powi(2)).sqrt() - 7.0;
                        assert!((0.0..1.0).contains(&gap), "gap {gap}");
                    }
                }
            }
        }
    }
}
