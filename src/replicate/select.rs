//! Choosing genomes by post-evaluation, not by one noisy fitness, in two stages:
//! `seeding` (stage "select"), the seeding genomes of phase 2 (fitness above the threshold
//! and a Table 1 check that they switch on the tone, from different runs), and `choose`,
//! the best agent of each phase-2 run. Here: what both score genomes with.

pub mod choose;
pub(crate) mod seeding;

use super::plan::Plan;
use crate::error::Result;
use crate::evolve::store::{load_genome, Checkpoint, GenomeFile, RunDir, BEST_FILE};
use crate::model::Model;
use crate::phase::Phase;
use crate::posteval::{individual, Options};
use serde::{Deserialize, Serialize};
use std::sync::atomic::AtomicBool;

/// A genome and how it did in the check batteries.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Candidate {
    /// The run it comes from (0-based, in its phase).
    pub run: u32,
    /// Where it came from: "best.ron" or "final elite k".
    pub label: String,
    /// Its fitness in the run, if the file says.
    pub fitness: Option<f64>,
    /// Table 1 S in conditions F and B.
    pub table1_s: [f64; 2],
    /// Table 2 S, photo FL FR BL BR then anti FL FR BL BR (empty for seeding candidates).
    pub table2_s: Vec<f64>,
    /// S_control of the same rows (the §9 no-contact control), when the choice used it.
    #[serde(default)]
    pub table2_s_control: Vec<f64>,
    /// The score its choice ranks it by (higher is better; what it is: the plan's
    /// [`ChooseBy`](super::plan::ChooseBy)).
    pub score: f64,
    /// The genome.
    pub genome: GenomeFile,
}

/// Four conditions FL FR BL BR of a Table 2 row vector from `from` (0: phototaxis, 4:
/// antiphototaxis) as a table cell, "—" when the candidate has none.
pub fn four_cells(v: &[f64], from: usize) -> String {
    v.get(from..from + 4)
        .map(|x| x.iter().map(|s| format!("{s:.2}")).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|| "—".into())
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
