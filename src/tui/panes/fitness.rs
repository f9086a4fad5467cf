//! Fitness: best and mean per generation of the watched runs of one phase — the phase of
//! the run selected in the Runs pane (runs of an unknown phase are a group of their own),
//! so phase 1's and phase 2's generations never share an x axis — and of those, the runs
//! the Runs pane lists (its `/` filter applies here too). The x axis spans the data: it
//! ends at the furthest generation any drawn run has reached, and its end label gives the
//! target beside it (`1450/3000`) until the data reaches it. The phase's maximum (0.9
//! phase 1, 0.97 phase 2) is a reference line. Braille by default, dots (`d`) or ASCII
//! (`--ascii`) on request. With more than one run, the selected one (the Runs pane's ▶
//! row) is drawn last, in its colour and in half blocks (`#` in ASCII), the others in
//! grey: under NO_COLOR the marker alone tells it apart.
//!
//! Past [`AGGREGATE_PAST`] runs, or on `g`, the phase is drawn in aggregate instead: per
//! generation the median of the runs' best (braille, `*` in ASCII), their quartiles (two
//! lines of `·`, `-` in ASCII), the top run's best (`•`, `+`: the highest of them), and the
//! selected run's best on top in half blocks. `g` switches between the two whatever the
//! count.
//!
//! "best" is the same here as in the Runs pane and `mimic status`: the title's number is
//! the run's best fitness so far; the curves plot each generation's best and mean. When
//! the pane is too small for the legend, its foot says what each line is (`⠤ median · ··
//! quartiles · • top run · ▀ run-03 · max 0.97`), in what room there is.

use super::frame;
use crate::tui::app::{row, App, RunCurve, RunState, View};
use crate::tui::keys::Action;
use crate::tui::views::fitness::{aggregate_shown, drawn_runs};
use mimic::evolve::store::HistoryRow;
use mimic::phase::Phase;
use ratatui::buffer::Buffer;
use ratatui::layout::{Alignment, Constraint, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Chart, Dataset, GraphType, LegendPosition, Paragraph, Widget};
use std::collections::BTreeMap;

/// One generation of a phase in aggregate: the median, quartiles, min and max of the best
/// fitness of the runs that reached it (`runs` of them).
#[derive(Clone, Debug, PartialEq)]
pub struct Band {
    pub generation: u32,
    pub median: f64,
    pub q1: f64,
    pub q3: f64,
    pub min: f64,
    pub max: f64,
    pub runs: usize,
}

/// The `p` quantile of sorted, non-empty `v`, interpolated between the two nearest ranks
/// (R's type 7, NumPy's default): the median of an even count is the mean of the middle
/// two.
pub fn quantile(v: &[f64], p: f64) -> f64 {
    let h = (v.len() - 1) as f64 * p;
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    v[lo] + (h - lo as f64) * (v[hi] - v[lo])
}

/// Per generation, over the histories that have it: a shorter run simply stops
/// contributing after its last generation.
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
            Band {
                generation,
                median: quantile(&v, 0.5),
                q1: quantile(&v, 0.25),
                q3: quantile(&v, 0.75),
                min: v[0],
                max: v[n - 1],
                runs: n,
            }
        })
        .collect()
}

/// The x axis's end label: the furthest generation drawn, with the target beside it while
/// the data has not reached it (`1450/3000`).
pub fn x_end_label(span: u32, target: u32) -> String {
    if target > span {
        format!("{span}/{target}")
    } else {
        span.to_string()
    }
}

