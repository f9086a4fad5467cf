//! `mimic evolve`: start or resume a run directory.

use mimic::evolve::run::{self, RunSpec};
use mimic::evolve::store::{load_genome, load_ron, RunDir};
use mimic::{Config, Error, Result};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// 1 (individual learning) or 2 (social learning).
    #[arg(long, conflicts_with = "resume")]
    phase: Option<u8>,
    /// Base seed of the run.
    #[arg(long, conflicts_with = "resume")]
    seed: Option<u64>,
    /// Derive this run's seed from --seed and this index (for arrays of runs).
    #[arg(long, conflicts_with = "resume")]
    run_index: Option<u64>,
    /// Generations to evaluate in total (with --resume: the new total).
    #[arg(long)]
    generations: Option<u32>,
    /// Run directory to create.
    #[arg(long, conflicts_with = "resume")]
    out: Option<PathBuf>,
    /// Phase 2: the phase-1 genome whose mutants form generation 0.
    #[arg(long, conflicts_with = "resume")]
    seed_genome: Option<PathBuf>,
    /// Model settings (RON `Config`); unnamed settings keep the SPEC defaults.
    #[arg(long, conflicts_with = "resume")]
    config: Option<PathBuf>,
    /// Continue the run in this directory where it stopped.
    #[arg(long)]
    resume: Option<PathBuf>,
    /// Worker threads (results do not depend on it).
    #[arg(long)]
    threads: Option<usize>,
    /// No progress lines.
    #[arg(long)]
    quiet: bool,
}

pub fn main(a: Args) -> Result<()> {
    let threads = super::check_threads(a.threads.unwrap_or_else(super::default_threads))?;
    let dir = match &a.resume {
        Some(d) => {
            let dir = RunDir::new(d);
            dir.load_info()?;
            dir
        }
        None => {
            let out = a.out.clone().ok_or_else(|| Error::input("evolve needs --out DIR (or --resume DIR)"))?;
            let phase = a.phase.ok_or_else(|| Error::input("evolve needs --phase 1|2"))?;
            let base = a.seed.ok_or_else(|| Error::input("evolve needs --seed S"))?;
            let seed = match a.run_index {
                Some(k) => mimic::rng::run_seed(base, k),
                None => base,
            };
            let generations = a.generations.ok_or_else(|| Error::input("evolve needs --generations G"))?;
            let config: Config = match &a.config {
                Some(p) => load_ron(p, "config")?,
                None => Config::default(),
            };
            let seed_genome = a.seed_genome.as_deref().map(load_genome).transpose()?;
            if let Some(g) = &seed_genome {
                if g.phase == Some(2) {
                    return Err(Error::input(format!(
                        "{}: is a phase-2 genome; phase 2 is seeded with a phase-1 genome",
                        a.seed_genome.as_ref().unwrap().display()
                    )));
                }
            }
            let dir = RunDir::new(&out);
            run::create(&dir, &RunSpec { phase, seed, generations, config, seed_genome })?;
            dir
        }
    };
    let stop = super::stop_flag();
    let quiet = a.quiet;
    let cp = run::run(&dir, threads, a.generations, &stop, |p| {
        if !quiet {
            eprintln!("{}", p.line());
        }
    })?;
    if !quiet {
        let b = cp.best.as_ref().and_then(|b| b.fitness).unwrap_or(0.0);
        eprintln!("done: {} generations, best fitness {b:.4}, files in {}", cp.generations_done, dir.path.display());
    }
    Ok(())
}
