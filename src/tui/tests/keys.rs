//! Key handling on the App state, without a terminal.

use super::support::{code, curve, k, lab, lab_with_own_run, screen};
use crate::tui::app::{Request, RunState};
use crate::tui::dialog::{Ask, Dialog};
use crate::tui::layout::PaneKind;
use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

#[test]
fn q_and_ctrl_c_quit_from_anywhere() {
    let mut a = lab(false);
    a.key(k('q'));
    assert!(a.quit);
    let mut a = lab(false);
    a.key(k('m'));
    a.key(KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL));
    assert!(a.quit);
    let mut a = lab(false);
    a.key(k('?'));
    a.key(k('q'));
    assert!(a.quit);
}

#[test]
fn help_opens_and_esc_closes_dialogs() {
    let mut a = lab(false);
    a.key(k('?'));
    assert!(a.help);
    a.key(code(KeyCode::Esc));
    assert!(!a.help);
    a.key(k('t'));
    assert!(matches!(a.dialog, Some(Dialog::Form(_))));
    a.key(code(KeyCode::Esc));
    assert!(a.dialog.is_none());
}

#[test]
fn tab_cycles_focus_and_l_cycles_layouts() {
    let mut a = lab(false);
    assert_eq!(a.current_layout().name, "default");
    assert_eq!(a.focused(), PaneKind::Arena);
    a.key(code(KeyCode::Tab));
    assert_eq!(a.focused(), PaneKind::Runs, "under the arena");
    a.key(code(KeyCode::Tab));
    assert_eq!(a.focused(), PaneKind::Neurons);
    a.key(code(KeyCode::BackTab));
    a.key(code(KeyCode::BackTab));
    a.key(code(KeyCode::BackTab));
    assert_eq!(a.focused(), PaneKind::Fitness);
    let n = a.layouts.all.len();
    for _ in 0..n {
        a.key(k('l'));
    }
    assert_eq!(a.current_layout().name, "default");
}

#[test]
fn stepping_back_is_instant_and_replays_the_same_records() {
    let mut a = lab(false);
    assert_eq!(a.stepper.cursor, 80);
    let kept = a.stepper.records.len();
    let at80 = a.stepper.shown().clone();
    for _ in 0..30 {
        a.key(code(KeyCode::Left));
    }
    assert_eq!(a.stepper.cursor, 50);
    assert_eq!(a.stepper.records.len(), kept, "no recomputation going back");
    for _ in 0..30 {
        a.key(k('.'));
    }
    assert_eq!(a.stepper.shown(), &at80);
    a.key(code(KeyCode::Right));
    assert_eq!(a.stepper.records.len(), kept + 1);
    a.key(code(KeyCode::Home));
    assert_eq!(a.stepper.shown().step, 0);
}

#[test]
fn space_plays_ticks_step_and_speed_changes() {
    let mut a = lab(false);
    a.key(k(' '));
    assert!(a.stepper.playing);
    assert!(a.tick());
    assert_eq!(a.stepper.cursor, 81);
    a.key(k('+'));
    a.key(k('+'));
    a.tick();
    assert_eq!(a.stepper.cursor, 86);
    a.key(k('-'));
    a.key(k('-'));
    a.key(k('-'));
    assert_eq!(a.stepper.speed, 0);
    a.key(k(' '));
    assert!(!a.tick(), "paused: nothing changes, nothing is redrawn");
}

#[test]
fn n_restarts_with_a_new_seed_and_r_with_the_same() {
    let mut a = lab(false);
    a.key(k('n'));
    assert_eq!(a.stepper.spec.seed, 2);
    assert_eq!(a.stepper.cursor, 0);
    let first = a.stepper.records[0].clone();
    a.key(k('.'));
    a.key(k('r'));
    assert_eq!(a.stepper.records[0], first);
}

