//! `mimic trial --social` records the very repetition the Social battery scores: the
//! trace's copy-trials succeed exactly where `posteval::social` says they do, and the
//! CSV holds every step of every segment, with each robot's role.

mod common;

use mimic::evolve::store::{load_config, load_genome};
use mimic::posteval::repetition::{demo_and_copies, training, RepSource};
use mimic::task::demo::Demonstrator;
use mimic::task::episode::Rules;
use mimic::task::{Behaviour, Condition};
use mimic::Model;
use std::path::Path;

const DIR: &str = env!("CARGO_MANIFEST_DIR");

fn record(genome: &str, args: &[&str], csv: &Path) -> String {
    let out = common::mimic()
        .args(["trial", "--genome", genome, "--csv", csv.to_str().unwrap()])
        .args(args)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(out.status.success(), "{err}");
    err
}

/// Segments of the CSV in order: (name, [(role, step)]).
fn segments(text: &str) -> Vec<(String, Vec<(String, u32)>)> {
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
    segs
}

/// One repetition traced by the binary against the battery's own outcome of it.
fn check(
    genome: &str,
    config: Option<&str>,
    b: Behaviour,
    c: Condition,
    rep: u32,
    who: Demonstrator,
    t: &Path,
) -> usize {
    // The settings `--genome` comes with (a champion inside saved/replications/ comes with
    // its replication's, for the phase it records), or `--config`'s.
    let resolved = mimic::genome_source::GenomeSource::resolve(Path::new(genome)).unwrap();
    let model = match config {
        Some(p) => Model::new(load_config(Path::new(p)).unwrap()).unwrap(),
        None => Model::new(resolved.settings(None, None).unwrap()).unwrap(),
    }
    .for_batteries();
    let params = load_genome(Path::new(genome)).unwrap().genes.decode(model.cfg.dt);
    let flag = if b == Behaviour::Antiphototaxis { "anti" } else { "photo" };
    let csv = t.join(format!("{flag}-{}-{rep}-{who:?}.csv", c.name()));
    let rep_s = rep.to_string();
    let mut args = vec!["--social", flag, "--condition", c.name(), "--seed", "7", "--rep", &rep_s];
    match who {
        Demonstrator::Real => {}
        Demonstrator::Ghost => args.push("--ghost"),
        Demonstrator::Still => args.push("--still"),
        Demonstrator::StopsAfter(_) => args.push("--stop-after"),
        Demonstrator::Circle => args.extend(["--demonstrator", "circle"]),
        Demonstrator::Walk => args.extend(["--demonstrator", "WALK"]),
    }
    let k = match who {
        Demonstrator::StopsAfter(k) => k.to_string(),
        _ => String::new(),
    };
    if !k.is_empty() {
        args.push(&k);
    }
    if let Some(p) = config {
        args.extend(["--config", p]);
    }
    let err = record(genome, &args, &csv);
    let src = RepSource { seed: 7, behaviour: b, condition: c, rep };
    let taught = training(&model, &params, src);
    let want = demo_and_copies(&model, &params, src, &taught, Rules::battery(&model.cfg, who));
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
    assert!(err.contains(&format!("after {} training trial(s)", taught.trials)), "{err}");
    // The CSV: the training trials, the demo, the 8 copies, in order; every segment from
    // step 0 to its last step once per robot, with its robots' roles.
    let segs = segments(&std::fs::read_to_string(&csv).unwrap());
    let names: Vec<&str> = segs.iter().map(|s| s.0.as_str()).collect();
    let n = taught.trials as usize;
    assert_eq!(names.len(), n + 9, "{names:?}");
    for (k, name) in names[..n].iter().enumerate() {
        assert!(name.starts_with(&format!("training {} (", k + 1)), "{names:?}");
    }
    assert_eq!(names[0].contains("(tone)"), b == Behaviour::Antiphototaxis, "{names:?}");
    assert_eq!(names[n], "demo");
    for k in 0..8 {
        assert_eq!(names[n + 1 + k], format!("copy {}", k + 1));
    }
    for (i, (name, rows)) in segs.iter().enumerate() {
        let roles: &[&str] = if i < n {
            &["demonstrator"]
        } else if i == n {
            &["demonstrator", "learner"]
        } else {
            &["learner"]
        };
        for (j, (role, step)) in rows.iter().enumerate() {
            assert_eq!((role.as_str(), *step), (roles[j % roles.len()], (j / roles.len()) as u32), "{name} row {j}");
        }
        let last = rows.last().unwrap().1;
        if i == n {
            assert_eq!(last, want.demo.steps);
        } else if i > n {
            assert_eq!(last, want.copies[i - n - 1].steps);
        }
    }
    ok
}

#[test]
fn the_trace_is_the_batterys_repetition() {
    let t = tempfile::tempdir().unwrap();
    let seed0 = format!("{DIR}/saved/replications/seed-2026/champions/phase1/seed-0.ron");
    for b in [Behaviour::Antiphototaxis, Behaviour::Phototaxis] {
        for (c, rep, who) in [
            (Condition::ALL[1], 3, Demonstrator::Real),
            (Condition::ALL[2], 0, Demonstrator::Ghost),
            (Condition::ALL[3], 1, Demonstrator::Still),
            (Condition::ALL[0], 2, Demonstrator::StopsAfter(30)),
            (Condition::ALL[1], 4, Demonstrator::Circle),
            (Condition::ALL[2], 5, Demonstrator::Walk),
        ] {
            check(&seed0, None, b, c, rep, who, t.path());
        }
    }
    // The shipped best agent under its own (C-16) settings: the batteries' 600-step demo,
    // and copy-trials that succeed in antiphototaxis only with a real demonstrator.
    let agent = format!("{DIR}/saved/replications/seed-2026/champions/phase2/agent-0.ron");
    let cfg = format!("{DIR}/saved/replications/seed-2026/config-2.ron");
    let mut real = 0;
    for rep in 0..3 {
        real +=
            check(&agent, Some(&cfg), Behaviour::Antiphototaxis, Condition::ALL[0], rep, Demonstrator::Real, t.path());
        assert_eq!(
            check(&agent, Some(&cfg), Behaviour::Antiphototaxis, Condition::ALL[0], rep, Demonstrator::Ghost, t.path()),
            0
        );
    }
    assert!(real > 0, "agent 0 imitated in none of 3 FL repetitions");
}

#[test]
fn social_flags_are_checked() {
    let t = tempfile::tempdir().unwrap();
    let csv = t.path().join("x.csv");
    let genome = format!("{DIR}/saved/replications/seed-2026/champions/phase1/seed-0.ron");
    let run = |args: &[&str]| {
        common::mimic()
            .args(["trial", "--genome", &genome, "--csv", csv.to_str().unwrap()])
            .args(args)
            .output()
            .unwrap()
    };
    let out = run(&["--social", "anti", "--condition", "XX"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("--condition") && err.contains("XX") && err.trim_end().lines().count() == 1, "{err}");
    for l in ["0", "601"] {
        let out = run(&["--social", "anti", "--demo-length", l]);
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("--demo-length") && err.contains(l), "{err}");
    }
    // Flags of the social trace without --social, and an individual flag with it, are refused.
    assert!(!run(&["--ghost"]).status.success());
    assert!(!run(&["--social", "anti", "--tone"]).status.success());
    assert!(!csv.exists(), "nothing written for bad input");
}
