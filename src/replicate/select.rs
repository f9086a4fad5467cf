//! Choosing genomes by post-evaluation, not by one noisy fitness: the seeding genomes of
//! phase 2 (fitness above the threshold and a Table 1 check that they switch on the
//! tone, from different runs), and the best agent of each phase-2 run.

use super::plan::{ChooseBy, Plan};
use super::Event;
use crate::error::{Error, Result};
use crate::evolve::store::{load_genome, Checkpoint, GenomeFile, RunDir, BEST_FILE};
use crate::io::{load_ron, save_ron};
use crate::model::Model;
use crate::phase::Phase;
use crate::posteval::{individual, social, Options};
use crate::task::Behaviour;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

pub const SELECTION_FILE: &str = "selection.ron";
pub const AGENT_FILE: &str = "agent.ron";

/// A genome and how it did in the check batteries.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Candidate {
    pub run: u32,
    /// Where it came from: "best.ron" or "final elite k".
    pub label: String,
    pub fitness: Option<f64>,
    pub table1_s: [f64; 2],
    /// Table 2 S, photo FL FR BL BR then anti FL FR BL BR (empty for seeding candidates).
    pub table2_s: Vec<f64>,
    /// S_control of the same rows (the §9 no-contact control), when the choice used it.
    #[serde(default)]
    pub table2_s_control: Vec<f64>,
    pub score: f64,
    pub genome: GenomeFile,
}

/// Four conditions FL FR BL BR of a Table 2 row vector from `from` (0: phototaxis, 4:
/// antiphototaxis) as a table cell, "—" when the candidate has none.
pub fn four_cells(v: &[f64], from: usize) -> String {
    v.get(from..from + 4)
        .map(|x| x.iter().map(|s| format!("{s:.2}")).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|| "—".into())
}

/// `selection.ron`: every phase-1 run's best genome, checked, and the seeding genomes chosen.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Selection {
    /// Phase-1 generations it was made from (a grown phase 1 makes it stale; 0 in old files).
    #[serde(default)]
    pub generations_1: u32,
    pub threshold: f64,
    pub check_min_s: f64,
    pub candidates: Vec<Candidate>,
    /// Indices into `candidates`, best first.
    pub chosen: Vec<usize>,
}

pub fn seeding_path(out: &Path, k: u32) -> PathBuf {
    out.join("seeding").join(format!("seed-{k}.ron"))
}

/// A run's candidates: its best-fitness genome (`best.ron`) and the elite of its final
/// population (carried unchanged from the last generation, so its fitness is known),
/// without repeats, labelled by where they came from.
pub fn best_and_final_elite(
    dir: &RunDir,
    cp: &Checkpoint,
    elite: usize,
    phase: Phase,
    run: u32,
) -> Result<Vec<(String, GenomeFile)>> {
    let mut pool: Vec<(String, GenomeFile)> = vec![(BEST_FILE.into(), load_genome(&dir.file(BEST_FILE))?)];
    let order = crate::evolve::ga::ranking(&cp.last_fitness);
    for (e, g) in cp.population.iter().take(elite).enumerate() {
        let gf = GenomeFile {
            genes: g.clone(),
            fitness: order.get(e).map(|&i| cp.last_fitness[i]),
            generation: cp.generations_done.checked_sub(1),
            phase: Some(phase),
            note: format!("phase-{phase} run {run}: elite {e} of the last generation"),
        };
        if !pool.iter().any(|(_, p)| p.genes == gf.genes) {
            pool.push((format!("final elite {e}"), gf));
        }
    }
    Ok(pool)
}

fn options(plan: &Plan, reps: u32, threads: usize) -> Options {
    Options { reps, seed: plan.seed, threads }
}

fn table1_s(model: &Model, g: &GenomeFile, opt: &Options, stop: &AtomicBool) -> Result<[f64; 2]> {
    let t = individual::run(model, &g.genes.decode(model.cfg.dt), opt, stop, |_, _| {})?;
    Ok([t.rows[0].s, t.rows[1].s])
}

