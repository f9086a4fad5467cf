//! `mimic status`: a finished run is `done`, one a process is evolving is `running`, one
//! stopped by SIGTERM is `stopped`, one SIGKILLed `killed`, an unreadable one is `error`;
//! no run found is exit 2.

mod common;

use common::{evolve, mimic, write_small, MIMIC};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn rows_after(dir: &Path, n: usize) {
    let t0 = Instant::now();
    while std::fs::read_to_string(dir.join("history.csv")).map_or(0, |s| s.lines().count()) < n + 1 {
        assert!(t0.elapsed() < Duration::from_secs(60), "{} made no progress", dir.display());
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn state_of<'a>(json: &'a str, run: &str) -> &'a str {
    let line =
        json.lines().find(|l| l.contains(&format!("\"run\": \"{run}\""))).unwrap_or_else(|| panic!("{run} in {json}"));
    let i = line.find("\"state\": \"").unwrap() + 10;
    &line[i..i + line[i..].find('"').unwrap()]
}

#[test]
fn running_stopped_done_and_error() {
    let t = tempfile::tempdir().unwrap();
    let root = t.path();
    write_small(root);
    assert!(evolve(root, "done", 1, 2).status().unwrap().success());
    let mut running = evolve(root, "running", 2, 1_000_000).stdout(Stdio::null()).spawn().unwrap();
    let mut stopped = evolve(root, "stopped", 3, 1_000_000).stdout(Stdio::null()).spawn().unwrap();
    rows_after(&root.join("running"), 1);
    rows_after(&root.join("stopped"), 1);
    let kill = Command::new("sh").args(["-c", &format!("kill -TERM {}", stopped.id())]).status().unwrap();
    assert!(kill.success());
    assert_eq!(stopped.wait().unwrap().code(), Some(75), "SIGTERM checkpoints and exits 75");
    std::fs::create_dir(root.join("broken")).unwrap();
    std::fs::write(root.join("broken/run.ron"), "(not a run").unwrap();
    let out = mimic().arg("status").arg(root).arg("--json").output().unwrap();
    let json = String::from_utf8(out.stdout).unwrap();
    assert!(out.status.success(), "{json}");
    let _ = running.kill();
    let _ = running.wait();
    assert_eq!(state_of(&json, "done"), "done");
    assert_eq!(state_of(&json, "running"), "running");
    assert_eq!(state_of(&json, "stopped"), "stopped");
    assert_eq!(state_of(&json, "broken"), "error");
    assert!(json.contains("\"generations\": 2") && json.contains("\"seconds_per_generation\": "), "{json}");
    // After the SIGKILL nothing holds the lock and no clean stop was recorded: killed,
    // with how to resume it. The table names every run; a done one, when it finished.
    let out = mimic().arg("status").arg(root).output().unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    let line = text.lines().find(|l| l.starts_with("running ")).unwrap();
    assert!(line.contains("killed: resume with mimic evolve --resume ") && line.ends_with("running"), "{text}");
    assert!(text.lines().any(|l| l.starts_with("stopped ") && l.ends_with("stopped")), "{text}");
    assert!(
        text.lines().any(|l| l.starts_with("done ") && l.contains("2/2") && l.contains("done: finished ")),
        "{text}"
    );
}

#[test]
fn no_run_is_one_line_and_exit_2() {
    let t = tempfile::tempdir().unwrap();
    let out = mimic().arg("status").arg(t.path()).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("no run found"), "{err}");
}

