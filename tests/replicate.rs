//! `mimic replicate` end to end on a tiny plan: every stage's file appears, and a
//! replication done in pieces (stage by stage, task by task, with a rerun) ends with the
//! same files, byte for byte, as one done in one go.

mod common;

use common::mimic;
use std::path::Path;

const PLAN: &[&str] = &[
    "--runs",
    "2",
    "--runs-2",
    "2",
    "--seeding",
    "2",
    "--best-agents",
    "2",
    "--generations-1",
    "3",
    "--generations-2",
    "2",
    "--select-threshold",
    "0",
    "--check-min-s",
    "0",
    "--check-reps",
    "3",
    "--choose-reps",
    "3",
    "--reps",
    "3",
    "--sweep-reps",
    "2",
    "--sweep-max-len",
    "3",
    "--chunk",
    "2",
    "--threads",
    "2",
    "--quiet",
];

fn replicate(out: &Path, extra: &[&str]) {
    replicate_with(out, PLAN, extra)
}

fn replicate_with(out: &Path, plan: &[&str], extra: &[&str]) {
    let o = mimic().arg("replicate").arg("--out").arg(out).args(plan).args(extra).output().unwrap();
    assert!(o.status.success(), "replicate {extra:?}: {}", String::from_utf8_lossy(&o.stderr));
}

/// The files whose bytes must agree (timings excluded: history seconds, report wall time).
fn results(out: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files = vec![];
    for (p, mut bytes) in common::files(out) {
        let name = p.strip_prefix(out).unwrap().display().to_string();
        if name.ends_with("lock") || name.ends_with(".svg") || name.ends_with(".png") || name.ends_with("report.md") {
            continue;
        }
        if name.ends_with(".csv") && bytes.starts_with(b"generation,") {
            let text = String::from_utf8(bytes).unwrap();
            bytes = text.lines().map(|l| l.rsplit_once(',').unwrap().0.to_string() + "\n").collect::<String>().into();
        }
        files.push((name, bytes));
    }
    files.sort();
    files
}

