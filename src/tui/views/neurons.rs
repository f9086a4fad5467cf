//! The Neurons pane's view: potentials or rates, which robot, which trace, enlarged or not,
//! and the keys that change them.

use crate::tui::keys::Action;
use mimic::brain::NEURONS;

/// The Neurons pane's state: what it plots, for which robot, and which trace is selected.
#[derive(Clone, Debug, PartialEq)]
pub struct NeuronView {
    /// Firing rates σ(y+β) instead of cell potentials y.
    pub rates: bool,
    pub sel: usize,
    pub enlarged: bool,
    pub robot: usize,
}

impl NeuronView {
    /// The pane's own action `a` with `robots` robots in the trial (`r` rates or potentials,
    /// Enter enlarges the selected trace, `n` the next robot, `j`/`k` select); false if it
    /// has no use for it.
    pub fn act(&mut self, a: Action, robots: usize) -> bool {
        match a {
            Action::Rates => self.rates = !self.rates,
            Action::Open => self.enlarged = !self.enlarged,
            Action::NextRobot => self.robot = (self.robot + 1) % robots.max(1),
            Action::SelectDown => self.sel = (self.sel + 1) % NEURONS,
            Action::SelectUp => self.sel = (self.sel + NEURONS - 1) % NEURONS,
            _ => return false,
        }
        true
    }
}
