//! A genome's controller as every export writes it (JSON, NPZ, C): the 16 neurons with
//! their roles, time constants, biases and gains, the weight matrix, which sensor feeds
//! which neuron and which neuron drives which wheel, the step and the precision. It is
//! computed from the genes by `brain::genome` (SPEC §5) under the genome's settings, so an
//! export says what mimic runs, in the model's terms (docs/model.md §3, §4; docs/export.md).

use crate::brain::ctrnn::{CtrnnParams, FIRST_INTER, FIRST_MOTOR, NEURONS, SENSORY};
use crate::brain::genome::{self, Genome};
use crate::config::Config;
use crate::sim::ir::{IR_ANGLES_DEG, IR_COUNT};
use crate::sim::robot::{CM_PER_MOTOR_STEP, MOTOR_MAX};

/// The controller's number type, from the kernel (`Kernel::f32_brain`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    /// `batched-f32`: every parameter, input and state rounded to the nearest f32, every
    /// operation in f32, σ by `brain::sigma32`.
    F32,
    /// `scalar` and `batched`: f64, σ(x) = 1/(1 + exp(−x)) with libm's `exp`.
    F64,
}

impl Precision {
    /// The precision the controller runs in under `cfg`'s kernel.
    pub fn of(cfg: &Config) -> Precision {
        if cfg.kernel.f32_brain() {
            Precision::F32
        } else {
            Precision::F64
        }
    }
    /// "f32" or "f64", as the exports name it.
    pub fn name(self) -> &'static str {
        match self {
            Precision::F32 => "f32",
            Precision::F64 => "f64",
        }
    }
    /// The C type the exported controller computes in.
    pub(crate) fn c_type(self) -> &'static str {
        match self {
            Precision::F32 => "float",
            Precision::F64 => "double",
        }
    }
}

/// A neuron's role (SPEC §4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Role {
    Sensory,
    Inter,
    Motor,
}

impl Role {
    pub(crate) fn of(i: usize) -> Role {
        if i < FIRST_INTER {
            Role::Sensory
        } else if i < FIRST_MOTOR {
            Role::Inter
        } else {
            Role::Motor
        }
    }
    pub(crate) fn name(self) -> &'static str {
        match self {
            Role::Sensory => "sensory",
            Role::Inter => "inter",
            Role::Motor => "motor",
        }
    }
}

/// The name of neuron `i`: its sensor (IR0…IR7, AL0, AL1, SS), inter0…inter2, or
/// motor_left, motor_right.
pub(crate) fn neuron_name(i: usize) -> String {
    match Role::of(i) {
        Role::Sensory => input_name(i).to_string(),
        Role::Inter => format!("inter{}", i - FIRST_INTER),
        Role::Motor => ["motor_left", "motor_right"][i - FIRST_MOTOR].to_string(),
    }
}

/// The name of sensory input `k` (0..11), as docs/model.md §3 and the trial CSV's
/// columns (in capitals) name it.
pub(crate) fn input_name(k: usize) -> &'static str {
    ["IR0", "IR1", "IR2", "IR3", "IR4", "IR5", "IR6", "IR7", "AL0", "AL1", "SS"][k]
}

/// What sensory input `k` reads and how it is scaled, in one sentence (the JSON's
/// `inputs[k].scaling` and the C header's comment block).
pub(crate) fn input_reading(k: usize, cfg: &Config) -> String {
    if k < IR_COUNT {
        format!(
            "IR proximity sensor at {:+} deg on the body (0 deg = forward, counter-clockwise positive): \
             the IR look-up table's value of the other robots within 5 cm surface to surface (Enki's e-puck \
             response, summed over robots and clamped to [0, 1]; 0 when none is near), plus uniform \
             noise U(-{n}, {n}), clamped to [0, 1]",
            IR_ANGLES_DEG[k],
            n = cfg.ir_noise
        )
    } else if k < SENSORY - 1 {
        let (side, axis) = if k == IR_COUNT { ("left", "+90") } else { ("right", "-90") };
        format!(
            "ambient light, {side}: 1 if the light is at most {} cm away and within +/-{} deg of {axis} deg \
             (its distance and bearing with noise), else 0",
            cfg.al_range_cm, cfg.al_half_field_deg
        )
    } else {
        "sound: 1 while the tone sounds, else 0 (no noise)".to_string()
    }
}

/// A genome's controller, decoded under its settings.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Controller {
    /// `Genome::decode(cfg.dt)`: what mimic steps (rates dt/τ, biases, gain, weights).
    pub(crate) params: CtrnnParams,
    pub(crate) genes: Vec<f64>,
    /// τ_i in seconds (`genome::tau` of the gene).
    pub(crate) tau: [f64; NEURONS],
    pub(crate) dt: f64,
    pub(crate) precision: Precision,
    pub(crate) kernel: &'static str,
}

impl Controller {
    pub(crate) fn new(genome: &Genome, cfg: &Config) -> Controller {
        let genes = genome.genes().to_vec();
        Controller {
            params: genome.decode(cfg.dt),
            tau: std::array::from_fn(|n| genome::tau(genes[genome::TAU + n])),
            genes,
            dt: cfg.dt,
            precision: Precision::of(cfg),
            kernel: cfg.kernel.name(),
        }
    }

