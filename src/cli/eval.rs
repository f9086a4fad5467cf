//! `mimic eval`: a genome re-scored over N fresh evaluations (each a whole 120-trial
//! phase-1 or 96-trial phase-2 evaluation with its own set-ups): mean, sd, standard error.

use super::count;
use mimic::config::Kernel;
use mimic::evolve::{reevaluate, run};
use mimic::{Error, Model, Phase, Result};
use std::path::PathBuf;
use std::time::Instant;

#[derive(clap::Args)]
pub struct Args {
    /// 1 (individual learning, 120 trials) or 2 (social learning, 96 trials).
    #[arg(long, allow_hyphen_values = true)]
    phase: String,
    #[arg(long, help = super::GENOME_HELP)]
    genome: PathBuf,
    /// Fresh evaluations.
    #[arg(long, default_value = "50", allow_hyphen_values = true)]
    reps: String,
    /// Seed of the evaluations' set-ups and noise (evaluation r is what a run of this seed
    /// gives genome 0 at generation r).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    #[command(flatten)]
    threads: super::Threads,
    /// Model settings (RON `Config`); default: the run's, or the defaults.
    #[arg(long)]
    config: Option<PathBuf>,
    /// The simulation kernel (scalar, batched or batched-f32); default: the run's or the config's, else batched-f32.
    #[arg(long)]
    kernel: Option<Kernel>,
    /// Phase 2: the demonstrator of every demo/copy pair: real (the schedule of the
    /// genome's phase2_fitness), ghost, still, circle, walk or stop-K; after anything but
    /// real, each copy-trial is run and scored as phototaxis (docs/model.md).
    #[arg(long, value_name = "KIND")]
    demonstrator: Option<mimic::task::demo::Demonstrator>,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

pub fn main(a: Args) -> Result<()> {
    let phase = match a.phase.trim() {
        "1" => Phase::One,
        "2" => Phase::Two,
        p => return Err(Error::input(format!("--phase must be 1 or 2, not {p:?}"))),
    };
    let reps = count("--reps", &a.reps, 1_000_000)? as u32;
    if a.demonstrator.is_some() && phase == Phase::One {
        return Err(Error::input("--demonstrator: phase 1 has no demonstrator (use --phase 2)"));
    }
    let who = a.demonstrator.unwrap_or_default();
    let threads = a.threads.get()?;
    let genome = mimic::genome_source::GenomeSource::resolve(&a.genome)?;
    let model = Model::new(genome.settings(a.config.as_deref(), a.kernel)?)?;
    let genome = genome.genome;
    let pool = run::pool(threads)?;
    let t0 = Instant::now();
    let v = reevaluate::fitness_samples_with(&model, phase, &genome.genes, reps, a.seed, who, &pool);
    let seconds = t0.elapsed().as_secs_f64();
    let (mean, sd, se) = reevaluate::summary(&v);
    let kernel = model.cfg.kernel.name();
    if a.json {
        println!(
            "{{\"fitness_mean\": {mean}, \"fitness_sd\": {sd}, \"fitness_se\": {se}, \"evaluations\": {reps}, \"seconds\": {seconds:.3}, \"kernel\": \"{kernel}\", \"demonstrator\": \"{who}\", \"phase2_fitness\": \"{}\"}}",
            model.cfg.phase2_fitness.name()
        );
    } else {
        println!(
            "{}: phase-{phase} fitness over {reps} fresh evaluations (seed {}, kernel {kernel}{}): mean {mean:.4}, sd {sd:.4}, se {se:.4}  ({seconds:.2} s)",
            a.genome.display(),
            a.seed,
            if who == Default::default() { String::new() } else { format!(", demonstrator {who}") }
        );
        if let (Some(f), true) = (genome.fitness, se > 0.0) {
            println!("  recorded fitness {f:.4} ({:+.1} se from the mean)", (f - mean) / se.max(1e-300));
        }
    }
    Ok(())
}
