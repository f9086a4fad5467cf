//! Social runs step through demo and copy segments with the battery's own trials, with
//! the demonstrator picked in the trial form (the trained one, the ghost or a probe), and
//! a battery launched from the menu fills the Tables pane.

use super::support::{lab, screen};
use crate::tui::app::{App, Request};
use crate::tui::batteries::{self, Battery};
use crate::tui::dialog::Dialog;
use crate::tui::job::JobProgress;
use crate::tui::keys::Action;
use crate::tui::layout::PaneKind;
use crate::tui::panes::arena;
use crate::tui::results::TableKind;
use crate::tui::stepper::{build, Stepper, TrialSpec};
use crate::tui::trial_run::Role;
use crossterm::event::{KeyCode, KeyEvent};
use mimic::posteval::repetition::{episode, RepSource};
use mimic::posteval::{social, Options};
use mimic::task::demo::Demonstrator;
use mimic::task::episode::Stage;
use mimic::task::{Behaviour, Condition};
use std::sync::atomic::AtomicBool;
use std::sync::Mutex;

fn press(app: &mut App, c: KeyCode) {
    app.key(KeyEvent::from(c));
}

/// In the open form, as a user does it: ↓ to the field labelled `label`, then → until it
/// shows `value`.
fn set(app: &mut App, label: &str, value: &str) {
    let form = |app: &App| match &app.dialog {
        Some(Dialog::Form(f)) => f.clone(),
        d => panic!("no form open: {d:?}"),
    };
    for _ in 0..form(app).fields.len() {
        let f = form(app);
        if f.fields[f.sel].label() == label {
            break;
        }
        press(app, KeyCode::Down);
    }
    for _ in 0..20 {
        let f = form(app);
        assert_eq!(f.fields[f.sel].label(), label, "the form has no field {label:?}");
        if f.fields[f.sel].shown() == format!("< {value} >") {
            return;
        }
        press(app, KeyCode::Right);
    }
    panic!("{label} never showed {value:?}");
}

/// Robot 0's positions in the demo-trial of repetition 0 of seed 1, with `who`: the
/// library's own episode, as `mimic trial --social anti --condition BL --demonstrator`.
fn library_demo(app: &App, who: Demonstrator) -> Vec<(f64, f64)> {
    let g = &app.genomes[app.stepper.spec.genome];
    let model = g.model.for_batteries();
    let params = g.file.genes.decode(model.cfg.dt);
    let src = RepSource { seed: 1, behaviour: Behaviour::Antiphototaxis, condition: Condition::ALL[2], rep: 0 };
    let mut ep = episode(&model, &params, src, who, None);
    let mut out = vec![];
    loop {
        match &ep.stage {
            Stage::Demo(_) => out.extend(ep.stage.record().map(|r| (r.robots[0].x, r.robots[0].y))),
            Stage::Training(_) => {}
            _ => return out,
        }
        ep.step();
    }
}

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
        let mut job = batteries::make(batteries::ALL[i], &app.genomes[0], 2, Demonstrator::Real, 1).unwrap();
        let p = Mutex::new(JobProgress::default());
        let t = job.run(&p, &AtomicBool::new(false)).unwrap();
        assert_eq!(t.kind, kind);
        assert!(!t.ours.is_empty());
        let g = p.lock().unwrap().clone();
        assert!(g.total > 0 && g.done == g.total, "{g:?}");
    }
    let mut job = batteries::make(batteries::ALL[1], &app.genomes[0], 50, Demonstrator::Real, 1).unwrap();
    let r = job.run(&Mutex::new(JobProgress::default()), &AtomicBool::new(true));
    assert_eq!(r.unwrap_err(), "cancelled");
    let mut app = app;
    let t = batteries::make(batteries::ALL[0], &app.genomes[0], 2, Demonstrator::Real, 1)
        .unwrap()
        .run(&Mutex::new(Default::default()), &AtomicBool::new(false));
    app.on_job_done("Table 1 (individual learning)".into(), t);
    assert!(app.tables.popup, "default layout has no Tables pane: the table opens as a pop-up");
    assert!(screen(&app, 80, 24).contains("2 repetitions"));
    app.key(crossterm::event::KeyEvent::from(crossterm::event::KeyCode::Esc));
    app.set_layout("monitor");
    assert!(app.current_layout().panes().contains(&PaneKind::Tables));
    assert!(screen(&app, 80, 24).contains("2 repetitions"));
}

