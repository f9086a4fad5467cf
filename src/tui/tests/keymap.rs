//! The one key map (issue #16): help, bindings and dispatch agree — every action has keys
//! and a help row, every default key does its action where it applies, no key does two
//! things in one place, and a rebound key works and is shown everywhere.

use super::support::{code, k, lab, lab_with_own_run, screen};
use crate::tui::app::App;
use crate::tui::dialog::Dialog;
use crate::tui::keyname::{key_name, normal};
use crate::tui::keys::{Action, DialogKind, KeyMap, Scope, ACTIONS, ROWS};
use crate::tui::layout::PaneKind;
use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

/// What a key can change, in one comparable string.
fn state(a: &App) -> String {
    format!(
        "{:?}",
        (
            (a.help, &a.dialog, a.layouts.focus, a.layouts.at, a.quit, a.detach, &a.notice, &a.requests),
            (a.stepper.cursor, a.stepper.playing, a.stepper.speed, &a.stepper.spec, a.stepper.records.len()),
            (&a.arena, &a.neurons, &a.runs_view, a.fitness.dots, a.fitness.aggregate, a.runs_view.sel),
            (a.tables.sel, a.tables.scroll, a.frozen.is_some(), a.tables.popup, a.note.at),
        )
    )
}

/// A lab with `pane` focused (in the first layout that has it), set up so that `a` has
/// something to do.
fn lab_for(a: Action, pane: PaneKind) -> App {
    let mut app = lab(false);
    let l = app.layouts.all.iter().position(|l| l.panes().contains(&pane)).expect("a layout shows every pane");
    app.layouts.at = l;
    app.layouts.focus = app.current_layout().panes().iter().position(|&p| p == pane).unwrap();
    match a {
        Action::Close => {
            app.act(Action::Freeze);
        }
        Action::NextRobot => {
            let spec = crate::tui::stepper::TrialSpec { robots: 2, ..app.stepper.spec.clone() };
            app.start_trial(spec);
        }
        Action::CancelBattery => {
            app.job = Some(crate::tui::job::JobProgress { name: "T1".into(), done: 1, total: 9, ..Default::default() })
        }
        Action::ScrollDown => app.tables.scroll_max.set(10),
        Action::ScrollUp => app.tables.scroll = 5,
        Action::StepBack | Action::PrevSegment => app.stepper.cursor = 40,
        Action::Slower => app.stepper.speed = 2,
        _ => {}
    }
    app
}

/// A lab with a dialog of `kind` open, set up so that an action there has something
/// to do (a form with a choice field, or the seed, selected; a note scrolled a little).
fn lab_in_dialog(kind: DialogKind) -> App {
    let mut app = match kind {
        DialogKind::QuitQuestion => lab_with_own_run(),
        _ => lab(false),
    };
    match kind {
        DialogKind::Menu => app.act(Action::Menu),
        DialogKind::Form => app.act(Action::ChooseTrial),
        // The robots (three choices) and the seed.
        DialogKind::Choice | DialogKind::Number => {
            app.act(Action::ChooseTrial);
            if let Some(Dialog::Form(f)) = app.dialog.as_mut() {
                let seed = f.fields.iter().position(|x| x.label() == "seed").unwrap();
                f.sel = if kind == DialogKind::Choice { 1 } else { seed };
            }
            true
        }
        DialogKind::QuitQuestion => app.act(Action::Quit),
        DialogKind::CancelQuestion => {
            app.job = Some(crate::tui::job::JobProgress { name: "T1".into(), done: 1, total: 9, ..Default::default() });
            app.act(Action::CancelBattery)
        }
        DialogKind::Note => {
            app.dialog = Some(Dialog::Message("a\nlong\nnote".into()));
            app.note.max.set(20);
            app.note.at = 12;
            true
        }
        DialogKind::Help => app.act(Action::Help),
        // A filter being typed in the Runs pane (focused).
        DialogKind::Filter => {
            let l = app.layouts.all.iter().position(|l| l.panes().contains(&PaneKind::Runs)).unwrap();
            app.layouts.at = l;
            app.layouts.focus = app.current_layout().panes().iter().position(|&p| p == PaneKind::Runs).unwrap();
            app.act(Action::Filter);
            app.runs_view.filter = "zz".into();
            true
        }
    };
    match kind {
        DialogKind::Help => assert!(app.help && app.dialog.is_none()),
        DialogKind::Filter => assert!(app.runs_view.typing && app.dialog.is_none()),
        _ => assert_eq!(app.dialog.as_ref().map(|d| d.kinds().contains(&kind)), Some(true), "{kind:?}"),
    }
    app
}

