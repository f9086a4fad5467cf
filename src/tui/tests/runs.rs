//! The Runs pane: one row per run with the state `evolve::status` gives it (a held lock is
//! `running`, an unfinished run nobody writes `stopped`, a finished one `done`, a broken
//! history `error` with its reason), snapshots at 80×24 and 160×48 with and without
//! colour, and its keys: sort, filter, select (which moves the Fitness highlight).
//!
//! The runs are real run directories in a temp dir (run.ron and checkpoint.ron from
//! `evolve::run::create`, the checkpoint moved on to generation N, history.csv with N
//! rows of made-up numbers and fixed seconds), read by the lab's own watcher.

use super::support::{code, k, lab, screen, text};
use crate::tui::app::{row, App, RunSort};
use crate::tui::layout::PaneKind;
use crate::tui::panes;
use crate::tui::theme::Theme;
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
fn make_run(dir: &Path, phase: u8, done: u32, generations: u32, seconds: f64) {
    let config = Config { population: 10, elite: 1, max_steps: 120, tone_latest_onset: 60, ..Config::default() };
    let phase = mimic::Phase::try_from(phase).unwrap();
    let seed_genome = match phase {
        mimic::Phase::One => None,
        mimic::Phase::Two => Some(crate::tui::shipped::genomes()[0].file.clone()),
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

struct Fixture {
    _tmp: tempfile::TempDir,
    root: PathBuf,
    /// Held by this process: phase1/run-00 is running.
    lock: Option<std::fs::File>,
}

/// phase1/run-00 running (60/100, its lock held), phase1/run-01 stopped (30/100),
/// phase1/run-02 done (100/100), phase2/run-00 with a broken history row (error).
fn fixture() -> Fixture {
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
fn attached(f: &Fixture) -> (App, Watcher) {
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

fn pane(kind: PaneKind, app: &App, w: u16, h: u16) -> Buffer {
    let mut t = Terminal::new(TestBackend::new(w, h)).unwrap();
    t.draw(|f| panes::draw(kind, app, &app.view(), f.area(), f.buffer_mut(), true)).unwrap();
    t.backend().buffer().clone()
}

/// Every cell style that is not the default, as runs per line: `y x0-x1 fg BOLD|REVERSED`.
/// Inside the frame only (the border is the frame's business).
fn styles(b: &Buffer) -> String {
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

fn names(app: &App) -> Vec<String> {
    panes::runs::order(&app.runs, &app.runs_view).iter().map(|&i| row(&app.runs[i]).run).collect()
}

fn focus(app: &mut App, kind: PaneKind) {
    for _ in 0..app.current_layout().panes().len() {
        if app.focused() == kind {
            return;
        }
        app.key(code(KeyCode::Tab));
    }
    panic!("no {kind:?} pane in {}", app.current_layout().name);
}

/// The four states, each on its run's line, with the columns of `mimic status`; nothing
/// is sent again while nothing changes (no redraw: the lab stays at 0 B/s), and the row
/// changes when the lock is let go.
#[test]
fn running_stopped_done_and_error_rows() {
    let mut f = fixture();
    let (mut app, mut w) = attached(&f);
    let s = text(&pane(PaneKind::Runs, &app, 160, 12));
    let line =
        |name: &str| s.lines().find(|l| l.contains(name)).unwrap_or_else(|| panic!("{name} in\n{s}")).to_string();
    assert!(line("phase1/run-00").contains("60/100") && line("phase1/run-00").contains(" running"), "{s}");
    // ETA at the recent pace: 40 generations of 2 s.
    assert!(line("phase1/run-00").contains("1m20s") && line("phase1/run-00").contains("2.00"), "{s}");
    assert!(line("phase1/run-01").contains("30/100") && line("phase1/run-01").contains(" stopped "), "{s}");
    assert!(line("phase1/run-02").contains("100/100") && line("phase1/run-02").contains(" done "), "{s}");
    let broken = line("phase2/run-00");
    assert!(broken.contains("error: ROOT/phase2/run-00/history.csv: line 14"), "{s}");
    // best is the best so far (0.66), not the last generation's (0.61).
    assert!(line("phase1/run-00").contains("0.660") && !line("phase1/run-00").contains("0.610"), "{s}");
    assert!(w.poll().is_empty() && w.statuses().is_empty(), "nothing changed, nothing sent");
    f.lock = None;
    let st = w.statuses();
    assert_eq!(st.len(), 1, "{st:?}");
    assert!(app.on_status(st));
    let s = text(&pane(PaneKind::Runs, &app, 160, 12));
    assert!(s.lines().any(|l| l.contains("phase1/run-00") && l.contains("stopped")), "{s}");
}

#[test]
fn runs_pane_snapshots() {
    let f = fixture();
    let (mut app, _w) = attached(&f);
    app.run_sel = 0;
    for (w, h) in [(80, 24), (160, 48)] {
        for color in [false, true] {
            app.theme = Theme::new(color);
            let b = pane(PaneKind::Runs, &app, w, h);
            let name = format!("runs_{w}x{h}{}", if color { "" } else { "_no_color" });
            insta::assert_snapshot!(name, format!("{}\n{}", text(&b), styles(&b)));
        }
    }
    // Narrow (the default layout's right column at 80×24): the columns that matter stay.
    app.theme = Theme::plain();
    insta::assert_snapshot!("runs_36x8_no_color", text(&pane(PaneKind::Runs, &app, 36, 8)));
}

/// The lab attached to the fixture, in the default and monitor layouts, at 80×24: the
/// Runs pane is there and every other pane keeps its content.
#[test]
fn layouts_with_runs_at_80x24() {
    let f = fixture();
    let (mut app, _w) = attached(&f);
    for l in ["default", "monitor"] {
        assert!(app.set_layout(l));
        assert!(app.current_layout().panes().contains(&PaneKind::Runs), "{l}");
        let s = screen(&app, 80, 24);
        insta::assert_snapshot!(format!("attached_{l}_80x24"), s);
    }
    // The monitor's Runs pane (half of 80 columns) keeps the ETA, the one number a
    // watcher waits for, before s/gen.
    let b = pane(PaneKind::Runs, &app, 40, 12);
    let head = text(&b).lines().nth(1).unwrap().to_string();
    assert!(head.contains("ETA") && head.contains("best") && head.contains("gen"), "{}", text(&b));
}

#[test]
fn sort_keys_cycle_the_columns() {
    let f = fixture();
    let (mut app, _w) = attached(&f);
    focus(&mut app, PaneKind::Runs);
    assert_eq!(names(&app), ["phase1/run-00", "phase1/run-01", "phase1/run-02", "phase2/run-00"]);
    app.key(k('>'));
    assert_eq!(app.runs_view.sort, RunSort::State);
    assert_eq!(names(&app), ["phase1/run-00", "phase1/run-01", "phase2/run-00", "phase1/run-02"]);
    app.key(k('>'));
    assert_eq!(app.runs_view.sort, RunSort::Best);
    // Best so far: 0.9 (done), 0.66, 0.48; the broken run has none.
    assert_eq!(names(&app), ["phase1/run-02", "phase1/run-00", "phase1/run-01", "phase2/run-00"]);
    app.key(k('>'));
    assert_eq!(app.runs_view.sort, RunSort::Generation);
    assert_eq!(names(&app)[0], "phase1/run-02");
    app.key(k('>'));
    assert_eq!(app.runs_view.sort, RunSort::Eta);
    // Soonest first: done (finished), running (80 s); stopped and broken have none.
    assert_eq!(&names(&app)[..2], ["phase1/run-02", "phase1/run-00"]);
    let s = text(&pane(PaneKind::Runs, &app, 160, 12));
    assert!(s.contains("ETA▾") && s.contains("sort ETA"), "{s}");
    app.key(k('>'));
    assert_eq!(app.runs_view.sort, RunSort::Name);
    app.key(k('<'));
    assert_eq!(app.runs_view.sort, RunSort::Eta);
}

#[test]
fn slash_filters_by_name_and_esc_clears() {
    let f = fixture();
    let (mut app, _w) = attached(&f);
    focus(&mut app, PaneKind::Runs);
    app.key(k('/'));
    for c in "phase2".chars() {
        app.key(k(c));
    }
    assert_eq!(names(&app), ["phase2/run-00"]);
    assert_eq!(row(&app.runs[app.run_sel]).run, "phase2/run-00", "the selection follows the filter");
    app.key(k('q'));
    assert!(!app.quit, "q types into the filter");
    app.key(code(KeyCode::Backspace));
    app.key(code(KeyCode::Enter));
    assert!(!app.runs_view.typing);
    let s = text(&pane(PaneKind::Runs, &app, 80, 12));
    assert!(s.contains("1/4") && s.contains("/phase2") && !s.contains("phase1/"), "{s}");
    app.key(k('q'));
    assert!(app.quit, "after Enter, keys are keys again");
    app.quit = false;
    app.key(code(KeyCode::Esc));
    assert_eq!(app.runs_view.filter, "");
    assert_eq!(names(&app).len(), 4);
    // Nothing matches: said so.
    app.key(k('/'));
    app.key(k('z'));
    let s = text(&pane(PaneKind::Runs, &app, 80, 12));
    assert!(s.contains("no run's name contains \"z\""), "{s}");
}

/// The cells of the Fitness pane drawn in the highlight marker (half blocks).
fn highlighted(b: &Buffer) -> Vec<(u16, u16)> {
    let mut v = vec![];
    for y in 0..b.area.height {
        for x in 0..b.area.width {
            if matches!(b[(x, y)].symbol(), "▀" | "▄" | "█") {
                v.push((x, y));
            }
        }
    }
    v
}

/// j/k move the selection in the pane's order; the selected run's curve is the one in
/// half blocks, under NO_COLOR too, and the legend marks it ▶; Enter focuses Fitness.
#[test]
fn selection_moves_the_highlighted_curve() {
    let f = fixture();
    let (mut app, _w) = attached(&f);
    assert!(app.set_layout("monitor"));
    focus(&mut app, PaneKind::Runs);
    app.key(k('>')); // by state: run-00, run-01, phase2/run-00, run-02
    app.run_sel = 0;
    let before = pane(PaneKind::Fitness, &app, 160, 40);
    let hb = highlighted(&before);
    assert!(!hb.is_empty(), "{}", text(&before));
    assert!(text(&before).contains("▶ p1/run-00 best"), "{}", text(&before));
    app.key(k('j'));
    assert_eq!(row(&app.runs[app.run_sel]).run, "phase1/run-01");
    app.key(code(KeyCode::Down));
    assert_eq!(row(&app.runs[app.run_sel]).run, "phase2/run-00");
    app.key(k('k'));
    app.key(code(KeyCode::Up));
    app.key(code(KeyCode::Up));
    assert_eq!(row(&app.runs[app.run_sel]).run, "phase1/run-02", "wraps");
    app.key(k('j'));
    app.key(k('j'));
    let after = pane(PaneKind::Fitness, &app, 160, 40);
    let s = text(&after);
    assert!(s.contains("▶ p1/run-01 best") && !s.contains("▶ p1/run-00"), "{s}");
    assert!(!highlighted(&after).is_empty() && highlighted(&after) != hb, "another curve in half blocks");
    // In colour, the half blocks are the selected run's colours, the others grey.
    app.theme = Theme::new(true);
    let b = pane(PaneKind::Fitness, &app, 160, 40);
    let (cb, cm) = app.theme.run(app.run_sel);
    assert!(highlighted(&b).iter().all(|&(x, y)| [cb, cm].contains(&b[(x, y)].fg)));
    let grey = (0..40).flat_map(|y| (0..160).map(move |x| (x, y))).filter(|&(x, y)| {
        let c = &b[(x, y)];
        c.fg == app.theme.dimmed_run() && ('\u{2801}'..='\u{28ff}').contains(&c.symbol().chars().next().unwrap())
    });
    assert!(grey.count() > 0, "the other runs in grey braille");
    app.key(code(KeyCode::Enter));
    assert_eq!(app.focused(), PaneKind::Fitness);
    assert_eq!(row(&app.runs[app.run_sel]).run, "phase1/run-01");
}

#[test]
fn attach_opens_on_the_runs_pane() {
    let f = fixture();
    let app =
        crate::tui::build_app(&crate::tui::Options { attach: vec![f.root.clone()], ..Default::default() }).unwrap();
    assert_eq!(app.focused(), PaneKind::Runs);
    let app = crate::tui::build_app(&crate::tui::Options::default()).unwrap();
    assert_eq!(app.focused(), PaneKind::Arena);
}

// ---- Curves by phase (#15 item 2) ----

/// Two phases with different lengths: phase1/run-00..02 of 100 generations (100, 60 and
/// 30 done), phase2/run-00..01 of 250 (250 and 120 done). No lock is held.
fn two_phases() -> Fixture {
    let tmp = tempfile::tempdir().unwrap();
    let root = tmp.path().to_path_buf();
    make_run(&root.join("phase1/run-00"), 1, 100, 100, 1.0);
    make_run(&root.join("phase1/run-01"), 1, 60, 100, 1.0);
    make_run(&root.join("phase1/run-02"), 1, 30, 100, 1.0);
    make_run(&root.join("phase2/run-00"), 2, 250, 250, 1.0);
    make_run(&root.join("phase2/run-01"), 2, 120, 250, 1.0);
    Fixture { _tmp: tmp, root, lock: None }
}

fn select(app: &mut App, name: &str) {
    focus(app, PaneKind::Runs);
    for _ in 0..app.runs.len() {
        if row(&app.runs[app.run_sel]).run == name {
            return;
        }
        app.key(k('j'));
    }
    panic!("no row {name}");
}

/// The Fitness pane's title and its x axis's labels (the line under the axis).
fn title_and_x_labels(b: &Buffer) -> (String, String) {
    let s = text(b);
    let lines: Vec<&str> = s.lines().collect();
    (lines[0].to_string(), lines[lines.len() - 2].to_string())
}

fn numbers(line: &str) -> Vec<u64> {
    line.split(|c: char| !c.is_ascii_digit()).filter(|w| !w.is_empty()).map(|w| w.parse().unwrap()).collect()
}

/// The pane draws only the selected run's phase, on that phase's generations: selecting a
/// phase-1 row after a phase-2 one switches the title, the axis and the curves.
#[test]
fn the_fitness_pane_shows_the_selected_runs_phase_only() {
    let f = two_phases();
    let (mut app, _w) = attached(&f);
    assert!(app.set_layout("monitor"));
    select(&mut app, "phase2/run-01");
    for (w, h) in [(80, 24), (160, 48)] {
        let b = pane(PaneKind::Fitness, &app, w, h);
        let (title, x) = title_and_x_labels(&b);
        assert!(title.contains("phase 2 · 2 runs"), "{}", text(&b));
        assert_eq!(*numbers(&x).last().unwrap(), 250, "{}", text(&b));
    }
    let s = text(&pane(PaneKind::Fitness, &app, 160, 48));
    assert!(s.contains("▶ p2/run-01 best") && s.contains("p2/run-00 best") && !s.contains("p1/"), "{s}");
    // k: up to phase2/run-00, then up again to the last phase-1 row.
    app.key(k('k'));
    assert!(text(&pane(PaneKind::Fitness, &app, 80, 24)).contains("phase 2 · 2 runs"));
    app.key(k('k'));
    assert_eq!(row(&app.runs[app.run_sel]).run, "phase1/run-02");
    for (w, h) in [(80, 24), (160, 48)] {
        let b = pane(PaneKind::Fitness, &app, w, h);
        let (title, x) = title_and_x_labels(&b);
        assert!(title.contains("phase 1 · 3 runs"), "{}", text(&b));
        let n = numbers(&x);
        assert_eq!(*n.last().unwrap(), 100, "{}", text(&b));
        assert!(!n.contains(&250) && !n.contains(&125), "{}", text(&b));
    }
    let s = text(&pane(PaneKind::Fitness, &app, 160, 48));
    assert!(s.contains("▶ p1/run-02 best") && s.contains("p1/run-00 best") && !s.contains("p2/"), "{s}");
    // The y axis is fitness 0–1 at both sizes.
    for (w, h) in [(80, 24), (160, 48)] {
        let s = text(&pane(PaneKind::Fitness, &app, w, h));
        let lines: Vec<&str> = s.lines().collect();
        assert!(lines[1].starts_with("│1"), "{s}");
        assert!(lines[lines.len() - 4].starts_with("│0"), "{s}");
    }
}

/// Cells below the title whose glyph `f` accepts.
fn count(b: &Buffer, f: impl Fn(&str) -> bool) -> usize {
    (1..b.area.height).flat_map(|y| (0..b.area.width).map(move |x| (x, y))).filter(|&p| f(b[p].symbol())).count()
}

fn braille(s: &str) -> bool {
    s.chars().next().is_some_and(|c| ('\u{2801}'..='\u{28ff}').contains(&c))
}

/// `g` (from the Runs pane and from Fitness) toggles the aggregate: the median in
/// braille, the quartiles in `·`, the top run's best in `•`, the selected run's best in
/// half blocks — four markers, so under NO_COLOR they are told apart — and no run's mean.
#[test]
fn g_toggles_the_aggregate_of_the_phase() {
    let f = two_phases();
    let (mut app, _w) = attached(&f);
    assert!(app.set_layout("monitor"));
    select(&mut app, "phase1/run-01");
    app.theme = Theme::plain();
    let runs = pane(PaneKind::Fitness, &app, 160, 48);
    assert_eq!(count(&runs, |s| s == "·"), 0);
    app.key(k('g'));
    assert_eq!(app.fitness_aggregate, Some(true));
    let b = pane(PaneKind::Fitness, &app, 160, 48);
    let s = text(&b);
    assert!(s.contains("phase 1 · median of 3 runs · p1/run-01"), "{s}");
    for name in ["median best", "top of runs", "3rd quartile", "1st quartile", "▶ p1/run-01 best"] {
        assert!(s.contains(name), "{name} in\n{s}");
    }
    let body: String = s.lines().skip(1).collect();
    assert!(!body.contains(" mean") && !body.contains("p1/run-00"), "{s}");
    assert!(count(&b, |s| s == "·") > 20, "{s}");
    assert!(count(&b, |s| s == "•") > 20, "{s}");
    assert!(count(&b, braille) > 20, "{s}");
    assert!(count(&b, |s| matches!(s, "▀" | "▄" | "█")) > 20, "{s}");
    assert_eq!(title_and_x_labels(&b).1, title_and_x_labels(&runs).1, "the same axis");
    // Phase 2's aggregate on phase 2's axis.
    app.key(k('j'));
    app.key(k('j'));
    let b = pane(PaneKind::Fitness, &app, 160, 48);
    assert!(text(&b).contains("phase 2 · median of 2 runs"), "{}", text(&b));
    assert_eq!(*numbers(&title_and_x_labels(&b).1).last().unwrap(), 250);
    // From the Fitness pane too; and back.
    focus(&mut app, PaneKind::Fitness);
    app.key(k('g'));
    assert_eq!(app.fitness_aggregate, Some(false));
    app.key(k('g'));
    assert_eq!(app.fitness_aggregate, Some(true));
}

/// The curves of a phase, one by one and in aggregate, at 80×24 and 160×48, with and
/// without colour (the styles show what the colour adds; the glyphs are the same).
#[test]
fn curve_snapshots_by_phase() {
    let f = two_phases();
    let (mut app, _w) = attached(&f);
    select(&mut app, "phase1/run-01");
    for aggregate in [false, true] {
        app.fitness_aggregate = Some(aggregate);
        for (w, h) in [(80, 24), (160, 48)] {
            for color in [false, true] {
                app.theme = Theme::new(color);
                let b = pane(PaneKind::Fitness, &app, w, h);
                let name = format!(
                    "curves_{}_{w}x{h}{}",
                    if aggregate { "aggregate" } else { "runs" },
                    if color { "" } else { "_no_color" }
                );
                insta::assert_snapshot!(name, format!("{}\n{}", text(&b), styles(&b)));
            }
        }
    }
}

/// `R` in the Runs pane resumes the selected run only if it is stopped; on any other row
/// it says why in the status line, and queues nothing.
#[test]
fn r_resumes_only_a_stopped_run() {
    let f = fixture();
    let (mut app, _w) = attached(&f);
    select(&mut app, "phase1/run-00");
    app.key(k('R'));
    assert!(app.requests.is_empty());
    assert_eq!(app.notice.as_deref(), Some("phase1/run-00 is running: only a stopped or killed run can be resumed"));
    let s = screen(&app, 80, 24);
    assert!(s.contains("phase1/run-00 is running: only a stopped"), "the status line says why:\n{s}");
    select(&mut app, "phase1/run-02");
    app.key(k('R'));
    assert!(app.requests.is_empty());
    assert!(app.notice.as_deref().unwrap().contains("is done: only a stopped or killed run"), "{:?}", app.notice);
    select(&mut app, "phase1/run-01");
    app.key(k('R'));
    assert_eq!(app.requests, vec![crate::tui::app::Request::ResumeRun(f.root.join("phase1/run-01"))]);
    // Once resumed here, it is the lab's own run, evolving (q then asks).
    app.requests.clear();
    app.mark_own(&f.root.join("phase1/run-01"), 0);
    assert_eq!(app.own_alive(), vec!["phase1/run-01".to_string()]);
    app.key(k('q'));
    assert!(!app.quit, "q asks while the resumed run evolves");
}

/// A history replaced by another run's longer one (issue #14) is read again from the
/// start, not spliced onto the old rows, and the lab says so on the status line.
#[test]
fn a_replaced_history_is_read_again_and_the_lab_says_so() {
    let f = fixture();
    let (mut app, mut w) = attached(&f);
    let label = |p: &str| app.runs.iter().position(|r| r.dir.as_deref() == Some(f.root.join(p).as_path())).unwrap();
    let (i, longer) = (label("phase1/run-01"), label("phase1/run-02"));
    assert_eq!(app.runs[i].rows.len(), 30);
    assert!(app.notice.is_none(), "{:?}", app.notice);
    let other = std::fs::read(f.root.join("phase1/run-02").join(HISTORY_FILE)).unwrap();
    std::fs::write(f.root.join("phase1/run-01").join(HISTORY_FILE), other).unwrap();
    app.on_history(w.poll());
    let r = &app.runs[i];
    assert_eq!(r.rows.len(), 100, "read again from the start, not 30 old rows + 70 of the other run's");
    assert_eq!(r.rows, app.runs[longer].rows, "the new file's rows, in order");
    let notice = app.notice.clone().unwrap_or_default();
    assert!(notice.contains("history.csv was replaced") && notice.contains(&r.label), "{notice}");
}

// ---- Curves that scale (#27 item 3) ----

/// `n` phase-2 runs of 3,000 generations, run-NN with 40 + 10·NN done: young runs, as
/// in the first hour of a replication. No lock is held.
fn young(n: u32) -> Fixture {
    let tmp = tempfile::tempdir().unwrap();
    let root = tmp.path().to_path_buf();
    for i in 0..n {
        make_run(&root.join(format!("phase2/run-{i:02}")), 2, 40 + 10 * i, 3000, 1.0);
    }
    Fixture { _tmp: tmp, root, lock: None }
}

/// The rightmost column of the pane's inside that holds any curve cell (braille, half
/// block, `·` or `•`), left of the border.
fn rightmost_curve(b: &Buffer) -> u16 {
    let mut right = 0;
    for y in 1..b.area.height - 2 {
        for x in 1..b.area.width - 1 {
            let s = b[(x, y)].symbol();
            if braille(s) || matches!(s, "▀" | "▄" | "█" | "•") {
                right = right.max(x);
            }
        }
    }
    right
}

/// The x axis spans the data, not the target: two runs at 40 and 50 of 3,000 generations
/// fill the pane's width, and the end label names the target beside the data's end.
#[test]
fn the_x_axis_spans_the_data_and_names_the_target() {
    let f = young(2);
    let (mut app, _w) = attached(&f);
    assert!(app.set_layout("monitor"));
    select(&mut app, "phase2/run-01");
    for (w, h) in [(80, 24), (160, 48)] {
        let b = pane(PaneKind::Fitness, &app, w, h);
        let (_, x) = title_and_x_labels(&b);
        assert!(x.trim_end_matches('│').trim_end().ends_with("50/3000"), "{}", text(&b));
        assert!(rightmost_curve(&b) >= w - 4, "the curves reach the right edge:\n{}", text(&b));
    }
    // Once a run is done, the axis ends at the target itself.
    let f = two_phases();
    let (mut app, _w) = attached(&f);
    select(&mut app, "phase2/run-01");
    let (_, x) = title_and_x_labels(&pane(PaneKind::Fitness, &app, 160, 48));
    assert!(x.contains("250") && !x.contains("/250"), "{x}");
}

/// The Runs pane's filter reaches the plot: only the listed runs are drawn and counted.
#[test]
fn the_runs_filter_reaches_the_fitness_pane() {
    let f = young(3);
    let (mut app, _w) = attached(&f);
    focus(&mut app, PaneKind::Runs);
    app.key(k('/'));
    for c in "run-01".chars() {
        app.key(k(c));
    }
    app.key(code(KeyCode::Enter));
    let s = text(&pane(PaneKind::Fitness, &app, 160, 48));
    assert!(s.contains("phase 2 · 1 run ·"), "{s}");
    assert!(s.contains("p2/run-01 best") && !s.contains("p2/run-00") && !s.contains("p2/run-02"), "{s}");
    app.key(code(KeyCode::Esc));
    assert!(text(&pane(PaneKind::Fitness, &app, 160, 48)).contains("phase 2 · 3 runs"));
}

/// Past AGGREGATE_PAST runs the aggregate is drawn without asking; `g` then shows every
/// run, and `g` again the aggregate. At 80×24, where no legend fits, the foot says what
/// each line is, and it names the selected run.
#[test]
fn many_runs_are_drawn_in_aggregate_with_a_key_at_80x24() {
    let n = panes::fitness::AGGREGATE_PAST as u32 + 4;
    let f = young(n);
    let (mut app, _w) = attached(&f);
    select(&mut app, "phase2/run-03");
    assert_eq!(app.fitness_aggregate, None);
    let s = text(&pane(PaneKind::Fitness, &app, 160, 48));
    assert!(s.contains(&format!("phase 2 · median of {n} runs")), "{s}");
    for name in ["median best", "top of runs", "3rd quartile", "1st quartile", "▶ p2/run-03 best"] {
        assert!(s.contains(name), "{name} in\n{s}");
    }
    app.key(k('g'));
    assert_eq!(app.fitness_aggregate, Some(false));
    let s = text(&pane(PaneKind::Fitness, &app, 160, 48));
    assert!(s.contains(&format!("phase 2 · {n} runs")), "{s}");
    app.key(k('g'));
    assert_eq!(app.fitness_aggregate, Some(true));
    // 80x24, the default layout's Fitness pane (36×8 with its frame): the key on the foot.
    let b = pane(PaneKind::Fitness, &app, 36, 8);
    let foot = text(&b).lines().last().unwrap().to_string();
    assert!(foot.contains("median") && foot.contains("IQR") && foot.contains("top"), "{}", text(&b));
    app.fitness_aggregate = Some(false);
    let b = pane(PaneKind::Fitness, &app, 36, 8);
    let foot = text(&b).lines().last().unwrap().to_string();
    assert!(foot.contains("▀ p2/run-03"), "{}", text(&b));
    insta::assert_snapshot!(
        "curves_12_runs_aggregate_80x24",
        screen(
            &{
                app.fitness_aggregate = None;
                app
            },
            80,
            24
        )
    );
}

/// A whole replication's phase 2 attached (24 runs) in the monitor layout at 80×24: the
/// curves are drawn in aggregate with their key, the selected run is named, and the Runs
/// table keeps state, generation, best, s/gen and ETA and says how many rows it hides.
#[test]
fn twenty_four_runs_at_80x24_in_the_monitor_layout() {
    let f = young(24);
    let (mut app, _w) = attached(&f);
    assert!(app.set_layout("monitor"));
    select(&mut app, "phase2/run-05");
    let s = screen(&app, 80, 24);
    assert!(s.contains("p2/run-05"), "{s}");
    assert!(s.contains("median") && s.contains("IQR") && s.contains("top"), "{s}");
    for col in ["gen", "best", "s/g", "ETA", "state"] {
        assert!(s.contains(col), "{col} in\n{s}");
    }
    assert!(s.contains("more ↓"), "{s}");
    insta::assert_snapshot!("curves_24_runs_monitor_80x24", s);
}

/// "best" in the Fitness title is the Runs pane's: the best so far, not the last
/// generation's (make_run's last generation is 0.05 below the best so far).
#[test]
fn best_in_the_title_is_the_best_so_far() {
    let f = young(1);
    let (app, _w) = attached(&f);
    let r = row(&app.runs[0]);
    let best = r.record.best.unwrap();
    let last = app.runs[0].rows.last().unwrap().best;
    assert!(best > last + 0.04);
    let s = text(&pane(PaneKind::Fitness, &app, 160, 48));
    assert!(s.contains(&format!("best {best:.3}")) && !s.contains(&format!("best {last:.3}")), "{s}");
}
