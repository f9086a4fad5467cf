//! `replicate.ron`: what a replication is (run counts, generations, seeds, selection
//! rules, battery sizes, the model config), written once and checked on every resume.

use crate::config::Config;
use crate::error::{Error, Result};
use crate::evolve::store::{load_ron, save_ron, FORMAT_VERSION};
use crate::rng::run_seed;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

pub const PLAN_FILE: &str = "replicate.ron";

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    pub format: u32,
    pub mimic_version: String,
    /// Base seed; run k of phase p gets `run_seed(seed, p·1000 + k)`.
    pub seed: u64,
    pub runs_1: u32,
    pub generations_1: u32,
    /// Number of seeding genomes taken from phase 1 (the paper: 3).
    pub seeding: u32,
    /// A seeding genome's run must have reached this best fitness (the paper: 0.8).
    pub select_threshold: f64,
    /// Table 1 repetitions of the tone-switch check on seeding candidates.
    pub check_reps: u32,
    /// A seeding candidate must reach this Table 1 S in both F and B (it switches on the tone).
    pub check_min_s: f64,
    pub runs_2: u32,
    pub generations_2: u32,
    /// Social-battery repetitions used to choose each phase-2 run's best agent.
    pub choose_reps: u32,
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
    pub config: Config,
}

impl Plan {
    pub fn dir_1(out: &Path, k: u32) -> PathBuf {
        out.join("phase1").join(format!("run-{k:02}"))
    }
    pub fn dir_2(out: &Path, k: u32) -> PathBuf {
        out.join("phase2").join(format!("run-{k:02}"))
    }
    pub fn seed_1(&self, k: u32) -> u64 {
        run_seed(self.seed, k as u64)
    }
    pub fn seed_2(&self, k: u32) -> u64 {
        run_seed(self.seed, 1000 + k as u64)
    }

    pub fn check(&self) -> Result<()> {
        let bad = |m: &str| Err(Error::input(m.to_string()));
        if self.runs_1 == 0 || self.runs_2 == 0 {
            return bad("--runs must be ≥ 1");
        }
        if self.seeding == 0 || self.seeding > self.runs_1 {
            return bad("--seeding must be in 1..=runs (seeding genomes come from different runs)");
        }
        if self.runs_2 % self.seeding != 0 {
            return bad("--runs-2 must be a multiple of --seeding (each seeding genome seeds the same number of runs)");
        }
        if self.best_agents == 0 || self.best_agents > self.runs_2 {
            return bad("--best-agents must be in 1..=runs-2");
        }
        if self.generations_1 == 0 || self.generations_2 == 0 {
            return bad("generations must be ≥ 1");
        }
        if [self.check_reps, self.choose_reps, self.final_reps, self.sweep_reps]
            .iter()
            .any(|&r| r == 0 || r > 1_000_000)
        {
            return bad("repetition counts must be in 1..=1000000");
        }
        if self.chunk == 0 {
            return bad("--chunk must be ≥ 1");
        }
        self.config.validate().map_err(Error::input)
    }

    /// Loads the plan of `out`, or writes `fresh` there if none exists. An existing plan
    /// may only be extended (more generations); any other difference is an error naming it.
    pub fn open(out: &Path, fresh: Plan) -> Result<Plan> {
        let p = out.join(PLAN_FILE);
        if !p.exists() {
            fresh.check()?;
            save_ron(&p, &fresh)?;
            return Ok(fresh);
        }
        let mut old: Plan = load_ron(&p, "replication plan")?;
        if old.format != FORMAT_VERSION {
            return Err(Error::input(format!(
                "{}: written by mimic {} (format {}); this mimic reads format {FORMAT_VERSION}",
                p.display(),
                old.mimic_version,
                old.format
            )));
        }
        let mut cmp = fresh.clone();
        cmp.format = old.format;
        cmp.mimic_version = old.mimic_version.clone();
        cmp.generations_1 = old.generations_1;
        cmp.generations_2 = old.generations_2;
        cmp.chunk = old.chunk;
        if cmp != old {
            return Err(Error::input(format!(
                "{}: this replication was started with other settings (only --generations-1/-2 may grow); \
                 resume it without the changed flags, or use another --out",
                p.display()
            )));
        }
        if fresh.generations_1 < old.generations_1 || fresh.generations_2 < old.generations_2 {
            return Err(Error::input(format!(
                "{}: generations can only grow ({} / {} already planned)",
                p.display(),
                old.generations_1,
                old.generations_2
            )));
        }
        if fresh.generations_1 != old.generations_1
            || fresh.generations_2 != old.generations_2
            || fresh.chunk != old.chunk
        {
            old.generations_1 = fresh.generations_1;
            old.generations_2 = fresh.generations_2;
            old.chunk = fresh.chunk;
            save_ron(&p, &old)?;
        }
        Ok(old)
    }
}
