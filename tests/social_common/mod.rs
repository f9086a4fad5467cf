//! Hand-built controllers for the phase-2 and battery tests (SPEC §4 parameters set
//! directly, every rate dt/τ = 1 so a neuron follows its input in one step).
#![allow(dead_code)] // each test file uses part of it

use mimic::brain::ctrnn::MOTOR_LANE;
use mimic::brain::{CtrnnParams, CtrnnState};

const IR_LEFT: usize = 5; // +90°
const IR_RIGHT: usize = 2; // −90°
const SOUND: usize = 10;

pub fn sigma(x: f64) -> f64 {
    1.0 / (1.0 + (-x).exp())
}

/// All weights 0: motor potentials stay 0, so m = 2000·σ(0) − 1000 = 0 — never moves.
pub fn still() -> CtrnnParams {
    CtrnnParams {
        rate: [1.0; 16],
        bias: [-4.0, -4.0, -4.0, -4.0, -4.0, -4.0, -4.0, -4.0, -4.0, -4.0, -4.0, -5.0, -5.0, -5.0, 0.0, 0.0],
        gain: 1.0,
        w_sens: [[0.0; 4]; 11],
        w_inter: [[0.0; 8]; 3],
    }
}

/// Weight from neuron j (sensory or inter) to inter-neuron 11+i.
fn set_in(p: &mut CtrnnParams, j: usize, i: usize, w: f64) {
    if j < 11 {
        p.w_sens[j][i] = w;
    } else {
        p.w_inter[j - 11][i] = w;
    }
}

/// Weight from inter-neuron 11+j to both motors.
fn set_out(p: &mut CtrnnParams, j: usize, w: f64) {
    p.w_inter[j][MOTOR_LANE] = w;
    p.w_inter[j][MOTOR_LANE + 1] = w;
}

/// Inter-neuron 11 drives both wheels backward (w = −10) when it fires; otherwise the
/// robot creeps (m ≈ −35 steps/s, < 0.5 cm/s).
fn backward_on_11() -> CtrnnParams {
    let mut p = still();
    p.gain = 13.0;
    set_out(&mut p, 0, -10.0);
    p
}

/// Inter-neuron 12 has no inputs and bias +5: a constant rate σ(5), used to cancel
/// inter-neuron 11's resting rate at the motors.
fn constant_12(p: &mut CtrnnParams) {
    p.bias[12] = 5.0;
}

/// A bistable latch (self-weight 8, bias −5) switched on by the tone, blind to other
/// robots: once on, it backs away in a straight line forever; off, it stands still (its
/// resting rate is cancelled at the motors through neuron 12). A learner reset to
/// y = 0 never follows anyone.
pub fn latch() -> CtrnnParams {
    let mut p = backward_on_11();
    set_in(&mut p, 11, 0, 8.0);
    set_in(&mut p, SOUND, 0, 8.0);
    constant_12(&mut p);
    // Resting point of neuron 11 with the tone off (sound neuron at σ(−4)).
    let tone_off = 8.0 * sigma(p.bias[SOUND]);
    let mut y = 0.0;
    for _ in 0..200 {
        y = tone_off + 8.0 * sigma(y + p.bias[11]);
    }
    let c = 10.0 * sigma(y + p.bias[11]) / sigma(5.0);
    set_out(&mut p, 1, c);
    p
}

/// The latch's "on" state (as a trained antiphototaxis demonstrator would carry it).
pub fn latched(p: &CtrnnParams) -> CtrnnState {
    let mut s = CtrnnState::reset(p);
    s.y[11] = 7.25;
    for i in 0..16 {
        s.rate[i] = sigma(s.y[i] + p.bias[i]);
    }
    s
}

/// Inter-neuron 11 fires only while a side IR sensor sees a robot (no self-excitation):
/// two of these side by side back away together; alone it stops — it follows, then
/// forgets.
pub fn follower() -> CtrnnParams {
    let mut p = backward_on_11();
    constant_12(&mut p);
    for ir in [1, IR_RIGHT, 3, 4, IR_LEFT, 6] {
        set_in(&mut p, ir, 0, 8.0);
    }
    // Inhibition from the constant neuron: IR noise alone (≤ 0.2) does not fire 11.
    set_in(&mut p, 12, 0, -4.0);
    p
}
