//! A 4-lane AVX2+FMA `exp` that returns exactly the bits of glibc's `exp` on the
//! machines mimic runs on (glibc 2.36 on x86_64 with AVX2+FMA, where the ifunc picks
//! `__exp_fma`).
//!
//! glibc's `exp` (sysdeps/ieee754/dbl-64/e_exp.c, Szabolcs Nagy's algorithm with a
//! 128-entry table) is a fixed sequence of IEEE operations: write x = k·ln2/128 + r,
//! look up 2^(k/128) as a scale plus a small correction `tail`, evaluate a degree-5
//! polynomial in r and multiply back. Every one of those operations is correctly
//! rounded, so doing the *same* operations in the *same* order on 4 lanes gives the
//! same bits. "Same operations" includes which multiply-adds GCC fused: `__exp_fma` is
//! compiled with -mfma, and this file mirrors its disassembly (libm.so.6 of Debian
//! 12's libc6 2.36-9+deb12u14), not the C source:
//!
//! ```text
//! kd   = fma(x, InvLn2N, Shift)          ki = bits(kd)        kd = kd - Shift
//! r    = fma(kd, NegLn2hiN, x)           r  = fma(kd, NegLn2loN, r)
//! tail = T[2·(ki%128)]                   sbits = T[2·(ki%128)+1] + (ki << 45)
//! r2   = r·r    p23 = fma(r, C3, C2)     p45 = fma(r, C5, C4)
//! tmp  = fma(p23, r2, tail + r)          tmp = fma(r2·r2, p45, tmp)
//! exp  = fma(scale, tmp, scale)          (scale = double with bits sbits)
//! ```
//!
//! The constants and the table below were read from that libm's `__exp_data` (and agree
//! with glibc's e_exp_data.c). glibc takes this path only for 2^-54 ≤ |x| < 512; every
//! other lane (tiny, huge, ±inf, NaN, and the near-overflow/underflow scaling of
//! `specialcase`) is recomputed with the scalar `f64::exp`, so those stay right too.
//!
//! The bit-for-bit claim is tested against `f64::exp` (tests below), and `usable()`
//! re-checks it at run time on the running libm before mimic relies on it: a different
//! libm (another glibc version, or the non-FMA variant) would make the scalar and the
//! vector paths disagree, so then the vector path is simply not used.

use std::arch::x86_64::*;
use std::sync::OnceLock;

const INV_LN2_N: f64 = f64::from_bits(0x40671547652b82fe); // 128/ln2
const NEG_LN2_HI_N: f64 = f64::from_bits(0xbf762e42fefa0000); // -ln2/128, high part
const NEG_LN2_LO_N: f64 = f64::from_bits(0xbd0cf79abc9e3b3a); // -ln2/128, low part
const SHIFT: f64 = f64::from_bits(0x4338000000000000); // 0x1.8p52: rounds kd to an integer
const C2: f64 = f64::from_bits(0x3fdffffffffffdbd);
const C3: f64 = f64::from_bits(0x3fc555555555543c);
const C4: f64 = f64::from_bits(0x3fa55555cf172b91);
const C5: f64 = f64::from_bits(0x3f81111167a4d017);
/// glibc's fast path is 2^-54 ≤ |x| < 512 (top 12 bits of |x| in 0x3c9..=0x407).
const FAST_MIN: f64 = f64::from_bits(0x3c90000000000000);
const FAST_END: f64 = 512.0;

