//! Stage "imitation": the count of imitating runs. Every phase-2 run's chosen agent gets
//! the antiphototaxis Table 2 with both controls at the batteries' repetitions and seed
//! (the best agents' batteries hold the same table; the other runs need it too, so that
//! all of them are counted alike), and the `Probes`: the phototaxis Table 2 and the
//! antiphototaxis Table 2 after the random-walk (held-out) and the circling probe. By
//! the old rule a run imitates when its agent's S − S_control ≥ `IMITATING` in all
//! four conditions FL FR BL BR; by the causal rule (`criterion`) also S − S_still and
//! S − S_moving ≥ 0.5. The run's agent is also written as a genome file of its own,
//! `agents/run-NN.ron`, which `--genome` takes (with the replication's phase-2 settings).

use super::criterion::AntiRates;
use super::plan::Plan;
use super::select::choose::load_agent;
use super::select::Candidate;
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
pub(crate) const IMITATING: f64 = 0.8;

pub(crate) const DIR: &str = "imitation";

/// One run's agent and its antiphototaxis Table 2 with both controls.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Imitation {
    pub(crate) run: u32,
    /// The run's chosen agent.
    pub agent: Candidate,
    /// Its antiphototaxis Table 2 with the ghost and still controls.
    pub table2: social::Table2,
    /// The probes' tables (absent in results measured before them; the stage adds them).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) probes: Option<Probes>,
}

/// The rest of an agent's decision: the phototaxis Table 2 (real demonstrator), and the
/// antiphototaxis Table 2 after the random-walk probe (S_moving, held out of the
/// `controls` fitness) and after the circling probe (S_circle, trained on there); the
/// same repetitions, seed and model as `table2`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Probes {
    pub(crate) photo: social::Table2,
    pub(crate) walk: social::Table2,
    pub(crate) circle: social::Table2,
}

/// The probes' tables of one agent (`plan`'s final repetitions and battery seed).
pub(crate) fn probes(
    model: &Model,
    params: &crate::brain::CtrnnParams,
    opt: &Options,
    stop: &AtomicBool,
) -> Result<Probes> {
    use crate::task::demo::Demonstrator;
    let anti = [Behaviour::Antiphototaxis];
    let table = |behaviours: &[Behaviour], demonstrator| {
        let spec = social::Spec { behaviours, demonstrator, control: false };
        social::run(model, params, opt, spec, stop, |_, _| {})
    };
    Ok(Probes {
        photo: table(&[Behaviour::Phototaxis], Demonstrator::Real)?,
        walk: table(&anti, Demonstrator::Walk)?,
        circle: table(&anti, Demonstrator::Circle)?,
    })
}

/// Where run `run`'s agent is written as a genome file of its own.
pub(crate) fn agent_genome_path(out: &Path, run: u32) -> PathBuf {
    out.join("agents").join(format!("run-{run:02}.ron"))
}

/// Writes `r`'s CSVs (run-NN.csv; with the probes run-NN-photo.csv, -walk.csv,
/// -circle.csv), its result (run-NN.ron) and its agent's genome (agents/run-NN.ron).
pub(crate) fn save(out: &Path, r: &Imitation) -> Result<()> {
    let dir = out.join(DIR);
    let run = r.run;
    write_atomic(&dir.join(format!("run-{run:02}.csv")), social::csv(&r.table2).as_bytes())?;
    if let Some(p) = &r.probes {
        for (name, t) in [("photo", &p.photo), ("walk", &p.walk), ("circle", &p.circle)] {
            write_atomic(&dir.join(format!("run-{run:02}-{name}.csv")), social::csv(t).as_bytes())?;
        }
    }
    save_ron(&agent_genome_path(out, run), &r.agent.genome)?;
    save_ron(&path(out, run), r)
}

