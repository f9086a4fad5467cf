//! The transcendental functions of the `Batched` kernel (`Config::kernel`): `sincos`
//! and `atan2` written as fixed sequences of IEEE additions, multiplications and
//! divisions, with no branches a compiler cannot turn into selects. So a loop over
//! lanes vectorises, and a lane of that loop gives the same bits as one call on one
//! value — the batched kernel and the one-trial kernel (the lab, `mimic trial`) agree
//! bit for bit under this kernel, on any machine, whatever its libm.
//!
//! Both are Cephes' algorithms (S. L. Moshier): Cody–Waite reduction by π/2 and
//! minimax polynomials on [−π/4, π/4] for `sincos`; reduction to [0, 1], then to
//! [0, tan(π/8)] or around 1, and a rational approximation for `atan2`. They are within
//! 2 ulp (`sincos`) and 4 ulp (`atan2`) of libm over the arguments the model uses
//! (tested below; libm is within 1 ulp of the exact value): the `Scalar` kernel and this
//! one differ in the last bits of a heading or a bearing, never in the model.
#![allow(clippy::excessive_precision)] // the polynomials' coefficients as published, digit for digit

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// π/2 = P1 + P2 + P3, P1 and P2 with trailing zero bits so that q·P1 and q·P2 are
/// exact for |q| < 2^26 (|x| < 10^7 rad).
const P1: f64 = 1.570_796_251_296_997_070_31;
const P2: f64 = 7.549_789_415_861_596_353_36e-8;
const P3: f64 = 5.390_302_858_158_119_290_9e-15;
/// 1.5·2^52: adding and subtracting it rounds to the nearest integer (|t| < 2^51).
const ROUND: f64 = 6_755_399_441_055_744.0;

const SIN: [f64; 6] = [
    1.589_623_015_765_465_680_60e-10,
    -2.505_074_776_285_780_728_66e-8,
    2.755_731_362_138_572_452_13e-6,
    -1.984_126_982_958_953_859_96e-4,
    8.333_333_333_322_118_588_78e-3,
    -1.666_666_666_666_663_072_95e-1,
];
const COS: [f64; 6] = [
    -1.135_853_652_138_768_173_00e-11,
    2.087_570_084_197_473_167_78e-9,
    -2.755_731_417_929_673_881_12e-7,
    2.480_158_728_885_170_453_48e-5,
    -1.388_888_888_887_305_641_16e-3,
    4.166_666_666_666_659_292_18e-2,
];

#[inline(always)]
fn poly6(z: f64, c: &[f64; 6]) -> f64 {
    ((((c[0] * z + c[1]) * z + c[2]) * z + c[3]) * z + c[4]) * z + c[5]
}

/// (sin x, cos x).
#[inline(always)]
pub(crate) fn sincos(x: f64) -> (f64, f64) {
    let t = x * (2.0 / PI);
    let qd = (t + ROUND) - ROUND;
    let q = (t + ROUND).to_bits();
    let r = ((x - qd * P1) - qd * P2) - qd * P3;
    let z = r * r;
    let s = r + r * z * poly6(z, &SIN);
    let c = (1.0 - 0.5 * z) + z * z * poly6(z, &COS);
    // x = r + q·π/2: rotate (s, c) by the quadrant.
    let swap = q & 1 == 1;
    let (s1, c1) = if swap { (c, s) } else { (s, c) };
    let sin = if q & 2 == 2 { -s1 } else { s1 };
    let cos = if (q.wrapping_add(1)) & 2 == 2 { -c1 } else { c1 };
    (sin, cos)
}

const AP: [f64; 5] = [
    -8.750_608_600_031_904_122_785e-1,
    -1.615_753_718_733_365_076_637e1,
    -7.500_855_792_314_704_667_340e1,
    -1.228_866_684_490_136_173_410e2,
    -6.485_021_904_942_025_371_773e1,
];
const AQ: [f64; 5] = [
    2.485_846_490_142_306_297_962e1,
    1.650_270_098_316_988_542_046e2,
    4.328_810_604_912_902_668_951e2,
    4.853_903_996_359_136_964_868e2,
    1.945_506_571_482_613_964_425e2,
];
/// The part of π/4 below the double FRAC_PI_4 (Cephes' MOREBITS / 2).
const PI4_LO: f64 = 3.061_616_997_868_382_943_065e-17;
const TAN_PI_8: f64 = 0.414_213_562_373_095_048_80;

