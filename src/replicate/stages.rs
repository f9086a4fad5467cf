//! The pipeline's stages. Each stage's result is a file written atomically; a stage
//! whose file exists (and was made from the generations now planned) is skipped, and
//! evolution runs resume from their checkpoints, so a killed `replicate` continues where
//! it stopped and ends with the same result.

use super::plan::Plan;
use super::Event;
use crate::error::{Error, Result};
use crate::evolve::run::{self, RunSpec};
use crate::evolve::store::{GenomeFile, RunDir};
use crate::phase::Phase;
use std::path::Path;
use std::sync::atomic::AtomicBool;

/// The runs [`evolve_all`] evolves: phase 1's, from random genomes, or phase 2's, each
/// seeded by one of the selection's genomes (`plan.runs_2 / plan.seeding` runs each).
#[derive(Clone, Copy, Debug)]
pub(crate) enum PhaseRuns<'a> {
    One,
    Two { seeding: &'a [GenomeFile] },
}

/// Creates the runs of one phase that do not exist yet, then advances all of them in turns
/// of `plan.chunk` generations until each has `generations` generations.
pub(crate) fn evolve_all(
    out: &Path,
    plan: &Plan,
    which: PhaseRuns,
    only: Option<u32>,
    threads: usize,
    stop: &AtomicBool,
    report: &mut dyn FnMut(Event),
) -> Result<()> {
    let phase = match which {
        PhaseRuns::One => Phase::One,
        PhaseRuns::Two { .. } => Phase::Two,
    };
    // Run k's seeding genome: phase 2's runs take them in blocks of `runs_2 / seeding`.
    let seeded_from = |k: u32| match which {
        PhaseRuns::One => None,
        PhaseRuns::Two { seeding } => Some(&seeding[(k / (plan.runs_2 / plan.seeding)) as usize]),
    };
    let (runs, target) = (plan.runs(phase), plan.generations(phase));
    if let Some(k) = only {
        if k >= runs {
            return Err(Error::input(format!("--task {k}: phase {phase} has runs 0..{}", runs - 1)));
        }
    }
    let mut dirs = vec![];
    for k in (0..runs).filter(|k| only.is_none_or(|o| o == *k)) {
        let seed = plan.run_seed(phase, k);
        let dir = RunDir::new(Plan::dir(out, phase, k));
        if !dir.exists() {
            let seed_genome = seeded_from(k).cloned();
            let spec = RunSpec { phase, seed, generations: target, config: plan.config_of(phase).clone(), seed_genome };
            run::create(&dir, &spec)?;
        } else {
            let info = dir.load_info()?;
            let seeded_by = seeded_from(k).map(|g| &g.genes);
            let other_seed = info.seed_genome.as_ref().map(|g| &g.genes) != seeded_by;
            if info.seed != seed || info.phase != phase || info.config != *plan.config_of(phase) || other_seed {
                return Err(Error::input(format!(
                    "{}: holds a run that does not belong to this replication (seed {}, phase {}{})",
                    dir.path.display(),
                    info.seed,
                    info.phase,
                    if other_seed { ", seeded by another genome than the current seeding genomes" } else { "" }
                )));
            }
        }
        dirs.push((k, dir));
    }
    report(Event::Stage(format!("phase {phase}: {runs} runs × {target} generations, in turns of {}", plan.chunk)));
    // Turns go to the run with the fewest generations done (the lowest index on a tie), so
    // the runs stay level however often the replication is stopped and resumed. Each
    // run's result depends only on its own checkpoint, never on this order.
    loop {
        let mut behind: Option<(u32, &u32, &RunDir)> = None;
        for (k, dir) in &dirs {
            let info = dir.load_info()?;
            let done = dir.load_checkpoint(&info)?.generations_done;
            if done < target && behind.is_none_or(|(d, _, _)| done < d) {
                behind = Some((done, k, dir));
            }
        }
        let Some((done, k, dir)) = behind else { return Ok(()) };
        let pause = (done + plan.chunk).min(target);
        run::run_partial(dir, threads, Some(target), Some(pause), stop, |p| {
            report(Event::Generation { phase, run: *k, progress: *p })
        })?;
    }
}