#[test]
fn a_replication_in_pieces_equals_one_in_one_go() {
    let t = tempfile::tempdir().unwrap();
    let (a, b) = (t.path().join("a"), t.path().join("b"));
    replicate(&a, &[]);
    for f in [
        "selection.ron",
        "seeding/seed-0.ron",
        "phase2/run-01/agent.ron",
        "batteries/agent-1.ron",
        "report/report.md",
        "report/fig5a.svg",
        "report/fig6b.svg",
        "report/fig5a.png",
        "report/fig6b.png",
    ] {
        assert!(a.join(f).exists(), "missing {f}");
    }
    for (stage, task) in [("phase1", Some("1")), ("phase1", None), ("select", None), ("phase2", Some("0"))] {
        let mut extra = vec!["--stage", stage];
        if let Some(k) = task {
            extra.extend(["--task", k]);
        }
        replicate(&b, &extra);
        if stage == "phase1" && task.is_none() {
            // Publishing a replication half done copies only what is finished.
            let early = t.path().join("early");
            replicate(&b, &["--publish", early.to_str().unwrap()]);
            assert!(early.join("report.md").exists());
            assert!(early.join("histories/phase1-run-01.csv").exists());
            assert!(!early.join("champions/phase1").exists(), "no seeding genomes before select");
        }
    }
    replicate(&b, &[]);
    replicate(&b, &[]); // a finished replication reruns as a no-op
    let (ra, rb) = (results(&a), results(&b));
    assert_eq!(ra.iter().map(|f| &f.0).collect::<Vec<_>>(), rb.iter().map(|f| &f.0).collect::<Vec<_>>());
    for ((name, x), (_, y)) in ra.iter().zip(&rb) {
        assert!(x == y, "{name} differs");
    }
    assert!(ra.len() > 30, "{} files", ra.len());
    published(&a, &t.path().join("pub"));
    // An agent file of the replication is a genome to post-evaluate or trace: the battery
    // result's own genome, seed and reps give its Table 1 again, byte for byte.
    let t1 = t.path().join("t1.csv");
    let o = mimic()
        .args(["post-eval", "individual", "--reps", "3", "--seed", "2027", "--threads", "2", "--genome"])
        .arg(a.join("batteries/agent-0.ron"))
        .arg("--csv")
        .arg(&t1)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read(&t1).unwrap(), std::fs::read(a.join("batteries/table1-agent-0.csv")).unwrap());
    for f in ["phase2/run-01/agent.ron", "batteries/agent-1.ron"] {
        let o = mimic()
            .args(["trial", "--seed", "1", "--genome"])
            .arg(a.join(f))
            .arg("--csv")
            .arg(t.path().join("trial.csv"))
            .output()
            .unwrap();
        assert!(o.status.success(), "trial --genome {f}: {}", String::from_utf8_lossy(&o.stderr));
    }
    // The default choice is imitation-aware: each antiphototaxis S counts as S − S_control.
    let choice: mimic::replicate::select::choose::AgentChoice =
        mimic::io::load_ron(&a.join("phase2/run-01/agent.ron"), "agent").unwrap();
    for c in &choice.candidates {
        assert_eq!((c.table2_s.len(), c.table2_s_control.len()), (8, 8));
        let anti: f64 = (4..8).map(|i| c.table2_s[i] - c.table2_s_control[i]).sum();
        let want = (c.table1_s.iter().sum::<f64>() + c.table2_s[..4].iter().sum::<f64>() + anti) / 10.0;
        assert!((c.score - want).abs() < 1e-12, "{} vs {want}", c.score);
    }
    // The report's phase-2 table shows each run's agent's S and antiphototaxis S_control,
    // so a cue (S_control ≈ S) is seen beside imitation.
    let report = std::fs::read_to_string(a.join("report/report.md")).unwrap();
    let phase2 = &report[report.find("## Phase 2").unwrap()..];
    let row = phase2.lines().find(|l| l.starts_with("| 1 | ")).expect("run 1's row");
    let c = choice.best();
    let four = |v: &[f64]| v.iter().map(|s| format!("{s:.2}")).collect::<Vec<_>>().join(" ");
    let cells =
        format!("| {} | {} | {} |", four(&c.table2_s[..4]), four(&c.table2_s[4..]), four(&c.table2_s_control[4..]));
    assert!(row.contains(&cells), "{cells} not in {row}");
    // "What the learners learnt": each battery agent's S_still and decision latency, from
    // its own tables.
    let r: mimic::replicate::batteries::AgentResults =
        mimic::io::load_ron(&a.join("batteries/agent-0.ron"), "agent").unwrap();
    let learnt = &report[report.find("## What the learners learnt").expect("the section")..];
    let row = learnt.lines().find(|l| l.starts_with("| 0 | ")).expect("agent 0's row");
    let anti = mimic::task::Behaviour::Antiphototaxis;
    let still: Vec<String> =
        r.table2.rows.iter().filter(|x| x.behaviour == anti).map(|x| format!("{:.3}", x.s_still.unwrap())).collect();
    assert!(row.contains(&format!("| {} |", still.join(" "))), "{still:?} not in {row}");
    let fl = mimic::replicate::learnt::latency(&r.sweep, anti, mimic::task::Condition::ALL[0]);
    let first = fl.map_or(format!(">{}", r.sweep.max_len), |l| l.to_string());
    assert!(learnt.contains(&format!("within {first} ")), "{learnt}");
    assert!(learnt.contains("- Agent 0 "), "{learnt}");
    // summary.json: the same numbers, for scripts.
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(a.join("report/summary.json")).unwrap()).unwrap();
    let plan: mimic::replicate::plan::Plan = mimic::io::load_ron(&a.join("replicate.ron"), "plan").unwrap();
    assert_eq!(j["seed"], plan.seed);
    assert_eq!(j["phase2_runs"], plan.runs_2);
    // Stage imitation: every run's agent measured at the batteries' reps and seed; the
    // best agent's table is the one its batteries hold (same reps, seed, model).
    let imitation = mimic::replicate::imitation::all_current(&a, &plan);
    assert!(imitation.iter().all(Option::is_some), "every run measured");
    let imitating = imitation.iter().flatten().filter(|r| r.imitating()).count();
    assert_eq!(j["phase2_runs_imitating"], imitating as u64);
    assert_eq!(j["phase2_imitating_reps"], plan.final_reps);
    let mine = imitation[r.agent.run as usize].as_ref().unwrap();
    let anti_rows = |t: &mimic::posteval::social::Table2| {
        t.rows.iter().filter(|x| x.behaviour == anti).map(|x| (x.s, x.s_control)).collect::<Vec<_>>()
    };
    assert_eq!(anti_rows(&mine.table2), anti_rows(&r.table2), "the same trials as the batteries'");
    assert!(report.contains(&format!("**Old rule: {imitating} of {} runs", plan.runs_2)), "the report counts them");
    // …and by the causal rule, from every run's probes (summary.json's runs[]).
    let causal = imitation.iter().flatten().filter(|r| r.imitates_causal() == Some(true)).count();
    assert_eq!(j["phase2_runs_imitating_causal"], causal as u64);
    assert_eq!(j["runs"].as_array().map(|r| r.len()), Some(plan.runs_2 as usize));
    assert!(report.contains(&format!("Causal rule: {causal} of {}", plan.runs_2)), "{report}");
    let b = &j["best_agent"];
    // The shipping rule's best agent: the first in rank order passing the short-demo check.
    let ranked: Vec<mimic::replicate::batteries::AgentResults> = (0..plan.best_agents)
        .map(|k| mimic::io::load_ron(&a.join(format!("batteries/agent-{k}.ron")), "agent").unwrap())
        .collect();
    let (best, passed) = mimic::replicate::summary::shipped_best(&ranked).unwrap();
    assert_eq!((b["rank"].as_u64(), b["short_demo_check"].as_bool()), (Some(best.rank as u64), Some(passed)));
    let pass = |x: &mimic::replicate::batteries::AgentResults| {
        mimic::replicate::summary::short_demo(x).iter().all(|&v| v <= mimic::replicate::summary::SHORT_DEMO_MAX)
    };
    assert!(ranked[..best.rank as usize].iter().all(|x| !pass(x)) && (pass(best) || best.rank == 0));
    let r = best;
    assert_eq!(b["run"], r.agent.run);
    for (k, x) in r.table2.rows.iter().filter(|x| x.behaviour == anti).enumerate() {
        assert_eq!(b["anti_s"][k].as_f64(), Some(x.s));
        assert_eq!(b["s_still"][k].as_f64(), x.s_still);
    }
    assert_eq!(b["table1_s"][1].as_f64(), Some(r.table1.rows[1].s));
    assert!(b["anti_s_short_demo"].as_array().is_some_and(|v| v.len() == 4));
}

