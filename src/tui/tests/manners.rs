//! Issue #15 items 5–7 on the App, without a terminal: results in view (the tables
//! pop-up, the shipped agents' tables, what the columns mean, plain words), readable at
//! 80×24 (the arena legend and heading arrows, keys of other panes, the hint line, the
//! mouse) and terminal manners (pure ASCII, colours by TERM, a hidden trial holds,
//! remembered settings).

use super::support::{code, curve, k, lab, screen};
use crate::tui::app::{Request, RunState};
use crate::tui::dialog::Dialog;
use crate::tui::layout::PaneKind;
use crate::tui::results::{Row, TableKind, TableView};
use crate::tui::theme::Depth;
use crossterm::event::{KeyCode, KeyModifiers, MouseButton, MouseEvent, MouseEventKind};

fn status(s: &str) -> &str {
    s.lines().last().unwrap()
}
fn focus(a: &mut crate::tui::app::App, p: PaneKind) {
    for _ in 0..8 {
        if a.focused() == p {
            return;
        }
        a.key(code(KeyCode::Tab));
    }
    panic!("no {p:?} pane in {}", a.current_layout().name);
}

/// Item 5: `b Enter` in the default layout (no Tables pane) opens the tables pop-up on
/// the battery's table with its progress; the finished table stays until Esc, whatever
/// else is pressed; in a layout with a Tables pane no pop-up is needed.
#[test]
fn a_battery_progress_and_table_stay_in_view_until_dismissed() {
    let mut a = lab(false);
    a.key(k('b'));
    a.key(code(KeyCode::Enter));
    assert_eq!(
        a.requests.pop(),
        Some(Request::Battery {
            kind: crate::tui::batteries::Battery::Individual,
            genome: 0,
            reps: 1000,
            demonstrator: mimic::task::demo::Demonstrator::Real,
            seed: 1,
        })
    );
    assert!(a.tables.popup);
    a.job = Some(crate::tui::job::JobProgress {
        name: "Table 1 (individual learning) · 7021/agent-1".into(),
        done: 300,
        total: 1000,
        ..Default::default()
    });
    let s = screen(&a, 80, 24);
    assert!(
        s.contains("Table 1 · individual learning") && s.contains("300/1000") && s.contains("Esc or T closes"),
        "{s}"
    );
    let t = TableView {
        kind: TableKind::Individual,
        about: "7021/agent-1 · 1000 repetitions · seed 1".into(),
        ours: vec![Row {
            label: "7021/agent-1".into(),
            values: [0.123, 0.4, 0.477, 0.5, 0.2, 0.3].map(Some).to_vec(),
            ..Default::default()
        }],
    };
    a.tables.popup = false; // dismissed while it ran: the result opens it again
    a.on_job_done("Table 1 (individual learning) · 7021/agent-1".into(), Ok(t.clone()));
    assert!(a.tables.popup);
    for c in [' ', 'n', '.', 'z'] {
        a.key(k(c));
    }
    let s = screen(&a, 80, 24);
    assert!(a.tables.popup && s.contains("0.123"), "{s}");
    a.key(code(KeyCode::Esc));
    assert!(!a.tables.popup && !screen(&a, 80, 24).contains("0.123"));
    a.key(k('T'));
    assert!(a.tables.popup && screen(&a, 80, 24).contains("0.123"), "T opens it again");
    a.key(k('T'));
    assert!(!a.tables.popup);
    // The monitor layout has a Tables pane: T focuses it, a result needs no pop-up.
    a.key(k('l'));
    a.key(k('T'));
    assert_eq!(a.focused(), PaneKind::Tables);
    a.on_job_done("x".into(), Ok(t));
    assert!(!a.tables.popup);
}