/// (a) Every action has keys and a description, is in one help row, and the help shows
/// exactly the map's keys, row by row.
#[test]
fn every_action_has_keys_and_a_description_and_help_shows_exactly_them() {
    let m = KeyMap::default();
    for (i, info) in ACTIONS.iter().enumerate() {
        assert_eq!(info.action as usize, i, "ACTIONS out of Action order at {}", info.name);
        assert!(!m.keys(info.action).is_empty(), "{} has no key", info.name);
        assert!(!info.action.description().is_empty(), "{} has no description", info.name);
        assert_eq!(ROWS.iter().filter(|r| r.0.contains(&info.action)).count(), 1, "{} in one help row", info.name);
        assert_eq!(Action::by_name(info.name), Some(info.action));
    }
    let app = lab(false);
    let shown = crate::tui::panes::help::rows(&app);
    assert_eq!(shown.len(), ROWS.len());
    // The key names of the help, in order, are the bindings of its rows' actions.
    let in_help: Vec<String> = shown.iter().flat_map(|r| r.0.split_whitespace().map(String::from)).collect();
    let bound: Vec<String> =
        ROWS.iter().flat_map(|r| r.0.iter().flat_map(|&a| m.keys(a).iter().map(|k| key_name(*k)))).collect();
    assert_eq!(in_help, bound);
    // And on screen, one column at 160×48: every row with its keys.
    let mut app = lab(false);
    app.help = true;
    let s = screen(&app, 160, 48);
    for (keys, what, wher) in &shown {
        let line = format!("{keys:<10} {what}");
        assert!(s.lines().any(|l| l.contains(&line) && l.contains(wher)), "help lacks {line:?} ({wher}):\n{s}");
    }
}

/// (b) Every default key of every action, pressed where the action applies, does what
/// the action does (and that is not nothing).
#[test]
fn every_default_key_performs_its_action() {
    let m = KeyMap::default();
    for info in ACTIONS {
        let panes: Vec<PaneKind> = match info.scope {
            // A pane where no pane key shadows a global one.
            Scope::Global => vec![PaneKind::Arena],
            Scope::Panes(ps) => ps.to_vec(),
            // In every dialog it works in.
            Scope::Dialogs(ds) => {
                for &d in ds {
                    let mut want = lab_in_dialog(d);
                    let before = state(&want);
                    assert!(want.dialog_action(info.action), "{} did nothing in the {d:?}", info.name);
                    assert_ne!(state(&want), before, "{} changed nothing in the {d:?}", info.name);
                    for &key in m.keys(info.action) {
                        let mut got = lab_in_dialog(d);
                        got.key(key);
                        assert_eq!(state(&got), state(&want), "{} in the {d:?} is not {}", key_name(key), info.name);
                    }
                }
                continue;
            }
        };
        // Close (Esc) cancels the menu, forms and questions too.
        if info.action == Action::Close {
            for &d in crate::tui::keys::CLOSE_DIALOGS {
                let mut want = lab_in_dialog(d);
                assert!(want.dialog_action(Action::Close) && want.dialog.is_none(), "close in the {d:?}");
                for &key in m.keys(Action::Close) {
                    let mut got = lab_in_dialog(d);
                    got.key(key);
                    assert_eq!(state(&got), state(&want), "{} in the {d:?} is not close", key_name(key));
                }
            }
        }
        for &pane in &panes {
            let mut want = lab_for(info.action, pane);
            let before = state(&want);
            assert!(want.act(info.action), "{} did nothing in {pane:?}", info.name);
            assert_ne!(state(&want), before, "{} changed nothing in {pane:?}", info.name);
            for &key in m.keys(info.action) {
                let mut got = lab_for(info.action, pane);
                got.key(key);
                assert_eq!(state(&got), state(&want), "{} in {pane:?} is not what {} does", key_name(key), info.name);
            }
        }
    }
}

