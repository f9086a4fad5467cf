//! Run directories for the Runs and Fitness panes' tests: real runs in a temp dir
//! (run.ron and checkpoint.ron from `evolve::run::create`, the checkpoint moved on to
//! generation N, history.csv with N rows of made-up numbers and fixed seconds), read by
//! the lab's own watcher, and the panes drawn alone.

use super::support::{code, k, lab};
use crate::tui::app::{row, App};
use crate::tui::layout::PaneKind;
use crate::tui::panes;
use crate::tui::watch::Watcher;
use crossterm::event::KeyCode;
use mimic::evolve::run::{create, RunSpec};
use mimic::evolve::status::State;
use mimic::evolve::store::{Checkpoint, HistoryRow, RunDir, CHECKPOINT_FILE, HISTORY_FILE};
use mimic::io::{load_ron, save_ron};
use mimic::Config;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::Terminal;
use std::path::{Path, PathBuf};

/// A run of `done` of `generations` generations in `dir`, each taking `seconds`.
pub fn make_run(dir: &Path, phase: u8, done: u32, generations: u32, seconds: f64) {
    let config = Config { population: 10, elite: 1, max_steps: 120, tone_latest_onset: 60, ..Config::default() };
    let phase = mimic::Phase::try_from(phase).unwrap();
    let seed_genome = match phase {
        mimic::Phase::One => None,
        mimic::Phase::Two => {
            let g = crate::tui::shipped::genomes().into_iter().find(|g| g.name == "shipped/2026/seed-0").unwrap();
            Some(g.file)
        }
    };
    std::fs::create_dir_all(dir.parent().unwrap()).unwrap();
    create(&RunDir::new(dir), &RunSpec { phase, seed: 7, generations, config, seed_genome }).unwrap();
    let rd = RunDir::new(dir);
    let mut cp: Checkpoint = load_ron(&rd.file(CHECKPOINT_FILE), "checkpoint").unwrap();
    cp.generations_done = done;
    save_ron(&rd.file(CHECKPOINT_FILE), &cp).unwrap();
    let top = 0.3 + 0.6 * done as f64 / generations as f64;
    let rows: Vec<HistoryRow> = (0..done)
        .map(|g| {
            let x = ((g + 1) as f64 / (done - 1) as f64).min(1.0);
            // The best so far (`top`) one generation before the last, whose best is lower.
            let best = if g + 1 == done { top - 0.05 } else { top * x.sqrt() };
            HistoryRow { generation: g, best, mean: best / 2.0, worst: 0.0, seconds }
        })
        .collect();
    rd.save_history(&rows).unwrap();
    if done == generations {
        // A done run shows when it finished (its last write): a fixed moment, 2026-01-01
        // 12:00 UTC (`01-01` in any time zone within ±11 h), so its row is the same any day.
        let when = std::time::UNIX_EPOCH + std::time::Duration::from_secs(1_767_268_800);
        for e in std::fs::read_dir(dir).unwrap() {
            let f = std::fs::File::options().write(true).open(e.unwrap().path()).unwrap();
            f.set_modified(when).unwrap();
        }
    }
}

pub struct Fixture {
    pub _tmp: tempfile::TempDir,
    pub root: PathBuf,
    /// Held by this process: phase1/run-00 is running.
    pub lock: Option<std::fs::File>,
}

/// phase1/run-00 running (60/100, its lock held), phase1/run-01 stopped (30/100),
/// phase1/run-02 done (100/100), phase2/run-00 with a broken history row (error).
pub fn fixture() -> Fixture {
    let tmp = tempfile::tempdir().unwrap();
    let root = tmp.path().to_path_buf();
    make_run(&root.join("phase1/run-00"), 1, 60, 100, 2.0);
    make_run(&root.join("phase1/run-01"), 1, 30, 100, 3.0);
    make_run(&root.join("phase1/run-02"), 1, 100, 100, 1.0);
    make_run(&root.join("phase2/run-00"), 2, 40, 50, 0.5);
    let h = root.join("phase2/run-00").join(HISTORY_FILE);
    let text = std::fs::read_to_string(&h).unwrap().replacen("\n12,", "\n12,zero,", 1);
    std::fs::write(&h, text).unwrap();
    let lock = Some(RunDir::new(root.join("phase1/run-00")).lock().unwrap());
    Fixture { _tmp: tmp, root, lock }
}

