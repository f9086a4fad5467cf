//! Tables: post-evaluation results in the paper's layout (conditions F and B side by
//! side): the lab's own battery of this kind, the shipped agent's published one (the
//! agent stepped in the arena, else the opening agent), then the paper's; a progress
//! bar while a battery runs, and a footer saying what the columns mean. When narrow
//! only the S columns are kept; the label column is as wide as the labels (cut at the
//! front, so `…agent-1 L` keeps its side).

use super::frame;
use crate::tui::app::{App, View};
use crate::tui::keys::Action;
use crate::tui::results::{legend, paper, paper_note, Row, TableView};
use mimic::task::Facing;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{LineGauge, Paragraph, Widget, Wrap};

const CELL: usize = 7;
/// The narrowest label column.
const LABEL_MIN: usize = 8;

/// `s` in `w` columns, cut in its first part: the end tells rows apart (`agent-3 L`,
/// `agent-3 R`) and keeps most of the room, the start names the replication
/// (`7021…agent-3 L`); at 8 columns or fewer, only the end.
fn fit_label(s: &str, w: usize) -> String {
    let n = s.chars().count();
    if n <= w {
        return format!("{s:<w$}");
    }
    // A shipped genome's prefix says least: it goes first.
    if let Some(rest) = s.strip_prefix("shipped/") {
        return fit_label(rest, w);
    }
    let head = if w > LABEL_MIN { (w - 1) / 3 } else { 0 };
    let tail = w.max(1) - 1 - head;
    let start: String = s.chars().take(head).collect();
    let end: String = s.chars().skip(n - tail).collect();
    format!("{start}…{end}")
}

struct Cols {
    per: usize,
    s_only: bool,
    label: usize,
}

fn cells(r: &Row, c: &Cols, style: Style) -> Line<'static> {
    let mut spans = vec![Span::styled(format!("{} ", fit_label(&r.label, c.label - 1)), style)];
    for (i, v) in r.values.iter().enumerate() {
        if c.s_only && i % c.per != 0 {
            continue;
        }
        let s = match v {
            Some(x) => format!("{x:>CELL$.3}"),
            None => format!("{:>CELL$}", "—"),
        };
        spans.push(Span::styled(s, style));
        if i % c.per == c.per - 1 {
            spans.push(Span::raw("  "));
        }
    }
    Line::from(spans)
}

/// The 95 % intervals of `r`'s cells as half-widths (the larger side: the intervals are
/// Wilson's, not symmetric), on a line of their own; `None` if the row has none.
fn interval_cells(r: &Row, c: &Cols, style: Style) -> Option<Line<'static>> {
    if r.ci.iter().all(Option::is_none) {
        return None;
    }
    let mut spans = vec![Span::styled(format!("{:<w$}", "  ±95%", w = c.label), style)];
    for (i, v) in r.values.iter().enumerate() {
        if c.s_only && i % c.per != 0 {
            continue;
        }
        let s = match (v, r.ci.get(i).copied().flatten()) {
            (Some(x), Some((lo, hi))) => format!("{:>CELL$}", format!("±{:.3}", (x - lo).max(hi - x))),
            _ => " ".repeat(CELL),
        };
        spans.push(Span::styled(s, style));
        if i % c.per == c.per - 1 {
            spans.push(Span::raw("  "));
        }
    }
    Some(Line::from(spans))
}

fn section(lines: &mut Vec<Line<'static>>, t: &TableView, c: &Cols, width: usize, dim: Style, style: Style) {
    if !t.about.is_empty() {
        lines.push(Line::from(Span::styled(super::truncate(&t.about, width), dim)));
    }
    for r in &t.ours {
        lines.push(cells(r, c, style));
        lines.extend(interval_cells(r, c, dim));
    }
}

