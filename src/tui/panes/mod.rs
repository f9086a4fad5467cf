//! One file per pane; each draws from the app's `View` (live or frozen) into a rect.

pub mod arena;
pub mod fitness;
pub mod help;
pub mod menu;
pub mod neurons;
pub mod runs;
pub mod status;
pub mod table;

use super::app::{App, View};
use super::layout::PaneKind;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Block;

pub fn draw(kind: PaneKind, app: &App, view: &View, area: Rect, buf: &mut Buffer, focused: bool) {
    match kind {
        PaneKind::Fitness => fitness::draw(app, view, area, buf, focused),
        PaneKind::Arena => arena::draw(app, view, area, buf, focused),
        PaneKind::Neurons => neurons::draw(app, view, area, buf, focused),
        PaneKind::Tables => table::draw(app, view, area, buf, focused),
        PaneKind::Runs => runs::draw(app, view, area, buf, focused),
    }
}

/// A pane's frame: the title shows focus with REVERSED (not colour alone); `extra` is
/// appended when it fits.
pub fn frame<'a>(app: &App, title: &str, extra: String, area: Rect, focused: bool) -> Block<'a> {
    let t = app.theme;
    let mut spans = vec![Span::styled(format!(" {title} "), t.title(focused))];
    let room = area.width.saturating_sub(title.len() as u16 + 6) as usize;
    if !extra.is_empty() && room > 4 {
        spans.push(Span::raw(format!(" {}", truncate(&extra, room))));
    }
    Block::bordered().border_style(t.border(focused)).title(Line::from(spans))
}

/// Cuts `s` to `n` characters, marking the cut with `…` (`~` in ASCII-safe text).
pub fn truncate(s: &str, n: usize) -> String {
    if s.chars().count() <= n {
        s.to_string()
    } else {
        let mut o: String = s.chars().take(n.saturating_sub(1)).collect();
        o.push('…');
        o
    }
}

/// Cuts `s` to `n` characters in the middle, so that both its start (what happened) and
/// its end (the run's name, the number) stay: `evolving in /home/…/phase1-seed1-g200`.
pub fn truncate_middle(s: &str, n: usize) -> String {
    let len = s.chars().count();
    if len <= n || n < 8 {
        return truncate(s, n);
    }
    let head = (n - 1) / 2;
    let tail = n - 1 - head;
    let mut o: String = s.chars().take(head).collect();
    o.push('…');
    o.extend(s.chars().skip(len - tail));
    o
}
