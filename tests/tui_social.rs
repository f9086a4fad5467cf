//! Social runs step through demo and copy segments with the battery's own trials, and
//! a battery launched from the menu fills the Tables pane.

mod tui_support;

use mimic::task::{Behaviour, Condition};
use mimic::tui::batteries;
use mimic::tui::job::JobProgress;
use mimic::tui::layout::PaneKind;
use mimic::tui::results::TableKind;
use mimic::tui::stepper::{build, Stepper, TrialSpec};
use mimic::tui::trial_run::Role;
use std::sync::atomic::AtomicBool;
use std::sync::Mutex;
use tui_support::{lab, screen};

#[test]
fn a_social_run_steps_training_demo_then_eight_copies_and_back() {
    let app = lab(false);
    let spec = TrialSpec { social: Some((Behaviour::Antiphototaxis, Condition::ALL[2])), ..TrialSpec::default() };
    let run = build(&app.genomes[0].model, &app.genomes[0].file, &spec);
    let mut s = Stepper::new(spec, run);
    // C-9: an antiphototaxis demonstrator is taught with a tone trial first.
    assert_eq!(s.info.segments[0].name, "training 1 (tone)");
    assert_eq!(s.info.segments[0].roles, vec![Role::Demonstrator]);
    let mut guard = 0;
    while s.forward() {
        guard += 1;
        assert!(guard < 20_000);
    }
    assert!(s.over());
    let names: Vec<String> = s.info.segments.iter().map(|g| g.name.clone()).collect();
    let demo = names.iter().position(|n| n == "demo").expect("a demo segment");
    assert!(demo >= 2 && names[..demo].iter().all(|n| n.starts_with("training")), "{names:?}");
    assert!(names[1..demo].iter().all(|n| n.ends_with("(anti)")), "{names:?}");
    assert_eq!(names.len() - demo, 9, "demo + 8 copies: {names:?}");
    assert_eq!(s.info.segments[demo].roles, vec![Role::Demonstrator, Role::Learner]);
    assert_eq!(s.shown().robots.len(), 1, "the learner alone in the copy-trials");
    assert!(s.info.end.as_deref().unwrap().contains("/8 copies"));
    // Each segment starts at a set-up (step 0), and the segments are consecutive.
    for i in 1..s.segs.len() {
        let (a, b) = (s.segs[i - 1], s.segs[i]);
        assert!(b == a || (b == a + 1 && s.records[i].step == 0), "record {i}: segment {a} → {b}");
    }
    // [ goes back a segment at a time, to each one's first step.
    s.prev_segment();
    assert_eq!((s.segs[s.cursor], s.shown().step), (names.len() - 1, 0));
    s.prev_segment();
    assert_eq!((s.segs[s.cursor], s.shown().step), (names.len() - 2, 0));
    while s.back() {}
    assert_eq!(s.shown().robots.len(), 1, "training: the demonstrator alone");
    assert_eq!(s.segs[0], 0);
    for k in 1..=demo {
        s.next_segment();
        assert_eq!((s.segs[s.cursor], s.shown().step), (k, 0));
    }
    assert_eq!(s.shown().robots.len(), 2, "] lands on the demo's set-up");
}

#[test]
fn next_segment_computes_steps_not_yet_taken() {
    let app = lab(false);
    let spec = TrialSpec { social: Some((Behaviour::Phototaxis, Condition::ALL[0])), ..TrialSpec::default() };
    let mut s = Stepper::new(spec.clone(), build(&app.genomes[0].model, &app.genomes[0].file, &spec));
    s.next_segment();
    assert!(s.segs[s.cursor] == 1 && s.cursor + 1 == s.records.len());
    assert_eq!(s.shown().step, 0);
    // An individual trial has one segment: ] runs it to its end.
    let one = TrialSpec::default();
    let mut t = Stepper::new(one.clone(), build(&app.genomes[0].model, &app.genomes[0].file, &one));
    t.next_segment();
    assert!(t.at_end());
}

#[test]
fn social_arena_and_neurons_draw_on_every_segment() {
    let mut app = lab(false);
    let spec = TrialSpec { social: Some((Behaviour::Phototaxis, Condition::ALL[0])), ..TrialSpec::default() };
    app.neurons.robot = 1;
    app.start_trial(spec);
    // To the demo-trial, past the training.
    while !app.stepper.info.segments[app.stepper.segs[app.stepper.cursor]].name.starts_with("demo") {
        app.stepper.next_segment();
    }
    for _ in 0..100 {
        app.stepper.forward();
    }
    let s = screen(&app, 80, 24);
    assert!(s.contains("social photo FL") && s.contains("learner"), "{s}");
    app.stepper.cursor = 10;
    assert!(screen(&app, 160, 48).contains("D"));
}

#[test]
fn a_battery_job_returns_its_table_in_the_papers_layout() {
    let app = lab(false);
    for (i, kind) in [(0, TableKind::Individual), (3, TableKind::SocialAnti)] {
        let mut job = batteries::make(batteries::ALL[i], &app.genomes[0], 2).unwrap();
        let p = Mutex::new(JobProgress::default());
        let t = job.run(&p, &AtomicBool::new(false)).unwrap();
        assert_eq!(t.kind, kind);
        assert!(!t.ours.is_empty());
        let g = p.lock().unwrap().clone();
        assert!(g.total > 0 && g.done == g.total, "{g:?}");
    }
    let mut job = batteries::make(batteries::ALL[1], &app.genomes[0], 50).unwrap();
    let r = job.run(&Mutex::new(JobProgress::default()), &AtomicBool::new(true));
    assert_eq!(r.unwrap_err(), "cancelled");
    let mut app = app;
    let t = batteries::make(batteries::ALL[0], &app.genomes[0], 2)
        .unwrap()
        .run(&Mutex::new(Default::default()), &AtomicBool::new(false));
    app.on_job_done("Table 1 (individual learning)".into(), t);
    assert!(app.tables_popup, "default layout has no Tables pane: the table opens as a pop-up");
    assert!(screen(&app, 80, 24).contains("2 repetitions"));
    app.key(crossterm::event::KeyEvent::from(crossterm::event::KeyCode::Esc));
    app.set_layout("monitor");
    assert!(app.current_layout().panes().contains(&PaneKind::Tables));
    assert!(screen(&app, 80, 24).contains("2 repetitions"));
}
