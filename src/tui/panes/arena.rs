//! Arena: the robots as discs with heading marks (demonstrator and learner drawn
//! apart, and labelled so it reads without colour, with an arrow for the heading), their
//! trails, the light with its goal circle (goal_cm) and too-far circle (anti_goal_factor·d0), the tone while it
//! sounds; zoom and follow. The title names the segment shown (training, demo, copy N),
//! the bottom line says whose light distance `d` is, and `i` toggles a legend of every
//! mark; how a trial ended is written inside the arena, wrapped, never cut. In a demo-trial
//! whose demonstrator is not the trained one, it is labelled G (the ghost) or P (a probe)
//! instead of D, and the legend says what it is (the run's label names it too).

use super::frame;
use crate::tui::app::{App, View};
use crate::tui::trial_run::{Role, TrialInfo};
use mimic::sim::robot::BODY_RADIUS_CM;
use mimic::task::demo::Demonstrator;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::canvas::{Canvas, Circle, Line as Seg, Points};
use ratatui::widgets::{Paragraph, Widget, Wrap};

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
    let seg_id = view.segs[view.cursor];
    let seg = &info.segments[seg_id.min(info.segments.len() - 1)];
    let social = seg.roles.iter().any(|r| *r != Role::Clone);
    let whose = distance_of(&seg.roles);
    let facts = format!(" step {} · d({whose}) {:.1} cm ", rec.step, rec.distance);
    // The segment shown; when the title is too long, the behaviour is shortened first.
    let title = if social { format!("{} · {}", info.label, seg.name) } else { info.label.clone() };
    let room = area.width.saturating_sub(13) as usize;
    let title = if title.chars().count() > room { title.replacen("social ", "", 1) } else { title };
    let mut block = frame(app, "Arena", title, area, focused)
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
    // The segment's records: trails and the view window do not jump across segments.
    let first = view.segs[..=view.cursor].iter().rposition(|s| *s != seg_id).map_or(0, |i| i + 1);
    let start = &view.records[first];
    let n = rec.robots.len() as f64;
    let centroid = |r: &mimic::task::record::StepRecord| {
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
    let mark = demonstrator_mark(info, &seg.roles);
    let label = |i: usize, theta: f64| {
        let who = match seg.roles.get(i).copied().unwrap_or(Role::Clone) {
            Role::Demonstrator => mark.to_string(),
            Role::Learner => "L".to_string(),
            Role::Clone => format!("{}", i + 1),
        };
        format!("{who}{}", arrow(theta, ascii))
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
                ctx.print(r.x + 1.4 * BODY_RADIUS_CM, r.y + 1.4 * BODY_RADIUS_CM, Span::styled(label(i, r.theta), s));
            }
            let sun = if ascii { "*" } else { "☼" };
            let ls = t.sun();
            ctx.print(light.0, light.1, Span::styled(sun, if rec.tone { t.tone() } else { ls }));
        })
        .render(area, buf);
    let over = (view.cursor + 1 == view.records.len()).then_some(info.end.as_ref()).flatten();
    let mut notes: Vec<Line> = vec![];
    if let Some(e) = over {
        let score = info.score.map_or(String::new(), |s| format!(" · score {s:.3}"));
        let e = crate::tui::stepper::end_text(e);
        notes.push(Line::from(Span::styled(format!("over: {e}{score}"), t.warn())));
    }
    if app.arena.legend {
        notes.extend(legend(app, info, &seg.roles).into_iter().map(|l| Line::from(Span::styled(l, t.dim()))));
    }
    if !notes.is_empty() && inner.width > 0 {
        let w = inner.width as usize;
        let h: usize = notes.iter().map(|l| l.width().max(1).div_ceil(w)).sum();
        let r = Rect { height: (h as u16).min(inner.height), ..inner };
        ratatui::widgets::Clear.render(r, buf);
        Paragraph::new(notes).wrap(Wrap { trim: true }).render(r, buf);
    }
}

/// Whose light distance `d` is: the one robot's, the learner's in a demo (the paper's
/// d_l), or the group's centroid.
pub fn distance_of(roles: &[Role]) -> &'static str {
    match roles {
        [Role::Demonstrator] => "D",
        [_, Role::Learner] | [Role::Learner] => "L",
        [_] => "1",
        _ => "centroid",
    }
}

/// The demonstrator of a demo-trial that is not the trained one: the ghost or a probe,
/// as the run says (None: the trained one, or no demo-trial shown). Its training trials
/// are the trained demonstrator's, taught as usual.
fn stand_in(info: &TrialInfo, roles: &[Role]) -> Option<Demonstrator> {
    let demo = roles.contains(&Role::Demonstrator) && roles.contains(&Role::Learner);
    info.demonstrator.filter(|d| demo && *d != Demonstrator::Real)
}

/// The demonstrator's label in the arena: D as trained, G the ghost, P a probe (its
/// wheels scripted: still, stop-K, circle, walk).
pub fn demonstrator_mark(info: &TrialInfo, roles: &[Role]) -> &'static str {
    match stand_in(info, roles) {
        None | Some(Demonstrator::Real) => "D",
        Some(Demonstrator::Ghost) => "G",
        Some(_) => "P",
    }
}

/// The arrow of a heading (radians, counter-clockwise from +x, y up), 8 ways.
pub fn arrow(theta: f64, ascii: bool) -> &'static str {
    const U: [&str; 8] = ["→", "↗", "↑", "↖", "←", "↙", "↓", "↘"];
    const A: [&str; 8] = [">", "/", "^", "\\", "<", "/", "v", "\\"];
    let k = ((theta / std::f64::consts::FRAC_PI_4).round() as i64).rem_euclid(8) as usize;
    if ascii {
        A[k]
    } else {
        U[k]
    }
}

/// The legend (`i`): every mark of the arena, and whose distance `d` is.
pub fn legend(app: &App, info: &TrialInfo, roles: &[Role]) -> Vec<String> {
    let a = app.ascii;
    let (sun, dot, arr) = if a { ("*", "o", ">") } else { ("☼", "○", "→") };
    let who = match distance_of(roles) {
        "D" => "the demonstrator's",
        "L" => "the learner's",
        "1" => "robot 1's",
        _ => "the robots' centroid's",
    };
    let shown = stand_in(info, roles);
    let robots = match (shown, roles.iter().any(|r| *r != Role::Clone)) {
        (Some(d), _) => format!("{}: {} · L learner", demonstrator_mark(info, roles), d.describe()),
        (None, true) => "D demonstrator · L learner".into(),
        (None, false) => "1 2 3 the clones".into(),
    };
    let mut v = vec![
        format!("{sun} light · small ring: the {} cm goal · large ring: {}·d0, too far", info.goal_cm, info.far_factor),
        format!("{dot}{arr} robot and heading · {robots} · dots: trails"),
    ];
    // A run whose demo-trial has another demonstrator says which on its other segments too.
    if let Some(d) = info.demonstrator.filter(|d| *d != Demonstrator::Real && shown.is_none()) {
        v.push(format!("demonstrator in the demo: {}", d.describe()));
    }
    v.push(format!("d: {who} distance to the light · i hides this"));
    v
}
