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
//! Dialogs (the menu, forms, the quit and cancel questions, notes) take their keys from
//! the map too (dialog actions, `Scope::Dialogs`; Close cancels them), shown in the
//! dialog itself and in the help. In a dialog its own keys come first (before Quit's
//! `q`; a quit key that is not text, Ctrl-C, still quits from anywhere, so no other
//! action may have it). The `?` help and the Runs filter being typed read their own
//! keys the same way (`DialogKind::Help`, `DialogKind::Filter`). What is typed keeps its
//! own keys: text into a text field (form text, the Runs filter: a character there is
//! text, never an action), digits and Backspace into a number, and "any other key"
//! closes a note.

use super::keyname::{key_name, normal, parse_key, short_name};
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
    Export,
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
    DialogOk,
    MenuNext,
    MenuPrev,
    FieldNext,
    FieldPrev,
    ChoicePrev,
    ChoiceNext,
    NumberDown,
    NumberUp,
    QuitStop,
    QuitDetach,
    AskYes,
    AskNo,
    NoteDown,
    NoteUp,
    NotePageDown,
    NotePageUp,
    HelpClose,
    FilterCancel,
}

/// The dialogs (and, in a form, the kind of the selected field) a dialog action works in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DialogKind {
    Menu,
    /// Any form, whatever field is selected.
    Form,
    /// A form with a choice field selected.
    Choice,
    /// A form with a number field selected.
    Number,
    QuitQuestion,
    CancelQuestion,
    Note,
    /// The `?` help overlay.
    Help,
    /// The Runs pane's filter while it is typed (after `/`).
    Filter,
}

impl DialogKind {
    /// Whether keys of both kinds are read in one place (a choice or number field is
    /// in a form).
    pub fn meets(self, other: DialogKind) -> bool {
        use DialogKind::{Choice, Form, Number};
        self == other || matches!((self, other), (Form, Choice | Number) | (Choice | Number, Form))
    }
    /// How the keyfile's messages name it.
    pub fn title(self) -> &'static str {
        match self {
            DialogKind::Menu => "menu",
            DialogKind::Form | DialogKind::Choice | DialogKind::Number => "form",
            DialogKind::QuitQuestion => "quit question",
            DialogKind::CancelQuestion => "cancel question",
            DialogKind::Note => "note",
            DialogKind::Help => "help",
            DialogKind::Filter => "runs filter",
        }
    }
}

/// The dialogs Close (Esc) cancels: all but a note (where any key closes).
pub const CLOSE_DIALOGS: &[DialogKind] =
    &[DialogKind::Menu, DialogKind::Form, DialogKind::QuitQuestion, DialogKind::CancelQuestion];