#[test]
fn picking_circle_in_the_trial_form_steps_the_circling_probe() {
    let mut app = lab(true);
    app.act(Action::ChooseTrial);
    set(&mut app, "trial", "social: demo anti + 8 copies");
    set(&mut app, "light", "social BL");
    set(&mut app, "demonstrator", "circle");
    press(&mut app, KeyCode::Enter);
    assert!(app.dialog.is_none(), "{:?}", app.dialog);
    let spec = &app.stepper.spec;
    assert_eq!(
        (spec.social, spec.demonstrator),
        (Some((Behaviour::Antiphototaxis, Condition::ALL[2])), Demonstrator::Circle)
    );
    app.stepper.playing = false;
    let seg = |app: &App| app.stepper.info.segments[app.stepper.segs[app.stepper.cursor]].clone();
    while seg(&app).name != "demo" {
        app.stepper.next_segment();
    }
    let demo = app.stepper.segs[app.stepper.cursor];
    for _ in 0..200 {
        app.stepper.forward();
    }
    // The lab's demonstrator is the library's circling probe, step for step; the real
    // demonstrator starts where it does (the same set-up) but goes elsewhere.
    let lab_path: Vec<(f64, f64)> = (0..app.stepper.records.len())
        .filter(|&i| app.stepper.segs[i] == demo)
        .map(|i| (app.stepper.records[i].robots[0].x, app.stepper.records[i].robots[0].y))
        .collect();
    assert_eq!(lab_path.len(), 201);
    let (circle, real) = (library_demo(&app, Demonstrator::Circle), library_demo(&app, Demonstrator::Real));
    assert_eq!(lab_path[..], circle[..201]);
    assert_eq!(real[0], circle[0]);
    let apart = real.iter().zip(&circle).take(201).map(|(a, b)| (a.0 - b.0).hypot(a.1 - b.1)).fold(0.0, f64::max);
    assert!(apart > 1.0, "the real demonstrator's path is the probe's: {apart} cm apart at most");
    // The arena marks it: P instead of D, the run's title names it, the legend says what it is.
    assert_eq!(arena::demonstrator_mark(&app.stepper.info, &seg(&app).roles), "P");
    let s = screen(&app, 80, 24);
    assert!(s.contains("anti BL . circle . demo"), "{s}");
    let labelled =
        |s: &str, who: char| ['>', '/', '^', '\\', '<', 'v'].iter().any(|a| s.contains(&format!("{who}{a}")));
    assert!(labelled(&s, 'P') && !labelled(&s, 'D'), "{s}");
    app.arena.legend = true;
    let s = screen(&app, 160, 48);
    assert!(s.contains("P: a circling probe (shows neither behaviour) . L learner"), "{s}");
    // After the demo the legend still says who the demonstrator was.
    app.stepper.next_segment();
    assert_eq!(seg(&app).name, "copy 1");
    let s = screen(&app, 160, 48);
    assert!(s.contains("demonstrator in the demo: a circling probe (shows neither behaviour)"), "{s}");
    // The same seed with the real demonstrator: D, and no word of a probe.
    app.act(Action::ChooseTrial);
    set(&mut app, "demonstrator", "real");
    press(&mut app, KeyCode::Enter);
    assert_eq!(app.stepper.spec.demonstrator, Demonstrator::Real);
    while seg(&app).name != "demo" {
        app.stepper.next_segment();
    }
    app.stepper.forward();
    let s = screen(&app, 160, 48);
    assert!(labelled(&s, 'D') && !labelled(&s, 'P') && !s.contains("probe"), "{s}");
}

/// The trial form's light follows its trial: choosing a social run moves the light to a
/// condition, and cycling it then offers the four conditions only ("in front (F, 1
/// robot)" is not a social run's); back to a trial alone, only the three light fields.
#[test]
fn the_light_field_offers_only_what_the_trial_takes() {
    let mut app = lab(false);
    app.act(Action::ChooseTrial);
    let light = |app: &App| match &app.dialog {
        Some(Dialog::Form(f)) => f.fields.iter().find(|x| x.label() == "light").unwrap().shown(),
        d => panic!("no form: {d:?}"),
    };
    set(&mut app, "trial", "phototaxis");
    assert!(!light(&app).contains("social"), "{}", light(&app));
    set(&mut app, "trial", "social: demo phototaxis + 8 copies");
    assert!(light(&app).contains("social F"), "moved to a condition: {}", light(&app));
    set(&mut app, "light", "social FL");
    let mut seen = vec![];
    for key in [KeyCode::Right, KeyCode::Left] {
        for _ in 0..8 {
            press(&mut app, key);
            seen.push(light(&app));
        }
    }
    assert!(seen.iter().all(|l| l.contains("social ")), "{seen:?}");
    for c in ["FL", "FR", "BL", "BR"] {
        assert!(seen.iter().any(|l| l.contains(&format!("social {c}"))), "{c} in {seen:?}");
    }
    press(&mut app, KeyCode::Up);
    press(&mut app, KeyCode::Left); // the trial: back to tone, a trial alone
    assert!(!light(&app).contains("social"), "{}", light(&app));
    press(&mut app, KeyCode::Enter);
    if let Some(Dialog::Form(f)) = &app.dialog {
        assert!(!f.error.as_deref().unwrap_or("").contains("condition"), "a fitting light refused: {f:?}");
    }
}

