//! The shipped agents' battery tables, read from the CSVs `mimic replicate` published
//! (`saved/replications/seed-S/batteries/*-agent-K.csv`, embedded in the binary), so the
//! Tables pane shows what each shipped agent scored without running a battery again.

use super::results::{Row, TableKind, TableView};
use mimic::task::demo::Condition;
use mimic::task::{Behaviour, Facing};
use std::collections::HashMap;
use std::sync::OnceLock;

macro_rules! agent {
    ($seed:literal, $k:literal) => {
        (
            concat!($seed, "/agent-", $k),
            concat!("saved/replications/seed-", $seed),
            include_str!(concat!("../../saved/replications/seed-", $seed, "/batteries/table1-agent-", $k, ".csv")),
            include_str!(concat!("../../saved/replications/seed-", $seed, "/batteries/table2-agent-", $k, ".csv")),
            include_str!(concat!("../../saved/replications/seed-", $seed, "/batteries/sweep-agent-", $k, ".csv")),
        )
    };
}

/// (agent name as in `shipped::GENOMES`, where it was published, Table 1, Table 2, sweep).
const AGENTS: &[(&str, &str, &str, &str, &str)] = &[
    agent!("7021-controls", "0"),
    agent!("7021-controls", "1"),
    agent!("7021-controls", "2"),
    agent!("7021-controls", "3"),
    agent!("7021", "0"),
    agent!("7021", "1"),
    agent!("7021", "2"),
    agent!("7021", "3"),
    agent!("2026", "0"),
    agent!("2026", "1"),
    agent!("2026", "2"),
    agent!("2026", "3"),
];

/// The repetitions of the published batteries (the replication's plan).
pub const REPS: u32 = 1000;

/// A CSV's rows as column name → text.
fn csv(text: &str) -> Vec<HashMap<&str, &str>> {
    let mut lines = text.lines();
    let Some(head) = lines.next() else { return vec![] };
    let cols: Vec<&str> = head.split(',').collect();
    lines.filter(|l| !l.trim().is_empty()).map(|l| cols.iter().copied().zip(l.split(',')).collect()).collect()
}

fn num(r: &HashMap<&str, &str>, c: &str) -> Option<f64> {
    r.get(c).and_then(|v| v.trim().parse().ok())
}

fn ci(r: &HashMap<&str, &str>, c: &str) -> Option<(f64, f64)> {
    Some((num(r, &format!("{c}_lo"))?, num(r, &format!("{c}_hi"))?))
}

/// A table's cells and their 95 % intervals, row by row.
type Cells = (Vec<Option<f64>>, Vec<Option<(f64, f64)>>);

fn cells(rows: &[&HashMap<&str, &str>], cols: &[&str]) -> Cells {
    let mut v = vec![];
    let mut c = vec![];
    for r in rows {
        for col in cols {
            v.push(num(r, col));
            c.push(ci(r, col));
        }
    }
    (v, c)
}