/// Where an action applies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scope {
    Global,
    Panes(&'static [PaneKind]),
    /// In the dialogs named, not in the panes.
    Dialogs(&'static [DialogKind]),
}

impl Scope {
    /// Whether one key may not be bound to actions of both scopes (see the module doc).
    pub fn overlaps(self, other: Scope) -> bool {
        match (self, other) {
            (Scope::Global, Scope::Global) => true,
            (Scope::Panes(a), Scope::Panes(b)) => a.iter().any(|p| b.contains(p)),
            (Scope::Dialogs(a), Scope::Dialogs(b)) => a.iter().any(|x| b.iter().any(|y| x.meets(*y))),
            _ => false,
        }
    }
}

/// An action's name in `keys.ron`, its default keys (as `keyname::parse_key` reads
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
use DialogKind as D;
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
    info(A::Export, "export", &["E"], G),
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
    info(A::StopRun, "stop_run", &["x"], Scope::Panes(&[Fitness, Runs])),
    info(A::ScrollDown, "scroll_down", &["pgdn", "J"], Scope::Panes(&[Tables])),
    info(A::ScrollUp, "scroll_up", &["pgup", "K"], Scope::Panes(&[Tables])),
    info(A::DialogOk, "dialog_ok", &["enter"], Scope::Dialogs(&[D::Menu, D::Form, D::Filter])),
    info(A::MenuNext, "menu_next", &["down", "j", "tab"], Scope::Dialogs(&[D::Menu])),
    info(A::MenuPrev, "menu_prev", &["up", "k", "shift-tab"], Scope::Dialogs(&[D::Menu])),
    info(A::FieldNext, "field_next", &["down", "tab"], Scope::Dialogs(&[D::Form])),
    info(A::FieldPrev, "field_prev", &["up", "shift-tab"], Scope::Dialogs(&[D::Form])),
    info(A::ChoicePrev, "choice_prev", &["left"], Scope::Dialogs(&[D::Choice])),
    info(A::ChoiceNext, "choice_next", &["right", "space"], Scope::Dialogs(&[D::Choice])),
    info(A::NumberDown, "number_down", &["left", "-"], Scope::Dialogs(&[D::Number])),
    info(A::NumberUp, "number_up", &["right", "+"], Scope::Dialogs(&[D::Number])),
    info(A::QuitStop, "quit_stop", &["s"], Scope::Dialogs(&[D::QuitQuestion])),
    info(A::QuitDetach, "quit_detach", &["d"], Scope::Dialogs(&[D::QuitQuestion])),
    info(A::AskYes, "yes", &["y"], Scope::Dialogs(&[D::CancelQuestion])),
    info(A::AskNo, "no", &["n"], Scope::Dialogs(&[D::CancelQuestion])),
    info(A::NoteDown, "note_down", &["down", "j"], Scope::Dialogs(&[D::Note])),
    info(A::NoteUp, "note_up", &["up", "k"], Scope::Dialogs(&[D::Note])),
    info(A::NotePageDown, "note_page_down", &["pgdn"], Scope::Dialogs(&[D::Note])),
    info(A::NotePageUp, "note_page_up", &["pgup"], Scope::Dialogs(&[D::Note])),
    info(A::HelpClose, "help_close", &["enter"], Scope::Dialogs(&[D::Help])),
    info(A::FilterCancel, "filter_cancel", &["esc"], Scope::Dialogs(&[D::Filter])),
];

/// The help's rows: the actions of a row (their keys shown in this order), what they
/// do and where they apply. Descriptions fit 26 columns, less what keys longer than 10
/// columns take, so the help overlay fits two columns at 80×24 (42 rows at most).
/// Every action is in exactly one row.
pub const ROWS: &[(&[Action], &str, &str)] = &[
    (&[A::Quit], "quit; asks if runs evolve", "anywhere"),
    (&[A::Help, A::HelpClose], "this help / close it", "anywhere / the help"),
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
    (&[A::Export], "export genome: JSON/NPZ/C", "anywhere"),
    (&[A::ZoomIn, A::ZoomOut], "zoom in / out", "arena (or wheel)"),
    (&[A::Follow], "follow the robots", "arena"),
    (&[A::Legend], "arena legend on / off", "arena"),
    (&[A::Rates], "neuron states / rates", "neurons"),
    (&[A::NextRobot], "next robot's neurons", "neurons"),
    (&[A::SelectDown, A::SelectUp], "select neuron/run/table", "the focused pane (or wheel)"),
    (&[A::Open], "enlarge neuron / curves", "neurons / runs"),
    (&[A::SortPrev, A::SortNext], "sort runs: other column", "runs"),
    (&[A::Filter, A::FilterCancel], "filter runs / clear filter", "runs / the typed filter"),
    (&[A::Resume], "resume stopped/killed run", "runs"),
    (&[A::Aggregate], "runs or median, IQR, top", "fitness, runs"),
    (&[A::Dots], "dots instead of braille", "fitness"),
    (&[A::StopRun], "stop the run (asks)", "runs, fitness"),
    (&[A::ScrollDown, A::ScrollUp], "scroll a long table", "tables (or wheel)"),
    (&[A::DialogOk], "do the item / send form", "menu, forms, typed filter"),
    (&[A::MenuNext, A::MenuPrev], "move in the menu", "menu"),
    (&[A::FieldNext, A::FieldPrev], "next / previous field", "forms"),
    (&[A::ChoicePrev, A::ChoiceNext], "change a choice", "forms: a choice"),
    (&[A::NumberDown, A::NumberUp], "number down / up", "forms: a number (or digits)"),
    (&[A::QuitStop, A::QuitDetach], "quit: stop / detach runs", "the quit question"),
    (&[A::AskYes, A::AskNo], "cancel / stop: yes / no", "the cancel, stop question"),
    (&[A::NoteDown, A::NoteUp, A::NotePageDown, A::NotePageUp], "scroll a note", "a long note"),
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
            (&[A::StopRun], "", "stop"),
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
    /// What the help says it does (its row's description; the key tests check each has one).
    #[cfg(test)]
    pub fn description(self) -> &'static str {
        ROWS.iter().find(|r| r.0.contains(&self)).map_or("", |r| r.1)
    }
    pub fn by_name(name: &str) -> Option<Action> {
        ACTIONS.iter().find(|i| i.name == name).map(|i| i.action)
    }
}

