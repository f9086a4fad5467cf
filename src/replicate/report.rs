//! Stage "report": `report/report.md` with our tables beside the paper's, the fitness
//! curves (Figs. 5a/5b), the sweep figures (Figs. 6/7) as SVG and PNG, the selection and agent
//! choices, the settings, and the wall time — every number from the stage files.

use super::batteries::current_results;
use super::plan::Plan;
use super::plots::{lines, Series};
use super::select::choose::load_agent;
use super::select::seeding::{Selection, SELECTION_FILE};
use super::select::{four_cells, Candidate};
use super::Event;
use crate::error::Result;
use crate::evolve::store::{HistoryRow, RunDir};
use crate::io::{load_ron, write_atomic};
use crate::phase::Phase;
use crate::posteval::{report, sweep::Sweep};
use crate::task::{Behaviour, Condition};
use std::fmt::Write;
use std::path::Path;

fn histories(out: &Path, plan: &Plan, phase: Phase) -> Result<Vec<Vec<HistoryRow>>> {
    if phase == Phase::One && plan.phase1_from.is_some() {
        // Phase 1 reused: the histories copied in from the published replication.
        let dir = out.join(super::reuse::HISTORIES);
        return (0..plan.runs_1)
            .map(|k| crate::evolve::store::read_history_file(&dir.join(format!("phase1-run-{k:02}.csv"))))
            .collect();
    }
    (0..plan.runs(phase)).map(|k| RunDir::new(Plan::dir(out, phase, k)).read_history()).collect()
}

fn first_at(h: &[HistoryRow], level: f64) -> String {
    h.iter().find(|r| r.best > level).map(|r| r.generation.to_string()).unwrap_or_else(|| "—".into())
}

fn sweep_figures(dir: &Path, s: &Sweep, rank: u32) -> Result<()> {
    for (b, tag) in [(Behaviour::Phototaxis, "a"), (Behaviour::Antiphototaxis, "b")] {
        let rows = |c: Condition| s.rows.iter().filter(move |r| r.behaviour == b && r.condition == c);
        let conds = Condition::ALL;
        let success: Vec<Series> = conds
            .iter()
            .map(|c| Series { name: c.to_string(), points: rows(*c).map(|r| (r.length as f64, r.success)).collect() })
            .collect();
        let title = format!("Fig. 6{tag}: copy success vs demo length ({}, agent {rank})", b.name());
        lines(
            &dir.join(format!("fig6{tag}.svg")),
            &title,
            "demo length (steps)",
            "success rate",
            &success,
            (0.0, 1.0),
            None,
        )?;
        let mut moves = vec![];
        for c in conds {
            moves.push(Series {
                name: format!("{c} forward"),
                points: rows(c).map(|r| (r.length as f64, r.forward)).collect(),
            });
            moves.push(Series {
                name: format!("{c} backward"),
                points: rows(c).map(|r| (r.length as f64, r.backward)).collect(),
            });
        }
        let title = format!("Fig. 7{tag}: learner's forward/backward steps ({}, agent {rank})", b.name());
        lines(
            &dir.join(format!("fig7{tag}.svg")),
            &title,
            "demo length (steps)",
            "fraction of copy-trial steps",
            &moves,
            (0.0, 1.0),
            None,
        )?;
    }
    Ok(())
}

/// Figs. 5a and 5b: every run's best fitness per generation, phase 1 and phase 2.
fn fitness_figures(dir: &Path, h1: &[Vec<HistoryRow>], h2: &[Vec<HistoryRow>]) -> Result<()> {
    let curves = |h: &[Vec<HistoryRow>]| -> Vec<Series> {
        h.iter()
            .enumerate()
            .map(|(k, rows)| Series {
                name: format!("run {k}"),
                points: rows.iter().map(|r| (r.generation as f64, r.best)).collect(),
            })
            .collect()
    };
    lines(
        &dir.join("fig5a.svg"),
        "Fig. 5a: phase 1, best fitness per generation",
        "generation",
        "fitness",
        &curves(h1),
        (0.0, 1.0),
        Some((0.9, "maximum 0.9")),
    )?;
    lines(
        &dir.join("fig5b.svg"),
        "Fig. 5b: phase 2, best fitness per generation",
        "generation",
        "fitness",
        &curves(h2),
        (0.0, 1.0),
        Some((0.97, "maximum 0.97")),
    )
}

