//! `mimic replicate`: the paper's whole experiment, resumable (see `mimic::replicate`).

use mimic::replicate::pipeline::{self, Stage};
use mimic::replicate::plan::Plan;
use mimic::replicate::stages::Event;
use mimic::{Config, Error, Result};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// The replication's directory (created, or resumed if it holds replicate.ron).
    #[arg(long)]
    out: PathBuf,
    /// Base seed; every run's seed derives from it.
    #[arg(long, default_value_t = 2026)]
    seed: u64,
    /// Phase-1 runs (the paper: 12).
    #[arg(long, default_value_t = 12)]
    runs: u32,
    /// Phase-2 runs (the paper: 12, 4 per seeding genome).
    #[arg(long, default_value_t = 12)]
    runs_2: u32,
    #[arg(long, default_value_t = 2000)]
    generations_1: u32,
    #[arg(long, default_value_t = 2000)]
    generations_2: u32,
    /// Seeding genomes taken from phase 1 (the paper: 3).
    #[arg(long, default_value_t = 3)]
    seeding: u32,
    /// Best fitness a phase-1 run must reach to give a seeding genome (the paper: 0.8).
    #[arg(long, default_value_t = 0.8)]
    select_threshold: f64,
    /// Table 1 repetitions of the tone-switch check on seeding candidates.
    #[arg(long, default_value_t = 100)]
    check_reps: u32,
    /// Table 1 S a seeding candidate must reach in both F and B.
    #[arg(long, default_value_t = 0.9)]
    check_min_s: f64,
    /// Battery repetitions used to choose each phase-2 run's best agent.
    #[arg(long, default_value_t = 100)]
    choose_reps: u32,
    /// Agents that get the full batteries (the paper: 4).
    #[arg(long, default_value_t = 4)]
    best_agents: u32,
    /// Repetitions of the final batteries (the paper: 1000).
    #[arg(long, default_value_t = 1000)]
    reps: u32,
    /// Demo lengths of the sweep: 1..=this.
    #[arg(long, default_value_t = 30)]
    sweep_max_len: u32,
    #[arg(long, default_value_t = 100)]
    sweep_reps: u32,
    /// Runs advance in turns of this many generations.
    #[arg(long, default_value_t = 50)]
    chunk: u32,
    /// Model settings (RON `Config`).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Run only this stage: phase1, select, phase2, choose, batteries, report.
    #[arg(long)]
    stage: Option<String>,
    /// With --stage: only this run/agent index (a job-array task).
    #[arg(long)]
    task: Option<u32>,
    #[arg(long)]
    threads: Option<usize>,
    #[arg(long)]
    quiet: bool,
}

pub fn main(a: Args) -> Result<()> {
    let threads = super::check_threads(a.threads.unwrap_or_else(super::default_threads))?;
    let config: Config = match &a.config {
        Some(p) => mimic::evolve::store::load_ron(p, "config")?,
        None => Config::default(),
    };
    let fresh = Plan {
        format: mimic::evolve::store::FORMAT_VERSION,
        mimic_version: env!("CARGO_PKG_VERSION").to_string(),
        seed: a.seed,
        runs_1: a.runs,
        generations_1: a.generations_1,
        seeding: a.seeding,
        select_threshold: a.select_threshold,
        check_reps: a.check_reps,
        check_min_s: a.check_min_s,
        runs_2: a.runs_2,
        generations_2: a.generations_2,
        choose_reps: a.choose_reps,
        best_agents: a.best_agents,
        final_reps: a.reps,
        sweep_max_len: a.sweep_max_len,
        sweep_reps: a.sweep_reps,
        chunk: a.chunk,
        config,
    };
    let plan = Plan::open(&a.out, fresh)?;
    let stage = match a.stage.as_deref() {
        None => None,
        Some(s) => Some(Stage::parse(s).ok_or_else(|| {
            Error::input(format!("--stage {s}: expected phase1, select, phase2, choose, batteries or report"))
        })?),
    };
    if a.task.is_some() && stage.is_none() {
        return Err(Error::input("--task needs --stage"));
    }
    let stop = super::stop_flag();
    let quiet = a.quiet;
    let mut report = |e: Event| {
        if quiet {
            return;
        }
        match e {
            Event::Stage(s) => eprintln!("== {s}"),
            Event::Note(s) => eprintln!("   {s}"),
            Event::Generation { phase, run, progress } => eprintln!("p{phase} run {run:02} {}", progress.line()),
        }
    };
    match stage {
        None => pipeline::run_all(&a.out, &plan, threads, &stop, &mut report),
        Some(s) => pipeline::run_stage(&a.out, &plan, s, a.task, threads, &stop, &mut report),
    }
}
