//! The lab's state and its events — no drawing, no threads. Each pane's own state is a
//! view (`views/`: `TablesView`, `RunsView`, `FitnessView`, `NeuronView`, `ArenaView`),
//! with the keys that only change it; `App` holds them beside what several panes share
//! (the stepped trial, the watched runs, the battery's progress, the open dialog), and
//! routes keys to them (`app/input.rs`) by the layout shown and its focus (`Layouts`). Side effects the session must carry out (start a
//! run, attach, launch a battery) are queued in `requests`, so every key can be tested on
//! an `App` without a terminal.

use super::dialog::{Dialog, Menu, NoteScroll};
use super::evolution::EvoMsg;
use super::job::JobProgress;
use super::layout::{PaneKind, PaneLayout};
use super::results::{TableKind, TableView};
use super::shipped::NamedGenome;
use super::stepper::{self, Stepper, TrialSpec};
use super::theme::Theme;
use super::trial_run::TrialInfo;
use super::views::{ArenaView, FitnessView, Layouts, NeuronView, RunsView, TablesView};
use super::watch::{HistoryUpdate, StatusUpdate};
use crossterm::event::{KeyCode, KeyEvent};
use mimic::evolve::run::Progress;
use mimic::evolve::store::HistoryRow;
use mimic::phase::Phase;
use mimic::task::record::StepRecord;
use std::path::PathBuf;

mod input;

pub use super::run_curve::{row, RunCurve, RunState};

/// What the runtime must do for the app.
#[derive(Clone, Debug, PartialEq)]
pub enum Request {
    StartRun {
        phase: Phase,
        seed: u64,
        generations: u32,
        threads: usize,
        seed_genome: Option<usize>,
    },
    Attach(PathBuf),
    StopRun(usize),
    /// SIGTERM to `pid`, the process evolving the run in `dir` (if it still holds its lock).
    SignalRun {
        dir: PathBuf,
        pid: u32,
    },
    /// Resume the stopped run in this directory in the lab (as `mimic evolve --resume`).
    ResumeRun(PathBuf),
    Battery {
        kind: crate::tui::batteries::Battery,
        genome: usize,
        reps: u64,
        /// Table 2's demonstrator (`Real` for the other batteries).
        demonstrator: mimic::task::demo::Demonstrator,
        /// The battery's seed (the form's; `batteries::SEED` unless changed).
        seed: u64,
    },
    CancelJob,
    /// Export this genome (an index into `genomes`) as JSON, NPZ and C (`tui::export`).
    Export(usize),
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
    pub genomes: Vec<NamedGenome>,
    pub stepper: Stepper,
    pub runs: Vec<RunCurve>,
    /// The Tables pane (or pop-up): the tables and which is shown.
    pub tables: TablesView,
    pub job: Option<JobProgress>,
    /// The layouts, the one shown, and its focused pane.
    pub layouts: Layouts,
    pub dialog: Option<Dialog>,
    /// How far the open Note is scrolled.
    pub note: NoteScroll,
    pub help: bool,
    pub frozen: Option<Frozen>,
    /// One line for the status bar (errors, confirmations); cleared by the next key.
    pub notice: Option<String>,
    pub neurons: NeuronView,
    pub arena: ArenaView,
    /// The Runs pane's sort, filter and selected run (which Fitness highlights too).
    pub runs_view: RunsView,
    /// The Fitness pane's markers and aggregate choice.
    pub fitness: FitnessView,
    pub quit: bool,
    /// With `quit`: the user chose to detach the lab's own runs (each goes on as a
    /// headless `mimic evolve --resume`) instead of stopping them.
    pub detach: bool,
    pub requests: Vec<Request>,
    /// The screen the last frame was drawn on (the mouse finds panes in it).
    pub screen: std::cell::Cell<ratatui::layout::Rect>,
    /// Directories attached before, newest first (remembered from one lab to the next);
    /// the attach form offers them.
    pub recent: Vec<PathBuf>,
    /// What every key does (the defaults, or as `keys.ron` rebinds them).
    pub keys: super::keys::KeyMap,
}

impl App {
    /// The lab on its first screen: the first genome stepping a phototaxis trial.
    pub fn new(genomes: Vec<NamedGenome>, layouts: Vec<PaneLayout>, theme: Theme, ascii: bool) -> App {
        assert!(!genomes.is_empty() && !layouts.is_empty());
        let spec = TrialSpec::default();
        let run = stepper::build(&genomes[0].model, &genomes[0].file, &spec);
        let mut s = Stepper::new(spec, run);
        s.playing = true;
        s.auto_next = true;
        App {
            theme,
            ascii,
            genomes,
            stepper: s,
            runs: vec![],
            tables: TablesView::new(),
            job: None,
            layouts: Layouts::new(layouts),
            dialog: None,
            help: false,
            frozen: None,
            notice: None,
            note: NoteScroll::default(),
            // IR0 selected: the pane opens at its top, IR0–3 in view.
            neurons: NeuronView { rates: false, sel: 0, enlarged: false, robot: 0 },
            arena: ArenaView { zoom: 1.0, follow: false, legend: false },
            runs_view: RunsView::new(),
            fitness: FitnessView::default(),
            quit: false,
            detach: false,
            requests: vec![],
            screen: std::cell::Cell::new(ratatui::layout::Rect::default()),
            recent: vec![],
            keys: Default::default(),
        }
    }

    /// Whether the trial is drawn: a layout without Arena and Neurons does not step it.
    pub fn trial_shown(&self) -> bool {
        self.current_layout().panes().iter().any(|p| matches!(p, PaneKind::Arena | PaneKind::Neurons))
    }

