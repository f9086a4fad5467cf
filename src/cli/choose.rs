//! `mimic choose`: the replication's stage "choose" on any phase-2 run directory — its
//! best.ron and the elite of its final population, post-evaluated and scored by the
//! same rule — so runs made outside a replication (a comparison of settings, a cluster
//! array) get their agent picked the way the replication picks one. The choice can be
//! written in the layout of a replication's `agent.ron`, which `--genome` accepts.

use super::count;
use mimic::evolve::store::{load_config, RunDir};
use mimic::io::save_ron;
use mimic::posteval::{Options, MAX_REPS};
use mimic::replicate::plan::ChooseBy;
use mimic::replicate::select::choose::{score_agents, AgentChoice};
use mimic::replicate::select::{best_and_final_elite, four_cells};
use mimic::{Error, Model, Phase, Result};
use std::fmt::Write;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// A phase-2 run directory (run.ron, checkpoint.ron, best.ron).
    #[arg(long)]
    run: PathBuf,
    /// Repetitions per evaluation group (a replication's `choose_reps`: 100).
    #[arg(long, default_value = "100", allow_hyphen_values = true)]
    reps: String,
    /// Seed of every trial condition (a replication uses its own seed, e.g. 2026).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The rule: imitation (antiphototaxis S − S_control) or mean-s (plain S).
    #[arg(long, default_value = "imitation", value_parser = ["imitation", "mean-s"])]
    by: String,
    #[command(flatten)]
    threads: super::Threads,
    /// Model settings (RON `Config`); default: the run's own.
    #[arg(long)]
    config: Option<PathBuf>,
    /// Write the choice here (RON, as a replication's agent.ron; `--genome` accepts it).
    #[arg(long)]
    out: Option<PathBuf>,
}

/// The candidates as a table, the chosen one marked with `*`.
pub fn table(c: &AgentChoice, by: ChooseBy) -> String {
    let mut t = String::new();
    let _ = writeln!(
        t,
        "Choice ({} reps, {}): Table 2 S per condition FL FR BL BR",
        c.reps,
        match by {
            ChooseBy::Imitation => "score = mean of T1 S, photo S and anti S − S_control",
            ChooseBy::MeanS => "score = mean of T1 S and T2 S",
        }
    );
    let _ = writeln!(
        t,
        "  {:<15} {:>7}  {:<11}  {:<19}  {:<19}  {:<19}  score",
        "candidate", "fitness", "T1 S F/B", "photo S", "anti S", "anti S_control"
    );
    for (i, k) in c.candidates.iter().enumerate() {
        let _ = writeln!(
            t,
            "{} {:<15} {:>7}  {:.3}/{:.3}  {:<19}  {:<19}  {:<19}  {:.3}",
            if i == c.chosen { '*' } else { ' ' },
            k.label,
            k.fitness.map_or("—".to_string(), |f| format!("{f:.4}")),
            k.table1_s[0],
            k.table1_s[1],
            four_cells(&k.table2_s, 0),
            four_cells(&k.table2_s, 4),
            four_cells(&k.table2_s_control, 4),
            k.score
        );
    }
    t
}

pub fn main(a: Args) -> Result<()> {
    super::check_output("--out", a.out.as_deref())?;
    let stop = super::stop_flag();
    let reps = count("--reps", &a.reps, MAX_REPS as u64)? as u32;
    let threads = a.threads.get()?;
    let by = if a.by == "mean-s" { ChooseBy::MeanS } else { ChooseBy::Imitation };
    let dir = RunDir::new(&a.run);
    let info = dir.load_info()?;
    if let Phase::One = info.phase {
        return Err(Error::input(format!(
            "{}: a phase-{} run; choose picks a phase-2 (social learning) agent",
            a.run.display(),
            info.phase
        )));
    }
    let cp = dir.load_checkpoint(&info)?;
    let cfg = match &a.config {
        Some(p) => load_config(p)?,
        None => info.config.clone(),
    };
    let model = Model::new(cfg)?;
    let pool = best_and_final_elite(&dir, &cp, model.cfg.elite, Phase::Two, 0)?;
    let opt = Options { reps, seed: a.seed, threads };
    eprintln!("{}: scoring {} candidates at {reps} reps…", a.run.display(), pool.len());
    let (candidates, chosen) = score_agents(&model, 0, pool, &opt, by, &stop, &mut |_| {})?;
    let c = AgentChoice { run: 0, generations: cp.generations_done, reps, candidates, chosen };
    print!("{}", table(&c, by));
    if let Some(out) = &a.out {
        save_ron(out, &c)?;
        eprintln!("wrote {} (chosen: {})", out.display(), c.best().label);
    }
    Ok(())
}
