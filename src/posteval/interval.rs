//! 95 % intervals for the batteries' rates (S, E1–E5, S_control, S_still, the sweep's
//! success), respecting that the trials of one cluster are not independent. A cluster is
//! the 8 copy-trials of one Table-2 or sweep repetition (one demonstrator, one learner
//! carried through them), or the 7 scored trials of one Table-1 group run (one controller
//! carried through them).
//!
//! The interval is Wilson's score interval computed with the effective sample size
//! N / deff, where N counts the trials. deff is Kish's design effect: the variance of the
//! rate estimated over clusters (the ratio estimator, from each cluster's count) divided
//! by the binomial variance p(1 − p)/N, bounded to [1, m], where m is the number of trials
//! per cluster. deff = m means the trials of a cluster are perfectly correlated, and the
//! interval is then that of one trial per cluster. A rate of 0 or 1 shows no variation
//! between clusters, so deff = 1 there, which keeps the interval continuous with its
//! neighbours. Only integer sums are kept per cell: the count y, Σ y_i² over clusters and
//! the number of clusters. Slices of a battery therefore merge exactly.

/// z of a two-sided 95 % interval.
pub(crate) const Z95: f64 = 1.959_963_984_540_054;

/// The 95 % interval of the rate `y / trials` observed over `clusters` clusters of equal
/// size, with `sq` = Σ y_i². `None` without clusters (a table written before intervals).
pub(crate) fn rate_interval(y: u64, trials: u64, sq: u64, clusters: u64) -> Option<(f64, f64)> {
    if clusters == 0 || trials == 0 {
        return None;
    }
    let (n, big_n, y) = (clusters as f64, trials as f64, y as f64);
    let m = big_n / n;
    let p = y / big_n;
    let deff = if p <= 0.0 || p >= 1.0 || clusters < 2 {
        1.0
    } else {
        // Σ (y_i − p·m)² = Σ y_i² − 2·p·m·Σ y_i + n·(p·m)².
        let ss = (sq as f64 - 2.0 * p * m * y + n * (p * m) * (p * m)).max(0.0);
        let v = n / (n - 1.0) * ss / (big_n * big_n);
        (v / (p * (1.0 - p) / big_n)).clamp(1.0, m.max(1.0))
    };
    Some(wilson(p, big_n / deff))
}

/// Wilson's 95 % score interval of a proportion `p` observed over `n` (effective) trials.
pub fn wilson(p: f64, n: f64) -> (f64, f64) {
    let z2 = Z95 * Z95;
    let denom = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denom;
    let half = Z95 / denom * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    // At p = 0 (1) the lower (upper) end is 0 (1) exactly; rounding would leave 1e-19.
    let lo = if p <= 0.0 { 0.0 } else { (centre - half).max(0.0) };
    let hi = if p >= 1.0 { 1.0 } else { (centre + half).min(1.0) };
    (lo, hi)
}

/// `,lo,hi` for each interval, or `,,` for each missing one (a table written before
/// intervals), so every CSV row has its header's columns.
pub(crate) fn csv_cells(out: &mut String, cis: Option<&[(f64, f64)]>, count: usize) {
    for k in 0..count {
        match cis {
            Some(c) => out.push_str(&format!(",{},{}", c[k].0, c[k].1)),
            None => out.push_str(",,"),
        }
    }
}

/// Whether a measured rate meets a target `≥ want` (`at_least`) or `≤ want`: "met",
/// "within the interval" (missed by the point, but the interval reaches the target), or
/// "missed".
pub(crate) fn verdict(value: f64, ci: Option<(f64, f64)>, want: f64, at_least: bool) -> &'static str {
    let met = if at_least { value >= want } else { value <= want };
    if met {
        return "met";
    }
    match ci {
        Some((lo, hi)) if (at_least && hi >= want) || (!at_least && lo <= want) => "within the interval",
        _ => "missed",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: (f64, f64), b: (f64, f64)) -> bool {
        (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12
    }

    /// Wilson's interval, worked by hand: p = 0.5 over n = 2 gives
    /// centre 0.5 and half-width 1.96/(1 + 1.96²/2)·√(0.125 + 1.96²/16) ≈ 0.40548.
    #[test]
    fn wilson_by_hand() {
        let (lo, hi) = wilson(0.5, 2.0);
        assert!((lo - 0.094_52).abs() < 1e-4 && (hi - 0.905_48).abs() < 1e-4, "{lo} {hi}");
        // 0 of 10: [0, z²/(n + z²)] = [0, 0.2775].
        let (lo, hi) = wilson(0.0, 10.0);
        assert_eq!(lo, 0.0);
        assert!((hi - Z95 * Z95 / (10.0 + Z95 * Z95)).abs() < 1e-12);
    }

    /// Clusters that agree inside and differ between count as one trial each (deff = m);
    /// clusters that are all alike leave the plain Wilson interval of all trials (deff 1).
    #[test]
    fn design_effect_of_clusters() {
        // Two repetitions of 8 copy-trials, one all successes, one none: p = 0.5, and the
        // trials of a repetition are perfectly correlated, so n_eff = 2.
        let got = rate_interval(8, 16, 8 * 8, 2).unwrap();
        assert!(close(got, wilson(0.5, 2.0)), "{got:?}");
        // Four repetitions of 4/8 each: no spread between them, deff clamps to 1.
        assert!(close(rate_interval(16, 32, 4 * 16, 4).unwrap(), wilson(0.5, 32.0)));
        // Between the two: y = 8, 0, 4, 4 of 8 (p = 0.5). Σ(y − 4)² = 32, so
        // v = 4/3 · 32 / 32² = 1/24 and deff = v / (0.25/32) = 16/3.
        let got = rate_interval(16, 32, 64 + 16 + 16, 4).unwrap();
        assert!(close(got, wilson(0.5, 32.0 / (16.0 / 3.0))), "{got:?}");
        // Rates of 0 and 1, and no clusters.
        assert!(close(rate_interval(800, 800, 100 * 64, 100).unwrap(), wilson(1.0, 800.0)));
        assert_eq!(rate_interval(0, 0, 0, 0), None);
        assert_eq!(rate_interval(3, 8, 9, 0), None);
    }

    #[test]
    fn verdicts() {
        assert_eq!(verdict(0.96, Some((0.95, 0.97)), 0.95, true), "met");
        assert_eq!(verdict(0.94, Some((0.92, 0.96)), 0.95, true), "within the interval");
        assert_eq!(verdict(0.90, Some((0.88, 0.92)), 0.95, true), "missed");
        assert_eq!(verdict(0.06, Some((0.04, 0.08)), 0.05, false), "within the interval");
        assert_eq!(verdict(0.06, None, 0.05, false), "missed");
    }
}