/// atan2(y, x) in [−π, π]; 0 at the origin.
#[inline(always)]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let steep = ay > ax;
    let (num, den) = if steep { (ax, ay) } else { (ay, ax) };
    let z0 = if den == 0.0 { 0.0 } else { num / den };
    // Around 1, atan z = π/4 + atan((z − 1)/(z + 1)).
    let mid = z0 > TAN_PI_8;
    let z = if mid { (z0 - 1.0) / (z0 + 1.0) } else { z0 };
    let zz = z * z;
    let p = (((AP[0] * zz + AP[1]) * zz + AP[2]) * zz + AP[3]) * zz + AP[4];
    let q = ((((zz + AQ[0]) * zz + AQ[1]) * zz + AQ[2]) * zz + AQ[3]) * zz + AQ[4];
    let small = z * (zz * p / q) + z;
    let mut a = if mid { (FRAC_PI_4 + PI4_LO) + small } else { small };
    a = if steep { FRAC_PI_2 - a } else { a };
    a = if x < 0.0 { PI - a } else { a };
    if y < 0.0 {
        -a
    } else {
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{stream, u01, Purpose};

    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        let (ia, ib) = (a.to_bits() as i64, b.to_bits() as i64);
        if (ia < 0) != (ib < 0) {
            return u64::MAX;
        }
        ia.abs_diff(ib)
    }

    /// Within 2 ulp of libm (itself within 1 ulp) for headings up to ±2000 rad — a trial
    /// turns at most 0.49 rad a step, 600 steps, from a heading in [0, 2π) — and within
    /// 1e-15 absolute near the zeros, where ulps shrink.
    #[test]
    fn sincos_is_close_to_libm() {
        let mut g = stream(1, Purpose::SingleTrial, &[]);
        let mut worst = 0;
        for i in 0..2_000_000 {
            let x = if i % 2 == 0 { 4000.0 * u01(&mut g) - 2000.0 } else { 20.0 * u01(&mut g) - 10.0 };
            let (s, c) = sincos(x);
            let (ls, lc) = x.sin_cos();
            for (v, l) in [(s, ls), (c, lc)] {
                if l.abs() > 1e-3 {
                    worst = worst.max(ulps(v, l));
                } else {
                    assert!((v - l).abs() < 1e-15, "x {x}: {v} vs {l}");
                }
            }
        }
        assert!(worst <= 2, "worst {worst} ulp");
        for k in -8..=8 {
            let x = k as f64 * FRAC_PI_2;
            let (s, c) = sincos(x);
            assert!((s - x.sin()).abs() < 1e-15 && (c - x.cos()).abs() < 1e-15, "x {x}");
        }
        assert_eq!(sincos(0.0), (0.0, 1.0));
    }

    #[test]
    fn atan2_is_close_to_libm() {
        let mut g = stream(2, Purpose::SingleTrial, &[]);
        let mut worst = 0;
        for i in 0..2_000_000 {
            let s = [1e-6, 1.0, 12.0, 200.0][i % 4];
            let (x, y) = (s * (2.0 * u01(&mut g) - 1.0), s * (2.0 * u01(&mut g) - 1.0));
            let (v, l) = (atan2(y, x), y.atan2(x));
            if l.abs() > 1e-3 {
                worst = worst.max(ulps(v, l));
            } else {
                assert!((v - l).abs() < 1e-15 * s.max(1.0), "({y}, {x}): {v} vs {l}");
            }
        }
        assert!(worst <= 4, "worst {worst} ulp");
        // Axes, diagonals and the origin.
        for (y, x) in [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0), (1.0, 1.0), (-1.0, -1.0), (2.0, -2.0)] {
            assert!((atan2(y, x) - f64::atan2(y, x)).abs() < 1e-15, "({y}, {x})");
        }
        assert_eq!(atan2(0.0, 0.0), 0.0);
    }
}
