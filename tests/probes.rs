//! Probe demonstrators, the decision table and the causal criterion from the outside
//! (issue #26): what the shipped agents do after each kind of demonstration, the
//! `--demonstrator` flag on the batteries, and the shipped summaries' causal counts.

mod common;

use common::output;
use std::path::Path;
use std::process::Output;

fn ok(out: &Output) -> String {
    assert!(out.status.success(), "stderr: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stdout).into_owned()
}

const AGENT_7021: &str = "saved/replications/seed-7021/champions/phase2/agent-1.ron";

/// Seed 7021's shipped best agent does antiphototaxis after a still probe as after a real
/// demonstration, and phototaxis when there is no robot to sense: the decision table
/// shows the presence cue, and the sentence says so.
#[test]
fn the_decision_table_shows_the_shipped_agents_presence_cue() {
    let t = tempfile::tempdir().unwrap();
    let csv = t.path().join("d.csv");
    let args = ["post-eval", "decision", "--genome", AGENT_7021, "--reps", "40", "--seed", "7022"];
    let text = ok(&output(&[&args[..], &["--csv", csv.to_str().unwrap(), "--stops", "2,30", "--quiet"]].concat()));
    assert!(text.contains("What it learnt: antiphototaxis is cued by a robot's presence"), "{text}");
    let body = std::fs::read_to_string(&csv).unwrap();
    let mut lines = body.lines();
    assert_eq!(
        lines.next(),
        Some("condition,shown,photo,anti,neither,photo_lo,photo_hi,anti_lo,anti_hi,neither_lo,neither_hi,copy_trials")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    // 4 conditions × (real photo, real anti, ghost, still, circle, walk, stop-2, stop-30).
    assert_eq!(rows.len(), 32);
    let cell = |c: &str, shown: &str, k: usize| -> f64 {
        let r = rows.iter().find(|r| r[0] == c && r[1] == shown).unwrap_or_else(|| panic!("{c} {shown}"));
        r[2 + k].parse().unwrap()
    };
    for c in ["FL", "FR", "BL", "BR"] {
        for shown in ["real photo", "real anti", "ghost", "still", "circle", "walk", "stop-2", "stop-30"] {
            let sum: f64 = (0..3).map(|k| cell(c, shown, k)).sum();
            assert!((sum - 1.0).abs() < 1e-9, "{c} {shown}: fractions sum to {sum}");
            let r = rows.iter().find(|r| r[0] == c && r[1] == shown).unwrap();
            assert_eq!(r[11], "320", "40 reps × 8 copy-trials");
        }
        assert!(cell(c, "real anti", 1) > 0.8, "{c}: antiphototaxis after a real one");
        assert!(cell(c, "still", 1) > 0.8, "{c}: antiphototaxis after a still probe (the cue)");
        assert!(cell(c, "ghost", 0) > 0.9, "{c}: phototaxis with no robot to sense");
        assert!(cell(c, "real photo", 0) > 0.85, "{c}: phototaxis after a real phototaxis demonstration");
    }
}

/// `--demonstrator` on Table 2 and the sweep: the table names it, differs from the real
/// demonstrator's, and is the same on 1 and 2 threads; with --control it is refused.
#[test]
fn the_batteries_take_every_demonstrator_kind() {
    let base = ["post-eval", "social", "--genome", AGENT_7021, "--behaviour", "anti", "--reps", "20", "--quiet"];
    let real = ok(&output(&base));
    for kind in ["ghost", "still", "circle", "walk", "stop-5"] {
        let one = ok(&output(&[&base[..], &["--demonstrator", kind, "--threads", "1"]].concat()));
        let two = ok(&output(&[&base[..], &["--demonstrator", kind, "--threads", "2"]].concat()));
        assert_eq!(one, two, "{kind}: thread-independent");
        assert_ne!(one, real, "{kind}: another demonstrator, other copies");
    }
    let walk = ok(&output(&[&base[..], &["--demonstrator", "walk"]].concat()));
    assert!(walk.contains("random-walk"), "the table names its demonstrator: {walk}");
    let refused = output(&[&base[..], &["--demonstrator", "walk", "--control"]].concat());
    assert_eq!(refused.status.code(), Some(2));
    let bad = output(&[&base[..], &["--demonstrator", "dancing"]].concat());
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("real, ghost, still, circle, walk or stop-K"));
    let sweep = ["post-eval", "sweep", "--genome", AGENT_7021, "--behaviour", "anti", "--reps", "4", "--max-len", "40"];
    let s_real = ok(&output(&[&sweep[..], &["--quiet"]].concat()));
    let s_walk = ok(&output(&[&sweep[..], &["--quiet", "--demonstrator", "walk"]].concat()));
    assert_ne!(s_real, s_walk);
}

/// Each shipped summary's causal count is the criterion applied to its own runs[], with
/// Wilson's interval, and every run's agent is a genome file `--genome` takes.
#[test]
fn the_shipped_summaries_count_by_both_rules() {
    for seed in ["2026", "7021"] {
        let dir = Path::new("saved/replications").join(format!("seed-{seed}"));
        let s: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
        assert_eq!(s["phase2_fitness"], "paper");
        let runs = s["runs"].as_array().unwrap();
        assert_eq!(runs.len(), 12);
        let f = |r: &serde_json::Value, k: &str| -> Vec<f64> {
            r[k].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
        };
        let (mut causal, mut old) = (0, 0);
        for r in runs {
            let (a, g, st, m) = (f(r, "anti_s"), f(r, "s_control"), f(r, "s_still"), f(r, "s_moving"));
            let pass = (0..4).all(|c| a[c] - g[c] >= 0.8 && a[c] - st[c] >= 0.5 && a[c] - m[c] >= 0.5);
            let pass_old = (0..4).all(|c| a[c] - g[c] >= 0.8);
            assert_eq!(r["imitates_anti"].as_bool(), Some(pass), "seed {seed} run {}", r["run"]);
            causal += pass as u64;
            old += pass_old as u64;
            let run = r["run"].as_u64().unwrap();
            let g = dir.join(format!("agents/run-{run:02}.ron"));
            assert!(g.is_file(), "{}", g.display());
        }
        assert_eq!(s["phase2_runs_imitating_causal"].as_u64(), Some(causal));
        assert_eq!(s["phase2_runs_imitating"].as_u64(), Some(old));
        let p = causal as f64 / 12.0;
        let z2 = 1.959_963_984_540_054f64.powi(2);
        let hi =
            ((p + z2 / 24.0) + 1.959_963_984_540_054 * (p * (1.0 - p) / 12.0 + z2 / 576.0).sqrt()) / (1.0 + z2 / 12.0);
        let ci = s["phase2_runs_imitating_causal_ci"].as_array().unwrap();
        assert!((ci[1].as_f64().unwrap() - hi.min(1.0)).abs() < 1e-9);
        assert!(s["best_agent"]["s_moving"].is_array());
    }
    // An agent file is a genome `--genome` takes (with its replication's phase-2 settings).
    let t = tempfile::tempdir().unwrap();
    let csv = t.path().join("t.csv");
    let g = "saved/replications/seed-7021/agents/run-07.ron";
    ok(&output(&[
        "trial",
        "--genome",
        g,
        "--social",
        "anti",
        "--demonstrator",
        "circle",
        "--csv",
        csv.to_str().unwrap(),
    ]));
    assert!(std::fs::read_to_string(&csv).unwrap().lines().count() > 100);
}
