//! What a dialog is: menus (pick one action), forms (choices and numbers, edited with ←→
//! and digits; text for paths), questions and messages, and how each edits under a key.
//! They only collect answers; which forms the lab has, and what it does with their
//! answers, is `lab_forms.rs`.

use super::keys::{Action, DialogKind, KeyMap};
use crossterm::event::{KeyCode, KeyEvent};

#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// One of the options (their labels), by index; `of` names the type a typed choice
    /// (`Field::pick`) reads its answer as, `None` for a list made at run time.
    Choice {
        options: Vec<String>,
        sel: usize,
        of: Option<&'static str>,
    },
    Number {
        value: u64,
        min: u64,
        max: u64,
    },
    Text(String),
}

/// A choice field's options as a domain type: every option, in the order the form
/// offers them, and how the form shows each.
pub trait Choices: Copy + PartialEq + 'static {
    const ALL: &'static [Self];
    fn label(self) -> String;
}

/// What each form asks, by name: the app reads a form's answers by these, never by
/// position. The order of the fields is the order the form is built in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FieldId {
    Trial(TrialField),
    Evolve(EvolveField),
    Attach(AttachField),
    Battery(BatteryField),
}

/// The fields of "Step a trial".
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrialField {
    Genome,
    Robots,
    Trial,
    Light,
    /// A social run's demonstrator in the demo-trial (`DemonstratorChoice`),
    Demonstrator,
    /// and the K of a stop-K probe.
    StopAfter,
    Seed,
}

/// The fields of "New evolution run".
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EvolveField {
    Phase,
    Seed,
    Generations,
    Threads,
    SeedGenome,
}

/// The fields of "Attach to a run".
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AttachField {
    /// The directories attached before (only when there are some).
    Recent,
    Typed,
}

/// The fields of "Post-evaluation battery".
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BatteryField {
    Battery,
    Genome,
    /// Table 2's demonstrator (`DemonstratorChoice`), and the K of a stop-K probe.
    Demonstrator,
    StopAfter,
    Repetitions,
    /// The battery's seed (`mimic post-eval --seed`): a published table's own seed gives
    /// its numbers back.
    Seed,
}

impl From<TrialField> for FieldId {
    fn from(f: TrialField) -> FieldId {
        FieldId::Trial(f)
    }
}
impl From<EvolveField> for FieldId {
    fn from(f: EvolveField) -> FieldId {
        FieldId::Evolve(f)
    }
}
impl From<AttachField> for FieldId {
    fn from(f: AttachField) -> FieldId {
        FieldId::Attach(f)
    }
}
impl From<BatteryField> for FieldId {
    fn from(f: BatteryField) -> FieldId {
        FieldId::Battery(f)
    }
}

impl FieldId {
    /// Its label in the form.
    pub fn label(self) -> &'static str {
        use FieldId::*;
        match self {
            Trial(TrialField::Genome) | Battery(BatteryField::Genome) => "genome",
            Trial(TrialField::Robots) => "robots",
            Trial(TrialField::Trial) => "trial",
            Trial(TrialField::Light) => "light",
            Trial(TrialField::Demonstrator) | Battery(BatteryField::Demonstrator) => "demonstrator",
            Trial(TrialField::StopAfter) | Battery(BatteryField::StopAfter) => "stop-K: K (steps)",
            Trial(TrialField::Seed) | Evolve(EvolveField::Seed) => "seed",
            Evolve(EvolveField::Phase) => "phase",
            Evolve(EvolveField::Generations) => "generations",
            Evolve(EvolveField::Threads) => "threads",
            Evolve(EvolveField::SeedGenome) => "phase-2 seed genome",
            Attach(AttachField::Recent) => "attached before",
            Attach(AttachField::Typed) => "or type a run dir",
            Battery(BatteryField::Battery) => "battery",
            Battery(BatteryField::Repetitions) => "repetitions",
            Battery(BatteryField::Seed) => "seed",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    pub id: FieldId,
    pub value: Value,
}

impl Field {
    /// A choice among `T::ALL`, `sel` chosen.
    pub fn pick<T: Choices>(id: impl Into<FieldId>, sel: T) -> Field {
        let options = T::ALL.iter().map(|o| o.label()).collect();
        let sel = T::ALL.iter().position(|o| *o == sel).unwrap_or(0);
        Field { id: id.into(), value: Value::Choice { options, sel, of: Some(std::any::type_name::<T>()) } }
    }
    /// A choice among a list made at run time (genomes, directories), read by position
    /// in that list (`Form::index`).
    pub fn list(id: impl Into<FieldId>, options: &[&str], sel: usize) -> Field {
        let options = options.iter().map(|s| s.to_string()).collect();
        Field { id: id.into(), value: Value::Choice { options, sel, of: None } }
    }
    pub fn number(id: impl Into<FieldId>, value: u64, min: u64, max: u64) -> Field {
        Field { id: id.into(), value: Value::Number { value, min, max } }
    }
    pub fn text(id: impl Into<FieldId>, value: &str) -> Field {
        Field { id: id.into(), value: Value::Text(value.into()) }
    }
    pub fn label(&self) -> &'static str {
        self.id.label()
    }
    pub fn shown(&self) -> String {
        match &self.value {
            Value::Choice { options, sel, .. } => format!("< {} >", options[*sel]),
            Value::Number { value, .. } => format!("{value}"),
            Value::Text(s) => format!("{s}_"),
        }
    }
}