/// A whole-pipeline `mimic replicate` evolves its runs in turns: the run not evolving this
/// moment is `queued` (the live pipeline holds the plan), not `stopped`; a second pipeline
/// on the same plan is refused; after SIGTERM every unfinished run is `stopped`.
#[test]
fn runs_of_a_live_replication_are_queued() {
    let t = tempfile::tempdir().unwrap();
    let root = t.path();
    write_small(root);
    let plan = |c: &mut Command| {
        c.args(["replicate", "--quiet", "--threads", "1", "--runs", "2", "--runs-2", "1", "--seeding", "1"])
            .args(["--best-agents", "1", "--generations-1", "100000", "--generations-2", "2", "--chunk", "1"])
            .arg("--config")
            .arg(root.join("small.ron"))
            .arg("--out")
            .arg(root.join("rep"));
    };
    let mut c = mimic();
    plan(&mut c);
    let mut rep = c.stdout(Stdio::null()).stderr(Stdio::null()).spawn().unwrap();
    rows_after(&root.join("rep/phase1/run-01"), 2);
    let mut seen = std::collections::BTreeSet::new();
    for _ in 0..20 {
        let out = mimic().arg("status").arg(root.join("rep")).arg("--json").output().unwrap();
        let json = String::from_utf8(out.stdout).unwrap();
        for run in ["phase1/run-00", "phase1/run-01"] {
            let s = state_of(&json, run).to_string();
            assert!(s == "running" || s == "queued", "{run}: {s} in {json}");
            seen.insert(s);
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    assert!(seen.contains("queued"), "{seen:?}");
    // The runs take turns, so each finishes when the phase does: one ETA for both.
    let out = mimic().arg("status").arg(root.join("rep")).arg("--json").output().unwrap();
    let json = String::from_utf8(out.stdout).unwrap();
    let eta = |run: &str| {
        let line = json.lines().find(|l| l.contains(&format!("\"run\": \"{run}\""))).unwrap();
        let i = line.find("\"eta_seconds\": ").unwrap() + 15;
        line[i..].split(',').next().unwrap().trim().to_string()
    };
    assert_eq!(eta("phase1/run-00"), eta("phase1/run-01"), "{json}");
    assert_ne!(eta("phase1/run-00"), "null", "{json}");
    let mut second = mimic();
    plan(&mut second);
    let o = second.output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("another `mimic replicate` is running this plan"), "{err}");
    let kill = Command::new("sh").args(["-c", &format!("kill -TERM {}", rep.id())]).status().unwrap();
    assert!(kill.success());
    let _ = rep.wait();
    let out = mimic().arg("status").arg(root.join("rep")).arg("--json").output().unwrap();
    let json = String::from_utf8(out.stdout).unwrap();
    assert_eq!(state_of(&json, "phase1/run-00"), "stopped", "{json}");
    assert_eq!(state_of(&json, "phase1/run-01"), "stopped", "{json}");
}

/// A hangup (the SSH link or the terminal went away) stops a run as SIGTERM does: the
/// generation under way is checkpointed, the stop is recorded, and the run is `stopped`,
/// not `killed`. Under `nohup` (SIGHUP ignored) the hangup is not a stop: the run goes on.
#[test]
fn a_hangup_stops_cleanly_unless_nohup() {
    let t = tempfile::tempdir().unwrap();
    let root = t.path();
    write_small(root);
    // SIGHUP as a terminal leaves it, whatever this test runs under (nohup, CI): a
    // disposition of SIG_IGN would be inherited through exec.
    let mut hup = evolve(root, "hup", 4, 1_000_000);
    // SAFETY: only async-signal-safe calls between fork and exec.
    unsafe {
        use std::os::unix::process::CommandExt;
        hup.pre_exec(|| {
            libc::signal(libc::SIGHUP, libc::SIG_DFL);
            Ok(())
        });
    }
    let mut hup = hup.stdout(Stdio::null()).spawn().unwrap();
    let mut nohup = Command::new("nohup");
    nohup.arg(MIMIC).args(evolve(root, "nohup", 5, 1_000_000).get_args());
    let mut nohup = nohup.stdout(Stdio::null()).stderr(Stdio::null()).spawn().unwrap();
    rows_after(&root.join("hup"), 1);
    rows_after(&root.join("nohup"), 1);
    for child in [&hup, &nohup] {
        assert!(Command::new("kill").args(["-HUP", &child.id().to_string()]).status().unwrap().success());
    }
    let t0 = Instant::now();
    let code = loop {
        if let Some(s) = hup.try_wait().unwrap() {
            break s.code();
        }
        if t0.elapsed() > Duration::from_secs(60) {
            let _ = hup.kill();
            let _ = nohup.kill();
            panic!("SIGHUP did not stop the run within 60 s");
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    assert_eq!(code, Some(75), "SIGHUP checkpoints and exits 75");
    // The nohup run keeps writing generations after its hangup.
    let before = std::fs::read_to_string(root.join("nohup/history.csv")).unwrap().lines().count();
    rows_after(&root.join("nohup"), before + 2);
    assert!(nohup.try_wait().unwrap().is_none(), "nohup: a hangup must not stop the run");
    let out = mimic().arg("status").arg(root).arg("--json").output().unwrap();
    let json = String::from_utf8(out.stdout).unwrap();
    let _ = nohup.kill();
    let _ = nohup.wait();
    assert_eq!(state_of(&json, "hup"), "stopped", "{json}");
    assert_eq!(state_of(&json, "nohup"), "running", "{json}");
}