/// `tab[2k]` = bits of the correction T[k], `tab[2k+1]` = bits of 2^(k/128) − (k << 45).
#[rustfmt::skip]
static TAB: [u64; 256] = [
    0x0000000000000000, 0x3ff0000000000000,
    0x3c9b3b4f1a88bf6e, 0x3feff63da9fb3335,
    0xbc7160139cd8dc5d, 0x3fefec9a3e778061,
    0xbc905e7a108766d1, 0x3fefe315e86e7f85,
    0x3c8cd2523567f613, 0x3fefd9b0d3158574,
    0xbc8bce8023f98efa, 0x3fefd06b29ddf6de,
    0x3c60f74e61e6c861, 0x3fefc74518759bc8,
    0x3c90a3e45b33d399, 0x3fefbe3ecac6f383,
    0x3c979aa65d837b6d, 0x3fefb5586cf9890f,
    0x3c8eb51a92fdeffc, 0x3fefac922b7247f7,
    0x3c3ebe3d702f9cd1, 0x3fefa3ec32d3d1a2,
    0xbc6a033489906e0b, 0x3fef9b66affed31b,
    0xbc9556522a2fbd0e, 0x3fef9301d0125b51,
    0xbc5080ef8c4eea55, 0x3fef8abdc06c31cc,
    0xbc91c923b9d5f416, 0x3fef829aaea92de0,
    0x3c80d3e3e95c55af, 0x3fef7a98c8a58e51,
    0xbc801b15eaa59348, 0x3fef72b83c7d517b,
    0xbc8f1ff055de323d, 0x3fef6af9388c8dea,
    0x3c8b898c3f1353bf, 0x3fef635beb6fcb75,
    0xbc96d99c7611eb26, 0x3fef5be084045cd4,
    0x3c9aecf73e3a2f60, 0x3fef54873168b9aa,
    0xbc8fe782cb86389d, 0x3fef4d5022fcd91d,
    0x3c8a6f4144a6c38d, 0x3fef463b88628cd6,
    0x3c807a05b0e4047d, 0x3fef3f49917ddc96,
    0x3c968efde3a8a894, 0x3fef387a6e756238,
    0x3c875e18f274487d, 0x3fef31ce4fb2a63f,
    0x3c80472b981fe7f2, 0x3fef2b4565e27cdd,
    0xbc96b87b3f71085e, 0x3fef24dfe1f56381,
    0x3c82f7e16d09ab31, 0x3fef1e9df51fdee1,
    0xbc3d219b1a6fbffa, 0x3fef187fd0dad990,
    0x3c8b3782720c0ab4, 0x3fef1285a6e4030b,
    0x3c6e149289cecb8f, 0x3fef0cafa93e2f56,
    0x3c834d754db0abb6, 0x3fef06fe0a31b715,
    0x3c864201e2ac744c, 0x3fef0170fc4cd831,
    0x3c8fdd395dd3f84a, 0x3feefc08b26416ff,
    0xbc86a3803b8e5b04, 0x3feef6c55f929ff1,
    0xbc924aedcc4b5068, 0x3feef1a7373aa9cb,
    0xbc9907f81b512d8e, 0x3feeecae6d05d866,
    0xbc71d1e83e9436d2, 0x3feee7db34e59ff7,
    0xbc991919b3ce1b15, 0x3feee32dc313a8e5,
    0x3c859f48a72a4c6d, 0x3feedea64c123422,
    0xbc9312607a28698a, 0x3feeda4504ac801c,
    0xbc58a78f4817895b, 0x3feed60a21f72e2a,
    0xbc7c2c9b67499a1b, 0x3feed1f5d950a897,
    0x3c4363ed60c2ac11, 0x3feece086061892d,
    0x3c9666093b0664ef, 0x3feeca41ed1d0057,
    0x3c6ecce1daa10379, 0x3feec6a2b5c13cd0,
    0x3c93ff8e3f0f1230, 0x3feec32af0d7d3de,
    0x3c7690cebb7aafb0, 0x3feebfdad5362a27,
    0x3c931dbdeb54e077, 0x3feebcb299fddd0d,
    0xbc8f94340071a38e, 0x3feeb9b2769d2ca7,
    0xbc87deccdc93a349, 0x3feeb6daa2cf6642,
    0xbc78dec6bd0f385f, 0x3feeb42b569d4f82,
    0xbc861246ec7b5cf6, 0x3feeb1a4ca5d920f,
    0x3c93350518fdd78e, 0x3feeaf4736b527da,
    0x3c7b98b72f8a9b05, 0x3feead12d497c7fd,
    0x3c9063e1e21c5409, 0x3feeab07dd485429,
    0x3c34c7855019c6ea, 0x3feea9268a5946b7,
    0x3c9432e62b64c035, 0x3feea76f15ad2148,
    0xbc8ce44a6199769f, 0x3feea5e1b976dc09,
    0xbc8c33c53bef4da8, 0x3feea47eb03a5585,
    0xbc845378892be9ae, 0x3feea34634ccc320,
    0xbc93cedd78565858, 0x3feea23882552225,
    0x3c5710aa807e1964, 0x3feea155d44ca973,
    0xbc93b3efbf5e2228, 0x3feea09e667f3bcd,
    0xbc6a12ad8734b982, 0x3feea012750bdabf,
    0xbc6367efb86da9ee, 0x3fee9fb23c651a2f,
    0xbc80dc3d54e08851, 0x3fee9f7df9519484,
    0xbc781f647e5a3ecf, 0x3fee9f75e8ec5f74,
    0xbc86ee4ac08b7db0, 0x3fee9f9a48a58174,
    0xbc8619321e55e68a, 0x3fee9feb564267c9,
    0x3c909ccb5e09d4d3, 0x3feea0694fde5d3f,
    0xbc7b32dcb94da51d, 0x3feea11473eb0187,
    0x3c94ecfd5467c06b, 0x3feea1ed0130c132,
    0x3c65ebe1abd66c55, 0x3feea2f336cf4e62,
    0xbc88a1c52fb3cf42, 0x3feea427543e1a12,
    0xbc9369b6f13b3734, 0x3feea589994cce13,
    0xbc805e843a19ff1e, 0x3feea71a4623c7ad,
    0xbc94d450d872576e, 0x3feea8d99b4492ed,
    0x3c90ad675b0e8a00, 0x3feeaac7d98a6699,
    0x3c8db72fc1f0eab4, 0x3feeace5422aa0db,
    0xbc65b6609cc5e7ff, 0x3feeaf3216b5448c,
    0x3c7bf68359f35f44, 0x3feeb1ae99157736,
    0xbc93091fa71e3d83, 0x3feeb45b0b91ffc6,
    0xbc5da9b88b6c1e29, 0x3feeb737b0cdc5e5,
    0xbc6c23f97c90b959, 0x3feeba44cbc8520f,
    0xbc92434322f4f9aa, 0x3feebd829fde4e50,
    0xbc85ca6cd7668e4b, 0x3feec0f170ca07ba,
    0x3c71affc2b91ce27, 0x3feec49182a3f090,
    0x3c6dd235e10a73bb, 0x3feec86319e32323,
    0xbc87c50422622263, 0x3feecc667b5de565,
    0x3c8b1c86e3e231d5, 0x3feed09bec4a2d33,
    0xbc91bbd1d3bcbb15, 0x3feed503b23e255d,
    0x3c90cc319cee31d2, 0x3feed99e1330b358,
    0x3c8469846e735ab3, 0x3feede6b5579fdbf,
    0xbc82dfcd978e9db4, 0x3feee36bbfd3f37a,
    0x3c8c1a7792cb3387, 0x3feee89f995ad3ad,
    0xbc907b8f4ad1d9fa, 0x3feeee07298db666,
    0xbc55c3d956dcaeba, 0x3feef3a2b84f15fb,
    0xbc90a40e3da6f640, 0x3feef9728de5593a,
    0xbc68d6f438ad9334, 0x3feeff76f2fb5e47,
    0xbc91eee26b588a35, 0x3fef05b030a1064a,
    0x3c74ffd70a5fddcd, 0x3fef0c1e904bc1d2,
    0xbc91bdfbfa9298ac, 0x3fef12c25bd71e09,
    0x3c736eae30af0cb3, 0x3fef199bdd85529c,
    0x3c8ee3325c9ffd94, 0x3fef20ab5fffd07a,
    0x3c84e08fd10959ac, 0x3fef27f12e57d14b,
    0x3c63cdaf384e1a67, 0x3fef2f6d9406e7b5,
    0x3c676b2c6c921968, 0x3fef3720dcef9069,
    0xbc808a1883ccb5d2, 0x3fef3f0b555dc3fa,
    0xbc8fad5d3ffffa6f, 0x3fef472d4a07897c,
    0xbc900dae3875a949, 0x3fef4f87080d89f2,
    0x3c74a385a63d07a7, 0x3fef5818dcfba487,
    0xbc82919e2040220f, 0x3fef60e316c98398,
    0x3c8e5a50d5c192ac, 0x3fef69e603db3285,
    0x3c843a59ac016b4b, 0x3fef7321f301b460,
    0xbc82d52107b43e1f, 0x3fef7c97337b9b5f,
    0xbc892ab93b470dc9, 0x3fef864614f5a129,
    0x3c74b604603a88d3, 0x3fef902ee78b3ff6,
    0x3c83c5ec519d7271, 0x3fef9a51fbc74c83,
    0xbc8ff7128fd391f0, 0x3fefa4afa2a490da,
    0xbc8dae98e223747d, 0x3fefaf482d8e67f1,
    0x3c8ec3bc41aa2008, 0x3fefba1bee615a27,
    0x3c842b94c3a9eb32, 0x3fefc52b376bba97,
    0x3c8a64a931d185ee, 0x3fefd0765b6e4540,
    0xbc8e37bae43be3ed, 0x3fefdbfdad9cbe14,
    0x3c77893b4d91cd9d, 0x3fefe7c1819e90d8,
    0x3c5305c14160cc89, 0x3feff3c22b8f71f1,
];

