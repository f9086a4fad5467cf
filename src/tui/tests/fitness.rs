//! The Fitness pane beside attached runs: the selected run's phase, its highlighted
//! curve, the aggregate (median, quartiles, top of runs) past `AGGREGATE_PAST` runs, an x
//! axis that spans the data, the Runs filter reaching the plot, and what "best" means in
//! its title; snapshots at 80×24 and 160×48, 24 runs included.

use super::run_dirs::{attached, fixture, focus, pane, select, styles, two_phases, young};
use super::support::{code, k, screen, text};
use crate::tui::app::row;
use crate::tui::layout::PaneKind;
use crate::tui::theme::Theme;
use crossterm::event::KeyCode;
use ratatui::buffer::Buffer;

/// The cells of the Fitness pane drawn in the highlight marker (half blocks).
fn highlighted(b: &Buffer) -> Vec<(u16, u16)> {
    let mut v = vec![];
    for y in 0..b.area.height {
        for x in 0..b.area.width {
            if matches!(b[(x, y)].symbol(), "▀" | "▄" | "█") {
                v.push((x, y));
            }
        }
    }
    v
}

/// j/k move the selection in the pane's order; the selected run's curve is the one in
/// half blocks, under NO_COLOR too, and the legend marks it ▶; Enter focuses Fitness.
#[test]
fn selection_moves_the_highlighted_curve() {
    let f = fixture();
    let (mut app, _w) = attached(&f);
    assert!(app.set_layout("monitor"));
    focus(&mut app, PaneKind::Runs);
    app.key(k('>')); // by state: run-00, run-01, phase2/run-00, run-02
    app.runs_view.sel = 0;
    let before = pane(PaneKind::Fitness, &app, 160, 40);
    let hb = highlighted(&before);
    assert!(!hb.is_empty(), "{}", text(&before));
    assert!(text(&before).contains("▶ p1/run-00 best"), "{}", text(&before));
    app.key(k('j'));
    assert_eq!(row(&app.runs[app.runs_view.sel]).run, "phase1/run-01");
    app.key(code(KeyCode::Down));
    assert_eq!(row(&app.runs[app.runs_view.sel]).run, "phase2/run-00");
    app.key(k('k'));
    app.key(code(KeyCode::Up));
    app.key(code(KeyCode::Up));
    assert_eq!(row(&app.runs[app.runs_view.sel]).run, "phase1/run-02", "wraps");
    app.key(k('j'));
    app.key(k('j'));
    let after = pane(PaneKind::Fitness, &app, 160, 40);
    let s = text(&after);
    assert!(s.contains("▶ p1/run-01 best") && !s.contains("▶ p1/run-00"), "{s}");
    assert!(!highlighted(&after).is_empty() && highlighted(&after) != hb, "another curve in half blocks");
    // In colour, the half blocks are the selected run's colours, the others grey.
    app.theme = Theme::new(true);
    let b = pane(PaneKind::Fitness, &app, 160, 40);
    let (cb, cm) = app.theme.run(app.runs_view.sel);
    assert!(highlighted(&b).iter().all(|&(x, y)| [cb, cm].contains(&b[(x, y)].fg)));
    let grey = (0..40).flat_map(|y| (0..160).map(move |x| (x, y))).filter(|&(x, y)| {
        let c = &b[(x, y)];
        c.fg == app.theme.dimmed_run() && ('\u{2801}'..='\u{28ff}').contains(&c.symbol().chars().next().unwrap())
    });
    assert!(grey.count() > 0, "the other runs in grey braille");
    app.key(code(KeyCode::Enter));
    assert_eq!(app.focused(), PaneKind::Fitness);
    assert_eq!(row(&app.runs[app.runs_view.sel]).run, "phase1/run-01");
}

/// The Fitness pane's title and its x axis's labels (the line under the axis).
fn title_and_x_labels(b: &Buffer) -> (String, String) {
    let s = text(b);
    let lines: Vec<&str> = s.lines().collect();
    (lines[0].to_string(), lines[lines.len() - 2].to_string())
}