/// What the pane's foot says when the legend does not fit: the first of `forms` that fits
/// in `w` columns, else none.
pub fn key_line(forms: &[String], w: usize) -> Option<&str> {
    forms.iter().find(|f| f.chars().count() <= w).map(|f| f.as_str())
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
    } else if dots || app.fitness.dots {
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

/// The marker of the aggregate's quartile lines: lighter than the median's.
pub fn band_marker(app: &App) -> Marker {
    Marker::Custom(if app.ascii { '-' } else { '·' })
}

/// The marker of the aggregate's best-of-runs line.
pub fn top_marker(app: &App) -> Marker {
    Marker::Custom(if app.ascii { '+' } else { '•' })
}

/// The legend's names, as the datasets are named (for its width).
fn ds_names(runs: &[&RunCurve], aggregate: bool, sel: &Option<String>, reference: f64, arrow: &str) -> Vec<String> {
    let mut v = vec![format!("max {reference}")];
    if aggregate {
        v.extend(["top of runs", "3rd quartile", "1st quartile", "median best"].map(String::from));
        v.extend(sel.iter().map(|n| format!("{arrow} {n} best")));
    } else {
        for r in runs {
            let n = super::truncate(&r.label, 14);
            v.push(format!("{arrow} {n} mean"));
        }
    }
    v
}

fn ds_names_width(names: &[String]) -> u16 {
    names.iter().map(|n| n.chars().count()).max().unwrap_or(0) as u16
}

pub fn draw(app: &App, view: &View, area: Rect, buf: &mut Buffer, focused: bool) {
    let t = app.theme;
    let sel = app.runs_view.sel.min(view.runs.len().saturating_sub(1));
    let (phase, shown) = drawn_runs(view.runs, sel, &app.runs_view);
    let aggregate_view = aggregate_shown(app.fitness.aggregate, shown.len());
    let extra = match view.runs.get(sel) {
        Some(r) => {
            // The state the Runs pane shows (`evolve::status`'s); a problem the watcher
            // found in the history is named as it found it.
            let status = row(r);
            let state = match &r.state {
                RunState::Failed(why) => format!("failed: {why}"),
                _ => super::runs::state_text(&status, app.ascii, &app.keys.name(Action::Resume), 40),
            };
            // The whole title if it fits; else shorter ones that keep the numbers
            // (generation, best) before the names.
            let phase_s = phase_title(phase, shown.len(), aggregate_view);
            let p = phase.map_or("p?".to_string(), |p| format!("p{p}"));
            let room = area.width.saturating_sub("Fitness".len() as u16 + 6) as usize;
            // "best" is the best so far, as in the Runs pane; mean is the last generation's.
            let candidates = match (r.rows.last(), status.record.best) {
                (Some(l), Some(b)) => {
                    let (g, n) = (l.generation + 1, r.generations);
                    vec![
                        format!("{phase_s} · {} · {state} · gen {g}/{n} best {b:.3} mean {:.3}", r.label, l.mean),
                        format!("{phase_s} · {} {g}/{n} best {b:.3}", r.label),
                        format!("{p} · {} {g}/{n} best {b:.3}", r.label),
                        format!("{p} {g}/{n} best {b:.3}"),
                        format!("{p} best {b:.3}"),
                    ]
                }
                _ => {
                    vec![format!("{phase_s} · {} · {state} · no generation yet", r.label), format!("{p} · {}", r.label)]
                }
            };
            let last = candidates.last().cloned().unwrap_or_default();
            candidates.into_iter().find(|c| c.chars().count() <= room).unwrap_or(last)
        }
        None => String::new(),
    };
    let mut block = frame(app, "Fitness", extra, area, focused);
    let inner = block.inner(area);
    let runs: Vec<&RunCurve> = shown.iter().map(|&i| &view.runs[i]).collect();
    // The x axis spans the data; the target is named on its end label until reached.
    let span = runs.iter().filter_map(|r| r.rows.last()).map(|h| h.generation + 1).max().unwrap_or(0).max(10);
    let target = runs.iter().map(|r| r.generations).max().unwrap_or(0);
    let gens = span as f64;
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
    // The selected run's place among the drawn ones (it is one of them when listed).
    let at = shown.iter().position(|&i| i == sel);
    let sel_name = at.map(|k| super::truncate(&runs[k].label, 14));
    let arrow = if app.ascii { ">" } else { "▶" };
    let bands =
        if aggregate_view { aggregate(&runs.iter().map(|r| r.rows.as_slice()).collect::<Vec<_>>()) } else { vec![] };
    let line = |f: fn(&Band) -> f64| -> Curve { bands.iter().map(|b| (b.generation as f64, f(b))).collect() };
    let (band_max, band_q3, band_q1, median) = (line(|b| b.max), line(|b| b.q3), line(|b| b.q1), line(|b| b.median));
    if aggregate_view {
        let (cb, cm) = t.run(sel);
        let light = Style::default().fg(t.dimmed_run());
        ds.push(
            Dataset::default()
                .name("top of runs")
                .marker(top_marker(app))
                .graph_type(GraphType::Line)
                .style(light)
                .data(&band_max),
        );
        for (name, pts) in [("3rd quartile", &band_q3), ("1st quartile", &band_q1)] {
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
        if let (Some(k), Some(n)) = (at, &sel_name) {
            ds.push(
                Dataset::default()
                    .name(format!("{arrow} {n} best"))
                    .marker(highlight_marker(app))
                    .graph_type(GraphType::Line)
                    .style(Style::default().fg(cb).add_modifier(Modifier::BOLD))
                    .data(&curves[k].0),
            );
        }
    }
    let highlight = runs.len() > 1;
    // The others first, the selected run last: it is drawn over them.
    let mut by_rank: Vec<usize> = (0..runs.len()).filter(|&k| !highlight || Some(k) != at).collect();
    if let (true, Some(k)) = (highlight, at) {
        by_rank.push(k);
    }
    for k in by_rank.into_iter().filter(|_| !aggregate_view) {
        let i = shown[k];
        let (r, (best, mean)) = (runs[k], &curves[k]);
        let (mut cb, mut cm) = t.run(i);
        let mut mk = marker(app, false);
        let mut name = super::truncate(&r.label, 14);
        let mut sb = Style::default();
        if highlight && Some(k) == at {
            mk = highlight_marker(app);
            name = format!("{arrow} {name}");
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
    let end = x_end_label(span, target);
    if full {
        x = x.labels(vec![Span::raw("0"), Span::raw(format!("{}", span / 2)), Span::raw(end)]);
        y = y.labels(vec![Span::raw("0"), Span::raw("0.5"), Span::raw("1")]);
    } else if ends {
        x = x.labels(vec![Span::raw("0"), Span::raw(end)]);
        y = y.labels(vec![Span::raw("0"), Span::raw("1")]);
    }
    // The legend only where all of it fits (ratatui hides one that takes more than half
    // the width or 60 % of the height); else the foot's key below.
    let entries = ds.len() as u16;
    let name_w = ds_names_width(&ds_names(&runs, aggregate_view, &sel_name, reference, arrow));
    let fits = entries + 2 <= inner.height * 6 / 10 && name_w + 6 <= inner.width / 2;
    let legend = (inner.height >= 10 && inner.width >= 50 && fits).then_some(LegendPosition::BottomRight);
    // Without the legend, the foot says what each line is, in the room there is.
    if legend.is_none() && !runs.is_empty() {
        let (half, med, q, top) = if app.ascii { ("#", "*", "-", "+") } else { ("▀", "⠤", "··", "•") };
        let max = format!("max {reference}");
        let sel_s = sel_name.clone().unwrap_or_default();
        let forms: Vec<String> = if aggregate_view {
            // The selected run's part, when it is drawn (listed by the Runs filter).
            let sel_part = sel_name.as_ref().map_or(String::new(), |n| format!(" {half} {n}"));
            let sel_dot = sel_name.as_ref().map_or(String::new(), |n| format!(" · {half} {n}"));
            vec![
                format!("{med} median · {q} quartiles · {top} top run{sel_dot} · {max}"),
                format!("{med} median {q} quartiles {top} top{sel_part}"),
                format!("{med} median {q} IQR {top} top{sel_part}"),
                format!("{med} median {q} IQR {top} top"),
                format!("{med} med {q} IQR {top} top"),
            ]
        } else if highlight && sel_name.is_some() {
            vec![
                format!("{half} {sel_s} · grey: the others · {max}"),
                format!("{half} {sel_s} · {max}"),
                format!("{half} {sel_s}"),
            ]
        } else {
            vec![format!("upper: best · lower: mean · {max}"), format!("best over mean · {max}"), max.clone()]
        };
        if let Some(k) = key_line(&forms, area.width.saturating_sub(4) as usize) {
            block = block.title_bottom(Line::from(Span::styled(format!(" {k} "), t.dim())).right_aligned());
        }
    }
    block.render(area, buf);
    if inner.height < 2 || inner.width < 8 {
        return;
    }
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
    } else if shown.is_empty() && inner.height >= 3 {
        let msg = Line::from("no listed run in this phase (the Runs filter)").style(t.dim());
        let r = Rect { y: inner.y + inner.height / 2, height: 1, ..inner };
        Paragraph::new(msg).alignment(Alignment::Center).render(r, buf);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tui::views::fitness::{phase_runs, AGGREGATE_PAST};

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

    /// Quartiles as NumPy's default computes them: `numpy.quantile([1, 2, 3, 4], [.25,
    /// .5, .75])` is 1.75, 2.5, 3.25; an odd count's median is its middle value.
    #[test]
    fn quantiles_interpolate_between_ranks() {
        let v = [1.0, 2.0, 3.0, 4.0];
        assert_eq!([0.25, 0.5, 0.75].map(|p| quantile(&v, p)), [1.75, 2.5, 3.25]);
        assert_eq!([0.0, 0.5, 1.0].map(|p| quantile(&[0.1, 0.2, 0.9], p)), [0.1, 0.2, 0.9]);
        assert_eq!(quantile(&[0.4], 0.25), 0.4);
        let bands = aggregate(&[&h(&[0.1]), &h(&[0.2]), &h(&[0.3])]);
        assert!((bands[0].q1 - 0.15).abs() < 1e-12 && (bands[0].q3 - 0.25).abs() < 1e-12, "{bands:?}");
    }

    /// The axis names the target until the data reaches it; the aggregate is `g`'s
    /// choice, else drawn past AGGREGATE_PAST runs, never for none.
    #[test]
    fn the_end_label_and_when_the_aggregate_is_drawn() {
        assert_eq!(x_end_label(1450, 3000), "1450/3000");
        assert_eq!(x_end_label(3000, 3000), "3000");
        assert_eq!(x_end_label(10, 0), "10");
        assert!(!aggregate_shown(None, AGGREGATE_PAST));
        assert!(aggregate_shown(None, AGGREGATE_PAST + 1));
        assert!(aggregate_shown(Some(true), 2) && !aggregate_shown(Some(false), 24));
        assert!(!aggregate_shown(Some(true), 0));
        let forms = ["a long key line".to_string(), "short".to_string()];
        assert_eq!(key_line(&forms, 20), Some("a long key line"));
        assert_eq!(key_line(&forms, 6), Some("short"));
        assert_eq!(key_line(&forms, 3), None);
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