/// `mimic replicate --figures-only DIR`: draws the figures (SVG and PNG) of a published
/// replication (`--publish`'s layout, e.g. `saved/replications/seed-S`) again from what
/// it holds, running nothing and writing nothing else — the histories in
/// `histories/phaseP-run-KK.csv` and agent 0's sweep in `batteries/agent-0.ron`. (A
/// replication's own `report/` is drawn again by `--stage report`.) Returns the figures
/// written.
pub fn redraw_figures(dir: &Path) -> Result<Vec<std::path::PathBuf>> {
    if !dir.join("report.md").is_file() || !dir.join("histories").is_dir() {
        return Err(crate::Error::input(format!(
            "--figures-only {}: not a published replication (report.md and histories/ in it); \
             a replication's own report is drawn again by --stage report",
            dir.display()
        )));
    }
    let figs = dir.to_path_buf();
    let histories = |phase: Phase| -> Result<Vec<Vec<HistoryRow>>> {
        let mut files: Vec<_> = std::fs::read_dir(figs.join("histories"))
            .map_err(|e| crate::Error::input(format!("{}: {e}", figs.join("histories").display())))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                let n = p.file_name().unwrap_or_default().to_string_lossy();
                n.starts_with(&format!("phase{phase}-run-")) && n.ends_with(".csv")
            })
            .collect();
        files.sort();
        files.iter().map(|p| crate::evolve::store::read_history_file(p)).collect()
    };
    let (h1, h2) = (histories(Phase::One)?, histories(Phase::Two)?);
    if h1.is_empty() {
        return Err(crate::Error::input(format!("--figures-only {}: no histories/phase1-run-*.csv", dir.display())));
    }
    fitness_figures(&figs, &h1, &h2)?;
    let mut done = vec!["fig5a", "fig5b"];
    let best = dir.join("batteries").join("agent-0.ron");
    if best.exists() {
        let r: super::batteries::AgentResults = load_ron(&best, "battery results")?;
        sweep_figures(&figs, &r.sweep, 0)?;
        done.extend(["fig6a", "fig6b", "fig7a", "fig7b"]);
    }
    Ok(done.iter().flat_map(|f| ["svg", "png"].map(|e| figs.join(format!("{f}.{e}")))).collect())
}

/// The head of report.md: the title, the plan in one line, whether it is a snapshot, the
/// model settings and the evaluation time.
fn header(md: &mut String, plan: &Plan, h1: &[Vec<HistoryRow>], h2: &[Vec<HistoryRow>]) {
    // (`+ 0.0`: an empty f64 sum is −0.0.)
    let hours = |h: &[Vec<HistoryRow>]| h.iter().flatten().map(|r| r.seconds).sum::<f64>() / 3600.0 + 0.0;
    let done = |h: &[Vec<HistoryRow>]| h.iter().map(|r| r.len() as u64).sum::<u64>();
    let _ = writeln!(md, "# Replication report\n");
    let _ = writeln!(
        md,
        "mimic {} · seed {} · phase 1: {} runs × {} generations · phase 2: {} runs × {} generations · {} seeding genomes · batteries at {} reps (seed {}), sweep {} reps × L 1..{}\n",
        env!("CARGO_PKG_VERSION"), plan.seed, plan.runs_1, plan.generations_1, plan.runs_2, plan.generations_2, plan.seeding, plan.final_reps, plan.battery_seed(), plan.sweep_reps, plan.sweep_max_len
    );
    let (want1, want2) =
        (plan.runs_1 as u64 * plan.generations_1 as u64, plan.runs_2 as u64 * plan.generations_2 as u64);
    if done(h1) < want1 || done(h2) < want2 {
        let _ = writeln!(
            md,
            "**In progress** — a snapshot, not the result: phase 1 has {} of {want1} generations, phase 2 {} of {want2}.\n",
            done(h1),
            done(h2)
        );
    }
    let settings = |c: &crate::config::Config| {
        let d = c.differences_from_default();
        if d.is_empty() {
            "the SPEC defaults (all choices C-1…C-16 at their defaults)".to_string()
        } else {
            d.join(", ")
        }
    };
    match &plan.config_2 {
        None => {
            let _ = writeln!(
                md,
                "Model settings: {}
",
                settings(&plan.config)
            );
        }
        Some(c2) => {
            let _ = writeln!(
                md,
                "Model settings: phase 1: {}; phase 2 and the batteries: {} (the batteries always run the SPEC §9 600-step demo-trial)\n",
                settings(&plan.config),
                settings(c2)
            );
        }
    }
    let _ = writeln!(
        md,
        "Evaluation time (sum of generation times, core-parallel): phase 1 {:.2} h, phase 2 {:.2} h.\n",
        hours(h1),
        hours(h2)
    );
}

