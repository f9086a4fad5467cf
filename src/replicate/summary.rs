//! `report/summary.json`: a replication in the numbers a script compares across
//! replications (issue #17): how many runs reached what, and the best agent's tables.

use super::batteries::AgentResults;
use super::imitation::Imitation;
use super::plan::Plan;
use crate::task::{Behaviour, Condition};
use serde::Serialize;

/// `report/summary.json`: a replication in the numbers a script compares across replications.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    pub(crate) seed: u64,
    /// "paper" or "controls": what phase 2's fitness rewarded (`Config::phase2_fitness`).
    pub(crate) phase2_fitness: &'static str,
    pub(crate) phase1_runs: u32,
    pub(crate) phase1_runs_over_0_8: u32,
    /// Phase-2 runs in the plan.
    pub phase2_runs: u32,
    /// Phase-2 runs whose chosen agent has antiphototaxis S − S_control ≥ 0.8 in every
    /// condition (stage `imitation`: Table 2 with the controls at the batteries'
    /// repetitions, `phase2_imitating_reps`, and seed); None until every run is measured.
    pub phase2_runs_imitating: Option<u32>,
    pub(crate) phase2_imitating_reps: u32,
    /// The Wilson 95 % interval of `phase2_runs_imitating` / `phase2_runs`.
    pub(crate) phase2_runs_imitating_ci: Option<[f64; 2]>,
    /// Phase-2 runs whose agent imitates by the causal rule (`criterion`: also
    /// S − S_still ≥ 0.5 and S − S_moving ≥ 0.5) in every condition, and its interval;
    /// None until every run's probes are measured.
    pub phase2_runs_imitating_causal: Option<u32>,
    pub(crate) phase2_runs_imitating_causal_ci: Option<[f64; 2]>,
    /// Every phase-2 run's agent, in run order (those measured so far).
    pub(crate) runs: Vec<RunRates>,
    pub(crate) best_agent: Option<BestAgent>,
}

/// One phase-2 run's agent, FL FR BL BR, at `phase2_imitating_reps`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub(crate) struct RunRates {
    pub(crate) run: u32,
    pub(crate) anti_s: [f64; 4],
    pub(crate) s_control: [f64; 4],
    pub(crate) s_still: [f64; 4],
    /// After the random-walk probe (held out of the `controls` fitness).
    pub(crate) s_moving: [f64; 4],
    /// After the circling probe (trained on under `controls`).
    pub(crate) s_circle: [f64; 4],
    pub(crate) photo_s: [f64; 4],
    /// The causal rule in all four conditions.
    pub(crate) imitates_anti: bool,
    /// The old rule (S − S_control ≥ 0.8) in all four conditions.
    pub(crate) imitates_anti_old_rule: bool,
}

/// The best agent by the shipping rule ([`shipped_best`]), at the batteries'
/// repetitions; conditions FL FR BL BR.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub(crate) struct BestAgent {
    /// Its rank in the batteries (0: the pipeline's agent 0).
    pub(crate) rank: u32,
    /// Whether it passes the short-demo check (false only when no agent does and the
    /// rule falls back to agent 0).
    pub(crate) short_demo_check: bool,
    pub(crate) run: u32,
    pub(crate) reps: u32,
    pub(crate) table1_s: [f64; 2],
    pub(crate) anti_s: [f64; 4],
    pub(crate) photo_s: [f64; 4],
    /// Antiphototaxis S_control (the ghost).
    pub(crate) s_control: [f64; 4],
    /// Antiphototaxis S_still (None in batteries computed before the control existed).
    pub(crate) s_still: Option<[f64; 4]>,
    /// Antiphototaxis S after the random-walk probe, from its run's imitation result (the
    /// same reps, seed and model); None until measured.
    pub(crate) s_moving: Option<[f64; 4]>,
    /// Antiphototaxis copy success after a 1- and a 2-step demo: the larger of the two.
    pub(crate) anti_s_short_demo: [f64; 4],
}

/// Antiphototaxis after a 1–2-step demo at or below which an agent passes the short-demo
/// check, in every condition.
pub const SHORT_DEMO_MAX: f64 = 0.05;

/// Antiphototaxis copy success after a 1- and a 2-step demo (the larger), FL FR BL BR.
pub fn short_demo(r: &AgentResults) -> [f64; 4] {
    Condition::ALL.map(|c| {
        r.sweep
            .rows
            .iter()
            .filter(|x| x.behaviour == Behaviour::Antiphototaxis && x.condition == c && x.length <= 2)
            .map(|x| x.success)
            .fold(0.0, f64::max)
    })
}