/// e^x on each lane, bit-identical to glibc's `exp`.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[target_feature(enable = "avx2,fma")]
#[inline]
pub(crate) unsafe fn exp4(x: __m256d) -> __m256d {
    let kd = _mm256_fmadd_pd(x, _mm256_set1_pd(INV_LN2_N), _mm256_set1_pd(SHIFT));
    let ki = _mm256_castpd_si256(kd);
    let kd = _mm256_sub_pd(kd, _mm256_set1_pd(SHIFT));
    let r = _mm256_fmadd_pd(kd, _mm256_set1_pd(NEG_LN2_HI_N), x);
    let r = _mm256_fmadd_pd(kd, _mm256_set1_pd(NEG_LN2_LO_N), r);
    // The table pair (tail, sbits) of each lane is one 16-byte load; four plain loads and
    // two shuffles beat two 4-lane gathers here.
    let idx = _mm256_and_si256(ki, _mm256_set1_epi64x(0x7f));
    let (lo, hi) = (_mm256_castsi256_si128(idx), _mm256_extracti128_si256::<1>(idx));
    let pair = |i: i64| {
        // SAFETY: 0 ≤ i < 128, so the load reads TAB[2i] and TAB[2i+1].
        unsafe { _mm_loadu_si128((TAB.as_ptr() as *const __m128i).add(i as usize)) }
    };
    let (k0, k1) = (_mm_cvtsi128_si64(lo), _mm_extract_epi64::<1>(lo));
    let (k2, k3) = (_mm_cvtsi128_si64(hi), _mm_extract_epi64::<1>(hi));
    let t02 = _mm256_set_m128i(pair(k2), pair(k0)); // tail0 sbits0 tail2 sbits2
    let t13 = _mm256_set_m128i(pair(k3), pair(k1)); // tail1 sbits1 tail3 sbits3
    let tail = _mm256_castsi256_pd(_mm256_unpacklo_epi64(t02, t13));
    let sbits = _mm256_unpackhi_epi64(t02, t13);
    let scale = _mm256_castsi256_pd(_mm256_add_epi64(sbits, _mm256_slli_epi64::<45>(ki)));
    let r2 = _mm256_mul_pd(r, r);
    let p23 = _mm256_fmadd_pd(r, _mm256_set1_pd(C3), _mm256_set1_pd(C2));
    let p45 = _mm256_fmadd_pd(r, _mm256_set1_pd(C5), _mm256_set1_pd(C4));
    let tmp = _mm256_fmadd_pd(p23, r2, _mm256_add_pd(r, tail));
    let tmp = _mm256_fmadd_pd(_mm256_mul_pd(r2, r2), p45, tmp);
    let y = _mm256_fmadd_pd(scale, tmp, scale);

    // Lanes off glibc's fast path (NaN fails both ordered compares).
    let ax = _mm256_andnot_pd(_mm256_set1_pd(-0.0), x);
    let fast = _mm256_and_pd(
        _mm256_cmp_pd::<_CMP_GE_OQ>(ax, _mm256_set1_pd(FAST_MIN)),
        _mm256_cmp_pd::<_CMP_LT_OQ>(ax, _mm256_set1_pd(FAST_END)),
    );
    let fast = _mm256_movemask_pd(fast);
    if fast == 0b1111 {
        return y;
    }
    let (mut xs, mut ys) = ([0.0; 4], [0.0; 4]);
    _mm256_storeu_pd(xs.as_mut_ptr(), x);
    _mm256_storeu_pd(ys.as_mut_ptr(), y);
    slow_lanes(&xs, &mut ys, fast);
    _mm256_loadu_pd(ys.as_ptr())
}