/// "## Targets": the paper's targets checked on phase 1's best fitness and the shipping
/// rule's best agent (returned: None before the batteries).
fn targets<'a>(
    md: &mut String,
    plan: &Plan,
    p1_best: &[f64],
    agents: &'a [super::batteries::AgentResults],
) -> Option<&'a super::batteries::AgentResults> {
    let shipped = super::summary::shipped_best(agents);
    let best = shipped.map(|(r, _)| r);
    let t2: Option<Vec<super::targets::T2Row>> =
        best.map(|r| r.table2.rows.iter().map(super::targets::T2Row::of).collect());
    let checks = super::targets::checks(p1_best, best.map(|r| super::targets::table1_cells(&r.table1)), t2.as_deref());
    let which = match shipped {
        Some((r, true)) if r.rank == 0 => "agent 0 of the batteries, which passes the short-demo check".to_string(),
        Some((r, true)) => format!(
            "agent {} of the batteries (phase-2 run {}): the first in the ranking that passes the short-demo check (agent 0 does not)",
            r.rank, r.agent.run
        ),
        Some((_, false)) => "agent 0 of the batteries; no battery agent passes the short-demo check".to_string(),
        None => "not known yet (no batteries)".to_string(),
    };
    let _ = writeln!(
        md,
        "## Targets\n\nThe paper's best, and above it (issue #5). \"Best agent\" is the shipping rule's: the first agent of the batteries' ranking whose antiphototaxis after a 1–2-step demo is ≤ {} in every condition; here {which}. At {} reps.\n\n{}",
        super::summary::SHORT_DEMO_MAX,
        plan.final_reps,
        super::targets::markdown(&checks)
    );
    best
}

/// "## Phase 1": each run's best fitness (Fig. 5a), and the seeding genomes chosen.
fn phase_1(md: &mut String, plan: &Plan, h1: &[Vec<HistoryRow>], selection: Option<&Selection>) {
    let _ = writeln!(md, "## Phase 1\n\n![Fig. 5a](fig5a.svg)\n\n| run | best fitness | generation of best | first > 0.5 | first > 0.8 |\n|---|---|---|---|---|");
    for (k, rows) in h1.iter().enumerate() {
        let best =
            rows.iter().fold(None::<&HistoryRow>, |b, r| if b.is_none_or(|b| r.best > b.best) { Some(r) } else { b });
        if let Some(b) = best {
            let _ = writeln!(
                md,
                "| {k} | {:.4} | {} | {} | {} |",
                b.best,
                b.generation,
                first_at(rows, 0.5),
                first_at(rows, 0.8)
            );
        }
    }
    if let Some(sel) = selection {
        let _ = writeln!(
            md,
            "\nSeeding genomes (fitness ≥ {}, Table 1 S ≥ {} in F and B at {} reps):",
            sel.threshold, sel.check_min_s, plan.check_reps
        );
        for (k, &i) in sel.chosen.iter().enumerate() {
            let c = &sel.candidates[i];
            let _ = writeln!(
                md,
                "- seed {k}: phase-1 run {} (fitness {:.4}, Table 1 S F {:.3} B {:.3})",
                c.run,
                c.fitness.unwrap_or(0.0),
                c.table1_s[0],
                c.table1_s[1]
            );
        }
    }
}

/// "## Phase 2": each run's seeding genome, best fitness and chosen agent with its scores (Fig. 5b).
fn phase_2(md: &mut String, plan: &Plan, h2: &[Vec<HistoryRow>], chosen: &[Option<Candidate>]) {
    let _ = writeln!(
        md,
        "\n## Phase 2\n\n![Fig. 5b](fig5b.svg)\n\nEach run's agent at {} reps: Table 2 S per condition FL FR BL BR, and the no-contact control's S_control where the choice ran it (S_control ≈ S: a cue, not imitation).\n\n| run | seeding genome | best fitness | chosen agent | T1 S F/B | photo S | anti S | anti S_control | score |\n|---|---|---|---|---|---|---|---|---|",
        plan.choose_reps
    );
    for (k, rows) in h2.iter().enumerate() {
        let best = rows.iter().map(|r| r.best).fold(0.0, f64::max);
        if let Some(c) = chosen.get(k).and_then(Option::as_ref) {
            let _ = writeln!(
                md,
                "| {k} | {} | {best:.4} | {} | {:.3}/{:.3} | {} | {} | {} | {:.3} |",
                k as u32 / (plan.runs_2 / plan.seeding),
                c.label,
                c.table1_s[0],
                c.table1_s[1],
                four_cells(&c.table2_s, 0),
                four_cells(&c.table2_s, 4),
                four_cells(&c.table2_s_control, 4),
                c.score
            );
        }
    }
}