fn numbers(line: &str) -> Vec<u64> {
    line.split(|c: char| !c.is_ascii_digit()).filter(|w| !w.is_empty()).map(|w| w.parse().unwrap()).collect()
}

/// The pane draws only the selected run's phase, on that phase's generations: selecting a
/// phase-1 row after a phase-2 one switches the title, the axis and the curves.
#[test]
fn the_fitness_pane_shows_the_selected_runs_phase_only() {
    let f = two_phases();
    let (mut app, _w) = attached(&f);
    assert!(app.set_layout("monitor"));
    select(&mut app, "phase2/run-01");
    for (w, h) in [(80, 24), (160, 48)] {
        let b = pane(PaneKind::Fitness, &app, w, h);
        let (title, x) = title_and_x_labels(&b);
        assert!(title.contains("phase 2 · 2 runs"), "{}", text(&b));
        assert_eq!(*numbers(&x).last().unwrap(), 250, "{}", text(&b));
    }
    let s = text(&pane(PaneKind::Fitness, &app, 160, 48));
    assert!(s.contains("▶ p2/run-01 best") && s.contains("p2/run-00 best") && !s.contains("p1/"), "{s}");
    // k: up to phase2/run-00, then up again to the last phase-1 row.
    app.key(k('k'));
    assert!(text(&pane(PaneKind::Fitness, &app, 80, 24)).contains("phase 2 · 2 runs"));
    app.key(k('k'));
    assert_eq!(row(&app.runs[app.runs_view.sel]).run, "phase1/run-02");
    for (w, h) in [(80, 24), (160, 48)] {
        let b = pane(PaneKind::Fitness, &app, w, h);
        let (title, x) = title_and_x_labels(&b);
        assert!(title.contains("phase 1 · 3 runs"), "{}", text(&b));
        let n = numbers(&x);
        assert_eq!(*n.last().unwrap(), 100, "{}", text(&b));
        assert!(!n.contains(&250) && !n.contains(&125), "{}", text(&b));
    }
    let s = text(&pane(PaneKind::Fitness, &app, 160, 48));
    assert!(s.contains("▶ p1/run-02 best") && s.contains("p1/run-00 best") && !s.contains("p2/"), "{s}");
    // The y axis is fitness 0–1 at both sizes.
    for (w, h) in [(80, 24), (160, 48)] {
        let s = text(&pane(PaneKind::Fitness, &app, w, h));
        let lines: Vec<&str> = s.lines().collect();
        assert!(lines[1].starts_with("│1"), "{s}");
        assert!(lines[lines.len() - 4].starts_with("│0"), "{s}");
    }
}

/// Cells below the title whose glyph `f` accepts.
fn count(b: &Buffer, f: impl Fn(&str) -> bool) -> usize {
    (1..b.area.height).flat_map(|y| (0..b.area.width).map(move |x| (x, y))).filter(|&p| f(b[p].symbol())).count()
}

fn braille(s: &str) -> bool {
    s.chars().next().is_some_and(|c| ('\u{2801}'..='\u{28ff}').contains(&c))
}

/// `g` (from the Runs pane and from Fitness) toggles the aggregate: the median in
/// braille, the quartiles in `·`, the top run's best in `•`, the selected run's best in
/// half blocks — four markers, so under NO_COLOR they are told apart — and no run's mean.
#[test]
fn g_toggles_the_aggregate_of_the_phase() {
    let f = two_phases();
    let (mut app, _w) = attached(&f);
    assert!(app.set_layout("monitor"));
    select(&mut app, "phase1/run-01");
    app.theme = Theme::plain();
    let runs = pane(PaneKind::Fitness, &app, 160, 48);
    assert_eq!(count(&runs, |s| s == "·"), 0);
    app.key(k('g'));
    assert_eq!(app.fitness.aggregate, Some(true));
    let b = pane(PaneKind::Fitness, &app, 160, 48);
    let s = text(&b);
    assert!(s.contains("phase 1 · median of 3 runs · p1/run-01"), "{s}");
    for name in ["median best", "top of runs", "3rd quartile", "1st quartile", "▶ p1/run-01 best"] {
        assert!(s.contains(name), "{name} in\n{s}");
    }
    let body: String = s.lines().skip(1).collect();
    assert!(!body.contains(" mean") && !body.contains("p1/run-00"), "{s}");
    assert!(count(&b, |s| s == "·") > 20, "{s}");
    assert!(count(&b, |s| s == "•") > 20, "{s}");
    assert!(count(&b, braille) > 20, "{s}");
    assert!(count(&b, |s| matches!(s, "▀" | "▄" | "█")) > 20, "{s}");
    assert_eq!(title_and_x_labels(&b).1, title_and_x_labels(&runs).1, "the same axis");
    // Phase 2's aggregate on phase 2's axis.
    app.key(k('j'));
    app.key(k('j'));
    let b = pane(PaneKind::Fitness, &app, 160, 48);
    assert!(text(&b).contains("phase 2 · median of 2 runs"), "{}", text(&b));
    assert_eq!(*numbers(&title_and_x_labels(&b).1).last().unwrap(), 250);
    // From the Fitness pane too; and back.
    focus(&mut app, PaneKind::Fitness);
    app.key(k('g'));
    assert_eq!(app.fitness.aggregate, Some(false));
    app.key(k('g'));
    assert_eq!(app.fitness.aggregate, Some(true));
}

