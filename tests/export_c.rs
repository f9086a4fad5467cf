//! The C export against mimic's own trajectories (issue #28): a shipped agent's trial is
//! recorded (`mimic trial --npz`: a phase-1 tone trial, and a social repetition whose
//! learner goes from the demo-trial through its 8 copy-trials with one life's state), its
//! controller exported as C and compiled with the system's `cc -std=c99 -Wall -Wextra
//! -Werror -pedantic`, and fed the recorded inputs step by step. The neuron potentials
//! and the motor commands must be mimic's bit for bit: the C step performs mimic's
//! operations in mimic's order (f64 with libm's `exp`; f32 with `sigma32`'s sequence). The
//! one rounding mimic does not do is the f32 controller's `float motors[2]`: mimic keeps
//! the wheel command in f64, the C rounds that same f64 to float once (≤ 6e-8 relative;
//! the issue's bound is 1e-5).

mod common;
mod export_common;

use export_common::{agent_2026, agent_7021, ok, read_npz, Array};
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::Path;
use std::process::Command;

const DRIVER: &str = r#"#include <stdio.h>
#include "ctrl.h"
/* Reads "R" (reset) or "S in0 .. in10"; after each step prints the 16 potentials and the
   two motor commands. */
int main(int argc, char **argv)
{
    FILE *f;
    char op[2];
    mimic_real in[MIMIC_CTRL_INPUTS], m[2];
    double x;
    int k;
    if (argc != 2 || !(f = fopen(argv[1], "r"))) return 2;
    while (fscanf(f, "%1s", op) == 1) {
        if (op[0] == 'R') { mimic_ctrl_reset(); continue; }
        for (k = 0; k < MIMIC_CTRL_INPUTS; k++) {
            if (fscanf(f, "%lf", &x) != 1) return 3;
            in[k] = (mimic_real)x;
        }
        mimic_ctrl_step(in, m);
        for (k = 0; k < MIMIC_CTRL_NEURONS; k++) printf("%.17g ", (double)mimic_ctrl_potentials()[k]);
        printf("%.17g %.17g\n", (double)m[0], (double)m[1]);
    }
    return 0;
}
"#;

/// Exports `genome` as C (under `kernel`, if given) and builds it with the driver; the
/// driver's path.
fn build(genome: &str, kernel: &[&str], dir: &Path) -> std::path::PathBuf {
    let c = dir.join("ctrl.c");
    let mut args = vec!["export", "--genome", genome, "--format", "c", "--out", c.to_str().unwrap()];
    args.extend(kernel);
    ok(&args);
    std::fs::write(dir.join("driver.c"), DRIVER).unwrap();
    let cc = |args: &[&str]| {
        let out = Command::new("cc").current_dir(dir).args(args).output().expect("the system's cc");
        assert!(out.status.success(), "cc {args:?}: {}", String::from_utf8_lossy(&out.stderr));
    };
    cc(&["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", "-c", "ctrl.c"]);
    cc(&["-std=c99", "-O2", "-o", "driver", "driver.c", "ctrl.o", "-lm"]);
    dir.join("driver")
}

/// Which records the controller steps on: (reset before it, record index, robot).
type Plan = Vec<(bool, usize, usize)>;