#[test]
fn freeze_keeps_the_display_while_work_goes_on() {
    let mut a = lab(false);
    a.key(k('f'));
    a.stepper.playing = true;
    assert!(!a.tick(), "frozen display does not redraw");
    assert_eq!(a.stepper.cursor, 81, "the trial still steps");
    assert_eq!(a.view().cursor, 80);
    a.runs[0].rows.clear();
    assert_eq!(a.view().runs[0].rows.len(), 60);
    a.key(k('f'));
    assert_eq!(a.view().cursor, 81);
}

#[test]
fn trial_form_picks_kind_robots_and_seed() {
    let mut a = lab(false);
    a.key(k('t'));
    a.key(code(KeyCode::Down));
    a.key(code(KeyCode::Right)); // 2 robots
    a.key(code(KeyCode::Down));
    a.key(code(KeyCode::Right));
    a.key(code(KeyCode::Right)); // tone
    for _ in 0..4 {
        a.key(code(KeyCode::Down)); // past light, demonstrator and its K to the seed
    }
    a.key(code(KeyCode::Backspace));
    a.key(k('4'));
    a.key(k('2'));
    a.key(code(KeyCode::Enter));
    assert!(a.dialog.is_none());
    assert_eq!(a.stepper.spec.robots, 2);
    assert_eq!(a.stepper.spec.kind, mimic::task::TrialKind::Tone);
    assert_eq!(a.stepper.spec.seed, 42);
    assert_eq!(a.stepper.shown().robots.len(), 2);
}

#[test]
fn social_and_bad_answers_are_refused_in_the_form() {
    let mut a = lab(false);
    a.key(k('t'));
    a.key(code(KeyCode::Down));
    a.key(code(KeyCode::Right)); // 2 robots
    a.key(code(KeyCode::Down));
    a.key(code(KeyCode::Down));
    a.key(code(KeyCode::Right)); // light in front
    a.key(code(KeyCode::Enter));
    match &a.dialog {
        Some(Dialog::Form(f)) => assert!(f.error.as_deref().unwrap().contains("one robot")),
        _ => panic!("form should stay open"),
    }
    a.key(code(KeyCode::Esc));
    a.key(k('a'));
    for c in "/nonexistent/q".chars() {
        a.key(k(c));
    }
    assert!(!a.quit, "q types into a text field");
    a.key(code(KeyCode::Enter));
    match &a.dialog {
        Some(Dialog::Form(f)) => assert!(f.error.as_deref().unwrap().contains("no run.ron")),
        _ => panic!("attach form should stay open"),
    }
}

/// A phase-2 run from the lab starts from a phase-1 genome: the form offers no phase-2
/// agent (the lab opens on one), and its default is a shipped phase-1 champion.
#[test]
fn a_phase_2_run_is_seeded_with_a_phase_1_genome() {
    let mut a = lab(false);
    a.key(k('e'));
    let Some(Dialog::Form(f)) = &a.dialog else { panic!("no form") };
    let Some(crate::tui::dialog::Value::Choice { options, sel, .. }) =
        f.fields.iter().find(|x| x.label() == "phase-2 seed genome").map(|x| x.value.clone())
    else {
        panic!("no seed genome field")
    };
    assert!(options.iter().all(|n| !n.contains("agent")), "a phase-2 agent is offered: {options:?}");
    assert_eq!(options[sel], "shipped/2026/seed-0");
    a.key(code(KeyCode::Right)); // phase 2
    a.key(code(KeyCode::Enter));
    let Some(Request::StartRun { phase: mimic::Phase::Two, seed_genome: Some(i), .. }) = a.requests.pop() else {
        panic!("no phase-2 run requested")
    };
    assert_eq!(a.genomes[i].name, "shipped/2026/seed-0");
    assert_eq!(a.genomes[i].file.phase, Some(mimic::Phase::One));
}