/// The curves of a phase, one by one and in aggregate, at 80×24 and 160×48, with and
/// without colour (the styles show what the colour adds; the glyphs are the same).
#[test]
fn curve_snapshots_by_phase() {
    let f = two_phases();
    let (mut app, _w) = attached(&f);
    select(&mut app, "phase1/run-01");
    for aggregate in [false, true] {
        app.fitness.aggregate = Some(aggregate);
        for (w, h) in [(80, 24), (160, 48)] {
            for color in [false, true] {
                app.theme = Theme::new(color);
                let b = pane(PaneKind::Fitness, &app, w, h);
                let name = format!(
                    "curves_{}_{w}x{h}{}",
                    if aggregate { "aggregate" } else { "runs" },
                    if color { "" } else { "_no_color" }
                );
                insta::assert_snapshot!(name, format!("{}\n{}", text(&b), styles(&b)));
            }
        }
    }
}

/// The rightmost column of the pane's inside that holds any curve cell (braille, half
/// block, `·` or `•`), left of the border.
fn rightmost_curve(b: &Buffer) -> u16 {
    let mut right = 0;
    for y in 1..b.area.height - 2 {
        for x in 1..b.area.width - 1 {
            let s = b[(x, y)].symbol();
            if braille(s) || matches!(s, "▀" | "▄" | "█" | "•") {
                right = right.max(x);
            }
        }
    }
    right
}

/// The x axis spans the data, not the target: two runs at 40 and 50 of 3,000 generations
/// fill the pane's width, and the end label names the target beside the data's end.
#[test]
fn the_x_axis_spans_the_data_and_names_the_target() {
    let f = young(2);
    let (mut app, _w) = attached(&f);
    assert!(app.set_layout("monitor"));
    select(&mut app, "phase2/run-01");
    for (w, h) in [(80, 24), (160, 48)] {
        let b = pane(PaneKind::Fitness, &app, w, h);
        let (_, x) = title_and_x_labels(&b);
        assert!(x.trim_end_matches('│').trim_end().ends_with("50/3000"), "{}", text(&b));
        assert!(rightmost_curve(&b) >= w - 4, "the curves reach the right edge:\n{}", text(&b));
    }
    // Once a run is done, the axis ends at the target itself.
    let f = two_phases();
    let (mut app, _w) = attached(&f);
    select(&mut app, "phase2/run-01");
    let (_, x) = title_and_x_labels(&pane(PaneKind::Fitness, &app, 160, 48));
    assert!(x.contains("250") && !x.contains("/250"), "{x}");
}

