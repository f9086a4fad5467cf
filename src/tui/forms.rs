//! Dialogs: menus (pick one action), forms (choices and numbers, edited with ←→ and
//! digits; text for paths) and messages. They only collect answers; `app.rs` acts.

use super::keys::{Action, DialogKind, KeyMap};
use crossterm::event::{KeyCode, KeyEvent};

#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// One of the options, by index.
    Choice(Vec<String>, usize),
    Number {
        value: u64,
        min: u64,
        max: u64,
    },
    Text(String),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    pub label: String,
    pub value: Value,
}

impl Field {
    pub fn choice(label: &str, options: &[&str], sel: usize) -> Field {
        Field { label: label.into(), value: Value::Choice(options.iter().map(|s| s.to_string()).collect(), sel) }
    }
    pub fn number(label: &str, value: u64, min: u64, max: u64) -> Field {
        Field { label: label.into(), value: Value::Number { value, min, max } }
    }
    pub fn text(label: &str, value: &str) -> Field {
        Field { label: label.into(), value: Value::Text(value.into()) }
    }
    pub fn shown(&self) -> String {
        match &self.value {
            Value::Choice(o, i) => format!("< {} >", o[*i]),
            Value::Number { value, .. } => format!("{value}"),
            Value::Text(s) => format!("{s}_"),
        }
    }
}

/// What a form is for (the app reads the answers by field order).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FormKind {
    Trial,
    Evolve,
    Attach,
    Battery,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Form {
    pub kind: FormKind,
    pub title: String,
    pub fields: Vec<Field>,
    pub sel: usize,
    /// Why the last Enter was refused.
    pub error: Option<String>,
}

impl Form {
    pub fn new(kind: FormKind, title: &str, fields: Vec<Field>) -> Form {
        Form { kind, title: title.into(), fields, sel: 0, error: None }
    }

    pub fn choice(&self, i: usize) -> usize {
        match &self.fields[i].value {
            Value::Choice(_, s) => *s,
            _ => 0,
        }
    }
    pub fn number(&self, i: usize) -> u64 {
        match &self.fields[i].value {
            Value::Number { value, .. } => *value,
            _ => 0,
        }
    }
    pub fn text(&self, i: usize) -> &str {
        match &self.fields[i].value {
            Value::Text(s) => s,
            _ => "",
        }
    }
    /// Whether the selected field takes typed text (then `q` types instead of quitting).
    pub fn typing(&self) -> bool {
        matches!(self.fields[self.sel].value, Value::Text(_))
    }

    /// The dialog kinds the form reads keys as now: a form, and the selected field's kind.
    pub fn kinds(&self) -> &'static [DialogKind] {
        match self.fields[self.sel].value {
            Value::Choice(..) => &[DialogKind::Form, DialogKind::Choice],
            Value::Number { .. } => &[DialogKind::Form, DialogKind::Number],
            Value::Text(_) => &[DialogKind::Form],
        }
    }

    /// A dialog action on the form's fields (the key map's; Enter and Esc are the
    /// app's). Returns whether it is one.
    pub fn act(&mut self, a: Action) -> bool {
        let n = self.fields.len();
        match (a, &mut self.fields[self.sel].value) {
            (Action::FieldNext, _) => self.sel = (self.sel + 1) % n,
            (Action::FieldPrev, _) => self.sel = (self.sel + n - 1) % n,
            (Action::ChoicePrev, Value::Choice(o, i)) => *i = (*i + o.len() - 1) % o.len(),
            (Action::ChoiceNext, Value::Choice(o, i)) => *i = (*i + 1) % o.len(),
            (Action::NumberDown, Value::Number { value, min, .. }) => *value = value.saturating_sub(1).max(*min),
            (Action::NumberUp, Value::Number { value, max, .. }) => *value = (*value + 1).min(*max),
            _ => return false,
        }
        true
    }

    /// A key typed into the selected field (not a dialog action's): digits and
    /// Backspace into a number, characters and Backspace into text.
    pub fn typed(&mut self, k: KeyEvent) {
        match (&mut self.fields[self.sel].value, k.code) {
            (Value::Number { value, .. }, KeyCode::Backspace) => *value /= 10,
            (Value::Number { value, max, .. }, KeyCode::Char(c)) if c.is_ascii_digit() => {
                *value = (value.saturating_mul(10) + c as u64 - '0' as u64).min(*max)
            }
            (Value::Text(s), KeyCode::Backspace) => {
                s.pop();
            }
            (Value::Text(s), KeyCode::Char(c)) => s.push(c),
            _ => {}
        }
    }
}

/// The menu: the lab's main actions, each labelled with its key from the key map.
#[derive(Clone, Debug, PartialEq)]
pub struct Menu {
    pub items: Vec<(String, Action)>,
    pub sel: usize,
}

impl Menu {
    pub fn main(keys: &KeyMap) -> Menu {
        let items = [
            ("Step a trial…", Action::ChooseTrial),
            ("New evolution run…", Action::NewRun),
            ("Attach to run dirs…", Action::Attach),
            ("Post-evaluation battery…", Action::Battery),
            ("Next layout", Action::NextLayout),
            ("Help", Action::Help),
            ("Quit", Action::Quit),
        ];
        Menu { items: items.iter().map(|(s, a)| (format!("{s:<24} {}", keys.name(*a)), *a)).collect(), sel: 0 }
    }
}

/// A question answered with one key (the key map's dialog actions).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Ask {
    /// `q` while runs started in the lab are evolving (their labels): `s` stops them at
    /// their next checkpoint and quits, `d` detaches them (each goes on as a headless
    /// `mimic evolve --resume DIR --quiet`) and quits, Esc stays.
    Quit(Vec<String>),
    /// Cancel the running battery? `y` / `n` (or Esc).
    CancelJob(String),
}

#[derive(Clone, Debug, PartialEq)]
pub enum Dialog {
    Menu(Menu),
    Form(Form),
    Message(String),
    Ask(Ask),
}

impl Dialog {
    /// The dialog kinds whose actions its keys do now (`keys::Scope::Dialogs`).
    pub fn kinds(&self) -> &'static [DialogKind] {
        match self {
            Dialog::Menu(_) => &[DialogKind::Menu],
            Dialog::Form(f) => f.kinds(),
            Dialog::Message(_) => &[DialogKind::Note],
            Dialog::Ask(Ask::Quit(_)) => &[DialogKind::QuitQuestion],
            Dialog::Ask(Ask::CancelJob(_)) => &[DialogKind::CancelQuestion],
        }
    }
}