#[test]
fn evolve_and_battery_forms_queue_requests() {
    let mut a = lab(false);
    a.key(k('e'));
    a.key(code(KeyCode::Down));
    a.key(code(KeyCode::Backspace));
    a.key(k('9'));
    a.key(code(KeyCode::Down));
    for _ in 0..3 {
        a.key(code(KeyCode::Backspace));
    }
    a.key(k('5'));
    a.key(code(KeyCode::Enter));
    assert_eq!(
        a.requests.pop(),
        Some(Request::StartRun { phase: mimic::Phase::One, seed: 9, generations: 5, threads: 1, seed_genome: None })
    );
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
    a.job = Some(Default::default());
    a.key(k('C'));
    a.key(k('y'));
    assert_eq!(a.requests.pop(), Some(Request::CancelJob));
}

#[test]
fn q_with_an_own_run_evolving_asks_and_esc_stays() {
    let mut a = lab_with_own_run();
    a.key(k('q'));
    assert!(!a.quit, "q must ask first while an own run evolves");
    assert!(matches!(&a.dialog, Some(Dialog::Ask(Ask::Quit(r))) if r == &["phase1-seed1-g200".to_string()]));
    let s = screen(&a, 80, 24);
    for what in
        ["Quit the lab?", "phase1-seed1-g200 is still evolving", "s   stop it", "d   detach", "Esc stay in the lab"]
    {
        assert!(
            s.contains(what),
            "the quit dialog at 80×24 lacks {what:?}:
{s}"
        );
    }
    a.key(k('q'));
    assert!(!a.quit && a.dialog.is_some(), "q in the question neither quits nor closes it");
    a.key(code(KeyCode::Esc));
    assert!(!a.quit && !a.detach && a.dialog.is_none(), "Esc stays");
    // From the help and the menu, and Ctrl-C, too.
    a.key(k('?'));
    a.key(k('q'));
    assert!(!a.quit && !a.help && matches!(a.dialog, Some(Dialog::Ask(Ask::Quit(_)))));
    a.key(code(KeyCode::Esc));
    let ctrl_c = KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL);
    a.key(ctrl_c);
    assert!(!a.quit && matches!(a.dialog, Some(Dialog::Ask(Ask::Quit(_)))));
    a.key(ctrl_c);
    assert!(a.quit && !a.detach, "a second Ctrl-C stops the runs and quits");
}

#[test]
fn s_stops_and_quits_d_detaches_and_quits() {
    let mut a = lab_with_own_run();
    a.key(k('q'));
    a.key(k('x'));
    assert!(!a.quit, "other keys do nothing in the question");
    a.key(k('s'));
    assert!(a.quit && !a.detach);
    let mut a = lab_with_own_run();
    a.key(k('q'));
    a.key(k('d'));
    assert!(a.quit && a.detach);
    // A finished own run no longer asks.
    let mut a = lab_with_own_run();
    a.runs.last_mut().unwrap().state = RunState::Stopped;
    a.key(k('q'));
    assert!(a.quit && a.dialog.is_none());
}

/// `q` while a battery runs asks first (its work lives in this process only): `n` or Esc
/// stays with the battery going on, `d` quits and hands the battery to the background,
/// `y` quits; Ctrl-C in the question quits. The question names the battery and says
/// what each choice does with it.
#[test]
fn q_during_a_battery_asks_before_losing_it() {
    let job = || crate::tui::job::JobProgress {
        name: "Table 2 · 7021/agent-1".into(),
        done: 3,
        total: 10,
        ..Default::default()
    };
    let mut a = lab(false);
    a.job = Some(job());
    a.key(k('q'));
    assert!(!a.quit && matches!(&a.dialog, Some(Dialog::Ask(Ask::QuitBattery(n))) if n == "Table 2 · 7021/agent-1"));
    let s = screen(&a, 80, 24);
    assert!(s.contains("Table 2 · 7021/agent-1 is still running") && s.contains("work is lost"), "{s}");
    assert!(s.contains("d  finish it in the background"), "{s}");
    a.key(k('n'));
    assert!(!a.quit && a.dialog.is_none() && a.requests.is_empty(), "n stays, the battery goes on");
    a.key(k('q'));
    a.key(code(KeyCode::Esc));
    assert!(!a.quit && a.dialog.is_none(), "Esc stays");
    a.key(k('q'));
    a.key(k('y'));
    assert!(a.quit && !a.detach, "y quits");
    let mut a = lab(false);
    a.job = Some(job());
    a.key(k('q'));
    a.key(k('d'));
    assert!(a.quit && a.detach, "d quits, the battery goes to the background");
    let mut a = lab(false);
    a.job = Some(job());
    a.key(KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL));
    assert!(!a.quit, "the first Ctrl-C asks too");
    a.key(KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL));
    assert!(a.quit, "a second Ctrl-C quits");
    // No battery: q quits at once, as before.
    let mut a = lab(false);
    a.key(k('q'));
    assert!(a.quit);
}

