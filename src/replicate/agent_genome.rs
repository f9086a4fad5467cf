//! A replication's agent files name a genome: a phase-2 run's choice (`agent.ron`, its
//! chosen candidate) and a battery result (`batteries/agent-K.ron`). `--genome` accepts
//! them beside plain genome files, so an agent can be traced or post-evaluated straight
//! from a replication that is not published yet.

use super::batteries::AgentResults;
use super::select::AgentChoice;
use crate::brain::genome::Genome;
use crate::error::{Error, Result};
use crate::evolve::store::{load_genome, GenomeFile};
use std::path::Path;

/// A genome file, or the genome of a replication's agent file. A file that is neither
/// gets the genome file's error.
pub fn load(path: &Path) -> Result<GenomeFile> {
    let plain = match load_genome(path) {
        Ok(g) => return Ok(g),
        Err(e) => e,
    };
    let Ok(text) = std::fs::read_to_string(path) else { return Err(plain) };
    let g = if let Ok(r) = ron::from_str::<AgentResults>(&text) {
        r.agent.genome
    } else if let Ok(c) = ron::from_str::<AgentChoice>(&text) {
        let chosen = c.candidates.get(c.chosen).ok_or_else(|| {
            Error::input(format!("{}: agent choice names candidate {} of {}", path.display(), c.chosen, c.candidates.len()))
        })?;
        chosen.genome.clone()
    } else {
        return Err(plain);
    };
    Genome::check(&g.genes.0).map_err(|e| Error::input(format!("{}: {e}", path.display())))?;
    Ok(g)
}
