//! Key handling of the lab, the router: global keys, then the open dialog's, then the
//! focused pane's, each pane's handed to its view (`pane_action`). Only state changes and
//! queued requests; nothing here draws or starts threads.

use super::*;
use crate::tui::dialog::{Ask, FormKind};
use crate::tui::keyname::key_name;
use crate::tui::keys::{is_text, Action, DialogKind};

impl App {
    fn toggle_freeze(&mut self) {
        self.frozen = match self.frozen.take() {
            Some(_) => None,
            None => Some(Frozen {
                runs: self.runs.clone(),
                tables: self.tables.all.clone(),
                records: self.stepper.records[..=self.stepper.cursor].to_vec(),
                segs: self.stepper.segs[..=self.stepper.cursor].to_vec(),
                info: self.stepper.info.clone(),
            }),
        };
    }

    /// Handles one key; returns whether the screen may have changed. The key map says
    /// what it does (`keys.rs`); only what is typed (text, a number's digits) and the
    /// key that closes a note are read here.
    pub fn key(&mut self, k: KeyEvent) -> bool {
        let quit = self.keys.is(k, Action::Quit);
        if quit && !is_text(k) {
            // Ctrl-C (a quit key that is not text) quits from anywhere, a text field too;
            // a second one in the quit question stops the runs and quits.
            match self.dialog {
                Some(Dialog::Ask(Ask::Quit(_) | Ask::QuitBattery(_))) => self.quit = true,
                _ => self.ask_quit(),
            }
            return true;
        }
        self.notice = None;
        if self.help {
            // Its own key first (as in a dialog), then Close or Help, then quit.
            if self.keys.in_dialog(k, &[DialogKind::Help]) == Some(Action::HelpClose) {
                self.dialog_action(Action::HelpClose);
            } else if self.keys.is(k, Action::Close) || self.keys.is(k, Action::Help) {
                self.help = false;
            } else if quit {
                self.ask_quit();
            }
            return true;
        }
        if let Some(d) = self.dialog.as_ref() {
            let typing = matches!(d, Dialog::Form(f) if f.typing());
            // The dialog's actions first; a character typed into a text field is text.
            if !(typing && is_text(k)) {
                if let Some(a) = self.keys.in_dialog(k, d.kinds()) {
                    self.dialog_action(a);
                    return true;
                }
            }
            if quit && !typing && !matches!(d, Dialog::Ask(_)) {
                self.dialog = None;
                self.ask_quit();
                return true;
            }
            match self.dialog.as_mut() {
                Some(Dialog::Form(f)) => f.typed(k),
                // Any key that does not scroll a note closes it.
                Some(Dialog::Message(_)) => {
                    self.dialog = None;
                    self.note.at = 0;
                }
                _ => {}
            }
            return true;
        }
        if self.focused() == PaneKind::Runs && self.runs_filter_key(k) {
            return true;
        }
        // The tables pop-up takes the Tables pane's keys; Close (Esc) or Tables (T) closes it.
        if self.tables.popup {
            if self.keys.is(k, Action::Close) || self.keys.is(k, Action::Tables) {
                self.tables.popup = false;
                return true;
            }
            if let Some(a) = self.keys.in_pane(k, PaneKind::Tables) {
                return self.pane_action(PaneKind::Tables, a);
            }
        }
        // The focused pane's own key first (Enter enlarges in Neurons), then a global one.
        let focused = self.focused();
        if let Some(a) = self.keys.in_pane(k, focused) {
            if self.pane_action(focused, a) {
                return true;
            }
        }
        if let Some(a) = self.keys.global(k) {
            return self.act(a);
        }
        self.other_pane_key(k)
    }

