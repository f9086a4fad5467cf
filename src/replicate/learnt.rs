//! The report's "What the learners learnt": per battery agent, the no-contact control,
//! the still-demonstrator control and the decision latency of the sweep, with one plain
//! sentence each, read off those numbers by a fixed rule (docs/model.md, "Still-demonstrator
//! control").

use super::batteries::AgentResults;
use crate::posteval::{social, sweep};
use crate::task::{Behaviour, Condition};
use std::fmt::Write;

/// Copy success at which the sweep counts the learner as decided.
pub(crate) const DECIDED: f64 = 0.5;

/// The first demo length L at which the copies of behaviour `b` in condition `c` succeed
/// in at least half the copy-trials (`None`: at no L of the sweep).
pub fn latency(s: &sweep::Sweep, b: Behaviour, c: Condition) -> Option<u32> {
    let mut rows: Vec<&sweep::Row> = s.rows.iter().filter(|r| r.behaviour == b && r.condition == c).collect();
    rows.sort_by_key(|r| r.length);
    rows.iter().find(|r| r.success >= DECIDED).map(|r| r.length)
}

fn cells(t: &social::Table2, b: Behaviour, f: impl Fn(&social::Row) -> Option<f64>) -> Vec<Option<f64>> {
    t.per_condition(b, f).to_vec()
}

fn show(v: &[Option<f64>]) -> String {
    v.iter().map(|x| x.map_or("—".into(), |x| format!("{x:.3}"))).collect::<Vec<_>>().join(" ")
}

/// The section, for the agents whose batteries are done.
pub(crate) fn markdown(agents: &[AgentResults], decisions: &[Option<super::batteries::Decision>]) -> String {
    let mut md = String::from(
        "## What the learners learnt\n\n\
         S_control: copies after a ghost demonstrator (no IR, no contact). S_still: copies after a still \
         demonstrator (placed and trained as usual, sensed and colliding, motors at zero). Latency: the first \
         demo length L of the sweep with copy success ≥ 0.5. Conditions FL FR BL BR.\n\n\
         | agent | anti S_control | anti S_still | photo S_still | anti latency | photo latency |\n\
         |---|---|---|---|---|---|\n",
    );
    let mut sentences = vec![];
    for r in agents {
        let (anti, photo) = (Behaviour::Antiphototaxis, Behaviour::Phototaxis);
        let ctl = cells(&r.table2, anti, |x| x.s_control);
        let still_a = cells(&r.table2, anti, |x| x.s_still);
        let still_p = cells(&r.table2, photo, |x| x.s_still);
        let lat = |b| {
            Condition::ALL
                .iter()
                .map(|&c| latency(&r.sweep, b, c).map_or(format!(">{}", r.sweep.max_len), |l| l.to_string()))
                .collect::<Vec<_>>()
                .join(" ")
        };
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} |",
            r.rank,
            show(&ctl),
            show(&still_a),
            show(&still_p),
            lat(anti),
            lat(photo)
        );
        let anti_after_still = still_a.iter().filter(|x| x.is_some_and(|x| x >= 0.5)).count();
        let reading = if still_a.iter().any(Option::is_none) {
            "has no still-demonstrator control in its tables (computed before it existed)".to_string()
        } else if anti_after_still >= 3 {
            format!(
                "does antiphototaxis after a still demonstrator in {anti_after_still} of 4 conditions: a robot \
                 that does not lead it towards the light reads as \"not phototaxis\", so its copies choose \
                 between the two innate behaviours rather than replay the demonstrator's path"
            )
        } else if anti_after_still <= 1 {
            format!(
                "mostly keeps to phototaxis after a still demonstrator (antiphototaxis in {anti_after_still} of \
                 4 conditions): its switch reads the demonstrator's movement, not only its presence"
            )
        } else {
            "splits after a still demonstrator (antiphototaxis in 2 of 4 conditions)".to_string()
        };
        sentences.push(format!("- Agent {} {reading}; after an antiphototaxis demo it decides (copy success ≥ 0.5) within {} steps (FL FR BL BR).", r.rank, lat(anti)));
        if let Some(d) = decisions.iter().flatten().find(|d| d.rank == r.rank && d.agent == r.agent) {
            sentences.push(format!(
                "  By its decision table (batteries/decision-agent-{}.txt, {} reps): {}",
                r.rank,
                d.table.reps,
                crate::posteval::decision::rule(&d.table)
            ));
        }
    }
    md.push('\n');
    for s in sentences {
        md.push_str(&s);
        md.push('\n');
    }
    md.push('\n');
    md
}
