//! The whole screen: the layout's panes, the status line, then the tables pop-up, any
//! dialog or the help overlay; below the minimum size a centred "enlarge" message
//! instead. Under `--ascii` every cell is then made plain ASCII (box lines, arrows,
//! blocks, `·`, `×`…), so nothing outside ASCII reaches the terminal.

use super::app::App;
use super::layout::PaneKind;
use super::panes;
use ratatui::buffer::Buffer;
use ratatui::layout::{Alignment, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Clear, Paragraph, Widget};

/// Smallest usable terminal.
pub const MIN_W: u16 = 60;
pub const MIN_H: u16 = 16;

/// Where the tables pop-up is drawn over the panes.
pub fn popup_area(main: Rect) -> Rect {
    let w = main.width.saturating_sub(4).clamp(1, 110);
    let h = main.height.saturating_sub(2).max(1);
    panes::menu::centred(main, w, h)
}

pub fn draw(app: &App, area: Rect, buf: &mut Buffer) {
    app.screen.set(area);
    draw_all(app, area, buf);
    if app.ascii {
        asciify(buf);
    }
}

fn draw_all(app: &App, area: Rect, buf: &mut Buffer) {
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
    let focus = app.layouts.focus.min(app.current_layout().panes().len() - 1);
    for (i, (kind, r)) in app.current_layout().split(main).into_iter().enumerate() {
        panes::draw(kind, app, &view, r, buf, i == focus && !app.tables.popup);
    }
    panes::status::draw(app, status, buf);
    if app.tables.popup {
        let r = popup_area(main);
        Clear.render(r, buf);
        panes::draw(PaneKind::Tables, app, &view, r, buf, true);
        let tip = " Esc or T closes ";
        let x = r.right().saturating_sub(tip.len() as u16 + 2);
        buf.set_string(x, r.bottom() - 1, tip, app.theme.dim());
    }
    if let Some(d) = &app.dialog {
        panes::menu::draw(app, d, main, buf);
    }
    if app.help {
        panes::help::draw(app, main, buf);
    }
}

/// The ASCII stand-in of one character the lab draws.
pub fn ascii_char(c: char) -> char {
    match c {
        c if c.is_ascii() => c,
        '─' | '━' | '═' | '╌' | '┄' | '—' | '–' | '−' => '-',
        '│' | '┃' | '║' | '╎' | '┆' => '|',
        '┌' | '┐' | '└' | '┘' | '├' | '┤' | '┬' | '┴' | '┼' | '╭' | '╮' | '╯' | '╰' | '╔' | '╗' | '╚' | '╝' => {
            '+'
        }
        '·' | '•' | '⋅' => '.',
        '×' => 'x',
        '←' => '<',
        '→' | '▶' | '▸' => '>',
        '↑' | '▲' | '▴' => '^',
        '↓' | '▼' | '▾' => 'v',
        '↗' | '↙' => '/',
        '↖' | '↘' => '\\',
        '☼' | '♪' => '*',
        '○' | '◌' => 'o',
        '…' | '≈' => '~',
        '±' => '+',
        '⏸' => '|',
        'σ' => 's',
        'β' => 'b',
        '▁' | '▂' => '.',
        '▃' | '▄' => '-',
        '▅' | '▆' => '=',
        '▇' | '█' | '▀' | '▌' | '▐' => '#',
        '\u{2800}' => ' ',
        '\u{2801}'..='\u{28ff}' => '*',
        _ => '?',
    }
}

/// Replaces every cell that is not ASCII by its stand-in.
pub fn asciify(buf: &mut Buffer) {
    let area = buf.area;
    for y in area.top()..area.bottom() {
        for x in area.left()..area.right() {
            let cell = &mut buf[(x, y)];
            let sym = cell.symbol();
            if !sym.is_ascii() {
                let s: String = sym.chars().map(ascii_char).take(1).collect();
                cell.set_symbol(if s.is_empty() { " " } else { &s });
            }
        }
    }
}