    /// Dialog action `a` in the open dialog (the menu, a form, a question, a note);
    /// returns whether it did anything there.
    pub fn dialog_action(&mut self, a: Action) -> bool {
        use Action as A;
        // The help and the Runs filter being typed are no `Dialog`.
        match a {
            A::HelpClose if self.help => {
                self.help = false;
                return true;
            }
            A::FilterCancel if self.runs_view.typing => {
                self.runs_view.filter.clear();
                self.runs_view.typing = false;
                self.runs_view.select_shown(&self.runs);
                return true;
            }
            A::DialogOk if self.runs_view.typing && self.dialog.is_none() => {
                self.runs_view.typing = false;
                self.runs_view.select_shown(&self.runs);
                return true;
            }
            A::HelpClose | A::FilterCancel => return false,
            _ => {}
        }
        let Some(d) = self.dialog.as_mut() else { return false };
        match (d, a) {
            (Dialog::Menu(_) | Dialog::Form(_), A::Close) => self.dialog = None,
            (Dialog::Menu(m), A::MenuNext) => m.sel = (m.sel + 1) % m.items.len(),
            (Dialog::Menu(m), A::MenuPrev) => m.sel = (m.sel + m.items.len() - 1) % m.items.len(),
            (Dialog::Menu(m), A::DialogOk) => {
                let a = m.items[m.sel].1;
                self.dialog = None;
                self.act(a);
            }
            (Dialog::Form(f), A::DialogOk) => {
                let f = f.clone();
                self.submit(f);
            }
            (Dialog::Form(f), a) => {
                let changed = f.act(a);
                crate::tui::lab_forms::keep_light_fitting(f, a != A::ChoicePrev);
                return changed;
            }
            (Dialog::Ask(Ask::Quit(_)), A::QuitStop) => self.quit = true,
            (Dialog::Ask(Ask::Quit(_)), A::QuitDetach) => {
                self.quit = true;
                self.detach = true;
            }
            (Dialog::Ask(Ask::Quit(_)), A::Close) => self.dialog = None,
            (Dialog::Ask(Ask::QuitBattery(_)), A::AskYes) => self.quit = true,
            // The battery goes on in a detached process that saves its table (`background`).
            (Dialog::Ask(Ask::QuitBattery(_)), A::QuitDetach) => {
                self.quit = true;
                self.detach = true;
            }
            (Dialog::Ask(Ask::QuitBattery(name)), A::AskNo | A::Close) => {
                self.notice = Some(format!("{name} goes on"));
                self.dialog = None;
            }
            (Dialog::Ask(Ask::CancelJob(name)), A::AskYes) => {
                self.notice = Some(format!("cancelling {name}…"));
                self.requests.push(Request::CancelJob);
                self.dialog = None;
            }
            (Dialog::Ask(Ask::StopRun { label, dir, pid, .. }), A::AskYes) => {
                self.notice = Some(format!("{label}: asking pid {pid} to stop after this generation"));
                self.requests.push(Request::SignalRun { dir: dir.clone(), pid: *pid });
                self.dialog = None;
            }
            (Dialog::Ask(Ask::StopRun { label, .. }), A::AskNo | A::Close) => {
                self.notice = Some(format!("{label} goes on"));
                self.dialog = None;
            }
            (Dialog::Ask(Ask::CancelJob(name)), A::AskNo | A::Close) => {
                self.notice = Some(format!("{name} goes on"));
                self.dialog = None;
            }
            // A Note longer than the screen scrolls.
            (Dialog::Message(_), a) => return self.note.act(a),
            _ => return false,
        }
        true
    }

    /// A key of another pane than the focused one: it works there when that pane is
    /// shown, and otherwise the status line says which pane it needs.
    fn other_pane_key(&mut self, k: KeyEvent) -> bool {
        let focused = self.focused();
        let owners = self.keys.owners(k);
        if owners.is_empty() {
            return false;
        }
        let key = key_name(k);
        let panes = self.current_layout().panes();
        if let [p] = owners[..] {
            if panes.contains(&p) || (p == PaneKind::Tables && self.tables.popup) {
                let Some(a) = self.keys.in_pane(k, p) else { return false };
                if a == Action::Filter {
                    // The filter takes the keys typed next, in its own pane.
                    self.layouts.focus_pane(p);
                }
                return self.pane_action(p, a);
            }
            let how = if p == PaneKind::Tables {
                format!("{} shows the tables", self.keys.name(Action::Tables))
            } else {
                format!("{}: next layout", self.keys.name(Action::NextLayout))
            };
            self.notice = Some(format!(
                "{key} is for the {} pane, not in layout {} ({how})",
                p.title(),
                self.current_layout().name
            ));
        } else {
            let names: Vec<&str> = owners.iter().map(|p| p.title()).collect();
            self.notice = Some(format!(
                "{key} selects in {}: Tab or a click picks one (not {})",
                names.join(", "),
                focused.title()
            ));
        }
        true
    }

