//! Results of a replication's earlier settings. When a plan's generations grow after
//! phase 2 has begun, the agents chosen and the batteries run under the old plan would
//! be redone and lost; instead they are moved to `earlier/generations-G1-G2/` (with the
//! old plan, its configs, and its report and figures), and the report shows each earlier
//! setting's best agent beside the current one — the effect of the change, kept with
//! the run.

use super::batteries::{current_results, AgentResults};
use super::plan::{Plan, PLAN_FILE};
use super::select::choose::{load_agent, AGENT_FILE};
use super::targets::{self, T2Row};
use crate::error::{Error, Result};
use crate::io::{load_ron, save_ron, write_atomic};
use crate::phase::Phase;
use crate::task::Behaviour;
use std::fmt::Write;
use std::path::{Path, PathBuf};

pub(crate) const EARLIER_DIR: &str = "earlier";
/// The plan a grow is moving to, written before anything is moved and removed when the
/// grown plan is saved: an interrupted grow is finished by the next `Plan::open`.
pub const GROWING_FILE: &str = "replicate.growing.ron";

/// `earlier/generations-G1-G2` of a plan.
pub(crate) fn dir_of(out: &Path, plan: &Plan) -> PathBuf {
    out.join(EARLIER_DIR).join(format!("generations-{}-{}", plan.generations_1, plan.generations_2))
}

/// The plan of an interrupted grow, if there is one.
pub(crate) fn pending(out: &Path) -> Result<Option<Plan>> {
    let p = out.join(GROWING_FILE);
    if !p.exists() {
        return Ok(None);
    }
    load_ron(&p, "replication plan being grown to").map(Some)
}

/// Replaces plan `old` of `out` by `next` (other generations), keeping what `old` chose
/// and measured in `earlier/` (with the report `write_report` makes of `old`). Safe to
/// repeat after an interruption at any point.
pub(crate) fn grow(
    out: &Path,
    old: &Plan,
    next: &Plan,
    write_report: &dyn Fn(&Path, &Plan) -> Result<()>,
) -> Result<()> {
    let marker = out.join(GROWING_FILE);
    save_ron(&marker, next)?;
    archive(out, old, write_report)?;
    save_ron(&out.join(PLAN_FILE), next)?;
    std::fs::remove_file(&marker).map_err(|e| Error::io(&marker, e))
}

