//! The Runs pane: one row per run with the state `evolve::status` gives it (a held lock is
//! `running`, an unfinished run nobody writes `stopped`, a finished one `done`, a broken
//! history `error` with its reason), snapshots at 80×24 and 160×48 with and without
//! colour, and its keys: sort, filter, select (which moves the Fitness highlight).
//!
//! The runs are real run directories in a temp dir (run.ron and checkpoint.ron from
//! `evolve::run::create`, the checkpoint moved on to generation N, history.csv with N
//! rows of made-up numbers and fixed seconds), read by the lab's own watcher.

use super::run_dirs::{attached, fixture, focus, pane, select, styles};
use super::support::{code, k, screen, text};
use crate::tui::app::{row, App};
use crate::tui::layout::PaneKind;
use crate::tui::theme::Theme;
use crate::tui::views::runs::RunSort;
use crossterm::event::KeyCode;
use mimic::evolve::store::HISTORY_FILE;

fn names(app: &App) -> Vec<String> {
    crate::tui::views::runs::order(&app.runs, &app.runs_view).iter().map(|&i| row(&app.runs[i]).run).collect()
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
    app.runs_view.sel = 0;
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
    assert_eq!(row(&app.runs[app.runs_view.sel]).run, "phase2/run-00", "the selection follows the filter");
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
