//! Whose failure it is, through the real binary (issue #16): a failure that is not the
//! user's to fix (here `sbatch` missing, refusing, or answering what it should not) exits
//! with code 1 and one error line; a user's mistake (a bad flag) still exits with code 2
//! and one line, having written nothing.

mod common;

use common::mimic;
use std::path::Path;
use std::process::{Output, Stdio};

/// `mimic slurm replicate --submit` of a small plan into `dir/rep`, with `PATH` only `bin`
/// (so `sbatch` is whatever `bin` holds, or not found).
fn submit(dir: &Path, bin: &Path, extra: &[&str]) -> Output {
    let out = dir.join("rep");
    mimic()
        .args(["slurm", "replicate", "--out", out.to_str().unwrap(), "--submit"])
        .args(["--runs", "3", "--runs-2", "2", "--seeding", "1", "--best-agents", "2", "--generations-1", "4"])
        .args(extra)
        .env("PATH", bin)
        .stdin(Stdio::null())
        .output()
        .unwrap()
}

/// Checks exit code `code`, nothing on stdout, and exactly one error line on stderr, its
/// last, that contains every string of `names`; returns that line. (Before a submission
/// fails, `slurm --submit` has written its scripts and said so on a line of its own.)
fn failed(o: &Output, code: i32, names: &[&str]) -> String {
    let err = String::from_utf8(o.stderr.clone()).unwrap();
    assert_eq!(o.status.code(), Some(code), "{err}");
    assert!(o.stdout.is_empty(), "printed {:?}", String::from_utf8_lossy(&o.stdout));
    let errors: Vec<&str> = err.lines().filter(|l| l.starts_with("mimic: error: ")).collect();
    assert_eq!(errors.len(), 1, "one error line wanted, got {err:?}");
    assert_eq!(err.lines().last(), Some(errors[0]), "{err:?}");
    for n in names {
        assert!(errors[0].contains(n), "{err:?} does not name {n:?}");
    }
    errors[0].to_string()
}

/// A fake `sbatch` in `bin`: a shell script with body `body`.
fn fake_sbatch(bin: &Path, body: &str) {
    use std::os::unix::fs::PermissionsExt;
    std::fs::create_dir_all(bin).unwrap();
    let p = bin.join("sbatch");
    std::fs::write(&p, format!("#!/bin/sh\n{body}\n")).unwrap();
    std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o755)).unwrap();
}

#[test]
fn sbatch_not_found_exits_1_with_one_line() {
    let t = tempfile::tempdir().unwrap();
    let bin = t.path().join("empty-bin");
    std::fs::create_dir(&bin).unwrap();
    let o = submit(t.path(), &bin, &[]);
    let line = failed(&o, 1, &["cannot run sbatch (is Slurm installed here?)"]);
    assert_eq!(String::from_utf8_lossy(&o.stderr).lines().count(), 2, "the scripts' note and {line:?}");
    // The scripts are written (submit.sh can be run by hand once Slurm is there).
    assert!(t.path().join("rep/slurm/submit.sh").exists());
}

#[test]
fn sbatch_that_refuses_or_answers_nonsense_exits_1() {
    let t = tempfile::tempdir().unwrap();
    let bin = t.path().join("bin");
    fake_sbatch(
        &bin,
        "echo 'sbatch: error: Batch job submission failed: Unable to contact slurm controller' >&2; exit 1",
    );
    failed(
        &submit(t.path(), &bin, &[]),
        1,
        &["sbatch --parsable 1-phase1.sbatch", "Unable to contact slurm controller"],
    );
    fake_sbatch(&bin, "echo 'Submitted batch job'");
    failed(&submit(t.path(), &bin, &[]), 1, &["sbatch --parsable 1-phase1.sbatch: unexpected reply"]);
}

#[test]
fn a_bad_flag_still_exits_2_with_one_line_and_writes_nothing() {
    let t = tempfile::tempdir().unwrap();
    let bin = t.path().join("empty-bin");
    std::fs::create_dir(&bin).unwrap();
    for (flag, says) in [
        (&["--cpus-per-task", "0"][..], "--cpus-per-task must be in 1..=1024, not 0"),
        (&["--max-parallel", "0"], "--max-parallel must be ≥ 1"),
        (&["--generations-2", "0"], "--generations-2 must be ≥ 1, not 0"),
    ] {
        let o = submit(t.path(), &bin, flag);
        failed(&o, 2, &[says]);
        assert_eq!(String::from_utf8_lossy(&o.stderr).lines().count(), 1);
        // Refused before anything is made, not even `rep/`.
        assert!(!t.path().join("rep").exists(), "{flag:?} made rep/");
    }
}