/// [`exp4`] on 8 lanes with AVX-512: the same operations in the same order (the table
/// pair read by eight loads instead of four), so the same bits lane for lane.
///
/// # Safety
/// The CPU must support AVX-512F (and AVX2, FMA), and `usable()` must be true.
#[target_feature(enable = "avx512f,avx2,fma")]
#[inline]
pub(crate) unsafe fn exp8(x: __m512d) -> __m512d {
    let kd = _mm512_fmadd_pd(x, _mm512_set1_pd(INV_LN2_N), _mm512_set1_pd(SHIFT));
    let ki = _mm512_castpd_si512(kd);
    let kd = _mm512_sub_pd(kd, _mm512_set1_pd(SHIFT));
    let r = _mm512_fmadd_pd(kd, _mm512_set1_pd(NEG_LN2_HI_N), x);
    let r = _mm512_fmadd_pd(kd, _mm512_set1_pd(NEG_LN2_LO_N), r);
    // The table pair (tail, sbits) of each lane is one 16-byte load, as in `exp4`: eight
    // plain loads and four shuffles beat two 8-lane gathers, which are microcoded and
    // slow on many Intel cores (about 30 cycles each here, an Ice Lake server).
    let mut k = [0u64; 8];
    _mm512_storeu_si512(k.as_mut_ptr() as *mut _, _mm512_and_si512(ki, _mm512_set1_epi64(0x7f)));
    let pair = |i: u64| {
        // SAFETY: 0 ≤ i < 128, so the load reads TAB[2i] and TAB[2i+1].
        unsafe { _mm_loadu_si128((TAB.as_ptr() as *const __m128i).add(i as usize)) }
    };
    let quad = |a: u64, b: u64, c: u64, d: u64| {
        let ab = _mm256_set_m128i(pair(b), pair(a));
        let cd = _mm256_set_m128i(pair(d), pair(c));
        _mm512_inserti64x4::<1>(_mm512_castsi256_si512(ab), cd)
    };
    let even = quad(k[0], k[2], k[4], k[6]); // tail0 sbits0 tail2 sbits2 … tail6 sbits6
    let odd = quad(k[1], k[3], k[5], k[7]); // tail1 sbits1 … tail7 sbits7
    let tail = _mm512_castsi512_pd(_mm512_unpacklo_epi64(even, odd));
    let sbits = _mm512_unpackhi_epi64(even, odd);
    let scale = _mm512_castsi512_pd(_mm512_add_epi64(sbits, _mm512_slli_epi64::<45>(ki)));
    let r2 = _mm512_mul_pd(r, r);
    let p23 = _mm512_fmadd_pd(r, _mm512_set1_pd(C3), _mm512_set1_pd(C2));
    let p45 = _mm512_fmadd_pd(r, _mm512_set1_pd(C5), _mm512_set1_pd(C4));
    let tmp = _mm512_fmadd_pd(p23, r2, _mm512_add_pd(r, tail));
    let tmp = _mm512_fmadd_pd(_mm512_mul_pd(r2, r2), p45, tmp);
    let y = _mm512_fmadd_pd(scale, tmp, scale);

    // Lanes off glibc's fast path (NaN fails both ordered compares).
    let ax = _mm512_abs_pd(x);
    let fast = _mm512_cmp_pd_mask::<_CMP_GE_OQ>(ax, _mm512_set1_pd(FAST_MIN))
        & _mm512_cmp_pd_mask::<_CMP_LT_OQ>(ax, _mm512_set1_pd(FAST_END));
    if fast == 0xff {
        return y;
    }
    let (mut xs, mut ys) = ([0.0; 8], [0.0; 8]);
    _mm512_storeu_pd(xs.as_mut_ptr(), x);
    _mm512_storeu_pd(ys.as_mut_ptr(), y);
    for lane in 0..8 {
        if fast & (1 << lane) == 0 {
            ys[lane] = xs[lane].exp();
        }
    }
    _mm512_loadu_pd(ys.as_ptr())
}

