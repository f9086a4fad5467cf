//! Neurons: the 16 neuron states (or firing rates) of one robot over the trial so far,
//! grouped sensory 0–10 / inter 11–13 / motor 14–15; the selected one can be enlarged
//! into a chart. Rows scroll to keep the selection visible in a small pane.

use super::frame;
use crate::tui::app::{App, View};
use crate::tui::keys::Action;
use mimic::brain::NEURONS;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::symbols::bar;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Chart, Dataset, GraphType, Sparkline, Widget};

pub const NAMES: [&str; NEURONS] =
    ["IR0", "IR1", "IR2", "IR3", "IR4", "IR5", "IR6", "IR7", "AL0", "AL1", "SS", "I11", "I12", "I13", "ML", "MR"];
const GROUPS: [(&str, usize); 3] = [("sensory", 0), ("inter", 11), ("motor", 14)];

const ASCII_BARS: bar::Set = bar::Set {
    full: "#",
    seven_eighths: "#",
    three_quarters: "=",
    five_eighths: "=",
    half: "-",
    three_eighths: "-",
    one_quarter: ".",
    one_eighth: ".",
    empty: " ",
};

fn value(app: &App, r: &mimic::task::record::StepRecord, robot: usize, n: usize) -> f64 {
    let rr = &r.robots[robot.min(r.robots.len() - 1)];
    if app.neurons.rates {
        rr.rate[n]
    } else {
        rr.y_state[n]
    }
}

