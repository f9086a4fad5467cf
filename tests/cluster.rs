//! Work units for a cluster, through the real binary: a battery in chunks merged is the
//! one-machine table byte for byte; a finished chunk is not redone; SIGTERM stops a chunk
//! with exit 75; `mimic slurm replicate` writes the plan and valid sbatch scripts.

mod common;

use common::{mimic, run_ok};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

const GENOME: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/saved/demo.ron");

#[test]
fn chunks_merged_print_the_one_machine_table_and_csv() {
    let d = tempfile::tempdir().unwrap();
    let p = |n: &str| d.path().join(n).to_str().unwrap().to_string();
    for battery in [&["individual"][..], &["social", "--control"], &["sweep", "--max-len", "3"]] {
        let name = battery[0];
        let mut full = vec!["post-eval"];
        full.extend_from_slice(battery);
        full.extend(["--genome", GENOME, "--reps", "5", "--seed", "3", "--quiet"]);
        let csv_full = p(&format!("{name}-full.csv"));
        let whole = run_ok(&[&full[..], &["--csv", &csv_full]].concat());
        let mut parts = vec![];
        for k in 0..3 {
            let file = p(&format!("{name}-{k}.ron"));
            let chunk = format!("{k}/3");
            let threads = if k == 1 { "1" } else { "2" };
            run_ok(&[&full[..], &["--chunk", &chunk, "--out-partial", &file, "--threads", threads]].concat());
            parts.push(file);
        }
        // A finished unit does nothing: same file, "already done".
        let before = std::fs::read(&parts[1]).unwrap();
        let again = run_ok(&[&full[..], &["--chunk", "1/3", "--out-partial", &parts[1]]].concat());
        assert!(again.stdout.is_empty());
        assert_eq!(std::fs::read(&parts[1]).unwrap(), before);
        let csv_merged = p(&format!("{name}-merged.csv"));
        parts.reverse(); // any order
        let mut merge = vec!["merge".to_string()];
        merge.extend(parts.iter().cloned());
        merge.extend(["--csv".into(), csv_merged.clone()]);
        let merged = run_ok(&merge.iter().map(String::as_str).collect::<Vec<_>>());
        assert_eq!(String::from_utf8_lossy(&merged.stdout), String::from_utf8_lossy(&whole.stdout), "{name}");
        assert_eq!(std::fs::read(&csv_merged).unwrap(), std::fs::read(&csv_full).unwrap(), "{name} CSV");
        // Missing or foreign slices are refused with one line.
        let out = mimic().args(["merge", &parts[0], &parts[1]]).output().unwrap();
        assert_eq!(out.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&out.stderr).contains("missing chunk(s)"));
    }
    let out = mimic().args(["merge", &p("individual-0.ron"), &p("social-1.ron")]).output().unwrap();
    assert!(String::from_utf8_lossy(&out.stderr).contains("not a slice of the same battery"));
}

#[test]
fn sigterm_stops_a_chunk_with_exit_75_and_writes_nothing() {
    let d = tempfile::tempdir().unwrap();
    let file = d.path().join("p.ron");
    let mut child = mimic()
        .args(["post-eval", "individual", "--genome", GENOME, "--reps", "100000", "--quiet", "--threads", "1"])
        .args(["--chunk", "0/2", "--out-partial", file.to_str().unwrap()])
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(700));
    kill_term(child.id());
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(75));
    assert!(!file.exists());
}

fn kill_term(pid: u32) {
    let ok = Command::new("kill").args(["-TERM", &pid.to_string()]).status().unwrap();
    assert!(ok.success());
}

fn has(dir: &Path, name: &str) -> String {
    std::fs::read_to_string(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn slurm_replicate_writes_the_plan_and_chained_array_scripts() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("rep");
    let o = out.to_str().unwrap();
    let plan = ["--runs", "3", "--runs-2", "2", "--seeding", "1", "--best-agents", "2", "--generations-1", "4"];
    let dry = run_ok(&[&["slurm", "replicate", "--out", o, "--dry-run"][..], &plan].concat());
    assert!(!out.exists(), "a dry run writes nothing");
    assert!(String::from_utf8_lossy(&dry.stdout).contains("#SBATCH --array=0-2\n"));
    run_ok(
        &[
            &["slurm", "replicate", "--out", o, "--partition", "long", "--max-parallel", "2", "--cpus-per-task", "4"][..],
            &["--time", "1-00:00:00", "--mem", "2G", "--account", "lab", "--sbatch-arg=--qos=high"],
            &plan,
        ]
        .concat(),
    );
    let s = out.join("slurm");
    let p1 = has(&s, "1-phase1.sbatch");
    let exe = std::fs::canonicalize(common::MIMIC).unwrap();
    for line in [
        "#SBATCH --array=0-2%2",
        "#SBATCH --cpus-per-task=4",
        "#SBATCH --partition=long",
        "#SBATCH --account=lab",
        "#SBATCH --time=1-00:00:00",
        "#SBATCH --mem=2G",
        "#SBATCH --qos=high",
        "#SBATCH --signal=B:TERM@120",
        "#SBATCH --requeue",
        &format!("MIMIC='{}'", exe.display()),
        "--stage phase1",
        "scontrol requeue",
    ] {
        assert!(p1.contains(line), "phase1 script lacks {line:?}:\n{p1}");
    }
    assert!(has(&s, "4-choose.sbatch").contains("#SBATCH --array=0-1%2"));
    assert!(has(&s, "5-batteries.sbatch").contains("#SBATCH --array=0-1%2"));
    assert!(has(&s, "6-imitation.sbatch").contains("--stage imitation"));
    assert!(!has(&s, "2-select.sbatch").contains("--array"));
    let submit = has(&s, "submit.sh");
    assert!(submit.contains("--dependency=aftercorr:$prev") && submit.contains("7-report.sbatch"));
    for f in ["1-phase1.sbatch", "2-select.sbatch", "7-report.sbatch", "submit.sh"] {
        let ok = Command::new("bash").args(["-n", s.join(f).to_str().unwrap()]).status().unwrap();
        assert!(ok.success(), "{f}: bash -n");
    }
    assert!(out.join("replicate.ron").exists() && s.join("logs").is_dir());
    // The stage tasks need only --out: the rest comes from replicate.ron.
    run_ok(&["replicate", "--out", o, "--stage", "phase1", "--task", "2", "--threads", "1", "--quiet"]);
    assert!(out.join("phase1/run-02/best.ron").exists());
    let bad = mimic().args(["replicate", "--out", o, "--runs", "5", "--stage", "select"]).output().unwrap();
    assert_eq!(bad.status.code(), Some(2), "a changed plan is refused");
}

#[test]
fn slurm_refuses_a_path_with_spaces_and_writes_nothing() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("my runs");
    let o = mimic().args(["slurm", "replicate", "--out", out.to_str().unwrap()]).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("path with spaces") && err.lines().count() == 1, "{err}");
    assert!(!out.exists());
}