/// Item 5: the shipped agent's published tables are shown without running anything —
/// the agent stepped in the arena, with its numbers from saved/replications — and the
/// footer says what every column means.
#[test]
fn the_shipped_agents_tables_and_what_the_columns_mean() {
    let mut a = lab(false);
    a.tables.all = [TableKind::Individual, TableKind::SocialAnti].into_iter().map(TableView::empty).collect();
    a.key(k('T'));
    let s = screen(&a, 80, 24);
    for what in [
        "shipped 7021-controls/agent-3",
        "0.994",
        "1.000",
        "this lab: not run yet",
        "E1: failed an antiphototaxis",
        "E2:",
    ] {
        assert!(s.contains(what), "no {what:?}:\n{s}");
    }
    a.key(k('j'));
    let s = screen(&a, 160, 48);
    for what in [
        "7021-controls/agent-3 L",
        "7021-controls/agent-3 R",
        "L S ghost",
        "R S still",
        "E3: learner lost",
        "S ghost (S_control): S after a ghost",
        "L / R: demonstrator on its left / right",
    ] {
        assert!(s.contains(what), "no {what:?}:\n{s}");
    }
    // Another shipped agent stepped: its own numbers (2026/agent-0: Table 2 FL S 0.983).
    a.stepper.spec.genome = a.genomes.iter().position(|g| g.name == "shipped/2026/agent-0").unwrap();
    let s = screen(&a, 160, 48);
    assert!(s.contains("shipped 2026/agent-0") && s.contains("2026/agent-0 L"), "{s}");
}

/// Item 5: plain words, not the code's names: how a trial ended, the battery's name.
#[test]
fn plain_words_for_trial_ends_and_batteries() {
    use mimic::task::EndReason;
    assert_eq!(crate::tui::stepper::end_words(EndReason::ToneEnded), "the tone ended");
    assert_eq!(crate::tui::stepper::end_words(EndReason::ReachedLight), "reached the light");
    assert_eq!(crate::tui::stepper::end_text("LeftLight"), "went too far from the light");
    assert_eq!(crate::tui::stepper::end_text("8/8 copies succeeded"), "8/8 copies succeeded");
    let a = lab(false);
    let names: Vec<String> = (0..6)
        .map(|i| {
            crate::tui::batteries::make(crate::tui::batteries::ALL[i], &a.genomes[0], 10, Default::default(), 1)
                .unwrap()
                .name()
        })
        .collect();
    for n in &names {
        for internal in ["Individual", "SweepAnti", "SweepPhoto", "SocialAnti", "Control ·"] {
            assert!(!n.contains(internal), "{n}");
        }
    }
    assert_eq!(names[0], "Table 1 (individual learning) · 7021-controls/agent-3");
    assert_eq!(names[4], "demo-length sweep, antiphototaxis · 7021-controls/agent-3");
    // A trial played to its end says how, in words, with its score, inside the arena.
    let mut a = lab(false);
    while !a.stepper.at_end() {
        a.stepper.forward();
    }
    let s = screen(&a, 80, 24);
    let over = s.lines().find(|l| l.contains("over: ")).unwrap_or_else(|| panic!("{s}"));
    let score = over.split("score ").nth(1).and_then(|r| r.get(..5)).and_then(|v| v.parse::<f64>().ok());
    assert!(score.is_some_and(|x| (0.0..=1.0).contains(&x)) && !over.contains("F'"), "{over}");
    for internal in ["Time", "ReachedLight", "LeftLight", "WrongWay", "ToneEnded", "Collisions"] {
        assert!(!s.contains(internal), "{s}");
    }
}

/// Item 6: `i` shows the arena's legend (and hides it); every robot carries a heading
/// arrow; `d` says whose distance it is.
#[test]
fn arena_legend_heading_arrows_and_whose_distance() {
    let mut a = lab(false);
    let s = screen(&a, 80, 24);
    assert!(s.contains("d(1) ") && !s.contains("small ring"), "{s}");
    let arrows = ["1→", "1↗", "1↑", "1↖", "1←", "1↙", "1↓", "1↘"];
    assert!(arrows.iter().any(|x| s.contains(x)), "no heading arrow by robot 1:\n{s}");
    a.key(k('i'));
    let s = screen(&a, 80, 24);
    for what in ["☼ light", "5 cm goal", "1.5·d0", "heading", "robot 1's distance to the light"] {
        assert!(s.contains(what), "legend lacks {what:?}:\n{s}");
    }
    a.key(k('i'));
    assert!(!screen(&a, 80, 24).contains("small ring"));
    assert_eq!(crate::tui::panes::arena::arrow(0.0, true), ">");
    assert_eq!(crate::tui::panes::arena::arrow(std::f64::consts::FRAC_PI_2, false), "↑");
    use crate::tui::trial_run::Role;
    assert_eq!(crate::tui::panes::arena::distance_of(&[Role::Demonstrator, Role::Learner]), "L");
    assert_eq!(crate::tui::panes::arena::distance_of(&[Role::Clone; 3]), "centroid");
}

