//! `mimic replicate --phase1-from`: a replication that reuses a published one's phase 1
//! and evolves phase 2 under other settings (issue #26's third replication), end to end
//! at a toy size: the copied seeding genomes are the published bytes, the phase-2 runs
//! record `phase2_fitness: Controls`, and the summary says "controls" and counts by both
//! rules.

mod common;

#[test]
fn a_replication_reuses_a_published_phase_1() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("rep");
    let cfg = t.path().join("c2.ron");
    let published = std::fs::read_to_string("saved/replications/seed-7021/config-2.ron").unwrap();
    std::fs::write(
        &cfg,
        published.replace("  kernel: Batched,\n", "  kernel: Batched,\n  phase2_fitness: Controls,\n"),
    )
    .unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec!["replicate", "--out", out.to_str().unwrap(), "--threads", "2", "--quiet"];
        args.extend_from_slice(extra);
        common::mimic().args(&args).output().unwrap()
    };
    let o = run(&[
        "--phase1-from",
        "saved/replications/seed-7021",
        "--config-2",
        cfg.to_str().unwrap(),
        "--runs-2",
        "3",
        "--generations-2",
        "1",
        "--choose-reps",
        "2",
        "--reps",
        "2",
        "--best-agents",
        "1",
        "--sweep-reps",
        "1",
        "--sweep-max-len",
        "2",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for k in 0..3 {
        assert_eq!(
            std::fs::read(out.join(format!("seeding/seed-{k}.ron"))).unwrap(),
            std::fs::read(format!("saved/replications/seed-7021/champions/phase1/seed-{k}.ron")).unwrap(),
            "seeding genome {k} is the published one"
        );
    }
    assert!(!out.join("phase1").exists(), "phase 1 is not evolved again");
    let plan = std::fs::read_to_string(out.join("replicate.ron")).unwrap();
    assert!(plan.contains("phase1_from: Some(\"saved/replications/seed-7021\")"), "{plan}");
    assert!(plan.contains("seed: 7021"));
    let run_ron = std::fs::read_to_string(out.join("phase2/run-00/run.ron")).unwrap();
    assert!(run_ron.contains("phase2_fitness: Controls"), "the run records its fitness");
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report/summary.json")).unwrap()).unwrap();
    assert_eq!(s["phase2_fitness"], "controls");
    assert_eq!(s["phase1_runs_over_0_8"], 8, "phase 1 as published (8 of 12 over 0.8)");
    assert_eq!(s["runs"].as_array().unwrap().len(), 3);
    assert!(s["phase2_runs_imitating_causal"].is_u64());
    assert!(out.join("agents/run-02.ron").is_file());
    assert!(out.join("batteries/decision-agent-0.txt").is_file());
    let report = std::fs::read_to_string(out.join("report/report.md")).unwrap();
    assert!(report.contains("Causal rule:"), "the report counts by both rules");
    // Given again for a replication that exists, --phase1-from must name the same one.
    let again = run(&["--phase1-from", "saved/replications/seed-2026"]);
    assert_eq!(again.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&again.stderr).contains("already holds a replication"));
}