/// "## Batteries of the best N agents": each agent's tables, its reproduce commands, and
/// for agent 0 the sweep (its figures are drawn by the caller).
fn batteries(md: &mut String, plan: &Plan, agents: &[super::batteries::AgentResults]) {
    let _ = writeln!(md, "\n## Batteries of the best {} agents\n", plan.best_agents);
    for r in agents {
        let rank = r.rank;
        let _ = writeln!(md, "### Agent {rank}: phase-2 run {}, {}\n", r.agent.run, r.agent.label);
        let _ = writeln!(md, "```\n{}\n{}```\n", report::table1(&r.table1), report::table2(&r.table2));
        let gaps: Vec<String> = r
            .table2
            .rows
            .iter()
            .filter(|x| x.behaviour == Behaviour::Antiphototaxis)
            .map(|x| format!("{} {:.3}", x.condition, x.s - x.s_control.unwrap_or(0.0)))
            .collect();
        let _ = writeln!(md, "Antiphototaxis S − S_control: {}\n", gaps.join(", "));
        let _ = writeln!(
            md,
            "Reproduce (files as `--publish saved/replications/{d}` lays them out):\n\n```\n\
             G=saved/replications/{d}/champions/phase2/agent-{rank}.ron \
             C=saved/replications/{d}/config-2.ron\n\
             mimic post-eval individual --genome $G --config $C --reps {n} --seed {s}\n\
             mimic post-eval social --genome $G --config $C --reps {n} --seed {s} --behaviour both --control\n\
             mimic post-eval decision --genome $G --config $C --reps {n} --seed {s}\n\
             mimic post-eval sweep --genome $G --config $C --reps {sr} --seed {s} --max-len {l}\n```\n",
            n = plan.final_reps,
            s = plan.battery_seed(),
            sr = plan.sweep_reps,
            l = plan.sweep_max_len,
            d = plan.published_name()
        );
        if rank == 0 {
            let _ = writeln!(md, "```\n{}```\n\n![Fig. 6a](fig6a.svg) ![Fig. 6b](fig6b.svg)\n\n![Fig. 7a](fig7a.svg) ![Fig. 7b](fig7b.svg)\n", report::sweep(&r.sweep));
        }
    }
}

/// What report.md is made of, gathered from a replication's own directory (`write`) or
/// from a published one (`write_published`): the same sections from the same records.
struct Inputs {
    h1: Vec<Vec<HistoryRow>>,
    h2: Vec<Vec<HistoryRow>>,
    selection: Option<Selection>,
    /// Each phase-2 run's chosen agent (None: not chosen yet).
    chosen: Vec<Option<Candidate>>,
    /// The battery agents in rank order, each with its decision table where measured.
    agents: Vec<super::batteries::AgentResults>,
    decisions: Vec<Option<super::batteries::Decision>>,
    imitation: Vec<Option<super::imitation::Imitation>>,
    earlier: (Vec<super::earlier::Earlier>, Vec<String>),
}

impl Inputs {
    fn p1_best(&self) -> Vec<f64> {
        self.h1.iter().map(|rows| rows.iter().map(|r| r.best).fold(0.0, f64::max)).collect()
    }
}

/// report.md's text. `base`: the directory `earlier/` paths are named relative to.
fn compose(base: &Path, plan: &Plan, x: &Inputs) -> String {
    let mut md = String::new();
    header(&mut md, plan, &x.h1, &x.h2);
    let p1_best = x.p1_best();
    let best = targets(&mut md, plan, &p1_best, &x.agents);
    md.push_str(&super::earlier::markdown(base, (&x.earlier.0, &x.earlier.1), plan, best));
    phase_1(&mut md, plan, &x.h1, x.selection.as_ref());
    phase_2(&mut md, plan, &x.h2, &x.chosen);
    if !x.agents.is_empty() {
        md.push('\n');
        md.push_str(&super::learnt::markdown(&x.agents, &x.decisions));
    }
    batteries(&mut md, plan, &x.agents);
    if x.imitation.iter().any(Option::is_some) {
        md.push_str(&super::imitation::markdown(plan, &x.imitation));
    }
    md
}

