//! The Tables pane's view: which of the tables is shown, its scroll, the pop-up, and the
//! keys that only change them.

use crate::tui::keys::Action;
use crate::tui::results::{TableKind, TableView};

/// The Tables pane's state: every table (one per kind, the empty ones too), which is
/// shown, how far it is scrolled, and whether it floats over a layout without the pane.
pub struct TablesView {
    pub all: Vec<TableView>,
    pub sel: usize,
    /// First body line of the selected table shown (long tables: the sweeps' 30 rows).
    pub scroll: usize,
    /// The largest useful `scroll`, as the last frame found it (the keys clamp to it).
    pub scroll_max: std::cell::Cell<usize>,
    /// The pane as a pop-up over any layout (`T`; opened by a battery when the layout has
    /// no Tables pane, and kept until dismissed).
    pub popup: bool,
}

impl TablesView {
    /// The three tables of the paper, empty until a battery fills them.
    pub fn new() -> TablesView {
        TablesView {
            all: [TableKind::Individual, TableKind::SocialAnti, TableKind::SocialPhoto]
                .into_iter()
                .map(TableView::empty)
                .collect(),
            sel: 0,
            scroll: 0,
            scroll_max: std::cell::Cell::new(0),
            popup: false,
        }
    }

    /// Selects the table of `kind`, at its top; false if there is none.
    pub fn select(&mut self, kind: TableKind) -> bool {
        match self.all.iter().position(|t| t.kind == kind) {
            Some(i) => {
                self.sel = i;
                self.scroll = 0;
                true
            }
            None => false,
        }
    }

    /// Shows `t` in the table of its kind (a kind not shown yet, like the sweeps, gets
    /// its own); returns that table's index.
    pub fn put(&mut self, t: TableView) -> usize {
        let i = match self.all.iter().position(|x| x.kind == t.kind) {
            Some(i) => i,
            None => {
                self.all.push(TableView::empty(t.kind));
                self.all.len() - 1
            }
        };
        self.all[i] = t;
        i
    }

    /// The pane's own action `a` (scroll by 5 lines, pick the next or previous table);
    /// false if it has no use for it.
    pub fn act(&mut self, a: Action) -> bool {
        match a {
            Action::ScrollDown => self.scroll = (self.scroll + 5).min(self.scroll_max.get()),
            Action::ScrollUp => self.scroll = self.scroll.saturating_sub(5),
            Action::SelectDown => {
                self.sel = (self.sel + 1) % self.all.len();
                self.scroll = 0;
            }
            Action::SelectUp => {
                self.sel = (self.sel + self.all.len() - 1) % self.all.len();
                self.scroll = 0;
            }
            _ => return false,
        }
        true
    }
}
