//! What ships inside the binary: champion genomes with the settings they were evolved
//! under, and pane layouts, embedded with `include_str!` so the lab opens on something
//! alive with no files around it.

use mimic::config::Config;
use mimic::evolve::store::{parse_genome, GenomeFile};
use mimic::genome_source::GenomeSource;
use mimic::model::Model;
use mimic::phase::Phase;
use mimic::replicate::plan::Plan;
use std::path::Path;

const PLAN_2026: &str = include_str!("../../saved/replications/seed-2026/replicate.ron");
const PLAN_7021: &str = include_str!("../../saved/replications/seed-7021/replicate.ron");
const PLAN_7021C: &str = include_str!("../../saved/replications/seed-7021-controls/replicate.ron");

/// Shipped genomes, (name, RON text, the replicate.ron of the replication it comes from).
/// The first is the one the lab opens on. A replication's genome runs under that
/// replication's settings of the phase it records, as `--genome` gives them to the same
/// file in saved/ (`GenomeSource::resolve`); the others (outside any replication) under
/// the defaults.
pub const GENOMES: &[(&str, &str, Option<&str>)] = &[
    // The best agent of the three replications by the shipping rule written before the
    // third's batteries (saved/replications/seed-7021-controls/PLAN.md): the causal rule
    // passed in the most conditions, then the largest worst margin. It is the controls
    // replication's phase-2 run 5, battery agent 3: imitating in all four conditions by its
    // decision table (README, Results; docs/replication.md).
    (
        "7021-controls/agent-3",
        include_str!("../../saved/replications/seed-7021-controls/champions/phase2/agent-3.ron"),
        Some(PLAN_7021C),
    ),
    // Each replication's battery agents (best-ranked first) and seeding genomes (phase
    // 1): `mimic replicate --out DIR --publish saved/replications/seed-S`. Seed 7021's
    // agent 1 opened the lab until the third replication: cued by a robot's presence.
    ("7021/agent-1", include_str!("../../saved/replications/seed-7021/champions/phase2/agent-1.ron"), Some(PLAN_7021)),
    (
        "7021-controls/agent-0",
        include_str!("../../saved/replications/seed-7021-controls/champions/phase2/agent-0.ron"),
        Some(PLAN_7021C),
    ),
    (
        "7021-controls/agent-1",
        include_str!("../../saved/replications/seed-7021-controls/champions/phase2/agent-1.ron"),
        Some(PLAN_7021C),
    ),
    (
        "7021-controls/agent-2",
        include_str!("../../saved/replications/seed-7021-controls/champions/phase2/agent-2.ron"),
        Some(PLAN_7021C),
    ),
    ("2026/agent-0", include_str!("../../saved/replications/seed-2026/champions/phase2/agent-0.ron"), Some(PLAN_2026)),
    ("2026/agent-1", include_str!("../../saved/replications/seed-2026/champions/phase2/agent-1.ron"), Some(PLAN_2026)),
    ("2026/agent-2", include_str!("../../saved/replications/seed-2026/champions/phase2/agent-2.ron"), Some(PLAN_2026)),
    ("2026/agent-3", include_str!("../../saved/replications/seed-2026/champions/phase2/agent-3.ron"), Some(PLAN_2026)),
    ("7021/agent-0", include_str!("../../saved/replications/seed-7021/champions/phase2/agent-0.ron"), Some(PLAN_7021)),
    ("7021/agent-2", include_str!("../../saved/replications/seed-7021/champions/phase2/agent-2.ron"), Some(PLAN_7021)),
    ("7021/agent-3", include_str!("../../saved/replications/seed-7021/champions/phase2/agent-3.ron"), Some(PLAN_7021)),
    ("2026/seed-0", include_str!("../../saved/replications/seed-2026/champions/phase1/seed-0.ron"), Some(PLAN_2026)),
    ("2026/seed-1", include_str!("../../saved/replications/seed-2026/champions/phase1/seed-1.ron"), Some(PLAN_2026)),
    ("2026/seed-2", include_str!("../../saved/replications/seed-2026/champions/phase1/seed-2.ron"), Some(PLAN_2026)),
    ("7021/seed-0", include_str!("../../saved/replications/seed-7021/champions/phase1/seed-0.ron"), Some(PLAN_7021)),
    ("7021/seed-1", include_str!("../../saved/replications/seed-7021/champions/phase1/seed-1.ron"), Some(PLAN_7021)),
    ("7021/seed-2", include_str!("../../saved/replications/seed-7021/champions/phase1/seed-2.ron"), Some(PLAN_7021)),
    ("demo", include_str!("../../saved/demo.ron"), None),
    ("switcher", include_str!("../../saved/switcher.ron"), None),
];

