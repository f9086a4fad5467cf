//! Dialogs drawn over the panes: the menu, forms (selected field REVERSED) and messages.

use crate::tui::app::App;
use crate::tui::dialog::{Ask, Dialog};
use crate::tui::keys::Action as A;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Widget, Wrap};

/// A `w`×`h` rectangle in the middle of `area`.
pub fn centred(area: Rect, w: u16, h: u16) -> Rect {
    let (w, h) = (w.min(area.width), h.min(area.height));
    Rect { x: area.x + (area.width - w) / 2, y: area.y + (area.height - h) / 2, width: w, height: h }
}

pub fn draw(app: &App, d: &Dialog, area: Rect, buf: &mut Buffer) {
    let t = app.theme;
    // The keys as the key map names them (rebound in keys.ron, shown rebound).
    let key_of = |a: A| app.keys.name(a);
    let (title, lines, foot): (String, Vec<Line>, String) = match d {
        Dialog::Menu(m) => (
            "Menu".into(),
            m.items
                .iter()
                .enumerate()
                .map(|(i, (s, _))| {
                    let st = if i == m.sel { t.selected() } else { Default::default() };
                    Line::from(Span::styled(format!(" {s} "), st))
                })
                .collect(),
            format!(
                "{}{} choose · {} · {}",
                key_of(A::MenuPrev),
                key_of(A::MenuNext),
                key_of(A::DialogOk),
                key_of(A::Close)
            ),
        ),
        Dialog::Form(f) => {
            let mut v: Vec<Line> = f
                .fields
                .iter()
                .enumerate()
                .map(|(i, fl)| {
                    let st = if i == f.sel { t.selected() } else { Default::default() };
                    Line::from(vec![Span::raw(format!(" {:<22}", fl.label())), Span::styled(fl.shown(), st)])
                })
                .collect();
            if let Some(e) = &f.error {
                v.push(Line::from(""));
                v.push(Line::from(Span::styled(format!(" {e}"), t.warn())));
            }
            let foot = format!(
                "{}{} field · {}{} change · digits · {} go · {}",
                key_of(A::FieldPrev),
                key_of(A::FieldNext),
                key_of(A::ChoicePrev),
                key_of(A::ChoiceNext),
                key_of(A::DialogOk),
                key_of(A::Close)
            );
            (f.title.clone(), v, foot)
        }
        // Every problem on its own line, wrapped, none cut off.
        Dialog::Message(m) => ("Note".into(), m.lines().map(Line::from).collect(), "any key closes".into()),
        Dialog::Ask(Ask::Quit(runs)) => {
            let n = runs.len();
            let (them, each) = if n == 1 { ("it", "it") } else { ("them", "each") };
            let mut v = vec![Line::from(if n == 1 {
                format!(" {} is still evolving.", runs[0])
            } else {
                format!(" {n} runs started here are still evolving:")
            })];
            if n > 1 {
                let shown = runs.iter().take(3).map(String::as_str).collect::<Vec<_>>().join(", ");
                let more = if n > 3 { format!(", +{}", n - 3) } else { String::new() };
                v.push(Line::from(format!("   {shown}{more}")));
            }
            if let Some(j) = &app.job {
                v.push(Line::from(format!(" and {}: in the background with them on d, lost on s", j.name)));
            }
            v.push(Line::from(""));
            let key = |k: &str, what: String| {
                Line::from(vec![Span::styled(format!(" {k:<4}"), t.title(false)), Span::raw(what)])
            };
            let (s, d, esc) = (key_of(A::QuitStop), key_of(A::QuitDetach), key_of(A::Close));
            v.push(key(&s, format!("stop {them} at the next checkpoint and quit")));
            v.push(key(&d, format!("detach: {each} goes on in the background")));
            v.push(Line::from(format!("      (as mimic evolve --resume; the next lab lists {them})")));
            v.push(key(&esc, "stay in the lab".into()));
            ("Quit the lab?".into(), v, format!("{s} stop · {d} detach · {esc} stay"))
        }
        Dialog::Ask(Ask::QuitBattery(name)) => (
            "Quit the lab?".into(),
            vec![
                Line::from(format!(" {name} is still running.")),
                Line::from(""),
                Line::from(format!(" {}  finish it in the background: the next lab", key_of(A::QuitDetach))),
                Line::from("    shows its table (started again from rep 1)"),
                Line::from(format!(" {}  quit anyway: its work is lost", key_of(A::AskYes))),
                Line::from(format!(" {}  stay", key_of(A::AskNo))),
            ],
            format!(
                "{} background · {} quit · {} or {} stay",
                key_of(A::QuitDetach),
                key_of(A::AskYes),
                key_of(A::AskNo),
                key_of(A::Close)
            ),
        ),
        Dialog::Ask(Ask::CancelJob(name)) => (
            "Cancel?".into(),
            vec![
                Line::from(format!(" Cancel the running battery, {name}?")),
                Line::from(""),
                Line::from(format!(" {}  cancel it · {}  let it go on", key_of(A::AskYes), key_of(A::AskNo))),
            ],
            format!("{} yes · {} or {} no", key_of(A::AskYes), key_of(A::AskNo), key_of(A::Close)),
        ),
        Dialog::Ask(Ask::StopRun { label, pid, command, .. }) => (
            "Stop this run?".into(),
            vec![
                Line::from(format!(" Stop {label}?")),
                Line::from(format!(" pid {pid}: {}", super::truncate(command, 50))),
                Line::from(" SIGTERM: it finishes this generation, checkpoints and exits;"),
                Line::from(format!(" {} resumes it later.", key_of(A::Resume))),
                Line::from(""),
                Line::from(format!(" {}  stop it · {}  let it go on", key_of(A::AskYes), key_of(A::AskNo))),
            ],
            format!("{} yes · {} or {} no", key_of(A::AskYes), key_of(A::AskNo), key_of(A::Close)),
        ),
    };
    let wide = if matches!(d, Dialog::Message(_)) { 76 } else { 64 };
    let w = wide.min(area.width);
    let inner = w.saturating_sub(2).max(1) as usize;
    let rows: usize = lines.iter().map(|l| l.width().max(1).div_ceil(inner)).sum();
    let h = (rows as u16).saturating_add(2).min(area.height);
    let r = centred(area, w, h);
    // A Note taller than the screen scrolls (↑↓), and its foot says which rows show.
    let visible = h.saturating_sub(2) as usize;
    let (scroll, foot) = if matches!(d, Dialog::Message(_)) && rows > visible {
        app.note.max.set(rows - visible);
        let top = app.note.at.min(rows - visible);
        let keys = format!("{}{}", key_of(A::NoteUp), key_of(A::NoteDown));
        (top, format!("rows {}-{} of {rows} · {keys} scroll · any other key closes", top + 1, top + visible))
    } else {
        (0, foot)
    };
    Clear.render(r, buf);
    let block = Block::bordered()
        .title(Line::from(format!(" {title} ")).style(t.title(true)))
        .title_bottom(Line::from(Span::styled(format!(" {foot} "), t.dim())));
    Paragraph::new(lines).wrap(Wrap { trim: false }).scroll((scroll as u16, 0)).block(block).render(r, buf);
}