/// Whether quit's key `k` quits from anywhere, before any pane's or dialog's own key
/// (one that is not text, such as Ctrl-C; `q` types into a text field instead).
pub fn quits_anywhere(k: KeyEvent) -> bool {
    !is_text(k)
}

/// Whether `k` is text in a text field (a character without Ctrl or Alt).
pub fn is_text(k: KeyEvent) -> bool {
    matches!(k.code, KeyCode::Char(_)) && !k.modifiers.intersects(KeyModifiers::CONTROL | KeyModifiers::ALT)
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
            .map(|i| i.keys.iter().map(|s| parse_key(s).expect("default key parses")).collect())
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

    /// The dialog action of `k` in a dialog of the kinds `kinds` (a dialog, and in a
    /// form the selected field's kind), Close where it cancels, if any.
    pub fn in_dialog(&self, k: KeyEvent, kinds: &[DialogKind]) -> Option<Action> {
        self.find(k, |s| matches!(s, Scope::Dialogs(ds) if ds.iter().any(|d| kinds.contains(d)))).or_else(|| {
            (self.is(k, Action::Close) && kinds.iter().any(|d| CLOSE_DIALOGS.contains(d))).then_some(Action::Close)
        })
    }

    /// The global action of `k`, if any.
    pub fn global(&self, k: KeyEvent) -> Option<Action> {
        self.find(k, |s| s == Scope::Global)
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

    /// The first key bound to two actions read in one place: (key, first, second). A
    /// quit key that is not text (Ctrl-C) is read everywhere: Quit's first, it shadows
    /// any other action's binding of it, in a pane or a dialog too.
    pub fn conflict(&self) -> Option<(KeyEvent, Action, Action)> {
        for (i, a) in ACTIONS.iter().enumerate() {
            for b in &ACTIONS[i + 1..] {
                let met = meet(a, b);
                let shared = self
                    .keys(a.action)
                    .iter()
                    .find(|k| self.is(**k, b.action) && (met || (a.action == Action::Quit && quits_anywhere(**k))));
                if let Some(k) = shared {
                    return Some((*k, a.action, b.action));
                }
            }
        }
        None
    }
}

/// Whether a key of `a` and one of `b` are read in one place: overlapping scopes, or
/// Close (global, and the cancel of `CLOSE_DIALOGS`) and an action of those dialogs.
pub fn meet(a: &Info, b: &Info) -> bool {
    let cancels = |x: &Info, y: &Info| {
        x.action == Action::Close
            && matches!(y.scope, Scope::Dialogs(ds) if ds.iter().any(|d| CLOSE_DIALOGS.iter().any(|c| c.meets(*d))))
    };
    a.scope.overlaps(b.scope) || cancels(a, b) || cancels(b, a)
}