/// Stage "select": writes `selection.ron` and `seeding/seed-K.ron`, or stops with a clear
/// message when too few phase-1 runs qualify. Each run offers its best-fitness genome and
/// its final elite; those with fitness ≥ `select_threshold` get the Table 1 check, and the
/// run's candidate is the one that switches best. Seeding genomes are the best
/// qualifying candidates (Table 1 S ≥ `check_min_s` in F and B), one per run.
pub fn seeding(
    out: &Path,
    plan: &Plan,
    threads: usize,
    stop: &AtomicBool,
    report: &mut dyn FnMut(Event),
) -> Result<()> {
    let file = out.join(SELECTION_FILE);
    if file.exists() && selection_is_current(out, plan) {
        return Ok(());
    }
    report(Event::Stage(format!(
        "select: seeding genomes (fitness ≥ {}, Table 1 S ≥ {} in F and B at {} reps)",
        plan.select_threshold, plan.check_min_s, plan.check_reps
    )));
    let model = Model::new(plan.config_of(Phase::One).clone()).map_err(Error::input)?;
    let opt = options(plan, plan.check_reps, threads);
    let mut candidates = vec![];
    for k in 0..plan.runs_1 {
        let dir = RunDir::new(Plan::dir(out, Phase::One, k));
        let info = dir.load_info()?;
        let done = dir.load_checkpoint(&info)?.generations_done;
        if done < plan.generations_1 {
            return Err(Error::input(format!(
                "select: phase-1 run {k} has {done} of {} generations; run stage phase1 first",
                plan.generations_1
            )));
        }
        // The run's best-fitness genome and the elite of its final population (fitness ≥ the
        // threshold); a best genome that does not switch (e.g. a slow approach that C-12
        // still pays) does not hide an elite that does. The run's candidate is the one with
        // the highest Table 1 check (then fitness).
        let cp = dir.load_checkpoint(&info)?;
        let pool = best_and_final_elite(&dir, &cp, model.cfg.elite, Phase::One, k)?;
        let mut best: Option<Candidate> = None;
        for (label, g) in pool {
            let fitness = g.fitness;
            let t1 = if fitness.unwrap_or(0.0) >= plan.select_threshold {
                table1_s(&model, &g, &opt, stop)?
            } else {
                [0.0; 2]
            };
            let score = t1[0].min(t1[1]);
            report(Event::Note(format!(
                "phase-1 run {k:02} {label}: fitness {:.4}, Table 1 S F {:.3} B {:.3}",
                fitness.unwrap_or(0.0),
                t1[0],
                t1[1]
            )));
            let c = Candidate {
                run: k,
                label,
                fitness,
                table1_s: t1,
                table2_s: vec![],
                table2_s_control: vec![],
                score,
                genome: g,
            };
            let better = |b: &Candidate| {
                c.score.total_cmp(&b.score).then(c.fitness.unwrap_or(0.0).total_cmp(&b.fitness.unwrap_or(0.0))).is_gt()
            };
            if best.as_ref().is_none_or(better) {
                best = Some(c);
            }
        }
        candidates.push(best.expect("the pool holds best.ron"));
    }
    let mut ok: Vec<usize> = (0..candidates.len())
        .filter(|&i| {
            let c = &candidates[i];
            c.fitness.unwrap_or(0.0) >= plan.select_threshold && c.score >= plan.check_min_s
        })
        .collect();
    ok.sort_by(|&a, &b| {
        let (x, y) = (&candidates[a], &candidates[b]);
        y.score.total_cmp(&x.score).then(y.fitness.unwrap_or(0.0).total_cmp(&x.fitness.unwrap_or(0.0))).then(a.cmp(&b))
    });
    if ok.len() < plan.seeding as usize {
        return Err(Error::input(format!(
            "select: only {} of {} phase-1 runs reached fitness ≥ {} and switch on the tone (Table 1 S ≥ {}); \
             {} are needed — evolve longer (--generations-1) or lower --select-threshold/--check-min-s in a new replication",
            ok.len(),
            plan.runs_1,
            plan.select_threshold,
            plan.check_min_s,
            plan.seeding
        )));
    }
    ok.truncate(plan.seeding as usize);
    for (k, &i) in ok.iter().enumerate() {
        let c = &candidates[i];
        let mut g = c.genome.clone();
        g.note = format!("seeding genome {k}: phase-1 run {} (replication seed {})", c.run, plan.seed);
        save_ron(&seeding_path(out, k as u32), &g)?;
    }
    save_ron(
        &file,
        &Selection {
            generations_1: plan.generations_1,
            threshold: plan.select_threshold,
            check_min_s: plan.check_min_s,
            candidates,
            chosen: ok,
        },
    )
}

/// `selection.ron` exists, reads, was made from the phase-1 generations now planned, and
/// its seeding genome files are all there.
pub fn selection_is_current(out: &Path, plan: &Plan) -> bool {
    load_ron::<Selection>(&out.join(SELECTION_FILE), "selection").is_ok_and(|s| s.generations_1 == plan.generations_1)
        && (0..plan.seeding).all(|k| seeding_path(out, k).exists())
}

pub fn load_seeding(out: &Path, plan: &Plan) -> Result<Vec<GenomeFile>> {
    (0..plan.seeding).map(|k| load_genome(&seeding_path(out, k))).collect()
}

/// `agent.ron` of a phase-2 run: its candidates and the chosen best agent.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AgentChoice {
    pub run: u32,
    /// Phase-2 generations the run had (a grown phase 2 makes the choice stale; 0 in old files).
    #[serde(default)]
    pub generations: u32,
    pub reps: u32,
    pub candidates: Vec<Candidate>,
    pub chosen: usize,
}

impl AgentChoice {
    pub fn best(&self) -> &Candidate {
        &self.candidates[self.chosen]
    }
}

pub fn agent_path(out: &Path, run: u32) -> PathBuf {
    Plan::dir(out, Phase::Two, run).join(AGENT_FILE)
}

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
    let model = Model::new(plan.config_of(Phase::Two).clone()).map_err(Error::input)?;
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