    /// A mouse event: a click focuses the pane under it (and picks the run row clicked
    /// in Runs); the wheel scrolls the pane under the pointer without focusing it.
    pub fn mouse(&mut self, m: crossterm::event::MouseEvent) -> bool {
        use crossterm::event::{MouseButton, MouseEventKind};
        let (x, y) = (m.column, m.row);
        let screen = self.screen.get();
        let main = ratatui::layout::Rect { height: screen.height.saturating_sub(1), ..screen };
        let inside = |r: ratatui::layout::Rect| x >= r.x && x < r.right() && y >= r.y && y < r.bottom();
        if self.help || self.dialog.is_some() {
            return false;
        }
        if self.tables.popup {
            let r = crate::tui::render::popup_area(main);
            return match m.kind {
                MouseEventKind::Down(MouseButton::Left) if !inside(r) => {
                    self.tables.popup = false;
                    true
                }
                MouseEventKind::ScrollDown => self.pane_action(PaneKind::Tables, Action::ScrollDown),
                MouseEventKind::ScrollUp => self.pane_action(PaneKind::Tables, Action::ScrollUp),
                _ => false,
            };
        }
        let panes = self.current_layout().split(main);
        let Some(i) = panes.iter().position(|(_, r)| inside(*r)) else { return false };
        let (kind, r) = panes[i];
        match m.kind {
            MouseEventKind::Down(MouseButton::Left) => {
                self.layouts.focus = i;
                self.notice = None;
                if kind == PaneKind::Runs {
                    let shown = crate::tui::views::runs::order(&self.runs, &self.runs_view);
                    if let Some(p) = crate::tui::panes::runs::row_at(&shown, self.runs_view.sel, r, y) {
                        self.runs_view.sel = shown[p];
                    }
                }
                true
            }
            MouseEventKind::ScrollDown | MouseEventKind::ScrollUp => {
                let down = m.kind == MouseEventKind::ScrollDown;
                let a = match (kind, down) {
                    (PaneKind::Arena, true) => Action::ZoomOut,
                    (PaneKind::Arena, false) => Action::ZoomIn,
                    (PaneKind::Tables, true) => Action::ScrollDown,
                    (PaneKind::Tables, false) => Action::ScrollUp,
                    (_, true) => Action::SelectDown,
                    (_, false) => Action::SelectUp,
                };
                self.pane_action(kind, a)
            }
            _ => false,
        }
    }

    /// The Runs pane's filter: while typing (after `/`) every key edits it, DialogOk
    /// (Enter) keeps it, FilterCancel (Esc) clears it; Close (Esc) clears a kept filter.
    /// Returns whether the key was used.
    fn runs_filter_key(&mut self, k: KeyEvent) -> bool {
        // Typing, the filter's own keys (FilterCancel, DialogOk) are its dialog actions; a
        // character typed is text (as in a form's text field), never one of them.
        if self.runs_view.typing && !is_text(k) {
            if let Some(a) = self.keys.in_dialog(k, &[DialogKind::Filter]) {
                return self.dialog_action(a);
            }
        }
        let close = self.keys.is(k, Action::Close);
        let v = &mut self.runs_view;
        match k.code {
            // A kept filter goes with Close.
            _ if !v.typing && close && !v.filter.is_empty() => {
                v.filter.clear();
                v.typing = false;
            }
            _ if !v.typing => return false,
            KeyCode::Backspace => {
                v.filter.pop();
            }
            KeyCode::Char(c) => v.filter.push(c),
            _ => return true,
        }
        self.runs_view.select_shown(&self.runs);
        true
    }

