//! The controller: a 16-neuron CTRNN and the 69-gene genome that parameterises it.
pub mod ctrnn;
#[cfg(target_arch = "x86_64")]
pub mod fastexp;
pub mod genome;
pub mod real;
pub mod sigma32;

pub use ctrnn::{CtrnnParams, CtrnnState, NEURONS};
pub use genome::{Genome, GENES};
pub(crate) use real::Real;