/// Item 6: a social run's title follows the segment shown (`[` back to the training
/// trial), the same segment the Neurons pane names.
#[test]
fn the_arena_title_follows_the_segment_shown() {
    let mut a = lab(false);
    a.key(k('t'));
    a.key(code(KeyCode::Down));
    a.key(code(KeyCode::Down));
    for _ in 0..4 {
        a.key(code(KeyCode::Right));
    }
    a.key(code(KeyCode::Down));
    for _ in 0..4 {
        a.key(code(KeyCode::Right));
    }
    a.key(code(KeyCode::Enter));
    assert!(a.stepper.spec.social.is_some(), "{:?}", a.dialog);
    while !a.stepper.info.segments.iter().any(|s| s.name.starts_with("copy")) {
        a.key(k(']'));
    }
    let s = screen(&a, 80, 24);
    let top = s.lines().next().unwrap();
    assert!(top.contains("copy 1") && top.contains("learner"), "{top}");
    while !a.stepper.info.segments[a.stepper.segs[a.stepper.cursor]].name.starts_with("training") {
        a.key(k('['));
    }
    let top = screen(&a, 80, 24).lines().next().unwrap().to_string();
    assert!(top.contains("training") && top.contains("demonstrator") && !top.contains("copy"), "{top}");
}

/// Item 6: a key of another pane works from any pane when that pane is shown, and
/// otherwise the status line says which pane it needs; `j` in the Arena says where it
/// works.
#[test]
fn pane_keys_work_from_any_pane_or_say_which_pane() {
    let mut a = lab(false);
    assert_eq!(a.focused(), PaneKind::Arena);
    a.key(k('s'));
    assert!(a.neurons.rates, "s from the Arena switches the Neurons pane to rates");
    a.key(k('d'));
    assert!(a.fitness.dots, "d from the Arena");
    focus(&mut a, PaneKind::Runs);
    a.key(k('z'));
    assert!(a.arena.zoom > 1.0, "z from Runs");
    focus(&mut a, PaneKind::Arena);
    a.key(k('j'));
    let s = screen(&a, 80, 24);
    assert!(status(&s).contains("Tab"), "{}", status(&s));
    a.key(code(KeyCode::PageDown));
    assert!(a.notice.as_deref().unwrap().contains("T shows the tables"), "{:?}", a.notice);
    a.key(k('/'));
    assert_eq!(a.focused(), PaneKind::Runs, "/ moves to the Runs pane's filter");
    a.key(k('x'));
    a.key(code(KeyCode::Enter));
    assert_eq!(a.runs_view.filter, "x");
    // The trial layout has no Neurons… it has; the monitor one has no Neurons pane.
    a.key(code(KeyCode::Esc));
    a.set_layout("monitor");
    let rates = a.neurons.rates;
    a.key(k('s'));
    assert_eq!(a.neurons.rates, rates);
    let n = a.notice.clone().unwrap();
    assert!(n.contains("Neurons pane") && n.contains("monitor") && n.contains("l: next layout"), "{n}");
    let s = screen(&a, 80, 24);
    assert!(status(&s).contains("Neurons pane"), "{}", status(&s));
}

/// Item 6: the status line hints the focused pane's own keys.
#[test]
fn the_status_line_hints_the_focused_panes_keys() {
    let mut a = lab(false);
    a.runs.clear();
    let want = [
        (PaneKind::Arena, "Arena: z/Z zoom"),
        (PaneKind::Runs, "Runs: j/k run"),
        (PaneKind::Neurons, "Neurons: j/k neuron"),
        (PaneKind::Fitness, "Fitness: j/k run"),
    ];
    for (p, hint) in want {
        focus(&mut a, p);
        let s = screen(&a, 80, 24);
        assert!(status(&s).contains(hint) && status(&s).contains("?:help"), "{p:?}: {}", status(&s));
    }
}

fn click(a: &mut crate::tui::app::App, x: u16, y: u16, kind: MouseEventKind) -> bool {
    a.mouse(MouseEvent { kind, column: x, row: y, modifiers: KeyModifiers::NONE })
}

