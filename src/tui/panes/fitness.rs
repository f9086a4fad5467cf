//! Fitness: best and mean per generation of the watched runs of one phase — the phase of
//! the run selected in the Runs pane (runs of an unknown phase are a group of their own),
//! so phase 1's and phase 2's generations never share an x axis — with the phase's
//! maximum (0.9 phase 1, 0.97 phase 2) as a reference line. Braille by default, dots
//! (`d`) or ASCII (`--ascii`) on request; labels and legend drop when small (the axes keep
//! their end labels down to the default layout at 80×24). With more than one run, the
//! selected one (the Runs pane's ▶ row) is drawn last, in its colour and in half blocks
//! (`#` in ASCII), the others in grey: under NO_COLOR the marker alone tells it apart, and
//! the legend marks it ▶.
//!
//! `g` shows the phase in aggregate instead: per generation the median of the runs' best
//! (braille, `*` in ASCII), their min and max (two lines of `·`, `-` in ASCII), and the
//! selected run's best on top in half blocks.

use super::frame;
use crate::evolve::store::HistoryRow;
use crate::phase::Phase;
use crate::tui::app::{row, App, RunCurve, RunState, View};
use crate::tui::keys::Action;
use ratatui::buffer::Buffer;
use ratatui::layout::{Alignment, Constraint, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Chart, Dataset, GraphType, LegendPosition, Paragraph, Widget};
use std::collections::BTreeMap;

/// A run's phase, if anything says it: its status row (run.ron), else what the lab started
/// or the history's metadata gave. `None` before either is known.
pub fn phase_of(r: &RunCurve) -> Option<Phase> {
    r.status.as_ref().and_then(|s| s.record.phase).or((r.own.is_some() || r.generations > 0).then_some(r.phase))
}

/// The runs the pane draws, as indices into `runs`: those of the selected run's phase
/// (`sel` clamped to the runs there are), with that phase.
pub fn phase_runs(runs: &[RunCurve], sel: usize) -> (Option<Phase>, Vec<usize>) {
    let Some(s) = runs.get(sel.min(runs.len().saturating_sub(1))) else { return (None, vec![]) };
    let p = phase_of(s);
    (p, (0..runs.len()).filter(|&i| phase_of(&runs[i]) == p).collect())
}

/// One generation of a phase in aggregate: the median, min and max of the best fitness of
/// the runs that reached it (`runs` of them).
#[derive(Clone, Debug, PartialEq)]
pub struct Band {
    pub generation: u32,
    pub median: f64,
    pub min: f64,
    pub max: f64,
    pub runs: usize,
}

/// Per generation, over the histories that have it: a shorter run simply stops
/// contributing after its last generation. The median of an even count is the mean of
/// the middle two.
pub fn aggregate(histories: &[&[HistoryRow]]) -> Vec<Band> {
    let mut at: BTreeMap<u32, Vec<f64>> = BTreeMap::new();
    for h in histories {
        for r in h.iter() {
            at.entry(r.generation).or_default().push(r.best);
        }
    }
    at.into_iter()
        .map(|(generation, mut v)| {
            v.sort_by(f64::total_cmp);
            let n = v.len();
            let median = if n % 2 == 1 { v[n / 2] } else { (v[n / 2 - 1] + v[n / 2]) / 2.0 };
            Band { generation, median, min: v[0], max: v[n - 1], runs: n }
        })
        .collect()
}

/// The title's phase: `phase 2 · 12 runs` (`phase ?` when unknown), `phase 2 · median of
/// 12 runs` in aggregate.
pub fn phase_title(phase: Option<Phase>, n: usize, aggregate: bool) -> String {
    let p = phase.map_or("?".to_string(), |p| p.to_string());
    let runs = if n == 1 { "1 run".to_string() } else { format!("{n} runs") };
    if aggregate {
        format!("phase {p} · median of {runs}")
    } else {
        format!("phase {p} · {runs}")
    }
}

pub fn marker(app: &App, dots: bool) -> Marker {
    if app.ascii {
        Marker::Custom(if dots { '.' } else { '*' })
    } else if dots || app.fitness_dots {
        Marker::Dot
    } else {
        Marker::Braille
    }
}

/// The marker of the highlighted run's curves: heavier than every other curve's.
pub fn highlight_marker(app: &App) -> Marker {
    if app.ascii {
        Marker::Custom('#')
    } else {
        Marker::HalfBlock
    }
}

/// The marker of the aggregate's min and max lines: lighter than the median's.
pub fn band_marker(app: &App) -> Marker {
    Marker::Custom(if app.ascii { '-' } else { '·' })
}

