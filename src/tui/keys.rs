//! The lab's one key map: every action, its keys, what it does and where it applies.
//! `app/input.rs` looks the pressed key up here and then acts on the action; the `?`
//! help, the status line's hints and the menu's labels are all written from it, so a
//! key rebound in `keys.ron` (see `keyfile.rs`) is shown by its new name everywhere.
//!
//! Scopes: a global action works in any pane; a pane action where its pane is focused
//! (and, for a key only one pane reads, in that pane when it is shown). A pane's own
//! key comes first in its pane: Enter opens the menu, but in Neurons and Runs it
//! enlarges. So two global actions, or two pane actions of a common pane, never share
//! a key; a pane action may share a global one's.
//!
//! Dialogs (the menu, forms, the quit and cancel questions, notes) and the text fields
//! (form text, the Runs filter) keep their own keys, shown in the dialog itself: keys
//! typed into a text field are text.

use super::layout::PaneKind;
use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

/// Everything a key can do in the lab (`ACTIONS` holds them in this order).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Action {
    Quit,
    Help,
    FocusNext,
    FocusPrev,
    Close,
    CancelBattery,
    Menu,
    NextLayout,
    Freeze,
    Tables,
    Play,
    StepForward,
    StepBack,
    StepZero,
    PrevSegment,
    NextSegment,
    NewSeed,
    SameSeed,
    Faster,
    Slower,
    ChooseTrial,
    NewRun,
    Attach,
    Battery,
    ZoomIn,
    ZoomOut,
    Follow,
    Legend,
    Rates,
    NextRobot,
    SelectDown,
    SelectUp,
    Open,
    SortPrev,
    SortNext,
    Filter,
    Resume,
    Aggregate,
    Dots,
    StopRun,
    ScrollDown,
    ScrollUp,
}

/// Where an action applies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scope {
    Global,
    Panes(&'static [PaneKind]),
}

impl Scope {
    /// Whether one key may not be bound to actions of both scopes (see the module doc).
    pub fn overlaps(self, other: Scope) -> bool {
        match (self, other) {
            (Scope::Global, Scope::Global) => true,
            (Scope::Panes(a), Scope::Panes(b)) => a.iter().any(|p| b.contains(p)),
            _ => false,
        }
    }
}

/// An action's name in `keys.ron`, its default keys (as `keyfile::parse_key` reads
/// them) and its scope.
pub struct Info {
    pub action: Action,
    pub name: &'static str,
    pub keys: &'static [&'static str],
    pub scope: Scope,
}

