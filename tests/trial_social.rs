//! `mimic trial --social` records the very repetition the Social battery scores: the
//! trace's copy-trials succeed exactly where `posteval::social` says they do, and the
//! CSV holds every step of every segment, with each robot's role.

use mimic::evolve::store::load_genome;
use mimic::posteval::social::{demo_and_copies, training};
use mimic::task::{Behaviour, Condition};
use mimic::Model;
use std::process::Command;

const GENOME: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/saved/champions/phase1/seed-0.ron");

fn record(args: &[&str], csv: &std::path::Path) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_mimic"))
        .args(["trial", "--genome", GENOME, "--csv", csv.to_str().unwrap()])
        .args(args)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(out.status.success(), "{err}");
    err
}

#[test]
fn the_trace_is_the_batterys_repetition() {
    let t = tempfile::tempdir().unwrap();
    let model = Model::default_model();
    let params = load_genome(std::path::Path::new(GENOME)).unwrap().genes.decode(model.cfg.dt);
    for (b, flag) in [(Behaviour::Antiphototaxis, "anti"), (Behaviour::Phototaxis, "photo")] {
        for (c, rep, ghost) in [(Condition::ALL[1], 3, false), (Condition::ALL[2], 0, true)] {
            let csv = t.path().join(format!("{flag}-{}.csv", c.name()));
            let mut args = vec!["--social", flag, "--condition", c.name(), "--seed", "7"];
            let rep_s = rep.to_string();
            args.extend(["--rep", &rep_s]);
            if ghost {
                args.push("--ghost");
            }
            let err = record(&args, &csv);
            let taught = training(&model, &params, 7, b, c, rep);
            let want = demo_and_copies(&model, &params, 7, b, c, rep, &taught, ghost, None);
            // One summary line per copy-trial, success or failure as the battery counts it.
            let lines: Vec<&str> = err.lines().filter(|l| l.starts_with("copy ")).collect();
            assert_eq!(lines.len(), 8, "{err}");
            for (k, (line, o)) in lines.iter().zip(want.copies.iter()).enumerate() {
                let word = if o.success { "success" } else { "failure" };
                assert!(line.starts_with(&format!("copy {}: {word}, {} steps", k + 1, o.steps)), "{line} vs {o:?}");
            }
            let ok = want.copies.iter().filter(|o| o.success).count();
            assert!(err.contains(&format!("{ok}/8 copy-trials succeeded")), "{err}");
            assert!(err.contains(&format!("demo: {} steps", want.demo.steps)), "{err}");
            // The CSV: segments in order, each from step 0 to its last step, the demo with
            // both robots at every step, the copies with the learner alone.
            let text = std::fs::read_to_string(&csv).unwrap();
            let mut rows = text.lines();
            assert!(rows.next().unwrap().starts_with("segment,role,step,robot,x,y,theta"));
            let mut segs: Vec<(String, Vec<(String, u32)>)> = vec![];
            for r in rows {
                let f: Vec<&str> = r.splitn(4, ',').collect();
                let (seg, role, step) = (f[0].to_string(), f[1].to_string(), f[2].parse::<u32>().unwrap());
                if segs.last().is_none_or(|s| s.0 != seg) {
                    segs.push((seg, vec![]));
                }
                segs.last_mut().unwrap().1.push((role, step));
            }
            let names: Vec<&str> = segs.iter().map(|s| s.0.as_str()).collect();
            let first_demo = names.iter().position(|n| *n == "demo").expect("a demo segment");
            assert!(names[..first_demo].iter().all(|n| n.starts_with("training ")), "{names:?}");
            assert!(names[0].contains("tone") == (b == Behaviour::Antiphototaxis), "{names:?}");
            let copies: Vec<String> = (1..=8).map(|k| format!("copy {k}")).collect();
            assert_eq!(names[first_demo + 1..], copies.iter().map(|s| s.as_str()).collect::<Vec<_>>()[..]);
            let demo = &segs[first_demo].1;
            assert_eq!(demo.len() as u32, 2 * (want.demo.steps + 1));
            for (i, (role, step)) in demo.iter().enumerate() {
                assert_eq!(*step, i as u32 / 2);
                assert_eq!(role, if i % 2 == 0 { "demonstrator" } else { "learner" });
            }
            for (k, o) in want.copies.iter().enumerate() {
                let s = &segs[first_demo + 1 + k].1;
                let steps: Vec<u32> = s.iter().map(|x| x.1).collect();
                assert_eq!(steps, (0..=o.steps).collect::<Vec<_>>(), "copy {}", k + 1);
                assert!(s.iter().all(|x| x.0 == "learner"));
            }
        }
    }
}

#[test]
fn social_flags_are_checked() {
    let t = tempfile::tempdir().unwrap();
    let csv = t.path().join("x.csv");
    let run = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_mimic"))
            .args(["trial", "--genome", GENOME, "--csv", csv.to_str().unwrap()])
            .args(args)
            .output()
            .unwrap()
    };
    let out = run(&["--social", "anti", "--condition", "XX"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("--condition") && err.contains("XX") && err.trim_end().lines().count() == 1, "{err}");
    let out = run(&["--social", "anti", "--demo-length", "0"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--demo-length"));
    // Flags of the social trace without --social, and an individual flag with it, are refused.
    assert!(!run(&["--ghost"]).status.success());
    assert!(!run(&["--social", "anti", "--tone"]).status.success());
    assert!(!csv.exists(), "nothing written for bad input");
}