    /// `W[i][j]`: the weight from neuron j (source) to neuron i (target); 0 where there is
    /// no connection (`connected`).
    pub(crate) fn weights(&self) -> [[f64; NEURONS]; NEURONS] {
        let mut w = [[0.0; NEURONS]; NEURONS];
        for (i, row) in w.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                if connected(i, j) {
                    *v = match Role::of(i) {
                        Role::Inter => self.params.w_in(j, i - FIRST_INTER),
                        _ => self.params.w_out(j - FIRST_INTER, i - FIRST_MOTOR),
                    };
                }
            }
        }
        w
    }

    /// The multiplier of each neuron's external input: g for the sensory neurons; 1 for
    /// inter and motor neurons, which have none.
    pub(crate) fn gain(&self) -> [f64; NEURONS] {
        std::array::from_fn(|i| if i < SENSORY { self.params.gain } else { 1.0 })
    }
}

/// Whether neuron j feeds neuron i (SPEC §4): sensory and inter → inter, inter → motor.
pub(crate) fn connected(i: usize, j: usize) -> bool {
    let from_inter = (FIRST_INTER..FIRST_MOTOR).contains(&j);
    match Role::of(i) {
        Role::Sensory => false,
        Role::Inter => j < FIRST_MOTOR,
        Role::Motor => from_inter,
    }
}

/// A wheel command of a motor neuron: m = `MOTOR_SCALE`·σ(y) + `MOTOR_OFFSET` steps/s.
pub(crate) const MOTOR_SCALE: f64 = 2.0 * MOTOR_MAX;
pub(crate) const MOTOR_OFFSET: f64 = -MOTOR_MAX;
/// cm/s of wheel rim per motor step/s (2π·2.05/1000).
pub(crate) const WHEEL_CM_PER_STEP: f64 = CM_PER_MOTOR_STEP;

/// The SPEC §5 decoding, one line per gene block: (first gene, count, meaning, mapping).
pub(crate) const DECODING: &[(usize, usize, &str, &str)] = &[
    (genome::SENS_TO_INTER, 33, "weight sensory j -> inter i, gene j*3 + (i-11)", "w = -8 + 16x"),
    (genome::INTER_TO_INTER, 9, "weight inter j -> inter i, gene 33 + (j-11)*3 + (i-11)", "w = -8 + 16x"),
    (genome::INTER_TO_MOTOR, 6, "weight inter j -> motor i, gene 42 + (j-11)*2 + (i-14)", "w = -10 + 20x"),
    (genome::TAU, 16, "time constant of neuron n, gene 48 + n", "tau = 10^(-1 + 2.6x) s; rate = dt/tau"),
    (genome::SENSORY_BIAS, 1, "bias shared by the 11 sensory neurons", "b = -4 + 2x"),
    (genome::INTER_BIAS, 3, "bias of inter-neuron 11 + k, gene 65 + k", "b = -5 + 10x"),
    (genome::GAIN, 1, "sensory gain g", "g = 1 + 12x"),
];

/// The Euler step, as the exports state it (docs/model.md §4).
pub(crate) const UPDATE: &str = "o_j = sigma(y_j + b_j) (motors: b = 0, C-4); each step, from the previous step's \
     rates: drive_i = gain_i * in_i (sensory i = 0..10) or sum over j = 0..15 in increasing order of W[i][j] * o_j \
     (inter, motor); y_i <- y_i + rate_i * (drive_i - y_i) with rate_i = dt/tau_i, all 16 at once; then all 16 \
     rates o = sigma(y + b); wheels m = 2000*o_14 - 1000 (left), 2000*o_15 - 1000 (right), steps/s";
/// σ, as the exports state it.
pub(crate) const ACTIVATION: &str = "sigma(x) = 1/(1 + exp(-x))";
/// The reset, as the exports state it.
pub(crate) const RESET: &str =
    "y = 0 for all 16 neurons at the start of a life (o = sigma(b)); state carries over between \
     the trials of a life";

#[cfg(test)]
mod tests {
    use super::*;

    /// The matrix holds the decoded weights where they are and zeros elsewhere, by hand
    /// for one weight of each block.
    #[test]
    fn weight_matrix_is_target_by_source() {
        let mut genes = vec![0.5; genome::GENES];
        genes[2 * 3 + 1] = 1.0; // sensory 2 → inter 12: +8
        genes[33 + 2 * 3] = 0.0; // inter 13 → inter 11: −8
        genes[42 + 2 + 1] = 1.0; // inter 12 → motor 15: +10
        let c = Controller::new(&Genome::new(genes).unwrap(), &Config::default());
        let w = c.weights();
        assert_eq!(w[12][2], 8.0);
        assert_eq!(w[11][13], -8.0);
        assert_eq!(w[15][12], 10.0);
        assert_eq!(w[2][12], 0.0, "no inter → sensory");
        assert_eq!(w[14][0], 0.0, "no sensory → motor");
        let links: usize = (0..NEURONS).map(|i| (0..NEURONS).filter(|&j| connected(i, j)).count()).sum();
        assert_eq!(links, 3 * 14 + 2 * 3, "42 + 6 weights, as the genome has");
        assert_eq!(DECODING.iter().map(|d| d.1).sum::<usize>(), genome::GENES);
        assert_eq!(neuron_name(10), "SS");
        assert_eq!(neuron_name(15), "motor_right");
    }
}
