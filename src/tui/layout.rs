//! Pane layouts: a RON tree of rows and columns whose leaves are panes, turned into
//! `Rect`s. Shipped layouts are embedded; user layouts in `<config dir>/layouts/*.ron`
//! add to them or override one of the same name. A broken file gets one message naming
//! the file and line, and the lab carries on with the shipped layouts.
//!
//! ```text
//! (root: Row([                      ┌ Arena ──────┬ Neurons ──┐
//!     (Pct(55), Pane(Arena)),       │             │           │
//!     (Fill(1), Col([               │             ├ Fitness ──┤
//!         (Fill(3), Pane(Neurons)), │             │           │
//!         (Fill(2), Pane(Fitness)), └─────────────┴───────────┘
//!     ])),
//! ]))
//! ```

use super::shipped::LAYOUTS;
use ratatui::layout::{Constraint, Direction, Layout, Rect};
use serde::Deserialize;
use std::path::Path;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
pub enum PaneKind {
    Fitness,
    Arena,
    Neurons,
    Tables,
    Runs,
}

impl PaneKind {
    pub fn title(self) -> &'static str {
        match self {
            PaneKind::Fitness => "Fitness",
            PaneKind::Arena => "Arena",
            PaneKind::Neurons => "Neurons",
            PaneKind::Tables => "Tables",
            PaneKind::Runs => "Runs",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
pub enum Size {
    /// Exactly this many cells.
    Len(u16),
    /// This percentage of the parent.
    Pct(u16),
    /// A share of what is left.
    Fill(u16),
    /// At least this many cells.
    Min(u16),
}

#[derive(Clone, Debug, PartialEq, Deserialize)]
pub enum Node {
    Pane(PaneKind),
    /// Children side by side.
    Row(Vec<(Size, Node)>),
    /// Children stacked.
    Col(Vec<(Size, Node)>),
}

#[derive(Clone, Debug, PartialEq, Deserialize)]
struct LayoutFile {
    root: Node,
}

#[derive(Clone, Debug, PartialEq)]
pub struct PaneLayout {
    pub name: String,
    pub root: Node,
}

/// Most panes a layout may hold, and most levels of rows and columns: a screen of 80×24
/// holds a handful of panes; a layout of 50 panes would freeze the layout solver.
pub const MAX_PANES: usize = 12;
pub const MAX_DEPTH: usize = 6;

fn depth(n: &Node) -> usize {
    match n {
        Node::Pane(_) => 0,
        Node::Row(v) | Node::Col(v) => 1 + v.iter().map(|(_, c)| depth(c)).max().unwrap_or(0),
    }
}

impl PaneLayout {
    /// Parses a layout; errors name the line and column, or the limit it breaks.
    pub fn parse(name: &str, text: &str) -> Result<PaneLayout, String> {
        let f: LayoutFile = ron::from_str(text)
            .map_err(|e| format!("line {}, column {}: {}", e.span.start.line, e.span.start.col, e.code))?;
        let l = PaneLayout { name: name.to_string(), root: f.root };
        let n = l.panes().len();
        if n == 0 {
            return Err("no panes".into());
        }
        if n > MAX_PANES {
            return Err(format!("{n} panes; a layout holds at most {MAX_PANES}"));
        }
        if depth(&l.root) > MAX_DEPTH {
            return Err(format!("rows and columns nested {} deep; at most {MAX_DEPTH}", depth(&l.root)));
        }
        Ok(l)
    }

    /// The panes in focus order (depth first).
    pub fn panes(&self) -> Vec<PaneKind> {
        fn walk(n: &Node, out: &mut Vec<PaneKind>) {
            match n {
                Node::Pane(k) => out.push(*k),
                Node::Row(v) | Node::Col(v) => v.iter().for_each(|(_, c)| walk(c, out)),
            }
        }
        let mut out = vec![];
        walk(&self.root, &mut out);
        out
    }

    /// Each pane's rectangle within `area`, in focus order.
    pub fn split(&self, area: Rect) -> Vec<(PaneKind, Rect)> {
        fn walk(n: &Node, area: Rect, out: &mut Vec<(PaneKind, Rect)>) {
            let (dir, kids) = match n {
                Node::Pane(k) => return out.push((*k, area)),
                Node::Row(v) => (Direction::Horizontal, v),
                Node::Col(v) => (Direction::Vertical, v),
            };
            let cs: Vec<Constraint> = kids
                .iter()
                .map(|(s, _)| match *s {
                    Size::Len(n) => Constraint::Length(n),
                    Size::Pct(p) => Constraint::Percentage(p),
                    Size::Fill(f) => Constraint::Fill(f),
                    Size::Min(m) => Constraint::Min(m),
                })
                .collect();
            let rects = Layout::default().direction(dir).constraints(cs).split(area);
            for ((_, c), r) in kids.iter().zip(rects.iter()) {
                walk(c, *r, out);
            }
        }
        let mut out = vec![];
        walk(&self.root, area, &mut out);
        out
    }
}

/// The shipped layouts, then the user's (`dir/*.ron`, sorted by name): a user layout
/// with a shipped name replaces it. Returns the layouts and one message per bad file.
pub fn load_all(user_dir: Option<&Path>) -> (Vec<PaneLayout>, Vec<String>) {
    let mut out: Vec<PaneLayout> =
        LAYOUTS.iter().map(|(n, t)| PaneLayout::parse(n, t).expect("shipped layouts parse (tested)")).collect();
    let mut errors = vec![];
    let Some(dir) = user_dir else { return (out, errors) };
    let Ok(rd) = std::fs::read_dir(dir) else { return (out, errors) };
    let mut files: Vec<_> =
        rd.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.extension().is_some_and(|e| e == "ron")).collect();
    files.sort();
    for p in files {
        let name = p.file_stem().and_then(|s| s.to_str()).unwrap_or("layout").to_string();
        // Through `read_text`: a FIFO or device named *.ron is refused, not read (it would block).
        // Its message names the file already; a parse error gets the file's name here.
        let text = match mimic::io::read_text(&p, "layout") {
            Ok(t) => t,
            Err(e) => {
                errors.push(format!("{e}; using the shipped layouts"));
                continue;
            }
        };
        match PaneLayout::parse(&name, &text) {
            Ok(l) => match out.iter_mut().find(|o| o.name == name) {
                Some(o) => *o = l,
                None => out.push(l),
            },
            Err(e) => errors.push(format!("{}: {e}; using the shipped layouts", p.display())),
        }
    }
    (out, errors)
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn shipped_layouts_parse_and_cover_the_area() {
        let (ls, errs) = load_all(None);
        assert!(errs.is_empty());
        assert_eq!(ls[0].name, "default");
        for l in &ls {
            let rs = l.split(Rect::new(0, 0, 80, 23));
            let cells: u32 = rs.iter().map(|(_, r)| r.area()).sum();
            assert_eq!(cells, 80 * 23, "{}", l.name);
        }
    }
    #[test]
    fn bad_user_layout_is_named_with_its_line_and_others_still_load() {
        let d = tempfile::tempdir().unwrap();
        std::fs::write(d.path().join("broken.ron"), "(root:\n  Row([(Pct(50), Pane(Nope))]))").unwrap();
        std::fs::write(d.path().join("trial.ron"), "(root: Pane(Arena))").unwrap();
        std::fs::write(d.path().join("mine.ron"), "(root: Col([(Fill(1), Pane(Fitness)), (Len(5), Pane(Tables))]))")
            .unwrap();
        let (ls, errs) = load_all(Some(d.path()));
        assert_eq!(errs.len(), 1);
        assert!(errs[0].contains("broken.ron: line 2"), "{}", errs[0]);
        assert_eq!(ls.iter().find(|l| l.name == "trial").unwrap().panes(), vec![PaneKind::Arena]);
        assert!(ls.iter().any(|l| l.name == "mine"));
    }

    /// A FIFO among the user's layouts is named, not read (reading it would block the lab
    /// at start until something writes to it).
    #[test]
    fn a_fifo_among_user_layouts_is_refused_not_read() {
        let d = tempfile::tempdir().unwrap();
        let fifo = d.path().join("pipe.ron");
        assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
        std::fs::write(d.path().join("trial.ron"), "(root: Pane(Arena))").unwrap();
        let (tx, rx) = std::sync::mpsc::channel();
        let dir = d.path().to_path_buf();
        std::thread::spawn(move || tx.send(load_all(Some(&dir))).unwrap());
        let (ls, errs) =
            rx.recv_timeout(std::time::Duration::from_secs(10)).expect("loading layouts blocked on a FIFO");
        assert_eq!(errs.len(), 1, "{errs:?}");
        assert!(errs[0].contains("pipe.ron") && errs[0].contains("not a regular file"), "{}", errs[0]);
        assert_eq!(errs[0].matches("pipe.ron").count(), 1, "the file named once: {}", errs[0]);
        assert!(ls.iter().any(|l| l.name == "trial"));
    }

    /// A layout the screen cannot hold (50 panes in a row, rows nested 8 deep) is refused
    /// at load, with the limit it breaks, instead of freezing the layout solver.
    #[test]
    fn huge_layouts_are_refused_by_their_limit() {
        let row = |n: usize| format!("Row([{}])", vec!["(Fill(1), Pane(Arena))"; n].join(", "));
        let e = PaneLayout::parse("wide", &format!("(root: {})", row(50))).unwrap_err();
        assert!(e.contains("50 panes") && e.contains(&format!("at most {MAX_PANES}")), "{e}");
        assert!(PaneLayout::parse("ok", &format!("(root: {})", row(MAX_PANES))).is_ok());
        let mut deep = "Pane(Arena)".to_string();
        for _ in 0..8 {
            deep = format!("Col([(Fill(1), {deep})])");
        }
        let e = PaneLayout::parse("deep", &format!("(root: {deep})")).unwrap_err();
        assert!(e.contains("nested 8 deep"), "{e}");
    }
}
