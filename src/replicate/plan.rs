//! `replicate.ron`: what a replication is (run counts, generations, seeds, selection
//! rules, battery sizes, the model config), written once and checked on every resume.

use crate::config::Config;
use crate::error::{Error, Result};
use crate::phase::Phase;
use crate::rng::run_seed;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The plan file in a replication's directory.
pub const PLAN_FILE: &str = "replicate.ron";

/// How a phase-2 run's agent is chosen among its best-fitness genome and final elite.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum ChooseBy {
    /// The mean of Table 1 S (F, B) and Table 2 S (both behaviours, 4 conditions).
    MeanS,
    /// The same, with each antiphototaxis S replaced by S − S_control (the §9 no-contact
    /// control): a learner that turns to antiphototaxis on its own (a clock, SPEC C-14)
    /// gains nothing there. The default: it is what the targets ask of an agent.
    #[default]
    Imitation,
}

/// `replicate.ron`: what a replication is — its runs, generations, selection and battery settings,
/// and the model settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// The saved-file format version it was written in.
    pub format: u32,
    /// The mimic version that wrote it.
    pub mimic_version: String,
    /// Base seed; run k of phase p gets `run_seed(seed, (p − 1)·1000 + k)` (`Plan::run_seed`).
    pub seed: u64,
    /// Phase-1 runs (the paper: 12).
    pub runs_1: u32,
    /// Generations of each phase-1 run.
    pub generations_1: u32,
    /// Number of seeding genomes taken from phase 1 (the paper: 3).
    pub seeding: u32,
    /// A seeding genome's run must have reached this best fitness (the paper: 0.8).
    pub select_threshold: f64,
    /// Table 1 repetitions of the tone-switch check on seeding candidates.
    pub check_reps: u32,
    /// A seeding candidate must reach this Table 1 S in both F and B (it switches on the tone).
    pub check_min_s: f64,
    /// Phase-2 runs (the paper: 12, 4 per seeding genome).
    pub runs_2: u32,
    /// Generations of each phase-2 run.
    pub generations_2: u32,
    /// Social-battery repetitions used to choose each phase-2 run's best agent.
    pub choose_reps: u32,
    /// What the choice of each phase-2 run's agent maximises.
    #[serde(default)]
    pub choose_by: ChooseBy,
    /// The best agents that get the full batteries (the paper: 4).
    pub best_agents: u32,
    /// Repetitions of the final batteries (the paper: 1000).
    pub final_reps: u32,
    /// Demo lengths of the final sweep (Figs. 6–7): 1..=sweep_max_len.
    pub sweep_max_len: u32,
    /// Repetitions per demo length in the sweep.
    pub sweep_reps: u32,
    /// Runs advance in turns of this many generations, so all progress evenly.
    pub chunk: u32,
    /// The model settings (phase 1's, and phase 2's unless `config_2` says otherwise).
    pub config: Config,
    /// Phase-2 model settings when they differ from `config` (e.g. C-16 or C-15, which
    /// only phase 2 reads). May be set or changed on resume until phase 2 has begun.
    #[serde(default)]
    pub config_2: Option<Config>,
    /// Phase 1 was not evolved here: its seeding genomes, selection and histories were
    /// copied from this published replication (`replicate::reuse`), and stages phase1
    /// and select are skipped. Not written when None (earlier plans keep their bytes).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub phase1_from: Option<String>,
}

impl Plan {
    /// Run k of phase `phase`: `phase1/run-KK` or `phase2/run-KK` under `out`.
    pub(crate) fn dir(out: &Path, phase: Phase, k: u32) -> PathBuf {
        out.join(format!("phase{phase}")).join(format!("run-{k:02}"))
    }
    /// The number of runs of phase `phase` (`runs_1`, `runs_2`).
    pub(crate) fn runs(&self, phase: Phase) -> u32 {
        match phase {
            Phase::One => self.runs_1,
            Phase::Two => self.runs_2,
        }
    }
    /// The generations of each run of phase `phase` (`generations_1`, `generations_2`).
    pub(crate) fn generations(&self, phase: Phase) -> u32 {
        match phase {
            Phase::One => self.generations_1,
            Phase::Two => self.generations_2,
        }
    }
    /// The directory a publication of this replication is given under saved/replications/:
    /// `seed-7021`, or `seed-7021-controls` when phase 2 does not use the paper's fitness
    /// (the report's reproduce commands name it).
    pub(crate) fn published_name(&self) -> String {
        match self.config_of(Phase::Two).phase2_fitness {
            crate::config::Phase2Fitness::Paper => format!("seed-{}", self.seed),
            f => format!("seed-{}-{}", self.seed, f.name()),
        }
    }
    /// The settings of phase `phase`'s runs (and of the post-evaluation of their agents).
    pub fn config_of(&self, phase: Phase) -> &Config {
        match (phase, &self.config_2) {
            (Phase::Two, Some(c)) => c,
            _ => &self.config,
        }
    }
    /// The seed of run k of phase `phase`: `run_seed(seed, k)` in phase 1,
    /// `run_seed(seed, 1000 + k)` in phase 2.
    pub(crate) fn run_seed(&self, phase: Phase, k: u32) -> u64 {
        let base = match phase {
            Phase::One => 0,
            Phase::Two => 1000,
        };
        run_seed(self.seed, base + k as u64)
    }
    /// The seed of the final batteries: not `seed`, which the seeding check and the agent
    /// choice use, so the reported tables are not scored on the trials the agents were
    /// chosen on (`mimic post-eval … --seed` with this value gives the same tables).
    pub(crate) fn battery_seed(&self) -> u64 {
        self.seed.wrapping_add(1)
    }

