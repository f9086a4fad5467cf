//! The `?` overlay: every row of the key map (`keys::ROWS`), each with the keys bound
//! now; in two columns (and without the "where" column) when one does not fit.

use super::menu::centred;
use crate::tui::app::App;
use crate::tui::keys::{Action, ROWS};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Widget};

/// The help's rows: (keys, what they do, where), from the app's key map.
pub fn rows(app: &App) -> Vec<(String, &'static str, &'static str)> {
    ROWS.iter().map(|(acts, what, wher)| (app.keys.row_keys(acts), *what, *wher)).collect()
}

pub fn draw(app: &App, area: Rect, buf: &mut Buffer) {
    let t = app.theme;
    let keys = rows(app);
    let one = keys.len() as u16 + 2 <= area.height;
    let rows = if one { keys.len() } else { keys.len().div_ceil(2) };
    let w = if one { 70 } else { 78 }.min(area.width);
    let r = centred(area, w, rows as u16 + 2);
    Clear.render(r, buf);
    // A key list longer than its 10 columns takes from its description's.
    let entry = |k: &str, what: &str, col: usize| -> Vec<Span<'static>> {
        let room = col.saturating_sub(k.chars().count().max(10) + 2);
        let what = super::truncate(what, room);
        vec![Span::styled(format!("{k:<10} "), t.title(false)), Span::raw(format!("{what:<room$} "))]
    };
    let lines: Vec<Line> = (0..rows)
        .map(|i| {
            if one {
                let (k, what, wher) = &keys[i];
                let mut v = entry(k, what, 40);
                v.push(Span::styled(format!(" {wher}"), t.dim()));
                Line::from(v)
            } else {
                let col = (w as usize - 2) / 2;
                let mut v = entry(&keys[i].0, keys[i].1, col);
                if let Some((k, what, _)) = keys.get(i + rows) {
                    v.extend(entry(k, what, col));
                }
                Line::from(v)
            }
        })
        .collect();
    let closes = format!(" Keys · {} or {} closes ", app.keys.name(Action::Close), app.keys.name(Action::Help));
    // What "best" means wherever it is shown (Runs, Fitness, status): one meaning.
    let best = " best: a run's best fitness so far, in every pane ";
    let block =
        Block::bordered().title(Line::from(closes).style(t.title(true))).title_bottom(Line::from(best).style(t.dim()));
    Paragraph::new(lines).block(block).render(r, buf);
}
