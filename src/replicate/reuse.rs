//! A replication that reuses another's phase 1 (`mimic replicate --phase1-from DIR`):
//! phase 2 evolves here from the seeding genomes that a published replication (DIR, the
//! layout of `--publish`) chose, under this plan's phase-2 settings; phase 1 and stage
//! select are not run again. The plan starts as DIR's replicate.ron (so its seed, run
//! counts and generations, and the phase-1 settings the seeding genomes were evolved
//! under), records DIR in `phase1_from`, and copies in DIR's `selection.ron`, its
//! seeding genomes (`champions/phase1/seed-K.ron` → `seeding/seed-K.ron`) and its
//! phase-1 histories (`histories/phase1-run-KK.csv`, for the report).

use super::plan::{Plan, PLAN_FILE};
use super::select::seeding::{seeding_path, SELECTION_FILE};
use crate::error::{Error, Result};
use crate::evolve::store::load_genome;
use crate::io::{load_ron, write_atomic};
use std::path::{Path, PathBuf};

/// Where the copied phase-1 histories go: `phase1-histories/phase1-run-KK.csv`.
pub(crate) const HISTORIES: &str = "phase1-histories";

/// The plan of the published replication `from`, with `phase1_from` naming it.
pub fn base_plan(from: &Path) -> Result<Plan> {
    let p = from.join(PLAN_FILE);
    if !p.exists() {
        return Err(Error::input(format!(
            "--phase1-from {}: no {PLAN_FILE} there (name a published replication, e.g. saved/replications/seed-7021)",
            from.display()
        )));
    }
    let mut plan: Plan = load_ron(&p, "replication plan")?;
    plan.phase1_from = Some(from.display().to_string());
    Ok(plan)
}

/// Copies what phase 2 needs of `from`'s phase 1 into the new replication `out`:
/// selection.ron, the seeding genomes and the phase-1 histories. Each file is read
/// (and a genome parsed) before anything is written.
pub fn adopt(from: &Path, out: &Path, plan: &Plan) -> Result<()> {
    let selection = from.join(SELECTION_FILE);
    let sel_text = std::fs::read(&selection).map_err(|e| Error::io(&selection, e))?;
    let genomes: Vec<_> = (0..plan.seeding)
        .map(|k| {
            let p = from.join("champions/phase1").join(format!("seed-{k}.ron"));
            load_genome(&p)?;
            std::fs::read(&p).map(|b| (k, b)).map_err(|e| Error::io(&p, e))
        })
        .collect::<Result<_>>()?;
    let mut histories: Vec<(PathBuf, Vec<u8>)> = vec![];
    for k in 0..plan.runs_1 {
        let p = from.join("histories").join(format!("phase1-run-{k:02}.csv"));
        if let Ok(b) = std::fs::read(&p) {
            histories.push((out.join(HISTORIES).join(format!("phase1-run-{k:02}.csv")), b));
        }
    }
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    write_atomic(&out.join(SELECTION_FILE), &sel_text)?;
    for (k, g) in &genomes {
        write_atomic(&seeding_path(out, *k), g)?;
    }
    for (p, b) in &histories {
        write_atomic(p, b)?;
    }
    Ok(())
}