/// A battery's progress says how long is left once it has a pace: `done/total · ETA`.
#[test]
fn battery_progress_gives_an_eta_once_it_has_a_pace() {
    let t0 = std::time::Instant::now() - std::time::Duration::from_secs(10);
    let p = |done| crate::tui::job::JobProgress { name: "T".into(), done, total: 100, started: Some(t0) };
    assert_eq!(p(0).eta_seconds(), None);
    assert_eq!(p(0).counts_text(), "0/100");
    let e = p(25).eta_seconds().unwrap();
    assert!((29.0..40.0).contains(&e), "10 s for a quarter: about 30 s left, got {e}");
    assert!(p(25).counts_text().starts_with("25/100 · ETA "), "{}", p(25).counts_text());
    assert_eq!(p(100).eta_seconds(), Some(0.0));
    let none = crate::tui::job::JobProgress { name: "T".into(), done: 5, total: 9, ..Default::default() };
    assert_eq!(none.eta_seconds(), None);
}

#[test]
fn esc_no_longer_cancels_a_battery_c_asks_first() {
    let mut a = lab(false);
    a.job = Some(crate::tui::job::JobProgress { name: "Table 1".into(), done: 3, total: 10, ..Default::default() });
    a.key(code(KeyCode::Esc));
    assert!(a.requests.is_empty(), "Esc cancelled the battery");
    assert!(a.notice.as_deref().unwrap().contains("C cancels"), "{:?}", a.notice);
    a.key(k('C'));
    assert!(matches!(&a.dialog, Some(Dialog::Ask(Ask::CancelJob(n))) if n == "Table 1"));
    let s = screen(&a, 80, 24);
    assert!(s.contains("Cancel the running battery, Table 1?"), "{s}");
    a.key(k('n'));
    assert!(a.requests.is_empty() && a.dialog.is_none(), "n keeps the job");
    a.key(k('C'));
    a.key(code(KeyCode::Esc));
    assert!(a.requests.is_empty() && a.dialog.is_none(), "Esc keeps the job");
    a.key(k('C'));
    a.key(k('y'));
    assert_eq!(a.requests, vec![Request::CancelJob]);
    assert!(a.dialog.is_none());
    let mut a = lab(false);
    a.key(k('C'));
    assert!(a.dialog.is_none() && a.requests.is_empty(), "nothing to cancel");
}

#[test]
fn x_stops_only_own_running_runs() {
    let mut a = lab(false);
    while a.focused() != PaneKind::Fitness {
        a.key(code(KeyCode::Tab));
    }
    a.key(k('x'));
    assert!(a.requests.is_empty());
    let mut own = curve("mine", 1, 3, 10, RunState::Running);
    own.own = Some(0);
    a.runs.push(own);
    a.key(k('j'));
    a.key(k('j'));
    assert_eq!(a.runs_view.sel, 2);
    a.key(k('x'));
    assert_eq!(a.requests, vec![Request::StopRun(0)]);
}

