//! Battery tables of a published replication that were measured before the still
//! demonstrator and the intervals existed (no S_still, no per-cluster sums) are measured
//! again at their own repetitions, seed and phase-2 settings: Table 1, Table 2 and the
//! sweep. The new tables must give back every number the published ones hold — S, the
//! error rates, the counts, S_control — or nothing is written; what they add is S_still
//! and the sums the 95 % intervals need. No evolution is rerun.

use super::batteries::{load_results, results_path, write_csvs, AgentResults};
use super::Event;
use crate::error::{Error, Result};
use crate::io::save_ron;
use crate::posteval::{individual, social, sweep, Options};
use crate::task::Behaviour;
use std::path::Path;
use std::sync::atomic::AtomicBool;

/// Whether `r`'s tables lack what today's batteries record.
pub fn stale(r: &AgentResults) -> bool {
    r.table1.rows.iter().any(|x| x.counts.runs == 0)
        || r.table2.rows.iter().any(|x| x.s_still.is_none() || x.counts.reps == 0)
        || r.sweep.rows.iter().any(|x| x.counts.reps == 0)
}

/// The sweep as one written before its interval sums.
fn sweep_old_fields(s: &sweep::Sweep) -> sweep::Sweep {
    let mut s = s.clone();
    for r in &mut s.rows {
        r.counts = sweep::Counts { reps: 0, sq_successes: 0, ..r.counts };
    }
    s
}

/// Table 1 as a table written before the interval sums held it.
fn table1_old_fields(t: &individual::Table1) -> individual::Table1 {
    let strip = |c: &individual::Counts| individual::Counts { runs: 0, sq: [0; 3], ..*c };
    let mut t = t.clone();
    for r in &mut t.rows {
        r.counts = strip(&r.counts);
        r.groups = r.groups.iter().map(strip).collect();
    }
    t
}

/// Table 2 as a table written before the still control and the interval sums held it.
fn table2_old_fields(t: &social::Table2) -> social::Table2 {
    let strip = |c: &social::Counts| social::Counts { reps: 0, sq: [0; 4], ..*c };
    let mut t = t.clone();
    for r in &mut t.rows {
        r.counts = strip(&r.counts);
        r.control = r.control.as_ref().map(strip);
        r.s_still = None;
        r.still = None;
    }
    t
}

/// Measures the stale battery agents of the published replication in `dir` again (see the
/// module) and writes their results and CSVs; returns how many. An agent whose tables do
/// not come back the same is an error naming it, and its files are left as they were.
pub fn refresh_published(dir: &Path, threads: usize, stop: &AtomicBool, report: &mut dyn FnMut(Event)) -> Result<u32> {
    let (plan, model) = super::plan::plan_and_phase2_model(dir)?;
    let mut done = 0;
    for rank in 0..plan.best_agents {
        if !results_path(dir, rank).exists() {
            continue;
        }
        let old = load_results(dir, rank)?;
        if !stale(&old) {
            continue;
        }
        report(Event::Stage(format!(
            "{}: agent {rank}'s Table 1, Table 2 and sweep again at {} reps, seed {} (for S_still and the intervals)",
            dir.display(),
            old.table2.reps,
            old.table2.seed
        )));
        let params = old.agent.genome.genes.decode(model.cfg.dt);
        let opt1 = Options { reps: old.table1.reps, seed: old.table1.seed, threads };
        let table1 = individual::run(&model, &params, &opt1, stop, |_, _| {})?;
        let behaviours: Vec<Behaviour> = [Behaviour::Phototaxis, Behaviour::Antiphototaxis]
            .into_iter()
            .filter(|b| old.table2.rows.iter().any(|r| r.behaviour == *b))
            .collect();
        let opt2 = Options { reps: old.table2.reps, seed: old.table2.seed, threads };
        let spec = social::Spec {
            behaviours: &behaviours,
            control: old.table2.control,
            demonstrator: old.table2.demonstrator,
        };
        let table2 = social::run(&model, &params, &opt2, spec, stop, |_, _| {})?;
        if table1_old_fields(&table1) != table1_old_fields(&old.table1) {
            return Err(Error::input(format!(
                "{}: agent {rank}'s Table 1 measured again differs from the published one (not written)",
                dir.display()
            )));
        }
        if table2_old_fields(&table2) != table2_old_fields(&old.table2) {
            return Err(Error::input(format!(
                "{}: agent {rank}'s Table 2 measured again differs from the published one (not written)",
                dir.display()
            )));
        }
        let bs: Vec<Behaviour> = [Behaviour::Phototaxis, Behaviour::Antiphototaxis]
            .into_iter()
            .filter(|b| old.sweep.rows.iter().any(|r| r.behaviour == *b))
            .collect();
        let opt3 = Options { reps: old.sweep.reps, seed: old.sweep.seed, threads };
        let sweep = sweep::run(&model, &params, &opt3, &bs, old.sweep.max_len, stop, |_, _| {})?;
        if sweep_old_fields(&sweep) != sweep_old_fields(&old.sweep) {
            return Err(Error::input(format!(
                "{}: agent {rank}'s sweep measured again differs from the published one (not written)",
                dir.display()
            )));
        }
        let r = AgentResults { table1, table2, sweep, ..old };
        write_csvs(&dir.join("batteries"), &r)?;
        save_ron(&results_path(dir, rank), &r)?;
        done += 1;
    }
    Ok(done)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_old_fields_ignore_exactly_what_old_tables_lack() {
        let c =
            social::Counts { copy_trials: 8, successes: 5, e3: 3, reps: 1, sq: [25, 9, 0, 0], ..Default::default() };
        let row = social::Row {
            behaviour: Behaviour::Antiphototaxis,
            condition: crate::task::Condition::ALL[0],
            s: 0.625,
            e3: 0.375,
            e4: 0.0,
            e5: 0.0,
            counts: c,
            s_control: Some(0.0),
            control: Some(c),
            s_still: Some(0.5),
            still: Some(c),
        };
        let t = social::Table2 { reps: 1, seed: 3, control: true, demonstrator: Default::default(), rows: vec![row] };
        let mut older = t.clone();
        older.rows[0].counts.reps = 0;
        older.rows[0].counts.sq = [0; 4];
        older.rows[0].s_still = None;
        older.rows[0].still = None;
        assert_eq!(table2_old_fields(&t), table2_old_fields(&older));
        // A different count is a different table.
        let mut other = older.clone();
        other.rows[0].counts.successes = 4;
        assert_ne!(table2_old_fields(&t), table2_old_fields(&other));
        let mut other = older;
        other.rows[0].s_control = Some(0.125);
        assert_ne!(table2_old_fields(&t), table2_old_fields(&other));
    }
}
