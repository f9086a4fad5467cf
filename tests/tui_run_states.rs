//! Run states from evidence (issue #27), end to end: four `mimic evolve` processes and
//! one finished run — SIGSTOP gives `stalled` (with its last write), SIGKILL `killed`
//! (with how to resume), SIGTERM `stopped`, a finished run `done` (with when), a live one
//! `running` — each seen in `mimic status --json` and in the lab at 80×24, where the
//! stalled run is then stopped (asked first, SIGTERM to its lock's pid) and the killed one
//! resumed. The stall bound's floor is 2 s here (`MIMIC_STALL_SECONDS`). Skipped, with a
//! message, where tmux is not installed.

mod common;

use common::{mimic, MIMIC};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

const STALL: &str = "2";

struct Tmux {
    sock: String,
}

impl Tmux {
    fn run(&self, args: &[&str]) -> String {
        let o = Command::new("tmux").arg("-L").arg(&self.sock).args(args).output().expect("tmux runs");
        String::from_utf8_lossy(&o.stdout).into_owned()
    }
    fn capture(&self) -> String {
        self.run(&["capture-pane", "-p", "-t", "lab"])
    }
    fn wait(&self, what: &str, ok: impl Fn(&str) -> bool) -> String {
        let t0 = Instant::now();
        loop {
            let s = self.capture();
            if ok(&s) {
                return s;
            }
            assert!(t0.elapsed() < Duration::from_secs(40), "never saw {what} on screen:\n{s}");
            std::thread::sleep(Duration::from_millis(150));
        }
    }
    fn keys(&self, k: &str) {
        self.run(&["send-keys", "-t", "lab", k]);
    }
}

impl Drop for Tmux {
    fn drop(&mut self) {
        self.run(&["kill-server"]);
    }
}

/// Every evolving child is killed (and woken first) however the test ends.
struct Children(Vec<Child>);

impl Drop for Children {
    fn drop(&mut self) {
        for c in &mut self.0 {
            let _ = Command::new("kill").args(["-CONT", &c.id().to_string()]).status();
            let _ = c.kill();
            let _ = c.wait();
        }
    }
}

/// `common::evolve`, silent.
fn evolve(root: &Path, name: &str, seed: u32, generations: u32) -> Command {
    let mut c = common::evolve(root, name, seed, generations);
    c.stdout(Stdio::null()).stderr(Stdio::null());
    c
}

fn rows_after(dir: &Path, n: usize) {
    let t0 = Instant::now();
    while std::fs::read_to_string(dir.join("history.csv")).map_or(0, |s| s.lines().count()) < n + 1 {
        assert!(t0.elapsed() < Duration::from_secs(60), "{} made no progress", dir.display());
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn signal(sig: &str, pid: u32) {
    assert!(Command::new("kill").args([&format!("-{sig}"), &pid.to_string()]).status().unwrap().success());
}

fn status_json(root: &Path) -> String {
    let out = mimic().env("MIMIC_STALL_SECONDS", STALL).arg("status").arg(root).arg("--json").output().unwrap();
    assert!(out.status.success());
    String::from_utf8(out.stdout).unwrap()
}

fn line_of<'a>(json: &'a str, run: &str) -> &'a str {
    json.lines().find(|l| l.contains(&format!("\"run\": \"{run}\""))).unwrap_or_else(|| panic!("{run} in {json}"))
}

fn field<'a>(line: &'a str, key: &str) -> &'a str {
    let k = format!("\"{key}\": ");
    let i = line.find(&k).unwrap_or_else(|| panic!("{key} in {line}")) + k.len();
    let rest = &line[i..];
    let end =
        if let Some(r) = rest.strip_prefix('"') { r.find('"').unwrap() + 2 } else { rest.find([',', '}']).unwrap() };
    rest[..end].trim_matches('"')
}

