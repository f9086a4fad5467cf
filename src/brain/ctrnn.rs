//! The 16-neuron CTRNN of SPEC §4: neurons 0–10 sensory, 11–13 inter, 14–15 motor.
//! Forward Euler with all neurons updated from the previous step's states.

use super::Real;
use serde::{Deserialize, Serialize};

/// Neurons in a CTRNN: 11 sensory, 3 inter, 2 motor.
pub const NEURONS: usize = 16;
/// Sensory neurons (0–10).
pub const SENSORY: usize = 11;
/// Interneurons (11–13).
pub const INTER: usize = 3;
pub(crate) const FIRST_INTER: usize = 11;
pub(crate) const FIRST_MOTOR: usize = 14;

/// Lane of the first motor in an inter-neuron's weight row (lanes 0..3 feed the
/// inter-neurons, 3 is padding, 4..6 feed the motors, 6..8 padding).
pub const MOTOR_LANE: usize = 4;

/// Decoded parameters (see `genome.rs` for the mapping from genes).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CtrnnParams {
    /// dt/τ_i.
    pub rate: [f64; NEURONS],
    /// β_i; motors have none (C-4).
    pub bias: [f64; NEURONS],
    /// Sensory gain g.
    pub gain: f64,
    /// `w_sens[j][i]`: sensory j → inter 11+i (lane 3 is padding).
    pub w_sens: [[f64; 4]; SENSORY],
    /// `w_inter[j][lane]`: inter 11+j → inter 11+lane (lanes 0..3) and → motor
    /// 14+(lane−4) (lanes 4..6). Fixed-width rows let the compiler use SIMD; every
    /// lane's sum still runs over its sources in order, so results are bit-identical.
    pub w_inter: [[f64; 8]; INTER],
}

impl CtrnnParams {
    /// Weight from neuron j (0..14) to inter-neuron 11+i.
    pub(crate) fn w_in(&self, j: usize, i: usize) -> f64 {
        if j < SENSORY {
            self.w_sens[j][i]
        } else {
            self.w_inter[j - SENSORY][i]
        }
    }
    /// Weight from inter-neuron 11+j to motor 14+i.
    pub(crate) fn w_out(&self, j: usize, i: usize) -> f64 {
        self.w_inter[j][MOTOR_LANE + i]
    }
}

/// Cell potentials and the firing rates σ(y+β) of the current potentials.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CtrnnState {
    /// Cell potentials y, one per neuron.
    pub y: [f64; NEURONS],
    /// Firing rates σ(y + β), one per neuron.
    pub rate: [f64; NEURONS],
}

#[inline(always)]
pub(crate) fn sigma(x: f64) -> f64 {
    1.0 / (1.0 + (-x).exp())
}

impl CtrnnState {
    /// y = 0 (the start of a life).
    pub fn reset(p: &CtrnnParams) -> CtrnnState {
        let y = [0.0; NEURONS];
        let mut rate = [0.0; NEURONS];
        for i in 0..NEURONS {
            rate[i] = sigma(y[i] + p.bias[i]);
        }
        CtrnnState { y, rate }
    }

    /// One synchronous Euler step with sensory input `input` (11 values).
    #[inline(always)]
    pub(crate) fn step(&mut self, p: &CtrnnParams, input: &[f64; SENSORY]) {
        self.integrate::<f64>(p, input);
        for ((f, &y), &b) in self.rate.iter_mut().zip(self.y.iter()).zip(p.bias.iter()) {
            *f = sigma(y + b);
        }
    }

