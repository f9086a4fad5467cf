//! The IR look-up table (SPEC §3, Choice C-2): generated from Enki's e-puck IR response,
//! or loaded from a sampled table in evorobotpy2's `.sample` text format.
//!
//! A table is indexed by the other robot's body gap (rows) and the bearing of its centre
//! relative to this robot's heading (columns); each cell holds the 8 sensor values.

use super::robot::BODY_RADIUS_CM;
use std::f64::consts::PI;
use std::sync::{Arc, OnceLock};

/// Number of IR sensors.
pub(crate) const IR_COUNT: usize = 8;
/// Sensor angles on the body, degrees (e-puck layout, from right-front clockwise).
pub(crate) const IR_ANGLES_DEG: [f64; IR_COUNT] = [-17.0, -45.0, -90.0, -150.0, 150.0, 90.0, 45.0, 17.0];
/// Where the generated table ends: 5 cm surface to surface (also the max ray length).
pub(crate) const IR_RANGE_CM: f64 = 5.0;
const ENKI_X0: f64 = 0.3;
const ENKI_C: f64 = 0.7;

#[derive(Clone, Debug, PartialEq)]
pub(crate) struct IrTable {
    /// Number of gap rows.
    pub(crate) gaps: usize,
    /// Number of bearing columns over a full turn.
    pub(crate) bearings: usize,
    /// Gap of row 0 and the step between rows, cm.
    pub(crate) gap0_cm: f64,
    pub(crate) gap_step_cm: f64,
    /// Row-major: `cells[gap * bearings + bearing]`.
    pub(crate) cells: Vec<[f64; IR_COUNT]>,
}

/// Enki's e-puck IR response at `x` cm from the sensor.
pub(crate) fn enki_response(x: f64) -> f64 {
    if x < ENKI_X0 {
        return 1.0;
    }
    (ENKI_C - ENKI_X0 * ENKI_X0) / (x * x - 2.0 * ENKI_X0 * x + ENKI_C)
}

/// Distance from P along unit u to the first hit of the disc (c, r); None = miss.
/// A ray that starts on or inside the disc hits at 0.
fn ray_disc(p: (f64, f64), u: (f64, f64), c: (f64, f64)) -> Option<f64> {
    let (wx, wy) = (c.0 - p.0, c.1 - p.1);
    let b = wx * u.0 + wy * u.1;
    let cc = wx * wx + wy * wy - BODY_RADIUS_CM * BODY_RADIUS_CM;
    let disc = b * b - cc;
    if disc < 0.0 {
        return None;
    }
    let sq = disc.sqrt();
    let t = b - sq;
    if t < 0.0 {
        if b + sq < 0.0 {
            return None;
        }
        return Some(0.0);
    }
    Some(t)
}

impl IrTable {
    /// The largest gap the table covers, cm.
    pub(crate) fn max_gap_cm(&self) -> f64 {
        self.gap0_cm + self.gap_step_cm * (self.gaps - 1) as f64
    }

    #[inline(always)]
    pub(crate) fn cell(&self, gap: usize, bearing: usize) -> &[f64; IR_COUNT] {
        &self.cells[gap * self.bearings + bearing]
    }

    /// SPEC §3: 21 gaps (0..5 cm by 0.25) × 180 bearings (2°), three rays at −15°, 0°,
    /// +15° around each sensor axis, Enki's response, averaged.
    pub(crate) fn generate() -> IrTable {
        let (gaps, bearings) = (21usize, 180usize);
        let dr = PI / 180.0;
        let mut cells = Vec::with_capacity(gaps * bearings);
        for id in 0..gaps {
            let d = 2.0 * BODY_RADIUS_CM + 0.25 * id as f64;
            for ia in 0..bearings {
                let phi = 2.0 * ia as f64 * dr;
                let c = (d * phi.cos(), d * phi.sin());
                let mut cell = [0.0; IR_COUNT];
                for (s, v) in cell.iter_mut().enumerate() {
                    let al = IR_ANGLES_DEG[s] * dr;
                    let p = (BODY_RADIUS_CM * al.cos(), BODY_RADIUS_CM * al.sin());
                    let mut sum = 0.0;
                    for r in -1..=1 {
                        let a = al + r as f64 * 15.0 * dr;
                        if let Some(t) = ray_disc(p, (a.cos(), a.sin()), c) {
                            if t <= IR_RANGE_CM {
                                sum += enki_response(t);
                            }
                        }
                    }
                    *v = sum / 3.0;
                }
                cells.push(cell);
            }
        }
        IrTable { gaps, bearings, gap0_cm: 0.0, gap_step_cm: 0.25, cells }
    }

