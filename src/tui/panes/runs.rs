//! Runs: one row per run the lab knows — its own evolutions and attached ones — with the
//! columns of `mimic status` (name under the attached root, phase, generation/target, best
//! so far, mean, recent s/gen, ETA, state). The rows are `evolve::status`'s, sent by the
//! watcher; a run the watcher has not looked at yet gets the same row from its curve.
//! Sorted by one column (`<` `>`), filtered by a substring of the name (`/`); the selected
//! row (▶, reversed) is the run the Fitness pane highlights, and each name is drawn in
//! its curve's colour, so the pane is also the chart's legend.
//!
//! ```text
//! ┌ Runs  3/3 · sort name ─────────────────────────────────────┐
//! │  name▾          ph     gen  best  mean s/gen    ETA state   │
//! │▶ phase1/run-00   1  60/100 0.661 0.336  1.00  0m40s running │
//! │  phase1/run-01   1 100/100 0.800 0.500  1.00  0m00s done    │
//! └─────────────────────────────────────────────────────────────┘
//! ```

use super::frame;
use crate::tui::app::{row, App, View};
use crate::tui::keys::Action;
use crate::tui::views::runs::{order, RunSort};
use mimic::evolve::status::{RunStatus, State};
use ratatui::buffer::Buffer;
use ratatui::layout::{Alignment, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

/// A row's state as the pane and the Fitness title write it, in at most `w` columns: its
/// symbol (ASCII with `--ascii`), its name, and what else fits of its detail — a stalled
/// run's last write (`‖ stalled · last write 4m12s ago`, else `‖ stalled 4m12s`), how to
/// resume a killed or stopped one (`R: resume`), an error's reason.
pub fn state_text(r: &RunStatus, ascii: bool, resume_key: &str, w: usize) -> String {
    let s = &r.state;
    let head = format!("{} {}", s.symbol(ascii), s.name());
    let ago = r.last_write_seconds().map(mimic::evolve::run::human_duration);
    let forms: Vec<String> = match s {
        State::Stalled => match &ago {
            Some(a) => vec![format!("{head} · last write {a} ago"), format!("{head} {a}")],
            None => vec![],
        },
        State::Killed | State::Stopped => vec![format!("{head} · {resume_key}: resume")],
        State::Error(e) => vec![format!("{head}: {e}")],
        _ => vec![],
    };
    match forms.iter().find(|f| f.chars().count() <= w) {
        Some(f) => f.clone(),
        None if head.chars().count() <= w && !matches!(s, State::Error(_)) => head,
        // An error's reason is cut, never dropped: it is the one thing to read.
        None => super::truncate(forms.first().unwrap_or(&head), w),
    }
}

/// The selected run's state in words for the pane's foot: `‖ last write 4m12s ago · x
/// stops`, `✗ killed · R resumes`, `✓ finished 2026-12-23 18:40`.
fn selected_detail(r: &RunStatus, ascii: bool, resume_key: &str, stop_key: &str) -> Option<String> {
    let sym = r.state.symbol(ascii);
    match &r.state {
        State::Stalled => r.detail().map(|d| format!("{sym} {d} · {stop_key} stops")),
        State::Killed | State::Stopped => Some(format!("{sym} {} · {resume_key} resumes", r.state.name())),
        State::Done => r.detail().map(|d| format!("{sym} {d}")),
        _ => None,
    }
}

/// The optional columns, in screen order: (header, sort column it shows, right-aligned).
const COLS: [(&str, Option<RunSort>); 6] = [
    ("ph", None),
    ("gen", Some(RunSort::Generation)),
    ("best", Some(RunSort::Best)),
    ("mean", None),
    ("s/gen", None),
    ("ETA", Some(RunSort::Eta)),
];
/// The columns kept before a name is shortened below its comfortable width, in the order
/// they are kept when not all fit (the monitor layout's half of 80 columns): generation,
/// best, ETA, then s/gen (with the state, always there); then phase and mean if room is
/// left. Drawn in column order whatever this order.
const KEEP: [usize; 4] = [1, 2, 5, 4];
const SPARE: [usize; 2] = [0, 3];
/// A name is cut (in the middle) to no fewer than this before a kept column goes.
const NAME_HARD_MIN: usize = 8;
const NAME_MIN: usize = 12;
const STATE_MIN: usize = 9;

/// A run's name in its short form: `phaseN/` written `pN/`.
fn short(name: &str) -> String {
    name.replace("phase1/", "p1/").replace("phase2/", "p2/")
}

fn short_len(name: &str) -> usize {
    short(name).chars().count()
}

/// A run's name in `w` columns: whole if it fits, else its short form, else that cut in
/// the middle (`phase1-s…d7-g100`): its start and its end (what tells the runs of a
/// replication apart) both stay.
fn fit_name(name: &str, w: usize) -> String {
    if name.chars().count() <= w {
        return name.to_string();
    }
    super::truncate_middle(&short(name), w)
}

/// The first row of the list shown when the pane's body holds `body` rows: the
/// selected row stays in view.
fn first_shown(at: Option<usize>, body: usize) -> usize {
    at.map_or(0, |p| (p + 1).saturating_sub(body))
}

/// The place in `shown` (the listed runs, in order) of the row drawn at screen row `y`
/// of a Runs pane drawn in `area`, with `sel` selected; `None` for the header, the border
/// or below the last row.
pub fn row_at(shown: &[usize], sel: usize, area: Rect, y: u16) -> Option<usize> {
    let (top, bottom) = (area.y + 2, area.bottom().saturating_sub(1));
    if y < top || y >= bottom {
        return None;
    }
    let body = bottom.saturating_sub(top) as usize;
    let k = first_shown(shown.iter().position(|&i| i == sel), body) + (y - top) as usize;
    (k < shown.len()).then_some(k)
}

pub fn draw(app: &App, view: &View, area: Rect, buf: &mut Buffer, focused: bool) {
    let t = app.theme;
    let v = &app.runs_view;
    let shown = order(view.runs, v);
    let mut extra = format!("{}/{} · sort {}", shown.len(), view.runs.len(), v.sort.name());
    if v.typing || !v.filter.is_empty() {
        extra.push_str(&format!(" · /{}{}", v.filter, if v.typing { "_" } else { "" }));
    }
    let mut block = frame(app, "Runs", extra, area, focused);
    let inner = block.inner(area);
    // Rows out of view are counted on the bottom border: `↑3 · +7 more ↓`.
    let body = (inner.height as usize).saturating_sub(1);
    let skip = first_shown(shown.iter().position(|&i| i == app.runs_view.sel), body);
    let below = shown.len().saturating_sub(skip + body);
    let (up, down) = if app.ascii { ("^", "v") } else { ("↑", "↓") };
    let mut marks = vec![];
    if skip > 0 {
        marks.push(format!("{up}{skip}"));
    }
    if below > 0 {
        marks.push(format!("+{below} more {down}"));
    }
    if !marks.is_empty() && body > 0 {
        block = block.title_bottom(Line::from(format!(" {} ", marks.join(" · "))).right_aligned());
    }
    // What the selected run's state says beyond its name, on the bottom-left border, where
    // a narrow table has no room for it.
    if let Some(d) = view.runs.get(app.runs_view.sel).filter(|_| shown.contains(&app.runs_view.sel)).and_then(|r| {
        selected_detail(&row(r), app.ascii, &app.keys.name(Action::Resume), &app.keys.name(Action::StopRun))
    }) {
        let marked = if marks.is_empty() { 0 } else { marks.join(" · ").chars().count() + 2 };
        let room = (area.width as usize).saturating_sub(marked + 5);
        // The key hint goes first when room is short.
        let d = if d.chars().count() > room { d.split(" · ").next().unwrap_or(&d).to_string() } else { d };
        block = block.title_bottom(Line::from(format!(" {} ", super::truncate(&d, room))).left_aligned());
    }
    block.render(area, buf);
    if inner.height == 0 || inner.width < 20 {
        return;
    }
    if shown.is_empty() {
        let msg = if view.runs.is_empty() {
            let k = |a| app.keys.name(a);
            format!("no runs yet · {}: new run · {}: attach a run dir", k(Action::NewRun), k(Action::Attach))
        } else {
            let clears = if v.typing { "Esc".to_string() } else { app.keys.name(Action::Close) };
            format!("no run's name contains {:?} · {clears} clears", v.filter)
        };
        let r = Rect { y: inner.y + inner.height.saturating_sub(1) / 2, height: 1, ..inner };
        Paragraph::new(Line::from(msg).style(t.dim())).alignment(Alignment::Center).render(r, buf);
        return;
    }
    let rows: Vec<RunStatus> = shown.iter().map(|&i| row(&view.runs[i])).collect();
    let mut texts: Vec<[String; 6]> = rows.iter().map(|s| s.cells(3)).collect();
    let sort_mark = if app.ascii { "*" } else { "▾" };
    let mut heads: [&str; 6] = COLS.map(|c| c.0);
    let head = |h: &str, c: Option<RunSort>| {
        if c == Some(v.sort) {
            format!("{h}{sort_mark}")
        } else {
            h.to_string()
        }
    };
    let widths_of = |texts: &[[String; 6]], heads: &[&str; 6]| -> Vec<usize> {
        (0..COLS.len())
            .map(|c| {
                let h = head(heads[c], COLS[c].1).chars().count();
                texts.iter().map(|x| x[c].chars().count()).max().unwrap_or(0).max(h)
            })
            .collect()
    };
    let mut widths = widths_of(&texts, &heads);
    // Too narrow for the kept columns beside a name cut to its least: their compact forms
    // (the generation without its target, `s/g`), rather than losing one.
    let kept: usize = KEEP.iter().map(|&c| widths[c] + 1).sum();
    if 2 + NAME_HARD_MIN + 1 + STATE_MIN + kept >= inner.width as usize {
        for (x, r) in texts.iter_mut().zip(&rows) {
            x[1] = r.record.generation.to_string();
        }
        heads[4] = "s/g";
        widths = widths_of(&texts, &heads);
    }
    let name_head = head("name", Some(RunSort::Name));
    let state_head = head("state", Some(RunSort::State));
    let name_full = rows.iter().map(|r| r.run.chars().count()).max().unwrap_or(0).max(name_head.chars().count());
    // At least the short form of every name (`p1/run-03`), up to NAME_MIN, before any
    // optional column.
    let short = rows.iter().map(|r| short_len(&r.run)).max().unwrap_or(0);
    let name_min = name_full.min(short.clamp(4, NAME_MIN));
    let name_hard = name_min.min(NAME_HARD_MIN);
    let avail = inner.width as usize;
    // The marker column, the name at its hardest cut, and the state; then the kept
    // columns that fit, the name's comfortable width, and the spare columns.
    let mut used = 2 + name_hard + 1 + STATE_MIN;
    let mut keep = [false; 6];
    for c in KEEP {
        if used + widths[c] < avail {
            keep[c] = true;
            used += widths[c] + 1;
        }
    }
    // The state's short forms (`‖ stalled 4m12s`) before the name grows.
    let resume_key = app.keys.name(Action::Resume);
    let state_pref = rows.iter().map(|r| state_text(r, app.ascii, &resume_key, 16).chars().count()).max().unwrap_or(0);
    let state_extra = state_pref.saturating_sub(STATE_MIN).min(avail.saturating_sub(used + 1));
    used += state_extra;
    let grow = (name_min - name_hard).min(avail.saturating_sub(used + 1));
    used += grow;
    for c in SPARE {
        if used + widths[c] < avail {
            keep[c] = true;
            used += widths[c] + 1;
        }
    }
    let name_now = name_hard + grow;
    let name_w = name_now + (name_full - name_now).min(avail.saturating_sub(used));
    let state_w = avail.saturating_sub(used - name_now + name_w - STATE_MIN - state_extra);
    let mut lines = vec![];
    let mut h = format!("  {:<name_w$} ", super::truncate(&name_head, name_w));
    for c in 0..COLS.len() {
        if keep[c] {
            h.push_str(&format!("{:>w$} ", head(heads[c], COLS[c].1), w = widths[c]));
        }
    }
    h.push_str(&state_head);
    lines.push(Line::from(Span::styled(h, t.title(false))));
    let at = shown.iter().position(|&i| i == app.runs_view.sel);
    for (k, (&i, (r, x))) in shown.iter().zip(rows.iter().zip(&texts)).enumerate().skip(skip).take(body) {
        let sel = at == Some(k);
        let mark = match (sel, app.ascii) {
            (true, false) => "▶ ",
            (true, true) => "> ",
            _ => "  ",
        };
        let base = if sel { t.selected() } else { Style::default() };
        let name = format!("{:<name_w$} ", fit_name(&r.run, name_w));
        let mut spans = vec![
            Span::styled(mark, base.add_modifier(Modifier::BOLD)),
            Span::styled(name, base.patch(Style::default().fg(t.run(i).0))),
        ];
        let mut nums = String::new();
        for c in 0..COLS.len() {
            if keep[c] {
                nums.push_str(&format!("{:>w$} ", x[c], w = widths[c]));
            }
        }
        spans.push(Span::styled(nums, base));
        let st = state_text(r, app.ascii, &resume_key, state_w);
        spans.push(Span::styled(format!("{st:<state_w$}"), base.patch(t.state(&r.state))));
        lines.push(Line::from(spans));
    }
    Paragraph::new(lines).render(inner, buf);
}
