//! Opening a replication's directory: the plan it holds (or the one an interrupted grow
//! was moving to), a new plan written, or the command line's plan checked against the
//! one on disk and, where only generations grow, the plan grown — keeping what the old
//! plan chose and measured in `earlier/`, with its report made current first.

use super::earlier;
use super::plan::{Plan, PLAN_FILE};
use crate::error::{Error, Result};
use crate::evolve::store::FORMAT_VERSION;
use crate::io::{load_ron, save_ron};
use std::path::Path;

/// The report of plan `plan` of `out`, as the pipeline's last stage writes it (what a
/// grow keeps of the old plan).
fn write_report(out: &Path, plan: &Plan) -> Result<()> {
    super::report::write(out, plan, &mut |_| {})
}

impl Plan {
    /// The plan `out` holds: the one it is being grown to if a grow was interrupted (see
    /// `earlier::grow`), else `replicate.ron`; None for a new directory.
    pub fn load_current(out: &Path) -> Result<Option<Plan>> {
        if let Some(next) = earlier::pending(out)? {
            return Ok(Some(next));
        }
        let p = out.join(PLAN_FILE);
        if !p.exists() {
            return Ok(None);
        }
        load_ron(&p, "replication plan").map(Some)
    }

    /// Loads the plan of `out`, or writes `fresh` there if none exists. An existing plan
    /// may only be extended (more generations; phase 2's may also be cut until phase 2
    /// begins) or given another `config_2` until phase 2 begins; any other difference is an
    /// error naming it. Growing the generations once phase 2 has begun first moves what
    /// the old plan chose and measured to `earlier/` (`earlier::grow`); an interrupted
    /// grow is finished here.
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
        if let Some(next) = earlier::pending(out)? {
            earlier::grow(out, &old, &next, &write_report)?;
            old = next;
        }
        let mut cmp = fresh.clone();
        cmp.format = old.format;
        cmp.mimic_version = old.mimic_version.clone();
        cmp.generations_1 = old.generations_1;
        cmp.generations_2 = old.generations_2;
        cmp.chunk = old.chunk;
        let phase2_begun = out.join("phase2").exists();
        if !phase2_begun {
            cmp.config_2 = old.config_2.clone();
        }
        if cmp != old {
            return Err(Error::input(format!(
                "{}: this replication was started with other settings (only --generations-1/-2 may grow); \
                 resume it without the changed flags, or use another --out{}",
                p.display(),
                if phase2_begun && fresh.config_2 != old.config_2 {
                    " (--config-2 can change only until phase 2 begins)"
                } else {
                    ""
                }
            )));
        }
        // Generations may grow; phase 2's may also shrink until phase 2 begins (nothing is
        // evolved under it yet), and phase 1's are fixed once phase 2 has begun (its seeding
        // genomes were chosen from them).
        if fresh.generations_1 < old.generations_1 || (phase2_begun && fresh.generations_2 < old.generations_2) {
            return Err(Error::input(format!(
                "{}: generations can only grow ({} / {} already planned{})",
                p.display(),
                old.generations_1,
                old.generations_2,
                if phase2_begun { "" } else { "; --generations-2 can also shrink until phase 2 begins" }
            )));
        }
        if phase2_begun && fresh.generations_1 != old.generations_1 {
            return Err(Error::input(format!(
                "{}: --generations-1 cannot change once phase 2 has begun (its seeding genomes come from {} generations)",
                p.display(),
                old.generations_1
            )));
        }
        if fresh.generations_1 != old.generations_1
            || fresh.generations_2 != old.generations_2
            || fresh.chunk != old.chunk
            || fresh.config_2 != old.config_2
        {
            fresh.check()?;
            let mut next = old.clone();
            next.generations_1 = fresh.generations_1;
            next.generations_2 = fresh.generations_2;
            next.chunk = fresh.chunk;
            next.config_2 = fresh.config_2.clone();
            if phase2_begun && (next.generations_1, next.generations_2) != (old.generations_1, old.generations_2) {
                // What the old plan chose and measured is kept, not redone over.
                earlier::grow(out, &old, &next, &write_report)?;
            } else {
                save_ron(&p, &next)?;
            }
            return Ok(next);
        }
        Ok(old)
    }
}
