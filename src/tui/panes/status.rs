//! The status line: the trial shown, the evolution running (generation, ETA), a
//! battery's progress, FROZEN, and key hints — the focused pane's own keys first, then
//! the global ones, dropped from the right when narrow; a notice (the answer to the last
//! key) is kept whole if the line can hold it.

use crate::tui::app::{App, RunState};
use crate::tui::keys::{pane_hints, HINTS};
use crate::tui::stepper::SPEEDS;
use mimic::evolve::run::human_duration;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

pub fn draw(app: &App, area: Rect, buf: &mut Buffer) {
    let t = app.theme;
    let s = &app.stepper;
    let mut parts: Vec<Span> = vec![];
    if app.frozen.is_some() {
        parts.push(Span::styled(format!(" FROZEN ({}) ", app.keys.name(crate::tui::keys::Action::Freeze)), t.tone()));
    }
    // A layout without Arena and Neurons holds the trial where it is.
    let hidden = s.playing && !app.trial_shown();
    let play = if hidden {
        "hidden"
    } else if s.playing {
        "▶"
    } else {
        "⏸"
    };
    let play = if app.ascii && !hidden {
        if s.playing {
            ">"
        } else {
            "||"
        }
    } else {
        play
    };
    let named = app.genomes.get(s.spec.genome);
    let g = named.map_or("?", |g| g.name.as_str());
    let g = g.strip_prefix("shipped/").unwrap_or(g);
    // What its decision table says it learnt (a shipped battery agent).
    let verdict = named.and_then(|n| n.verdict.as_deref()).map(|v| format!("({v}) "));
    // A long name keeps its end (the agent's number) when shortened; a wide line has
    // room for the whole of a shipped name (`7021-controls/agent-3`).
    let name_room = if area.width >= 100 { 24 } else { 16 };
    parts.push(Span::raw(format!(
        " {play} {} s{} {}/{} ×{} ",
        super::truncate_middle(g, name_room),
        s.spec.seed,
        s.shown().step,
        s.info.max_steps,
        SPEEDS[s.speed]
    )));
    let running: Vec<_> = app.runs.iter().filter(|r| r.state == RunState::Running).collect();
    if let Some(r) = running.first() {
        let g = r.rows.last().map_or(0, |l| l.generation + 1);
        let eta = r.eta_seconds.map_or(String::new(), |e| format!(" ETA {}", human_duration(e)));
        let more = if running.len() > 1 { format!(" +{}", running.len() - 1) } else { String::new() };
        let label = super::truncate(&r.label, 16);
        parts.push(Span::styled(format!("│ evo {label} {g}/{}{eta}{more} ", r.generations), t.warn()));
    } else if !app.runs.is_empty() {
        parts.push(Span::raw(format!("│ {} run(s) ", app.runs.len())));
    }
    if let Some(j) = &app.job {
        let eta = j.eta_seconds().map_or(String::new(), |e| format!(" ETA {}", human_duration(e)));
        parts.push(Span::styled(format!("│ {} {:.0}%{eta} ", j.name, 100.0 * j.ratio()), t.warn()));
    }
    // A notice too long for what is left takes the room of the runs and the battery,
    // then of the trial (FROZEN stays): it is the answer to the key just pressed.
    let fixed = app.frozen.is_some() as usize;
    if let Some(n) = &app.notice {
        while parts.len() > fixed {
            let used: usize = parts.iter().map(|p| p.width()).sum();
            if n.chars().count() + 2 <= (area.width as usize).saturating_sub(used) {
                break;
            }
            parts.pop();
        }
    }
    // The genome's verdict goes after the trial when it leaves room for "│ ?:help" (and a
    // notice): the first thing to drop at a narrow width.
    if let Some(v) = verdict {
        let used: usize = parts.iter().map(|p| p.width()).sum();
        let need = app.notice.as_ref().map_or(9, |n| n.chars().count() + 2);
        let at = fixed + 1;
        if used + v.chars().count() + need <= area.width as usize && parts.len() >= at {
            parts.insert(at, Span::styled(v, t.dim()));
        }
    }
    let used: usize = parts.iter().map(|p| p.width()).sum();
    let room = (area.width as usize).saturating_sub(used);
    match &app.notice {
        Some(n) => {
            parts.push(Span::styled(format!("│ {}", super::truncate_middle(n, room.saturating_sub(2))), t.warn()))
        }
        None => {
            let mut hints = format!("│ {}:help", app.keys.hint_keys(&HINTS[0]));
            let pane = if app.tables.popup { crate::tui::layout::PaneKind::Tables } else { app.focused() };
            let own = pane_hints(pane);
            let head = format!(" {}:", pane.title());
            if hints.chars().count() + head.chars().count() <= room {
                hints.push_str(&head);
            }
            for h in own {
                let h = format!(" {} {}", app.keys.hint_keys(h), h.2);
                if hints.chars().count() + h.chars().count() > room {
                    break;
                }
                hints.push_str(&h);
            }
            // Then the global keys, after a bar, if any of them fits.
            let mut globals = String::new();
            for h in HINTS.iter().skip(1) {
                let h = format!(" {}:{}", app.keys.hint_keys(h), h.2);
                if hints.chars().count() + 2 + globals.chars().count() + h.chars().count() > room {
                    break;
                }
                globals.push_str(&h);
            }
            if !globals.is_empty() {
                hints.push_str(" │");
                hints.push_str(&globals);
            }
            parts.push(Span::styled(hints, t.dim()));
        }
    }
    Line::from(parts).render(area, buf);
}
