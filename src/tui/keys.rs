//! Every key of the lab, in one table: the help overlay lists it, the status line takes
//! its hints from it, and a pane's key pressed elsewhere is routed (or explained) by
//! it, so the three never disagree with the code in `app/input.rs`.

use super::layout::PaneKind;
use crossterm::event::KeyCode;

/// (keys, what they do, where they apply). Descriptions fit 26 columns, so the help
/// overlay fits two columns at 80×24.
pub const KEYS: &[(&str, &str, &str)] = &[
    ("q Ctrl-c", "quit; asks if runs evolve", "anywhere"),
    ("?", "this help", "anywhere"),
    ("Tab S-Tab", "focus next / previous pane", "anywhere (or click)"),
    ("Esc", "close dialog / help / T", "anywhere"),
    ("C", "cancel the battery (asks)", "anywhere"),
    ("m Enter", "menu of everything", "anywhere"),
    ("l", "next pane layout", "anywhere"),
    ("f", "freeze view, work goes on", "anywhere"),
    ("T", "tables pop-up (results)", "anywhere"),
    ("space", "play / pause the trial", "anywhere"),
    ("→ .  ← ,", "step forward / back", "anywhere"),
    ("Home", "back to step 0", "anywhere"),
    ("[ ]", "previous / next segment", "anywhere"),
    ("n r", "restart: new / same seed", "anywhere"),
    ("+ -", "faster / slower", "anywhere"),
    ("t", "genome, trial kind, seed…", "anywhere"),
    ("e", "new evolution run…", "anywhere"),
    ("a", "attach to run dirs…", "anywhere"),
    ("b", "post-evaluation battery…", "anywhere"),
    ("z Z", "zoom in / out", "arena (or wheel)"),
    ("c", "follow the robots", "arena"),
    ("i", "arena legend on / off", "arena"),
    ("s", "neuron states / rates", "neurons"),
    ("o", "next robot's neurons", "neurons"),
    ("j k ↓ ↑", "select neuron/run/table", "the focused pane (or wheel)"),
    ("Enter", "enlarge neuron / curves", "neurons / runs"),
    ("< >", "sort runs: other column", "runs"),
    ("/", "filter runs by name (Esc)", "runs"),
    ("R", "resume the stopped run", "runs"),
    ("g", "median + min–max per phase", "fitness, runs"),
    ("d", "dots instead of braille", "fitness"),
    ("x", "stop the selected own run", "fitness"),
    ("PgDn PgUp", "scroll a long table (J K)", "tables (or wheel)"),
];

/// The short hints of the status line, most important first (dropped from the end
/// when the line is narrow).
pub const HINTS: &[(&str, &str)] =
    &[("?", "help"), ("q", "quit"), ("spc", "play"), ("←→", "step"), ("m", "menu"), ("l", "layout"), ("f", "freeze")];

/// The focused pane's own keys, for the status line's hint.
pub fn pane_hints(kind: PaneKind) -> &'static [(&'static str, &'static str)] {
    match kind {
        PaneKind::Arena => &[("z/Z", "zoom"), ("c", "follow"), ("i", "legend"), ("[ ]", "segment")],
        PaneKind::Neurons => &[("j/k", "neuron"), ("s", "rates"), ("o", "robot"), ("Enter", "enlarge")],
        PaneKind::Fitness => &[("j/k", "run"), ("g", "aggregate"), ("d", "dots"), ("x", "stop")],
        PaneKind::Runs => &[("j/k", "run"), ("<>", "sort"), ("/", "filter"), ("Enter", "curves"), ("R", "resume")],
        PaneKind::Tables => &[("j/k", "table"), ("PgDn/PgUp", "scroll"), ("b", "battery")],
    }
}

/// The panes whose own key `k` is (empty for global keys and keys nobody binds). A
/// key of one pane pressed in another works there if that pane is shown; a key that
/// several panes read differently (`j`, `k`) works in the focused one only.
pub fn owners(k: KeyCode) -> &'static [PaneKind] {
    use PaneKind::*;
    match k {
        KeyCode::Char('s') | KeyCode::Char('o') => &[Neurons],
        KeyCode::Char('z') | KeyCode::Char('Z') | KeyCode::Char('c') | KeyCode::Char('i') => &[Arena],
        KeyCode::Char('d') | KeyCode::Char('x') => &[Fitness],
        KeyCode::Char('<') | KeyCode::Char('>') | KeyCode::Char('/') | KeyCode::Char('R') => &[Runs],
        KeyCode::PageDown | KeyCode::PageUp | KeyCode::Char('J') | KeyCode::Char('K') => &[Tables],
        KeyCode::Char('j') | KeyCode::Char('k') | KeyCode::Down | KeyCode::Up => &[Neurons, Runs, Fitness, Tables],
        _ => &[],
    }
}

/// A key as the status line names it.
pub fn key_name(k: KeyCode) -> String {
    match k {
        KeyCode::Char(' ') => "space".into(),
        KeyCode::Char(c) => c.to_string(),
        KeyCode::PageDown => "PgDn".into(),
        KeyCode::PageUp => "PgUp".into(),
        KeyCode::Down => "↓".into(),
        KeyCode::Up => "↑".into(),
        k => format!("{k:?}"),
    }
}
