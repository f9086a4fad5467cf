//! Stage "choose": the best agent of each phase-2 run — its best-fitness genome and final
//! elite, scored on Tables 1 and 2 (`agent.ron`).

use super::{best_and_final_elite, options, table1_s, Candidate};
use crate::error::{Error, Result};
use crate::evolve::store::GenomeFile;
use crate::evolve::store::RunDir;
use crate::io::{load_ron, save_ron};
use crate::model::Model;
use crate::phase::Phase;
use crate::posteval::{social, Options};
use crate::replicate::plan::{ChooseBy, Plan};
use crate::replicate::Event;
use crate::task::Behaviour;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

/// A phase-2 run's agent choice file, in its run directory.
pub const AGENT_FILE: &str = "agent.ron";

/// `agent.ron` of a phase-2 run: its candidates and the chosen best agent.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AgentChoice {
    /// The phase-2 run (0-based).
    pub run: u32,
    /// Phase-2 generations the run had (a grown phase 2 makes the choice stale; 0 in old files).
    #[serde(default)]
    pub generations: u32,
    /// Social-battery repetitions the candidates were scored with.
    pub reps: u32,
    /// The run's best-fitness genome and its final elite, each with its scores.
    pub candidates: Vec<Candidate>,
    /// The index of the chosen agent in `candidates`.
    pub chosen: usize,
}

impl AgentChoice {
    /// The chosen agent.
    pub fn best(&self) -> &Candidate {
        &self.candidates[self.chosen]
    }
}

/// The path of phase-2 run `run`'s agent.ron in the replication `out`.
pub fn agent_path(out: &Path, run: u32) -> PathBuf {
    Plan::dir(out, Phase::Two, run).join(AGENT_FILE)
}

/// Reads phase-2 run `run`'s agent.ron in the replication `out`.
pub fn load_agent(out: &Path, run: u32) -> Result<AgentChoice> {
    load_ron(&agent_path(out, run), "agent choice")
}

/// Stage "choose" for one phase-2 run: the run's best-fitness genome and the elite of its
/// final population, each scored by the mean S of Table 1 (F, B) and Table 2 (both
/// behaviours, 4 conditions) at `choose_reps` — under `ChooseBy::Imitation` with each
/// antiphototaxis S replaced by S − S_control; the highest score is the run's agent.
pub fn choose(
    out: &Path,
    plan: &Plan,
    run: u32,
    threads: usize,
    stop: &AtomicBool,
    report: &mut dyn FnMut(Event),
) -> Result<()> {
    let file = agent_path(out, run);
    if file.exists() && load_agent(out, run)?.generations == plan.generations_2 {
        return Ok(());
    }
    let model = Model::new(plan.config_of(Phase::Two).clone())?;
    let dir = RunDir::new(Plan::dir(out, Phase::Two, run));
    let info = dir.load_info()?;
    let cp = dir.load_checkpoint(&info)?;
    if cp.generations_done < plan.generations_2 {
        return Err(Error::input(format!(
            "choose: phase-2 run {run} has {} of {} generations; run stage phase2 first",
            cp.generations_done, plan.generations_2
        )));
    }
    let pool = best_and_final_elite(&dir, &cp, model.cfg.elite, Phase::Two, run)?;
    let opt = options(plan, plan.choose_reps, threads);
    let (candidates, chosen) = score_agents(&model, run, pool, &opt, plan.choose_by, stop, report)?;
    save_ron(&file, &AgentChoice { run, generations: plan.generations_2, reps: plan.choose_reps, candidates, chosen })
}

/// The choice rule of stage "choose" on any pool of phase-2 genomes: each scored by the
/// mean S of Table 1 (F, B) and Table 2 (both behaviours, 4 conditions) at `opt` — under
/// `ChooseBy::Imitation` with each antiphototaxis S replaced by S − S_control. Returns
/// the candidates in pool order and the index of the highest score (the first on a tie).
pub fn score_agents(
    model: &Model,
    run: u32,
    pool: Vec<(String, GenomeFile)>,
    opt: &Options,
    by: ChooseBy,
    stop: &AtomicBool,
    report: &mut dyn FnMut(Event),
) -> Result<(Vec<Candidate>, usize)> {
    let mut candidates = vec![];
    for (label, g) in pool {
        let params = g.genes.decode(model.cfg.dt);
        let t1 = table1_s(model, &g, opt, stop)?;
        let control = by == ChooseBy::Imitation;
        let spec = social::Spec {
            behaviours: &[Behaviour::Phototaxis, Behaviour::Antiphototaxis],
            control,
            ..Default::default()
        };
        let t2 = social::run(model, &params, opt, spec, stop, |_, _| {})?;
        let s2: Vec<f64> = t2.rows.iter().map(|r| r.s).collect();
        let s2c: Vec<f64> = t2.rows.iter().filter_map(|r| r.s_control).collect();
        let terms: Vec<f64> = t2
            .rows
            .iter()
            .map(|r| match (r.behaviour, r.s_control) {
                (Behaviour::Antiphototaxis, Some(c)) => r.s - c,
                _ => r.s,
            })
            .collect();
        let score = (t1.iter().sum::<f64>() + terms.iter().sum::<f64>()) / (2 + terms.len()) as f64;
        report(Event::Note(format!(
            "phase-2 run {run:02} {label}: T1 S {:.3}/{:.3}, mean T2 S {:.3}, score {score:.3}",
            t1[0],
            t1[1],
            s2.iter().sum::<f64>() / s2.len() as f64
        )));
        candidates.push(Candidate {
            run,
            label,
            fitness: g.fitness,
            table1_s: t1,
            table2_s: s2,
            table2_s_control: s2c,
            score,
            genome: g,
        });
    }
    let chosen = (0..candidates.len()).fold(0, |b, i| if candidates[i].score > candidates[b].score { i } else { b });
    Ok((candidates, chosen))
}
