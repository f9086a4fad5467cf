//! The fastexp tests: exp4 and exp8 give glibc's exp bits (dense, random, edge and near-ln2/128 inputs), exp8 is exp4, and whether this machine can use them.

use super::*;

fn have_cpu() -> bool {
    let ok = is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma");
    if !ok {
        eprintln!("skipped: this CPU lacks AVX2 or FMA, so exp4 is never used here");
    }
    ok
}

/// The CPU, and the libm whose `exp` this file copies (elsewhere `usable()` is false
/// and mimic calls libm's `exp`, so there is nothing to hold to its bits).
fn have_cpu_and_libm() -> bool {
    have_cpu() && crate::libm_bits::pinned_test_can_run("fastexp's bit-for-bit check against glibc's exp")
}

/// (inputs checked, mismatches, up to 5 mismatching inputs) for `xs`.
fn mismatches(xs: impl Iterator<Item = f64>) -> (u64, u64, Vec<f64>) {
    let (mut n, mut bad, mut first) = (0u64, 0u64, Vec::new());
    let mut buf = [0.0; 4];
    let mut len = 0;
    let flush = |buf: &[f64; 4], len: usize, n: &mut u64, bad: &mut u64, first: &mut Vec<f64>| {
        let mut y = [0.0; 4];
        // SAFETY: callers checked AVX2 and FMA.
        unsafe { _mm256_storeu_pd(y.as_mut_ptr(), exp4(_mm256_loadu_pd(buf.as_ptr()))) };
        for lane in 0..len {
            *n += 1;
            if y[lane].to_bits() != std::hint::black_box(buf[lane]).exp().to_bits() {
                *bad += 1;
                if first.len() < 5 {
                    first.push(buf[lane]);
                }
            }
        }
    };
    for x in xs {
        buf[len] = x;
        len += 1;
        if len == 4 {
            flush(&buf, 4, &mut n, &mut bad, &mut first);
            len = 0;
        }
    }
    if len > 0 {
        buf[len..].fill(0.0);
        flush(&buf, len, &mut n, &mut bad, &mut first);
    }
    (n, bad, first)
}

fn xorshift(mut s: u64) -> impl FnMut() -> u64 {
    move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    }
}

/// Uniform in [lo, hi) from the top 53 bits.
fn uniform(r: &mut impl FnMut() -> u64, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * ((r() >> 11) as f64 * (1.0 / (1u64 << 53) as f64))
}

fn check(name: &str, xs: impl Iterator<Item = f64>) {
    let (n, bad, first) = mismatches(xs);
    eprintln!("{name}: {n} inputs, {bad} mismatches");
    assert_eq!(bad, 0, "{name}: exp4 differs from f64::exp at {first:?}");
}

/// The 8-lane AVX-512 `exp8` gives `exp4`'s bits, lane for lane (probes, random bit
/// patterns, a dense sweep, and lanes mixed on and off the fast path).
#[test]
fn exp8_is_exp4() {
    if !(have_cpu() && is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("avx512dq")) {
        eprintln!("note: no AVX-512 here; exp8 not compared");
        return;
    }
    let mut xs = probes();
    let mut r = xorshift(0x9E3779B97F4A7C15);
    xs.extend((0..200_000).map(|_| f64::from_bits(r())));
    xs.extend((0..400_000).map(|i| -60.0 + 120.0 * i as f64 / 400_000.0));
    while !xs.len().is_multiple_of(8) {
        xs.push(1.5);
    }
    for c in xs.chunks(8) {
        // SAFETY: AVX2, FMA (have_cpu) and AVX-512F/DQ (checked above).
        let (a, b) = unsafe {
            let e8 = exp8(_mm512_loadu_pd(c.as_ptr()));
            let (mut a, mut b) = ([0.0f64; 8], [0.0f64; 8]);
            _mm512_storeu_pd(a.as_mut_ptr(), e8);
            _mm256_storeu_pd(b.as_mut_ptr(), exp4(_mm256_loadu_pd(c.as_ptr())));
            _mm256_storeu_pd(b[4..].as_mut_ptr(), exp4(_mm256_loadu_pd(c[4..].as_ptr())));
            (a, b)
        };
        for k in 0..8 {
            assert_eq!(a[k].to_bits(), b[k].to_bits(), "exp8 vs exp4 at {:e}", c[k]);
        }
    }
}

