//! Stage "imitation": the shipping rule's count of imitating runs. Every phase-2 run's
//! chosen agent gets the antiphototaxis Table 2 with both controls at the batteries'
//! repetitions and seed (the best agents' batteries hold the same table; the other runs
//! need it too, so that all of them are counted alike). A run imitates when its agent's
//! S − S_control ≥ [`IMITATING`] in all four conditions FL FR BL BR.

use super::plan::Plan;
use super::select::{load_agent, Candidate};
use super::Event;
use crate::error::{Error, Result};
use crate::io::{load_ron, save_ron, write_atomic};
use crate::model::Model;
use crate::phase::Phase;
use crate::posteval::{social, Options};
use crate::task::Behaviour;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

/// S − S_control at or above which a run's chosen agent counts as imitating, in all four
/// conditions (the shipping rule of docs/replication.md, written before the seed-7021
/// result).
pub const IMITATING: f64 = 0.8;

pub const DIR: &str = "imitation";

/// One run's agent and its antiphototaxis Table 2 with both controls.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Imitation {
    pub run: u32,
    pub agent: Candidate,
    pub table2: social::Table2,
}

impl Imitation {
    /// Antiphototaxis S − S_control per condition FL FR BL BR (None for a table without
    /// its control).
    pub fn gaps(&self) -> Option<[f64; 4]> {
        self.table2.four(Behaviour::Antiphototaxis, |r| Some(r.s - r.s_control?))
    }

    pub fn imitating(&self) -> bool {
        self.gaps().is_some_and(|g| g.iter().all(|&d| d >= IMITATING))
    }
}

pub fn path(out: &Path, run: u32) -> PathBuf {
    out.join(DIR).join(format!("run-{run:02}.ron"))
}

/// Run `run`'s result if it is of the agent now chosen for that run (not left over from
/// before a grown phase 2 was chosen again).
pub fn current(out: &Path, run: u32) -> Option<Imitation> {
    let r: Imitation = load_ron(&path(out, run), "imitation result").ok()?;
    let now = load_agent(out, run).ok()?;
    (&r.agent == now.best()).then_some(r)
}

/// Every run's current result, in run order (None where not measured yet).
pub fn all_current(out: &Path, plan: &Plan) -> Vec<Option<Imitation>> {
    (0..plan.runs_2).map(|k| current(out, k)).collect()
}

/// Measures run `run`'s chosen agent unless its current result exists.
pub fn run(
    out: &Path,
    plan: &Plan,
    run: u32,
    threads: usize,
    stop: &AtomicBool,
    report: &mut dyn FnMut(Event),
) -> Result<()> {
    if current(out, run).is_some() {
        return Ok(());
    }
    let agent = load_agent(out, run)
        .map_err(|e| Error::input(format!("imitation: run stage choose first ({e})")))?
        .best()
        .clone();
    report(Event::Stage(format!(
        "imitation: phase-2 run {run}'s agent ({}), antiphototaxis Table 2 with controls, {} reps",
        agent.label, plan.final_reps
    )));
    let model = Model::new(plan.config_of(Phase::Two).clone())?;
    let params = agent.genome.genes.decode(model.cfg.dt);
    let opt = Options { reps: plan.final_reps, seed: plan.battery_seed(), threads };
    let spec = social::Spec { behaviours: &[Behaviour::Antiphototaxis], control: true, ..Default::default() };
    let table2 = social::run(&model, &params, &opt, spec, stop, |_, _| {})?;
    let r = Imitation { run, agent, table2 };
    write_atomic(&out.join(DIR).join(format!("run-{run:02}.csv")), social::csv(&r.table2).as_bytes())?;
    save_ron(&path(out, run), &r)
}

/// The report's table: one row per run, and the count.
pub fn markdown(plan: &Plan, results: &[Option<Imitation>]) -> String {
    use std::fmt::Write;
    let mut md = format!(
        "\n## Imitating runs\n\nThe shipping rule: a phase-2 run imitates when its chosen agent's antiphototaxis S − S_control ≥ {IMITATING} in all four conditions (Table 2 with the controls, {} reps, seed {}).\n\n| run | agent | S − S_control FL | FR | BL | BR | imitating |\n|---|---|---|---|---|---|---|\n",
        plan.final_reps,
        plan.battery_seed()
    );
    for (k, r) in results.iter().enumerate() {
        match r.as_ref().and_then(|r| r.gaps().map(|g| (r, g))) {
            Some((r, g)) => {
                let _ = writeln!(
                    md,
                    "| {k} | {} | {:.3} | {:.3} | {:.3} | {:.3} | {} |",
                    r.agent.label,
                    g[0],
                    g[1],
                    g[2],
                    g[3],
                    if r.imitating() { "yes" } else { "no" }
                );
            }
            None => {
                let _ = writeln!(md, "| {k} | not measured yet | | | | | |");
            }
        }
    }
    let done = results.iter().flatten().count();
    let yes = results.iter().flatten().filter(|r| r.imitating()).count();
    let _ = writeln!(md, "\n**{yes} of {done} runs imitate** ({} runs in the plan).", plan.runs_2);
    md
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::posteval::social::{Counts, Row};
    use crate::task::Condition;

    fn with_gaps(s: [f64; 4], control: [f64; 4]) -> Imitation {
        let rows = Condition::ALL
            .iter()
            .enumerate()
            .map(|(k, c)| Row {
                behaviour: Behaviour::Antiphototaxis,
                condition: *c,
                s: s[k],
                e3: 0.0,
                e4: 0.0,
                e5: 0.0,
                counts: Counts::default(),
                s_control: Some(control[k]),
                control: None,
                s_still: None,
                still: None,
            })
            .collect();
        let agent = Candidate {
            run: 3,
            label: "best.ron".into(),
            fitness: None,
            table1_s: [1.0, 1.0],
            table2_s: vec![],
            table2_s_control: vec![],
            score: 0.0,
            genome: crate::evolve::store::parse_genome(include_str!("../../saved/demo.ron")).unwrap(),
        };
        Imitation {
            run: 3,
            agent,
            table2: social::Table2 { reps: 1000, seed: 2027, control: true, demonstrator: Default::default(), rows },
        }
    }

    #[test]
    fn a_run_imitates_only_with_the_gap_in_all_four_conditions() {
        let yes = with_gaps([0.99, 0.95, 0.90, 0.81], [0.0, 0.1, 0.05, 0.01]);
        assert_eq!(yes.gaps().unwrap().map(|g| (g * 1000.0).round() / 1000.0), [0.99, 0.85, 0.85, 0.8]);
        assert!(yes.imitating());
        // One condition short (0.79) is not imitating: seed 2026's run 07 fails on BL.
        let no = with_gaps([0.99, 0.95, 0.80, 0.9], [0.0, 0.1, 0.01, 0.0]);
        assert!(!no.imitating());
        // S ≈ S_control everywhere: a cue, not imitation.
        assert!(!with_gaps([1.0; 4], [1.0; 4]).imitating());
    }
}
