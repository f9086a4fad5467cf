//! σ(x) = 1/(1 + e^(−x)) in f32, for the `BatchedF32` kernel's controller
//! (docs/model.md, "Kernels"): one fixed sequence of IEEE single-precision operations,
//! written twice — once per value (`sigma32`, the lab, `mimic trial` and the portable
//! lanes) and once eight lanes at a time in AVX2 (`sigma32x8`) — so both give the same
//! bits on every input (tested below).
//!
//! The sequence: z = −x clamped to [−87, 88]; n = round-half-even(z·log2 e); the
//! Cody–Waite reduction f = z − n·ln2 with ln2 split in two (Cephes' `expf` constants,
//! both steps fused multiply-adds), so |f| ≤ ln2/2; e^f by its Taylor polynomial of
//! degree 6 in Horner form (fused, truncation error below 2·10^-7 relative); 2^n by
//! adding n to the exponent field; then 1/(1 + e) with one correctly rounded division.
//! The relative error of e^(−x) is a few ulp of f32 (≈ 10^-7), so σ is within about
//! 10^-7 of the f64 σ: far below the sensor noise (±0.05 on every IR reading) and the
//! rounding of the f32 state itself.

pub(crate) const LO: f32 = -87.0;
pub(crate) const HI: f32 = 88.0;
pub(crate) const LOG2E: f32 = std::f32::consts::LOG2_E;
pub(crate) const LN2_HI: f32 = 0.693_145_75; // 0x3f317200, 8 significant bits free for n·LN2_HI
pub(crate) const LN2_LO: f32 = 1.428_606_8e-6;
/// 1/k! for k = 6, 5, …, 0, the Horner order.
pub(crate) const C: [f32; 7] = [1.0 / 720.0, 1.0 / 120.0, 1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0];

/// σ(x) in f32.
#[inline(always)]
pub(crate) fn sigma32(x: f32) -> f32 {
    // `max`/`min` as the AVX2 `maxps`/`minps` compute them: the second operand when the
    // comparison fails (NaN included).
    let z = 0.0 - x;
    let z = if z > LO { z } else { LO };
    let z = if z < HI { z } else { HI };
    let n = (z * LOG2E).round_ties_even();
    let f = (-n).mul_add(LN2_HI, z);
    let f = (-n).mul_add(LN2_LO, f);
    let mut q = C[0];
    for &c in &C[1..] {
        q = q.mul_add(f, c);
    }
    let e = f32::from_bits(q.to_bits().wrapping_add(((n as i32) << 23) as u32));
    1.0 / (1.0 + e)
}

/// [`sigma32`] on eight lanes.
///
/// # Safety
/// Only inside a function with AVX2 and FMA enabled.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn sigma32x8(x: std::arch::x86_64::__m256) -> std::arch::x86_64::__m256 {
    use std::arch::x86_64::*;
    // SAFETY: the caller has AVX2 and FMA.
    unsafe {
        let z = _mm256_sub_ps(_mm256_setzero_ps(), x);
        let z = _mm256_max_ps(z, _mm256_set1_ps(LO));
        let z = _mm256_min_ps(z, _mm256_set1_ps(HI));
        let n = _mm256_round_ps(_mm256_mul_ps(z, _mm256_set1_ps(LOG2E)), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
        // fnmadd(a, b, c) = −(a·b) + c, one rounding: the scalar (−n)·ln2 + z exactly.
        let f = _mm256_fnmadd_ps(n, _mm256_set1_ps(LN2_HI), z);
        let f = _mm256_fnmadd_ps(n, _mm256_set1_ps(LN2_LO), f);
        let mut q = _mm256_set1_ps(C[0]);
        for &c in &C[1..] {
            q = _mm256_fmadd_ps(q, f, _mm256_set1_ps(c));
        }
        let scale = _mm256_slli_epi32(_mm256_cvtps_epi32(n), 23);
        let e = _mm256_castsi256_ps(_mm256_add_epi32(_mm256_castps_si256(q), scale));
        let one = _mm256_set1_ps(1.0);
        _mm256_div_ps(one, _mm256_add_ps(one, e))
    }
}