/// (c) No key is bound to two actions whose scopes overlap: not by default, not after
/// a rebinding.
#[test]
fn no_key_does_two_things_in_one_place() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("keys.ron");
    std::fs::write(&p, r#"(bindings: { "play": ["p"], "zoom_in": ["+"], "quit": ["ctrl-q", "q"] })"#).unwrap();
    for m in [KeyMap::default(), crate::tui::keyfile::load(&p).unwrap()] {
        assert_eq!(m.conflict(), None);
        for (i, a) in ACTIONS.iter().enumerate() {
            for b in &ACTIONS[i + 1..] {
                let share = m.keys(a.action).iter().any(|x| m.keys(b.action).iter().any(|y| normal(*x) == normal(*y)));
                let field = |d: &DialogKind| matches!(d, DialogKind::Choice | DialogKind::Number);
                let form = |d: &DialogKind| *d == DialogKind::Form;
                let common_pane = match (a.scope, b.scope) {
                    (Scope::Global, Scope::Global) => true,
                    (Scope::Panes(x), Scope::Panes(y)) => x.iter().any(|p| y.contains(p)),
                    // A choice or a number field is in a form.
                    (Scope::Dialogs(x), Scope::Dialogs(y)) => x
                        .iter()
                        .any(|d| y.contains(d) || (form(d) && y.iter().any(field)) || (field(d) && y.iter().any(form))),
                    // Close (Esc) cancels the menu, forms and questions (not a note, nor the
                    // help, which it closes as its own key does, nor a filter being typed).
                    (Scope::Global, Scope::Dialogs(d)) if a.action == Action::Close => {
                        d.iter().any(|d| !matches!(d, DialogKind::Note | DialogKind::Help | DialogKind::Filter))
                    }
                    // A pane's own key comes first in its pane (Enter: menu, but enlarge in
                    // Neurons), and a dialog's in the dialog (before q's quit).
                    _ => false,
                };
                assert!(!(share && common_pane), "{} and {} share a key", a.name, b.name);
            }
        }
    }
    // A key that shadows: "+" zooms in the Arena, and is faster elsewhere.
    let mut a = crate::tui::build_app(&crate::tui::Options { keys: Some(p), ..Default::default() }).unwrap();
    a.key(k('+'));
    assert!(a.arena.zoom > 1.0 && a.stepper.speed == 0);
    a.key(code(KeyCode::Tab));
    a.key(k('+'));
    assert_eq!(a.stepper.speed, 1);
}

/// (d) keys.ron rebinding play to `p` (and the trial form to F2): `p` plays and space
/// does not, and the help, the status line and the menu name the new keys.
#[test]
fn a_rebound_key_works_and_is_shown_everywhere() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("keys.ron");
    let text =
        "// mine\n(bindings: {\n  \"play\": [\"p\"],\n  \"choose_trial\": [\"f2\"],\n  \"freeze\": [\"ctrl-f\"],\n  \"dialog_ok\": [\"f5\"],\n})\n";
    std::fs::write(&p, text).unwrap();
    let opts = crate::tui::Options { keys: Some(p), ..Default::default() };
    let mut a = crate::tui::build_app(&opts).unwrap();
    let playing = a.stepper.playing;
    a.key(k(' '));
    assert_eq!(a.stepper.playing, playing, "space still plays");
    a.key(k('p'));
    assert_eq!(a.stepper.playing, !playing, "p does not play");
    a.key(k('t'));
    assert!(a.dialog.is_none(), "t still opens the trial form");
    a.key(code(KeyCode::F(2)));
    assert!(matches!(a.dialog, Some(Dialog::Form(_))));
    a.dialog = None;
    a.notice = None;
    let s = screen(&a, 160, 48);
    assert!(s.contains("p:play") && !s.contains("spc:play"), "status line:\n{s}");
    a.help = true;
    let s = screen(&a, 160, 48);
    // (Space still changes a form's choice: only play's key moved.)
    assert!(s.contains(&format!("{:<10} play / pause the trial", "p")) && !s.contains("space      play"), "{s}");
    assert!(s.contains(&format!("{:<10} genome, trial kind, seed…", "F2")), "{s}");
    assert!(s.contains(&format!("{:<10} do the item / send form", "F5")), "{s}");
    a.help = false;
    a.key(k('m'));
    let s = screen(&a, 80, 24);
    assert!(s.contains(&format!("{:<24} F2", "Step a trial…")), "{s}");
    // A dialog's key too: F5 does the menu's item and Enter does not; the menu says so.
    assert!(s.contains("↑↓ choose · F5 · Esc"), "{s}");
    a.key(code(KeyCode::Enter));
    assert!(matches!(a.dialog, Some(Dialog::Menu(_))), "Enter still does the menu item");
    a.key(code(KeyCode::F(5)));
    assert!(matches!(a.dialog, Some(Dialog::Form(_))), "F5 does not do the menu item");
    assert!(screen(&a, 80, 24).contains("digits · F5 go · Esc"));
    a.key(code(KeyCode::Esc));
    a.key(KeyEvent::new(KeyCode::Char('f'), KeyModifiers::CONTROL));
    assert!(a.frozen.is_some());
    assert!(screen(&a, 80, 24).contains("FROZEN (Ctrl-f)"));
}