    /// Refuses a plan whose numbers cannot make a replication (zero runs, more seeding genomes than
    /// runs, …).
    pub fn check(&self) -> Result<()> {
        let bad = |m: &str| Err(Error::input(m.to_string()));
        for (flag, n) in [("--runs", self.runs_1), ("--runs-2", self.runs_2)] {
            if n == 0 {
                return Err(Error::input(format!("{flag} must be ≥ 1, not 0")));
            }
        }
        if self.seeding == 0 || self.seeding > self.runs_1 {
            return bad("--seeding must be in 1..=runs (seeding genomes come from different runs)");
        }
        if !self.runs_2.is_multiple_of(self.seeding) {
            return bad("--runs-2 must be a multiple of --seeding (each seeding genome seeds the same number of runs)");
        }
        if self.best_agents == 0 || self.best_agents > self.runs_2 {
            return bad("--best-agents must be in 1..=runs-2");
        }
        for (flag, n) in [("--generations-1", self.generations_1), ("--generations-2", self.generations_2)] {
            if n == 0 {
                return Err(Error::input(format!("{flag} must be ≥ 1, not 0")));
            }
        }
        let max = crate::posteval::MAX_REPS;
        for (flag, r) in [
            ("--check-reps", self.check_reps),
            ("--choose-reps", self.choose_reps),
            ("--reps", self.final_reps),
            ("--sweep-reps", self.sweep_reps),
        ] {
            if r == 0 || r > max {
                return Err(Error::input(format!("{flag} must be in 1..={max}, not {r}")));
            }
        }
        if self.chunk == 0 {
            return bad("--chunk must be ≥ 1");
        }
        if !(self.select_threshold.is_finite()) {
            return Err(Error::input(format!(
                "--select-threshold must be a finite fitness, not {}",
                self.select_threshold
            )));
        }
        if !(0.0..=1.0).contains(&self.check_min_s) {
            return Err(Error::input(format!(
                "--check-min-s must be a success rate in 0..=1, not {}",
                self.check_min_s
            )));
        }
        self.config.validate()?;
        if let Some(c) = &self.config_2 {
            c.validate().map_err(|e| e.context("--config-2"))?;
        }
        // The batteries' sweep runs under the phase-2 settings: its demo-trials are at most
        // that many steps long.
        let steps = self.config_2.as_ref().unwrap_or(&self.config).max_steps;
        if self.sweep_max_len == 0 || self.sweep_max_len > steps {
            return Err(Error::input(format!(
                "--sweep-max-len must be in 1..={steps} (the phase-2 max_steps), not {}",
                self.sweep_max_len
            )));
        }
        Ok(())
    }
}

/// The plan of the published replication `dir` (its replicate.ron) and the model of its
/// phase 2, what `--add-probes` measures under.
pub(crate) fn plan_and_phase2_model(dir: &Path) -> Result<(Plan, crate::model::Model)> {
    let plan: Plan = crate::io::load_ron(&dir.join(PLAN_FILE), "replication plan")?;
    let model = crate::model::Model::new(plan.config_of(Phase::Two).clone())?;
    Ok((plan, model))
}

/// The lock of a whole-pipeline `mimic replicate` on its plan directory (`OUT/lock`,
/// marked with host and pid), held while it runs: a second pipeline on the same plan is
/// refused, and `mimic status` tells the runs it will evolve in turn (`queued`) from
/// those nobody will (`stopped`). Stage jobs (`--stage`, Slurm's job arrays) do not take
/// it: they run side by side, each run under its own lock.
pub fn lock_plan(out: &std::path::Path) -> crate::error::Result<std::fs::File> {
    let p = out.join("lock");
    let mut f =
        crate::io::lock_file(&p, || format!("{}: another `mimic replicate` is running this plan", out.display()))?;
    crate::io::mark_lock_owner(&mut f);
    Ok(f)
}

