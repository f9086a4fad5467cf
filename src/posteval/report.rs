//! Plain-text tables of the batteries, each with the paper's numbers (SPEC §11)
//! printed underneath for comparison.

use super::individual::Table1;
use super::social::Table2;
use super::sweep::Sweep;
use crate::task::demo::Condition;
use crate::task::demo::Demonstrator;
use crate::task::{Behaviour, Facing};
use std::fmt::Write;

/// Table 1 of the paper: S, E1, E2 in F then B, for I1–I4.
pub(crate) const PAPER_TABLE1: [(&str, [f64; 6]); 4] = [
    ("I1", [1.00, 0.00, 0.00, 1.00, 0.00, 0.00]),
    ("I2", [0.965, 0.00, 0.035, 0.965, 0.00, 0.035]),
    ("I3", [1.00, 0.00, 0.00, 1.00, 0.00, 0.00]),
    ("I4", [1.00, 0.00, 0.00, 1.00, 0.00, 0.00]),
];

/// Table 2 of the paper (antiphototaxis): per learner, rows L then R, columns
/// F (S E3 E4 E5) then B (S E3 E4 E5).
pub(crate) const PAPER_TABLE2: [(&str, [[f64; 8]; 2]); 4] = [
    ("I1", [[0.99, 0.01, 0.00, 0.00, 0.70, 0.30, 0.00, 0.00], [0.88, 0.12, 0.00, 0.00, 0.89, 0.11, 0.00, 0.00]]),
    ("I2", [[1.00, 0.00, 0.00, 0.00, 0.99, 0.01, 0.00, 0.00], [0.95, 0.05, 0.00, 0.00, 0.98, 0.02, 0.00, 0.00]]),
    ("I3", [[0.65, 0.35, 0.00, 0.00, 0.70, 0.30, 0.00, 0.00], [0.83, 0.17, 0.00, 0.00, 0.48, 0.52, 0.00, 0.00]]),
    ("I4", [[1.00, 0.00, 0.00, 0.00, 0.769, 0.215, 0.016, 0.00], [0.46, 0.54, 0.00, 0.00, 0.90, 0.10, 0.00, 0.00]]),
];

fn f3(x: f64) -> String {
    format!("{x:>6.3}")
}

/// A 95 % interval as `lo-hi` (3 decimals), or `-` when the table has none.
fn ci3(c: Option<(f64, f64)>) -> String {
    c.map(|(lo, hi)| format!("{lo:.3}-{hi:.3}")).unwrap_or_else(|| "-".into())
}

/// How the intervals are made, printed under each table.
fn ci_note(cluster: &str) -> String {
    format!("95%: Wilson interval, design effect of {cluster}")
}

/// Table 1 as plain text, with the paper's numbers underneath.
pub fn table1(t: &Table1) -> String {
    let mut s = String::new();
    let scored = t.rows.first().map(|r| r.counts.scored).unwrap_or(0);
    let _ = writeln!(
        s,
        "Table 1: individual learning ({} reps, {} scored trials per condition, seed {})",
        t.reps, scored, t.seed
    );
    let _ = writeln!(s, "{:<8}{:<23}B (facing away)", "", "F (facing the light)");
    let _ = writeln!(s, "{:<8}{:>6} {:>6} {:>6}   {:>6} {:>6} {:>6}", "", "S", "E1", "E2", "S", "E1", "E2");
    let cell = |c: Facing| t.rows.iter().find(|r| r.condition == c);
    if let (Some(f), Some(b)) = (cell(Facing::Front), cell(Facing::Behind)) {
        let _ =
            writeln!(s, "{:<8}{} {} {}   {} {} {}", "this", f3(f.s), f3(f.e1), f3(f.e2), f3(b.s), f3(b.e1), f3(b.e2));
    }
    if let (Some(f), Some(b)) = (cell(Facing::Front), cell(Facing::Behind)) {
        for r in [f, b] {
            let c = r.counts.intervals();
            let at = |k: usize| ci3(c.map(|c| c[k]));
            let _ = writeln!(s, "  95% {}: S {}  E1 {}  E2 {}", r.condition, at(0), at(1), at(2));
        }
        let _ = writeln!(s, "  {}", ci_note("a group run's 7 scored trials"));
    }
    let _ = writeln!(s, "paper:");
    for (name, v) in PAPER_TABLE1 {
        let _ = writeln!(s, "{name:<8}{} {} {}   {} {} {}", f3(v[0]), f3(v[1]), f3(v[2]), f3(v[3]), f3(v[4]), f3(v[5]));
    }
    s
}

