//! Arena: the robots as discs with heading marks (demonstrator and learner drawn
//! apart, and labelled so it reads without colour), their trails, the light with its
//! 5 cm goal circle and the 1.5·d0 circle, the tone while it sounds; zoom and follow.

use super::frame;
use crate::sim::robot::BODY_RADIUS_CM;
use crate::tui::app::{App, View};
use crate::tui::stepper::Role;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::canvas::{Canvas, Circle, Line as Seg, Points};
use ratatui::widgets::Widget;

/// The world window [x0, x1] × [y0, y1] for a pane of `w`×`h` cells, keeping circles
/// round (a cell is about twice as tall as wide).
pub fn window(centre: (f64, f64), radius: f64, w: u16, h: u16) -> ([f64; 2], [f64; 2]) {
    let aspect = w.max(1) as f64 / (2.0 * h.max(1) as f64);
    let (hx, hy) = if aspect >= 1.0 { (radius * aspect, radius) } else { (radius, radius / aspect) };
    ([centre.0 - hx, centre.0 + hx], [centre.1 - hy, centre.1 + hy])
}

pub fn draw(app: &App, view: &View, area: Rect, buf: &mut Buffer, focused: bool) {
    let t = app.theme;
    let rec = &view.records[view.cursor];
    let info = view.info;
    let mut facts = format!(" step {} · d {:.1} cm", rec.step, rec.distance);
    if let Some(e) = &info.end {
        if view.cursor + 1 == view.records.len() {
            facts.push_str(&format!(" · {e}"));
            if let Some(s) = info.score {
                facts.push_str(&format!(" F' {s:.3}"));
            }
        }
    }
    facts.push(' ');
    let mut block = frame(app, "Arena", info.label.clone(), area, focused)
        .title_bottom(Line::from(super::truncate(&facts, area.width.saturating_sub(16) as usize)));
    if rec.tone {
        block = block.title_top(Line::from(Span::styled(" ♪ TONE ", t.tone())).right_aligned());
    }
    let mut bottom = format!(" zoom ×{:.2}", app.arena.zoom);
    if app.arena.follow {
        bottom.push_str(" · follow");
    }
    bottom.push(' ');
    block = block.title_bottom(Line::from(Span::styled(bottom, t.dim())).right_aligned());
    let inner = block.inner(area);
    let seg_id = view.segs[view.cursor];
    let seg = &info.segments[seg_id.min(info.segments.len() - 1)];
    // The segment's records: trails and the view window do not jump across segments.
    let first = view.segs[..=view.cursor].iter().rposition(|s| *s != seg_id).map_or(0, |i| i + 1);
    let start = &view.records[first];
    let n = rec.robots.len() as f64;
    let centroid = |r: &crate::task::record::StepRecord| {
        let (sx, sy) = r.robots.iter().fold((0.0, 0.0), |a, b| (a.0 + b.x, a.1 + b.y));
        (sx / n, sy / n)
    };
    let light = rec.light;
    let centre = if app.arena.follow {
        centroid(rec)
    } else {
        let c0 = centroid(start);
        ((c0.0 + light.0) / 2.0, (c0.1 + light.1) / 2.0)
    };
    let radius = 0.75 * seg.d0.max(10.0) / app.arena.zoom;
    let (xb, yb) = window(centre, radius, inner.width, inner.height);
    let ascii = app.ascii;
    let mk = |c: char| if ascii { Marker::Custom(c) } else { Marker::Braille };
    // Trails: at most ~300 points per robot, so a long trial stays cheap to draw.
    let every = ((view.cursor - first) / 300).max(1);
    let trails: Vec<Vec<(f64, f64)>> = (0..rec.robots.len())
        .map(|i| {
            view.records[first..=view.cursor].iter().step_by(every).map(|r| (r.robots[i].x, r.robots[i].y)).collect()
        })
        .collect();
    let colour = |i: usize| match seg.roles.get(i).copied().unwrap_or(Role::Clone) {
        Role::Demonstrator => t.demonstrator(),
        Role::Learner => t.learner(),
        Role::Clone => t.clone_robot(i),
    };
    let label = |i: usize| match seg.roles.get(i).copied().unwrap_or(Role::Clone) {
        Role::Demonstrator => "D".to_string(),
        Role::Learner => "L".to_string(),
        Role::Clone => format!("{}", i + 1),
    };
    Canvas::default()
        .block(block)
        .x_bounds(xb)
        .y_bounds(yb)
        .marker(mk('.'))
        .paint(|ctx| {
            ctx.draw(&Circle { x: light.0, y: light.1, radius: info.far_factor * seg.d0, color: t.far_circle() });
            ctx.draw(&Circle { x: light.0, y: light.1, radius: info.goal_cm, color: t.light() });
            for tr in &trails {
                ctx.draw(&Points { coords: tr, color: t.trail() });
            }
            ctx.layer();
            ctx.marker(mk('o'));
            for (i, r) in rec.robots.iter().enumerate() {
                let c = colour(i);
                ctx.draw(&Circle { x: r.x, y: r.y, radius: BODY_RADIUS_CM, color: c });
                let reach = 1.8 * BODY_RADIUS_CM;
                ctx.draw(&Seg {
                    x1: r.x,
                    y1: r.y,
                    x2: r.x + reach * r.theta.cos(),
                    y2: r.y + reach * r.theta.sin(),
                    color: c,
                });
            }
            for (i, r) in rec.robots.iter().enumerate() {
                let s = Style::default().fg(colour(i));
                ctx.print(r.x + 1.4 * BODY_RADIUS_CM, r.y + 1.4 * BODY_RADIUS_CM, Span::styled(label(i), s));
            }
            let sun = if ascii { "*" } else { "☼" };
            let ls = Style::default().fg(if t.color { Color::Yellow } else { Color::Reset });
            ctx.print(light.0, light.1, Span::styled(sun, if rec.tone { t.tone() } else { ls }));
        })
        .render(area, buf);
}
