//! `mimic replicate`: the paper's whole experiment, resumable (see `mimic::replicate`).

use mimic::replicate::pipeline::{self, Stage};
use mimic::replicate::plan::{ChooseBy, Plan};
use mimic::replicate::Event;
use mimic::{Config, Error, Result};
use std::path::PathBuf;

/// What a replication is. A flag not given keeps the value of the directory's
/// replicate.ron if there is one (so `--out DIR` alone resumes), else its default.
#[derive(clap::Args, Clone)]
pub struct PlanArgs {
    /// The replication's directory (created, or resumed if it holds replicate.ron).
    #[arg(long)]
    pub out: PathBuf,
    /// Base seed; every run's seed derives from it [default: 2026].
    #[arg(long)]
    seed: Option<u64>,
    /// Phase-1 runs (the paper: 12) [default: 12].
    #[arg(long)]
    runs: Option<u32>,
    /// Phase-2 runs (the paper: 12, 4 per seeding genome) [default: 12].
    #[arg(long)]
    runs_2: Option<u32>,
    /// [default: 2000]
    #[arg(long)]
    generations_1: Option<u32>,
    /// [default: 2000]
    #[arg(long)]
    generations_2: Option<u32>,
    /// Seeding genomes taken from phase 1 (the paper: 3) [default: 3].
    #[arg(long)]
    seeding: Option<u32>,
    /// Best fitness a phase-1 run must reach to give a seeding genome (the paper: 0.8) [default: 0.8].
    #[arg(long)]
    select_threshold: Option<f64>,
    /// Table 1 repetitions of the tone-switch check on seeding candidates [default: 100].
    #[arg(long)]
    check_reps: Option<u32>,
    /// Table 1 S a seeding candidate must reach in both F and B [default: 0.9].
    #[arg(long)]
    check_min_s: Option<f64>,
    /// Battery repetitions used to choose each phase-2 run's best agent [default: 100].
    #[arg(long)]
    choose_reps: Option<u32>,
    /// What the choice of each phase-2 run's agent maximises: mean-s (Tables 1 and 2), or
    /// imitation (the same with antiphototaxis S − S_control) [default: imitation]
    #[arg(long, value_parser = ["mean-s", "imitation"])]
    choose_by: Option<String>,
    /// Agents that get the full batteries (the paper: 4) [default: 4].
    #[arg(long)]
    best_agents: Option<u32>,
    /// Repetitions of the final batteries (the paper: 1000) [default: 1000].
    #[arg(long)]
    reps: Option<u32>,
    /// Demo lengths of the sweep: 1..=this [default: 30].
    #[arg(long)]
    sweep_max_len: Option<u32>,
    /// [default: 100]
    #[arg(long)]
    sweep_reps: Option<u32>,
    /// Runs advance in turns of this many generations [default: 50].
    #[arg(long)]
    chunk: Option<u32>,
    /// Model settings (RON `Config`) [default: the SPEC defaults].
    #[arg(long)]
    config: Option<PathBuf>,
    /// Phase-2 model settings (RON `Config`), e.g. C-16's random demo length [default: --config].
    /// Can be set or changed on resume until phase 2 begins.
    #[arg(long)]
    config_2: Option<PathBuf>,
    /// Reuse a published replication's phase 1 (e.g. saved/replications/seed-7021): start
    /// from its plan and its seeding genomes, and evolve only phase 2 here (with
    /// --config-2, under other phase-2 settings). Only when --out is new.
    #[arg(long, value_name = "DIR")]
    pub phase1_from: Option<PathBuf>,
}