/// Table 2 as plain text, with the paper's numbers underneath.
pub fn table2(t: &Table2) -> String {
    let mut s = String::new();
    let behaviours: Vec<Behaviour> = t.rows.iter().map(|r| r.behaviour).fold(vec![], |mut v, b| {
        if !v.contains(&b) {
            v.push(b);
        }
        v
    });
    for b in behaviours {
        let per = t.rows.first().map(|r| r.counts.copy_trials).unwrap_or(0);
        let _ = writeln!(
            s,
            "Table 2: social learning, demonstrator taught {} ({} reps, {per} copy-trials per group, seed {}){}",
            b.name(),
            t.reps,
            t.seed,
            match (t.demonstrator, t.demonstrator.stops_after()) {
                (_, Some(k)) =>
                    format!("\nprobe: the demonstrator drives for {k} steps, then its motors are held at zero"),
                (Demonstrator::Real, None) => String::new(),
                (d, None) => format!("\ndemonstrator: {}", d.describe()),
            }
        );
        let ctl = if t.control { format!(" {:>9} {:>7}", "S_control", "S_still") } else { String::new() };
        let _ = writeln!(s, "{:<6}{:>6} {:>6} {:>6} {:>6}{ctl}", "group", "S", "E3", "E4", "E5");
        for r in t.rows.iter().filter(|r| r.behaviour == b) {
            let mut ctl = r.s_control.map(|c| format!(" {:>9.3}", c)).unwrap_or_default();
            if let Some(st) = r.s_still {
                ctl.push_str(&format!(" {st:>7.3}"));
            }
            let _ = writeln!(s, "{:<6}{} {} {} {}{ctl}", r.condition, f3(r.s), f3(r.e3), f3(r.e4), f3(r.e5));
        }
        let mut head = format!("{:<6}{:<12}{:<12}{:<12}{:<12}", "95%", "S", "E3", "E4", "E5");
        if t.control {
            head.push_str(&format!("{:<12}{}", "S_control", "S_still"));
        }
        let _ = writeln!(s, "{}", head.trim_end());
        for r in t.rows.iter().filter(|r| r.behaviour == b) {
            let c = r.counts.intervals();
            let mut line = format!("{:<6}", r.condition);
            for k in 0..4 {
                line.push_str(&format!("{:<12}", ci3(c.map(|c| c[k]))));
            }
            if t.control {
                let first = |x: &Option<super::social::Counts>| ci3(x.and_then(|x| x.intervals()).map(|c| c[0]));
                line.push_str(&format!("{:<12}{}", first(&r.control), first(&r.still)));
            }
            let _ = writeln!(s, "{}", line.trim_end());
        }
        let _ = writeln!(s, "{}", ci_note("a repetition's 8 copy-trials"));
        match b {
            Behaviour::Antiphototaxis => {
                let _ = writeln!(s, "paper (Table 2, antiphototaxis), S E3 E4 E5:");
                for (name, rows) in PAPER_TABLE2 {
                    for (side, v) in ["L", "R"].iter().zip(rows) {
                        let _ = writeln!(
                            s,
                            "{name:<3}F{side}  {} {} {} {}    B{side}  {} {} {} {}",
                            f3(v[0]),
                            f3(v[1]),
                            f3(v[2]),
                            f3(v[3]),
                            f3(v[4]),
                            f3(v[5]),
                            f3(v[6]),
                            f3(v[7])
                        );
                    }
                }
            }
            Behaviour::Phototaxis => {
                let _ = writeln!(s, "paper (§8.2, table not shown): S ≈ 0.9 with the demonstrator on the left (FL, BL), down to ≈ 0.6 on the right (FR, BR)");
            }
        }
        if t.control {
            let _ = writeln!(s, "S_control: the same trials with a ghost demonstrator (no IR, no contact); social learning is S − S_control");
            let _ = writeln!(s, "S_still: the same trials with a still demonstrator (motors at zero, sensed and colliding as usual): what the learner does when shown no movement");
        }
        s.push('\n');
    }
    s
}

/// The demo-length sweep as plain text, with the paper's numbers underneath.
pub fn sweep(t: &Sweep) -> String {
    let mut s = String::new();
    let mut seen: Vec<Behaviour> = vec![];
    for r in &t.rows {
        if !seen.contains(&r.behaviour) {
            seen.push(r.behaviour);
        }
    }
    for b in seen {
        let _ = writeln!(
            s,
            "Demo-length sweep, demonstrator taught {} ({} reps, seed {}): copy success S and forward fraction fw per L",
            b.name(),
            t.reps,
            t.seed
        );
        let _ = writeln!(s, "{:>4}  {:>11} {:>11} {:>11} {:>11}", "L", "FL S/fw", "FR S/fw", "BL S/fw", "BR S/fw");
        for l in 1..=t.max_len {
            let mut line = format!("{l:>4} ");
            for c in Condition::ALL {
                if let Some(r) = t.rows.iter().find(|r| r.behaviour == b && r.length == l && r.condition == c) {
                    let _ = write!(line, " {:>5.2}/{:<5.2}", r.success, r.forward);
                }
            }
            let _ = writeln!(s, "{line}");
        }
        let _ = writeln!(s, "{:>4}  {:>11} {:>11} {:>11} {:>11}", "L", "FL S 95%", "FR S 95%", "BL S 95%", "BR S 95%");
        for l in 1..=t.max_len {
            let mut line = format!("{l:>4} ");
            for c in Condition::ALL {
                if let Some(r) = t.rows.iter().find(|r| r.behaviour == b && r.length == l && r.condition == c) {
                    let ci =
                        r.counts.interval().map(|(lo, hi)| format!("{lo:.2}-{hi:.2}")).unwrap_or_else(|| "-".into());
                    let _ = write!(line, " {ci:>11}");
                }
            }
            let _ = writeln!(s, "{line}");
        }
        let _ = writeln!(s, "{}", ci_note("a repetition's 8 copy-trials"));
        let _ = writeln!(
            s,
            "paper (I2): {}",
            match b {
                Behaviour::Antiphototaxis => "Fig. 6b: S ≈ 0 for L < 10, rising between 10 and 25, flat after 25; Fig. 7b: backward moves rise with S",
                Behaviour::Phototaxis => "Fig. 6a: S high at every L (phototaxis is the default), a slight drop after L = 10 in FR and BR; Fig. 7a: mostly forward",
            }
        );
        s.push('\n');
    }
    s
}