/// Feeds the recorded inputs of `plan` to the driver and compares; returns the steps
/// compared and the largest relative difference of potentials and of motors.
fn compare(driver: &Path, a: &BTreeMap<String, Array>, plan: &Plan, f32: bool) -> (usize, f64, f64) {
    let r = a["pose"].shape[1] as usize;
    let mut script = String::new();
    for &(reset, rec, robot) in plan {
        if reset {
            script.push_str("R\n");
        }
        let at = |name: &str, w: usize| a[name].numbers()[(rec * r + robot) * w..(rec * r + robot + 1) * w].to_vec();
        let inputs: Vec<f64> = [at("ir", 8), at("light", 2), at("sound", 1)].concat();
        let _ = writeln!(script, "S {}", inputs.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(" "));
    }
    let input = driver.with_file_name("inputs.txt");
    std::fs::write(&input, script).unwrap();
    let out = Command::new(driver).arg(&input).output().unwrap();
    assert!(out.status.success(), "driver: {}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), plan.len());
    let rel = |c: f64, m: f64| if c == m { 0.0 } else { (c - m).abs() / m.abs().max(f64::MIN_POSITIVE) };
    let (mut worst_y, mut worst_m) = (0.0f64, 0.0f64);
    for (line, &(_, rec, robot)) in lines.iter().zip(plan) {
        let got: Vec<f64> = line.split_whitespace().map(|v| v.parse().unwrap()).collect();
        let base = rec * r + robot;
        for (i, &c) in got[..16].iter().enumerate() {
            let want = a["neurons"].numbers()[base * 16 + i];
            worst_y = worst_y.max(rel(c, want));
            assert_eq!(c.to_bits(), want.to_bits(), "y{i} at record {rec}: C {c} mimic {want}");
        }
        for k in 0..2 {
            let want = a["motors"].numbers()[base * 2 + k];
            worst_m = worst_m.max(rel(got[16 + k], want));
            let exact = if f32 { want as f32 as f64 } else { want };
            assert_eq!(
                got[16 + k].to_bits(),
                exact.to_bits(),
                "motor {k} at record {rec}: C {} mimic {want}",
                got[16 + k]
            );
        }
    }
    assert!(worst_y <= 1e-5 && worst_m <= 1e-5, "relative {worst_y:e} {worst_m:e}");
    (plan.len(), worst_y, worst_m)
}

fn record(genome: &str, args: &[&str], kernel: &[&str], npz: &Path) -> BTreeMap<String, Array> {
    let mut v = vec!["trial", "--genome", genome, "--npz", npz.to_str().unwrap()];
    v.extend(args);
    v.extend(kernel);
    ok(&v);
    read_npz(npz)
}

/// The phase-1 tone trial: one robot, reset at the set-up, every step after it.
fn tone_plan(a: &BTreeMap<String, Array>) -> Plan {
    (1..a["step"].shape[0] as usize).map(|rec| (rec == 1, rec, 0)).collect()
}

/// A social repetition's learner: reset at the demo-trial's set-up, then every step of
/// the demo and of each copy-trial (its state carried over, as mimic carries it).
fn learner_plan(a: &BTreeMap<String, Array>) -> Plan {
    let r = a["pose"].shape[1] as usize;
    let (seg, step, role) = (a["segment"].text(), a["step"].numbers(), a["role"].text());
    let mut plan = vec![];
    let mut reset = false;
    for rec in 0..seg.len() {
        let Some(robot) = (0..r).find(|&k| role[rec * r + k] == "learner") else { continue };
        if step[rec] == 0.0 {
            reset |= seg[rec].starts_with("demo");
            continue;
        }
        plan.push((std::mem::take(&mut reset), rec, robot));
    }
    assert!(plan[0].0, "the learner starts at the demo");
    plan
}

#[test]
fn the_c_controller_reproduces_mimics_neurons_and_motors() {
    let tmp = tempfile::tempdir().unwrap();
    let cases: [(&str, String, &[&str]); 4] = [
        ("7021/agent-1 batched (f64)", agent_7021(), &[]),
        ("7021/agent-1 batched-f32", agent_7021(), &["--kernel", "batched-f32"]),
        ("2026/agent-0 scalar (f64)", agent_2026(), &[]),
        ("2026/agent-0 batched-f32", agent_2026(), &["--kernel", "batched-f32"]),
    ];
    for (k, (name, genome, kernel)) in cases.iter().enumerate() {
        let dir = tmp.path().join(format!("case{k}"));
        std::fs::create_dir(&dir).unwrap();
        let driver = build(genome, kernel, &dir);
        let f32 = !kernel.is_empty();
        let tone = record(genome, &["--tone", "--seed", "4"], kernel, &dir.join("tone.npz"));
        let (n, y, m) = compare(&driver, &tone, &tone_plan(&tone), f32);
        eprintln!("{name}: tone trial, {n} steps: max relative difference potentials {y:e}, motors {m:e}");
        let social = ["--social", "anti", "--condition", "FL", "--seed", "2026", "--rep", "3"];
        let s = record(genome, &social, kernel, &dir.join("social.npz"));
        let plan = learner_plan(&s);
        let copies = (0..plan.len()).filter(|&i| s["segment"].text()[plan[i].1].starts_with("copy")).count();
        assert!(copies > 100, "{name}: the copy-trials are compared ({copies} steps)");
        let (n, y, m) = compare(&driver, &s, &plan, f32);
        eprintln!("{name}: social demo + copies, {n} learner steps ({copies} in copies): max relative difference potentials {y:e}, motors {m:e}");
    }
}