    /// The generated table, built once per process and shared.
    pub(crate) fn generated() -> Arc<IrTable> {
        static T: OnceLock<Arc<IrTable>> = OnceLock::new();
        T.get_or_init(|| Arc::new(IrTable::generate())).clone()
    }

    /// Parses evorobotpy2's `.sample` text: a header `nsensors nangles ndistances
    /// initdist interval` (distances in mm, as evorobot writes them), then one block per
    /// distance opened by a line starting with `TURN`, holding `nangles` lines of
    /// `nsensors` readings. Readings above 1 are raw 10-bit values and are scaled by 1/1023.
    pub(crate) fn parse_sample(text: &str) -> crate::Result<IrTable> {
        let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
        let (hl, header) = lines.next().ok_or_else(|| crate::Error::input("empty file"))?;
        let h: Vec<f64> = header
            .split_whitespace()
            .map(|t| t.parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| crate::Error::input(format!("line {}: header must be 5 numbers", hl + 1)))?;
        if h.len() != 5 {
            return Err(crate::Error::input(format!("line {}: header must be 5 numbers, found {}", hl + 1, h.len())));
        }
        if h[..3].iter().any(|v| !(v.fract() == 0.0 && (0.0..=u32::MAX as f64).contains(v))) {
            return Err(crate::Error::input(format!(
                "line {}: the sensor, angle and distance counts must be whole numbers, found {} {} {}",
                hl + 1,
                h[0],
                h[1],
                h[2]
            )));
        }
        let (ns, na, nd) = (h[0] as usize, h[1] as usize, h[2] as usize);
        // The counts must be what the file holds (a TURN line and `na` readings per
        // distance) before anything is sized by them.
        let rest = text.lines().skip(hl + 1).filter(|l| !l.trim().is_empty()).count();
        if nd.checked_mul(na + 1).is_none_or(|need| need > rest) {
            return Err(crate::Error::input(format!(
                "line {}: the header announces {nd} distances × {na} angles, but the file has only {rest} more lines",
                hl + 1
            )));
        }
        if ns != IR_COUNT || na < 2 || nd < 2 {
            return Err(crate::Error::input(format!(
                "line {}: need {IR_COUNT} sensors, ≥ 2 angles and ≥ 2 distances, found {ns} {na} {nd}",
                hl + 1
            )));
        }
        let mut raw = Vec::with_capacity(na * nd);
        for d in 0..nd {
            let (ln, l) = lines.next().ok_or_else(|| crate::Error::input(format!("missing TURN block {}", d + 1)))?;
            if !l.trim_start().starts_with("TURN") {
                return Err(crate::Error::input(format!("line {}: expected TURN, found {:?}", ln + 1, l.trim())));
            }
            for _ in 0..na {
                let (ln, l) = lines.next().ok_or_else(|| crate::Error::input(format!("block {} is short", d + 1)))?;
                let v: Vec<f64> = l
                    .split_whitespace()
                    .map(|t| t.parse::<f64>())
                    .collect::<Result<_, _>>()
                    .map_err(|_| crate::Error::input(format!("line {}: not a number", ln + 1)))?;
                if v.len() != ns {
                    return Err(crate::Error::input(format!(
                        "line {}: expected {ns} readings, found {}",
                        ln + 1,
                        v.len()
                    )));
                }
                let mut c = [0.0; IR_COUNT];
                c.copy_from_slice(&v);
                raw.push(c);
            }
        }
        let scale = if raw.iter().flatten().any(|&v| v > 1.0) { 1.0 / 1023.0 } else { 1.0 };
        let cells = raw.into_iter().map(|c| c.map(|v| (v * scale).clamp(0.0, 1.0))).collect();
        Ok(IrTable { gaps: nd, bearings: na, gap0_cm: h[3] / 10.0, gap_step_cm: h[4] / 10.0, cells })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    #[allow(clippy::excessive_precision)] // reference values typed as the reference printed them
    fn golden_values_match_the_reference() {
        if !crate::libm_bits::pinned_test_can_run("the IR table's golden values (made with libm's sin, cos and atan2)")
        {
            return;
        }
        let t = IrTable::generated();
        let sum: f64 = t.cells.iter().flatten().sum();
        // bench/README.md golden values; tolerance for grazing-ray cells.
        assert!((sum - 917.75476217753317).abs() < 1e-9, "{sum}");
        assert!((t.cell(0, 0)[0] - 0.98483085960487926).abs() < 1e-12);
        assert!((t.cell(4, 172)[0] - 0.5322652740387086).abs() < 1e-12);
    }
    #[test]
    fn head_on_touch_reads_high_on_front_sensors() {
        let t = IrTable::generated();
        let c = t.cell(0, 0);
        assert!(c[0] > 0.9 && c[7] > 0.9, "{c:?}");
        assert!(c[3] == 0.0 && c[4] == 0.0, "rear sensors see nothing: {c:?}");
    }
    #[test]
    fn left_right_symmetry() {
        let t = IrTable::generated();
        let mut grazing = 0;
        for g in 0..t.gaps {
            for b in 0..t.bearings {
                let mirror = (t.bearings - b) % t.bearings;
                let (c, m) = (t.cell(g, b), t.cell(g, mirror));
                for s in 0..IR_COUNT {
                    let d = (c[s] - m[IR_COUNT - 1 - s]).abs();
                    if d > 1e-9 {
                        // A grazing ray (tangent to the disc) can hit on one side and miss on
                        // the other by the last bit of sin/cos: at most one ray's share.
                        assert!(d <= 1.0 / 3.0 + 1e-9, "gap {g} b {b} s {s}: {d}");
                        grazing += 1;
                    }
                }
            }
        }
        assert!(grazing <= 8, "{grazing} asymmetric cells");
    }
    #[test]
    fn nothing_beyond_range() {
        // A ray longer than 5 cm gives 0: a robot 5 cm away is seen only by near-axis rays,
        // and the response there is small.
        let t = IrTable::generated();
        let far = t.cell(20, 0);
        assert!(far.iter().all(|&v| v < 0.05), "{far:?}");
        assert!(enki_response(0.1) == 1.0 && enki_response(5.0) < 0.03);
    }
    #[test]
    fn sample_format_parses_and_rejects() {
        let mut s = String::from("8 4 2 5 10\n");
        for d in 0..2 {
            s.push_str(&format!("TURN {d}\n"));
            for a in 0..4 {
                s.push_str(&format!("{} 0 0 0 0 0 0 1023\n", 1000 - 100 * a - 500 * d));
            }
        }
        let t = IrTable::parse_sample(&s).unwrap();
        assert_eq!((t.gaps, t.bearings), (2, 4));
        assert!((t.cell(0, 0)[7] - 1.0).abs() < 1e-12 && (t.gap_step_cm - 1.0).abs() < 1e-12);
        assert!(IrTable::parse_sample("8 4 2 5\n").unwrap_err().to_string().contains("header"));
        assert!(IrTable::parse_sample(&s.replace("TURN 1", "XX")).unwrap_err().to_string().contains("TURN"));
    }
}
