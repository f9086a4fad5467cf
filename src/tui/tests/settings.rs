//! The lab runs each genome under the settings it came with, as the CLI does: a shipped
//! champion under its replication's settings of its phase, a watched run's best under the
//! run's run.ron; the lab's battery gives `mimic post-eval`'s table, and the arena's rings
//! are the genome's goal and antiphototaxis distance.

use crate::tui::batteries::{self, Battery};
use crate::tui::job::JobProgress;
use crate::tui::shipped::{self, NamedGenome};
use crate::tui::stepper::{build, TrialSpec};
use mimic::config::{Config, Kernel};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::Mutex;

const DIR: &str = env!("CARGO_MANIFEST_DIR");

/// Where the file behind a shipped genome's name lies in saved/.
fn saved_path(name: &str) -> PathBuf {
    let name = name.strip_prefix("shipped/").unwrap();
    let saved = Path::new(DIR).join("saved");
    match name.split_once('/') {
        Some((seed, agent)) if agent.starts_with("agent") => {
            saved.join(format!("replications/seed-{seed}/champions/phase2/{agent}.ron"))
        }
        Some((seed, s)) => saved.join(format!("replications/seed-{seed}/champions/phase1/{s}.ron")),
        None => saved.join(format!("{name}.ron")),
    }
}

/// S, E1, E2 of F then B from the CLI's Table 1 CSV of shipped genome `name` at 20
/// repetitions on one thread, with `more` flags.
fn cli_table1(name: &str, more: &[&str]) -> Vec<f64> {
    let tmp = tempfile::tempdir().unwrap();
    let csv = tmp.path().join("t1.csv");
    let out = super::support::mimic()
        .args(["post-eval", "individual", "--reps", "20", "--quiet", "--threads", "1"])
        .args(more)
        .arg("--genome")
        .arg(saved_path(name))
        .arg("--csv")
        .arg(&csv)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&csv).unwrap();
    text.lines()
        .skip(1)
        .flat_map(|l| l.split(',').skip(1).take(3).map(|v| v.parse::<f64>().unwrap()).collect::<Vec<_>>())
        .collect()
}

#[test]
fn shipped_genomes_carry_the_settings_their_saved_files_resolve_to() {
    let genomes = shipped::genomes();
    assert_eq!(genomes.len(), shipped::GENOMES.len(), "every shipped genome parses");
    for g in &genomes {
        let from_file = NamedGenome::load(g.name.clone(), &saved_path(&g.name)).unwrap();
        assert_eq!(from_file.file, g.file, "{}", g.name);
        assert_eq!(from_file.model.cfg, g.model.cfg, "{}: the lab's settings are the CLI's", g.name);
    }
    let kernel = |name: &str| genomes.iter().find(|g| g.name == name).unwrap().model.cfg.kernel;
    // Seed 7021 ran under the batched kernel; seed 2026 before kernels existed (scalar);
    // a genome outside any replication under the defaults.
    assert_eq!(kernel("shipped/7021/agent-1"), Kernel::Batched);
    assert_eq!(kernel("shipped/7021/seed-0"), Kernel::Batched);
    assert_eq!(kernel("shipped/2026/agent-0"), Kernel::Scalar);
    assert_eq!(kernel("shipped/demo"), Config::default().kernel);
    assert_ne!(Config::default().kernel, Kernel::Batched, "else the 7021 check above proves nothing");
    // The lab opens on 7021-controls/agent-3, stepped under its replication's phase-2
    // settings: the batched kernel and the controls fitness.
    let app = super::support::lab(false);
    assert_eq!(app.genomes[0].name, "shipped/7021-controls/agent-3");
    assert_eq!(app.genomes[0].model.cfg.kernel, Kernel::Batched);
    assert_eq!(app.genomes[0].model.cfg.phase2_fitness, mimic::config::Phase2Fitness::Controls);
}

