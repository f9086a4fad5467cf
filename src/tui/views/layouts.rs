//! The router's view: the pane layouts there are, which one is shown, and which of its
//! panes has the focus (the one the pane keys go to).

use crate::tui::layout::{PaneKind, PaneLayout};

/// The layouts, the one shown (`at`) and the focused pane's index in it (`focus`).
pub struct Layouts {
    pub all: Vec<PaneLayout>,
    pub at: usize,
    pub focus: usize,
}

impl Layouts {
    /// The first of `all` shown, its first pane focused.
    pub fn new(all: Vec<PaneLayout>) -> Layouts {
        assert!(!all.is_empty());
        Layouts { all, at: 0, focus: 0 }
    }

    /// The layout shown.
    pub fn current(&self) -> &PaneLayout {
        &self.all[self.at]
    }

    /// The focused pane.
    pub fn focused(&self) -> PaneKind {
        let p = self.current().panes();
        p[self.focus.min(p.len() - 1)]
    }

    /// Shows the layout named `name`, its first pane focused; false if there is none.
    pub fn select(&mut self, name: &str) -> bool {
        match self.all.iter().position(|l| l.name == name) {
            Some(i) => {
                self.at = i;
                self.focus = 0;
                true
            }
            None => false,
        }
    }

    /// The next layout (wrapping), its first pane focused.
    pub fn next(&mut self) {
        self.at = (self.at + 1) % self.all.len();
        self.focus = 0;
    }

    /// The focus `by` panes on (wrapping; -1 for the previous).
    pub fn move_focus(&mut self, by: isize) {
        let n = self.current().panes().len() as isize;
        self.focus = (self.focus as isize + by).rem_euclid(n) as usize;
    }

    /// Focuses pane `kind` if the layout shown has it; false if not.
    pub fn focus_pane(&mut self, kind: PaneKind) -> bool {
        match self.current().panes().iter().position(|&p| p == kind) {
            Some(i) => {
                self.focus = i;
                true
            }
            None => false,
        }
    }

    /// Focuses pane `kind`, first showing a layout that has it if this one does not;
    /// false if none has it.
    pub fn show_pane(&mut self, kind: PaneKind) -> bool {
        if !self.current().panes().contains(&kind) {
            let Some(l) = self.all.iter().position(|l| l.panes().contains(&kind)) else { return false };
            self.at = l;
        }
        self.focus_pane(kind)
    }
}
