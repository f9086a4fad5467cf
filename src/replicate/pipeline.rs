//! The order of the stages, and running one stage (or one task of it) on its own — the
//! unit a job array runs.

use super::plan::Plan;
use super::stages::{self, PhaseRuns};
use super::Event;
use super::{batteries, select};
use crate::error::{Error, Result};
use std::path::Path;
use std::sync::atomic::AtomicBool;

/// A stage of the replication pipeline, in the order they run (`mimic replicate --stage`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// The phase-1 runs (individual learning).
    Phase1,
    /// Choosing phase 2's seeding genomes from the phase-1 runs.
    Select,
    /// The phase-2 runs (social learning), seeded with the selected genomes.
    Phase2,
    /// Choosing each phase-2 run's best agent.
    Choose,
    /// The full batteries (Table 1, Table 2, the sweep, the decision table) of the best agents.
    Batteries,
    /// Measuring which phase-2 runs' agents imitate (Table 2 with both controls).
    Imitation,
    /// Writing the report.
    Report,
}

impl Stage {
    pub(crate) const ALL: [Stage; 7] =
        [Stage::Phase1, Stage::Select, Stage::Phase2, Stage::Choose, Stage::Batteries, Stage::Imitation, Stage::Report];
    /// The stage named `s` (as [`Stage::name`] writes it), if any.
    pub fn parse(s: &str) -> Option<Stage> {
        Stage::ALL.into_iter().find(|st| st.name() == s)
    }
    /// The stage's name on the command line and in messages (`phase1`, `select`, …).
    pub fn name(self) -> &'static str {
        match self {
            Stage::Phase1 => "phase1",
            Stage::Select => "select",
            Stage::Phase2 => "phase2",
            Stage::Choose => "choose",
            Stage::Batteries => "batteries",
            Stage::Imitation => "imitation",
            Stage::Report => "report",
        }
    }
}

/// Every stage in order; each skips what is already done.
pub fn run_all(
    out: &Path,
    plan: &Plan,
    threads: usize,
    stop: &AtomicBool,
    report: &mut dyn FnMut(Event),
) -> Result<()> {
    for s in Stage::ALL {
        run_stage(out, plan, s, None, threads, stop, report)?;
    }
    Ok(())
}

/// Runs one stage of the plan in `out`, or with `task` only that task of it (one run, one agent: a
/// Slurm array task); skips what is already done.
pub fn run_stage(
    out: &Path,
    plan: &Plan,
    stage: Stage,
    task: Option<u32>,
    threads: usize,
    stop: &AtomicBool,
    report: &mut dyn FnMut(Event),
) -> Result<()> {
    let each = |n: u32| -> Vec<u32> { task.map_or((0..n).collect(), |t| vec![t]) };
    let check = |n: u32| -> Result<()> {
        match task {
            Some(t) if t >= n => {
                Err(Error::input(format!("--task {t}: stage {} has tasks 0..{}", stage.name(), n - 1)))
            }
            _ => Ok(()),
        }
    };
    match stage {
        Stage::Phase1 | Stage::Select if plan.phase1_from.is_some() => {
            if stage == Stage::Select && !select::seeding::selection_is_current(out, plan) {
                return Err(Error::input(format!(
                    "select: this replication reuses the phase 1 of {} but holds no {} and seeding genomes from it",
                    plan.phase1_from.as_deref().unwrap_or("?"),
                    select::seeding::SELECTION_FILE
                )));
            }
            report(Event::Note(format!(
                "{}: reused from {}",
                stage.name(),
                plan.phase1_from.as_deref().unwrap_or("?")
            )));
            Ok(())
        }
        Stage::Phase1 => stages::evolve_all(out, plan, PhaseRuns::One, task, threads, stop, report),
        Stage::Select => select::seeding::seeding(out, plan, threads, stop, report),
        Stage::Phase2 => {
            if !select::seeding::selection_is_current(out, plan) {
                return Err(Error::input(format!(
                    "phase2: run stage select first (no {} made from {} phase-1 generations)",
                    select::seeding::SELECTION_FILE,
                    plan.generations_1
                )));
            }
            let seeding = select::seeding::load_seeding(out, plan)
                .map_err(|e| Error::input(format!("phase2: run stage select first ({e})")))?;
            stages::evolve_all(out, plan, PhaseRuns::Two { seeding: &seeding }, task, threads, stop, report)
        }
        Stage::Choose => {
            check(plan.runs_2)?;
            report(Event::Stage(format!(
                "choose: each phase-2 run's best agent by post-evaluation ({} reps)",
                plan.choose_reps
            )));
            each(plan.runs_2).into_iter().try_for_each(|k| select::choose::choose(out, plan, k, threads, stop, report))
        }
        Stage::Batteries => {
            check(plan.best_agents)?;
            each(plan.best_agents).into_iter().try_for_each(|k| batteries::run(out, plan, k, threads, stop, report))
        }
        Stage::Imitation => {
            check(plan.runs_2)?;
            each(plan.runs_2).into_iter().try_for_each(|k| super::imitation::run(out, plan, k, threads, stop, report))
        }
        Stage::Report => super::report::write(out, plan, report),
    }
}