#[test]
fn the_ghost_is_marked_and_the_demonstrator_is_refused_for_individual_trials() {
    let mut app = lab(false);
    app.act(Action::ChooseTrial);
    set(&mut app, "demonstrator", "ghost");
    press(&mut app, KeyCode::Enter);
    match &app.dialog {
        Some(Dialog::Form(f)) => assert!(f.error.as_deref().unwrap_or("").contains("for social runs"), "{f:?}"),
        d => panic!("a phototaxis trial with a ghost was not refused: {d:?}"),
    }
    set(&mut app, "trial", "social: demo phototaxis + 8 copies");
    set(&mut app, "light", "social FR");
    press(&mut app, KeyCode::Enter);
    assert_eq!(app.stepper.spec.demonstrator, Demonstrator::Ghost);
    app.stepper.playing = false;
    while !app.stepper.info.segments[app.stepper.segs[app.stepper.cursor]].roles.contains(&Role::Learner) {
        app.stepper.next_segment();
    }
    let roles = app.stepper.info.segments[app.stepper.segs[app.stepper.cursor]].roles.clone();
    assert_eq!(arena::demonstrator_mark(&app.stepper.info, &roles), "G");
    let legend = arena::legend(&app, &app.stepper.info, &roles).join("\n");
    assert!(legend.contains("G: a ghost demonstrator (not sensed, no contact) · L learner"), "{legend}");
    // In its training the demonstrator is the trained one, taught as usual: D.
    assert_eq!(arena::demonstrator_mark(&app.stepper.info, &[Role::Demonstrator]), "D");
    // A stop-K probe takes its K from the field below the choice.
    app.act(Action::ChooseTrial);
    set(&mut app, "demonstrator", "stop-K (K below)");
    press(&mut app, KeyCode::Down);
    for _ in 0..3 {
        press(&mut app, KeyCode::Backspace);
    }
    for c in "40".chars() {
        press(&mut app, KeyCode::Char(c));
    }
    press(&mut app, KeyCode::Enter);
    assert_eq!(app.stepper.spec.demonstrator, Demonstrator::StopsAfter(40));
    assert!(app.stepper.info.label.contains("stop-40"), "{}", app.stepper.info.label);
}

#[test]
fn a_table_2_battery_runs_with_the_demonstrator_picked() {
    let mut app = lab(false);
    app.act(Action::Battery);
    set(&mut app, "demonstrator", "circle");
    press(&mut app, KeyCode::Enter);
    match &app.dialog {
        Some(Dialog::Form(f)) => assert!(f.error.as_deref().unwrap_or("").contains("Table 2"), "{f:?}"),
        d => panic!("Table 1 with a circling probe was not refused: {d:?}"),
    }
    set(&mut app, "battery", "Table 2 + no-contact control");
    press(&mut app, KeyCode::Enter);
    assert!(matches!(&app.dialog, Some(Dialog::Form(f)) if f.error.is_some()), "{:?}", app.dialog);
    set(&mut app, "battery", "Table 2: social, antiphototaxis");
    press(&mut app, KeyCode::Enter);
    let asked = Request::Battery {
        kind: Battery::SocialAnti,
        genome: 0,
        reps: 1000,
        demonstrator: Demonstrator::Circle,
        seed: 1,
    };
    assert_eq!(app.requests.pop(), Some(asked));
    // Table 1 has no demonstrator; the controls' battery keeps the trained one.
    for b in [Battery::Individual, Battery::Control, Battery::SweepAnti] {
        assert!(batteries::make(b, &app.genomes[0], 2, Demonstrator::Circle, 1).is_err(), "{b:?}");
    }
    assert!(batteries::make(Battery::Control, &app.genomes[0], 2, Demonstrator::Real, 1).is_ok());
    // The job runs the library's Table 2 with that demonstrator, and its header says so
    // (phototaxis: shown a circling probe, the learner does not go to the light as often).
    let g = &app.genomes[0];
    let run = |who| {
        let mut job = batteries::make(Battery::SocialPhoto, g, 2, who, 1).unwrap();
        (job.name(), job.run(&Mutex::new(JobProgress::default()), &AtomicBool::new(false)).unwrap())
    };
    let (name, t) = run(Demonstrator::Circle);
    assert!(name.ends_with("· demonstrator circle"), "{name}");
    assert!(t.about.starts_with("demonstrator circle · shipped/7021-controls/agent-3 · 2 repetitions"), "{}", t.about);
    let opt = Options { reps: 2, seed: batteries::SEED, threads: 1 };
    let params = g.file.genes.decode(g.model.cfg.dt);
    let spec =
        social::Spec { behaviours: &[Behaviour::Phototaxis], demonstrator: Demonstrator::Circle, control: false };
    let lib = social::run(&g.model, &params, &opt, spec, &AtomicBool::new(false), |_, _| {}).unwrap();
    let fl = lib.rows.iter().find(|r| r.condition == Condition::ALL[0]).unwrap();
    assert_eq!(t.ours[0].values[..4], [Some(fl.s), Some(fl.e3), Some(fl.e4), Some(fl.e5)]);
    let (real_name, real) = run(Demonstrator::Real);
    assert!(
        !real_name.contains("demonstrator") && !real.about.contains("demonstrator"),
        "{real_name} / {}",
        real.about
    );
    assert_ne!(real.ours, t.ours, "the circling probe's table is the real demonstrator's");
}
