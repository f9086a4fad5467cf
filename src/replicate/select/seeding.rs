//! Stage "select": the seeding genomes of phase 2 — each phase-1 run's best-fitness genome
//! and final elite, checked on Table 1 (they must switch on the tone), one per run.

use super::{best_and_final_elite, options, table1_s, Candidate};
use crate::error::{Error, Result};
use crate::evolve::store::{load_genome, GenomeFile, RunDir};
use crate::io::{load_ron, save_ron};
use crate::model::Model;
use crate::phase::Phase;
use crate::replicate::plan::Plan;
use crate::replicate::Event;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

pub(crate) const SELECTION_FILE: &str = "selection.ron";

/// `selection.ron`: every phase-1 run's best genome, checked, and the seeding genomes chosen.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Selection {
    /// Phase-1 generations it was made from (a grown phase 1 makes it stale; 0 in old files).
    #[serde(default)]
    pub(crate) generations_1: u32,
    pub(crate) threshold: f64,
    pub(crate) check_min_s: f64,
    pub(crate) candidates: Vec<Candidate>,
    /// Indices into `candidates`, best first.
    pub(crate) chosen: Vec<usize>,
}

pub(crate) fn seeding_path(out: &Path, k: u32) -> PathBuf {
    out.join("seeding").join(format!("seed-{k}.ron"))
}

/// Stage "select": writes `selection.ron` and `seeding/seed-K.ron`, or stops with a clear
/// message when too few phase-1 runs qualify. Each run offers its best-fitness genome and
/// its final elite; those with fitness ≥ `select_threshold` get the Table 1 check, and the
/// run's candidate is the one that switches best. Seeding genomes are the best
/// qualifying candidates (Table 1 S ≥ `check_min_s` in F and B), one per run.
pub(crate) fn seeding(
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
    let model = Model::new(plan.config_of(Phase::One).clone())?;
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
pub(crate) fn selection_is_current(out: &Path, plan: &Plan) -> bool {
    load_ron::<Selection>(&out.join(SELECTION_FILE), "selection").is_ok_and(|s| s.generations_1 == plan.generations_1)
        && (0..plan.seeding).all(|k| seeding_path(out, k).exists())
}

pub(crate) fn load_seeding(out: &Path, plan: &Plan) -> Result<Vec<GenomeFile>> {
    (0..plan.seeding).map(|k| load_genome(&seeding_path(out, k))).collect()
}