    /// `R` in the Runs pane: resume the selected run in the lab if it is stopped, else
    /// say why not.
    fn resume_selected(&mut self) {
        let shown = crate::tui::views::runs::order(&self.runs, &self.runs_view);
        let Some(r) = self.runs.get(self.runs_view.sel).filter(|_| shown.contains(&self.runs_view.sel)) else {
            self.notice = Some(format!("no run selected ({})", self.select_keys()));
            return;
        };
        let row = super::row(r);
        match (&r.dir, &row.state) {
            (Some(dir), s) if s.resumable() && (r.own.is_none() || r.state != RunState::Running) => {
                self.notice = Some(format!("{}: resuming", row.run));
                self.requests.push(Request::ResumeRun(dir.clone()));
            }
            (None, _) => self.notice = Some(format!("{}: no run directory to resume", row.run)),
            (_, s) => {
                self.notice = Some(format!("{} is {}: only a stopped or killed run can be resumed", row.run, s.name()))
            }
        }
    }

    /// `x` in Runs or Fitness: stops the selected run — one this lab evolves at once (at
    /// its next checkpoint), one another process on this machine evolves after asking
    /// (SIGTERM to the pid holding its lock).
    fn stop_selected(&mut self) {
        let Some(r) = self.runs.get(self.runs_view.sel) else {
            self.notice = Some(format!("no run selected ({})", self.select_keys()));
            return;
        };
        if let (Some(id), RunState::Running) = (r.own, &r.state) {
            self.notice = Some(format!("{}: stopping after this generation", r.label));
            self.requests.push(Request::StopRun(id));
            return;
        }
        let row = super::row(r);
        let Some(dir) = r.dir.clone() else {
            self.notice = Some(format!("{}: no run directory", row.run));
            return;
        };
        match mimic::evolve::stop::holder(&dir) {
            Ok((pid, command)) => {
                self.help = false;
                self.dialog = Some(Dialog::Ask(Ask::StopRun { label: row.run, dir, pid, command }));
            }
            Err(_) => {
                self.notice =
                    Some(format!("{} is {}: no process on this machine evolves it", row.run, row.state.name()))
            }
        }
    }

    /// Enter on a run: the Fitness pane gets the focus (in a layout that has one), its
    /// curve highlighted.
    fn open_run_curves(&mut self) {
        self.layouts.show_pane(PaneKind::Fitness);
    }

    /// The select keys as the notices name them (`j/k`).
    fn select_keys(&self) -> String {
        format!("{}/{}", self.keys.name(Action::SelectDown), self.keys.name(Action::SelectUp))
    }

