//! The Runs pane's view: its sort, its filter and the selected run, the order they give
//! (`order`), and the keys that only change them.

use crate::tui::keys::Action;
use crate::tui::run_curve::{row, RunCurve};
use mimic::evolve::status::{RunStatus, State};
use std::cmp::Ordering;

fn state_rank(s: &State) -> u8 {
    match s {
        State::Running => 0,
        State::Stalled => 1,
        State::Queued => 2,
        State::Killed => 3,
        State::Stopped => 4,
        State::Error(_) => 5,
        State::Done => 6,
    }
}

/// `None` after every number, whichever way the numbers go.
fn some_first(a: Option<f64>, b: Option<f64>, desc: bool) -> Ordering {
    match (a, b) {
        (Some(x), Some(y)) if desc => y.total_cmp(&x),
        (Some(x), Some(y)) => x.total_cmp(&y),
        (Some(_), None) => Ordering::Less,
        (None, Some(_)) => Ordering::Greater,
        (None, None) => Ordering::Equal,
    }
}

/// The Runs pane's sort columns, in `<` `>` order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunSort {
    Name,
    State,
    Best,
    Generation,
    Eta,
}

impl RunSort {
    pub const ALL: [RunSort; 5] = [RunSort::Name, RunSort::State, RunSort::Best, RunSort::Generation, RunSort::Eta];
    pub fn name(self) -> &'static str {
        match self {
            RunSort::Name => "name",
            RunSort::State => "state",
            RunSort::Best => "best",
            RunSort::Generation => "generation",
            RunSort::Eta => "ETA",
        }
    }
}

/// The Runs pane's state: its order, its filter, and the selected run (an index into the
/// app's runs; the Fitness pane highlights it too).
#[derive(Clone, Debug, PartialEq)]
pub struct RunsView {
    pub sel: usize,
    pub sort: RunSort,
    /// Only runs whose name contains this are listed.
    pub filter: String,
    /// `/` was pressed: keys go to the filter until Enter or Esc.
    pub typing: bool,
}

impl RunsView {
    /// Sorted by name, unfiltered, the first run selected.
    pub fn new() -> RunsView {
        RunsView { sel: 0, sort: RunSort::Name, filter: String::new(), typing: false }
    }

    /// Keeps the selection on a listed run (the first, if the filter hid the selected one).
    pub fn select_shown(&mut self, runs: &[RunCurve]) {
        let shown = order(runs, self);
        if !shown.contains(&self.sel) {
            if let Some(&i) = shown.first() {
                self.sel = i;
            }
        }
    }

    /// Moves the selection `by` rows in the pane's order (wrapping).
    pub fn move_in(&mut self, runs: &[RunCurve], by: isize) {
        let shown = order(runs, self);
        if shown.is_empty() {
            return;
        }
        let n = shown.len() as isize;
        let next = match shown.iter().position(|&i| i == self.sel) {
            Some(p) => (p as isize + by).rem_euclid(n),
            None => 0,
        };
        self.sel = shown[next as usize];
    }

    /// The pane's own action `a` that only changes the view (`/` starts the filter, `<` `>`
    /// sort, `j`/`k` select); false for the others (those that act on the selected run
    /// are the app's).
    pub fn act(&mut self, a: Action, runs: &[RunCurve]) -> bool {
        match a {
            Action::Filter => self.typing = true,
            Action::SortPrev | Action::SortNext => {
                let all = RunSort::ALL;
                let at = all.iter().position(|&s| s == self.sort).unwrap_or(0);
                let by = if a == Action::SortNext { 1 } else { all.len() - 1 };
                self.sort = all[(at + by) % all.len()];
            }
            Action::SelectDown => self.move_in(runs, 1),
            Action::SelectUp => self.move_in(runs, -1),
            _ => return false,
        }
        true
    }
}

/// The runs listed, as indices into `runs`: those whose name contains the filter (any
/// case), sorted by the chosen column — name in natural order (run-2 before run-10),
/// state (running, stalled, queued, killed, stopped, error, done), best and generation
/// highest first, ETA soonest first — then by name.
pub fn order(runs: &[RunCurve], v: &RunsView) -> Vec<usize> {
    let rows: Vec<RunStatus> = runs.iter().map(row).collect();
    let needle = v.filter.to_lowercase();
    let mut idx: Vec<usize> = (0..runs.len()).filter(|&i| rows[i].run.to_lowercase().contains(&needle)).collect();
    idx.sort_by(|&a, &b| {
        let (x, y) = (&rows[a], &rows[b]);
        let first = match v.sort {
            RunSort::Name => Ordering::Equal,
            RunSort::State => state_rank(&x.state).cmp(&state_rank(&y.state)),
            RunSort::Best => some_first(x.record.best, y.record.best, true),
            RunSort::Generation => y.record.generation.cmp(&x.record.generation),
            // A done run has finished: before any still to finish.
            RunSort::Eta => some_first(eta_key(x), eta_key(y), false),
        };
        first.then_with(|| mimic::natural::cmp(&x.run, &y.run)).then(a.cmp(&b))
    });
    idx
}

fn eta_key(r: &RunStatus) -> Option<f64> {
    if r.state == State::Done {
        Some(0.0)
    } else {
        r.eta_seconds
    }
}
