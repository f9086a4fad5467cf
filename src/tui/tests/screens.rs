//! Screen snapshots of every pane and every shipped layout at 80×24 and 160×48.

use super::support::{lab, screen, text};
use crate::tui::dialog::{Dialog, Menu};
use crate::tui::keys::Action;
use crate::tui::layout::PaneKind;
use crate::tui::panes;
use ratatui::backend::TestBackend;
use ratatui::Terminal;

const SIZES: [(u16, u16); 2] = [(80, 24), (160, 48)];

fn pane(kind: PaneKind, app: &crate::tui::app::App, w: u16, h: u16) -> String {
    let mut t = Terminal::new(TestBackend::new(w, h)).unwrap();
    t.draw(|f| panes::draw(kind, app, &app.view(), f.area(), f.buffer_mut(), true)).unwrap();
    text(t.backend().buffer())
}

#[test]
fn every_pane_at_both_sizes() {
    let app = lab(false);
    for kind in [PaneKind::Fitness, PaneKind::Arena, PaneKind::Neurons, PaneKind::Tables, PaneKind::Runs] {
        for (w, h) in SIZES {
            insta::assert_snapshot!(format!("pane_{kind:?}_{w}x{h}"), pane(kind, &app, w, h));
        }
    }
}

#[test]
fn every_shipped_layout_at_both_sizes() {
    let mut app = lab(false);
    let names: Vec<String> = app.layouts.all.iter().map(|l| l.name.clone()).collect();
    for n in names {
        assert!(app.set_layout(&n));
        for (w, h) in SIZES {
            insta::assert_snapshot!(format!("layout_{n}_{w}x{h}"), screen(&app, w, h));
        }
    }
}

#[test]
fn ascii_mode_has_no_braille_or_block_glyphs() {
    let app = lab(true);
    let s = screen(&app, 80, 24);
    insta::assert_snapshot!("ascii_default_80x24", s);
    assert!(!s.chars().any(|c| ('\u{2800}'..='\u{28ff}').contains(&c) || ('\u{2581}'..='\u{2588}').contains(&c)));
}

#[test]
fn overlays_and_small_screens() {
    let mut app = lab(false);
    app.help = true;
    assert!(screen(&app, 80, 24).contains("best: a run's best fitness so far"), "the help says what best means");
    insta::assert_snapshot!("help_80x24", screen(&app, 80, 24));
    insta::assert_snapshot!("help_160x48", screen(&app, 160, 48));
    app.help = false;
    app.dialog = Some(Dialog::Menu(Menu::main(&app.keys)));
    insta::assert_snapshot!("menu_80x24", screen(&app, 80, 24));
    app.dialog = None;
    app.act(Action::ChooseTrial);
    insta::assert_snapshot!("trial_form_80x24", screen(&app, 80, 24));
    app.dialog = None;
    app.act(Action::NewRun);
    insta::assert_snapshot!("evolve_form_80x24", screen(&app, 80, 24));
    app.dialog = None;
    app.act(Action::Battery);
    insta::assert_snapshot!("battery_form_80x24", screen(&app, 80, 24));
    app.dialog = None;
    let s = screen(&app, 50, 12);
    assert!(s.contains("enlarge the terminal to at least 60×16"), "{s}");
    insta::assert_snapshot!("too_small_50x12", s);
}

#[test]
fn neurons_enlarged_rates_and_a_running_job() {
    let mut app = lab(false);
    app.neurons.enlarged = true;
    app.neurons.rates = true;
    app.neurons.sel = 15;
    insta::assert_snapshot!("neurons_enlarged_rates_80x24", pane(PaneKind::Neurons, &app, 80, 24));
    app.job =
        Some(crate::tui::job::JobProgress { name: "Table 1".into(), done: 250, total: 1000, ..Default::default() });
    insta::assert_snapshot!("tables_with_progress_80x24", pane(PaneKind::Tables, &app, 80, 24));
}

/// A social run with a circling probe, in its demo-trial: the probe is P, the title names
/// it, and so does the legend (`i`).
#[test]
fn a_probe_demonstrator_in_the_arena() {
    let mut app = lab(false);
    let social = Some((mimic::task::Behaviour::Antiphototaxis, mimic::task::Condition::ALL[2]));
    let who = mimic::task::demo::Demonstrator::Circle;
    app.start_trial(crate::tui::stepper::TrialSpec { social, demonstrator: who, ..Default::default() });
    app.stepper.playing = false;
    app.neurons.robot = 1;
    while app.stepper.info.segments[app.stepper.segs[app.stepper.cursor]].name != "demo" {
        app.stepper.next_segment();
    }
    for _ in 0..150 {
        app.stepper.forward();
    }
    insta::assert_snapshot!("arena_circle_probe_80x24", screen(&app, 80, 24));
    app.arena.legend = true;
    insta::assert_snapshot!("arena_circle_probe_legend_80x24", screen(&app, 80, 24));
}