/// What a form is for (the app reads the answers by their `FieldId`).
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

    /// The value of field `id`, if the form has it.
    fn value(&self, id: impl Into<FieldId>) -> Option<&Value> {
        let id = id.into();
        self.fields.iter().find(|f| f.id == id).map(|f| &f.value)
    }
    /// The option chosen in typed choice field `id` (the first if the form lacks it).
    pub fn pick<T: Choices>(&self, id: impl Into<FieldId>) -> T {
        match self.value(id) {
            Some(Value::Choice { sel, of, .. }) => {
                debug_assert_eq!(*of, Some(std::any::type_name::<T>()), "a choice read as another type");
                T::ALL.get(*sel).copied().unwrap_or(T::ALL[0])
            }
            _ => T::ALL[0],
        }
    }
    /// The position chosen in list field `id`, if the form has it.
    pub fn index(&self, id: impl Into<FieldId>) -> Option<usize> {
        match self.value(id) {
            Some(Value::Choice { sel, .. }) => Some(*sel),
            _ => None,
        }
    }
    /// Number field `id` (0 if the form lacks it).
    pub fn number(&self, id: impl Into<FieldId>) -> u64 {
        match self.value(id) {
            Some(Value::Number { value, .. }) => *value,
            _ => 0,
        }
    }
    /// Text field `id` ("" if the form lacks it).
    pub fn text(&self, id: impl Into<FieldId>) -> &str {
        match self.value(id) {
            Some(Value::Text(s)) => s,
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
            Value::Choice { .. } => &[DialogKind::Form, DialogKind::Choice],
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
            (Action::ChoicePrev, Value::Choice { options: o, sel: i, .. }) => *i = (*i + o.len() - 1) % o.len(),
            (Action::ChoiceNext, Value::Choice { options: o, sel: i, .. }) => *i = (*i + 1) % o.len(),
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
    /// `q` while a battery runs (its name) and no run of the lab's evolves: `y` quits and
    /// loses the battery's work, `n` or Esc stays.
    QuitBattery(String),
    /// Stop a run another process evolves (`x` in Runs)? `y` sends SIGTERM to the pid
    /// holding its lock; `n` or Esc leaves it.
    StopRun { label: String, dir: std::path::PathBuf, pid: u32, command: String },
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
            Dialog::Ask(Ask::CancelJob(_) | Ask::StopRun { .. }) => &[DialogKind::CancelQuestion],
            // y / n as a question, d (detach: the battery to the background) as the quit one.
            Dialog::Ask(Ask::QuitBattery(_)) => &[DialogKind::CancelQuestion, DialogKind::QuitQuestion],
        }
    }
}

/// How far a Note longer than the screen is scrolled (rows), and how far it can be at the
/// size it was last drawn (the drawing sets `max`).
#[derive(Debug, Default)]
pub struct NoteScroll {
    pub at: usize,
    pub max: std::cell::Cell<usize>,
}

impl NoteScroll {
    /// A Note's own action `a`: a row or ten down or up; false for the others (any other
    /// key closes the note).
    pub fn act(&mut self, a: Action) -> bool {
        match a {
            Action::NoteDown => self.at = (self.at + 1).min(self.max.get()),
            Action::NotePageDown => self.at = (self.at + 10).min(self.max.get()),
            Action::NoteUp => self.at = self.at.saturating_sub(1),
            Action::NotePageUp => self.at = self.at.saturating_sub(10),
            _ => return false,
        }
        true
    }
}
