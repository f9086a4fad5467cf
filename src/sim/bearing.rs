//! A cheap `atan2` with a known error bound, for decisions that only need to know on
//! which side of a boundary a bearing lies (the ambient-light fields, SPEC §3). Where
//! the bracket `approx ± BEARING_MARGIN` straddles a boundary the caller falls back to
//! libm's `atan2`, so the decision is always the one the exact bearing gives — the same
//! bits as computing `atan2` every time, at a fraction of the cost.

use std::f64::consts::{FRAC_PI_2, PI};

/// Abramowitz & Stegun 4.4.49: atan(z) on [0, 1] within 1.15e-5 rad (checked below).
pub(crate) const A: [f64; 5] = [0.9998660, -0.3302995, 0.1801410, -0.0851330, 0.0208351];

/// Half-width of the bracket around `atan2_approx` that surely holds the exact bearing:
/// about 9× the approximation's error.
pub(crate) const BEARING_MARGIN: f64 = 1e-4;

/// atan2(y, x) within 1.2e-5 rad, in [−π, π]; `None` at the origin (no bearing).
#[inline(always)]
pub(crate) fn atan2_approx(y: f64, x: f64) -> Option<f64> {
    let (ax, ay) = (x.abs(), y.abs());
    let (num, den) = if ay <= ax { (ay, ax) } else { (ax, ay) };
    if den == 0.0 || !den.is_finite() {
        return None;
    }
    let z = num / den;
    let z2 = z * z;
    let mut a = z * (A[0] + z2 * (A[1] + z2 * (A[2] + z2 * (A[3] + z2 * A[4]))));
    if ay > ax {
        a = FRAC_PI_2 - a;
    }
    if x < 0.0 {
        a = PI - a;
    }
    Some(if y < 0.0 { -a } else { a })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{stream, u01, Purpose};

    #[test]
    fn within_its_bound_everywhere() {
        let mut worst: f64 = 0.0;
        // Every direction on a fine circle, at several scales.
        for i in 0..200_000 {
            let t = -PI + 2.0 * PI * (i as f64 + 0.5) / 200_000.0;
            for r in [1e-6, 1.0, 60.0, 1e6] {
                let (y, x) = (r * t.sin(), r * t.cos());
                let e = (atan2_approx(y, x).unwrap() - y.atan2(x)).abs();
                worst = worst.max(e);
            }
        }
        // And random points.
        let mut g = stream(7, Purpose::SingleTrial, &[]);
        for _ in 0..200_000 {
            let (x, y) = (200.0 * u01(&mut g) - 100.0, 200.0 * u01(&mut g) - 100.0);
            worst = worst.max((atan2_approx(y, x).unwrap() - y.atan2(x)).abs());
        }
        assert!(worst < 1.2e-5, "worst error {worst}");
        assert!(worst > 1e-6, "the bound is a real approximation's ({worst})");
        assert!(BEARING_MARGIN > 5.0 * worst);
    }

    #[test]
    fn axes_and_origin() {
        assert_eq!(atan2_approx(0.0, 0.0), None);
        assert!((atan2_approx(1.0, 0.0).unwrap() - FRAC_PI_2).abs() < 2e-5);
        assert!((atan2_approx(-1.0, 0.0).unwrap() + FRAC_PI_2).abs() < 2e-5);
        assert!((atan2_approx(0.0, -1.0).unwrap() - PI).abs() < 2e-5);
        assert!(atan2_approx(0.0, 1.0).unwrap().abs() < 2e-5);
    }
}