impl PlanArgs {
    /// The plan these flags ask for (not yet checked against the directory: see `Plan::open`).
    pub fn plan(&self) -> Result<Plan> {
        if self.out.exists() && !self.out.is_dir() {
            return Err(Error::input(format!("--out {}: is a file, not a replication directory", self.out.display())));
        }
        let base: Plan = if let Some(existing) = Plan::load_current(&self.out)? {
            if let Some(from) = &self.phase1_from {
                if existing.phase1_from.as_deref() != Some(&*from.display().to_string()) {
                    return Err(Error::input(format!(
                        "--phase1-from {}: {} already holds a replication{}; give --phase1-from only when --out is new",
                        from.display(),
                        self.out.display(),
                        existing.phase1_from.map(|f| format!(" (reusing {f})")).unwrap_or_default()
                    )));
                }
            }
            existing
        } else if let Some(from) = &self.phase1_from {
            mimic::replicate::reuse::base_plan(from)?
        } else {
            Plan {
                format: mimic::evolve::store::FORMAT_VERSION,
                mimic_version: env!("CARGO_PKG_VERSION").to_string(),
                seed: 2026,
                runs_1: 12,
                generations_1: 2000,
                seeding: 3,
                select_threshold: 0.8,
                check_reps: 100,
                check_min_s: 0.9,
                runs_2: 12,
                generations_2: 2000,
                choose_reps: 100,
                choose_by: Default::default(),
                best_agents: 4,
                final_reps: 1000,
                sweep_max_len: 30,
                sweep_reps: 100,
                chunk: 50,
                config: Config::default(),
                config_2: None,
                phase1_from: None,
            }
        };
        let config = match &self.config {
            Some(p) => mimic::evolve::store::load_config(p)?,
            None => base.config.clone(),
        };
        let config_2 = match &self.config_2 {
            Some(p) => Some(mimic::evolve::store::load_config(p)?),
            None => base.config_2.clone(),
        };
        Ok(Plan {
            config_2,
            seed: self.seed.unwrap_or(base.seed),
            runs_1: self.runs.unwrap_or(base.runs_1),
            generations_1: self.generations_1.unwrap_or(base.generations_1),
            seeding: self.seeding.unwrap_or(base.seeding),
            select_threshold: self.select_threshold.unwrap_or(base.select_threshold),
            check_reps: self.check_reps.unwrap_or(base.check_reps),
            check_min_s: self.check_min_s.unwrap_or(base.check_min_s),
            runs_2: self.runs_2.unwrap_or(base.runs_2),
            generations_2: self.generations_2.unwrap_or(base.generations_2),
            choose_reps: self.choose_reps.unwrap_or(base.choose_reps),
            choose_by: match self.choose_by.as_deref() {
                Some("mean-s") => ChooseBy::MeanS,
                Some(_) => ChooseBy::Imitation,
                None => base.choose_by,
            },
            best_agents: self.best_agents.unwrap_or(base.best_agents),
            final_reps: self.reps.unwrap_or(base.final_reps),
            sweep_max_len: self.sweep_max_len.unwrap_or(base.sweep_max_len),
            sweep_reps: self.sweep_reps.unwrap_or(base.sweep_reps),
            chunk: self.chunk.unwrap_or(base.chunk),
            config,
            ..base
        })
    }
}

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    plan: PlanArgs,
    /// Run only this stage: phase1, select, phase2, choose, batteries, imitation, report.
    #[arg(long)]
    stage: Option<String>,
    /// With --stage: only this run/agent index (a job-array task).
    #[arg(long)]
    task: Option<u32>,
    /// Run no stage: write the report and copy what is finished (seeding genomes, best
    /// phase-2 agents, report, figures, histories) into this directory, one replication's,
    /// laid out like the repo's saved/replications/seed-S/ (champions/phase1/,
    /// champions/phase2/, the report files directly in it).
    #[arg(long, conflicts_with = "stage")]
    publish: Option<PathBuf>,
    /// Run no stage and read no plan: draw the figures (fig5a … fig7b, SVG and PNG) of the
    /// published replication in --out (`--publish`'s layout, e.g.
    /// saved/replications/seed-2026) again from its histories/ and batteries/agent-0.ron.
    #[arg(long, conflicts_with_all = ["stage", "publish"])]
    figures_only: bool,
    /// Run no stage and read no plan flags: give the published replication in --out
    /// (`--publish`'s layout) what its imitation results lack — each phase-2 run's probes
    /// (the phototaxis Table 2 and the antiphototaxis Table 2 after the walk and the circling
    /// probe, at its own repetitions and seed) and each run's agent as a genome file
    /// (agents/run-NN.ron), and each battery agent's decision table
    /// (batteries/decision-agent-K.csv/.txt); battery tables written before S_still and
    /// the intervals are measured again and must give back every published number — then
    /// write its report.md and summary.json again (as --report-only). No evolution is rerun.
    #[arg(long, conflicts_with_all = ["stage", "publish", "figures_only"])]
    add_probes: bool,
    /// Run no stage and read no plan flags: write report.md and summary.json of the
    /// published replication in --out (`--publish`'s layout) again from its own files, in
    /// today's format; nothing is measured and nothing else is written.
    #[arg(long, conflicts_with_all = ["stage", "publish", "figures_only", "add_probes"])]
    report_only: bool,
    #[command(flatten)]
    threads: super::Threads,
    #[arg(long)]
    quiet: bool,
}