pub(crate) fn write(out: &Path, plan: &Plan, report_events: &mut dyn FnMut(Event)) -> Result<()> {
    report_events(Event::Stage("report: tables, figures and histories in report/".into()));
    let dir = out.join("report");
    let h1 = histories(out, plan, Phase::One)?;
    let h2 = histories(out, plan, Phase::Two)?;
    fitness_figures(&dir, &h1, &h2)?;
    for (phase, h) in [(Phase::One, &h1), (Phase::Two, &h2)] {
        for (k, rows) in h.iter().enumerate() {
            let s = crate::evolve::store::history_text(rows);
            write_atomic(&dir.join("histories").join(format!("phase{phase}-run-{k:02}.csv")), s.as_bytes())?;
        }
    }
    // The battery agents in rank order (the ones now at their rank).
    let agents: Vec<_> = (0..plan.best_agents).map_while(|rank| current_results(out, plan, rank)).collect();
    let x = Inputs {
        h1,
        h2,
        selection: load_ron::<Selection>(&out.join(SELECTION_FILE), "selection").ok(),
        chosen: (0..plan.runs_2).map(|k| load_agent(out, k).ok().map(|a| a.best().clone())).collect(),
        decisions: agents.iter().map(|r| super::batteries::load_decision(out, r.rank, &r.agent)).collect(),
        agents,
        imitation: super::imitation::all_current(out, plan),
        earlier: super::earlier::load_all(out),
    };
    if let Some(r) = x.agents.first().filter(|r| r.rank == 0) {
        sweep_figures(&dir, &r.sweep, 0)?;
    }
    let md = compose(out, plan, &x);
    let summary = super::summary::summary(plan, &x.p1_best(), &x.imitation, &x.agents);
    write_atomic(&dir.join("summary.json"), super::summary::json(&summary).as_bytes())?;
    write_atomic(&dir.join("report.md"), md.as_bytes())?;
    report_events(Event::Note(format!("wrote {}", dir.join("report.md").display())));
    Ok(())
}

/// `mimic replicate --out DIR --report-only`: report.md and summary.json of a published
/// replication (`--publish`'s layout) written again from its own files — histories/,
/// selection.ron, imitation/run-NN.ron (each run's chosen agent and its tables),
/// batteries/agent-K.ron and decision-agent-K.ron, earlier/ — running nothing. The text is
/// the one `--stage report` writes from the replication's own directory (a test checks
/// they are the same bytes); only report.md and summary.json are written. Returns the
/// summary.
pub fn write_published(dir: &Path) -> Result<super::summary::Summary> {
    if !dir.join(super::plan::PLAN_FILE).is_file() || !dir.join("histories").is_dir() {
        return Err(crate::Error::input(format!(
            "--report-only {}: not a published replication (replicate.ron and histories/ in it); \
             a replication's own report is written by --stage report",
            dir.display()
        )));
    }
    let (plan, x) = gather_published(dir)?;
    let md = compose(dir, &plan, &x);
    let summary = super::summary::summary(&plan, &x.p1_best(), &x.imitation, &x.agents);
    write_atomic(&dir.join("summary.json"), super::summary::json(&summary).as_bytes())?;
    write_atomic(&dir.join("report.md"), md.as_bytes())?;
    Ok(summary)
}

/// The report's inputs from a published replication's files.
fn gather_published(dir: &Path) -> Result<(Plan, Inputs)> {
    let plan: Plan = load_ron(&dir.join(super::plan::PLAN_FILE), "replication plan")?;
    let hist = |phase: Phase, n: u32| -> Result<Vec<Vec<HistoryRow>>> {
        (0..n)
            .map(|k| {
                let p = dir.join("histories").join(format!("phase{phase}-run-{k:02}.csv"));
                if p.exists() {
                    crate::evolve::store::read_history_file(&p)
                } else {
                    Ok(vec![])
                }
            })
            .collect()
    };
    let imitation: Vec<Option<super::imitation::Imitation>> =
        (0..plan.runs_2).map(|k| load_ron(&super::imitation::path(dir, k), "imitation result").ok()).collect();
    let agents: Vec<super::batteries::AgentResults> = (0..plan.best_agents)
        .map_while(|k| load_ron(&super::batteries::results_path(dir, k), "battery results").ok())
        .collect();
    let x = Inputs {
        h1: hist(Phase::One, plan.runs_1)?,
        h2: hist(Phase::Two, plan.runs_2)?,
        selection: load_ron::<Selection>(&dir.join(SELECTION_FILE), "selection").ok(),
        chosen: imitation.iter().map(|i| i.as_ref().map(|i| i.agent.clone())).collect(),
        decisions: agents.iter().map(|r| super::batteries::load_decision(dir, r.rank, &r.agent)).collect(),
        agents,
        imitation,
        earlier: super::earlier::load_all(dir),
    };
    Ok((plan, x))
}