/// `--publish TO` lays a finished replication out like the repo's
/// saved/replications/seed-S/: the seeding genomes and the best agents are the
/// replication's own genomes, the report is copied.
fn published(out: &Path, to: &Path) {
    use mimic::evolve::store::load_genome;
    use mimic::io::load_ron;
    replicate(out, &["--publish", to.to_str().unwrap()]);
    for k in 0..2 {
        let shipped = load_genome(&to.join(format!("champions/phase1/seed-{k}.ron"))).unwrap();
        let seed = load_genome(&out.join(format!("seeding/seed-{k}.ron"))).unwrap();
        assert_eq!(shipped, seed);
        let agent = load_genome(&to.join(format!("champions/phase2/agent-{k}.ron"))).unwrap();
        let r: mimic::replicate::batteries::AgentResults =
            load_ron(&out.join(format!("batteries/agent-{k}.ron")), "results").unwrap();
        assert_eq!(agent.genes, r.agent.genome.genes);
        // The final batteries are not scored on the trials the agent was chosen on.
        assert_eq!((r.table1.seed, r.table2.seed, r.sweep.seed), (2027, 2027, 2027));
        assert!(agent.note.contains(&format!("run {}", r.agent.run)), "{}", agent.note);
    }
    for f in [
        "report.md",
        "fig5a.svg",
        "fig5b.svg",
        "fig6a.svg",
        "fig5a.png",
        "fig7b.png",
        "histories/phase2-run-01.csv",
        "batteries/table2-agent-0.csv",
        "batteries/agent-0.ron",
        "replicate.ron",
        "config-1.ron",
        "config-2.ron",
        "selection.ron",
        "batteries/decision-agent-0.ron",
        "batteries/decision-agent-1.txt",
        "agents/run-00.ron",
        "agents/run-01.ron",
    ] {
        assert!(to.join(f).exists(), "missing published {f}");
    }
    for k in 0..2 {
        // Each run's agent, as a genome file, is the one its imitation result measured.
        let g = load_genome(&to.join(format!("agents/run-{k:02}.ron"))).unwrap();
        let i: mimic::replicate::imitation::Imitation =
            load_ron(&to.join(format!("imitation/run-{k:02}.ron")), "imitation").unwrap();
        assert_eq!(g.genes, i.agent.genome.genes);
    }
    assert_eq!(std::fs::read(to.join("report.md")).unwrap(), std::fs::read(out.join("report/report.md")).unwrap());
    // A file as the target, or where one of its subdirectories goes, is refused before
    // anything is written, the report included.
    let file = to.join("not-a-dir");
    std::fs::write(&file, "x").unwrap();
    let half = to.join("half");
    std::fs::create_dir_all(half.join("champions")).unwrap();
    std::fs::write(half.join("champions/phase2"), "x").unwrap();
    let report = std::fs::read(out.join("report/report.md")).unwrap();
    let when = std::fs::metadata(out.join("report/report.md")).unwrap().modified().unwrap();
    for (target, bad) in [(&file, &file), (&half, &half.join("champions/phase2"))] {
        let o = mimic().args(["replicate", "--out"]).arg(out).args(PLAN).arg("--publish").arg(target).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(err.contains(&format!("{} is not a directory", bad.display())), "{err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert_eq!(std::fs::read(out.join("report/report.md")).unwrap(), report);
        let now = std::fs::metadata(out.join("report/report.md")).unwrap().modified().unwrap();
        assert_eq!(now, when, "report rewritten");
    }
    assert!(!half.join("report.md").exists(), "nothing published into {}", half.display());
    std::fs::remove_file(&file).unwrap();
    std::fs::remove_dir_all(&half).unwrap();
    // --figures-only draws the published figures again from the published histories and
    // batteries, to the same bytes, and touches nothing else.
    let snapshot = || common::files(to);
    // --add-probes gives a battery agent published before S_still and the interval sums
    // (tables without them) today's tables back, the same values, and refuses one whose
    // numbers it cannot reproduce, writing nothing.
    let file = to.join("batteries/agent-0.ron");
    let r0: mimic::replicate::batteries::AgentResults = load_ron(&file, "results").unwrap();
    assert!(!mimic::replicate::refresh::stale(&r0));
    let mut aged = r0.clone();
    for x in &mut aged.table1.rows {
        x.counts.runs = 0;
        x.counts.sq = [0; 3];
        for g in &mut x.groups {
            g.runs = 0;
            g.sq = [0; 3];
        }
    }
    for x in &mut aged.table2.rows {
        x.counts.reps = 0;
        x.counts.sq = [0; 4];
        if let Some(c) = &mut x.control {
            c.reps = 0;
            c.sq = [0; 4];
        }
        (x.s_still, x.still) = (None, None);
    }
    for x in &mut aged.sweep.rows {
        (x.counts.reps, x.counts.sq_successes) = (0, 0);
    }
    assert!(mimic::replicate::refresh::stale(&aged));
    let add_probes =
        || mimic().args(["replicate", "--add-probes", "--quiet", "--threads", "2", "--out"]).arg(to).output().unwrap();
    let mut bad = aged.clone();
    bad.table2.rows[0].counts.successes += 1;
    mimic::io::save_ron(&file, &bad).unwrap();
    let o = add_probes();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("agent 0's Table 2 measured again differs"), "{err}");
    assert_eq!(load_ron::<mimic::replicate::batteries::AgentResults>(&file, "results").unwrap(), bad);
    mimic::io::save_ron(&file, &aged).unwrap();
    let o = add_probes();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(load_ron::<mimic::replicate::batteries::AgentResults>(&file, "results").unwrap(), r0);
    // --report-only writes report.md and summary.json again from the published files
    // alone: the same bytes as the replication's own report, nothing else touched.
    let before = snapshot();
    std::fs::write(to.join("report.md"), "stale").unwrap();
    std::fs::remove_file(to.join("summary.json")).unwrap();
    let o = mimic().args(["replicate", "--report-only", "--quiet", "--out"]).arg(to).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        snapshot() == before,
        "--report-only: not the replication's report and summary again, or other files changed"
    );
    let o = mimic().args(["replicate", "--report-only", "--out"]).arg(out).output().unwrap();
    assert_eq!(o.status.code(), Some(2), "a replication's own directory is not a published one");
    let figs = ["fig5a", "fig5b", "fig6a", "fig6b", "fig7a", "fig7b"];
    for f in figs {
        for e in ["svg", "png"] {
            std::fs::remove_file(to.join(format!("{f}.{e}"))).unwrap();
        }
    }
    let o = mimic().args(["replicate", "--figures-only", "--quiet", "--out"]).arg(to).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(snapshot() == before, "--figures-only: not the published figures again, or other files changed");
    let o = mimic().args(["replicate", "--figures-only", "--out"]).arg(out).output().unwrap();
    assert_eq!(o.status.code(), Some(2), "a replication's own directory is not a published one");
}