/// Item 6: a click focuses the pane under it and picks the run row clicked; the wheel
/// scrolls the pane under the pointer (neurons, runs, tables, zoom) without moving focus.
#[test]
fn mouse_clicks_focus_and_pick_runs_and_the_wheel_scrolls() {
    let mut a = lab(false);
    a.runs.push(curve("third-run", 1, 10, 100, RunState::Running));
    let s = screen(&a, 80, 24); // the screen the mouse is read against
    let left = MouseEventKind::Down(MouseButton::Left);
    assert!(click(&mut a, 60, 5, left));
    assert_eq!(a.focused(), PaneKind::Neurons);
    // The Runs pane's rows: header at y 16, runs from y 17 in name order.
    let row_of = |name: &str| {
        s.lines()
            .position(|l| l.chars().take(44).collect::<String>().contains(name))
            .unwrap_or_else(|| panic!("{name} in\n{s}")) as u16
    };
    let y = row_of("-03");
    assert!(click(&mut a, 10, y, left));
    assert_eq!(a.focused(), PaneKind::Runs);
    assert_eq!(a.runs[a.runs_view.sel].label, "replicate/run-03");
    let y3 = row_of("third-run");
    click(&mut a, 10, y3, left);
    assert_eq!(a.runs[a.runs_view.sel].label, "third-run");
    click(&mut a, 10, y3 - 1, MouseEventKind::ScrollUp);
    assert_eq!(a.runs[a.runs_view.sel].label, "replicate/run-03");
    let sel = a.neurons.sel;
    click(&mut a, 60, 5, MouseEventKind::ScrollDown);
    assert_eq!(a.neurons.sel, (sel + 1) % 16);
    assert_eq!(a.focused(), PaneKind::Runs, "the wheel does not move focus");
    let z = a.arena.zoom;
    click(&mut a, 10, 5, MouseEventKind::ScrollUp);
    assert!(a.arena.zoom > z);
    // The tables pop-up: the wheel scrolls it, a click outside closes it.
    a.tables.sel = a.tables.put(TableView {
        kind: TableKind::SweepAnti,
        about: "sweep".into(),
        ours: (1..=30)
            .map(|l| Row { label: format!("L {l}"), values: vec![Some(0.5); 4], ..Default::default() })
            .collect(),
    });
    a.key(k('T'));
    screen(&a, 80, 24);
    click(&mut a, 40, 10, MouseEventKind::ScrollDown);
    assert!(a.tables.scroll > 0);
    click(&mut a, 0, 0, left);
    assert!(!a.tables.popup);
}

/// Item 7: `--ascii` draws nothing but ASCII — box lines, arrows, `·`, `×`, the sun, the
/// help, the legend, the pop-up — at both sizes.
#[test]
fn ascii_mode_is_pure_ascii_everywhere() {
    let mut a = lab(true);
    let check = |a: &crate::tui::app::App, what: &str| {
        for (w, h) in [(80, 24), (160, 48)] {
            let s = screen(a, w, h);
            let bad: String = s.chars().filter(|c| !c.is_ascii()).collect();
            assert!(bad.is_empty(), "{what} {w}x{h}: {bad:?}\n{s}");
        }
    };
    check(&a, "default");
    a.key(k('i'));
    check(&a, "legend");
    a.key(k('T'));
    check(&a, "tables");
    a.key(k('T'));
    a.key(k('?'));
    check(&a, "help");
    a.key(code(KeyCode::Esc));
    for _ in 0..a.layouts.all.len() {
        a.key(k('l'));
        check(&a, "layout");
    }
    let s = screen(&a, 80, 24);
    assert!(s.contains("+-") && s.contains('|'), "ASCII boxes:\n{s}");
}