/// One agent's tables, in the layout of the lab's own batteries.
fn tables(name: &str, from: &str, t1: &str, t2: &str, sweep: &str) -> Vec<TableView> {
    let about = format!("shipped {name} · {REPS} repetitions ({from}/batteries)");
    let mut out = vec![];
    let t1 = csv(t1);
    let by = |rows: &[HashMap<&str, &str>], k: &str, v: &str| rows.iter().position(|r| r.get(k) == Some(&v));
    if let (Some(f), Some(b)) =
        (by(&t1, "condition", Facing::Front.name()), by(&t1, "condition", Facing::Behind.name()))
    {
        let (values, ci) = cells(&[&t1[f], &t1[b]], &["S", "E1", "E2"]);
        let ours = vec![Row { label: name.to_string(), values, ci }];
        out.push(TableView { kind: TableKind::Individual, about: about.clone(), ours });
    }
    let t2 = csv(t2);
    for (b, kind) in
        [(Behaviour::Antiphototaxis, TableKind::SocialAnti), (Behaviour::Phototaxis, TableKind::SocialPhoto)]
    {
        let row = |c: &str| t2.iter().find(|r| r.get("behaviour") == Some(&b.name()) && r.get("condition") == Some(&c));
        let mut ours = vec![];
        for side in ["L", "R"] {
            let (Some(f), Some(bk)) = (row(&format!("F{side}")), row(&format!("B{side}"))) else { continue };
            let (values, cis) = cells(&[f, bk], &["S", "E3", "E4", "E5"]);
            ours.push(Row { label: format!("{name} {side}"), values, ci: cis });
            // Which control, in the row's name: S after a ghost, S after a still one.
            for (c, said) in [("S_control", "S ghost"), ("S_still", "S still")] {
                if num(f, c).is_none() {
                    continue;
                }
                let mut values = vec![None; 8];
                let mut cis = vec![None; 8];
                (values[0], values[4]) = (num(f, c), num(bk, c));
                (cis[0], cis[4]) = (ci(f, c), ci(bk, c));
                ours.push(Row { label: format!("{side} {said}"), values, ci: cis });
            }
        }
        if !ours.is_empty() {
            out.push(TableView { kind, about: about.clone(), ours });
        }
    }
    let sw = csv(sweep);
    for (b, kind) in [(Behaviour::Antiphototaxis, TableKind::SweepAnti), (Behaviour::Phototaxis, TableKind::SweepPhoto)]
    {
        let mut lengths: Vec<u32> = sw
            .iter()
            .filter(|r| r.get("behaviour") == Some(&b.name()))
            .filter_map(|r| r.get("L")?.parse().ok())
            .collect();
        lengths.sort_unstable();
        lengths.dedup();
        let ours: Vec<Row> = lengths
            .iter()
            .map(|l| {
                let ls = l.to_string();
                let rows: Vec<&HashMap<&str, &str>> = Condition::ALL
                    .map(|c| c.name())
                    .iter()
                    .filter_map(|c| {
                        sw.iter().find(|r| {
                            r.get("behaviour") == Some(&b.name())
                                && r.get("condition") == Some(c)
                                && r.get("L") == Some(&&*ls)
                        })
                    })
                    .collect();
                let (values, ci) = cells(&rows, &["S"]);
                Row { label: format!("L {l}"), values, ci }
            })
            .collect();
        if !ours.is_empty() {
            out.push(TableView { kind, about: about.clone(), ours });
        }
    }
    out
}

fn all() -> &'static Vec<(&'static str, Vec<TableView>)> {
    static ALL: OnceLock<Vec<(&'static str, Vec<TableView>)>> = OnceLock::new();
    ALL.get_or_init(|| AGENTS.iter().map(|&(n, from, a, b, c)| (n, tables(n, from, a, b, c))).collect())
}

/// The shipped table of `kind` for the shipped agent `genome` (`shipped/7021/agent-1` or
/// `7021/agent-1`); for any other genome, the lab's opening agent's
/// (`7021-controls/agent-3`).
pub fn table(genome: &str, kind: TableKind) -> Option<&'static TableView> {
    let g = genome.strip_prefix("shipped/").unwrap_or(genome);
    let first = super::shipped::GENOMES[0].0;
    let agent = all().iter().find(|(n, _)| *n == g).or_else(|| all().iter().find(|(n, _)| *n == first))?;
    agent.1.iter().find(|t| t.kind == kind)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every shipped agent has all five tables, with the published numbers (seed 7021's
    /// agent 1: Table 1 S = 0.894 in F, antiphototaxis S = 1.000 in FL, S_control 0).
    #[test]
    fn every_agent_has_its_five_tables_with_the_published_numbers() {
        for (n, ts) in all() {
            assert_eq!(ts.len(), 5, "{n}");
        }
        let t1 = table("shipped/7021/agent-1", TableKind::Individual).unwrap();
        assert!((t1.ours[0].values[0].unwrap() - 0.8943928571428571).abs() < 1e-12);
        let t2 = table("7021/agent-1", TableKind::SocialAnti).unwrap();
        let labels: Vec<&str> = t2.ours.iter().map(|r| r.label.as_str()).collect();
        assert_eq!(labels, ["7021/agent-1 L", "L S ghost", "L S still", "7021/agent-1 R", "R S ghost", "R S still"]);
        assert_eq!(t2.ours[0].values[0], Some(1.0));
        assert_eq!(t2.ours[1].values[0], Some(0.0));
        let sw = table("7021/agent-1", TableKind::SweepAnti).unwrap();
        assert_eq!(sw.ours.len(), 30);
        // A genome with no published batteries shows the opening agent's (the controls
        // replication's agent 3: Table 1 S = 0.994 in F).
        let opening = table("shipped/7021-controls/agent-3", TableKind::Individual).unwrap();
        assert!((opening.ours[0].values[0].unwrap() - 0.994).abs() < 5e-4);
        assert_eq!(table("shipped/demo", TableKind::Individual), Some(opening));
        assert_ne!(table("2026/agent-0", TableKind::Individual), Some(opening));
    }
}