    /// `step` with the 16 σ evaluated 4 at a time by `fastexp::exp4`: the same bits.
    ///
    /// # Safety
    /// The CPU must support AVX2 and FMA, and `fastexp::usable()` must have said yes.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    pub(crate) unsafe fn step_avx2_fma(&mut self, p: &CtrnnParams, input: &[f64; SENSORY]) {
        use std::arch::x86_64::*;
        self.integrate::<f64>(p, input);
        let one = _mm256_set1_pd(1.0);
        for i in (0..NEURONS).step_by(4) {
            let x = _mm256_add_pd(_mm256_loadu_pd(self.y[i..].as_ptr()), _mm256_loadu_pd(p.bias[i..].as_ptr()));
            // σ(x) = 1/(1 + e^(−x)), the negation a sign flip like scalar `-x`.
            let e = super::fastexp::exp4(_mm256_xor_pd(x, _mm256_set1_pd(-0.0)));
            _mm256_storeu_pd(self.rate[i..].as_mut_ptr(), _mm256_div_pd(one, _mm256_add_pd(one, e)));
        }
    }

    /// `step` of the `BatchedF32` kernel (docs/model.md, "Kernels"): the same Euler step
    /// in f32 — parameters, state and input rounded to f32, the sums in the same order,
    /// σ by `sigma32` — with the state kept as the f64 values of its f32 results. The
    /// lanes of `batch::Lanes` compute exactly these operations.
    #[inline(always)]
    pub(crate) fn step_f32(&mut self, p: &CtrnnParams, input: &[f64; SENSORY]) {
        let y = self.integrate::<f32>(p, input);
        for ((f, &y), &b) in self.rate.iter_mut().zip(y.iter()).zip(p.bias.iter()) {
            *f = super::sigma32::sigma32(y + b as f32) as f64;
        }
    }

    /// The Euler update of the potentials `y` (everything in a step but the rates) in
    /// precision `T`: rates, parameters, input and potentials taken as `T` (`Real::of`,
    /// exact for a state that `T` wrote), every operation in `T`, the new potentials
    /// stored as `f64` (`Real::wide`) and returned in `T`. For `f64`, `of` and `wide`
    /// are the identity: the f64 step's operations, nothing else.
    #[inline(always)]
    fn integrate<T: Real>(&mut self, p: &CtrnnParams, input: &[f64; SENSORY]) -> [T; NEURONS] {
        let s: [T; NEURONS] = self.rate.map(T::of);
        let z = T::default();
        // Net inputs from the previous rates, summed in source order j = 0..13 (lane 3 of
        // `inter` and lanes 2, 3 of `motor` are padding, computed and never used).
        let mut inter = [z; 4];
        let mut motor = [z; 4];
        for (row, &sj) in p.w_sens.iter().zip(s.iter()) {
            for k in 0..4 {
                inter[k] += T::of(row[k]) * sj;
            }
        }
        for (row, &sj) in p.w_inter.iter().zip(s[FIRST_INTER..].iter()) {
            for k in 0..4 {
                inter[k] += T::of(row[k]) * sj;
                motor[k] += T::of(row[MOTOR_LANE + k]) * sj;
            }
        }
        // What each neuron relaxes toward: g·I for sensory, the net input otherwise;
        // then one 16-lane Euler update (the same operations per neuron, so the same bits).
        let gain = T::of(p.gain);
        let mut drive = [z; NEURONS];
        for (d, &x) in drive.iter_mut().zip(input.iter()) {
            *d = gain * T::of(x);
        }
        drive[FIRST_INTER..FIRST_MOTOR].copy_from_slice(&inter[..INTER]);
        drive[FIRST_MOTOR..].copy_from_slice(&motor[..2]);
        let mut out = [z; NEURONS];
        for (((o, y), &r), &d) in out.iter_mut().zip(self.y.iter_mut()).zip(p.rate.iter()).zip(drive.iter()) {
            let mut v = T::of(*y);
            v += T::of(r) * (d - v);
            *y = v.wide();
            *o = v;
        }
        out
    }

    /// Motor commands (steps/s): m = 2000·σ(y) − 1000.
    #[inline(always)]
    pub(crate) fn motors(&self) -> (f64, f64) {
        (2000.0 * self.rate[FIRST_MOTOR] - 1000.0, 2000.0 * self.rate[FIRST_MOTOR + 1] - 1000.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    /// A hand case: every weight 1, rate 0.5, biases 0, gain 2.
    fn params() -> CtrnnParams {
        CtrnnParams {
            rate: [0.5; NEURONS],
            bias: [0.0; NEURONS],
            gain: 2.0,
            w_sens: [[1.0, 1.0, 1.0, 0.0]; SENSORY],
            w_inter: [[1.0, 1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0]; INTER],
        }
    }
    #[test]
    fn reset_state_fires_at_half() {
        let s = CtrnnState::reset(&params());
        assert!(s.y.iter().all(|&y| y == 0.0));
        assert!(s.rate.iter().all(|&r| r == 0.5));
        assert_eq!(s.motors(), (0.0, 0.0));
    }
    #[test]
    fn one_euler_step_by_hand() {
        let p = params();
        let mut s = CtrnnState::reset(&p);
        let mut input = [0.0; SENSORY];
        input[0] = 1.0;
        s.step(&p, &input);
        // Sensory 0: y = 0 + 0.5·(2·1 − 0) = 1; other sensory stay 0.
        assert_eq!(s.y[0], 1.0);
        assert_eq!(s.y[1], 0.0);
        // Inter: net = 14 sources × 1 × σ(0) = 7 → y = 0.5·7 = 3.5 (previous rates).
        assert_eq!(s.y[11], 3.5);
        // Motor: net = 3 inter × σ(0) = 1.5 → y = 0.75.
        assert_eq!(s.y[14], 0.75);
        assert!((s.rate[14] - 1.0 / (1.0 + (-0.75f64).exp())).abs() < 1e-15);
        let (ml, mr) = s.motors();
        assert!((ml - (2000.0 * s.rate[14] - 1000.0)).abs() < 1e-12 && ml == mr);
        assert!(ml > 0.0);
    }

    /// `step_avx2_fma` gives the bits of `step`, over random genomes, inputs and states
    /// (potentials up to ±1000, so σ's argument also leaves exp's fast path).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn fast_exp_step_matches_step() {
        use crate::brain::Genome;
        use crate::rng::{raw, u01, uniform};
        if !crate::brain::fastexp::usable() {
            eprintln!("skipped: no AVX2+FMA (or the vector exp does not match this libm)");
            return;
        }
        let mut r = raw(7);
        for g in 0..200 {
            let p = Genome::new((0..crate::brain::GENES).map(|_| u01(&mut r)).collect()).unwrap().decode(0.1);
            let mut a = CtrnnState::reset(&p);
            let span = [1.0, 30.0, 1000.0][g % 3];
            for y in a.y.iter_mut() {
                *y = uniform(&mut r, -span, span);
            }
            let mut b = a;
            for _ in 0..100 {
                let input: [f64; SENSORY] = std::array::from_fn(|_| uniform(&mut r, -0.5, 1.5));
                a.step(&p, &input);
                // SAFETY: usable() checked AVX2 and FMA.
                unsafe { b.step_avx2_fma(&p, &input) };
                for i in 0..NEURONS {
                    assert_eq!(a.y[i].to_bits(), b.y[i].to_bits(), "genome {g} y[{i}]");
                    assert_eq!(a.rate[i].to_bits(), b.rate[i].to_bits(), "genome {g} rate[{i}] of y {}", a.y[i]);
                }
            }
        }
    }
}
