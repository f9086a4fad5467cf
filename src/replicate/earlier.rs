//! Results of a replication's earlier settings. When a plan's generations grow after
//! phase 2 has begun, the agents chosen and the batteries run under the old plan would
//! be redone and lost; instead they are moved to `earlier/generations-G1-G2/` (with the
//! old plan and a copy of the old report), and the report shows each earlier setting's
//! best agent beside the current one — the effect of the change, kept with the run.

use super::batteries::AgentResults;
use super::plan::{Plan, PLAN_FILE};
use super::select::AGENT_FILE;
use super::targets::{self, T2Row};
use crate::error::{Error, Result};
use crate::evolve::store::{load_ron, save_ron, write_atomic};
use crate::task::Behaviour;
use std::fmt::Write;
use std::path::{Path, PathBuf};

pub const EARLIER_DIR: &str = "earlier";

/// `earlier/generations-G1-G2` of a plan.
pub fn dir_of(out: &Path, plan: &Plan) -> PathBuf {
    out.join(EARLIER_DIR).join(format!("generations-{}-{}", plan.generations_1, plan.generations_2))
}

/// Moves what `old` chose and measured (each phase-2 run's agent choice, the batteries)
/// to `earlier/`, after writing `old` itself and a copy of the report there (so an
/// `earlier/` directory always has its plan). Called before a plan with other
/// generations is saved; safe to repeat after an interruption (a file already archived
/// is not replaced, and one left in place is redone by its stage as stale).
pub fn archive(out: &Path, old: &Plan) -> Result<usize> {
    let to = dir_of(out, old);
    let mut moves: Vec<(PathBuf, PathBuf)> = (0..old.runs_2)
        .map(|k| (Plan::dir_2(out, k).join(AGENT_FILE), to.join("agents").join(format!("run-{k:02}.ron"))))
        .collect();
    if let Ok(entries) = std::fs::read_dir(out.join("batteries")) {
        let mut files: Vec<PathBuf> = entries.filter_map(|e| e.ok()).map(|e| e.path()).collect();
        files.sort();
        for f in files.into_iter().filter(|f| !f.file_name().unwrap_or_default().to_string_lossy().starts_with('.')) {
            let dest = to.join("batteries").join(f.file_name().unwrap_or_default());
            moves.push((f, dest));
        }
    }
    moves.retain(|(from, to)| from.is_file() && !to.exists());
    if moves.is_empty() {
        return Ok(0);
    }
    if !to.join(PLAN_FILE).exists() {
        save_ron(&to.join(PLAN_FILE), old)?;
    }
    if let Ok(text) = std::fs::read(out.join("report").join("report.md")) {
        if !to.join("report.md").exists() {
            write_atomic(&to.join("report.md"), &text)?;
        }
    }
    for (from, dest) in &moves {
        if let Some(d) = dest.parent() {
            std::fs::create_dir_all(d).map_err(|e| Error::io(d, e))?;
        }
        std::fs::rename(from, dest).map_err(|e| Error::io(from, e))?;
    }
    Ok(moves.len())
}

/// One earlier setting: its plan and its best agent's battery results (if it had them).
#[derive(Clone, Debug)]
pub struct Earlier {
    pub dir: PathBuf,
    pub plan: Plan,
    pub best: Option<AgentResults>,
}

/// Every earlier setting of `out`, in order of generations.
pub fn load_all(out: &Path) -> Result<Vec<Earlier>> {
    let Ok(entries) = std::fs::read_dir(out.join(EARLIER_DIR)) else { return Ok(vec![]) };
    let mut v = vec![];
    for d in entries.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.is_dir()) {
        let plan: Plan = load_ron(&d.join(PLAN_FILE), "replication plan")?;
        let best = d.join("batteries").join("agent-0.ron");
        let best = if best.exists() { Some(load_ron(&best, "battery results")?) } else { None };
        v.push(Earlier { dir: d, plan, best });
    }
    v.sort_by_key(|e| (e.plan.generations_1, e.plan.generations_2));
    Ok(v)
}

fn four(r: &AgentResults, b: Behaviour, f: impl Fn(f64, Option<f64>) -> f64) -> String {
    let v: Vec<String> =
        r.table2.rows.iter().filter(|x| x.behaviour == b).map(|x| format!("{:.3}", f(x.s, x.s_control))).collect();
    v.join(" ")
}

