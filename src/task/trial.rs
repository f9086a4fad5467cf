//! `Trial`: the one simulation code path. A world, one controller state per robot
//! (clones share parameters), a sensor-noise stream and the tone. Evolution, recorded
//! traces, the batteries, the TUI and the W1 benchmark all step this type.

use crate::brain::{CtrnnParams, CtrnnState};
use crate::rng::{u01, Rng};
use crate::sim::sensors::{DRAWS_PER_STEP, SENSOR_COUNT};
use crate::sim::world::{World, MAX_ROBOTS};

#[derive(Clone, Debug)]
pub struct Trial {
    pub world: World,
    pub brains: [CtrnnState; MAX_ROBOTS],
    pub params: CtrnnParams,
    pub noise: Rng,
    pub dt: f64,
    /// Whether the tone sounds during the next step.
    pub tone: bool,
    /// World steps taken.
    pub steps: u32,
    /// The sensory inputs each robot read in the last step.
    pub inputs: [[f64; SENSOR_COUNT]; MAX_ROBOTS],
}

impl Trial {
    pub fn new(world: World, brains: [CtrnnState; MAX_ROBOTS], params: CtrnnParams, noise: Rng, dt: f64) -> Trial {
        Trial { world, brains, params, noise, dt, tone: false, steps: 0, inputs: [[0.0; SENSOR_COUNT]; MAX_ROBOTS] }
    }

    /// One world step (SPEC §2): every robot senses from the same snapshot (robot 0
    /// first, 10 noise draws each) → every controller integrates → every robot moves →
    /// contacts resolve. Returns this step's pair collisions.
    #[inline]
    pub fn step(&mut self) -> u32 {
        // The same code compiled twice: with AVX2 where the CPU has it (4-lane f64 SIMD
        // in the CTRNN and sensors), portable SSE2 otherwise. No FMA contraction either
        // way, so both give the same bits.
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked just above).
            return unsafe { self.step_avx2() };
        }
        self.step_portable()
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn step_avx2(&mut self) -> u32 {
        self.step_portable()
    }

    #[inline(always)]
    fn step_portable(&mut self) -> u32 {
        let n = self.world.n;
        for i in 0..n {
            let mut u = [0.0; DRAWS_PER_STEP];
            for v in u.iter_mut() {
                *v = u01(&mut self.noise);
            }
            self.world.sense_into(i, &u, self.tone, &mut self.inputs[i]);
        }
        for i in 0..n {
            self.brains[i].step(&self.params, &self.inputs[i]);
            let (ml, mr) = self.brains[i].motors();
            self.world.bodies[i].ml = ml;
            self.world.bodies[i].mr = mr;
        }
        self.steps += 1;
        self.world.advance(self.dt)
    }
}
