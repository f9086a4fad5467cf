//! Social runs step through demo and copy segments with the battery's own trials, and
//! a battery launched from the menu fills the Tables pane.

mod tui_support;

use mimic::task::{Behaviour, Condition};
use mimic::tui::batteries;
use mimic::tui::job::JobProgress;
use mimic::tui::layout::PaneKind;
use mimic::tui::results::TableKind;
use mimic::tui::stepper::{build, Role, Stepper, TrialSpec};
use std::sync::atomic::AtomicBool;
use std::sync::Mutex;
use tui_support::{lab, screen};

#[test]
fn a_social_run_steps_demo_then_eight_copies_and_back() {
    let app = lab(false);
    let spec = TrialSpec { social: Some((Behaviour::Antiphototaxis, Condition::ALL[2])), ..TrialSpec::default() };
    let run = build(&app.model, &app.genomes[0].file, &spec);
    let mut s = Stepper::new(spec, run);
    assert_eq!(s.info.segments[0].roles, vec![Role::Demonstrator, Role::Learner]);
    let mut guard = 0;
    while s.forward() {
        guard += 1;
        assert!(guard < 20_000);
    }
    assert!(s.over());
    assert_eq!(s.info.segments.len(), 9, "demo + 8 copies");
    assert_eq!(s.shown().robots.len(), 1, "the learner alone in the copy-trials");
    assert!(s.info.end.as_deref().unwrap().contains("/8 copies"));
    while s.back() {}
    assert_eq!(s.shown().robots.len(), 2);
    assert_eq!(s.segs[0], 0);
}

#[test]
fn social_arena_and_neurons_draw_on_every_segment() {
    let mut app = lab(false);
    let spec = TrialSpec { social: Some((Behaviour::Phototaxis, Condition::ALL[0])), ..TrialSpec::default() };
    app.neurons.robot = 1;
    app.start_trial(spec);
    for _ in 0..700 {
        app.stepper.forward();
    }
    assert!(app.stepper.segs[app.stepper.cursor] >= 1);
    let s = screen(&app, 80, 24);
    assert!(s.contains("social photo FL") && s.contains("learner"), "{s}");
    app.stepper.cursor = 10;
    assert!(screen(&app, 160, 48).contains("D"));
}

#[test]
fn a_battery_job_returns_its_table_in_the_papers_layout() {
    let app = lab(false);
    for (i, kind) in [(0, TableKind::Individual), (3, TableKind::SocialAnti)] {
        let mut job = batteries::make(i, &app.genomes[0], 2).unwrap();
        let p = Mutex::new(JobProgress::default());
        let t = job.run(&p, &AtomicBool::new(false)).unwrap();
        assert_eq!(t.kind, kind);
        assert!(!t.ours.is_empty());
        let g = p.lock().unwrap().clone();
        assert!(g.total > 0 && g.done == g.total, "{g:?}");
    }
    let mut job = batteries::make(1, &app.genomes[0], 50).unwrap();
    let r = job.run(&Mutex::new(JobProgress::default()), &AtomicBool::new(true));
    assert_eq!(r.unwrap_err(), "cancelled");
    let mut app = app;
    let t =
        batteries::make(0, &app.genomes[0], 2).unwrap().run(&Mutex::new(Default::default()), &AtomicBool::new(false));
    app.on_job_done("Individual".into(), t);
    assert!(app.notice.as_deref().unwrap().contains("Tables pane"), "default layout has no Tables pane");
    app.set_layout("monitor");
    assert!(app.current_layout().panes().contains(&PaneKind::Tables));
    assert!(screen(&app, 80, 24).contains("2 repetitions"));
}