/// [`sigma32`] on sixteen lanes: [`sigma32x8`]'s operations, each in its AVX-512 form,
/// so every lane gets the same bits (`roundscale` with no fraction bits kept and
/// round-to-nearest is `round_ps`' round-half-even; `max`/`min` pass the second operand
/// on NaN as AVX2's do).
///
/// # Safety
/// Only inside a function with AVX-512F enabled.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) unsafe fn sigma32x16(x: std::arch::x86_64::__m512) -> std::arch::x86_64::__m512 {
    use std::arch::x86_64::*;
    // SAFETY: the caller has AVX-512F.
    unsafe {
        let z = _mm512_sub_ps(_mm512_setzero_ps(), x);
        let z = _mm512_max_ps(z, _mm512_set1_ps(LO));
        let z = _mm512_min_ps(z, _mm512_set1_ps(HI));
        let n = _mm512_roundscale_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(_mm512_mul_ps(
            z,
            _mm512_set1_ps(LOG2E),
        ));
        let f = _mm512_fnmadd_ps(n, _mm512_set1_ps(LN2_HI), z);
        let f = _mm512_fnmadd_ps(n, _mm512_set1_ps(LN2_LO), f);
        let mut q = _mm512_set1_ps(C[0]);
        for &c in &C[1..] {
            q = _mm512_fmadd_ps(q, f, _mm512_set1_ps(c));
        }
        let scale = _mm512_slli_epi32::<23>(_mm512_cvtps_epi32(n));
        let e = _mm512_castsi512_ps(_mm512_add_epi32(_mm512_castps_si512(q), scale));
        let one = _mm512_set1_ps(1.0);
        _mm512_div_ps(one, _mm512_add_ps(one, e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sigma32_is_close_to_the_f64_sigma() {
        // Over the whole range the controller meets, σ in f32 stays within 2·10^-7 of
        // the f64 σ (absolute; σ ≤ 1), and it saturates to 0 and 1 at the ends.
        let mut worst = 0.0f64;
        for k in -200_000..=200_000 {
            let x = k as f32 * 1e-4 * 5.0; // −100 … 100
            let want = crate::brain::ctrnn::sigma(x as f64);
            worst = worst.max((sigma32(x) as f64 - want).abs());
        }
        assert!(worst < 2e-7, "worst {worst}");
        assert_eq!(sigma32(0.0), 0.5);
        assert_eq!(sigma32(200.0), 1.0);
        assert!(sigma32(-200.0) < 1e-37);
        assert_eq!(sigma32(f32::INFINITY), 1.0);
        assert!(sigma32(f32::NEG_INFINITY) < 1e-37);
    }

    /// Every 97th f32 bit pattern (every 9,973rd in a debug build), `N` at a time, through
    /// `lanes`: each lane must be `sigma32` of its value, bit for bit.
    fn sweep<const N: usize>(lanes: impl Fn(&[f32; N]) -> [f32; N]) {
        let step = if cfg!(debug_assertions) { 9_973 } else { 97 };
        let mut bits = 0u64;
        while bits < 1 << 32 {
            let x: [f32; N] = std::array::from_fn(|l| f32::from_bits((bits + l as u64 * step) as u32));
            let got = lanes(&x);
            for l in 0..N {
                assert_eq!(got[l].to_bits(), sigma32(x[l]).to_bits(), "x = {:e} ({:#x})", x[l], x[l].to_bits());
            }
            bits += N as u64 * step;
        }
    }

    /// The eight-lane σ is the one-value σ, bit for bit: every 97th f32 bit pattern
    /// (44 million values, all exponents, both signs, NaN and infinities among them).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn sigma32x8_is_sigma32() {
        use std::arch::x86_64::*;
        if !(is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma")) {
            eprintln!("skipped: no AVX2+FMA");
            return;
        }
        #[target_feature(enable = "avx2,fma")]
        unsafe fn lanes(x: &[f32; 8]) -> [f32; 8] {
            let mut out = [0.0f32; 8];
            // SAFETY: AVX2 and FMA are enabled; both arrays hold 8 f32.
            unsafe { _mm256_storeu_ps(out.as_mut_ptr(), sigma32x8(_mm256_loadu_ps(x.as_ptr()))) };
            out
        }
        // SAFETY: the CPU has AVX2 and FMA (checked above).
        sweep(|x| unsafe { lanes(x) });
    }

    /// The sixteen-lane σ is the one-value σ, bit for bit, on the same bit patterns.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn sigma32x16_is_sigma32() {
        use std::arch::x86_64::*;
        if !is_x86_feature_detected!("avx512f") {
            eprintln!("skipped: no AVX-512F");
            return;
        }
        #[target_feature(enable = "avx512f")]
        unsafe fn lanes(x: &[f32; 16]) -> [f32; 16] {
            let mut out = [0.0f32; 16];
            // SAFETY: AVX-512F is enabled; both arrays hold 16 f32.
            unsafe { _mm512_storeu_ps(out.as_mut_ptr(), sigma32x16(_mm512_loadu_ps(x.as_ptr()))) };
            out
        }
        // SAFETY: the CPU has AVX-512F (checked above).
        sweep(|x| unsafe { lanes(x) });
    }
}