/// The Runs pane's filter reaches the plot: only the listed runs are drawn and counted.
#[test]
fn the_runs_filter_reaches_the_fitness_pane() {
    let f = young(3);
    let (mut app, _w) = attached(&f);
    focus(&mut app, PaneKind::Runs);
    app.key(k('/'));
    for c in "run-01".chars() {
        app.key(k(c));
    }
    app.key(code(KeyCode::Enter));
    let s = text(&pane(PaneKind::Fitness, &app, 160, 48));
    assert!(s.contains("phase 2 · 1 run ·"), "{s}");
    assert!(s.contains("p2/run-01 best") && !s.contains("p2/run-00") && !s.contains("p2/run-02"), "{s}");
    app.key(code(KeyCode::Esc));
    assert!(text(&pane(PaneKind::Fitness, &app, 160, 48)).contains("phase 2 · 3 runs"));
}

/// Past AGGREGATE_PAST runs the aggregate is drawn without asking; `g` then shows every
/// run, and `g` again the aggregate. At 80×24, where no legend fits, the foot says what
/// each line is, and it names the selected run.
#[test]
fn many_runs_are_drawn_in_aggregate_with_a_key_at_80x24() {
    let n = crate::tui::views::fitness::AGGREGATE_PAST as u32 + 4;
    let f = young(n);
    let (mut app, _w) = attached(&f);
    select(&mut app, "phase2/run-03");
    assert_eq!(app.fitness.aggregate, None);
    let s = text(&pane(PaneKind::Fitness, &app, 160, 48));
    assert!(s.contains(&format!("phase 2 · median of {n} runs")), "{s}");
    for name in ["median best", "top of runs", "3rd quartile", "1st quartile", "▶ p2/run-03 best"] {
        assert!(s.contains(name), "{name} in\n{s}");
    }
    app.key(k('g'));
    assert_eq!(app.fitness.aggregate, Some(false));
    let s = text(&pane(PaneKind::Fitness, &app, 160, 48));
    assert!(s.contains(&format!("phase 2 · {n} runs")), "{s}");
    app.key(k('g'));
    assert_eq!(app.fitness.aggregate, Some(true));
    // 80x24, the default layout's Fitness pane (36×8 with its frame): the key on the foot.
    let b = pane(PaneKind::Fitness, &app, 36, 8);
    let foot = text(&b).lines().last().unwrap().to_string();
    assert!(foot.contains("median") && foot.contains("IQR") && foot.contains("top"), "{}", text(&b));
    app.fitness.aggregate = Some(false);
    let b = pane(PaneKind::Fitness, &app, 36, 8);
    let foot = text(&b).lines().last().unwrap().to_string();
    assert!(foot.contains("▀ p2/run-03"), "{}", text(&b));
    insta::assert_snapshot!(
        "curves_12_runs_aggregate_80x24",
        screen(
            &{
                app.fitness.aggregate = None;
                app
            },
            80,
            24
        )
    );
}

/// A whole replication's phase 2 attached (24 runs) in the monitor layout at 80×24: the
/// curves are drawn in aggregate with their key, the selected run is named, and the Runs
/// table keeps state, generation, best, s/gen and ETA and says how many rows it hides.
#[test]
fn twenty_four_runs_at_80x24_in_the_monitor_layout() {
    let f = young(24);
    let (mut app, _w) = attached(&f);
    assert!(app.set_layout("monitor"));
    select(&mut app, "phase2/run-05");
    let s = screen(&app, 80, 24);
    assert!(s.contains("p2/run-05"), "{s}");
    assert!(s.contains("median") && s.contains("IQR") && s.contains("top"), "{s}");
    for col in ["gen", "best", "s/g", "ETA", "state"] {
        assert!(s.contains(col), "{col} in\n{s}");
    }
    assert!(s.contains("more ↓"), "{s}");
    insta::assert_snapshot!("curves_24_runs_monitor_80x24", s);
}

/// "best" in the Fitness title is the Runs pane's: the best so far, not the last
/// generation's (make_run's last generation is 0.05 below the best so far).
#[test]
fn best_in_the_title_is_the_best_so_far() {
    let f = young(1);
    let (app, _w) = attached(&f);
    let r = row(&app.runs[0]);
    let best = r.record.best.unwrap();
    let last = app.runs[0].rows.last().unwrap().best;
    assert!(best > last + 0.04);
    let s = text(&pane(PaneKind::Fitness, &app, 160, 48));
    assert!(s.contains(&format!("best {best:.3}")) && !s.contains(&format!("best {last:.3}")), "{s}");
}