pub fn draw(app: &App, view: &View, area: Rect, buf: &mut Buffer, focused: bool) {
    let t = app.theme;
    let tv = &view.tables[app.tables.sel.min(view.tables.len() - 1)];
    let k = |a| app.keys.name(a);
    let jk = format!("{}/{}", k(Action::SelectDown), k(Action::SelectUp));
    let title = |more: &str| format!("{more}{}  ({}/{} {jk})", tv.kind.title(), app.tables.sel + 1, view.tables.len());
    let mut inner = frame(app, "Tables", title(""), area, focused).inner(area);
    if inner.height == 0 {
        frame(app, "Tables", title(""), area, focused).render(area, buf);
        return;
    }
    if let Some(j) = &app.job {
        let g = Rect { y: inner.y + inner.height - 1, height: 1, ..inner };
        let c = app.keys.name(Action::CancelBattery);
        let label = format!("{} {} ({c} cancels) ", j.name, j.counts_text());
        LineGauge::default().ratio(j.ratio()).label(label).filled_style(t.warn()).render(g, buf);
        inner.height -= 1;
    }
    let genome = app.genomes.get(app.stepper.spec.genome).map_or("", |g| g.name.as_str());
    let shipped = crate::tui::shipped_results::table(genome, tv.kind);
    let papers = paper(tv.kind);
    let cols = tv.kind.columns();
    let per = cols.len();
    let numbers = 2 * (per * CELL + 2);
    let s_only = (inner.width as usize) < LABEL_MIN + numbers;
    let numbers = if s_only { 2 * (CELL + 2) } else { numbers };
    let longest = tv.ours.iter().chain(shipped.iter().flat_map(|s| &s.ours)).chain(&papers);
    let longest = longest.map(|r| r.label.chars().count()).max().unwrap_or(0) + 1;
    let label = longest.max(LABEL_MIN).min((inner.width as usize).saturating_sub(numbers).max(LABEL_MIN));
    let c = Cols { per, s_only, label };
    let shown: Vec<&str> = if s_only { vec!["S"] } else { cols.to_vec() };
    let group_w = shown.len() * CELL + 2;
    let mut lines = vec![];
    lines.push(Line::from(vec![
        Span::raw(" ".repeat(label)),
        Span::styled(format!("{:<group_w$}", format!("{:>CELL$}", Facing::Front.name())), Style::default()),
        Span::styled(format!("{:>CELL$}", Facing::Behind.name()), Style::default()),
    ]));
    let mut head = vec![Span::raw(" ".repeat(label))];
    for _ in 0..2 {
        for c in &shown {
            head.push(Span::styled(format!("{c:>CELL$}"), t.title(false)));
        }
        head.push(Span::raw("  "));
    }
    lines.push(Line::from(head));
    let fixed = lines.len();
    let w = inner.width as usize;
    if tv.ours.is_empty() {
        lines.push(Line::from(Span::styled("this lab: not run yet · b runs a battery", t.dim())));
    } else {
        lines.push(Line::from(Span::styled("this lab:", t.dim())));
        section(&mut lines, tv, &c, w, t.dim(), Style::default());
    }
    if let Some(s) = shipped {
        lines.push(Line::from(Span::styled("shipped:", t.dim())));
        section(&mut lines, s, &c, w, t.dim(), Style::default());
    }
    lines.push(Line::from(Span::styled("paper:", t.dim())));
    if let Some(n) = paper_note(tv.kind) {
        lines.push(Line::from(Span::styled(super::truncate(n, w), t.dim())));
    }
    for r in &papers {
        lines.push(cells(r, &c, t.dim()));
    }
    // The footer: what the columns mean, wrapped, when the pane has room for it besides
    // a few rows of the table.
    let foot: Vec<Line> = legend(tv.kind).iter().map(|l| Line::from(Span::styled(*l, t.dim()))).collect();
    let foot_h: usize = foot.iter().map(|l| l.width().max(1).div_ceil(w.max(1))).sum();
    if inner.height as usize >= fixed + 6 + foot_h {
        let r = Rect { y: inner.y + inner.height - foot_h as u16, height: foot_h as u16, ..inner };
        Paragraph::new(foot).wrap(Wrap { trim: true }).render(r, buf);
        inner.height -= foot_h as u16;
    }
    // The two header lines stay; the body scrolls when it does not fit.
    let room = (inner.height as usize).saturating_sub(fixed);
    let max = (lines.len() - fixed).saturating_sub(room);
    app.tables.scroll_max.set(max);
    let from = app.tables.scroll.min(max);
    let (up, down) = if app.ascii { ("^", "v") } else { ("▲", "▼") };
    let more = match (from > 0, from < max) {
        (false, false) => String::new(),
        (true, false) => format!("{up}{} · ", k(Action::ScrollUp)),
        (false, true) => format!("{down}{} · ", k(Action::ScrollDown)),
        (true, true) => format!("{up}{down} · "),
    };
    frame(app, "Tables", title(&more), area, focused).render(area, buf);
    lines.drain(fixed..fixed + from);
    Paragraph::new(lines).render(inner, buf);
}

#[cfg(test)]
mod label_tests {
    use super::fit_label;

    /// A long label keeps its end (the row's side) and the start of its name.
    #[test]
    fn a_long_label_is_cut_in_its_first_part() {
        assert_eq!(fit_label("7021-controls/agent-3 L", 14), "7021…agent-3 L");
        assert_eq!(fit_label("2026/agent-0 L", 14), "2026/agent-0 L");
        assert_eq!(fit_label("shipped/7021-controls/agent-3 L", 14), "7021…agent-3 L");
        assert_eq!(fit_label("short", 8), "short   ");
        assert_eq!(fit_label("7021-controls/agent-3 R", 8), "…ent-3 R");
        assert_eq!(fit_label("7021-controls/agent-3 R", 8).chars().count(), 8);
    }
}