/// Item 7: colours follow what the terminal advertises.
#[test]
fn colour_depth_follows_term_and_colorterm() {
    assert_eq!(Depth::of("xterm-256color", "truecolor"), Depth::TrueColor);
    assert_eq!(Depth::of("xterm-256color", ""), Depth::Ansi256);
    assert_eq!(Depth::of("tmux-256color", ""), Depth::Ansi256);
    assert_eq!(Depth::of("xterm-16color", ""), Depth::Ansi16);
    assert_eq!(Depth::of("xterm", ""), Depth::Ansi8);
    assert_eq!(Depth::of("linux", ""), Depth::Ansi8);
    assert_eq!(Depth::of("vt100", ""), Depth::None);
    assert_eq!(Depth::of("xterm-direct", ""), Depth::TrueColor);
    use crate::tui::theme::Theme;
    use ratatui::style::{Color, Modifier};
    let s = |d| Theme::with_depth(d).state(&mimic::evolve::status::State::Running).fg;
    assert_eq!(s(Depth::Ansi8), Some(Color::Green));
    assert_eq!(s(Depth::TrueColor), Some(Color::Rgb(0, 205, 0)));
    assert_eq!(s(Depth::None), None);
    // No grey among 8 colours: faint instead; no bright colours either.
    assert!(Theme::with_depth(Depth::Ansi8).dim().add_modifier.contains(Modifier::DIM));
    assert_eq!(Theme::with_depth(Depth::Ansi8).run(0).0, Color::Green);
    assert_eq!(Theme::with_depth(Depth::Ansi16).run(0).0, Color::LightGreen);
}

/// Item 7: a layout without Arena and Neurons does not keep its trial playing; back in
/// a layout that shows it, it plays on from where it was.
#[test]
fn a_hidden_trial_does_not_play() {
    let mut a = lab(false);
    a.stepper.playing = true;
    a.set_layout("monitor");
    let at = a.stepper.cursor;
    for _ in 0..10 {
        assert!(!a.tick());
    }
    assert_eq!(a.stepper.cursor, at);
    assert!(status(&screen(&a, 80, 24)).contains("hidden"));
    a.set_layout("default");
    assert!(a.tick());
    assert_eq!(a.stepper.cursor, at + 1);
}

/// Item 7: what the lab remembered (layout, speed, attached dirs) comes back at start;
/// the attach form offers the dirs (Enter attaches the newest); a corrupt file is one
/// note, not fatal.
#[test]
fn remembered_settings_come_back_and_a_corrupt_file_is_one_note() {
    use crate::tui::remember::{save, Remembered};
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("lab.ron");
    let runs = d.path().join("some-runs");
    std::fs::create_dir_all(runs.join("run-00")).unwrap();
    std::fs::write(runs.join("run-00/run.ron"), "x").unwrap();
    save(&p, &Remembered { layout: Some("monitor".into()), speed: Some(5), attached: vec![runs.clone()] }).unwrap();
    let opts = crate::tui::Options { remember: Some(p.clone()), out: Some(d.path().join("out")), ..Default::default() };
    let mut a = crate::tui::build_app(&opts).unwrap();
    assert_eq!(a.current_layout().name, "monitor");
    assert_eq!(crate::tui::stepper::SPEEDS[a.stepper.speed], 5);
    assert!(a.dialog.is_none());
    a.key(k('a'));
    let s = screen(&a, 80, 24);
    assert!(s.contains("attached before") && s.contains("some-runs"), "{s}");
    a.key(code(KeyCode::Enter));
    assert_eq!(a.requests.pop(), Some(Request::Attach(runs.clone())));
    // --layout wins over the remembered one.
    let o2 = crate::tui::Options { layout: Some("trial".into()), ..opts.clone() };
    assert_eq!(crate::tui::build_app(&o2).unwrap().current_layout().name, "trial");
    std::fs::write(&p, "(layout: Some(\"monitor\"), speed: ").unwrap();
    let a = crate::tui::build_app(&opts).unwrap();
    assert_eq!(a.current_layout().name, "default");
    match &a.dialog {
        Some(Dialog::Message(m)) => {
            assert!(m.contains("lab.ron") && m.contains("cannot be read") && m.lines().count() == 1, "{m}")
        }
        d => panic!("no note: {d:?}"),
    }
}

/// Item 6: a notice too long for the status line keeps its start and its end (where the
/// run's name or the number is), cut in the middle.
#[test]
fn a_long_notice_keeps_its_start_and_its_end() {
    let mut a = lab(false);
    a.notice = Some(format!("evolving in /home/someone/{}/phase1-seed1-g200", "very-long-directory/".repeat(5)));
    let s = screen(&a, 80, 24);
    let line = status(&s);
    assert!(line.contains("evolving in /home") && line.contains("phase1-seed1-g200") && line.contains('…'), "{line}");
    assert_eq!(crate::tui::panes::truncate_middle("abcdefghijkl", 9), "abcd…ijkl");
    assert_eq!(crate::tui::panes::truncate_middle("short", 9), "short");
}