/// Moves what `old` chose and measured to `earlier/`: each phase-2 run's agent choice
/// made from `old`'s generations, and the batteries of the agents it ranked (a file
/// left over from another plan stays, to be redone by its stage). First writes `old`
/// itself, its configs, and its report (made again by `write_report`, so it is current)
/// with the figures. Returns how many results were moved; none moved, nothing is written.
pub(crate) fn archive(out: &Path, old: &Plan, write_report: &dyn Fn(&Path, &Plan) -> Result<()>) -> Result<usize> {
    let to = dir_of(out, old);
    let mut moves: Vec<(PathBuf, PathBuf)> = vec![];
    // The batteries first: whether they are `old`'s depends on the agent choices.
    for rank in 0..old.best_agents {
        if current_results(out, old, rank).is_none() {
            continue;
        }
        for name in [
            format!("agent-{rank}.ron"),
            format!("table1-agent-{rank}.csv"),
            format!("table2-agent-{rank}.csv"),
            format!("sweep-agent-{rank}.csv"),
        ] {
            moves.push((out.join("batteries").join(&name), to.join("batteries").join(&name)));
        }
    }
    for k in 0..old.runs_2 {
        if load_agent(out, k).is_ok_and(|a| a.generations == old.generations_2) {
            moves.push((
                Plan::dir(out, Phase::Two, k).join(AGENT_FILE),
                to.join("agents").join(format!("run-{k:02}.ron")),
            ));
        }
    }
    moves.retain(|(from, to)| from.is_file() && !to.exists());
    if moves.is_empty() {
        return Ok(0);
    }
    if !to.join(PLAN_FILE).exists() {
        save_ron(&to.join(PLAN_FILE), old)?;
        for phase in Phase::ALL {
            save_ron(&to.join(format!("config-{phase}.ron")), old.config_of(phase))?;
        }
        write_report(out, old)?;
        let report = out.join("report");
        let text = std::fs::read_to_string(report.join("report.md")).map_err(|e| Error::io(&report, e))?;
        let note = format!(
            "> Kept when the plan grew: the result of generations_1 {}, generations_2 {}. Its agents are in \
             `agents/` and `batteries/agent-K.ron`; reproduce a table with `--genome batteries/agent-K.ron \
             --config config-2.ron` (the `saved/` paths below name the current agents once republished).\n\n",
            old.generations_1, old.generations_2
        );
        write_atomic(&to.join("report.md"), (note + &text).as_bytes())?;
        for fig in ["fig5a", "fig5b", "fig6a", "fig6b", "fig7a", "fig7b"] {
            for ext in ["svg", "png"] {
                if let Ok(bytes) = std::fs::read(report.join(format!("{fig}.{ext}"))) {
                    write_atomic(&to.join(format!("{fig}.{ext}")), &bytes)?;
                }
            }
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
pub(crate) struct Earlier {
    pub(crate) dir: PathBuf,
    pub(crate) plan: Plan,
    pub(crate) best: Option<AgentResults>,
}

/// Every earlier setting of `out`, in order of generations, and a line for each
/// `earlier/` directory that cannot be read (the report names it and goes on).
pub(crate) fn load_all(out: &Path) -> (Vec<Earlier>, Vec<String>) {
    let Ok(entries) = std::fs::read_dir(out.join(EARLIER_DIR)) else { return (vec![], vec![]) };
    let (mut v, mut problems) = (vec![], vec![]);
    let mut dirs: Vec<PathBuf> = entries.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.is_dir()).collect();
    dirs.sort();
    for d in dirs {
        let read = || -> Result<Earlier> {
            let plan: Plan = load_ron(&d.join(PLAN_FILE), "replication plan")?;
            let best = d.join("batteries").join("agent-0.ron");
            let best = if best.exists() { Some(load_ron(&best, "battery results")?) } else { None };
            Ok(Earlier { dir: d.clone(), plan, best })
        };
        match read() {
            Ok(e) => v.push(e),
            Err(e) => problems.push(e.to_string()),
        }
    }
    v.sort_by_key(|e| (e.plan.generations_1, e.plan.generations_2));
    (v, problems)
}

fn four(r: &AgentResults, b: Behaviour, f: impl Fn(f64, Option<f64>) -> f64) -> String {
    let v: Vec<String> =
        r.table2.rows.iter().filter(|x| x.behaviour == b).map(|x| format!("{:.3}", f(x.s, x.s_control))).collect();
    v.join(" ")
}

/// The best agent's targets met (those that depend on it: Table 1, Table 2 both ways,
/// imitation), as "k of 4".
fn agent_targets(r: &AgentResults) -> String {
    let t2: Vec<T2Row> = r.table2.rows.iter().map(T2Row::of).collect();
    let c = targets::checks(&[], Some(targets::table1_cells(&r.table1)), Some(&t2));
    let of = &c[1..];
    format!("{} of {}", of.iter().filter(|c| c.met == Some(targets::Verdict::Met)).count(), of.len())
}

/// The report's section on earlier settings: one row per setting, the current one last
/// (`now` is the current plan and its best agent). Empty if there were none.
pub(crate) fn markdown(
    out: &Path,
    (earlier, problems): (&[Earlier], &[String]),
    now: &Plan,
    now_best: Option<&AgentResults>,
) -> String {
    if earlier.is_empty() && problems.is_empty() {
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
    for p in problems {
        let _ = writeln!(s, "- not shown: {p}");
    }
    if !problems.is_empty() {
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_results_of_the_old_plan_are_archived() {
        let d = tempfile::tempdir().unwrap();
        let out = d.path();
        let old = super::super::plan::test_plan();
        assert!(pending(out).unwrap().is_none());
        // Phase 2 begun but nothing chosen yet: nothing to keep, no earlier/ made.
        std::fs::create_dir_all(Plan::dir(out, Phase::Two, 0)).unwrap();
        assert_eq!(archive(out, &old, &|_, _| unreachable!("nothing to archive")).unwrap(), 0);
        // Files that are not the old plan's results (a corrupt choice, CSVs without their
        // battery result) stay where their stage will redo them.
        write_atomic(&Plan::dir(out, Phase::Two, 0).join(AGENT_FILE), b"choice").unwrap();
        write_atomic(&out.join("batteries/table1-agent-0.csv"), b"t1").unwrap();
        assert_eq!(archive(out, &old, &|_, _| unreachable!("nothing to archive")).unwrap(), 0);
        assert!(!out.join(EARLIER_DIR).exists());
        assert!(Plan::dir(out, Phase::Two, 0).join(AGENT_FILE).exists());
        let (all, problems) = load_all(out);
        assert!(all.is_empty() && problems.is_empty());
    }

    #[test]
    fn an_unreadable_earlier_directory_is_named_not_fatal() {
        let d = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(d.path().join("earlier/generations-1-1")).unwrap();
        let (all, problems) = load_all(d.path());
        assert!(all.is_empty());
        assert_eq!(problems.len(), 1);
        assert!(problems[0].contains("generations-1-1") && problems[0].contains("replicate.ron"), "{}", problems[0]);
    }
}
