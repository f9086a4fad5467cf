//! What a `--genome` (or `--seed-genome`) path names, resolved one way for every command:
//! a genome file (RON `GenomeFile`, or a bare list of genes), a run directory (its best.ron,
//! with its run.ron's settings), or a replication's agent file (phase2/run-NN/agent.ron,
//! batteries/agent-K.ron, with the replication's phase-2 settings: `replicate::agent_genome`).

use crate::config::{Config, Kernel};
use crate::error::{Error, Result};
use crate::evolve::store::{load_config, load_genome, GenomeFile, RunDir, BEST_FILE};
use crate::phase::Phase;
use std::path::Path;

/// Which of the three forms a path was.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GenomeSource {
    /// A genome file: no settings come with it.
    File,
    /// A run directory of this phase: its best.ron.
    RunDir { phase: Phase },
    /// A replication's agent file (inside a replication or not).
    Agent,
}

/// A resolved `--genome`: the genome, the settings that came with it (None for a plain
/// genome file, or an agent file outside any replication), and its form.
#[derive(Clone, Debug)]
pub struct Resolved {
    pub genome: GenomeFile,
    pub config: Option<Config>,
    pub source: GenomeSource,
}

impl GenomeSource {
    /// Resolves `path`; every error is one line naming the path and what is wrong.
    pub fn resolve(path: &Path) -> Result<Resolved> {
        if path.is_dir() {
            let dir = RunDir::new(path);
            let info = dir.load_info()?;
            let best = dir.file(BEST_FILE);
            if !best.exists() {
                return Err(Error::input(format!("{}: run has no {BEST_FILE} yet", path.display())));
            }
            let genome = load_genome(&best)?;
            return Ok(Resolved {
                genome,
                config: Some(info.config),
                source: GenomeSource::RunDir { phase: info.phase },
            });
        }
        let (genome, config, agent) = crate::replicate::agent_genome::load(path)?;
        Ok(Resolved { genome, config, source: if agent { GenomeSource::Agent } else { GenomeSource::File } })
    }
}

impl Resolved {
    /// The settings to run the genome under: `config` (a RON `Config` file) if given, else
    /// the settings that came with the genome, else the SPEC defaults; `kernel` last.
    pub fn settings(&self, config: Option<&Path>, kernel: Option<Kernel>) -> Result<Config> {
        let mut cfg = match (config, &self.config) {
            (Some(p), _) => load_config(p)?,
            (None, Some(c)) => c.clone(),
            (None, None) => Config::default(),
        };
        if let Some(k) = kernel {
            cfg.kernel = k;
        }
        Ok(cfg)
    }
}