/// A finished replication whose phase 2 is then grown evolves on, chooses and runs the
/// batteries again, and ends with the same files as one planned that long from the start.
#[test]
fn growing_phase_2_after_the_end_equals_planning_it_that_long() {
    let t = tempfile::tempdir().unwrap();
    let (a, c) = (t.path().join("a"), t.path().join("c"));
    let mut longer: Vec<&str> = PLAN.to_vec();
    let at = longer.iter().position(|&x| x == "--generations-2").unwrap();
    longer[at + 1] = "3";
    replicate(&a, &[]);
    let before: mimic::replicate::select::choose::AgentChoice =
        mimic::io::load_ron(&a.join("phase2/run-00/agent.ron"), "agent").unwrap();
    assert_eq!(before.generations, 2);
    let old_table1 = std::fs::read(a.join("batteries/table1-agent-0.csv")).unwrap();
    // A grow interrupted before it moved anything (the grown plan written aside) is
    // finished by a plain resume (`--out` alone), not redone under the old plan.
    let plan: mimic::replicate::plan::Plan = mimic::io::load_ron(&a.join("replicate.ron"), "plan").unwrap();
    let grown = mimic::replicate::plan::Plan { generations_2: 3, ..plan };
    mimic::io::save_ron(&a.join(mimic::replicate::earlier::GROWING_FILE), &grown).unwrap();
    let o = mimic().args(["replicate", "--quiet", "--threads", "2", "--out"]).arg(&a).output().unwrap();
    assert!(o.status.success(), "resume: {}", String::from_utf8_lossy(&o.stderr));
    assert!(!a.join(mimic::replicate::earlier::GROWING_FILE).exists());
    replicate_with(&a, &longer, &[]); // the grown plan's flags now agree with the directory
    replicate_with(&c, &longer, &[]);
    let after: mimic::replicate::select::choose::AgentChoice =
        mimic::io::load_ron(&a.join("phase2/run-00/agent.ron"), "agent").unwrap();
    assert_eq!(after.generations, 3);
    // What the 2-generation plan chose and measured is kept, with that plan, not redone over.
    let earlier = a.join("earlier/generations-3-2");
    let kept: mimic::replicate::select::choose::AgentChoice =
        mimic::io::load_ron(&earlier.join("agents/run-00.ron"), "agent").unwrap();
    assert_eq!(kept, before);
    let old_plan: mimic::replicate::plan::Plan = mimic::io::load_ron(&earlier.join("replicate.ron"), "plan").unwrap();
    assert_eq!((old_plan.generations_1, old_plan.generations_2), (3, 2));
    let old_best: mimic::replicate::batteries::AgentResults =
        mimic::io::load_ron(&earlier.join("batteries/agent-0.ron"), "results").unwrap();
    assert_eq!(std::fs::read(earlier.join("batteries/table1-agent-0.csv")).unwrap(), old_table1);
    let kept_report = std::fs::read_to_string(earlier.join("report.md")).unwrap();
    assert!(kept_report.starts_with("> Kept when the plan grew"), "{kept_report}");
    for f in ["fig5b.svg", "fig6a.svg", "config-2.ron"] {
        assert!(earlier.join(f).exists(), "earlier/{f}");
    }
    // Its agents can be post-evaluated from there: the kept battery result's genome and
    // config give its Table 1 again.
    let t1 = t.path().join("t1.csv");
    let o = mimic()
        .args(["post-eval", "individual", "--reps", "3", "--seed", "2027", "--genome"])
        .arg(earlier.join("batteries/agent-0.ron"))
        .arg("--csv")
        .arg(&t1)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read(&t1).unwrap(), old_table1);
    // The report shows the earlier setting's best agent beside the current one.
    let report = std::fs::read_to_string(a.join("report/report.md")).unwrap();
    let section = &report[report.find("## Earlier settings").expect("earlier section")..];
    let rows: Vec<&str> = section.lines().filter(|l| l.starts_with("| generations_1 ")).collect();
    assert_eq!(rows.len(), 2, "{section}");
    assert!(rows[0].starts_with("| generations_1 3, generations_2 2 (`earlier/generations-3-2/`) |"), "{}", rows[0]);
    let t1 = format!("| {:.3}/{:.3} |", old_best.table1.rows[0].s, old_best.table1.rows[1].s);
    assert!(rows[0].contains(&t1), "{t1} not in {}", rows[0]);
    assert!(rows[1].starts_with("| generations_1 3, generations_2 3 (now) |"), "{}", rows[1]);
    assert!(!std::fs::read_to_string(c.join("report/report.md")).unwrap().contains("## Earlier settings"));
    let to = t.path().join("pub");
    replicate_with(&a, &longer, &["--publish", to.to_str().unwrap()]);
    assert!(to.join("earlier/generations-3-2/batteries/agent-0.ron").exists());
    // Everything else equals a replication planned that long from the start.
    let now = |d: &Path| results(d).into_iter().filter(|f| !f.0.starts_with("earlier/")).collect::<Vec<_>>();
    let (ra, rc) = (now(&a), now(&c));
    assert_eq!(ra.iter().map(|f| &f.0).collect::<Vec<_>>(), rc.iter().map(|f| &f.0).collect::<Vec<_>>());
    for ((name, x), (_, y)) in ra.iter().zip(&rc) {
        assert!(x == y, "{name} differs");
    }
}