/// A tiny plan for unit tests.
#[cfg(test)]
pub(crate) fn test_plan() -> Plan {
    tests::plan()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::DemoLength;
    use crate::evolve::store::FORMAT_VERSION;
    use crate::io::{load_ron, to_ron};

    pub(super) fn plan() -> Plan {
        Plan {
            format: FORMAT_VERSION,
            mimic_version: "test".into(),
            seed: 1,
            runs_1: 2,
            generations_1: 3,
            seeding: 1,
            select_threshold: 0.8,
            check_reps: 1,
            check_min_s: 0.9,
            runs_2: 1,
            generations_2: 3,
            choose_reps: 1,
            choose_by: ChooseBy::Imitation,
            best_agents: 1,
            final_reps: 1,
            sweep_max_len: 2,
            sweep_reps: 1,
            chunk: 1,
            config: Config::default(),
            config_2: None,
            phase1_from: None,
        }
    }

    fn c16() -> Config {
        Config { demo_length: DemoLength::Random { min: 300, max: 600 }, ..Config::default() }
    }

    #[test]
    fn a_plan_without_config_2_reads_as_phase_2_like_phase_1() {
        // Plans written before `config_2` existed have no such field.
        let d = tempfile::tempdir().unwrap();
        let text = to_ron(&plan()).replace("config_2: None,", "");
        assert!(!text.contains("config_2"));
        std::fs::write(d.path().join(PLAN_FILE), text).unwrap();
        let p = Plan::open(d.path(), plan()).unwrap();
        assert_eq!(p.config_2, None);
        assert_eq!(p.config_of(Phase::Two), &Config::default());
    }

    #[test]
    fn config_2_can_change_until_phase_2_begins() {
        let d = tempfile::tempdir().unwrap();
        Plan::open(d.path(), plan()).unwrap();
        let with = Plan { config_2: Some(c16()), ..plan() };
        let p = Plan::open(d.path(), with.clone()).unwrap();
        assert_eq!(p.config_of(Phase::Two), &c16());
        assert_eq!(p.config_of(Phase::One), &Config::default());
        // Recorded: a resume without the flag keeps it.
        let again: Plan = load_ron(&d.path().join(PLAN_FILE), "plan").unwrap();
        assert_eq!(again.config_2, Some(c16()));
        // Once phase 2 has begun it is fixed.
        std::fs::create_dir_all(d.path().join("phase2").join("run-00")).unwrap();
        let e = Plan::open(d.path(), plan()).unwrap_err().to_string();
        assert!(e.contains("--config-2 can change only until phase 2 begins"), "{e}");
        assert_eq!(Plan::open(d.path(), with).unwrap().config_of(Phase::Two), &c16());
    }

    #[test]
    fn a_bad_config_2_is_refused() {
        let d = tempfile::tempdir().unwrap();
        let bad = Config { demo_length: DemoLength::Random { min: 700, max: 600 }, ..Config::default() };
        let e = Plan::open(d.path(), Plan { config_2: Some(bad), ..plan() }).unwrap_err().to_string();
        assert!(e.contains("--config-2"), "{e}");
        assert!(!d.path().join(PLAN_FILE).exists());
    }

    #[test]
    fn generations_2_can_shrink_until_phase_2_begins_and_generations_1_is_then_fixed() {
        let d = tempfile::tempdir().unwrap();
        Plan::open(d.path(), plan()).unwrap();
        let cut = Plan { generations_2: 2, ..plan() };
        assert_eq!(Plan::open(d.path(), cut.clone()).unwrap().generations_2, 2);
        let again: Plan = load_ron(&d.path().join(PLAN_FILE), "plan").unwrap();
        assert_eq!(again.generations_2, 2);
        let e = Plan::open(d.path(), Plan { generations_1: 2, ..cut.clone() }).unwrap_err().to_string();
        assert!(e.contains("can only grow"), "{e}");
        std::fs::create_dir_all(d.path().join("phase2").join("run-00")).unwrap();
        let e = Plan::open(d.path(), Plan { generations_2: 1, ..cut.clone() }).unwrap_err().to_string();
        assert!(e.contains("can only grow") && !e.contains("shrink"), "{e}");
        let e = Plan::open(d.path(), Plan { generations_1: 4, ..cut.clone() }).unwrap_err().to_string();
        assert!(e.contains("--generations-1 cannot change once phase 2 has begun"), "{e}");
        assert_eq!(Plan::open(d.path(), Plan { generations_2: 5, ..cut }).unwrap().generations_2, 5);
    }
}