#[test]
fn dense_sweep_matches_libm() {
    if !have_cpu_and_libm() {
        return;
    }
    let n = 12_000_000;
    check("dense [-60, 60]", (0..=n).map(|i| -60.0 + 120.0 * i as f64 / n as f64));
}

#[test]
fn random_inputs_match_libm() {
    if !have_cpu_and_libm() {
        return;
    }
    let mut r = xorshift(0x2545F4914F6CDD1D);
    check("random [-800, 800]", (0..4_000_000).map(|_| uniform(&mut r, -800.0, 800.0)));
    let mut r = xorshift(0x853C49E6748FEA9B);
    check("random bit patterns", (0..1_000_000).map(|_| f64::from_bits(r())));
    // Every exponent, so each of glibc's branches (tiny, fast, specialcase, huge) is hit.
    let mut r = xorshift(0xDA3E39CB94B95BDB);
    check(
        "random mantissa per exponent",
        (0..0x7ffu64).flat_map(|e| (0..64).map(move |s| (e, s))).map(|(e, s)| {
            let m = r() & ((1 << 52) - 1);
            f64::from_bits((s & 1) << 63 | e << 52 | m)
        }),
    );
}

#[test]
fn edge_cases_match_libm() {
    if !have_cpu_and_libm() {
        return;
    }
    let mut v = vec![
        0.0,
        -0.0,
        f64::from_bits(1),
        -f64::from_bits(1),
        f64::MIN_POSITIVE,
        -f64::MIN_POSITIVE,
        f64::from_bits(0x000f_ffff_ffff_ffff),
        1e-300,
        -1e-300,
        709.78,
        709.782712893384,
        709.7827128933841,
        709.79,
        -708.39,
        -708.3964185322641,
        -744.44,
        -745.1,
        -745.1332191019412,
        -745.2,
        -746.0,
        1e300,
        -1e300,
        f64::MAX,
        f64::MIN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        -f64::NAN,
        f64::from_bits(0x7ff0_0000_0000_0001),
        f64::from_bits(0xfff8_0000_dead_beef),
    ];
    // Either side of each branch boundary: 2^-54, 512, 1024.
    for b in [FAST_MIN, 512.0, 1024.0] {
        for d in -3i64..=3 {
            let x = f64::from_bits((b.to_bits() as i64 + d) as u64);
            v.extend([x, -x]);
        }
    }
    check("edge cases", v.into_iter());
    check("self-check probes", probes().into_iter());
}

/// Within ±8 ulps of k·ln2/128 and (k+½)·ln2/128 for |k| ≤ 128·60: where r is
/// smallest, and where k's rounding (done by the fused x·128/ln2 + Shift) is a near tie.
#[test]
fn near_multiples_of_ln2_over_128_match_libm() {
    if !have_cpu_and_libm() {
        return;
    }
    let step = std::f64::consts::LN_2 / 128.0;
    let xs = (-128 * 60..=128 * 60).flat_map(move |k: i64| {
        [0.0, 0.5].into_iter().flat_map(move |h| {
            let c = (k as f64 + h) * step;
            (-8i64..=8).map(move |d| f64::from_bits((c.to_bits() as i64 + d) as u64))
        })
    });
    check("near k·ln2/128", xs);
    // Exact ties of x·128/ln2 in the rounded product, found from the other side.
    let ties = (-128 * 60..=128 * 60).flat_map(|k: i64| {
        let c = (k as f64 + 0.5) / INV_LN2_N;
        (-64i64..=64).map(move |d| f64::from_bits((c.to_bits() as i64 + d) as u64))
    });
    check("near (k+½)/InvLn2N", ties);
}

#[test]
fn usable_on_this_machine() {
    if !have_cpu_and_libm() {
        return;
    }
    assert!(usable(), "exp4 failed its run-time self-check against this libm");
}

/// The big one-off check: `MIMIC_EXP_N` (default 10^9) uniform inputs in [−50, 50].
/// `cargo test --release --lib fastexp -- --ignored --nocapture`
#[test]
#[ignore]
fn billion_uniform_inputs_match_libm() {
    if !have_cpu_and_libm() {
        return;
    }
    let n: u64 = std::env::var("MIMIC_EXP_N").ok().and_then(|s| s.parse().ok()).unwrap_or(1_000_000_000);
    let mut r = xorshift(0x9E3779B97F4A7C15);
    check("uniform [-50, 50]", (0..n).map(|_| uniform(&mut r, -50.0, 50.0)));
}
