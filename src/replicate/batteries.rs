//! Stage "batteries": the best agents (ranked by their choice score) get the paper's full
//! batteries — Table 1, Table 2 for both behaviours with the no-contact control, and the
//! demo-length sweep — and the decision table (what it does after each demonstration
//! kind, `posteval::decision`).

use super::plan::Plan;
use super::select::choose::load_agent;
use super::select::Candidate;
use super::Event;
use crate::error::{Error, Result};
use crate::io::{load_ron, save_ron, write_atomic};
use crate::model::Model;
use crate::phase::Phase;
use crate::posteval::{decision, individual, social, sweep, Options};
use crate::task::Behaviour;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

/// One best agent's full batteries (`batteries/agent-K.ron`): Table 1, Table 2 with the controls,
/// and the demo-length sweep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AgentResults {
    /// 0 = the best agent.
    pub rank: u32,
    /// The agent, as its run's choice scored it.
    pub agent: Candidate,
    /// Its Table 1.
    pub table1: individual::Table1,
    /// Its Table 2.
    pub table2: social::Table2,
    /// Its demo-length sweep (Figs. 6 and 7).
    pub sweep: sweep::Sweep,
}

/// An agent's decision table (`posteval::decision`, the default kinds) at the batteries'
/// repetitions and seed, in a file of its own (`batteries/decision-agent-K.ron`, with
/// its CSV and text beside it), so results computed before it keep their bytes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Decision {
    pub(crate) rank: u32,
    /// The agent, as its run's choice scored it.
    pub agent: Candidate,
    /// Its decision table.
    pub table: decision::DecisionTable,
}

pub(crate) fn decision_path(out: &Path, rank: u32) -> PathBuf {
    out.join("batteries").join(format!("decision-agent-{rank}.ron"))
}

/// Rank `rank`'s decision table if it is of `agent`.
pub(crate) fn load_decision(out: &Path, rank: u32, agent: &Candidate) -> Option<Decision> {
    load_ron::<Decision>(&decision_path(out, rank), "decision table").ok().filter(|d| &d.agent == agent)
}

/// Measures and writes rank `rank`'s decision table (RON, CSV, text) at `opt`.
fn write_decision(
    out: &Path,
    model: &Model,
    rank: u32,
    agent: &Candidate,
    opt: &Options,
    stop: &AtomicBool,
) -> Result<()> {
    let params = agent.genome.genes.decode(model.cfg.dt);
    let table = decision::run(model, &params, opt, &decision::kinds(&decision::STOPS), stop, |_, _| {})?;
    let dir = out.join("batteries");
    write_atomic(&dir.join(format!("decision-agent-{rank}.csv")), decision::csv(&table).as_bytes())?;
    write_atomic(&dir.join(format!("decision-agent-{rank}.txt")), decision::text(&table).as_bytes())?;
    save_ron(&decision_path(out, rank), &Decision { rank, agent: agent.clone(), table })
}

pub(crate) fn results_path(out: &Path, rank: u32) -> PathBuf {
    out.join("batteries").join(format!("agent-{rank}.ron"))
}

/// Phase-2 runs ordered by their agent's choice score, best first.
pub(crate) fn ranking(out: &Path, plan: &Plan) -> Result<Vec<Candidate>> {
    let mut agents = vec![];
    for k in 0..plan.runs_2 {
        agents.push(
            load_agent(out, k)
                .map_err(|e| Error::input(format!("batteries: run stage choose first ({e})")))?
                .best()
                .clone(),
        );
    }
    agents.sort_by(|a, b| b.score.total_cmp(&a.score).then(a.run.cmp(&b.run)));
    Ok(agents)
}

pub(crate) fn load_results(out: &Path, rank: u32) -> Result<AgentResults> {
    load_ron(&results_path(out, rank), "battery results")
}

/// The results of rank `rank` if they are of the agent now at that rank (not left over
/// from before a grown phase 2 was chosen again), else None.
pub(crate) fn current_results(out: &Path, plan: &Plan, rank: u32) -> Option<AgentResults> {
    let r = load_results(out, rank).ok()?;
    let now = ranking(out, plan).ok()?;
    (now.get(rank as usize) == Some(&r.agent)).then_some(r)
}

