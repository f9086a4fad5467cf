//! A deterministic lab for screen and key tests: the shipped genome paused at step 80,
//! two watched runs with made-up curves, one finished table. No clocks anywhere.

use crate::tui::app::{App, RunCurve, RunState};
use crate::tui::layout::load_all;
use crate::tui::results::{Row, TableKind, TableView};
use crate::tui::shipped;
use crate::tui::theme::Theme;
use mimic::evolve::store::HistoryRow;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::Terminal;
use std::path::PathBuf;
use std::process::Command;

/// The `mimic` binary beside this test binary (target/debug/mimic; `cargo test` builds it
/// for the tests in tests/, and `CARGO_BIN_EXE_mimic` is set only for those).
pub fn mimic() -> Command {
    let exe = std::env::current_exe().unwrap();
    let bin: PathBuf = exe.parent().and_then(|deps| deps.parent()).unwrap().join("mimic");
    assert!(bin.exists(), "{} missing: run `cargo test` (it builds the binary)", bin.display());
    Command::new(bin)
}

pub fn curve(label: &str, phase: u8, n: u32, generations: u32, state: RunState) -> RunCurve {
    let rows = (0..n)
        .map(|g| {
            let x = g as f64 / generations as f64;
            HistoryRow { generation: g, best: 0.2 + 0.6 * x.sqrt(), mean: 0.1 + 0.4 * x, worst: 0.0, seconds: 1.0 }
        })
        .collect();
    RunCurve {
        label: label.into(),
        dir: None,
        phase: mimic::Phase::try_from(phase).unwrap(),
        generations,
        rows,
        state,
        eta_seconds: Some(754.0),
        own: None,
        status: None,
    }
}

pub fn lab(ascii: bool) -> App {
    let (layouts, errs) = load_all(None);
    assert!(errs.is_empty());
    let mut app = App::new(shipped::genomes(), layouts, Theme::plain(), ascii);
    app.stepper.playing = false;
    for _ in 0..80 {
        app.stepper.forward();
    }
    app.runs.push(curve("phase1-seed7", 1, 60, 100, RunState::Running));
    app.runs.push(curve("replicate/run-03", 1, 100, 100, RunState::Done));
    app.tables.all[0] = TableView {
        kind: TableKind::Individual,
        about: "shipped/demo · 1000 repetitions".into(),
        ours: vec![Row {
            label: "demo".into(),
            values: [0.91, 0.05, 0.04, 0.88, 0.07, 0.05].map(Some).to_vec(),
            ..Default::default()
        }],
    };
    app
}

/// The buffer as plain text, one line per row.
pub fn text(b: &Buffer) -> String {
    let mut s = String::new();
    for y in 0..b.area.height {
        for x in 0..b.area.width {
            s.push_str(b[(x, y)].symbol());
        }
        s.push('\n');
    }
    s
}

pub fn screen(app: &App, w: u16, h: u16) -> String {
    let mut t = Terminal::new(TestBackend::new(w, h)).unwrap();
    t.draw(|f| crate::tui::render::draw(app, f.area(), f.buffer_mut())).unwrap();
    text(t.backend().buffer())
}

/// A lab with one run it started itself, still evolving.
pub fn lab_with_own_run() -> App {
    let mut a = lab(false);
    let mut own = curve("phase1-seed1-g200", 1, 3, 200, RunState::Running);
    own.own = Some(0);
    a.runs.push(own);
    a
}

/// A key press with no modifier.
pub fn k(c: char) -> crossterm::event::KeyEvent {
    code(crossterm::event::KeyCode::Char(c))
}

/// A key press of `c` with no modifier.
pub fn code(c: crossterm::event::KeyCode) -> crossterm::event::KeyEvent {
    crossterm::event::KeyEvent::new(c, crossterm::event::KeyModifiers::NONE)
}