    /// `dir` was attached: first among the recent directories (as an absolute path, so
    /// that a lab started elsewhere finds it again).
    pub fn remember_attached(&mut self, dir: PathBuf) {
        let dir = std::fs::canonicalize(&dir).unwrap_or(dir);
        self.recent.retain(|d| *d != dir);
        self.recent.insert(0, dir);
        self.recent.truncate(8);
    }

    /// Shows the table of `kind` (the Tables pane, or the pop-up when the layout has none).
    pub fn show_table(&mut self, kind: TableKind) {
        self.tables.select(kind);
        if !self.current_layout().panes().contains(&PaneKind::Tables) {
            self.tables.popup = true;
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
                tables: &self.tables.all,
                records: &self.stepper.records,
                segs: &self.stepper.segs,
                cursor: self.stepper.cursor,
                info: &self.stepper.info,
            },
        }
    }

    /// The layout shown.
    pub fn current_layout(&self) -> &PaneLayout {
        self.layouts.current()
    }

    /// The focused pane.
    pub fn focused(&self) -> PaneKind {
        self.layouts.focused()
    }

    /// Selects a layout by name; false if there is none.
    pub fn set_layout(&mut self, name: &str) -> bool {
        self.layouts.select(name)
    }

    /// Steps the playing trial; returns whether anything visible changed.
    pub fn tick(&mut self) -> bool {
        if !self.trial_shown() {
            return false;
        }
        let genomes = &self.genomes;
        let changed = self.stepper.tick(|spec| {
            let g = &genomes[spec.genome];
            stepper::build(&g.model, &g.file, spec)
        });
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
        let g = &self.genomes[spec.genome];
        let run = stepper::build(&g.model, &g.file, &spec);
        self.stepper.replace(spec, run);
    }

    /// The labels of the runs started or resumed in this lab that are still evolving.
    pub fn own_alive(&self) -> Vec<String> {
        self.runs.iter().filter(|r| r.own.is_some() && r.state == RunState::Running).map(|r| row(r).run).collect()
    }

    /// `q`, Ctrl-C, the menu's Quit: quits at once, or first asks what becomes of the
    /// lab's own runs if any is still evolving.
    pub fn ask_quit(&mut self) {
        let alive = self.own_alive();
        if let (true, Some(j)) = (alive.is_empty(), &self.job) {
            // A battery's work is in this process only: quitting loses it, so ask.
            self.help = false;
            let name = if j.name.is_empty() { "the battery".to_string() } else { j.name.clone() };
            self.dialog = Some(super::dialog::Dialog::Ask(super::dialog::Ask::QuitBattery(name)));
        } else if alive.is_empty() {
            self.quit = true;
        } else {
            self.help = false;
            self.dialog = Some(super::dialog::Dialog::Ask(super::dialog::Ask::Quit(alive)));
        }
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

    /// The curve of the run in `dir` (a new, empty one if it is not shown yet).
    fn curve_of(&mut self, dir: &std::path::Path) -> &mut RunCurve {
        let i = match self.runs.iter().position(|r| r.dir.as_deref() == Some(dir)) {
            Some(i) => i,
            None => {
                self.runs.push(RunCurve {
                    label: super::watch::label(dir),
                    dir: Some(dir.to_path_buf()),
                    phase: Phase::One,
                    generations: 0,
                    rows: vec![],
                    state: RunState::Watching,
                    eta_seconds: None,
                    own: None,
                    status: None,
                });
                self.runs.len() - 1
            }
        };
        &mut self.runs[i]
    }

    /// The run in `dir` is now the lab's own run `id` (resumed here), evolving.
    pub fn mark_own(&mut self, dir: &std::path::Path, id: usize) {
        let r = self.curve_of(dir);
        r.own = Some(id);
        r.state = RunState::Running;
        r.eta_seconds = None;
    }

    /// New status rows from the watcher (it sends only rows that changed).
    pub fn on_status(&mut self, updates: Vec<StatusUpdate>) -> bool {
        for u in updates {
            self.curve_of(&u.dir).status = Some(u.status);
        }
        self.frozen.is_none()
    }

    pub fn on_history(&mut self, updates: Vec<HistoryUpdate>) -> bool {
        for u in updates {
            let r = self.curve_of(&u.dir);
            if r.own.is_some() {
                continue; // its own channel already reports every generation
            }
            let mut replaced = None;
            if u.reset {
                // Rows already drawn and the file started over: another history (a run
                // restarted, or another run's copied in). Say so, then draw the new one.
                if !r.rows.is_empty() {
                    replaced = Some(format!(
                        "{}: history.csv was replaced (not grown); its curve is read again from the start",
                        r.label
                    ));
                }
                r.rows.clear();
            }
            if let Some((phase, g)) = u.meta {
                r.phase = phase;
                r.generations = g;
            }
            r.rows.extend(u.rows);
            if replaced.is_some() {
                self.notice = replaced;
            }
            let r = self.curve_of(&u.dir);
            match u.problem {
                Some(p) => r.state = RunState::Failed(p),
                None if matches!(r.state, RunState::Failed(_)) => r.state = RunState::Watching,
                None => {}
            }
            if r.generations > 0
                && r.rows.last().is_some_and(|l| l.generation + 1 >= r.generations)
                && !matches!(r.state, RunState::Failed(_))
            {
                r.state = RunState::Done;
            }
        }
        self.frozen.is_none()
    }

    pub fn on_job_done(&mut self, name: String, r: Result<TableView, String>) -> bool {
        self.job = None;
        match r {
            Ok(t) => {
                let kind = t.kind;
                self.tables.put(t);
                self.show_table(kind);
                self.notice = Some(format!("{name}: done"));
            }
            Err(e) => self.notice = Some(format!("{name}: {e}")),
        }
        true
    }
}
