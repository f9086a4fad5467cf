//! Fitness: best and mean per generation of every watched run, with the phase's
//! maximum (0.9 phase 1, 0.97 phase 2) as a reference line. Braille by default, dots
//! (`d`) or ASCII (`--ascii`) on request; labels and legend drop when small.

use super::frame;
use crate::tui::app::{App, RunState, View};
use ratatui::buffer::Buffer;
use ratatui::layout::{Alignment, Constraint, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Chart, Dataset, GraphType, LegendPosition, Paragraph, Widget};

pub fn marker(app: &App, dots: bool) -> Marker {
    if app.ascii {
        Marker::Custom(if dots { '.' } else { '*' })
    } else if dots || app.fitness_dots {
        Marker::Dot
    } else {
        Marker::Braille
    }
}

pub fn draw(app: &App, view: &View, area: Rect, buf: &mut Buffer, focused: bool) {
    let t = app.theme;
    let sel = view.runs.get(app.run_sel.min(view.runs.len().saturating_sub(1)));
    let extra = match sel {
        Some(r) => {
            let state = match &r.state {
                RunState::Running => "running".to_string(),
                RunState::Watching => "watching".to_string(),
                RunState::Done => "done".to_string(),
                RunState::Stopped => "stopped".to_string(),
                RunState::Failed(why) => format!("failed: {why}"),
            };
            match r.rows.last() {
                Some(l) => format!(
                    "{} · {state} · gen {}/{} best {:.3} mean {:.3}",
                    r.label,
                    l.generation + 1,
                    r.generations,
                    l.best,
                    l.mean
                ),
                None => format!("{} · {state} · no generation yet", r.label),
            }
        }
        None => String::new(),
    };
    let block = frame(app, "Fitness", extra, area, focused);
    let inner = block.inner(area);
    block.render(area, buf);
    if inner.height < 2 || inner.width < 8 {
        return;
    }
    let gens = view.runs.iter().map(|r| r.generations.max(r.rows.len() as u32)).max().unwrap_or(0).max(10) as f64;
    type Curve = Vec<(f64, f64)>;
    let curves: Vec<(Curve, Curve)> = view
        .runs
        .iter()
        .map(|r| {
            let best = r.rows.iter().map(|h| (h.generation as f64, h.best)).collect();
            let mean = r.rows.iter().map(|h| (h.generation as f64, h.mean)).collect();
            (best, mean)
        })
        .collect();
    let phases: Vec<u8> = {
        let mut p: Vec<u8> = view.runs.iter().map(|r| r.phase).collect();
        p.sort();
        p.dedup();
        if p.is_empty() {
            p.push(1);
        }
        p
    };
    let refs: Vec<(f64, Vec<(f64, f64)>)> = phases
        .iter()
        .map(|&p| {
            let y = if p == 2 { 0.97 } else { 0.9 };
            (y, vec![(0.0, y), (gens, y)])
        })
        .collect();
    let mut ds = vec![];
    for (y, pts) in &refs {
        ds.push(
            Dataset::default()
                .name(format!("max {y}"))
                .marker(marker(app, true))
                .graph_type(GraphType::Line)
                .style(Style::default().fg(t.reference()))
                .data(pts),
        );
    }
    for (i, (r, (best, mean))) in view.runs.iter().zip(curves.iter()).enumerate() {
        let (cb, cm) = t.run(i);
        let mut sb = Style::default().fg(cb);
        if i == app.run_sel && view.runs.len() > 1 {
            sb = sb.add_modifier(Modifier::BOLD | Modifier::REVERSED);
        }
        let short = super::truncate(&r.label, 14);
        ds.push(
            Dataset::default()
                .name(format!("{short} best"))
                .marker(marker(app, false))
                .graph_type(GraphType::Line)
                .style(sb)
                .data(best),
        );
        ds.push(
            Dataset::default()
                .name(format!("{short} mean"))
                .marker(marker(app, false))
                .graph_type(GraphType::Line)
                .style(Style::default().fg(cm))
                .data(mean),
        );
    }
    let labelled = inner.height >= 8 && inner.width >= 30;
    let mut x = Axis::default().bounds([0.0, gens]).style(t.dim());
    let mut y = Axis::default().bounds([0.0, 1.0]).style(t.dim());
    if labelled {
        x = x.labels(vec![
            Span::raw("0"),
            Span::raw(format!("{}", gens as u64 / 2)),
            Span::raw(format!("{}", gens as u64)),
        ]);
        y = y.labels(vec![Span::raw("0"), Span::raw("0.5"), Span::raw("1")]);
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