#[test]
fn neuron_and_arena_keys() {
    let mut a = lab(false);
    a.key(k('z'));
    assert!(a.arena.zoom > 1.0);
    a.key(k('c'));
    assert!(a.arena.follow);
    while a.focused() != PaneKind::Neurons {
        a.key(code(KeyCode::Tab));
    }
    a.key(k('s'));
    assert!(a.neurons.rates);
    a.key(k('k'));
    assert_eq!(a.neurons.sel, 15, "k from IR0, the first neuron, wraps to MR");
    a.key(code(KeyCode::Enter));
    assert!(a.neurons.enlarged);
}

#[test]
fn a_long_table_scrolls_with_pgdn_and_stops_at_its_end() {
    use crate::tui::results::{Row, TableKind, TableView};
    let mut a = lab(false);
    let rows = (1..=30)
        .map(|l| Row { label: format!("L {l}"), values: vec![Some(l as f64 / 30.0); 4], ..Default::default() })
        .collect();
    a.tables.sel = a.tables.put(TableView { kind: TableKind::SweepAnti, about: "sweep".into(), ours: rows });
    a.key(k('l')); // the monitor layout: the Tables pane along the bottom
    while a.focused() != PaneKind::Tables {
        a.key(code(KeyCode::Tab));
    }
    let s = screen(&a, 80, 24);
    assert!(s.contains("▼PgDn") && s.contains("L 1 ") && !s.contains("L 30"), "{s}");
    for _ in 0..20 {
        a.key(code(KeyCode::PageDown));
        screen(&a, 80, 24);
    }
    let max = a.tables.scroll_max.get();
    assert!(max > 0 && a.tables.scroll == max, "scroll {} of {max}", a.tables.scroll);
    let s = screen(&a, 80, 24);
    assert!(s.contains("▲PgUp") && !s.contains("▼") && s.contains("L 30"), "{s}");
    a.key(code(KeyCode::PageUp));
    assert_eq!(a.tables.scroll, max - 5);
    // Another table starts at its top.
    a.key(k('j'));
    assert_eq!(a.tables.scroll, 0);
}

/// Several problems at start-up (broken layout files, say) are each shown whole in the
/// Note, wrapped at 80×24, not cut to the first line.
#[test]
fn a_note_shows_every_problem_wrapped() {
    let mut app = lab(false);
    let a =
        "/home/someone/.config/mimic/layouts/broken.ron: line 1, column 28: unexpected variant named `Nope`; END-ONE";
    let b = "/home/someone/.config/mimic/layouts/wide.ron: 50 panes; a layout holds at most 12; END-TWO";
    app.dialog = Some(Dialog::Message(format!("{a}\n{b}")));
    let s = screen(&app, 80, 24);
    assert!(s.contains("END-ONE") && s.contains("END-TWO"), "{s}");
}

/// A Note with more problems than 80×24 holds scrolls: its foot says which rows show,
/// ↓ brings the last problem into view, and another key closes it (issue #14).
#[test]
fn a_note_longer_than_the_screen_scrolls() {
    let mut app = lab(false);
    let problems: Vec<String> = (0..30).map(|i| format!("layouts/broken-{i:02}.ron: line 1: unexpected end")).collect();
    app.dialog = Some(Dialog::Message(problems.join("\n")));
    let s = screen(&app, 80, 24);
    assert!(s.contains("broken-00") && !s.contains("broken-29"), "{s}");
    assert!(s.contains("rows 1-21 of 30"), "{s}");
    for _ in 0..40 {
        app.key(code(KeyCode::Down));
    }
    let s = screen(&app, 80, 24);
    assert!(s.contains("broken-29") && !s.contains("broken-00") && s.contains("rows 10-30 of 30"), "{s}");
    app.key(code(KeyCode::Up));
    assert!(screen(&app, 80, 24).contains("rows 9-29 of 30"));
    app.key(k('x'));
    assert!(app.dialog.is_none() && app.note.at == 0);
}