/// The shipping rule's best agent among the battery agents (`agents` in rank order,
/// docs/replication.md): the first that passes the short-demo check, else the first,
/// with whether it passed.
pub fn shipped_best(agents: &[AgentResults]) -> Option<(&AgentResults, bool)> {
    let pass = |r: &&AgentResults| short_demo(r).iter().all(|&s| s <= SHORT_DEMO_MAX);
    agents.iter().find(pass).map(|r| (r, true)).or_else(|| agents.first().map(|r| (r, false)))
}

/// Agent 0's numbers from its batteries; S_still from its run's imitation table (the same
/// trials: reps, seed and model) where batteries made before the still control lack it.
fn best_agent(r: &AgentResults, check: bool, imitation: &[Option<Imitation>]) -> Option<BestAgent> {
    let (anti, t) = (Behaviour::Antiphototaxis, &r.table2);
    Some(BestAgent {
        rank: r.rank,
        short_demo_check: check,
        run: r.agent.run,
        reps: r.table2.reps,
        table1_s: [r.table1.rows.first()?.s, r.table1.rows.get(1)?.s],
        anti_s: t.four(anti, |x| Some(x.s))?,
        photo_s: t.four(Behaviour::Phototaxis, |x| Some(x.s))?,
        s_control: t.four(anti, |x| x.s_control)?,
        s_still: t.four(anti, |x| x.s_still).or_else(|| {
            let m = imitation.get(r.agent.run as usize)?.as_ref().filter(|m| m.agent == r.agent)?;
            m.table2.four(anti, |x| x.s_still)
        }),
        s_moving: imitation
            .get(r.agent.run as usize)
            .and_then(|m| m.as_ref())
            .filter(|m| m.agent == r.agent)
            .and_then(|m| m.rates())
            .map(|x| x.s_moving),
        anti_s_short_demo: short_demo(r),
    })
}

/// A run's rates, once its probes are measured.
pub(crate) fn run_rates(m: &Imitation) -> Option<RunRates> {
    let r = m.rates()?;
    Some(RunRates {
        run: m.run,
        anti_s: r.s,
        s_control: r.s_control,
        s_still: r.s_still,
        s_moving: r.s_moving,
        s_circle: m.s_circle()?,
        photo_s: m.photo_s()?,
        imitates_anti: r.imitates(),
        imitates_anti_old_rule: r.imitates_old_rule(),
    })
}

/// The summary from what the report already read: each phase-1 run's best fitness, each
/// phase-2 run's imitation result (None: not measured yet), and the battery agents'
/// results in rank order.
pub(crate) fn summary(
    plan: &Plan,
    phase1_best: &[f64],
    imitation: &[Option<Imitation>],
    agents: &[AgentResults],
) -> Summary {
    let all = imitation.len() == plan.runs_2 as usize && imitation.iter().all(Option::is_some);
    let old = all.then(|| imitation.iter().flatten().filter(|r| r.imitating()).count() as u32);
    let runs: Vec<RunRates> = imitation.iter().flatten().filter_map(run_rates).collect();
    let causal =
        (all && runs.len() == plan.runs_2 as usize).then(|| runs.iter().filter(|r| r.imitates_anti).count() as u32);
    let ci = |k: Option<u32>| k.and_then(|k| super::criterion::count_ci(k, plan.runs_2));
    Summary {
        seed: plan.seed,
        phase2_fitness: plan.config_of(crate::phase::Phase::Two).phase2_fitness.name(),
        phase1_runs: plan.runs_1,
        phase1_runs_over_0_8: phase1_best.iter().filter(|&&f| f > 0.8).count() as u32,
        phase2_runs: plan.runs_2,
        phase2_runs_imitating: old,
        phase2_imitating_reps: plan.final_reps,
        phase2_runs_imitating_ci: ci(old),
        phase2_runs_imitating_causal: causal,
        phase2_runs_imitating_causal_ci: ci(causal),
        runs,
        best_agent: shipped_best(agents).and_then(|(r, check)| best_agent(r, check, imitation)),
    }
}

pub(crate) fn json(s: &Summary) -> String {
    let mut t = serde_json::to_string_pretty(s).expect("a summary serialises");
    t.push('\n');
    t
}
