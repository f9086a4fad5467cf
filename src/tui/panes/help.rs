//! The `?` overlay: every key, from the one table in `keys.rs`.

use super::menu::centred;
use crate::tui::app::App;
use crate::tui::keys::KEYS;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Widget, Wrap};

pub fn draw(app: &App, area: Rect, buf: &mut Buffer) {
    let t = app.theme;
    let h = (KEYS.len() as u16 + 3).min(area.height);
    let w = 76.min(area.width);
    let r = centred(area, w, h);
    Clear.render(r, buf);
    let wide = w >= 70;
    let lines: Vec<Line> = KEYS
        .iter()
        .map(|(k, what, wher)| {
            let mut v = vec![Span::styled(format!("{k:<15}"), t.title(false)), Span::raw(what.to_string())];
            if wide {
                v.push(Span::styled(format!("  [{wher}]"), t.dim()));
            }
            Line::from(v)
        })
        .collect();
    let block = Block::bordered().title(Line::from(" Keys · Esc or ? closes ").style(t.title(true)));
    Paragraph::new(lines).wrap(Wrap { trim: true }).block(block).render(r, buf);
}