/// Recomputes with the scalar libm every lane whose bit is clear in `fast`.
#[cold]
#[inline(never)]
fn slow_lanes(xs: &[f64; 4], ys: &mut [f64; 4], fast: i32) {
    for lane in 0..4 {
        if fast & (1 << lane) == 0 {
            ys[lane] = xs[lane].exp();
        }
    }
}

/// Whether `exp4` may stand in for `f64::exp`: the CPU has AVX2 and FMA, and on a
/// fixed set of probes (the edges of the fast path, near-ties of the k rounding, and a
/// pseudo-random sweep) `exp4` matches this process's libm bit for bit. Checked once.
pub(crate) fn usable() -> bool {
    static OK: OnceLock<bool> = OnceLock::new();
    *OK.get_or_init(|| {
        if !(is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma")) {
            return false;
        }
        let probes = probes();
        // SAFETY: AVX2 and FMA are available (checked above).
        unsafe { first_mismatch(&probes) }.is_none()
    })
}

/// The self-check inputs: edge cases, values within a few ulps of k·ln2/128 and of
/// (k+½)·ln2/128 (where the rounding of k could go either way) for |k| ≤ 128·40, and
/// 2^14 pseudo-random values in [−60, 60].
pub(crate) fn probes() -> Vec<f64> {
    let mut v = vec![
        0.0,
        -0.0,
        1.0,
        -1.0,
        1e-300,
        -1e-300,
        5e-324,
        -5e-324,
        2.2e-308,
        FAST_MIN,
        -FAST_MIN,
        f64::from_bits(FAST_MIN.to_bits() - 1),
        511.999,
        512.0,
        -512.0,
        709.78,
        709.79,
        -745.1,
        -745.2,
        1024.0,
        -1024.0,
        f64::MAX,
        f64::MIN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        -f64::NAN,
    ];
    let step = std::f64::consts::LN_2 / 128.0;
    for k in -128 * 40..=128 * 40 {
        for half in [0.0, 0.5] {
            let c = (k as f64 + half) * step;
            for d in -1i64..=1 {
                v.push(f64::from_bits((c.to_bits() as i64 + d) as u64));
            }
        }
    }
    let mut s = 0x9E3779B97F4A7C15u64;
    for _ in 0..1 << 14 {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        v.push(-60.0 + 120.0 * (s >> 11) as f64 * (1.0 / (1u64 << 53) as f64));
    }
    v
}

/// The first input (in order) where `exp4` and `f64::exp` differ in any bit.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[target_feature(enable = "avx2,fma")]
pub(crate) unsafe fn first_mismatch(xs: &[f64]) -> Option<f64> {
    for c in xs.chunks(4) {
        let mut x = [0.0; 4];
        x[..c.len()].copy_from_slice(c);
        let mut y = [0.0; 4];
        _mm256_storeu_pd(y.as_mut_ptr(), exp4(_mm256_loadu_pd(x.as_ptr())));
        for (&xi, &yi) in x.iter().zip(y.iter()).take(c.len()) {
            if yi.to_bits() != std::hint::black_box(xi).exp().to_bits() {
                return Some(xi);
            }
        }
    }
    None
}

#[cfg(test)]
mod tests;
