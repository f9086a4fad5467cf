//! The Arena pane's view: zoom, follow and legend, and the keys that change them.

use crate::tui::keys::Action;

/// The Arena pane's state: zoom, whether it follows the learner, and the legend.
#[derive(Clone, Debug, PartialEq)]
pub struct ArenaView {
    pub zoom: f64,
    pub follow: bool,
    /// The legend of the arena's marks (`i`).
    pub legend: bool,
}

impl ArenaView {
    /// The pane's own action `a` (zoom in and out by 1.5 within ¼–8×, follow, legend);
    /// false if it has no use for it.
    pub fn act(&mut self, a: Action) -> bool {
        match a {
            Action::ZoomIn => self.zoom = (self.zoom * 1.5).min(8.0),
            Action::ZoomOut => self.zoom = (self.zoom / 1.5).max(0.25),
            Action::Follow => self.follow = !self.follow,
            Action::Legend => self.legend = !self.legend,
            _ => return false,
        }
        true
    }
}
