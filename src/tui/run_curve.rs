//! The watched runs' data, as the lab holds it: each run's curves, what the lab knows of
//! its state, and its Runs-pane row (`row`). The Runs and Fitness panes draw it; the
//! watcher and the session fill it.

use mimic::evolve::status::{self, Record, RunStatus, State};
use mimic::evolve::store::HistoryRow;
use mimic::phase::Phase;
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
    pub phase: Phase,
    pub generations: u32,
    pub rows: Vec<HistoryRow>,
    pub state: RunState,
    pub eta_seconds: Option<f64>,
    /// Id of the lab's own run, if it started it.
    pub own: Option<usize>,
    /// What `evolve::status` says of its directory (the Runs pane's row), once the watcher
    /// has looked.
    pub status: Option<RunStatus>,
}

/// The Runs pane's row of one run: what `evolve::status` said of its directory; for a run
/// it has not looked at yet (or one without a directory), the same function over the
/// curve's history and the lab's own word on it. An own run that failed shows its error.
pub fn row(r: &RunCurve) -> RunStatus {
    let mut s = match &r.status {
        Some(s) => s.clone(),
        None => {
            let rec = Record::from_history(Some(r.phase), r.generations, &r.rows);
            let state = match &r.state {
                RunState::Running | RunState::Watching => State::Running,
                RunState::Done => State::Done,
                RunState::Stopped => State::Stopped,
                RunState::Failed(why) => State::Error(why.clone()),
            };
            status::row(r.label.clone(), &rec, state)
        }
    };
    if let (Some(_), RunState::Failed(why)) = (r.own, &r.state) {
        s.state = State::Error(why.clone());
        s.eta_seconds = None;
    }
    s
}
