//! Key handling of the lab: global keys, then the focused pane's keys. Only state
//! changes and queued requests; nothing here draws or starts threads.

use super::*;
use crate::tui::forms::Ask;

impl App {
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
            // A second Ctrl-C in the quit question: stop the runs and quit.
            match self.dialog {
                Some(Dialog::Ask(Ask::Quit(_))) => self.quit = true,
                _ => self.ask_quit(),
            }
            return true;
        }
        self.notice = None;
        if self.help {
            match k.code {
                KeyCode::Char('q') => self.ask_quit(),
                KeyCode::Esc | KeyCode::Char('?') | KeyCode::Enter => self.help = false,
                _ => {}
            }
            return true;
        }
        if let Some(d) = self.dialog.as_mut() {
            let typing = matches!(d, Dialog::Form(f) if f.typing());
            if k.code == KeyCode::Char('q') && !typing && !matches!(d, Dialog::Ask(_)) {
                self.dialog = None;
                self.ask_quit();
                return true;
            }
            match d {
                // A Note longer than the screen scrolls; any other key closes it.
                Dialog::Message(_) => match k.code {
                    KeyCode::Down | KeyCode::Char('j') => {
                        self.note_scroll = (self.note_scroll + 1).min(self.note_scroll_max.get())
                    }
                    KeyCode::PageDown => self.note_scroll = (self.note_scroll + 10).min(self.note_scroll_max.get()),
                    KeyCode::Up | KeyCode::Char('k') => self.note_scroll = self.note_scroll.saturating_sub(1),
                    KeyCode::PageUp => self.note_scroll = self.note_scroll.saturating_sub(10),
                    _ => {
                        self.dialog = None;
                        self.note_scroll = 0;
                    }
                },
                Dialog::Ask(Ask::Quit(_)) => match k.code {
                    KeyCode::Char('s') => self.quit = true,
                    KeyCode::Char('d') => {
                        self.quit = true;
                        self.detach = true;
                    }
                    KeyCode::Esc => self.dialog = None,
                    _ => {}
                },
                Dialog::Ask(Ask::CancelJob(name)) => match k.code {
                    KeyCode::Char('y') => {
                        self.notice = Some(format!("cancelling {name}…"));
                        self.requests.push(Request::CancelJob);
                        self.dialog = None;
                    }
                    KeyCode::Char('n') | KeyCode::Esc => {
                        self.notice = Some(format!("{name} goes on"));
                        self.dialog = None;
                    }
                    _ => {}
                },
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
        if self.focused() == PaneKind::Runs && self.runs_filter_key(k) {
            return true;
        }
        // The tables pop-up takes the Tables pane's keys; Esc or T closes it.
        if self.tables_popup {
            if matches!(k.code, KeyCode::Esc | KeyCode::Char('T')) {
                self.tables_popup = false;
                return true;
            }
            if matches!(k.code, KeyCode::Char('j' | 'k' | 'J' | 'K') | KeyCode::Down | KeyCode::Up)
                || matches!(k.code, KeyCode::PageDown | KeyCode::PageUp)
            {
                return self.pane_key_in(PaneKind::Tables, k);
            }
        }
        if self.global_key(k) {
            return true;
        }
        self.pane_key(k)
    }

    /// The focused pane's key; a key of another pane works there when it is shown, and
    /// otherwise the status line says which pane it needs.
    fn pane_key(&mut self, k: KeyEvent) -> bool {
        let focused = self.focused();
        if self.pane_key_in(focused, k) {
            return true;
        }
        let owners = crate::tui::keys::owners(k.code);
        if owners.is_empty() {
            return false;
        }
        let key = crate::tui::keys::key_name(k.code);
        let panes = self.current_layout().panes();
        if let [p] = owners {
            if panes.contains(p) || (*p == PaneKind::Tables && self.tables_popup) {
                if k.code == KeyCode::Char('/') {
                    // The filter takes the keys typed next, in its own pane.
                    self.focus = panes.iter().position(|x| x == p).unwrap_or(self.focus);
                }
                return self.pane_key_in(*p, k);
            }
            let how = if *p == PaneKind::Tables { "T shows the tables" } else { "l: next layout" };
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
        if self.tables_popup {
            let r = crate::tui::render::popup_area(main);
            return match m.kind {
                MouseEventKind::Down(MouseButton::Left) if !inside(r) => {
                    self.tables_popup = false;
                    true
                }
                MouseEventKind::ScrollDown => self.pane_key_in(PaneKind::Tables, KeyEvent::from(KeyCode::PageDown)),
                MouseEventKind::ScrollUp => self.pane_key_in(PaneKind::Tables, KeyEvent::from(KeyCode::PageUp)),
                _ => false,
            };
        }
        let panes = self.current_layout().split(main);
        let Some(i) = panes.iter().position(|(_, r)| inside(*r)) else { return false };
        let (kind, r) = panes[i];
        match m.kind {
            MouseEventKind::Down(MouseButton::Left) => {
                self.focus = i;
                self.notice = None;
                if kind == PaneKind::Runs {
                    let shown = crate::tui::panes::runs::order(&self.runs, &self.runs_view);
                    if let Some(p) = crate::tui::panes::runs::row_at(&shown, self.run_sel, r, y) {
                        self.run_sel = shown[p];
                    }
                }
                true
            }
            MouseEventKind::ScrollDown | MouseEventKind::ScrollUp => {
                let down = m.kind == MouseEventKind::ScrollDown;
                let key = match kind {
                    PaneKind::Arena => KeyCode::Char(if down { 'Z' } else { 'z' }),
                    PaneKind::Tables => {
                        if down {
                            KeyCode::PageDown
                        } else {
                            KeyCode::PageUp
                        }
                    }
                    _ => {
                        if down {
                            KeyCode::Down
                        } else {
                            KeyCode::Up
                        }
                    }
                };
                self.pane_key_in(kind, KeyEvent::from(key))
            }
            _ => false,
        }
    }

    /// The Runs pane's filter: while typing (after `/`) every key edits it, Enter keeps
    /// it, Esc clears it; Esc also clears a kept filter. Returns whether the key was used.
    fn runs_filter_key(&mut self, k: KeyEvent) -> bool {
        let v = &mut self.runs_view;
        match k.code {
            KeyCode::Esc if v.typing || !v.filter.is_empty() => {
                v.filter.clear();
                v.typing = false;
            }
            _ if !v.typing => return false,
            KeyCode::Enter => v.typing = false,
            KeyCode::Backspace => {
                v.filter.pop();
            }
            KeyCode::Char(c) => v.filter.push(c),
            _ => return true,
        }
        self.select_shown_run();
        true
    }

    /// Keeps the selection on a listed run (the first, if the filter hid the selected one).
    fn select_shown_run(&mut self) {
        let shown = crate::tui::panes::runs::order(&self.runs, &self.runs_view);
        if !shown.contains(&self.run_sel) {
            if let Some(&i) = shown.first() {
                self.run_sel = i;
            }
        }
    }

    /// Moves the selection `by` rows in the Runs pane's order (wrapping).
    fn move_in_runs(&mut self, by: isize) {
        let shown = crate::tui::panes::runs::order(&self.runs, &self.runs_view);
        if shown.is_empty() {
            return;
        }
        let n = shown.len() as isize;
        let next = match shown.iter().position(|&i| i == self.run_sel) {
            Some(p) => (p as isize + by).rem_euclid(n),
            None => 0,
        };
        self.run_sel = shown[next as usize];
    }

    /// `R` in the Runs pane: resume the selected run in the lab if it is stopped, else
    /// say why not.
    fn resume_selected(&mut self) {
        let shown = crate::tui::panes::runs::order(&self.runs, &self.runs_view);
        let Some(r) = self.runs.get(self.run_sel).filter(|_| shown.contains(&self.run_sel)) else {
            self.notice = Some("no run selected (j/k)".into());
            return;
        };
        let row = crate::tui::panes::runs::row(r);
        match (&r.dir, &row.state) {
            (Some(dir), crate::evolve::status::State::Stopped) if r.own.is_none() || r.state != RunState::Running => {
                self.notice = Some(format!("{}: resuming", row.run));
                self.requests.push(Request::ResumeRun(dir.clone()));
            }
            (None, _) => self.notice = Some(format!("{}: no run directory to resume", row.run)),
            (_, s) => self.notice = Some(format!("{} is {}: only a stopped run can be resumed", row.run, s.name())),
        }
    }

    /// Enter on a run: the Fitness pane gets the focus (in a layout that has one), its
    /// curve highlighted.
    fn open_run_curves(&mut self) {
        if !self.current_layout().panes().contains(&PaneKind::Fitness) {
            let Some(l) = self.layouts.iter().position(|l| l.panes().contains(&PaneKind::Fitness)) else { return };
            self.layout = l;
        }
        self.focus = self.current_layout().panes().iter().position(|&p| p == PaneKind::Fitness).unwrap_or(0);
    }

    fn global_key(&mut self, k: KeyEvent) -> bool {
        use crate::tui::forms::Action;
        let n = self.current_layout().panes().len();
        match k.code {
            KeyCode::Char('q') => self.ask_quit(),
            KeyCode::Char('?') => self.help = true,
            KeyCode::Tab => self.focus = (self.focus + 1) % n,
            KeyCode::BackTab => self.focus = (self.focus + n - 1) % n,
            // Esc only closes things (a frozen view here); a running battery is
            // cancelled with C, which asks first.
            KeyCode::Esc => {
                if self.frozen.is_some() {
                    self.frozen = None;
                } else if let Some(j) = &self.job {
                    self.notice = Some(format!("{} goes on (C cancels it)", j.name));
                }
            }
            KeyCode::Char('C') => match &self.job {
                Some(j) => {
                    let name = if j.name.is_empty() { "the battery".to_string() } else { j.name.clone() };
                    self.dialog = Some(Dialog::Ask(Ask::CancelJob(name)))
                }
                None => self.notice = Some("no battery is running".into()),
            },
            KeyCode::Char('m') => self.dialog = Some(Dialog::Menu(Menu::main())),
            KeyCode::Char('T') => match self.current_layout().panes().iter().position(|&p| p == PaneKind::Tables) {
                Some(i) => self.focus = i,
                None => self.tables_popup = true,
            },
            KeyCode::Char('g') => self.fitness_aggregate = !self.fitness_aggregate,
            KeyCode::Enter if !matches!(self.focused(), PaneKind::Neurons | PaneKind::Runs) => {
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
            KeyCode::Char(']') => self.stepper.next_segment(),
            KeyCode::Char('[') => self.stepper.prev_segment(),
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

    /// The key `k` as pane `pane` reads it; false if the pane has no use for it.
    fn pane_key_in(&mut self, pane: PaneKind, k: KeyEvent) -> bool {
        let down = matches!(k.code, KeyCode::Down | KeyCode::Char('j'));
        let up = matches!(k.code, KeyCode::Up | KeyCode::Char('k'));
        match pane {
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
                KeyCode::Char('i') => self.arena.legend = !self.arena.legend,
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
            PaneKind::Runs => match k.code {
                KeyCode::Char('/') => {
                    self.runs_view.typing = true;
                }
                KeyCode::Char('<') | KeyCode::Char('>') => {
                    let all = RunSort::ALL;
                    let at = all.iter().position(|&s| s == self.runs_view.sort).unwrap_or(0);
                    let by = if k.code == KeyCode::Char('>') { 1 } else { all.len() - 1 };
                    self.runs_view.sort = all[(at + by) % all.len()];
                }
                KeyCode::Enter => self.open_run_curves(),
                KeyCode::Char('R') => self.resume_selected(),
                _ if down => self.move_in_runs(1),
                _ if up => self.move_in_runs(-1),
                _ => return false,
            },
            PaneKind::Tables => match k.code {
                KeyCode::PageDown | KeyCode::Char('J') => {
                    self.table_scroll = (self.table_scroll + 5).min(self.table_scroll_max.get())
                }
                KeyCode::PageUp | KeyCode::Char('K') => self.table_scroll = self.table_scroll.saturating_sub(5),
                _ if down => {
                    self.table_sel = (self.table_sel + 1) % self.tables.len();
                    self.table_scroll = 0;
                }
                _ if up => {
                    self.table_sel = (self.table_sel + self.tables.len() - 1) % self.tables.len();
                    self.table_scroll = 0;
                }
                _ => return false,
            },
        }
        true
    }
}
