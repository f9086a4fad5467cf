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
use crate::evolve::status::{RunStatus, State};
use crate::tui::app::{row, App, RunCurve, RunSort, RunsView, View};
use crate::tui::keys::Action;
use ratatui::buffer::Buffer;
use ratatui::layout::{Alignment, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};
use std::cmp::Ordering;

fn state_rank(s: &State) -> u8 {
    match s {
        State::Running => 0,
        State::Queued => 1,
        State::Stopped => 2,
        State::Error(_) => 3,
        State::Done => 4,
    }
}

/// `None` after every number, whichever way the numbers go.
fn some_first(a: Option<f64>, b: Option<f64>, desc: bool) -> Ordering {
    match (a, b) {
        (Some(x), Some(y)) if desc => y.total_cmp(&x),
        (Some(x), Some(y)) => x.total_cmp(&y),
        (Some(_), None) => Ordering::Less,
        (None, Some(_)) => Ordering::Greater,
        (None, None) => Ordering::Equal,
    }
}

/// The runs listed, as indices into `runs`: those whose name contains the filter (any
/// case), sorted by the chosen column — name A→Z, state (running, queued, stopped, error,
/// done), best and generation highest first, ETA soonest first — then by name.
pub fn order(runs: &[RunCurve], v: &RunsView) -> Vec<usize> {
    let rows: Vec<RunStatus> = runs.iter().map(row).collect();
    let needle = v.filter.to_lowercase();
    let mut idx: Vec<usize> = (0..runs.len()).filter(|&i| rows[i].run.to_lowercase().contains(&needle)).collect();
    idx.sort_by(|&a, &b| {
        let (x, y) = (&rows[a], &rows[b]);
        let first = match v.sort {
            RunSort::Name => Ordering::Equal,
            RunSort::State => state_rank(&x.state).cmp(&state_rank(&y.state)),
            RunSort::Best => some_first(x.record.best, y.record.best, true),
            RunSort::Generation => y.record.generation.cmp(&x.record.generation),
            RunSort::Eta => some_first(x.eta_seconds, y.eta_seconds, false),
        };
        first.then_with(|| x.run.cmp(&y.run)).then(a.cmp(&b))
    });
    idx
}

/// A state as the pane and the Fitness title write it.
pub fn state_text(s: &State) -> String {
    match s {
        State::Error(e) => format!("error: {e}"),
        s => s.name().to_string(),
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
/// Which optional columns stay when the pane is narrow, most wanted first.
const KEEP: [usize; 6] = [1, 2, 5, 0, 3, 4];
const NAME_MIN: usize = 12;
const STATE_MIN: usize = 7;

/// A run's name in `w` columns: whole if it fits, else with `phaseN/` written `pN/`, else
/// its end (`…run-03`): the end is what tells the runs of a replication apart.
fn short(name: &str) -> String {
    name.replace("phase1/", "p1/").replace("phase2/", "p2/")
}

fn short_len(name: &str) -> usize {
    short(name).chars().count()
}

fn fit_name(name: &str, w: usize) -> String {
    if name.chars().count() <= w {
        return name.to_string();
    }
    let short = short(name);
    let n = short.chars().count();
    if n <= w {
        return short;
    }
    let tail: String = short.chars().skip(n + 1 - w.max(1)).collect();
    format!("…{tail}")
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
    let block = frame(app, "Runs", extra, area, focused);
    let inner = block.inner(area);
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
    let texts: Vec<[String; 6]> = rows.iter().map(|s| s.cells(3)).collect();
    let sort_mark = if app.ascii { "*" } else { "▾" };
    let head = |h: &str, c: Option<RunSort>| {
        if c == Some(v.sort) {
            format!("{h}{sort_mark}")
        } else {
            h.to_string()
        }
    };
    let widths: Vec<usize> = (0..COLS.len())
        .map(|c| {
            let h = head(COLS[c].0, COLS[c].1).chars().count();
            texts.iter().map(|x| x[c].chars().count()).max().unwrap_or(0).max(h)
        })
        .collect();
    let name_head = head("name", Some(RunSort::Name));
    let state_head = head("state", Some(RunSort::State));
    let name_full = rows.iter().map(|r| r.run.chars().count()).max().unwrap_or(0).max(name_head.chars().count());
    // At least the short form of every name (`p1/run-03`), up to NAME_MIN, before any
    // optional column.
    let short = rows.iter().map(|r| short_len(&r.run)).max().unwrap_or(0);
    let name_min = name_full.min(short.clamp(4, NAME_MIN));
    let avail = inner.width as usize;
    // The marker column, the name, and the state; then the columns that fit.
    let mut used = 2 + name_min + 1 + STATE_MIN;
    let mut keep = [false; 6];
    for c in KEEP {
        if used + widths[c] < avail {
            keep[c] = true;
            used += widths[c] + 1;
        }
    }
    let name_w = name_min + (name_full - name_min).min(avail.saturating_sub(used));
    let state_w = avail.saturating_sub(used - name_min + name_w - STATE_MIN);
    let mut lines = vec![];
    let mut h = format!("  {:<name_w$} ", super::truncate(&name_head, name_w));
    for c in 0..COLS.len() {
        if keep[c] {
            h.push_str(&format!("{:>w$} ", head(COLS[c].0, COLS[c].1), w = widths[c]));
        }
    }
    h.push_str(&state_head);
    lines.push(Line::from(Span::styled(h, t.title(false))));
    let body = inner.height as usize - 1;
    let at = shown.iter().position(|&i| i == app.run_sel);
    let skip = first_shown(at, body);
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
        let st = super::truncate(&state_text(&r.state), state_w);
        spans.push(Span::styled(format!("{st:<state_w$}"), base.patch(t.state(&r.state))));
        lines.push(Line::from(spans));
    }
    Paragraph::new(lines).render(inner, buf);
}