const fn info(action: Action, name: &'static str, keys: &'static [&'static str], scope: Scope) -> Info {
    Info { action, name, keys, scope }
}

use Action as A;
use PaneKind::{Arena, Fitness, Neurons, Runs, Tables};
use Scope::Global as G;
const SELECTING: Scope = Scope::Panes(&[Neurons, Runs, Fitness, Tables]);

/// Every action, in `Action` order, with its defaults.
pub const ACTIONS: &[Info] = &[
    info(A::Quit, "quit", &["q", "ctrl-c"], G),
    info(A::Help, "help", &["?"], G),
    info(A::FocusNext, "focus_next", &["tab"], G),
    info(A::FocusPrev, "focus_prev", &["shift-tab"], G),
    info(A::Close, "close", &["esc"], G),
    info(A::CancelBattery, "cancel_battery", &["C"], G),
    info(A::Menu, "menu", &["m", "enter"], G),
    info(A::NextLayout, "next_layout", &["l"], G),
    info(A::Freeze, "freeze", &["f"], G),
    info(A::Tables, "tables", &["T"], G),
    info(A::Play, "play", &["space"], G),
    info(A::StepForward, "step_forward", &["right", "."], G),
    info(A::StepBack, "step_back", &["left", ","], G),
    info(A::StepZero, "step_zero", &["home"], G),
    info(A::PrevSegment, "prev_segment", &["["], G),
    info(A::NextSegment, "next_segment", &["]"], G),
    info(A::NewSeed, "new_seed", &["n"], G),
    info(A::SameSeed, "same_seed", &["r"], G),
    info(A::Faster, "faster", &["+", "="], G),
    info(A::Slower, "slower", &["-"], G),
    info(A::ChooseTrial, "choose_trial", &["t"], G),
    info(A::NewRun, "new_run", &["e"], G),
    info(A::Attach, "attach", &["a"], G),
    info(A::Battery, "battery", &["b"], G),
    info(A::ZoomIn, "zoom_in", &["z"], Scope::Panes(&[Arena])),
    info(A::ZoomOut, "zoom_out", &["Z"], Scope::Panes(&[Arena])),
    info(A::Follow, "follow", &["c"], Scope::Panes(&[Arena])),
    info(A::Legend, "legend", &["i"], Scope::Panes(&[Arena])),
    info(A::Rates, "rates", &["s"], Scope::Panes(&[Neurons])),
    info(A::NextRobot, "next_robot", &["o"], Scope::Panes(&[Neurons])),
    info(A::SelectDown, "select_down", &["j", "down"], SELECTING),
    info(A::SelectUp, "select_up", &["k", "up"], SELECTING),
    info(A::Open, "open", &["enter"], Scope::Panes(&[Neurons, Runs])),
    info(A::SortPrev, "sort_prev", &["<"], Scope::Panes(&[Runs])),
    info(A::SortNext, "sort_next", &[">"], Scope::Panes(&[Runs])),
    info(A::Filter, "filter", &["/"], Scope::Panes(&[Runs])),
    info(A::Resume, "resume", &["R"], Scope::Panes(&[Runs])),
    // Works in any pane, though it is the Fitness and Runs panes it changes.
    info(A::Aggregate, "aggregate", &["g"], G),
    info(A::Dots, "dots", &["d"], Scope::Panes(&[Fitness])),
    info(A::StopRun, "stop_run", &["x"], Scope::Panes(&[Fitness])),
    info(A::ScrollDown, "scroll_down", &["pgdn", "J"], Scope::Panes(&[Tables])),
    info(A::ScrollUp, "scroll_up", &["pgup", "K"], Scope::Panes(&[Tables])),
];

/// The help's rows: the actions of a row (their keys shown in this order), what they
/// do and where they apply. Descriptions fit 26 columns, so the help overlay fits two
/// columns at 80×24. Every action is in exactly one row.
pub const ROWS: &[(&[Action], &str, &str)] = &[
    (&[A::Quit], "quit; asks if runs evolve", "anywhere"),
    (&[A::Help], "this help", "anywhere"),
    (&[A::FocusNext, A::FocusPrev], "focus next / previous pane", "anywhere (or click)"),
    (&[A::Close], "close dialog / help / T", "anywhere"),
    (&[A::CancelBattery], "cancel the battery (asks)", "anywhere"),
    (&[A::Menu], "menu of everything", "anywhere"),
    (&[A::NextLayout], "next pane layout", "anywhere"),
    (&[A::Freeze], "freeze view, work goes on", "anywhere"),
    (&[A::Tables], "tables pop-up (results)", "anywhere"),
    (&[A::Play], "play / pause the trial", "anywhere"),
    (&[A::StepForward, A::StepBack], "step forward / back", "anywhere"),
    (&[A::StepZero], "back to step 0", "anywhere"),
    (&[A::PrevSegment, A::NextSegment], "previous / next segment", "anywhere"),
    (&[A::NewSeed, A::SameSeed], "restart: new / same seed", "anywhere"),
    (&[A::Faster, A::Slower], "faster / slower", "anywhere"),
    (&[A::ChooseTrial], "genome, trial kind, seed…", "anywhere"),
    (&[A::NewRun], "new evolution run…", "anywhere"),
    (&[A::Attach], "attach to run dirs…", "anywhere"),
    (&[A::Battery], "post-evaluation battery…", "anywhere"),
    (&[A::ZoomIn, A::ZoomOut], "zoom in / out", "arena (or wheel)"),
    (&[A::Follow], "follow the robots", "arena"),
    (&[A::Legend], "arena legend on / off", "arena"),
    (&[A::Rates], "neuron states / rates", "neurons"),
    (&[A::NextRobot], "next robot's neurons", "neurons"),
    (&[A::SelectDown, A::SelectUp], "select neuron/run/table", "the focused pane (or wheel)"),
    (&[A::Open], "enlarge neuron / curves", "neurons / runs"),
    (&[A::SortPrev, A::SortNext], "sort runs: other column", "runs"),
    (&[A::Filter], "filter runs by name (Esc)", "runs"),
    (&[A::Resume], "resume the stopped run", "runs"),
    (&[A::Aggregate], "median + min–max per phase", "fitness, runs"),
    (&[A::Dots], "dots instead of braille", "fitness"),
    (&[A::StopRun], "stop the selected own run", "fitness"),
    (&[A::ScrollDown], "scroll a long table down", "tables (or wheel)"),
    (&[A::ScrollUp], "scroll a long table up", "tables (or wheel)"),
];

/// A status-line hint: the first key of each action, joined by the separator, and what
/// they do.
pub type Hint = (&'static [Action], &'static str, &'static str);

/// The global hints of the status line, most important first (dropped from the end
/// when the line is narrow).
pub const HINTS: &[Hint] = &[
    (&[A::Help], "", "help"),
    (&[A::Quit], "", "quit"),
    (&[A::Play], "", "play"),
    (&[A::StepBack, A::StepForward], "", "step"),
    (&[A::Menu], "", "menu"),
    (&[A::NextLayout], "", "layout"),
    (&[A::Freeze], "", "freeze"),
];

const JK: &[Action] = &[A::SelectDown, A::SelectUp];

/// The focused pane's own keys, for the status line's hint.
pub fn pane_hints(kind: PaneKind) -> &'static [Hint] {
    match kind {
        Arena => &[
            (&[A::ZoomIn, A::ZoomOut], "/", "zoom"),
            (&[A::Follow], "", "follow"),
            (&[A::Legend], "", "legend"),
            (&[A::PrevSegment, A::NextSegment], " ", "segment"),
        ],
        Neurons => &[
            (JK, "/", "neuron"),
            (&[A::Rates], "", "rates"),
            (&[A::NextRobot], "", "robot"),
            (&[A::Open], "", "enlarge"),
        ],
        Fitness => &[
            (JK, "/", "run"),
            (&[A::Aggregate], "", "aggregate"),
            (&[A::Dots], "", "dots"),
            (&[A::StopRun], "", "stop"),
        ],
        Runs => &[
            (JK, "/", "run"),
            (&[A::SortPrev, A::SortNext], "", "sort"),
            (&[A::Filter], "", "filter"),
            (&[A::Open], "", "curves"),
            (&[A::Resume], "", "resume"),
        ],
        Tables => &[(JK, "/", "table"), (&[A::ScrollDown, A::ScrollUp], "/", "scroll"), (&[A::Battery], "", "battery")],
    }
}

impl Action {
    pub fn info(self) -> &'static Info {
        &ACTIONS[self as usize]
    }
    pub fn name(self) -> &'static str {
        self.info().name
    }
    pub fn scope(self) -> Scope {
        self.info().scope
    }
    /// What the help says it does (its row's description).
    pub fn description(self) -> &'static str {
        ROWS.iter().find(|r| r.0.contains(&self)).map_or("", |r| r.1)
    }
    pub fn by_name(name: &str) -> Option<Action> {
        ACTIONS.iter().find(|i| i.name == name).map(|i| i.action)
    }
}