#[test]
fn each_state_from_its_evidence_in_status_and_in_the_lab() {
    if Command::new("tmux").arg("-V").output().is_err() {
        eprintln!("SKIPPED: tmux is not installed; the run-state test needs it (apt-get install tmux)");
        return;
    }
    let t = tempfile::tempdir().unwrap();
    let root: PathBuf = t.path().join("runs");
    std::fs::create_dir_all(&root).unwrap();
    common::write_small(&root);
    assert!(evolve(&root, "done", 1, 2).status().unwrap().success());
    let mut kids = Children(vec![]);
    for (k, name) in ["running", "stalled", "killed", "stopped"].iter().enumerate() {
        kids.0.push(evolve(&root, name, 2 + k as u32, 9_999).spawn().unwrap());
    }
    for name in ["running", "stalled", "killed", "stopped"] {
        rows_after(&root.join(name), 2);
    }
    let pids: Vec<u32> = kids.0.iter().map(Child::id).collect();
    let pid = |k: usize| pids[k];
    signal("STOP", pid(1));
    signal("KILL", pid(2));
    signal("TERM", pid(3));
    assert_eq!(kids.0[3].wait().unwrap().code(), Some(75), "SIGTERM checkpoints and exits 75");
    let _ = kids.0[2].wait();
    std::thread::sleep(Duration::from_secs(3));

    let json = status_json(&root);
    for (run, want) in
        [("running", "running"), ("stalled", "stalled"), ("killed", "killed"), ("stopped", "stopped"), ("done", "done")]
    {
        assert_eq!(field(line_of(&json, run), "state"), want, "{json}");
    }
    let age: f64 = field(line_of(&json, "stalled"), "last_write_seconds").parse().unwrap();
    assert!(age >= 2.0, "the stalled run last wrote {age} s ago: {json}");
    let running_age: f64 = field(line_of(&json, "running"), "last_write_seconds").parse().unwrap();
    assert!(running_age < 2.0, "{json}");
    assert!(field(line_of(&json, "killed"), "resume").starts_with("mimic evolve --resume "), "{json}");
    assert!(field(line_of(&json, "done"), "finished_at").ends_with('Z'), "{json}");
    assert_eq!(field(line_of(&json, "done"), "eta_seconds"), "null", "a done run has no ETA: {json}");
    let text = mimic().env("MIMIC_STALL_SECONDS", STALL).arg("status").arg(&root).output().unwrap();
    let text = String::from_utf8(text.stdout).unwrap();
    let row = |run: &str| text.lines().find(|l| l.starts_with(&format!("{run} "))).unwrap_or_else(|| panic!("{text}"));
    assert!(row("stalled").contains("stalled: last write ") && row("stalled").ends_with(" ago"), "{text}");
    assert!(row("killed").contains("killed: resume with mimic evolve --resume "), "{text}");
    assert!(row("done").contains("done: finished 20") && !row("done").contains("0m00s"), "{text}");

    // The lab at 80×24 sees the same.
    let d = t.path();
    let p = |n: &str| d.join(n).display().to_string();
    let script = format!(
        "MIMIC_STALL_SECONDS={STALL} XDG_CONFIG_HOME={} XDG_DATA_HOME={} {MIMIC} tui --out {} --attach {}; echo EXIT=$? > {}; sleep 60",
        p("cfg"),
        p("data"),
        p("labruns"),
        root.display(),
        p("exit")
    );
    let tm = Tmux { sock: format!("mimic-states-{}", std::process::id()) };
    tm.run(&["new-session", "-d", "-s", "lab", "-x", "80", "-y", "24", "sh", "-c", &script]);
    let has = |s: &str, run: &str, mark: &str| s.lines().any(|l| l.contains(&format!(" {run} ")) && l.contains(mark));
    // In natural order: done, killed, running, stalled, stopped (the last below the
    // fold until the selection gets there).
    let screen = tm.wait("four states", |s| {
        has(s, "running", "● running")
            && has(s, "stalled", "‖ stalled")
            && has(s, "killed", "✗ killed")
            && has(s, "done", "✓ done")
    });
    assert!(screen.contains("+1 more ↓"), "the hidden row is counted:\n{screen}");
    assert!(screen.contains("✓ finished 20"), "the selected done run says when it finished:\n{screen}");
    for _ in 0..4 {
        tm.keys("j");
    }
    tm.wait("the stopped run", |s| has(s, "stopped", "■ stopped") && s.contains("↑1"));
    // The stalled run: its last write is said; stop it.
    tm.keys("k");
    tm.wait("the stalled run selected", |s| s.lines().any(|l| l.contains("▶ stalled")) && s.contains("‖ last write "));
    tm.keys("x");
    let ask = tm.wait("the stop question", |s| s.contains("Stop this run?"));
    assert!(ask.contains(&format!("pid {}", pid(1))) && ask.contains("evolve"), "{ask}");
    tm.keys("y");
    assert_eq!(kids.0[1].wait().unwrap().code(), Some(75), "stopped from the lab: SIGTERM, woken, checkpointed");
    tm.wait("the stalled run now stopped", |s| has(s, "stalled", "■ stopped"));

    // Resume the killed run in the lab.
    tm.keys("k");
    tm.keys("k");
    tm.wait("the killed run selected", |s| s.lines().any(|l| l.contains("▶ killed")));
    tm.keys("R");
    tm.wait("the killed run running again", |s| has(s, "killed", "● running"));
    assert_eq!(field(line_of(&status_json(&root), "killed"), "state"), "running");
    tm.keys("q");
    tm.wait("the quit question", |s| s.contains("Quit the lab?"));
    tm.keys("s");
    let t0 = Instant::now();
    while std::fs::read_to_string(d.join("exit")).is_err() {
        assert!(t0.elapsed() < Duration::from_secs(30), "the lab did not quit:\n{}", tm.capture());
        std::thread::sleep(Duration::from_millis(100));
    }
    assert_eq!(std::fs::read_to_string(d.join("exit")).unwrap().trim(), "EXIT=0");
    assert_eq!(field(line_of(&status_json(&root), "killed"), "state"), "stopped", "the lab's quit is a clean stop");
}
