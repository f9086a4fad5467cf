//! A run started from the lab uses `evolve::run`, checkpoints every generation, stops
//! on request, and `mimic evolve --resume` (here: `run::run`) continues it.

use crate::tui::evolution::{EvoMsg, OwnRun};
use mimic::evolve::run::{self, RunSpec};
use mimic::evolve::store::RunDir;
use mimic::Config;
use std::sync::atomic::AtomicBool;
use std::sync::mpsc;
use std::time::Duration;

fn spec(generations: u32) -> RunSpec {
    let config = Config { population: 6, ..Config::default() };
    RunSpec { phase: mimic::Phase::One, seed: 3, generations, config, seed_genome: None }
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

/// `R` in the lab: `OwnRun::resume` continues a stopped run where it stopped, to its
/// target, from the same files as `mimic evolve --resume`; a run whose lock another
/// process holds, or a finished one, is refused before anything starts.
#[test]
fn a_stopped_run_resumes_in_the_lab_and_a_locked_one_is_refused() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path().join("run");
    let (tx, rx) = mpsc::channel();
    let mut r = OwnRun::start(dir.clone(), &spec(4), 1, move |m| tx.send(m).unwrap()).unwrap();
    assert!(matches!(rx.recv_timeout(Duration::from_secs(60)).unwrap(), EvoMsg::Progress(_)));
    r.stop_and_wait(Duration::from_secs(60));
    assert!(r.stopped_at_checkpoint());
    let rd = RunDir::new(&dir);
    let done = rd.read_history().unwrap().len() as u32;
    assert!(done < 4, "stopped before its end");

    let held = rd.lock().unwrap();
    let e = OwnRun::resume(dir.clone(), 1, |_| {}).err().expect("a held lock refuses the resume");
    assert!(e.to_string().contains("another mimic process is evolving this run"), "{e}");
    drop(held);

    let (tx, rx) = mpsc::channel();
    let mut r = OwnRun::resume(dir.clone(), 1, move |m| tx.send(m).unwrap()).unwrap();
    let mut gens = vec![];
    loop {
        match rx.recv_timeout(Duration::from_secs(120)).unwrap() {
            EvoMsg::Progress(p) => gens.push(p.generation),
            EvoMsg::Done => break,
            m => panic!("{m:?}"),
        }
    }
    assert_eq!(gens, (done..4).collect::<Vec<_>>(), "resumed at the checkpoint, on to the target");
    r.stop_and_wait(Duration::from_secs(60));
    assert!(!r.stopped_at_checkpoint(), "it finished");
    assert_eq!(rd.read_history().unwrap().len(), 4);
    let e = OwnRun::resume(dir, 1, |_| {}).err().expect("a finished run is not resumed");
    assert!(e.to_string().contains("finished already"), "{e}");
}