/// A key as the map compares it: Shift is dropped where the key itself carries it (an
/// upper-case letter, Shift-Tab), and only Ctrl, Alt and Shift count.
pub fn normal(k: KeyEvent) -> (KeyCode, KeyModifiers) {
    let mut m = k.modifiers & (KeyModifiers::CONTROL | KeyModifiers::ALT | KeyModifiers::SHIFT);
    if matches!(k.code, KeyCode::Char(_) | KeyCode::BackTab) {
        m -= KeyModifiers::SHIFT;
    }
    (k.code, m)
}

/// Whether `k` is text in a text field (a character without Ctrl or Alt).
pub fn is_text(k: KeyEvent) -> bool {
    matches!(k.code, KeyCode::Char(_)) && !k.modifiers.intersects(KeyModifiers::CONTROL | KeyModifiers::ALT)
}

/// A key as the help names it.
pub fn key_name(k: KeyEvent) -> String {
    let (code, m) = normal(k);
    let base = match code {
        KeyCode::Char(' ') => "space".into(),
        KeyCode::Char(c) => c.to_string(),
        KeyCode::BackTab => "S-Tab".into(),
        KeyCode::PageDown => "PgDn".into(),
        KeyCode::PageUp => "PgUp".into(),
        KeyCode::Down => "↓".into(),
        KeyCode::Up => "↑".into(),
        KeyCode::Left => "←".into(),
        KeyCode::Right => "→".into(),
        KeyCode::F(n) => format!("F{n}"),
        KeyCode::Delete => "Del".into(),
        KeyCode::Insert => "Ins".into(),
        k => format!("{k:?}"),
    };
    let mut s = String::new();
    if m.contains(KeyModifiers::CONTROL) {
        s.push_str("Ctrl-");
    }
    if m.contains(KeyModifiers::SHIFT) {
        s.push_str("S-");
    }
    s + &base
}