#[test]
fn the_labs_table_1_is_the_clis_for_the_same_genome() {
    let genomes = shipped::genomes();
    let g = &genomes[0];
    let t = batteries::make(Battery::Individual, g, 20, Default::default(), 1)
        .unwrap()
        .run(&Mutex::new(JobProgress::default()), &AtomicBool::new(false))
        .unwrap();
    let cli = cli_table1(&g.name, &[]);
    let lab: Vec<f64> = t.ours[0].values.iter().map(|v| v.unwrap()).collect();
    assert_eq!(lab, cli, "S, E1, E2 of F then B, bit for bit");
    // The table names the settings its numbers were computed under.
    assert!(t.about.ends_with("· 20 repetitions · seed 1 · kernel=Batched, phase2_fitness=Controls"), "{}", t.about);
    // Under other settings the same genome scores differently: the check can fail. (The
    // kernel alone, batched against the default batched-f32, changes no count at 20
    // repetitions of this agent.)
    let mut other = g.clone();
    other.model = mimic::model::Model::new(Config { goal_cm: 8.0, ..g.model.cfg.clone() }).unwrap();
    let d = batteries::make(Battery::Individual, &other, 20, Default::default(), 1)
        .unwrap()
        .run(&Mutex::new(JobProgress::default()), &AtomicBool::new(false))
        .unwrap();
    assert_ne!(d.ours[0].values, t.ours[0].values);
    assert!(d.about.ends_with("· seed 1 · goal_cm=8.0, kernel=Batched, phase2_fitness=Controls"), "{}", d.about);
}

/// The battery form's seed reaches the battery: the lab's Table 1 at seed 7022 is the
/// CLI's `--seed 7022`, bit for bit, not seed 1's, and its header names the seed.
#[test]
fn the_battery_seed_is_the_clis_seed() {
    let genomes = shipped::genomes();
    let g = &genomes[0];
    let lab = |seed| {
        batteries::make(Battery::Individual, g, 20, Default::default(), seed)
            .unwrap()
            .run(&Mutex::new(JobProgress::default()), &AtomicBool::new(false))
            .unwrap()
    };
    let cli = cli_table1(&g.name, &["--seed", "7022"]);
    let t = lab(7022);
    assert_eq!(t.ours[0].values.iter().map(|v| v.unwrap()).collect::<Vec<_>>(), cli);
    assert!(t.about.contains("· 20 repetitions · seed 7022 ·"), "{}", t.about);
    let first = |t: &crate::tui::results::TableView| t.ours[0].values.clone();
    assert_ne!(first(&t), first(&lab(1)), "another seed, other trials");
}

#[test]
fn a_watched_runs_genome_carries_its_run_ron_settings() {
    let tmp = tempfile::tempdir().unwrap();
    let cfg = tmp.path().join("cfg.ron");
    std::fs::write(&cfg, "(population: 6, elite: 1, max_steps: 120, tone_latest_onset: 60, goal_cm: 7.0)").unwrap();
    let run = tmp.path().join("run");
    let out = super::support::mimic()
        .args(["evolve", "--phase", "1", "--seed", "3", "--generations", "1", "--threads", "1", "--quiet", "--config"])
        .arg(&cfg)
        .arg("--out")
        .arg(&run)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let mut app = super::support::lab(false);
    app.runs[0].dir = Some(run.clone());
    app.runs[0].label = "mine".into();
    app.refresh_genomes();
    let g = app.genomes.iter().find(|g| g.name == "run/mine").expect("the run's best is offered");
    assert_eq!((g.model.cfg.goal_cm, g.model.cfg.max_steps, g.model.cfg.population), (7.0, 120, 6));
    // Its best.ron named as a file comes with the same settings (a run.ron beside it); a
    // copy of it outside the run with none (the defaults).
    let best = run.join("best.ron");
    assert_eq!(NamedGenome::load("f".into(), &best).unwrap().model.cfg, g.model.cfg);
    std::fs::copy(&best, tmp.path().join("copy.ron")).unwrap();
    assert_eq!(NamedGenome::load("c".into(), &tmp.path().join("copy.ron")).unwrap().model.cfg, Config::default());
    // Stepped under its settings: the goal ring is 7 cm, the trial 120 steps long, and the
    // arena's legend says so.
    let spec = TrialSpec::default();
    let info = build(&g.model, &g.file, &spec).info();
    assert_eq!((info.goal_cm, info.far_factor, info.max_steps), (7.0, 1.5, 120));
    let i = app.genomes.iter().position(|g| g.name == "run/mine").unwrap();
    app.start_trial(TrialSpec { genome: i, ..TrialSpec::default() });
    app.arena.legend = true;
    let s = super::support::screen(&app, 120, 40);
    assert!(s.contains("the 7 cm goal"), "{s}");
    // The shipped genome's rings stay the paper's 5 cm and 1.5·d0.
    app.start_trial(TrialSpec::default());
    assert!(super::support::screen(&app, 120, 40).contains("the 5 cm goal · large ring: 1.5·d0"));
}
