//! A replication's agent files name a genome: a phase-2 run's choice (`agent.ron`, its
//! chosen candidate) and a battery result (`batteries/agent-K.ron`). `--genome` accepts
//! them beside plain genome files, so an agent can be traced or post-evaluated straight
//! from a replication that is not published yet — with the replication's phase-2 model
//! settings, as its batteries ran it.

use super::batteries::AgentResults;
use super::plan::{Plan, PLAN_FILE};
use super::select::choose::AgentChoice;
use crate::config::Config;
use crate::error::{Error, Result};
use crate::evolve::store::{load_genome, GenomeFile};
use crate::io::load_ron;
use crate::phase::Phase;
use std::path::Path;

/// A genome file (no settings; `false`), or the genome of a replication's agent file
/// (`true`) with the phase-2 settings of the nearest enclosing replication (None if there
/// is none). A file that is neither gets the genome file's error. `--genome` is resolved
/// by `genome_source::GenomeSource::resolve`, which calls this for a path that is a file.
pub(crate) fn load(path: &Path) -> Result<(GenomeFile, Option<Config>, bool)> {
    crate::io::check_regular(path, "genome")?;
    let plain = match load_genome(path) {
        Ok(g) => return Ok((g, None, false)),
        Err(e) => e,
    };
    let Ok(text) = std::fs::read_to_string(path) else { return Err(plain) };
    let bad = |what: &str, e: ron::error::SpannedError| crate::io::ron_error(path, what, &e);
    let g = if text.contains("table1:") {
        ron::from_str::<AgentResults>(&text).map_err(|e| bad("battery results file", e))?.agent.genome
    } else if text.contains("candidates:") {
        let c = ron::from_str::<AgentChoice>(&text).map_err(|e| bad("agent choice file", e))?;
        let chosen = c.candidates.get(c.chosen).ok_or_else(|| {
            Error::input(format!(
                "{}: agent choice names candidate {} of {}",
                path.display(),
                c.chosen,
                c.candidates.len()
            ))
        })?;
        chosen.genome.clone()
    } else {
        return Err(plain);
    };
    Ok((g, replication_config(path, Phase::Two)?, true))
}

/// The settings of `phase` of the nearest replication enclosing `path` (a replicate.ron
/// among its four nearest ancestors), or None outside any replication.
pub(crate) fn replication_config(path: &Path, phase: Phase) -> Result<Option<Config>> {
    let plan = path.ancestors().skip(1).take(4).map(|d| d.join(PLAN_FILE)).find(|p| p.exists());
    match plan {
        Some(p) => Ok(Some(load_ron::<Plan>(&p, "replication plan")?.config_of(phase).clone())),
        None => Ok(None),
    }
}
