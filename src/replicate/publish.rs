//! `mimic replicate --publish TO`: copy what a replication has finished into one
//! replication's directory, laid out like the repo's `saved/replications/seed-S/` — the
//! seeding genomes (`champions/phase1/`), the best phase-2 agents (`champions/phase2/`),
//! every phase-2 run's agent (`agents/`), the decision tables (`batteries/`),
//! and, directly in `TO`, the report with its figures, fitness histories, batteries,
//! configs, plan, selection and earlier settings. Only what is done is copied; the rest
//! is named as missing. A maintainer's act: no normal run writes `saved/`.

use super::batteries::{current_results, write_csvs};
use super::plan::{Plan, PLAN_FILE};
use super::select::seeding::{load_seeding, SELECTION_FILE};
use super::Event;
use crate::error::{Error, Result};
use crate::io::{save_ron, write_atomic};
use crate::phase::Phase;
use std::path::Path;

/// What was copied, for the closing line.
#[derive(Debug, Default, PartialEq)]
pub struct Published {
    pub(crate) seeding: usize,
    pub(crate) agents: usize,
    pub(crate) report_files: usize,
}

fn read(p: &Path) -> Result<Vec<u8>> {
    std::fs::read(p).map_err(|e| Error::io(p, e))
}

fn copy_tree(from: &Path, to: &Path, n: &mut usize) -> Result<()> {
    let Ok(entries) = std::fs::read_dir(from) else { return Ok(()) };
    let mut entries: Vec<_> = entries.filter_map(|e| e.ok()).map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        let name = p.file_name().unwrap_or_default();
        if name.to_string_lossy().starts_with('.') {
            continue; // temp files of an interrupted write
        }
        if p.is_dir() {
            copy_tree(&p, &to.join(name), n)?;
        } else {
            write_atomic(&to.join(name), &read(&p)?)?;
            *n += 1;
        }
    }
    Ok(())
}

/// Whether `to` can take a published replication: it and the subdirectories publish
/// writes are directories or do not exist yet. Checked before anything is written (the
/// report and the plan included).
pub fn check_target(to: &Path) -> Result<()> {
    let subdirs = [
        "champions",
        "champions/phase1",
        "champions/phase2",
        "batteries",
        "histories",
        super::earlier::EARLIER_DIR,
        super::imitation::DIR,
        "agents",
    ];
    for d in std::iter::once(to.to_path_buf()).chain(subdirs.iter().map(|d| to.join(d))) {
        if d.exists() && !d.is_dir() {
            return Err(Error::input(format!(
                "--publish {}: {} is not a directory (publish writes one replication's directory there)",
                to.display(),
                d.display()
            )));
        }
    }
    Ok(())
}

/// Writes the report (so it is current), then copies into `to`.
pub fn publish(out: &Path, plan: &Plan, to: &Path, report: &mut dyn FnMut(Event)) -> Result<Published> {
    check_target(to)?;
    super::report::write(out, plan, report)?;
    let mut done = Published::default();
    match load_seeding(out, plan) {
        Ok(seeds) => {
            for (k, g) in seeds.iter().enumerate() {
                save_ron(&to.join("champions/phase1").join(format!("seed-{k}.ron")), g)?;
            }
            done.seeding = seeds.len();
        }
        Err(_) => report(Event::Note("no seeding genomes yet (stage select not done)".into())),
    }
    for rank in 0..plan.best_agents {
        let Some(r) = current_results(out, plan, rank) else {
            report(Event::Note(format!("agent {rank}: no battery results of the agent now at this rank yet")));
            continue;
        };
        // The tables of exactly these results (not whatever CSVs lie beside them).
        let bat = to.join("batteries");
        write_csvs(&bat, &r)?;
        save_ron(&bat.join(format!("agent-{rank}.ron")), &r)?;
        done.report_files += 4;
        // Its decision table, if it is of this agent (RON, CSV and text).
        if super::batteries::load_decision(out, rank, &r.agent).is_some() {
            for ext in ["ron", "csv", "txt"] {
                let name = format!("decision-agent-{rank}.{ext}");
                write_atomic(&bat.join(&name), &read(&out.join("batteries").join(&name))?)?;
                done.report_files += 1;
            }
        }
        let mut g = r.agent.genome.clone();
        g.note = format!(
            "phase-2 agent {rank} of replication seed {}: run {}, {} (choice score {:.4})",
            plan.seed, r.agent.run, r.agent.label, r.agent.score
        );
        save_ron(&to.join("champions/phase2").join(format!("agent-{rank}.ron")), &g)?;
        done.agents += 1;
    }
    copy_tree(&out.join("report"), to, &mut done.report_files)?;
    copy_tree(&out.join(super::earlier::EARLIER_DIR), &to.join(super::earlier::EARLIER_DIR), &mut done.report_files)?;
    copy_tree(&out.join(super::imitation::DIR), &to.join(super::imitation::DIR), &mut done.report_files)?;
    // Every phase-2 run's agent as a genome file (agents/run-NN.ron).
    copy_tree(&out.join("agents"), &to.join("agents"), &mut done.report_files)?;
    for phase in Phase::ALL {
        save_ron(&to.join(format!("config-{phase}.ron")), plan.config_of(phase))?;
        done.report_files += 1;
    }
    for f in [PLAN_FILE, SELECTION_FILE] {
        if out.join(f).exists() {
            write_atomic(&to.join(f), &read(&out.join(f))?)?;
            done.report_files += 1;
        }
    }
    report(Event::Note(format!(
        "published to {}: {} seeding genomes, {} phase-2 agents, {} report files",
        to.display(),
        done.seeding,
        done.agents,
        done.report_files
    )));
    Ok(done)
}
