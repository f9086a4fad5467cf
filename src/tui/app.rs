//! The lab's state and its key handling — no drawing, no threads. Side effects the
//! runtime must carry out (start a run, attach, launch a battery) are queued in
//! `requests`, so every key can be tested on an `App` without a terminal.

use super::evolution::EvoMsg;
use super::forms::{Dialog, Menu, Outcome};
use super::job::JobProgress;
use super::layout::{PaneKind, PaneLayout};
use super::results::{TableKind, TableView};
use super::shipped::NamedGenome;
use super::stepper::{self, Stepper, TrialInfo, TrialSpec};
use super::theme::Theme;
use super::watch::HistoryUpdate;
use crate::evolve::run::Progress;
use crate::evolve::store::HistoryRow;
use crate::model::Model;
use crate::task::record::StepRecord;
use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use std::path::PathBuf;

#[derive(Clone, Debug, PartialEq)]
pub enum RunState {
    Running,
    Watching,
    Done,
    Stopped,
    Failed(String),
}

/// One watched run: its curves and what it is doing.
#[derive(Clone, Debug, PartialEq)]
pub struct RunCurve {
    pub label: String,
    pub dir: Option<PathBuf>,
    pub phase: u8,
    pub generations: u32,
    pub rows: Vec<HistoryRow>,
    pub state: RunState,
    pub eta_seconds: Option<f64>,
    /// Id of the lab's own run, if it started it.
    pub own: Option<usize>,
}

/// What the runtime must do for the app.
#[derive(Clone, Debug, PartialEq)]
pub enum Request {
    StartRun { phase: u8, seed: u64, generations: u32, threads: usize, seed_genome: Option<usize> },
    Attach(PathBuf),
    StopRun(usize),
    Battery { kind: usize, genome: usize, reps: u64 },
    CancelJob,
}

#[derive(Clone, Debug, PartialEq)]
pub struct NeuronView {
    /// Firing rates σ(y+β) instead of cell potentials y.
    pub rates: bool,
    pub sel: usize,
    pub enlarged: bool,
    pub robot: usize,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ArenaView {
    pub zoom: f64,
    pub follow: bool,
}

/// What the panes draw: the live state, or the snapshot `f` froze.
pub struct View<'a> {
    pub runs: &'a [RunCurve],
    pub tables: &'a [TableView],
    pub records: &'a [StepRecord],
    pub segs: &'a [usize],
    pub cursor: usize,
    pub info: &'a TrialInfo,
}

pub struct Frozen {
    runs: Vec<RunCurve>,
    tables: Vec<TableView>,
    records: Vec<StepRecord>,
    segs: Vec<usize>,
    info: TrialInfo,
}

pub struct App {
    pub theme: Theme,
    pub ascii: bool,
    pub model: Model,
    pub genomes: Vec<NamedGenome>,
    pub stepper: Stepper,
    pub runs: Vec<RunCurve>,
    pub run_sel: usize,
    pub tables: Vec<TableView>,
    pub table_sel: usize,
    pub job: Option<JobProgress>,
    pub layouts: Vec<PaneLayout>,
    pub layout: usize,
    pub focus: usize,
    pub dialog: Option<Dialog>,
    pub help: bool,
    pub frozen: Option<Frozen>,
    /// One line for the status bar (errors, confirmations); cleared by the next key.
    pub notice: Option<String>,
    pub neurons: NeuronView,
    pub arena: ArenaView,
    /// Fitness curves with dot markers instead of braille.
    pub fitness_dots: bool,
    pub quit: bool,
    pub requests: Vec<Request>,
}