impl Imitation {
    /// The antiphototaxis rates the causal criterion reads (None without the still
    /// control or the probes).
    pub(crate) fn rates(&self) -> Option<AntiRates> {
        let anti = Behaviour::Antiphototaxis;
        let p = self.probes.as_ref()?;
        Some(AntiRates {
            s: self.table2.four(anti, |r| Some(r.s))?,
            s_control: self.table2.four(anti, |r| r.s_control)?,
            s_still: self.table2.four(anti, |r| r.s_still)?,
            s_moving: p.walk.four(anti, |r| Some(r.s))?,
        })
    }

    /// Phototaxis S (real demonstrator), FL FR BL BR.
    pub(crate) fn photo_s(&self) -> Option<[f64; 4]> {
        self.probes.as_ref()?.photo.four(Behaviour::Phototaxis, |r| Some(r.s))
    }

    /// Antiphototaxis S after the circling probe (the trained one), FL FR BL BR.
    pub(crate) fn s_circle(&self) -> Option<[f64; 4]> {
        self.probes.as_ref()?.circle.four(Behaviour::Antiphototaxis, |r| Some(r.s))
    }

    /// The causal rule in all four conditions (None until the probes are measured).
    pub fn imitates_causal(&self) -> Option<bool> {
        self.rates().map(|r| r.imitates())
    }

    /// Antiphototaxis S − S_control per condition FL FR BL BR (None for a table without
    /// its control).
    pub(crate) fn gaps(&self) -> Option<[f64; 4]> {
        self.table2.four(Behaviour::Antiphototaxis, |r| Some(r.s - r.s_control?))
    }

    /// It imitates: antiphototaxis S − S_control ≥ 0.8 in every condition.
    pub fn imitating(&self) -> bool {
        self.gaps().is_some_and(|g| g.iter().all(|&d| d >= IMITATING))
    }
}

pub(crate) fn path(out: &Path, run: u32) -> PathBuf {
    out.join(DIR).join(format!("run-{run:02}.ron"))
}

/// Run `run`'s result if it is of the agent now chosen for that run (not left over from
/// before a grown phase 2 was chosen again).
pub(crate) fn current(out: &Path, run: u32) -> Option<Imitation> {
    let r: Imitation = load_ron(&path(out, run), "imitation result").ok()?;
    let now = load_agent(out, run).ok()?;
    (&r.agent == now.best()).then_some(r)
}

/// Every run's current result, in run order (None where not measured yet).
pub fn all_current(out: &Path, plan: &Plan) -> Vec<Option<Imitation>> {
    (0..plan.runs_2).map(|k| current(out, k)).collect()
}

/// Measures run `run`'s chosen agent unless its current result exists (one without the
/// probes gets them).
pub(crate) fn run(
    out: &Path,
    plan: &Plan,
    run: u32,
    threads: usize,
    stop: &AtomicBool,
    report: &mut dyn FnMut(Event),
) -> Result<()> {
    let model = Model::new(plan.config_of(Phase::Two).clone())?;
    let opt = Options { reps: plan.final_reps, seed: plan.battery_seed(), threads };
    if let Some(mut r) = current(out, run) {
        if r.probes.is_none() {
            report(Event::Stage(format!(
                "imitation: phase-2 run {run}'s agent ({}), the probes (phototaxis; walk, circle), {} reps",
                r.agent.label, plan.final_reps
            )));
            let params = r.agent.genome.genes.decode(model.cfg.dt);
            r.probes = Some(probes(&model, &params, &opt, stop)?);
            save(out, &r)?;
        }
        return Ok(());
    }
    let agent = load_agent(out, run)
        .map_err(|e| Error::input(format!("imitation: run stage choose first ({e})")))?
        .best()
        .clone();
    report(Event::Stage(format!(
        "imitation: phase-2 run {run}'s agent ({}), antiphototaxis Table 2 with controls and the probes, {} reps",
        agent.label, plan.final_reps
    )));
    let params = agent.genome.genes.decode(model.cfg.dt);
    let spec = social::Spec { behaviours: &[Behaviour::Antiphototaxis], control: true, ..Default::default() };
    let table2 = social::run(&model, &params, &opt, spec, stop, |_, _| {})?;
    let probes = Some(probes(&model, &params, &opt, stop)?);
    save(out, &Imitation { run, agent, table2, probes })
}