/// Runs the batteries of agent `rank` unless its results file exists.
pub(crate) fn run(
    out: &Path,
    plan: &Plan,
    rank: u32,
    threads: usize,
    stop: &AtomicBool,
    report: &mut dyn FnMut(Event),
) -> Result<()> {
    if rank >= plan.best_agents {
        return Err(Error::input(format!(
            "--task {rank}: there are {} best agents (0..{})",
            plan.best_agents,
            plan.best_agents - 1
        )));
    }
    let file = results_path(out, rank);
    let agent = ranking(out, plan)?[rank as usize].clone();
    // Done unless the agent of this rank has changed (a grown phase 2, chosen again); an
    // agent without its decision table gets it.
    if file.exists() && load_results(out, rank)?.agent == agent {
        if load_decision(out, rank, &agent).is_none() {
            report(Event::Stage(format!("batteries: agent {rank}'s decision table, {} reps", plan.final_reps)));
            let model = Model::new(plan.config_of(Phase::Two).clone())?;
            let opt = Options { reps: plan.final_reps, seed: plan.battery_seed(), threads };
            write_decision(out, &model, rank, &agent, &opt, stop)?;
        }
        return Ok(());
    }
    report(Event::Stage(format!(
        "batteries: agent {rank} (phase-2 run {}, {}), {} reps, sweep {} reps × L 1..{}",
        agent.run, agent.label, plan.final_reps, plan.sweep_reps, plan.sweep_max_len
    )));
    let model = Model::new(plan.config_of(Phase::Two).clone())?;
    let params = agent.genome.genes.decode(model.cfg.dt);
    let opt = Options { reps: plan.final_reps, seed: plan.battery_seed(), threads };
    let both = [Behaviour::Phototaxis, Behaviour::Antiphototaxis];
    let mut progress = |what: &str, d: u64, t: u64| {
        if d == t {
            report(Event::Note(format!("agent {rank}: {what} done ({t} work items)")));
        }
    };
    let table1 = individual::run(&model, &params, &opt, stop, |d, t| progress("Table 1", d, t))?;
    let spec = social::Spec { behaviours: &both, control: true, ..Default::default() };
    let table2 = social::run(&model, &params, &opt, spec, stop, |d, t| progress("Table 2 + control", d, t))?;
    let sopt = Options { reps: plan.sweep_reps, ..opt };
    let sweep = sweep::run(&model, &params, &sopt, &both, plan.sweep_max_len, stop, |d, t| progress("sweep", d, t))?;
    write_decision(out, &model, rank, &agent, &opt, stop)?;
    progress("decision table", 1, 1);
    let r = AgentResults { rank, agent, table1, table2, sweep };
    write_csvs(&out.join("batteries"), &r)?;
    save_ron(&file, &r)
}

/// The three CSV tables of one agent's results, beside its RON.
pub(crate) fn write_csvs(dir: &Path, r: &AgentResults) -> Result<()> {
    let rank = r.rank;
    write_atomic(&dir.join(format!("table1-agent-{rank}.csv")), individual::csv(&r.table1).as_bytes())?;
    write_atomic(&dir.join(format!("table2-agent-{rank}.csv")), social::csv(&r.table2).as_bytes())?;
    write_atomic(&dir.join(format!("sweep-agent-{rank}.csv")), sweep::csv(&r.sweep).as_bytes())
}

/// A published replication's battery agents get the decision table where they lack it
/// (at their Table 2's repetitions and seed, under its phase-2 settings), and the text
/// of those that have it is written again from the table; no other file is written.
/// Returns the agents measured.
pub fn add_decisions_published(
    dir: &Path,
    threads: usize,
    stop: &AtomicBool,
    report: &mut dyn FnMut(Event),
) -> Result<u32> {
    let (plan, model) = super::plan::plan_and_phase2_model(dir)?;
    let mut done = 0;
    for rank in 0..plan.best_agents {
        let file = results_path(dir, rank);
        if !file.exists() {
            continue;
        }
        let r = load_results(dir, rank)?;
        if let Some(d) = load_decision(dir, rank, &r.agent) {
            // Its text is derived from the table: written again, in today's wording.
            let txt = dir.join("batteries").join(format!("decision-agent-{rank}.txt"));
            write_atomic(&txt, decision::text(&d.table).as_bytes())?;
        } else {
            report(Event::Stage(format!("{}: agent {rank}'s decision table, {} reps", dir.display(), r.table2.reps)));
            let opt = Options { reps: r.table2.reps, seed: r.table2.seed, threads };
            write_decision(dir, &model, rank, &r.agent, &opt, stop)?;
            done += 1;
        }
    }
    Ok(done)
}