/// The lab attached to the fixture, its curves and rows from one poll of its watcher;
/// the temp dir's path in error reasons is written ROOT (snapshots stay the same).
pub fn attached(f: &Fixture) -> (App, Watcher) {
    let mut app = lab(false);
    app.runs.clear();
    let mut w = Watcher::default();
    assert!(w.add(f.root.clone()));
    assert!(app.on_history(w.poll()));
    assert!(app.on_status(w.statuses()));
    let root = f.root.display().to_string();
    for r in &mut app.runs {
        if let Some(State::Error(e)) = r.status.as_mut().map(|s| &mut s.state) {
            *e = e.replace(&root, "ROOT");
        }
    }
    (app, w)
}

pub fn pane(kind: PaneKind, app: &App, w: u16, h: u16) -> Buffer {
    let mut t = Terminal::new(TestBackend::new(w, h)).unwrap();
    t.draw(|f| panes::draw(kind, app, &app.view(), f.area(), f.buffer_mut(), true)).unwrap();
    t.backend().buffer().clone()
}

/// Every cell style that is not the default, as runs per line: `y x0-x1 fg BOLD|REVERSED`.
/// Inside the frame only (the border is the frame's business).
pub fn styles(b: &Buffer) -> String {
    let mut out = String::new();
    for y in 1..b.area.height - 1 {
        let mut x = 1;
        while x < b.area.width - 1 {
            let c = &b[(x, y)];
            let key = (c.fg, c.modifier);
            let x0 = x;
            while x < b.area.width - 1 && (b[(x, y)].fg, b[(x, y)].modifier) == key {
                x += 1;
            }
            if key != (ratatui::style::Color::Reset, ratatui::style::Modifier::empty()) {
                out.push_str(&format!("{y:>2} {x0:>3}-{:<3} {:?} {:?}\n", x - 1, key.0, key.1));
            }
        }
    }
    out
}

pub fn focus(app: &mut App, kind: PaneKind) {
    for _ in 0..app.current_layout().panes().len() {
        if app.focused() == kind {
            return;
        }
        app.key(code(KeyCode::Tab));
    }
    panic!("no {kind:?} pane in {}", app.current_layout().name);
}

/// Two phases with different lengths: phase1/run-00..02 of 100 generations (100, 60 and
/// 30 done), phase2/run-00..01 of 250 (250 and 120 done). No lock is held.
pub fn two_phases() -> Fixture {
    let tmp = tempfile::tempdir().unwrap();
    let root = tmp.path().to_path_buf();
    make_run(&root.join("phase1/run-00"), 1, 100, 100, 1.0);
    make_run(&root.join("phase1/run-01"), 1, 60, 100, 1.0);
    make_run(&root.join("phase1/run-02"), 1, 30, 100, 1.0);
    make_run(&root.join("phase2/run-00"), 2, 250, 250, 1.0);
    make_run(&root.join("phase2/run-01"), 2, 120, 250, 1.0);
    Fixture { _tmp: tmp, root, lock: None }
}

pub fn select(app: &mut App, name: &str) {
    focus(app, PaneKind::Runs);
    for _ in 0..app.runs.len() {
        if row(&app.runs[app.runs_view.sel]).run == name {
            return;
        }
        app.key(k('j'));
    }
    panic!("no row {name}");
}

/// `n` phase-2 runs of 3,000 generations, run-NN with 40 + 10·NN done: young runs, as
/// in the first hour of a replication. No lock is held.
pub fn young(n: u32) -> Fixture {
    let tmp = tempfile::tempdir().unwrap();
    let root = tmp.path().to_path_buf();
    for i in 0..n {
        make_run(&root.join(format!("phase2/run-{i:02}")), 2, 40 + 10 * i, 3000, 1.0);
    }
    Fixture { _tmp: tmp, root, lock: None }
}
