//! The whole screen: the layout's panes, the status line, then any dialog or the help
//! overlay; below the minimum size a centred "enlarge" message instead.

use super::app::App;
use super::panes;
use ratatui::buffer::Buffer;
use ratatui::layout::{Alignment, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget};

/// Smallest usable terminal.
pub const MIN_W: u16 = 60;
pub const MIN_H: u16 = 16;

pub fn draw(app: &App, area: Rect, buf: &mut Buffer) {
    if area.width < MIN_W || area.height < MIN_H {
        let msg = vec![
            Line::from(format!("enlarge the terminal to at least {MIN_W}×{MIN_H}")),
            Line::from(format!("(now {}×{}) · q quits", area.width, area.height)),
        ];
        let y = area.y + area.height.saturating_sub(2) / 2;
        Paragraph::new(msg).alignment(Alignment::Center).render(Rect { y, height: 2.min(area.height), ..area }, buf);
        return;
    }
    let main = Rect { height: area.height - 1, ..area };
    let status = Rect { y: area.y + area.height - 1, height: 1, ..area };
    let view = app.view();
    let focus = app.focus.min(app.current_layout().panes().len() - 1);
    for (i, (kind, r)) in app.current_layout().split(main).into_iter().enumerate() {
        panes::draw(kind, app, &view, r, buf, i == focus);
    }
    panes::status::draw(app, status, buf);
    if let Some(d) = &app.dialog {
        panes::menu::draw(app, d, main, buf);
    }
    if app.help {
        panes::help::draw(app, main, buf);
    }
}
