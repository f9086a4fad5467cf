//! The batched kernel: many trials advanced together, one per SIMD lane, with the same
//! bits as the one-trial kernel (`task::Trial`). `lanes` is the structure-of-arrays
//! world step, `rng` the per-lane noise streams; two schedulers keep the lanes busy:
//! `lives` with sequences of individual trials (phase 1, phase 2's gate, Table 1) and
//! `episodes` with social-learning episodes (phase 2's demo/copy pairs, Table 2 and its
//! control, the demo-length sweep). `phase1` and `phase2` are the evaluations.
pub mod episodes;
pub mod lanes;
pub mod lives;
pub mod occupancy;
pub mod phase1;
pub mod phase2;
pub mod rng;

/// Trials per batch: 8 f64 lanes (one AVX-512 register, two AVX2 ones).
pub const LANES: usize = 8;

/// One f64 per lane.
pub(crate) type F = [f64; LANES];

/// One genome to evaluate: its decoded controller, its generation's set-ups (`S`: phase
/// 1's trial set-ups, phase 2's `task::phase2::Setups`) and the keys of its noise streams
/// (the seed, generation and index `task::phase1::evaluate` / `task::phase2::evaluate`
/// take).
pub struct Job<'a, S: ?Sized> {
    /// The genome's decoded controller.
    pub params: crate::brain::CtrnnParams,
    /// The set-ups its trials run (shared by all genomes of a generation).
    pub setups: &'a S,
    /// The run's seed: the noise streams' keys derive from it.
    pub seed: u64,
    /// The generation (0-based), in the noise streams' keys.
    pub generation: u64,
    /// The genome's index in its generation, in the noise streams' keys.
    pub index: u64,
}