impl App {
    /// The lab on its first screen: the first genome stepping a phototaxis trial.
    pub fn new(genomes: Vec<NamedGenome>, layouts: Vec<PaneLayout>, theme: Theme, ascii: bool) -> App {
        assert!(!genomes.is_empty() && !layouts.is_empty());
        let model = Model::default_model();
        let spec = TrialSpec::default();
        let run = stepper::build(&model, &genomes[0].file, &spec);
        let mut s = Stepper::new(spec, run);
        s.playing = true;
        s.auto_next = true;
        App {
            theme,
            ascii,
            model,
            genomes,
            stepper: s,
            runs: vec![],
            run_sel: 0,
            tables: [TableKind::Individual, TableKind::SocialAnti, TableKind::SocialPhoto]
                .into_iter()
                .map(TableView::empty)
                .collect(),
            table_sel: 0,
            job: None,
            layouts,
            layout: 0,
            focus: 0,
            dialog: None,
            help: false,
            frozen: None,
            notice: None,
            neurons: NeuronView { rates: false, sel: 14, enlarged: false, robot: 0 },
            arena: ArenaView { zoom: 1.0, follow: false },
            fitness_dots: false,
            quit: false,
            requests: vec![],
        }
    }

    pub fn view(&self) -> View<'_> {
        match &self.frozen {
            Some(f) => View {
                runs: &f.runs,
                tables: &f.tables,
                records: &f.records,
                segs: &f.segs,
                cursor: f.records.len() - 1,
                info: &f.info,
            },
            None => View {
                runs: &self.runs,
                tables: &self.tables,
                records: &self.stepper.records,
                segs: &self.stepper.segs,
                cursor: self.stepper.cursor,
                info: &self.stepper.info,
            },
        }
    }

    pub fn current_layout(&self) -> &PaneLayout {
        &self.layouts[self.layout]
    }

    pub fn focused(&self) -> PaneKind {
        let p = self.current_layout().panes();
        p[self.focus.min(p.len() - 1)]
    }

    /// Selects a layout by name; false if there is none.
    pub fn set_layout(&mut self, name: &str) -> bool {
        match self.layouts.iter().position(|l| l.name == name) {
            Some(i) => {
                self.layout = i;
                self.focus = 0;
                true
            }
            None => false,
        }
    }

    /// Steps the playing trial; returns whether anything visible changed.
    pub fn tick(&mut self) -> bool {
        let (model, genomes) = (&self.model, &self.genomes);
        let changed = self.stepper.tick(|spec| stepper::build(model, &genomes[spec.genome].file, spec));
        changed && self.frozen.is_none()
    }

    /// The job's progress as read from its lock; true if it changed.
    pub fn set_job(&mut self, p: Option<JobProgress>) -> bool {
        let changed = self.job != p;
        self.job = p;
        changed && self.frozen.is_none()
    }

    pub fn restart(&mut self, seed: u64) {
        let mut spec = self.stepper.spec.clone();
        spec.seed = seed;
        self.start_trial(spec);
    }

    pub fn start_trial(&mut self, spec: TrialSpec) {
        let run = stepper::build(&self.model, &self.genomes[spec.genome].file, &spec);
        self.stepper.replace(spec, run);
    }

    pub fn on_evolution(&mut self, id: usize, msg: EvoMsg) -> bool {
        let Some(r) = self.runs.iter_mut().find(|r| r.own == Some(id)) else { return false };
        match msg {
            EvoMsg::Progress(p) => {
                let Progress { generation, generations, best, mean, worst, seconds, eta_seconds } = p;
                r.rows.push(HistoryRow { generation, best, mean, worst, seconds });
                r.generations = generations;
                r.eta_seconds = Some(eta_seconds);
            }
            EvoMsg::Done => r.state = RunState::Done,
            EvoMsg::Stopped => r.state = RunState::Stopped,
            EvoMsg::Failed(e) => {
                self.notice = Some(format!("{}: {e}", r.label));
                r.state = RunState::Failed(e);
            }
        }
        self.frozen.is_none()
    }

    pub fn on_history(&mut self, updates: Vec<HistoryUpdate>) -> bool {
        for u in updates {
            let i = match self.runs.iter().position(|r| r.dir.as_ref() == Some(&u.dir)) {
                Some(i) => i,
                None => {
                    let label = super::watch::label(&u.dir);
                    self.runs.push(RunCurve {
                        label,
                        dir: Some(u.dir.clone()),
                        phase: 1,
                        generations: 0,
                        rows: vec![],
                        state: RunState::Watching,
                        eta_seconds: None,
                        own: None,
                    });
                    self.runs.len() - 1
                }
            };
            let r = &mut self.runs[i];
            if r.own.is_some() {
                continue; // its own channel already reports every generation
            }
            if u.reset {
                r.rows.clear();
            }
            if let Some((phase, g)) = u.meta {
                r.phase = phase;
                r.generations = g;
            }
            r.rows.extend(u.rows);
            if r.generations > 0 && r.rows.last().is_some_and(|l| l.generation + 1 >= r.generations) {
                r.state = RunState::Done;
            }
        }
        self.frozen.is_none()
    }

    pub fn on_job_done(&mut self, name: String, r: Result<TableView, String>) -> bool {
        self.job = None;
        match r {
            Ok(t) => {
                // A kind not shown yet (the sweeps) gets its own table.
                let i = match self.tables.iter().position(|x| x.kind == t.kind) {
                    Some(i) => i,
                    None => {
                        self.tables.push(TableView::empty(t.kind));
                        self.tables.len() - 1
                    }
                };
                self.table_sel = i;
                self.tables[i] = t;
                let shown = self.current_layout().panes().contains(&PaneKind::Tables);
                self.notice = Some(if shown {
                    format!("{name}: done")
                } else {
                    format!("{name}: done — see the Tables pane (l: monitor layout)")
                });
            }
            Err(e) => self.notice = Some(format!("{name}: {e}")),
        }
        true
    }

    fn toggle_freeze(&mut self) {
        self.frozen = match self.frozen.take() {
            Some(_) => None,
            None => Some(Frozen {
                runs: self.runs.clone(),
                tables: self.tables.clone(),
                records: self.stepper.records[..=self.stepper.cursor].to_vec(),
                segs: self.stepper.segs[..=self.stepper.cursor].to_vec(),
                info: self.stepper.info.clone(),
            }),
        };
    }

    /// Handles one key; returns whether the screen may have changed.
    pub fn key(&mut self, k: KeyEvent) -> bool {
        let ctrl = k.modifiers.contains(KeyModifiers::CONTROL);
        if ctrl && k.code == KeyCode::Char('c') {
            self.quit = true;
            return true;
        }
        self.notice = None;
        if self.help {
            match k.code {
                KeyCode::Char('q') => self.quit = true,
                KeyCode::Esc | KeyCode::Char('?') | KeyCode::Enter => self.help = false,
                _ => {}
            }
            return true;
        }
        if let Some(d) = self.dialog.as_mut() {
            let typing = matches!(d, Dialog::Form(f) if f.typing());
            if k.code == KeyCode::Char('q') && !typing {
                self.quit = true;
                return true;
            }
            match d {
                Dialog::Message(_) => self.dialog = None,
                Dialog::Menu(m) => match k.code {
                    KeyCode::Esc => self.dialog = None,
                    KeyCode::Down | KeyCode::Char('j') | KeyCode::Tab => m.sel = (m.sel + 1) % m.items.len(),
                    KeyCode::Up | KeyCode::Char('k') | KeyCode::BackTab => {
                        m.sel = (m.sel + m.items.len() - 1) % m.items.len()
                    }
                    KeyCode::Enter => {
                        let a = m.items[m.sel].1;
                        self.dialog = None;
                        self.act(a);
                    }
                    _ => {}
                },
                Dialog::Form(f) => match f.key(k) {
                    Outcome::Stay => {}
                    Outcome::Cancel => self.dialog = None,
                    Outcome::Submit => {
                        let f = f.clone();
                        self.submit(f);
                    }
                },
            }
            return true;
        }
        if self.global_key(k) {
            return true;
        }
        self.pane_key(k)
    }

    fn global_key(&mut self, k: KeyEvent) -> bool {
        use super::forms::Action;
        let n = self.current_layout().panes().len();
        match k.code {
            KeyCode::Char('q') => self.quit = true,
            KeyCode::Char('?') => self.help = true,
            KeyCode::Tab => self.focus = (self.focus + 1) % n,
            KeyCode::BackTab => self.focus = (self.focus + n - 1) % n,
            KeyCode::Esc => {
                if self.job.is_some() {
                    self.requests.push(Request::CancelJob);
                    self.notice = Some("cancelling the battery…".into());
                } else if self.frozen.is_some() {
                    self.frozen = None;
                }
            }
            KeyCode::Char('m') => self.dialog = Some(Dialog::Menu(Menu::main())),
            KeyCode::Enter if !matches!(self.focused(), PaneKind::Neurons) => {
                self.dialog = Some(Dialog::Menu(Menu::main()))
            }
            KeyCode::Char('l') => self.act(Action::NextLayout),
            KeyCode::Char('f') => self.toggle_freeze(),
            KeyCode::Char('t') => self.act(Action::ChooseTrial),
            KeyCode::Char('e') => self.act(Action::NewRun),
            KeyCode::Char('a') => self.act(Action::Attach),
            KeyCode::Char('b') => self.act(Action::Battery),
            KeyCode::Char(' ') => {
                if self.stepper.at_end() {
                    self.restart(self.stepper.spec.seed + 1);
                }
                self.stepper.playing = !self.stepper.playing;
            }
            KeyCode::Right | KeyCode::Char('.') => {
                self.stepper.playing = false;
                self.stepper.forward();
            }
            KeyCode::Left | KeyCode::Char(',') => {
                self.stepper.playing = false;
                self.stepper.back();
            }
            KeyCode::Home => self.stepper.cursor = 0,
            KeyCode::Char('n') => self.restart(self.stepper.spec.seed + 1),
            KeyCode::Char('r') => self.restart(self.stepper.spec.seed),
            KeyCode::Char('+') | KeyCode::Char('=') => {
                self.stepper.speed = (self.stepper.speed + 1).min(stepper::SPEEDS.len() - 1)
            }
            KeyCode::Char('-') => self.stepper.speed = self.stepper.speed.saturating_sub(1),
            _ => return false,
        }
        true
    }

    fn pane_key(&mut self, k: KeyEvent) -> bool {
        let down = matches!(k.code, KeyCode::Down | KeyCode::Char('j'));
        let up = matches!(k.code, KeyCode::Up | KeyCode::Char('k'));
        match self.focused() {
            PaneKind::Neurons => match k.code {
                KeyCode::Char('s') => self.neurons.rates = !self.neurons.rates,
                KeyCode::Enter => self.neurons.enlarged = !self.neurons.enlarged,
                KeyCode::Char('o') => {
                    let n = self.stepper.records.iter().map(|r| r.robots.len()).max().unwrap_or(1);
                    self.neurons.robot = (self.neurons.robot + 1) % n
                }
                _ if down => self.neurons.sel = (self.neurons.sel + 1) % crate::brain::NEURONS,
                _ if up => self.neurons.sel = (self.neurons.sel + crate::brain::NEURONS - 1) % crate::brain::NEURONS,
                _ => return false,
            },
            PaneKind::Arena => match k.code {
                KeyCode::Char('z') => self.arena.zoom = (self.arena.zoom * 1.5).min(8.0),
                KeyCode::Char('Z') => self.arena.zoom = (self.arena.zoom / 1.5).max(0.25),
                KeyCode::Char('c') => self.arena.follow = !self.arena.follow,
                _ => return false,
            },
            PaneKind::Fitness => match k.code {
                KeyCode::Char('d') => self.fitness_dots = !self.fitness_dots,
                KeyCode::Char('x') => match self.runs.get(self.run_sel) {
                    Some(RunCurve { own: Some(id), state: RunState::Running, label, .. }) => {
                        self.notice = Some(format!("{label}: stopping after this generation"));
                        self.requests.push(Request::StopRun(*id));
                    }
                    _ => self.notice = Some("x stops a run this lab started (select it with j/k)".into()),
                },
                _ if down && !self.runs.is_empty() => self.run_sel = (self.run_sel + 1) % self.runs.len(),
                _ if up && !self.runs.is_empty() => {
                    self.run_sel = (self.run_sel + self.runs.len() - 1) % self.runs.len()
                }
                _ => return false,
            },
            PaneKind::Tables => match () {
                _ if down => self.table_sel = (self.table_sel + 1) % self.tables.len(),
                _ if up => self.table_sel = (self.table_sel + self.tables.len() - 1) % self.tables.len(),
                _ => return false,
            },
        }
        true
    }
}
