//! Random streams keyed by what they are for — (seed, purpose, keys…) — never by
//! thread, so any result is the same bit for bit whatever the thread count.
//!
//! The generator is xoshiro256++ (rand_xoshiro, pinned), seeded from a u64 by filling
//! its state with four splitmix64 outputs; `u01` takes the top 53 bits. This is the
//! exact generator of the W1 workload (`bench/README.md`).

use rand::{RngCore, SeedableRng};
pub use rand_xoshiro::Xoshiro256PlusPlus as Rng;

/// What a stream is for. The discriminants are part of the saved-results format:
/// never renumber them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u64)]
pub enum Purpose {
    /// Generation-0 genomes of a phase-1 run.
    InitialPopulation = 1,
    /// Trial set-ups of one generation (shared by all genomes, C-13).
    Setups = 2,
    /// Sensor noise of one genome in one trial.
    SensorNoise = 3,
    /// Selection, crossover and mutation of one generation.
    Breeding = 4,
    /// Phase-2 generation 0: mutants of the seeding genome.
    SeedMutants = 5,
    /// Post-evaluation: set-up of one repetition.
    PostSetup = 6,
    /// Post-evaluation: sensor noise of one repetition.
    PostNoise = 7,
    /// A single recorded trial (`mimic trial`, the TUI).
    SingleTrial = 8,
    /// Per-run seed derived from a base seed and a run index.
    RunIndex = 9,
}

/// One splitmix64 step (Steele, Lea, Flood 2014).
#[inline]
pub(crate) fn splitmix64(x: &mut u64) -> u64 {
    *x = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *x;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// Hashes (seed, purpose, keys) into one u64, position-sensitive.
pub fn key(seed: u64, purpose: Purpose, keys: &[u64]) -> u64 {
    let mut h = seed;
    let mut out = splitmix64(&mut h) ^ (purpose as u64).wrapping_mul(0xd6e8_feb8_6659_fd93);
    for (i, &k) in keys.iter().enumerate() {
        let mut s = out ^ k.wrapping_add((i as u64 + 1).wrapping_mul(0x9e37_79b9_7f4a_7c15));
        out = splitmix64(&mut s);
    }
    out
}

/// The stream for (seed, purpose, keys).
pub fn stream(seed: u64, purpose: Purpose, keys: &[u64]) -> Rng {
    Rng::seed_from_u64(key(seed, purpose, keys))
}

/// The seed of run `index` of an array of runs with base seed `base`.
pub fn run_seed(base: u64, index: u64) -> u64 {
    key(base, Purpose::RunIndex, &[index])
}

/// A stream seeded directly (W1 uses seeds 1 and 2 as they are).
pub fn raw(seed: u64) -> Rng {
    Rng::seed_from_u64(seed)
}

/// Uniform in [0,1): top 53 bits.
#[inline(always)]
pub(crate) fn u01(r: &mut Rng) -> f64 {
    (r.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
}

/// U(a, b) = a + (b − a)·u01.
#[inline(always)]
pub fn uniform(r: &mut Rng, a: f64, b: f64) -> f64 {
    a + (b - a) * u01(r)
}

/// Uniform integer in lo..=hi (by multiplication; fine for the small ranges used here).
#[inline]
pub(crate) fn int_incl(r: &mut Rng, lo: u32, hi: u32) -> u32 {
    let n = (hi - lo + 1) as f64;
    lo + ((u01(r) * n) as u32).min(hi - lo)
}

/// Standard normal by Box–Muller (portable: only ln, sqrt, cos of glibc/Rust std).
#[inline]
pub(crate) fn normal(r: &mut Rng) -> f64 {
    let u1 = 1.0 - u01(r); // (0,1]
    let u2 = u01(r);
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    #[allow(clippy::excessive_precision)] // reference values typed as the reference printed them
    fn w1_gene_stream_matches_reference() {
        // bench/README.md: seed 1, gene[0] and gene[68].
        let mut r = raw(1);
        let g: Vec<f64> = (0..69).map(|_| u01(&mut r)).collect();
        assert_eq!(g[0], 0.81161215888188476);
        assert_eq!(g[68], 0.16355033714890932);
    }
    #[test]
    fn keys_separate_streams() {
        let a = key(7, Purpose::SensorNoise, &[1, 2]);
        assert_ne!(a, key(7, Purpose::SensorNoise, &[2, 1]));
        assert_ne!(a, key(7, Purpose::Setups, &[1, 2]));
        assert_ne!(a, key(8, Purpose::SensorNoise, &[1, 2]));
        assert_eq!(a, key(7, Purpose::SensorNoise, &[1, 2]));
    }
    #[test]
    fn int_incl_covers_range() {
        let mut r = raw(3);
        let mut seen = [0u32; 11];
        for _ in 0..11000 {
            seen[(int_incl(&mut r, 30, 40) - 30) as usize] += 1;
        }
        assert!(seen.iter().all(|&c| c > 800 && c < 1200), "{seen:?}");
    }
}