/// (e) The help's own close key (Enter) and the typed Runs filter's cancel key (Esc)
/// come from the key map: rebound in keys.ron, the new key does it and the old does not.
#[test]
fn help_close_and_filter_cancel_are_rebindable() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("keys.ron");
    std::fs::write(&p, r#"(bindings: { "help_close": ["f3"], "filter_cancel": ["f4"] })"#).unwrap();
    let mut a = crate::tui::build_app(&crate::tui::Options { keys: Some(p), ..Default::default() }).unwrap();
    // Defaults first: Enter closes the help, Esc clears the filter being typed.
    let mut b = lab(false);
    b.key(k('?'));
    b.key(code(KeyCode::Enter));
    assert!(!b.help, "Enter closes the help by default");
    a.key(k('?'));
    a.key(code(KeyCode::Enter));
    assert!(a.help, "Enter no longer closes the help");
    assert!(screen(&a, 160, 48).contains(&format!("{:<10} this help / close it", "? F3")));
    a.key(code(KeyCode::F(3)));
    assert!(!a.help, "F3 closes the help");
    // Esc (Close) and ? (Help) still close it.
    a.key(k('?'));
    a.key(code(KeyCode::Esc));
    assert!(!a.help);

    let runs = a.layouts.all.iter().position(|l| l.panes().contains(&PaneKind::Runs)).unwrap();
    a.layouts.at = runs;
    a.layouts.focus = a.current_layout().panes().iter().position(|&p| p == PaneKind::Runs).unwrap();
    a.key(k('/'));
    for c in "zz".chars() {
        a.key(k(c));
    }
    a.key(code(KeyCode::Esc));
    assert!(a.runs_view.typing && a.runs_view.filter == "zz", "Esc no longer cancels the filter typed");
    a.key(code(KeyCode::F(4)));
    assert!(!a.runs_view.typing && a.runs_view.filter.is_empty(), "F4 cancels it");
    // A character is text in the filter, even if it is the cancel key.
    let d2 = tempfile::tempdir().unwrap();
    let p2 = d2.path().join("keys.ron");
    std::fs::write(&p2, r#"(bindings: { "filter_cancel": ["x"] })"#).unwrap();
    let mut c = crate::tui::build_app(&crate::tui::Options { keys: Some(p2), ..Default::default() }).unwrap();
    c.layouts.at = runs;
    c.layouts.focus = a.layouts.focus;
    c.key(k('/'));
    c.key(k('x'));
    assert!(c.runs_view.typing && c.runs_view.filter == "x");
    c.key(code(KeyCode::Enter));
    assert!(!c.runs_view.typing && c.runs_view.filter == "x", "Enter (dialog_ok) keeps the typed filter");
    // dialog_ok rebound: its new key keeps the filter, Enter is no longer it.
    let p3 = d2.path().join("keys3.ron");
    std::fs::write(&p3, r#"(bindings: { "dialog_ok": ["f5"] })"#).unwrap();
    let mut e = crate::tui::build_app(&crate::tui::Options { keys: Some(p3), ..Default::default() }).unwrap();
    e.layouts.at = runs;
    e.layouts.focus = a.layouts.focus;
    e.key(k('/'));
    e.key(k('y'));
    e.key(code(KeyCode::Enter));
    assert!(e.runs_view.typing, "Enter no longer keeps it");
    e.key(code(KeyCode::F(5)));
    assert!(!e.runs_view.typing && e.runs_view.filter == "y", "F5 keeps it");
}

/// (f) Quit's Ctrl-C quits from anywhere, so a dialog's or a pane's action bound to it
/// would never run: keys.ron is refused as for any other conflict.
#[test]
fn an_action_bound_to_ctrl_c_is_a_conflict() {
    let p = std::path::Path::new("/home/u/.config/mimic/keys.ron");
    for (text, says) in [
        (
            r#"(bindings: { "dialog_ok": ["ctrl-c"] })"#,
            "Ctrl-c is bound to both \"quit\" and \"dialog_ok\" (Ctrl-c quits from anywhere, the menu too)",
        ),
        (
            r#"(bindings: { "help_close": ["ctrl-c"] })"#,
            "\"quit\" and \"help_close\" (Ctrl-c quits from anywhere, the help too)",
        ),
        (
            r#"(bindings: { "zoom_in": ["ctrl-c"] })"#,
            "\"quit\" and \"zoom_in\" (Ctrl-c quits from anywhere, the Arena pane too)",
        ),
        // Quit's other keys too, when they are not text.
        (r#"(bindings: { "quit": ["f10"], "yes": ["f10"] })"#, "\"quit\" and \"yes\" (F10 quits from anywhere"),
    ] {
        let e = crate::tui::keyfile::parse(p, text).err().unwrap_or_else(|| panic!("{text} was taken")).to_string();
        assert!(
            e.starts_with("/home/u/.config/mimic/keys.ron: ") && e.contains(says) && !e.contains('\n'),
            "{text}: {e}"
        );
        assert!(e.ends_with("; give one of them another key"), "{e}");
    }
    // A text quit key (q) is a dialog's or a pane's to share: their own keys come first.
    assert!(crate::tui::keyfile::parse(p, r#"(bindings: { "yes": ["q"], "zoom_in": ["q"] })"#).is_ok());
}