/// A published replication (`--publish`'s layout, e.g. saved/replications/seed-2026)
/// gets what its imitation results lack: each run's probes, at the results' own
/// repetitions and seed under its phase-2 settings, and each agent's genome file. No
/// evolution and no table that exists is run again. Returns the runs measured.
pub fn add_probes_published(
    dir: &Path,
    threads: usize,
    stop: &AtomicBool,
    report: &mut dyn FnMut(Event),
) -> Result<u32> {
    let (plan, model) = super::plan::plan_and_phase2_model(dir)?;
    let mut done = 0;
    for run in 0..plan.runs_2 {
        let p = path(dir, run);
        let mut r: Imitation = load_ron(&p, "imitation result")?;
        if r.probes.is_none() {
            report(Event::Stage(format!("{}: run {run}'s probes, {} reps", dir.display(), r.table2.reps)));
            let params = r.agent.genome.genes.decode(model.cfg.dt);
            let opt = Options { reps: r.table2.reps, seed: r.table2.seed, threads };
            r.probes = Some(probes(&model, &params, &opt, stop)?);
            done += 1;
        }
        save(dir, &r)?;
    }
    Ok(done)
}

/// The report's table: one row per run, and the counts by both rules with their Wilson
/// 95 % intervals.
pub(crate) fn markdown(plan: &Plan, results: &[Option<Imitation>]) -> String {
    use std::fmt::Write;
    let mut md = format!(
        "\n## Imitating runs\n\nEvery phase-2 run's chosen agent, antiphototaxis Table 2 at {} reps, seed {}. The **old rule**: S − S_control ≥ {IMITATING} in all four conditions (a presence cue passes it: the ghost removes the robot as well as what it does). The **causal rule** (`replicate::criterion`): also S − S_still ≥ {p} and S − S_moving ≥ {p} (S_moving: the random-walk probe) in all four.\n\n| run | agent | S FL / FR / BL / BR | S_control | S_still | S_moving | old rule | causal rule (conditions) |\n|---|---|---|---|---|---|---|---|\n",
        plan.final_reps,
        plan.battery_seed(),
        p = super::criterion::PROBE_GAP
    );
    let four = |v: [f64; 4]| v.map(|x| format!("{x:.2}")).join(" / ");
    for (k, r) in results.iter().enumerate() {
        match r.as_ref().and_then(|r| r.gaps().map(|g| (r, g))) {
            Some((r, _)) => {
                let old = if r.imitating() { "yes" } else { "no" };
                match r.rates() {
                    Some(x) => {
                        let causal = if x.imitates() { "yes" } else { "no" };
                        let _ = writeln!(
                            md,
                            "| {k} | {} | {} | {} | {} | {} | {old} | {causal} ({}) |",
                            r.agent.label,
                            four(x.s),
                            four(x.s_control),
                            four(x.s_still),
                            four(x.s_moving),
                            x.causal_conditions()
                        );
                    }
                    None => {
                        let _ = writeln!(md, "| {k} | {} | | | | | {old} | probes not measured yet |", r.agent.label);
                    }
                }
            }
            None => {
                let _ = writeln!(md, "| {k} | not measured yet | | | | | | |");
            }
        }
    }
    let done = results.iter().flatten().count() as u32;
    let old = results.iter().flatten().filter(|r| r.imitating()).count() as u32;
    let with_probes: Vec<_> = results.iter().flatten().filter_map(|r| r.rates()).collect();
    let causal = with_probes.iter().filter(|x| x.imitates()).count() as u32;
    let ci = |k: u32, n: u32| {
        super::criterion::count_ci(k, n).map(|[lo, hi]| format!(" [{lo:.2}, {hi:.2}]")).unwrap_or_default()
    };
    let _ = writeln!(
        md,
        "\n**Old rule: {old} of {done} runs{}. Causal rule: {causal} of {}{}** (Wilson 95 % intervals; {} runs in the plan).",
        ci(old, done),
        with_probes.len(),
        ci(causal, with_probes.len() as u32),
        plan.runs_2
    );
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
            probes: None,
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
