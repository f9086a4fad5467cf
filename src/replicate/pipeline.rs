//! The order of the stages, and running one stage (or one task of it) on its own — the
//! unit a job array runs.

use super::plan::Plan;
use super::stages::{self, Event};
use crate::error::{Error, Result};
use std::path::Path;
use std::sync::atomic::AtomicBool;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    Phase1,
    Select,
    Phase2,
    Choose,
    Batteries,
    Report,
}

impl Stage {
    pub const ALL: [Stage; 6] =
        [Stage::Phase1, Stage::Select, Stage::Phase2, Stage::Choose, Stage::Batteries, Stage::Report];
    pub fn parse(s: &str) -> Option<Stage> {
        Stage::ALL.into_iter().find(|st| st.name() == s)
    }
    pub fn name(self) -> &'static str {
        match self {
            Stage::Phase1 => "phase1",
            Stage::Select => "select",
            Stage::Phase2 => "phase2",
            Stage::Choose => "choose",
            Stage::Batteries => "batteries",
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

pub fn run_stage(
    out: &Path,
    plan: &Plan,
    stage: Stage,
    task: Option<u32>,
    threads: usize,
    stop: &AtomicBool,
    report: &mut dyn FnMut(Event),
) -> Result<()> {
    match stage {
        Stage::Phase1 => stages::evolve_all(out, plan, 1, &[], task, threads, stop, report),
        _ => Err(Error::input(format!("stage {} is not available in this build yet", stage.name()))),
    }
}