/// The battery agents' decision tables (`batteries/decision-agent-K.ron`), by genome
/// name: what the lab's status line says each one learnt.
const DECISIONS: &[(&str, &str)] = &[
    (
        "7021-controls/agent-0",
        include_str!("../../saved/replications/seed-7021-controls/batteries/decision-agent-0.ron"),
    ),
    (
        "7021-controls/agent-1",
        include_str!("../../saved/replications/seed-7021-controls/batteries/decision-agent-1.ron"),
    ),
    (
        "7021-controls/agent-2",
        include_str!("../../saved/replications/seed-7021-controls/batteries/decision-agent-2.ron"),
    ),
    (
        "7021-controls/agent-3",
        include_str!("../../saved/replications/seed-7021-controls/batteries/decision-agent-3.ron"),
    ),
    ("7021/agent-0", include_str!("../../saved/replications/seed-7021/batteries/decision-agent-0.ron")),
    ("7021/agent-1", include_str!("../../saved/replications/seed-7021/batteries/decision-agent-1.ron")),
    ("7021/agent-2", include_str!("../../saved/replications/seed-7021/batteries/decision-agent-2.ron")),
    ("7021/agent-3", include_str!("../../saved/replications/seed-7021/batteries/decision-agent-3.ron")),
    ("2026/agent-0", include_str!("../../saved/replications/seed-2026/batteries/decision-agent-0.ron")),
    ("2026/agent-1", include_str!("../../saved/replications/seed-2026/batteries/decision-agent-1.ron")),
    ("2026/agent-2", include_str!("../../saved/replications/seed-2026/batteries/decision-agent-2.ron")),
    ("2026/agent-3", include_str!("../../saved/replications/seed-2026/batteries/decision-agent-3.ron")),
];

/// What a shipped agent's decision table says it learnt, in a few words
/// (`posteval::decision::label`); None for a genome without one.
pub fn verdict(name: &str) -> Option<String> {
    let name = name.strip_prefix("shipped/").unwrap_or(name);
    let (_, text) = DECISIONS.iter().find(|(n, _)| *n == name)?;
    let d: mimic::replicate::batteries::Decision = ron::from_str(text).ok()?;
    Some(mimic::posteval::decision::label(&d.table))
}

/// Shipped layouts, (name, RON text). "default" must exist.
pub const LAYOUTS: &[(&str, &str)] = &[
    ("default", include_str!("../../layouts/default.ron")),
    ("monitor", include_str!("../../layouts/monitor.ron")),
    ("trial", include_str!("../../layouts/trial.ron")),
    ("lab", include_str!("../../layouts/lab.ron")),
];

/// A genome the lab can step: where it came from, the file, and the model it runs under
/// (its settings: the lab steps it and runs its batteries as `mimic trial` and
/// `mimic post-eval --genome` do).
#[derive(Clone, Debug)]
pub struct NamedGenome {
    pub name: String,
    pub file: GenomeFile,
    pub model: Model,
    /// What its decision table says it learnt (shipped battery agents: "cued, not
    /// imitating", …), shown on the status line.
    pub verdict: Option<String>,
}

impl NamedGenome {
    /// A genome as `--genome PATH` names it (a genome file, a run directory or an agent
    /// file), with the settings that came with it (`GenomeSource::resolve`).
    pub fn load(name: String, path: &Path) -> mimic::error::Result<NamedGenome> {
        let r = GenomeSource::resolve(path)?;
        let model = Model::new(r.settings(None, None)?)?;
        Ok(NamedGenome { name, file: r.genome, model, verdict: None })
    }
}

/// The shipped genomes, parsed (a broken shipped file is a build bug: tests parse them
/// all), each with its replication's settings for the phase it records.
pub fn genomes() -> Vec<NamedGenome> {
    // Each replication's plan parsed once, not once per genome.
    let plans: Vec<(&str, Plan)> =
        [PLAN_2026, PLAN_7021, PLAN_7021C].into_iter().filter_map(|t| Some((t, ron::from_str(t).ok()?))).collect();
    let config = |file: &GenomeFile, plan: Option<&str>| -> Option<Config> {
        let (_, p) = plans.iter().find(|(t, _)| Some(*t) == plan)?;
        Some(p.config_of(file.phase.unwrap_or(Phase::One)).clone())
    };
    GENOMES
        .iter()
        .filter_map(|(name, text, plan)| {
            let file = parse_genome(text).ok()?;
            let model = Model::new(config(&file, *plan).unwrap_or_default()).ok()?;
            Some(NamedGenome { name: format!("shipped/{name}"), file, model, verdict: verdict(name) })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every battery agent's embedded decision table parses and is of that agent; the
    /// lab's opening agent is called what its table shows, and so is the one closest
    /// to imitation.
    #[test]
    fn shipped_agents_carry_their_decision_tables_verdict() {
        let all = genomes();
        for (name, text) in DECISIONS {
            let d: mimic::replicate::batteries::Decision = ron::from_str(text).unwrap();
            let g = all.iter().find(|g| g.name == format!("shipped/{name}")).unwrap();
            assert_eq!(d.agent.genome.genes, g.file.genes, "{name}: the table is of this agent");
            assert!(g.verdict.is_some(), "{name}");
        }
        assert_eq!(all[0].name, "shipped/7021-controls/agent-3");
        assert_eq!(all[0].verdict.as_deref(), Some("imitating"));
        assert_eq!(verdict("7021/agent-1").as_deref(), Some("cued, not imitating"));
        assert_eq!(verdict("2026/agent-1").as_deref(), Some("imitating in 3 of 4"));
        assert_eq!(verdict("demo"), None);
    }
}
