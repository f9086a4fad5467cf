//! `mimic evolve`: start or resume a run directory.

use mimic::config::Kernel;
use mimic::evolve::run::{self, RunSpec};
use mimic::evolve::store::{load_config, RunDir};
use mimic::genome_source::GenomeSource;
use mimic::{Config, Error, Phase, Result};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// 1 (individual learning) or 2 (social learning).
    #[arg(long)]
    phase: Option<Phase>,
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
    /// Phase 2: the phase-1 genome whose mutants form generation 0. The same forms as
    /// --genome elsewhere: a genome file (RON), a run directory (its best.ron), or a
    /// replication's agent file (phase2/run-NN/agent.ron, batteries/agent-K.ron); it must
    /// be a phase-1 genome, and the settings that come with it are not used (--config).
    #[arg(long)]
    seed_genome: Option<PathBuf>,
    /// Model settings (RON `Config`); unnamed settings keep the SPEC defaults.
    #[arg(long, conflicts_with = "resume")]
    config: Option<PathBuf>,
    /// The simulation kernel of a new run: batched-f32 (default), batched (its controller
    /// in f64) or scalar (libm's sincos/atan2, the bits of runs made before the
    /// setting); docs/model.md, "Kernels". A run is resumed under
    /// the kernel it was made with (recorded in its run.ron).
    #[arg(long)]
    kernel: Option<Kernel>,
    /// Continue the run in this directory where it stopped.
    #[arg(long)]
    resume: Option<PathBuf>,
    #[command(flatten)]
    threads: super::Threads,
    /// No progress lines.
    #[arg(long)]
    quiet: bool,
}

/// A seeding genome: whatever `--genome` takes (`GenomeSource::resolve`), if it is a
/// phase-1 genome; the settings that came with it are not the new run's.
fn seed_genome_file(p: &std::path::Path) -> Result<mimic::evolve::store::GenomeFile> {
    // A run directory's own errors (no best.ron yet, …) name the flag, as they did.
    let r = GenomeSource::resolve(p).map_err(|e| match e {
        Error::Input(m) if p.is_dir() => Error::input(format!("--seed-genome: {m}")),
        e => e,
    })?;
    match r.source {
        GenomeSource::RunDir { phase: phase @ Phase::Two } => Err(Error::input(format!(
            "--seed-genome: {} is a phase-{phase} run; phase 2 is seeded with a phase-1 genome",
            p.display()
        ))),
        GenomeSource::Agent => Err(Error::input(format!(
            "--seed-genome: {} is a replication's phase-2 agent; phase 2 is seeded with a phase-1 genome",
            p.display()
        ))),
        _ => Ok(r.genome),
    }
}

pub fn main(a: Args) -> Result<()> {
    let threads = a.threads.get()?;
    let dir = match &a.resume {
        Some(d) => {
            // Check everything the run will read before anything is rewritten (`run`
            // saves a new total into run.ron before it loads the checkpoint).
            let dir = RunDir::new(d);
            let info = dir.load_info()?;
            if let Some(p) = a.phase {
                return Err(Error::input(if p == info.phase {
                    format!("--resume continues {} as it started; drop --phase", d.display())
                } else {
                    format!(
                        "--phase {p} with --resume: {} holds a phase-{} run; resume it without --phase, or start a phase-{p} run with --out",
                        d.display(),
                        info.phase
                    )
                }));
            }
            if a.seed_genome.is_some() {
                return Err(Error::input(format!(
                    "--seed-genome with --resume: {} keeps the seed genome it started from; start a new run with --out",
                    d.display()
                )));
            }
            if let Some(k) = a.kernel {
                if k != info.config.kernel {
                    return Err(Error::input(format!(
                        "--kernel {}: {} was made under the {} kernel and resumes only under it (mixing two kernels in one run would mix two models); drop --kernel, or start a new run with --out",
                        k.name(),
                        d.display(),
                        info.config.kernel.name()
                    )));
                }
            }
            let cp = dir.load_checkpoint(&info)?;
            dir.load_history(cp.generations_done)?;
            if let Some(g) = a.generations {
                if g < cp.generations_done {
                    return Err(Error::input(format!(
                        "--generations {g} is below the {} generations {} has already done",
                        cp.generations_done,
                        d.display()
                    )));
                }
            }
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
            if generations == 0 {
                return Err(Error::input("--generations must be at least 1 for a new run"));
            }
            let mut config: Config = match &a.config {
                Some(p) => load_config(p)?,
                None => Config::default(),
            };
            if let Some(k) = a.kernel {
                config.kernel = k;
            }
            let seed_genome = a.seed_genome.as_deref().map(seed_genome_file).transpose()?;
            if let Some(g) = &seed_genome {
                if let Some(Phase::Two) = g.phase {
                    return Err(Error::input(format!(
                        "{}: is a phase-2 genome; phase 2 is seeded with a phase-1 genome",
                        a.seed_genome.as_ref().unwrap().display()
                    )));
                }
            }
            if out.exists() && !out.is_dir() {
                return Err(Error::input(format!("--out {}: is a file, not a run directory", out.display())));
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
