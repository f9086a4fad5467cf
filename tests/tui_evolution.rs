//! A run started from the lab uses `evolve::run`, checkpoints every generation, stops
//! on request, and `mimic evolve --resume` (here: `run::run`) continues it.

use mimic::evolve::run::{self, RunSpec};
use mimic::evolve::store::RunDir;
use mimic::tui::evolution::{EvoMsg, OwnRun};
use mimic::Config;
use std::sync::atomic::AtomicBool;
use std::sync::mpsc;
use std::time::Duration;

fn spec(generations: u32) -> RunSpec {
    let config = Config { population: 6, ..Config::default() };
    RunSpec { phase: 1, seed: 3, generations, config, seed_genome: None }
}

#[test]
fn a_lab_run_reports_every_generation_stops_and_resumes() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path().join("run");
    let (tx, rx) = mpsc::channel();
    let mut r = OwnRun::start(dir.clone(), &spec(1000), 1, move |m| tx.send(m).unwrap()).unwrap();
    let first = rx.recv_timeout(Duration::from_secs(60)).unwrap();
    assert!(matches!(first, EvoMsg::Progress(p) if p.generation == 0));
    r.stop_and_wait(Duration::from_secs(60));
    let mut last = first;
    while let Ok(m) = rx.try_recv() {
        last = m;
    }
    assert_eq!(last, EvoMsg::Stopped);
    let rd = RunDir::new(&dir);
    let done = rd.read_history().unwrap().len() as u32;
    assert!(done >= 1);
    let cp = run::run(&rd, 1, Some(done + 1), &AtomicBool::new(false), |_| {}).unwrap();
    assert_eq!(cp.generations_done, done + 1, "resumed where the lab stopped");
}
