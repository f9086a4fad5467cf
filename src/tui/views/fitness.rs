//! The Fitness pane's view: its markers and the aggregate choice, which runs it draws (the
//! selected run's phase, as the Runs pane filters them), and the keys that change them.

use crate::tui::keys::Action;
use crate::tui::run_curve::RunCurve;
use crate::tui::views::runs::RunsView;
use mimic::phase::Phase;

/// A run's phase, if anything says it: its status row (run.ron), else what the lab started
/// or the history's metadata gave. `None` before either is known.
pub fn phase_of(r: &RunCurve) -> Option<Phase> {
    r.status.as_ref().and_then(|s| s.record.phase).or((r.own.is_some() || r.generations > 0).then_some(r.phase))
}

/// The runs of the selected run's phase, as indices into `runs` (`sel` clamped to the
/// runs there are), with that phase.
pub fn phase_runs(runs: &[RunCurve], sel: usize) -> (Option<Phase>, Vec<usize>) {
    let Some(s) = runs.get(sel.min(runs.len().saturating_sub(1))) else { return (None, vec![]) };
    let p = phase_of(s);
    (p, (0..runs.len()).filter(|&i| phase_of(&runs[i]) == p).collect())
}

/// Past this many drawn runs the pane shows the aggregate unless `g` said otherwise: at
/// 80×24 more curves than this are a grey mass in which no run can be followed.
pub const AGGREGATE_PAST: usize = 8;

/// The Fitness pane's state: dot markers instead of braille (`d`), and the aggregate view's
/// choice (`g`; `None` before any, when past [`AGGREGATE_PAST`] runs it is shown).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FitnessView {
    pub dots: bool,
    pub aggregate: Option<bool>,
}

impl FitnessView {
    /// The pane's own action `a`: `d` dots, `j`/`k` select the next or previous run (in the
    /// order runs were added, all of them) in `runs_view`; false if it has no use for it.
    pub fn act(&mut self, a: Action, runs: &[RunCurve], runs_view: &mut RunsView) -> bool {
        let n = runs.len();
        match a {
            Action::Dots => self.dots = !self.dots,
            Action::SelectDown if n > 0 => runs_view.sel = (runs_view.sel + 1) % n,
            Action::SelectUp if n > 0 => runs_view.sel = (runs_view.sel + n - 1) % n,
            _ => return false,
        }
        true
    }

    /// `g`: the other of the two views than the one shown now.
    pub fn toggle_aggregate(&mut self, runs: &[RunCurve], runs_view: &RunsView) {
        let (_, drawn) = drawn_runs(runs, runs_view.sel, runs_view);
        self.aggregate = Some(!aggregate_shown(self.aggregate, drawn.len()));
    }
}

/// The runs the pane draws: those of the selected run's phase that the Runs pane lists
/// (its filter), in index order; the selected run is always among them when it is listed.
pub fn drawn_runs(runs: &[RunCurve], sel: usize, view: &RunsView) -> (Option<Phase>, Vec<usize>) {
    let (p, same_phase) = phase_runs(runs, sel);
    let listed = super::runs::order(runs, view);
    (p, same_phase.into_iter().filter(|i| listed.contains(i)).collect())
}

/// Whether the pane draws the aggregate: what `g` chose, else past [`AGGREGATE_PAST`] runs.
pub fn aggregate_shown(choice: Option<bool>, drawn: usize) -> bool {
    drawn > 0 && choice.unwrap_or(drawn > AGGREGATE_PAST)
}