/// The best agent's targets met (those that depend on it: Table 1, Table 2 both ways,
/// imitation), as "k of 4".
fn agent_targets(r: &AgentResults) -> String {
    let t2: Vec<T2Row> = r.table2.rows.iter().map(|x| (x.behaviour, x.condition.as_str(), x.s, x.s_control)).collect();
    let c = targets::checks(&[], Some([r.table1.rows[0].s, r.table1.rows[1].s]), Some(&t2));
    let of = &c[1..];
    format!("{} of {}", of.iter().filter(|c| c.met == Some(true)).count(), of.len())
}

/// The report's section on earlier settings: one row per setting, the current one last
/// (`now` is the current plan and its best agent). Empty if there were none.
pub fn markdown(out: &Path, earlier: &[Earlier], now: &Plan, now_best: Option<&AgentResults>) -> String {
    if earlier.is_empty() {
        return String::new();
    }
    let mut s = String::from(
        "## Earlier settings of this replication\n\nThe plan's generations grew after phase 2 had begun; the agents chosen and the batteries run \
         under each earlier plan were kept (`earlier/`, with that plan and its report). The best agent (agent 0) of each, at the batteries' reps:\n\n\
         | setting | agent 0 | Table 1 S F/B | anti S FL FR BL BR | anti S − S_control | photo S FL FR BL BR | its targets met |\n\
         |---|---|---|---|---|---|---|\n",
    );
    let mut row = |label: String, r: Option<&AgentResults>| {
        let _ = match r {
            Some(r) => writeln!(
                s,
                "| {label} | run {}, {} | {:.3}/{:.3} | {} | {} | {} | {} |",
                r.agent.run,
                r.agent.label,
                r.table1.rows[0].s,
                r.table1.rows[1].s,
                four(r, Behaviour::Antiphototaxis, |s, _| s),
                four(r, Behaviour::Antiphototaxis, |s, c| s - c.unwrap_or(0.0)),
                four(r, Behaviour::Phototaxis, |s, _| s),
                agent_targets(r)
            ),
            None => writeln!(s, "| {label} | — | — | — | — | — | — |"),
        };
    };
    let label = |p: &Plan| format!("generations_1 {}, generations_2 {}", p.generations_1, p.generations_2);
    for e in earlier {
        let rel = e.dir.strip_prefix(out).unwrap_or(&e.dir).display().to_string();
        row(format!("{} (`{rel}/`)", label(&e.plan)), e.best.as_ref());
    }
    row(format!("{} (now)", label(now)), now_best);
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn archiving_keeps_the_plan_first_moves_each_result_once_and_skips_a_plan_with_none() {
        let d = tempfile::tempdir().unwrap();
        let out = d.path();
        let old = super::super::plan::test_plan();
        // Phase 2 begun but nothing chosen yet: nothing to keep, no earlier/ made.
        std::fs::create_dir_all(Plan::dir_2(out, 0)).unwrap();
        assert_eq!(archive(out, &old).unwrap(), 0);
        assert!(!out.join(EARLIER_DIR).exists());
        assert!(load_all(out).unwrap().is_empty());
        write_atomic(&Plan::dir_2(out, 0).join(AGENT_FILE), b"choice").unwrap();
        write_atomic(&out.join("batteries/table1-agent-0.csv"), b"t1").unwrap();
        write_atomic(&out.join("report/report.md"), b"old report").unwrap();
        assert_eq!(archive(out, &old).unwrap(), 2);
        let to = dir_of(out, &old);
        assert!(to.ends_with("earlier/generations-3-3"));
        assert_eq!(std::fs::read(to.join("agents/run-00.ron")).unwrap(), b"choice");
        assert_eq!(std::fs::read(to.join("batteries/table1-agent-0.csv")).unwrap(), b"t1");
        assert_eq!(std::fs::read(to.join("report.md")).unwrap(), b"old report");
        assert!(!Plan::dir_2(out, 0).join(AGENT_FILE).exists());
        // Repeated (an interrupted grow resumed): the kept files are not replaced.
        write_atomic(&Plan::dir_2(out, 0).join(AGENT_FILE), b"newer").unwrap();
        assert_eq!(archive(out, &old).unwrap(), 0);
        assert_eq!(std::fs::read(to.join("agents/run-00.ron")).unwrap(), b"choice");
        let all = load_all(out).unwrap();
        assert_eq!((all.len(), all[0].plan.generations_2, all[0].best.is_none()), (1, 3, true));
    }
}