pub fn draw(app: &App, view: &View, area: Rect, buf: &mut Buffer, focused: bool) {
    let t = app.theme;
    let nv = &app.neurons;
    let robots = view.records.iter().map(|r| r.robots.len()).max().unwrap_or(1);
    let robot = nv.robot.min(robots - 1);
    let what = if nv.rates { "rates σ(y+β)" } else { "states y" };
    let seg = &view.info.segments[view.segs[view.cursor].min(view.info.segments.len() - 1)];
    // In a social run robot 2 is the learner throughout (alone in the copy-trials).
    let who = match seg.roles.get(robot.min(seg.roles.len() - 1)) {
        Some(crate::tui::trial_run::Role::Demonstrator) => "demonstrator".to_string(),
        Some(crate::tui::trial_run::Role::Learner) => "learner".to_string(),
        _ => format!("robot {}", robot + 1),
    };
    let extra = if robots > 1 { format!("{who} · {what}") } else { what.to_string() };
    let block = frame(app, "Neurons", extra, area, focused);
    let mut inner = block.inner(area);
    block.render(area, buf);
    if inner.height == 0 || inner.width < 10 {
        return;
    }
    let shown = &view.records[..=view.cursor];
    if nv.enlarged && inner.height >= 8 {
        let h = inner.height / 2;
        let pts: Vec<(f64, f64)> = shown.iter().map(|r| (r.step as f64, value(app, r, robot, nv.sel))).collect();
        let (lo, hi) = range(pts.iter().map(|p| p.1));
        let x1 = (shown.len() as f64).max(10.0);
        let marker = super::fitness::marker(app, false);
        let ds = Dataset::default()
            .name(NAMES[nv.sel])
            .marker(marker)
            .graph_type(GraphType::Line)
            .style(t.group(nv.sel))
            .data(&pts);
        Chart::new(vec![ds])
            .x_axis(Axis::default().bounds([0.0, x1]).style(t.dim()))
            .y_axis(
                Axis::default()
                    .bounds([lo, hi])
                    .labels(vec![Span::raw(format!("{lo:.2}")), Span::raw(format!("{hi:.2}"))])
                    .style(t.dim()),
            )
            .legend_position(None)
            .render(Rect { height: h, ..inner }, buf);
        inner.y += h;
        inner.height -= h;
    }
    // One row per neuron, with a header per group when there is room.
    let headers = inner.height as usize >= NEURONS + GROUPS.len();
    let mut rows: Vec<Result<usize, &str>> = vec![];
    for (gi, (name, first)) in GROUPS.iter().enumerate() {
        if headers {
            rows.push(Err(name));
        }
        let end = GROUPS.get(gi + 1).map_or(NEURONS, |g| g.1);
        rows.extend((*first..end).map(Ok));
    }
    let h = inner.height as usize;
    let sel_row = rows.iter().position(|r| *r == Ok(nv.sel)).unwrap_or(0);
    let top = if rows.len() <= h { 0 } else { sel_row.saturating_sub(h / 2).min(rows.len() - h) };
    let wide = inner.width >= 34;
    let label_w: u16 = if wide { 12 } else { 4 };
    let spark_w = inner.width.saturating_sub(label_w) as usize;
    let start = page_start(shown.len(), spark_w);
    // Rows out of view are counted on the bottom border, so none is hidden unsaid.
    let (above, below) = (top, rows.len().saturating_sub(top + h));
    let count = |range: &[Result<usize, &str>]| range.iter().filter(|r| r.is_ok()).count();
    let (n_above, n_below) = (count(&rows[..above]), count(&rows[rows.len() - below..]));
    if n_above + n_below > 0 && area.height >= 2 {
        let (up, down) = if app.ascii { ("^", "v") } else { ("▲", "▼") };
        let mut m = String::from(" ");
        if n_above > 0 {
            m.push_str(&format!("{up}{n_above} above "));
        }
        if n_below > 0 {
            m.push_str(&format!("{down}{n_below} below "));
        }
        let keys = &app.keys;
        m.push_str(&format!("({}/{}) ", keys.name(Action::SelectDown), keys.name(Action::SelectUp)));
        buf.set_string(
            area.x + 1,
            area.bottom() - 1,
            super::truncate(&m, area.width.saturating_sub(2) as usize),
            t.dim(),
        );
    }
    for (k, row) in rows.iter().skip(top).take(h).enumerate() {
        let y = inner.y + k as u16;
        let line_area = Rect { y, height: 1, ..inner };
        let n = match *row {
            Ok(n) => n,
            Err(name) => {
                Line::from(Span::styled(format!("── {name} "), t.dim())).render(line_area, buf);
                continue;
            }
        };
        let vals: Vec<f64> = shown.iter().map(|r| value(app, r, robot, n)).collect();
        let now = *vals.last().unwrap();
        let lab = if wide { format!("{:<3}{:>8.3} ", NAMES[n], now) } else { format!("{:<3} ", NAMES[n]) };
        let ls = if n == nv.sel { app.theme.selected() } else { t.group(n) };
        buf.set_string(inner.x, y, &lab, ls);
        let (lo, hi) = if app.neurons.rates { (0.0, 1.0) } else { range(vals.iter().copied()) };
        let data: Vec<u64> =
            vals[start..].iter().map(|v| 1 + ((v - lo) / (hi - lo) * 99.0).clamp(0.0, 99.0) as u64).collect();
        let mut sp = Sparkline::default().data(data).max(100).style(t.group(n));
        if app.ascii {
            sp = sp.bar_set(ASCII_BARS);
        }
        sp.render(Rect { x: inner.x + label_w, y, width: spark_w as u16, height: 1 }, buf);
    }
}

/// The first step drawn in a trace `w` cells wide of `n` steps: the trace fills its row,
/// then moves on a quarter of a row at a time (not one cell a step, which would redraw every
/// cell of every trace at every step: terminal output over a slow link).
pub fn page_start(n: usize, w: usize) -> usize {
    if n <= w || w == 0 {
        return 0;
    }
    let page = (w / 4).max(1);
    (n - w).div_ceil(page) * page
}

/// min..max, widened when flat so a constant trace sits mid-row.
fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = v.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
    if !lo.is_finite() || hi - lo < 1e-9 {
        let m = if lo.is_finite() { lo } else { 0.0 };
        (m - 0.5, m + 0.5)
    } else {
        (lo, hi)
    }
}