pub fn main(a: Args) -> Result<()> {
    let threads = a.threads.get()?;
    let out = a.plan.out.clone();
    if a.add_probes {
        let stop = super::stop_flag();
        let quiet = a.quiet;
        let mut report = |e: Event| {
            if !quiet {
                if let Event::Stage(s) | Event::Note(s) = e {
                    eprintln!("== {s}");
                }
            }
        };
        let t = mimic::replicate::refresh::refresh_published(&out, threads, &stop, &mut report)?;
        let n = mimic::replicate::imitation::add_probes_published(&out, threads, &stop, &mut report)?;
        let d = mimic::replicate::batteries::add_decisions_published(&out, threads, &stop, &mut report)?;
        let s = mimic::replicate::report::write_published(&out)?;
        if !a.quiet {
            eprintln!(
                "{}: probes measured for {n} runs, decision tables for {d} battery agents, tables measured again for {t}; imitating runs {} by the old rule, {} by the causal rule (of {})",
                out.display(),
                s.phase2_runs_imitating.map_or("?".into(), |k| k.to_string()),
                s.phase2_runs_imitating_causal.map_or("?".into(), |k| k.to_string()),
                s.phase2_runs
            );
        }
        return Ok(());
    }
    if a.report_only {
        let s = mimic::replicate::report::write_published(&out)?;
        if !a.quiet {
            eprintln!(
                "wrote {} and summary.json: imitating runs {} by the old rule, {} by the causal rule (of {})",
                out.join("report.md").display(),
                s.phase2_runs_imitating.map_or("?".into(), |k| k.to_string()),
                s.phase2_runs_imitating_causal.map_or("?".into(), |k| k.to_string()),
                s.phase2_runs
            );
        }
        return Ok(());
    }
    if a.figures_only {
        let written = mimic::replicate::report::redraw_figures(&out)?;
        if !a.quiet {
            eprintln!("drew {} figures in {}", written.len(), out.display());
        }
        return Ok(());
    }
    let stage = match a.stage.as_deref() {
        None => None,
        Some(s) => Some(Stage::parse(s).ok_or_else(|| {
            Error::input(format!(
                "--stage {s}: expected phase1, select, phase2, choose, batteries, imitation or report"
            ))
        })?),
    };
    if a.task.is_some() && stage.is_none() {
        return Err(Error::input("--task needs --stage"));
    }
    if let Some(s) = stage {
        if s != Stage::Phase1 && mimic::replicate::plan::Plan::load_current(&out)?.is_none() {
            return Err(Error::input(format!(
                "--stage {}: {} holds no replication yet; start it with --stage phase1, or without --stage",
                s.name(),
                out.display()
            )));
        }
    }
    // Publishing writes nothing, not even the plan, unless there is a replication to
    // publish and a place it can go.
    if let Some(to) = &a.publish {
        mimic::replicate::publish::check_target(to)?;
        if mimic::replicate::plan::Plan::load_current(&out)?.is_none() {
            return Err(Error::input(format!(
                "--publish {}: {} holds no replication to publish",
                to.display(),
                out.display()
            )));
        }
    }
    // (After the flags are checked: opening a grown plan moves the old results.)
    let fresh = a.plan.plan()?;
    fresh.check()?;
    if let (Some(from), false) = (&a.plan.phase1_from, out.join(mimic::replicate::plan::PLAN_FILE).exists()) {
        mimic::replicate::reuse::adopt(from, &out, &fresh)?;
    }
    let plan = Plan::open(&out, fresh)?;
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
    if let Some(to) = &a.publish {
        return mimic::replicate::publish::publish(&out, &plan, to, &mut report).map(|_| ());
    }
    match stage {
        None => {
            let _lock = mimic::replicate::plan::lock_plan(&out)?;
            pipeline::run_all(&out, &plan, threads, &stop, &mut report)
        }
        Some(s) => pipeline::run_stage(&out, &plan, s, a.task, threads, &stop, &mut report),
    }
}