pub fn draw(app: &App, view: &View, area: Rect, buf: &mut Buffer, focused: bool) {
    let t = app.theme;
    let sel = app.run_sel.min(view.runs.len().saturating_sub(1));
    let (phase, shown) = phase_runs(view.runs, sel);
    let aggregate_view = app.fitness_aggregate && !shown.is_empty();
    let extra = match view.runs.get(sel) {
        Some(r) => {
            // The state the Runs pane shows (`evolve::status`'s); a problem the watcher
            // found in the history is named as it found it.
            let state = match &r.state {
                RunState::Failed(why) => format!("failed: {why}"),
                _ => super::runs::state_text(&row(r), app.ascii, &app.keys.name(Action::Resume), 40),
            };
            // The whole title if it fits; else shorter ones that keep the numbers
            // (generation, best) before the names.
            let phase_s = phase_title(phase, shown.len(), aggregate_view);
            let p = phase.map_or("p?".to_string(), |p| format!("p{p}"));
            let room = area.width.saturating_sub("Fitness".len() as u16 + 6) as usize;
            let candidates = match r.rows.last() {
                Some(l) => {
                    let (g, n, b) = (l.generation + 1, r.generations, l.best);
                    vec![
                        format!("{phase_s} · {} · {state} · gen {g}/{n} best {b:.3} mean {:.3}", r.label, l.mean),
                        format!("{phase_s} · {} {g}/{n} best {b:.3}", r.label),
                        format!("{p} · {} {g}/{n} best {b:.3}", r.label),
                        format!("{p} {g}/{n} best {b:.3}"),
                        format!("{p} best {b:.3}"),
                    ]
                }
                None => {
                    vec![format!("{phase_s} · {} · {state} · no generation yet", r.label), format!("{p} · {}", r.label)]
                }
            };
            let last = candidates.last().cloned().unwrap_or_default();
            candidates.into_iter().find(|c| c.chars().count() <= room).unwrap_or(last)
        }
        None => String::new(),
    };
    let block = frame(app, "Fitness", extra, area, focused);
    let inner = block.inner(area);
    block.render(area, buf);
    if inner.height < 2 || inner.width < 8 {
        return;
    }
    let runs: Vec<&RunCurve> = shown.iter().map(|&i| &view.runs[i]).collect();
    let gens = runs.iter().map(|r| r.generations.max(r.rows.len() as u32)).max().unwrap_or(0).max(10) as f64;
    type Curve = Vec<(f64, f64)>;
    let best_of = |r: &RunCurve| -> Curve { r.rows.iter().map(|h| (h.generation as f64, h.best)).collect() };
    let curves: Vec<(Curve, Curve)> = runs
        .iter()
        .map(|r| {
            let mean = r.rows.iter().map(|h| (h.generation as f64, h.mean)).collect();
            (best_of(r), mean)
        })
        .collect();
    let reference = match phase {
        Some(Phase::Two) => 0.97,
        Some(Phase::One) | None => 0.9,
    };
    let ref_pts = vec![(0.0, reference), (gens, reference)];
    let mut ds = vec![Dataset::default()
        .name(format!("max {reference}"))
        .marker(marker(app, true))
        .graph_type(GraphType::Line)
        .style(Style::default().fg(t.reference()))
        .data(&ref_pts)];
    // The selected run's place among the drawn ones (it is always one of them).
    let at = shown.iter().position(|&i| i == sel).unwrap_or(0);
    let bands =
        if aggregate_view { aggregate(&runs.iter().map(|r| r.rows.as_slice()).collect::<Vec<_>>()) } else { vec![] };
    let line = |f: fn(&Band) -> f64| -> Curve { bands.iter().map(|b| (b.generation as f64, f(b))).collect() };
    let (band_max, band_min, median) = (line(|b| b.max), line(|b| b.min), line(|b| b.median));
    if aggregate_view {
        let (cb, cm) = t.run(sel);
        let light = Style::default().fg(t.dimmed_run());
        for (name, pts) in [("max of runs", &band_max), ("min of runs", &band_min)] {
            ds.push(
                Dataset::default()
                    .name(name)
                    .marker(band_marker(app))
                    .graph_type(GraphType::Line)
                    .style(light)
                    .data(pts),
            );
        }
        ds.push(
            Dataset::default()
                .name("median best")
                .marker(marker(app, false))
                .graph_type(GraphType::Line)
                .style(Style::default().fg(cm))
                .data(&median),
        );
        let name = format!("{} {} best", if app.ascii { ">" } else { "▶" }, super::truncate(&runs[at].label, 14));
        ds.push(
            Dataset::default()
                .name(name)
                .marker(highlight_marker(app))
                .graph_type(GraphType::Line)
                .style(Style::default().fg(cb).add_modifier(Modifier::BOLD))
                .data(&curves[at].0),
        );
    }
    let highlight = runs.len() > 1;
    // The others first, the selected run last: it is drawn over them.
    let mut by_rank: Vec<usize> = (0..runs.len()).filter(|&k| !highlight || k != at).collect();
    if highlight {
        by_rank.push(at);
    }
    for k in by_rank.into_iter().filter(|_| !aggregate_view) {
        let i = shown[k];
        let (r, (best, mean)) = (runs[k], &curves[k]);
        let (mut cb, mut cm) = t.run(i);
        let mut mk = marker(app, false);
        let mut name = super::truncate(&r.label, 14);
        let mut sb = Style::default();
        if highlight && k == at {
            mk = highlight_marker(app);
            name = format!("{} {name}", if app.ascii { ">" } else { "▶" });
            sb = sb.add_modifier(Modifier::BOLD);
        } else if highlight {
            (cb, cm) = (t.dimmed_run(), t.dimmed_run());
        }
        ds.push(
            Dataset::default()
                .name(format!("{name} best"))
                .marker(mk)
                .graph_type(GraphType::Line)
                .style(sb.fg(cb))
                .data(best),
        );
        ds.push(
            Dataset::default()
                .name(format!("{name} mean"))
                .marker(mk)
                .graph_type(GraphType::Line)
                .style(Style::default().fg(cm))
                .data(mean),
        );
    }
    // Three labels per axis when there is room, the two ends down to the default layout's
    // Fitness pane at 80×24 (34×6 inside).
    let full = inner.height >= 8 && inner.width >= 30;
    let ends = inner.height >= 5 && inner.width >= 16;
    let mut x = Axis::default().bounds([0.0, gens]).style(t.dim());
    let mut y = Axis::default().bounds([0.0, 1.0]).style(t.dim());
    let g = gens as u64;
    if full {
        x = x.labels(vec![Span::raw("0"), Span::raw(format!("{}", g / 2)), Span::raw(format!("{g}"))]);
        y = y.labels(vec![Span::raw("0"), Span::raw("0.5"), Span::raw("1")]);
    } else if ends {
        x = x.labels(vec![Span::raw("0"), Span::raw(format!("{g}"))]);
        y = y.labels(vec![Span::raw("0"), Span::raw("1")]);
    }
    let legend = (inner.height >= 10 && inner.width >= 50).then_some(LegendPosition::BottomRight);
    Chart::new(ds)
        .x_axis(x)
        .y_axis(y)
        .legend_position(legend)
        .hidden_legend_constraints((Constraint::Percentage(50), Constraint::Percentage(60)))
        .render(inner, buf);
    if view.runs.is_empty() && inner.height >= 3 {
        let msg = Line::from("no runs yet · e: new run · a: attach a run dir").style(t.dim());
        let r = Rect { y: inner.y + inner.height / 2, height: 1, ..inner };
        Paragraph::new(msg).alignment(Alignment::Center).render(r, buf);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn h(best: &[f64]) -> Vec<HistoryRow> {
        best.iter()
            .enumerate()
            .map(|(g, &b)| HistoryRow { generation: g as u32, best: b, mean: b / 2.0, worst: 0.0, seconds: 1.0 })
            .collect()
    }

    /// Unequal lengths: a run stops contributing after its last generation; odd counts
    /// take the middle value, even ones the mean of the middle two.
    #[test]
    fn aggregate_median_min_max_over_unequal_histories() {
        let (a, b, c) = (h(&[0.1, 0.4, 0.5, 0.6]), h(&[0.3, 0.2]), h(&[0.2, 0.8, 0.9]));
        let bands = aggregate(&[&a, &b, &c]);
        let got: Vec<(u32, f64, f64, f64, usize)> =
            bands.iter().map(|x| (x.generation, x.median, x.min, x.max, x.runs)).collect();
        assert_eq!(
            got,
            [(0, 0.2, 0.1, 0.3, 3), (1, 0.4, 0.2, 0.8, 3), (2, (0.5 + 0.9) / 2.0, 0.5, 0.9, 2), (3, 0.6, 0.6, 0.6, 1)]
        );
        assert!(aggregate(&[]).is_empty());
        assert_eq!(aggregate(&[&a]).iter().map(|x| x.median).collect::<Vec<_>>(), [0.1, 0.4, 0.5, 0.6]);
    }

    fn run(phase: Phase, generations: u32) -> RunCurve {
        RunCurve {
            label: format!("p{phase}/{generations}"),
            dir: None,
            phase,
            generations,
            rows: vec![],
            state: RunState::Watching,
            eta_seconds: None,
            own: None,
            status: None,
        }
    }

    /// The selected run's phase picks the runs; runs whose phase nothing has said yet (no
    /// run.ron read, not started by the lab) are a group of their own.
    #[test]
    fn the_selected_runs_phase_picks_the_runs_and_unknown_ones_group() {
        let (one, two) = (Phase::One, Phase::Two);
        let runs = [run(one, 100), run(two, 250), run(one, 0), run(one, 100), run(two, 250), run(one, 0)];
        assert_eq!(phase_runs(&runs, 0), (Some(one), vec![0, 3]));
        assert_eq!(phase_runs(&runs, 4), (Some(two), vec![1, 4]));
        assert_eq!(phase_runs(&runs, 2), (None, vec![2, 5]));
        assert_eq!(phase_runs(&runs, 99), (None, vec![2, 5]), "clamped to the last run");
        assert_eq!(phase_runs(&[], 0), (None, vec![]));
        assert_eq!(phase_title(Some(Phase::Two), 12, false), "phase 2 · 12 runs");
        assert_eq!(phase_title(None, 1, true), "phase ? · median of 1 run");
    }
}
