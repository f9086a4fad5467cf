//! `Trial`: the one simulation code path. A world, one controller state per robot
//! (clones share parameters), a sensor-noise stream and the tone. Evolution, recorded
//! traces, the batteries, the TUI and the W1 benchmark all step this type.

use crate::brain::{CtrnnParams, CtrnnState};
use crate::rng::{u01, Rng};
use crate::sim::sensors::{DRAWS_PER_STEP, SENSOR_COUNT};
use crate::sim::world::{World, MAX_ROBOTS};

/// A world of robots under their CTRNNs, stepped one world step at a time: the common core of every
/// trial (individual, demo and copy).
#[derive(Clone, Debug)]
pub struct Trial {
    /// The robots, the light and the sensor model.
    pub world: World,
    /// Each robot's neuron state (the first `world.n` are used).
    pub brains: [CtrnnState; MAX_ROBOTS],
    pub(crate) params: CtrnnParams,
    /// The sensor and motor noise stream.
    pub noise: Rng,
    pub(crate) dt: f64,
    /// Whether the tone sounds during the next step.
    pub tone: bool,
    /// World steps taken.
    pub steps: u32,
    /// The sensory inputs each robot read in the last step.
    pub inputs: [[f64; SENSOR_COUNT]; MAX_ROBOTS],
}

impl Trial {
    /// A trial of `world` with the robots' neuron states `brains`, the controller `params` (shared
    /// by all robots), the noise stream `noise` and a step of `dt` seconds.
    pub fn new(world: World, brains: [CtrnnState; MAX_ROBOTS], params: CtrnnParams, noise: Rng, dt: f64) -> Trial {
        Trial { world, brains, params, noise, dt, tone: false, steps: 0, inputs: [[0.0; SENSOR_COUNT]; MAX_ROBOTS] }
    }

    /// One world step (SPEC §2): every robot senses from the same snapshot (robot 0
    /// first, 10 noise draws each) → every controller integrates → every robot moves →
    /// contacts resolve. Returns this step's pair collisions.
    #[inline]
    pub fn step(&mut self) -> u32 {
        // The same code compiled three times: with AVX2 and the 4-lane exp of
        // `brain::fastexp` where the CPU has AVX2+FMA and that exp matches this libm; with
        // AVX2 (4-lane f64 SIMD in the CTRNN and sensors) where it has AVX2; portable SSE2
        // otherwise. FMA is used only inside that exp (mirroring glibc's own); there is no
        // FMA contraction anywhere else, so all three give the same bits.
        #[cfg(target_arch = "x86_64")]
        {
            if crate::brain::fastexp::usable() {
                // SAFETY: `usable()` checked that the CPU supports AVX2 and FMA.
                return unsafe { self.step_avx2_fma() };
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2 (checked just above).
                return unsafe { self.step_avx2() };
            }
        }
        self.step_portable()
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn step_avx2_fma(&mut self) -> u32 {
        self.step_with(|b, p, input| unsafe { b.step_avx2_fma(p, input) })
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn step_avx2(&mut self) -> u32 {
        self.step_portable()
    }

    #[inline(always)]
    fn step_portable(&mut self) -> u32 {
        self.step_with(|b, p, input| b.step(p, input))
    }

    /// The step, with `brain_step` advancing one controller.
    #[inline(always)]
    fn step_with(&mut self, brain_step: impl Fn(&mut CtrnnState, &CtrnnParams, &[f64; SENSOR_COUNT])) -> u32 {
        let n = self.world.n;
        for i in 0..n {
            let mut u = [0.0; DRAWS_PER_STEP];
            for v in u.iter_mut() {
                *v = u01(&mut self.noise);
            }
            self.world.sense_into(i, &u, self.tone, &mut self.inputs[i]);
        }
        // `BatchedF32`: the f32 controller (whose σ needs no libm) in every variant.
        let f32_brain = self.world.sensors.kernel.f32_brain();
        for i in 0..n {
            if f32_brain {
                self.brains[i].step_f32(&self.params, &self.inputs[i]);
            } else {
                brain_step(&mut self.brains[i], &self.params, &self.inputs[i]);
            }
            let (ml, mr) = self.world.held[i].unwrap_or_else(|| self.brains[i].motors());
            self.world.bodies[i].ml = ml;
            self.world.bodies[i].mr = mr;
        }
        self.steps += 1;
        self.world.advance(self.dt)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bench::w1;
    use crate::rng::raw;
    use crate::sim::robot::{Body, Pose};
    use crate::Model;

    /// The three compiled variants of `step` end a crowded trial (3 robots, so sensing
    /// and collisions too) on the same bits, under every kernel.
    #[test]
    fn step_variants_agree() {
        use crate::config::Kernel;
        for kernel in [Kernel::Scalar, Kernel::Batched, Kernel::BatchedF32] {
            step_variants_agree_under(&Model::new(crate::Config { kernel, ..crate::Config::default() }).unwrap());
        }
    }

    fn step_variants_agree_under(model: &Model) {
        let params = w1::genome().decode(model.cfg.dt);
        let bodies =
            [(-3.75, 0.0, 0.3), (3.75, 0.0, 2.0), (0.0, 6.0, 4.0)].map(|(x, y, theta)| Body::new(Pose { x, y, theta }));
        let world = World::new(model.sensors.clone(), &bodies, (40.0, -30.0));
        let start = Trial::new(world, [CtrnnState::reset(&params); MAX_ROBOTS], params, raw(3), model.cfg.dt);
        let run = |step: &dyn Fn(&mut Trial) -> u32| {
            let mut t = start.clone();
            let mut coll = Vec::new();
            for s in 0..600 {
                t.tone = (300..335).contains(&s);
                coll.push(step(&mut t));
            }
            let bits: Vec<u64> = t.world.bodies[..3]
                .iter()
                .flat_map(|b| [b.x, b.y, b.theta])
                .chain(t.brains[..3].iter().flat_map(|b| b.y.into_iter().chain(b.rate)))
                .map(f64::to_bits)
                .collect();
            (coll, bits)
        };
        let portable = run(&|t| t.step_portable());
        assert_eq!(run(&|t| t.step()), portable);
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: AVX2 is available.
                assert_eq!(run(&|t| unsafe { t.step_avx2() }), portable);
            }
            if crate::brain::fastexp::usable() {
                // SAFETY: usable() checked AVX2 and FMA.
                assert_eq!(run(&|t| unsafe { t.step_avx2_fma() }), portable);
            } else {
                eprintln!("note: the AVX2+FMA variant is not used on this machine; not compared");
            }
        }
    }
}
