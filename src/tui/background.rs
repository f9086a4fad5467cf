//! A battery the lab hands to the background when the user quits during it (`q`, then
//! `d`): the battery's request — which battery, the genome with the settings it runs
//! under, repetitions, demonstrator, seed — is written to `results/background-SECS.ron`,
//! and a detached `mimic tui --finish-battery FILE` (this same executable, its own process
//! group, output in `results/background-SECS.log`) runs it from the start and saves its
//! table where the lab keeps finished batteries (`saved_results`), so the next lab shows
//! it. The table has the bits the lab would have shown: the same genome, settings, seed and
//! repetitions give the same counts whatever runs them.

use super::batteries::{self, Battery};
use super::job::JobProgress;
use super::shipped::NamedGenome;
use mimic::config::Config;
use mimic::evolve::store::GenomeFile;
use mimic::io::{load_ron, save_ron};
use mimic::model::Model;
use mimic::task::demo::Demonstrator;
use mimic::{Error, Result};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::Mutex;

/// What a background battery runs: everything `batteries::make` takes, with the genome
/// and its settings written out (the lab's genome list is not there to look it up in).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Handoff {
    pub battery: Battery,
    /// The genome's name in the lab (`shipped/7021-controls/agent-3`, `run/NAME`, …).
    pub name: String,
    pub genome: GenomeFile,
    /// The settings it runs under (its replication's or run's, as in the lab).
    pub config: Config,
    pub reps: u64,
    pub demonstrator: Demonstrator,
    pub seed: u64,
}

impl Handoff {
    pub fn new(battery: Battery, g: &NamedGenome, reps: u64, demonstrator: Demonstrator, seed: u64) -> Self {
        Handoff {
            battery,
            name: g.name.clone(),
            genome: g.file.clone(),
            config: g.model.cfg.clone(),
            reps,
            demonstrator,
            seed,
        }
    }
}

/// Writes `h` to `base/results/background-SECS.ron` (SECS: now, in seconds; a later
/// number if that file exists) and returns its path.
pub fn write(base: &Path, h: &Handoff) -> Result<PathBuf> {
    let dir = super::saved_results::dir(base);
    let mut secs = mimic::io::unix_now();
    let mut path = dir.join(format!("background-{secs}.ron"));
    while path.exists() {
        secs += 1;
        path = dir.join(format!("background-{secs}.ron"));
    }
    save_ron(&path, h)?;
    Ok(path)
}

/// Starts `mimic tui --finish-battery FILE` detached from the lab (its own process group,
/// so neither the lab's exit nor the terminal's hangup reaches it), stdin from
/// /dev/null, stdout and stderr to FILE's `.log`. Returns its pid and the log's path.
pub fn spawn(file: &Path) -> Result<(u32, PathBuf)> {
    let log_path = file.with_extension("log");
    let log = std::fs::File::create(&log_path).map_err(|e| Error::io(&log_path, e))?;
    let args = ["tui".as_ref(), "--finish-battery".as_ref(), file.as_os_str()];
    let what = format!("mimic tui --finish-battery {}", file.display());
    Ok((super::detached::spawn(&args, log, &log_path, &what)?, log_path))
}

/// Runs the battery `file` asks for (`mimic tui --finish-battery FILE`) and saves its table
/// in FILE's directory (the lab's `results/`), then removes FILE. SIGTERM or SIGINT
/// (`stop`) cancels it, and FILE stays so that it can be run again. Returns where the
/// table went.
pub fn finish(file: &Path, stop: &AtomicBool) -> Result<PathBuf> {
    let h: Handoff = load_ron(file, "background battery")?;
    let model =
        Model::new(h.config.clone()).map_err(|e| Error::input(format!("{}: its settings: {e}", file.display())))?;
    let g = NamedGenome { name: h.name.clone(), file: h.genome.clone(), model, verdict: None };
    let mut job = batteries::make(h.battery, &g, h.reps, h.demonstrator, h.seed)
        .map_err(|e| Error::input(format!("{}: {e}", file.display())))?;
    let name = job.name();
    eprintln!("{name}: {} repetitions, seed {}", h.reps, h.seed);
    let t = job.run(&Mutex::new(JobProgress::default()), stop).map_err(|e| match e.as_str() {
        "cancelled" => Error::Stopped,
        _ => Error::system(format!("{name}: {e}")),
    })?;
    // `results/` is the base's; the table is saved as the lab saves a finished battery.
    let results = file.parent().unwrap_or(Path::new("."));
    let base = results.parent().unwrap_or(Path::new("."));
    let secs = mimic::io::unix_now();
    let saved = super::saved_results::save(base, &t, secs)?;
    std::fs::remove_file(file).map_err(|e| Error::io(file, e))?;
    eprintln!("{name}: done, table in {}", saved.display());
    Ok(saved)
}