/// A key as the status line names it (shorter where it can be).
pub fn short_name(k: KeyEvent) -> String {
    match key_name(k).as_str() {
        "space" => "spc".into(),
        n => n.into(),
    }
}

/// The keys of every action (defaults, or as `keys.ron` rebinds them).
#[derive(Clone, Debug, PartialEq)]
pub struct KeyMap {
    /// In `Action` order.
    keys: Vec<Vec<KeyEvent>>,
}

impl Default for KeyMap {
    fn default() -> KeyMap {
        let keys = ACTIONS
            .iter()
            .map(|i| i.keys.iter().map(|s| super::keyfile::parse_key(s).expect("default key parses")).collect())
            .collect();
        KeyMap { keys }
    }
}

impl KeyMap {
    pub fn keys(&self, a: Action) -> &[KeyEvent] {
        &self.keys[a as usize]
    }

    /// Rebinds `a` (the caller checks conflicts with `conflict`).
    pub fn bind(&mut self, a: Action, keys: Vec<KeyEvent>) {
        self.keys[a as usize] = keys;
    }

    /// Whether `k` is one of `a`'s keys.
    pub fn is(&self, k: KeyEvent, a: Action) -> bool {
        self.keys(a).iter().any(|b| normal(*b) == normal(k))
    }

    fn find(&self, k: KeyEvent, pick: impl Fn(Scope) -> bool) -> Option<Action> {
        ACTIONS.iter().map(|i| i.action).find(|&a| pick(a.scope()) && self.is(k, a))
    }

    /// The action of `k` in pane `pane` (its own key), if any.
    pub fn in_pane(&self, k: KeyEvent, pane: PaneKind) -> Option<Action> {
        self.find(k, |s| matches!(s, Scope::Panes(p) if p.contains(&pane)))
    }

    /// The global action of `k`, if any.
    pub fn global(&self, k: KeyEvent) -> Option<Action> {
        self.find(k, |s| s == Scope::Global)
    }

    /// What `k` does with `focused` focused: the pane's own action first, then a global
    /// one.
    pub fn action_for(&self, k: KeyEvent, focused: PaneKind) -> Option<Action> {
        self.in_pane(k, focused).or_else(|| self.global(k))
    }

    /// The panes that read `k` as their own key, in the order of its actions' scopes.
    pub fn owners(&self, k: KeyEvent) -> Vec<PaneKind> {
        let mut out = vec![];
        for i in ACTIONS {
            if let (Scope::Panes(ps), true) = (i.scope, self.is(k, i.action)) {
                for p in ps {
                    if !out.contains(p) {
                        out.push(*p);
                    }
                }
            }
        }
        out
    }

    /// `a`'s first key as the help names it ("" if it has none).
    pub fn name(&self, a: Action) -> String {
        self.keys(a).first().map_or(String::new(), |k| key_name(*k))
    }

    /// The keys of a help row: each action's keys, then the next action's (two spaces
    /// between the actions when one has several keys).
    pub fn row_keys(&self, actions: &[Action]) -> String {
        let groups: Vec<String> =
            actions.iter().map(|&a| self.keys(a).iter().map(|k| key_name(*k)).collect::<Vec<_>>().join(" ")).collect();
        let sep = if actions.iter().any(|&a| self.keys(a).len() > 1) { "  " } else { " " };
        groups.join(sep)
    }

    /// A hint's keys for the status line.
    pub fn hint_keys(&self, h: &Hint) -> String {
        let names: Vec<String> = h.0.iter().filter_map(|&a| self.keys(a).first()).map(|k| short_name(*k)).collect();
        names.join(h.1)
    }

    /// The first key bound to two actions of overlapping scopes: (key, first, second).
    pub fn conflict(&self) -> Option<(KeyEvent, Action, Action)> {
        for (i, a) in ACTIONS.iter().enumerate() {
            for b in &ACTIONS[i + 1..] {
                if !a.scope.overlaps(b.scope) {
                    continue;
                }
                if let Some(k) = self.keys(a.action).iter().find(|k| self.is(**k, b.action)) {
                    return Some((*k, a.action, b.action));
                }
            }
        }
        None
    }
}
