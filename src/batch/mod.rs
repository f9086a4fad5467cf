//! The batched kernel: many trials advanced together, one per SIMD lane, with the same
//! bits as the one-trial kernel (`task::Trial`). `lanes` is the structure-of-arrays
//! world step, `rng` the per-lane noise streams, `lives` the scheduler that keeps the
//! lanes busy with sequences of individual trials; `phase1` and the batteries use it.
pub mod lanes;
pub mod lives;
pub mod phase1;
pub mod phase2;
pub mod rng;

/// Trials per batch: 8 f64 lanes (one AVX-512 register, two AVX2 ones).
pub const LANES: usize = 8;

/// One f64 per lane.
pub type F = [f64; LANES];