    /// Does `a` (a key's, or the menu's) with the focused pane's actions in the focused
    /// pane; returns whether it did anything.
    pub fn act(&mut self, a: Action) -> bool {
        match a {
            Action::Quit => self.ask_quit(),
            Action::Help => self.help = true,
            Action::FocusNext => self.layouts.move_focus(1),
            Action::FocusPrev => self.layouts.move_focus(-1),
            // Close only closes things (a frozen view here); a running battery is
            // cancelled with C, which asks first.
            Action::Close => {
                if self.frozen.is_some() {
                    self.frozen = None;
                } else if let Some(j) = &self.job {
                    let c = self.keys.name(Action::CancelBattery);
                    self.notice = Some(format!("{} goes on ({c} cancels it)", j.name));
                }
            }
            Action::CancelBattery => match &self.job {
                Some(j) => {
                    let name = if j.name.is_empty() { "the battery".to_string() } else { j.name.clone() };
                    self.dialog = Some(Dialog::Ask(Ask::CancelJob(name)))
                }
                None => self.notice = Some("no battery is running".into()),
            },
            Action::Menu => self.dialog = Some(Dialog::Menu(Menu::main(&self.keys))),
            Action::Tables => {
                if !self.layouts.focus_pane(PaneKind::Tables) {
                    self.tables.popup = true;
                }
            }
            Action::Aggregate => self.fitness.toggle_aggregate(&self.runs, &self.runs_view),
            Action::NextLayout => {
                self.layouts.next();
                self.notice = Some(format!("layout: {}", self.current_layout().name));
            }
            Action::Freeze => self.toggle_freeze(),
            Action::ChooseTrial => self.open_form(FormKind::Trial),
            Action::NewRun => self.open_form(FormKind::Evolve),
            Action::Attach => self.open_form(FormKind::Attach),
            Action::Battery => self.open_form(FormKind::Battery),
            Action::Export => self.requests.push(Request::Export(self.stepper.spec.genome)),
            Action::Play => {
                if self.stepper.at_end() {
                    self.restart(self.stepper.spec.seed + 1);
                }
                self.stepper.playing = !self.stepper.playing;
            }
            Action::StepForward => {
                self.stepper.playing = false;
                self.stepper.forward();
            }
            Action::StepBack => {
                self.stepper.playing = false;
                self.stepper.back();
            }
            Action::StepZero => self.stepper.cursor = 0,
            Action::NextSegment => self.stepper.next_segment(),
            Action::PrevSegment => self.stepper.prev_segment(),
            Action::NewSeed => self.restart(self.stepper.spec.seed + 1),
            Action::SameSeed => self.restart(self.stepper.spec.seed),
            Action::Faster => self.stepper.speed = (self.stepper.speed + 1).min(stepper::SPEEDS.len() - 1),
            Action::Slower => self.stepper.speed = self.stepper.speed.saturating_sub(1),
            Action::ZoomIn
            | Action::ZoomOut
            | Action::Follow
            | Action::Legend
            | Action::Rates
            | Action::NextRobot
            | Action::SelectDown
            | Action::SelectUp
            | Action::Open
            | Action::SortPrev
            | Action::SortNext
            | Action::Filter
            | Action::Resume
            | Action::Dots
            | Action::StopRun
            | Action::ScrollDown
            | Action::ScrollUp => {
                let p = self.focused();
                return self.pane_action(p, a);
            }
            Action::DialogOk
            | Action::MenuNext
            | Action::MenuPrev
            | Action::FieldNext
            | Action::FieldPrev
            | Action::ChoicePrev
            | Action::ChoiceNext
            | Action::NumberDown
            | Action::NumberUp
            | Action::QuitStop
            | Action::QuitDetach
            | Action::AskYes
            | Action::AskNo
            | Action::NoteDown
            | Action::NoteUp
            | Action::NotePageDown
            | Action::NotePageUp
            | Action::HelpClose
            | Action::FilterCancel => return self.dialog_action(a),
        }
        true
    }

    /// Pane action `a` as pane `pane` does it; false if the pane has no use for it. The
    /// router: each pane's view does what only changes it; what acts on the selected run
    /// (stop, resume, open its curves) is the app's.
    fn pane_action(&mut self, pane: PaneKind, a: Action) -> bool {
        match (pane, a) {
            (PaneKind::Fitness | PaneKind::Runs, Action::StopRun) => self.stop_selected(),
            (PaneKind::Runs, Action::Open) => self.open_run_curves(),
            (PaneKind::Runs, Action::Resume) => self.resume_selected(),
            (PaneKind::Neurons, a) => {
                let robots = self.stepper.records.iter().map(|r| r.robots.len()).max().unwrap_or(1);
                return self.neurons.act(a, robots);
            }
            (PaneKind::Arena, a) => return self.arena.act(a),
            (PaneKind::Fitness, a) => return self.fitness.act(a, &self.runs, &mut self.runs_view),
            (PaneKind::Runs, a) => return self.runs_view.act(a, &self.runs),
            (PaneKind::Tables, a) => return self.tables.act(a),
        }
        true
    }
}
