//! The 16-neuron CTRNN of SPEC §4: neurons 0–10 sensory, 11–13 inter, 14–15 motor.
//! Forward Euler with all neurons updated from the previous step's states.

use serde::{Deserialize, Serialize};

pub const NEURONS: usize = 16;
pub const SENSORY: usize = 11;
pub const INTER: usize = 3;
pub const FIRST_INTER: usize = 11;
pub const FIRST_MOTOR: usize = 14;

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
    pub fn w_in(&self, j: usize, i: usize) -> f64 {
        if j < SENSORY {
            self.w_sens[j][i]
        } else {
            self.w_inter[j - SENSORY][i]
        }
    }
    /// Weight from inter-neuron 11+j to motor 14+i.
    pub fn w_out(&self, j: usize, i: usize) -> f64 {
        self.w_inter[j][MOTOR_LANE + i]
    }
    pub fn set_w_in(&mut self, j: usize, i: usize, w: f64) {
        if j < SENSORY {
            self.w_sens[j][i] = w;
        } else {
            self.w_inter[j - SENSORY][i] = w;
        }
    }
    pub fn set_w_out(&mut self, j: usize, i: usize, w: f64) {
        self.w_inter[j][MOTOR_LANE + i] = w;
    }
}

/// Cell potentials and the firing rates σ(y+β) of the current potentials.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CtrnnState {
    pub y: [f64; NEURONS],
    pub rate: [f64; NEURONS],
}

#[inline(always)]
pub fn sigma(x: f64) -> f64 {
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
    pub fn step(&mut self, p: &CtrnnParams, input: &[f64; SENSORY]) {
        let s = self.rate;
        // Net inputs from the previous rates, summed in source order j = 0..13.
        let mut inter = [0.0; 4];
        let mut motor = [0.0; 4];
        for (row, &sj) in p.w_sens.iter().zip(s.iter()) {
            for k in 0..4 {
                inter[k] += row[k] * sj;
            }
        }
        for (row, &sj) in p.w_inter.iter().zip(s[FIRST_INTER..].iter()) {
            for k in 0..4 {
                inter[k] += row[k] * sj;
                motor[k] += row[MOTOR_LANE + k] * sj;
            }
        }
        // What each neuron relaxes toward: g·I for sensory, the net input otherwise;
        // then one 16-lane Euler update (the same operations per neuron, so the same bits).
        let mut drive = [0.0; NEURONS];
        for (d, &x) in drive.iter_mut().zip(input.iter()) {
            *d = p.gain * x;
        }
        drive[FIRST_INTER..FIRST_MOTOR].copy_from_slice(&inter[..INTER]);
        drive[FIRST_MOTOR..].copy_from_slice(&motor[..2]);
        for ((y, &r), &d) in self.y.iter_mut().zip(p.rate.iter()).zip(drive.iter()) {
            *y += r * (d - *y);
        }
        for ((f, &y), &b) in self.rate.iter_mut().zip(self.y.iter()).zip(p.bias.iter()) {
            *f = sigma(y + b);
        }
    }

    /// Motor commands (steps/s): m = 2000·σ(y) − 1000.
    #[inline(always)]
    pub fn motors(&self) -> (f64, f64) {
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
}
