//! xoshiro256++ on every lane at once: one independent stream per lane, stored as
//! structure of arrays so a draw is a few vector instructions. Each lane's stream is the
//! same sequence as `rng::Rng` (rand_xoshiro) seeded with the same u64, so a lane draws
//! exactly what the one-trial kernel draws.

use super::{F, LANES};

/// The state of xoshiro256++ seeded from a u64 as `rand_xoshiro` seeds it: four
/// splitmix64 outputs (an all-zero state cannot come out of splitmix64's first four).
pub fn seed_state(seed: u64) -> [u64; 4] {
    let mut x = seed;
    let s = std::array::from_fn(|_| crate::rng::splitmix64(&mut x));
    debug_assert!(s != [0; 4]);
    s
}

/// One scalar xoshiro256++ step; returns the output and advances `s`.
#[inline(always)]
pub(crate) fn next(s: &mut [u64; 4]) -> u64 {
    let out = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
    let t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = s[3].rotate_left(45);
    out
}

/// u01 of one scalar stream (top 53 bits), as `rng::u01`.
#[inline(always)]
pub(crate) fn u01(s: &mut [u64; 4]) -> f64 {
    (next(s) >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
}

/// The state `d` steps ahead, as a 256×256 matrix over GF(2): the xoshiro256 state
/// update is linear, so `d` steps are one matrix product (256 column XORs at most)
/// instead of `d` steps. W1's trials share one stream, so a lane starting trial t jumps
/// over the draws of trials 0..t.
#[derive(Clone)]
pub(crate) struct Jump {
    cols: Vec<[u64; 4]>,
}

impl Jump {
    fn identity() -> Jump {
        Jump { cols: (0..256).map(unit).collect() }
    }

    /// The matrix of `d` steps.
    pub(crate) fn new(d: u64) -> Jump {
        let one = Jump { cols: (0..256).map(|c| step_linear(unit(c))).collect() };
        let (mut acc, mut pow, mut d) = (Jump::identity(), one, d);
        while d > 0 {
            if d & 1 == 1 {
                acc = acc.then(&pow);
            }
            pow = pow.then(&pow);
            d >>= 1;
        }
        acc
    }

    /// `self` after `other` (both are powers of one matrix, so the order is moot).
    fn then(&self, other: &Jump) -> Jump {
        Jump { cols: self.cols.iter().map(|c| other.apply(*c)).collect() }
    }

    /// The state `d` steps after `s`.
    pub(crate) fn apply(&self, s: [u64; 4]) -> [u64; 4] {
        let mut out = [0u64; 4];
        for (c, col) in self.cols.iter().enumerate() {
            if (s[c / 64] >> (c % 64)) & 1 == 1 {
                for k in 0..4 {
                    out[k] ^= col[k];
                }
            }
        }
        out
    }
}

fn unit(c: usize) -> [u64; 4] {
    let mut v = [0u64; 4];
    v[c / 64] = 1 << (c % 64);
    v
}

/// The state update of `next` without its output.
fn step_linear(mut s: [u64; 4]) -> [u64; 4] {
    next(&mut s);
    s
}

/// 2^−53: u01 is the top 53 bits of a draw times this.
const U01_SCALE: f64 = 1.0 / 9_007_199_254_740_992.0;
/// The exponent bits of 2^84 and of 2^52.
const EXP_HI: u64 = 0x4530_0000_0000_0000;
const EXP_LO: u64 = 0x4330_0000_0000_0000;

/// `x as f64` for x < 2^53 (exact), in plain integer and float operations that vectorise
/// on AVX2, which has no 64-bit integer conversion: the high and low 32 bits become the
/// mantissas of 2^84 + hi·2^32 and 2^52 + lo, and (2^84 + hi·2^32 − (2^84 + 2^52)) +
/// (2^52 + lo) = hi·2^32 + lo = x, each step exact.
#[inline(always)]
pub(crate) fn exact_f64(x: u64) -> f64 {
    let hi = f64::from_bits(EXP_HI | (x >> 32)) - f64::from_bits(EXP_HI | (1 << 20));
    hi + f64::from_bits(EXP_LO | (x & 0xffff_ffff))
}

/// One stream per lane.
#[derive(Clone, Debug, Default)]
pub struct LaneRng {
    s: [[u64; LANES]; 4],
}

impl LaneRng {
    /// Sets lane `l` to the state `s`.
    pub fn set(&mut self, l: usize, s: [u64; 4]) {
        for (k, v) in s.into_iter().enumerate() {
            self.s[k][l] = v;
        }
    }

    /// The state of lane `l`.
    pub fn get(&self, l: usize) -> [u64; 4] {
        std::array::from_fn(|k| self.s[k][l])
    }

    /// [`u01`](Self::u01) in AVX2 instructions, four lanes at a time: the same integer
    /// steps and the same exact conversion, so the same bits. (Left to itself, LLVM
    /// vectorises `u01` but for the rotation by 45, which it does lane by lane with eight
    /// extracts, `rol`s and inserts.)
    ///
    /// # Safety
    /// The CPU must support AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline]
    pub(crate) unsafe fn u01_avx2(&mut self) -> F {
        use std::arch::x86_64::*;
        const _: () = assert!(LANES.is_multiple_of(4));
        let mut out = [0.0; LANES];
        let (hi_bits, lo_bits) = (_mm256_set1_epi64x(EXP_HI as i64), _mm256_set1_epi64x(EXP_LO as i64));
        let (bias, scale) = (_mm256_set1_pd(f64::from_bits(EXP_HI | (1 << 20))), _mm256_set1_pd(U01_SCALE));
        let base = self.s.as_mut_ptr() as *mut u64;
        for c in (0..LANES).step_by(4) {
            // SAFETY: `s` is 4 rows of LANES ≥ c + 4 values, one after the other.
            let at = |k: usize| unsafe { base.add(k * LANES + c) as *mut __m256i };
            let (s0, s1, s2, s3) = unsafe {
                (
                    _mm256_loadu_si256(at(0)),
                    _mm256_loadu_si256(at(1)),
                    _mm256_loadu_si256(at(2)),
                    _mm256_loadu_si256(at(3)),
                )
            };
            let t0 = _mm256_add_epi64(s0, s3);
            let r = _mm256_add_epi64(_mm256_or_si256(_mm256_slli_epi64::<23>(t0), _mm256_srli_epi64::<41>(t0)), s0);
            let t = _mm256_slli_epi64::<17>(s1);
            let s2 = _mm256_xor_si256(s2, s0);
            let s3 = _mm256_xor_si256(s3, s1);
            let s1 = _mm256_xor_si256(s1, s2);
            let s0 = _mm256_xor_si256(s0, s3);
            let s2 = _mm256_xor_si256(s2, t);
            let s3 = _mm256_or_si256(_mm256_slli_epi64::<45>(s3), _mm256_srli_epi64::<19>(s3));
            unsafe {
                _mm256_storeu_si256(at(0), s0);
                _mm256_storeu_si256(at(1), s1);
                _mm256_storeu_si256(at(2), s2);
                _mm256_storeu_si256(at(3), s3);
            }
            // `exact_f64(r >> 11)`: the high half under 2^84's exponent, the low half
            // (the blend keeps x's low 32 bits) under 2^52's.
            let x = _mm256_srli_epi64::<11>(r);
            let hi = _mm256_castsi256_pd(_mm256_or_si256(_mm256_srli_epi64::<32>(x), hi_bits));
            let lo = _mm256_castsi256_pd(_mm256_blend_epi32::<0b1010_1010>(x, lo_bits));
            let v = _mm256_mul_pd(_mm256_add_pd(_mm256_sub_pd(hi, bias), lo), scale);
            // SAFETY: `out` holds LANES ≥ c + 4 values.
            unsafe { _mm256_storeu_pd(out.as_mut_ptr().add(c), v) };
        }
        out
    }

    /// One u01 draw on every lane.
    #[inline(always)]
    pub(crate) fn u01(&mut self) -> F {
        let s = &mut self.s;
        let mut out = [0.0; LANES];
        for l in 0..LANES {
            let r = s[0][l].wrapping_add(s[3][l]).rotate_left(23).wrapping_add(s[0][l]);
            let t = s[1][l] << 17;
            s[2][l] ^= s[0][l];
            s[3][l] ^= s[1][l];
            s[1][l] ^= s[2][l];
            s[0][l] ^= s[3][l];
            s[2][l] ^= t;
            s[3][l] = s[3][l].rotate_left(45);
            out[l] = exact_f64(r >> 11) * U01_SCALE;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{raw, stream, Purpose};
    use rand::RngCore;

    #[test]
    fn exact_f64_is_the_conversion() {
        let mut s = seed_state(5);
        let edges = [0, 1, (1 << 32) - 1, 1 << 32, (1 << 32) + 1, (1 << 52) - 1, 1 << 52, (1 << 53) - 1];
        for x in edges.into_iter().chain((0..1_000_000).map(|_| next(&mut s) >> 11)) {
            assert_eq!(exact_f64(x).to_bits(), (x as f64).to_bits(), "x = {x}");
        }
    }

    #[test]
    fn the_avx2_draw_is_the_draw() {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            let mut a = LaneRng::default();
            for l in 0..LANES {
                a.set(l, seed_state(100 + l as u64));
            }
            let mut b = a.clone();
            for _ in 0..100_000 {
                // SAFETY: the CPU has AVX2.
                let va = unsafe { a.u01_avx2() };
                assert_eq!(va.map(f64::to_bits), b.u01().map(f64::to_bits));
            }
            assert_eq!(a.s, b.s);
            return;
        }
        eprintln!("skipped: this CPU has no AVX2");
    }

    #[test]
    fn lanes_draw_what_the_scalar_streams_draw() {
        let keys: Vec<u64> = (0..LANES as u64).map(|l| crate::rng::key(9, Purpose::SensorNoise, &[l, 3])).collect();
        let mut lanes = LaneRng::default();
        for (l, &k) in keys.iter().enumerate() {
            lanes.set(l, seed_state(k));
        }
        let mut refs: Vec<_> = (0..LANES as u64).map(|l| stream(9, Purpose::SensorNoise, &[l, 3])).collect();
        for _ in 0..1000 {
            let v = lanes.u01();
            for (l, r) in refs.iter_mut().enumerate() {
                assert_eq!(v[l].to_bits(), crate::rng::u01(r).to_bits());
            }
        }
        let mut s = seed_state(2);
        let mut ahead = s;
        for _ in 0..12_345 {
            next(&mut ahead);
        }
        assert_eq!(Jump::new(12_345).apply(s), ahead, "a jump is that many steps");
        assert_eq!(Jump::new(0).apply(s), s);
        let mut r = raw(2);
        for _ in 0..100 {
            assert_eq!(next(&mut s), r.next_u64());
        }
    }
}