fn replicate_fails(out: &Path, extra: &[&str]) -> String {
    let o = mimic().arg("replicate").arg("--out").arg(out).args(PLAN).args(extra).output().unwrap();
    assert_eq!(o.status.code(), Some(2), "replicate {extra:?} should fail");
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Phase 2 starts only from a current selection, and a phase-2 run seeded by a genome that
/// is no longer a seeding genome is named, not evolved on.
#[test]
fn phase_2_runs_only_from_the_current_seeding_genomes() {
    let t = tempfile::tempdir().unwrap();
    let a = t.path().join("a");
    replicate(&a, &["--stage", "phase1"]);
    let e = replicate_fails(&a, &["--stage", "phase2"]);
    assert!(e.contains("run stage select first"), "{e}");
    replicate(&a, &["--stage", "select"]);
    replicate(&a, &["--stage", "phase2", "--task", "0"]);
    let seed0 = a.join("seeding/seed-0.ron");
    let mut g = mimic::evolve::store::load_genome(&seed0).unwrap();
    let mut genes = g.genes.genes().to_vec();
    genes[0] = 1.0 - genes[0];
    g.genes = mimic::brain::Genome::new(genes).unwrap();
    mimic::io::save_ron(&seed0, &g).unwrap();
    let e = replicate_fails(&a, &["--stage", "phase2"]);
    assert!(e.contains("phase2/run-00") && e.contains("seeded by another genome"), "{e}");
}

/// `mimic choose` on a replication's phase-2 run picks the agent the pipeline picked and
/// writes the same `agent.ron`, byte for byte; the file is a `--genome`; a phase-1 run or
/// a missing run gets one clear line.
#[test]
fn choose_on_a_run_directory_is_the_pipelines_choice() {
    let t = tempfile::tempdir().unwrap();
    let a = t.path().join("a");
    replicate(&a, &[]);
    let plan: mimic::replicate::plan::Plan = mimic::io::load_ron(&a.join("replicate.ron"), "plan").unwrap();
    let mine = t.path().join("choice.ron");
    let run = |args: &[&str]| mimic().arg("choose").args(args).output().unwrap();
    let seed = plan.seed.to_string();
    let dir = a.join("phase2/run-00");
    let o = run(&[
        "--run",
        dir.to_str().unwrap(),
        "--reps",
        "3",
        "--seed",
        &seed,
        "--threads",
        "1",
        "--out",
        mine.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read(&mine).unwrap(), std::fs::read(dir.join("agent.ron")).unwrap());
    let table = String::from_utf8_lossy(&o.stdout).into_owned();
    let choice: mimic::replicate::select::choose::AgentChoice = mimic::io::load_ron(&mine, "choice").unwrap();
    assert_eq!(table.lines().filter(|l| l.starts_with("* ")).count(), 1, "{table}");
    assert!(table.contains(&format!("* {:<15}", choice.best().label)), "{table}");
    assert_eq!(table.lines().count(), 2 + choice.candidates.len(), "{table}");
    // The written choice is a genome for the batteries.
    let o =
        mimic().args(["post-eval", "individual", "--reps", "1", "--quiet", "--genome"]).arg(&mine).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // Not a phase-2 run, or not a run at all.
    for (d, want) in [(a.join("phase1/run-00"), "a phase-1 run"), (t.path().join("none"), "not a run directory")] {
        let o = run(&["--run", d.to_str().unwrap(), "--reps", "3"]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(err.contains(want) && err.lines().count() == 1, "{err}");
    }
}
