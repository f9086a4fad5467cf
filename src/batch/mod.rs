//! The batched kernel: many trials advanced together, one per SIMD lane, with the same
//! bits as the one-trial kernel (`task::Trial`). `lanes` is the structure-of-arrays
//! world step, `rng` the per-lane noise streams; two schedulers keep the lanes busy:
//! `lives` with sequences of individual trials (phase 1, phase 2's gate, Table 1) and
//! `episodes` with social-learning episodes (phase 2's demo/copy pairs, Table 2 and its
//! control, the demo-length sweep). `phase1` and `phase2` are the evaluations.
pub mod episodes;
pub mod lanes;
pub mod lives;
pub mod phase1;
pub mod phase2;
pub mod rng;

/// Trials per batch: 8 f64 lanes (one AVX-512 register, two AVX2 ones).
pub const LANES: usize = 8;

/// One f64 per lane.
pub type F = [f64; LANES];
