//! What a `--genome` (or `--seed-genome`) path names, resolved one way for every command:
//! a genome file (RON `GenomeFile`, or a bare list of genes), a run directory (its best.ron,
//! with its run.ron's settings), or a replication's agent file (phase2/run-NN/agent.ron,
//! batteries/agent-K.ron, with the replication's phase-2 settings: `replicate::agent_genome`).
//!
//! A genome file comes with the settings it was evolved under when it sits where mimic
//! put it: beside a run.ron (a run's best.ron), or inside a replication (a published
//! replication's champions/phase1/seed-K.ron and champions/phase2/agent-K.ron), with the
//! replication's settings of the phase the file records. Elsewhere it comes with none.
//! A controller exported as JSON (`mimic export --format json`) comes with the settings it
//! records: the same genome file and settings, bit for bit, as the genome it was made from.

use crate::config::{Config, Kernel};
use crate::error::{Error, Result};
use crate::evolve::store::{load_config, load_genome, GenomeFile, RunDir, BEST_FILE, RUN_FILE};
use crate::phase::Phase;
use std::path::Path;

/// Which of the three forms a path was.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GenomeSource {
    /// A genome file (with the settings of the run or replication it sits in, if any).
    File,
    /// A run directory of this phase: its best.ron.
    RunDir {
        /// The phase whose run directory it is.
        phase: Phase,
    },
    /// A replication's agent file (inside a replication or not).
    Agent,
    /// A JSON export (`export::json`), with the settings it records.
    Exported,
}

impl GenomeSource {
    /// What the form is called (an export records it).
    pub fn name(self) -> &'static str {
        match self {
            GenomeSource::File => "genome file",
            GenomeSource::RunDir { .. } => "run directory",
            GenomeSource::Agent => "agent file",
            GenomeSource::Exported => "exported controller",
        }
    }
}

/// A resolved `--genome`: the genome, the settings that came with it (None for a genome
/// or agent file outside any run or replication), and its form.
#[derive(Clone, Debug)]
pub struct Resolved {
    /// The genome, with what its file says of it.
    pub genome: GenomeFile,
    pub(crate) config: Option<Config>,
    /// The form `--genome` named.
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
        let text = crate::io::read_text(path, "genome")?;
        if crate::export::json::looks_like(&text) {
            let (genome, config) = crate::export::json::read(&text).map_err(|e| e.context(path.display()))?;
            return Ok(Resolved { genome, config: Some(config), source: GenomeSource::Exported });
        }
        let (genome, config, agent) = crate::replicate::agent_genome::load(path)?;
        if agent {
            return Ok(Resolved { genome, config, source: GenomeSource::Agent });
        }
        let config = settings_beside(path, &genome)?;
        Ok(Resolved { genome, config, source: GenomeSource::File })
    }
}

/// The settings of a genome file that sits in a run directory (a run.ron beside it), or
/// in a replication and records its phase (that phase's settings of the replication).
fn settings_beside(path: &Path, genome: &GenomeFile) -> Result<Option<Config>> {
    let dir = path.parent().unwrap_or(Path::new("."));
    let run = RunDir::new(if dir.as_os_str().is_empty() { Path::new(".") } else { dir });
    if run.file(RUN_FILE).exists() {
        return Ok(Some(run.load_info()?.config));
    }
    Ok(match genome.phase {
        Some(phase) => crate::replicate::agent_genome::replication_config(path, phase)?,
        None => None,
    })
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
