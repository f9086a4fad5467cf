//! End to end: the real binary in a tmux pane at 80×24 — start, keys, capture, quit —
//! then check the exit code and that the terminal was restored (cooked mode, main
//! screen). Skipped, with a message, where tmux is not installed.

mod common;

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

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
    /// Waits up to 30 s: the lab draws its first frame in well under a second, but a CI
    /// machine busy with other builds once took more than 15.
    fn wait_for(&self, what: &str) -> String {
        let t0 = Instant::now();
        loop {
            let s = self.capture();
            if s.contains(what) {
                return s;
            }
            assert!(t0.elapsed() < Duration::from_secs(30), "never saw {what:?} on screen:\n{s}");
            std::thread::sleep(Duration::from_millis(100));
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

fn wait_file(p: &Path) -> String {
    let t0 = Instant::now();
    while t0.elapsed() < Duration::from_secs(30) {
        if let Ok(s) = std::fs::read_to_string(p) {
            if s.ends_with('\n') {
                return s;
            }
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    panic!("{} never appeared", p.display());
}

/// True (after saying why) where tmux is missing: the end-to-end tests then skip.
fn no_tmux() -> bool {
    let missing = Command::new("tmux").arg("-V").output().is_err();
    if missing {
        eprintln!("SKIPPED: tmux is not installed; the end-to-end lab test needs it (apt-get install tmux)");
    }
    missing
}

/// The shell line that runs the lab with its own config, data and runs dirs under `d`
/// (with `pid`: in the background of a job-control shell, its pid in `d/pid`, waited
/// for), then writes its exit code to `d/done` and the terminal's mode to `d/stty`.
fn lab_script(d: &Path, pid: bool) -> String {
    lab_script_with(d, pid, "", "tui")
}

/// [`lab_script`] with environment settings `env` before the binary and its first
/// arguments `args` (`tui`, `--ascii`…).
fn lab_script_with(d: &Path, pid: bool, env: &str, args: &str) -> String {
    let p = |n: &str| d.join(n).display().to_string();
    let bin = common::MIMIC;
    let run =
        format!("{env} XDG_CONFIG_HOME={} XDG_DATA_HOME={} {bin} {args} --out {}", p("cfg"), p("data"), p("runs"));
    let wait = if pid { format!(" & echo $! > {}; wait $!", p("pid")) } else { String::new() };
    format!("{run}{wait}; echo EXIT=$? > {}; stty -a > {}; sleep 60", p("done"), p("stty"))
}

#[test]
fn lab_starts_takes_keys_quits_and_restores_the_terminal() {
    if no_tmux() {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let script = lab_script(d.path(), false);
    let t = Tmux { sock: format!("mimic-e2e-{}", std::process::id()) };
    t.run(&["new-session", "-d", "-s", "lab", "-x", "80", "-y", "24", "sh", "-c", &script]);
    // (All three: a capture can fall between the bytes of the first frame.)
    wait_screen(&t, 15, "the first frame", |s| ["Arena", "Neurons", "Fitness"].iter().all(|w| s.contains(w)));
    assert!(t.run(&["display", "-p", "-t", "lab", "#{alternate_on}"]).trim() == "1", "lab uses the alternate screen");
    t.keys("?");
    t.wait_for("Esc or ? closes");
    // Esc and `l` in one write, as a slow SSH link delivers them: the terminal reads
    // them as Alt+l, which the lab must take as the two keys typed (help closes, then
    // the layout switches).
    t.run(&["send-keys", "-t", "lab", "Escape", "l"]);
    let mon = t.wait_for("Tables");
    assert!(!mon.contains("Esc or ? closes"), "help still open:\n{mon}");
    assert!(mon.contains("shipped:"), "{mon}");
    t.keys("q");
    let done = wait_file(&d.path().join("done"));
    assert_eq!(done.trim(), "EXIT=0");
    let stty = wait_file(&d.path().join("stty"));
    assert!(stty.contains(" icanon") && stty.contains(" echo"), "terminal left in raw mode: {stty}");
    assert_eq!(t.run(&["display", "-p", "-t", "lab", "#{alternate_on}"]).trim(), "0", "main screen restored");
}

/// SIGTERM and SIGHUP (an SSH link dropping) end the lab as `q` does: the terminal is
/// restored (main screen, cooked mode) and the exit code says a signal stopped it (75).
#[test]
fn signals_end_the_lab_and_restore_the_terminal() {
    if no_tmux() {
        return;
    }
    for sig in ["TERM", "HUP"] {
        let d = tempfile::tempdir().unwrap();
        let script = lab_script(d.path(), true);
        let t = Tmux { sock: format!("mimic-sig-{sig}-{}", std::process::id()) };
        // Job control (`set -m`) so that the shell can report the lab's pid and wait for it.
        t.run(&["new-session", "-d", "-s", "lab", "-x", "80", "-y", "24", "bash", "-c", &format!("set -m; {script}")]);
        t.wait_for("Arena");
        assert_eq!(t.run(&["display", "-p", "-t", "lab", "#{alternate_on}"]).trim(), "1");
        let pid = wait_file(&d.path().join("pid"));
        let k = Command::new("kill").args([&format!("-{sig}"), pid.trim()]).status().unwrap();
        assert!(k.success());
        let done = wait_file(&d.path().join("done"));
        assert_eq!(done.trim(), "EXIT=75", "SIG{sig}");
        let stty = wait_file(&d.path().join("stty"));
        assert!(stty.contains(" icanon") && stty.contains(" echo"), "SIG{sig}: terminal left in raw mode: {stty}");
        assert_eq!(t.run(&["display", "-p", "-t", "lab", "#{alternate_on}"]).trim(), "0", "SIG{sig}: main screen");
    }
}

/// Hostile user layouts (issue #14): 50 panes in a row, rows nested 8 deep, and a FIFO
/// named like a layout. The lab starts anyway, names each in its Note (instead of
/// freezing in the layout solver or blocking on the FIFO), and quits on `q` with the
/// terminal restored.
#[test]
fn hostile_user_layouts_are_named_and_the_lab_still_quits() {
    if no_tmux() {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let dir = d.path().join("cfg/mimic/layouts");
    std::fs::create_dir_all(&dir).unwrap();
    let row = format!("(root: Row([{}]))", vec!["(Fill(1), Pane(Arena))"; 50].join(", "));
    std::fs::write(dir.join("wide.ron"), row).unwrap();
    let mut deep = "Pane(Arena)".to_string();
    for _ in 0..8 {
        deep = format!("Col([(Fill(1), {deep})])");
    }
    std::fs::write(dir.join("deep.ron"), format!("(root: {deep})")).unwrap();
    assert!(Command::new("mkfifo").arg(dir.join("pipe.ron")).status().unwrap().success());
    // And a FIFO named like a saved battery table in the lab's results directory.
    let results = d.path().join("runs/results");
    std::fs::create_dir_all(&results).unwrap();
    assert!(Command::new("mkfifo").arg(results.join("individual-1.ron")).status().unwrap().success());
    let script = lab_script(d.path(), false);
    let t = Tmux { sock: format!("mimic-layouts-{}", std::process::id()) };
    t.run(&["new-session", "-d", "-s", "lab", "-x", "80", "-y", "24", "sh", "-c", &script]);
    let note = t.wait_for("wide.ron");
    for what in ["deep.ron", "pipe.ron", "not a regular file", "50 panes", "nested 8", "individual-1.ron"] {
        assert!(note.contains(what), "the Note does not name {what:?}:\n{note}");
    }
    t.run(&["send-keys", "-t", "lab", "Escape", "q"]);
    let done = wait_file(&d.path().join("done"));
    assert_eq!(done.trim(), "EXIT=0");
    let stty = wait_file(&d.path().join("stty"));
    assert!(stty.contains(" icanon") && stty.contains(" echo"), "terminal left in raw mode: {stty}");
}

/// Kills, when dropped (also when the test fails), every `mimic evolve` process holding
/// a run under `root`: the one named in each run's `lock` file, and any other whose
/// command line names the run (`pgrep -f`).
struct Reaper {
    root: std::path::PathBuf,
}

impl Drop for Reaper {
    fn drop(&mut self) {
        let Ok(rd) = std::fs::read_dir(&self.root) else { return };
        for run in rd.flatten().map(|e| e.path()) {
            let mut pids: Vec<String> = vec![];
            if let Ok(s) = std::fs::read_to_string(run.join("lock")) {
                pids.extend(s.split_whitespace().nth(1).map(str::to_string));
            }
            let pattern = format!("evolve --resume {}", run.display());
            if let Ok(o) = Command::new("pgrep").args(["-f", &pattern]).output() {
                pids.extend(String::from_utf8_lossy(&o.stdout).split_whitespace().map(str::to_string));
            }
            for pid in pids.iter().filter(|p| p.parse::<u32>().is_ok_and(|p| p != std::process::id())) {
                let _ = Command::new("kill").args(["-KILL", pid]).status();
            }
        }
    }
}

/// The tests that evolve a run from the lab take turns (two evolutions at once on a
/// 2-core machine slow each past the waits).
static EVOLVING: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Waits (up to `secs`) until `ok` holds of the screen.
fn wait_screen(t: &Tmux, secs: u64, what: &str, ok: impl Fn(&str) -> bool) -> String {
    let t0 = Instant::now();
    loop {
        let s = t.capture();
        if ok(&s) {
            return s;
        }
        assert!(t0.elapsed() < Duration::from_secs(secs), "never saw {what} on screen:\n{s}");
        std::thread::sleep(Duration::from_millis(200));
    }
}

/// Issue #15 item 4, "nothing lost on quit": a run started in the lab (`e`, 200
/// generations) is still evolving when `q` is pressed; the lab asks, `d` detaches it and
/// the lab exits 0 with the terminal restored; a headless `mimic evolve` now holds the
/// run's lock (`mimic status --json` says running); and the next lab on the same `--out`
/// lists it as running. The detached process is killed at the end, pass or fail.
#[test]
fn quit_with_a_run_alive_detaches_it_and_the_next_lab_lists_it() {
    if no_tmux() {
        return;
    }
    let _one = EVOLVING.lock().unwrap_or_else(|e| e.into_inner());
    let d = tempfile::tempdir().unwrap();
    let runs = d.path().join("runs");
    let _reaper = Reaper { root: runs.clone() };
    let script = lab_script(d.path(), false);
    let t = Tmux { sock: format!("mimic-detach-{}", std::process::id()) };
    t.run(&["new-session", "-d", "-s", "lab", "-x", "80", "-y", "24", "sh", "-c", &script]);
    t.wait_for("Arena");
    t.keys("e");
    t.wait_for("New evolution run");
    // phase 1 · seed 1 · generations: 100 → 200 · threads 1.
    t.run(&["send-keys", "-t", "lab", "Down", "Down", "BSpace", "BSpace", "BSpace", "2", "0", "0"]);
    wait_screen(&t, 15, "generations 200", |s| s.lines().any(|l| l.contains("generations") && l.contains("200")));
    t.run(&["send-keys", "-t", "lab", "Enter"]);
    t.wait_for("evolving in");
    let run = runs.join("phase1-seed1-g200");
    assert!(run.join("run.ron").exists(), "the run is made under --out");
    t.keys("q");
    let ask = t.wait_for("Quit the lab?");
    for what in ["phase1-seed1-g200 is still evolving", "stop it at the next checkpoint", "detach", "Esc stay"] {
        assert!(ask.contains(what), "the quit question lacks {what:?}:\n{ask}");
    }
    t.keys("d");
    let t0 = Instant::now();
    while !d.path().join("done").exists() {
        assert!(t0.elapsed() < Duration::from_secs(60), "the lab did not quit after d:\n{}", t.capture());
        std::thread::sleep(Duration::from_millis(100));
    }
    assert_eq!(wait_file(&d.path().join("done")).trim(), "EXIT=0");
    let stty = wait_file(&d.path().join("stty"));
    assert!(stty.contains(" icanon") && stty.contains(" echo"), "terminal left in raw mode: {stty}");
    assert_eq!(t.run(&["display", "-p", "-t", "lab", "#{alternate_on}"]).trim(), "0", "main screen restored");
    let after = t.capture();
    assert!(after.contains("goes on in the background"), "the lab says where the run went:\n{after}");

    // A detached `mimic evolve` holds the run now.
    let bin = common::MIMIC;
    let t0 = Instant::now();
    let status = loop {
        let o = Command::new(bin).arg("status").arg(&runs).arg("--json").output().unwrap();
        let s = String::from_utf8_lossy(&o.stdout).into_owned();
        if s.contains("\"state\": \"running\"") || t0.elapsed() > Duration::from_secs(20) {
            break s;
        }
        std::thread::sleep(Duration::from_millis(200));
    };
    assert!(status.contains("\"state\": \"running\""), "mimic status: {status}");
    // The holder writes its name into the lock once it really evolves (after resume's
    // checks), a moment after it took the lock: until then the file names the lab.
    let t0 = Instant::now();
    let (pid, cmd) = loop {
        let lock = std::fs::read_to_string(run.join("lock")).unwrap();
        let pid = lock.split_whitespace().nth(1).expect("the lock names its holder").to_string();
        let cmd = std::fs::read_to_string(format!("/proc/{pid}/cmdline")).unwrap_or_default().replace('\0', " ");
        if cmd.contains("evolve") || t0.elapsed() > Duration::from_secs(30) {
            break (pid, cmd);
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    assert!(cmd.contains("evolve") && cmd.contains("--resume"), "the lock's holder is {cmd:?}");

    // The next lab on the same --out lists it, running.
    t.run(&["kill-server"]);
    std::fs::remove_file(d.path().join("done")).unwrap();
    let t2 = Tmux { sock: format!("mimic-detach2-{}", std::process::id()) };
    t2.run(&["new-session", "-d", "-s", "lab", "-x", "80", "-y", "24", "sh", "-c", &script]);
    wait_screen(&t2, 20, "the run listed as running", |s| {
        s.lines().any(|l| l.contains("g200") && l.contains("running"))
    });
    t2.keys("q");
    assert_eq!(wait_file(&d.path().join("done")).trim(), "EXIT=0", "a detached run is not the lab's: q quits at once");
    let still = std::fs::read_to_string(format!("/proc/{pid}/cmdline")).is_ok();
    assert!(still, "the detached run outlived the second lab too");
}

/// SIGTERM to a lab with a run of its own evolving ends it as `q` + "stop" does: the run
/// is checkpointed and stopped (no process left holding it), the lab exits 75, and the
/// terminal is restored.
#[test]
fn sigterm_checkpoints_the_labs_own_runs() {
    if no_tmux() {
        return;
    }
    let _one = EVOLVING.lock().unwrap_or_else(|e| e.into_inner());
    let d = tempfile::tempdir().unwrap();
    let runs = d.path().join("runs");
    let _reaper = Reaper { root: runs.clone() };
    let script = lab_script(d.path(), false);
    let t = Tmux { sock: format!("mimic-sigrun-{}", std::process::id()) };
    t.run(&["new-session", "-d", "-s", "lab", "-x", "80", "-y", "24", "sh", "-c", &script]);
    t.wait_for("Arena");
    t.keys("e");
    t.wait_for("New evolution run");
    t.run(&["send-keys", "-t", "lab", "Enter"]);
    t.wait_for("evolving in");
    let run = runs.join("phase1-seed1-g100");
    let history = run.join("history.csv");
    let t0 = Instant::now();
    while std::fs::read_to_string(&history).map_or(0, |h| h.lines().count()) < 3 {
        assert!(t0.elapsed() < Duration::from_secs(60), "the run did not evolve:\n{}", t.capture());
        std::thread::sleep(Duration::from_millis(100));
    }
    // The lab is the shell's child (the shell runs it in the foreground, keys reach it).
    let shell = t.run(&["display", "-p", "-t", "lab", "#{pane_pid}"]);
    let o = Command::new("pgrep").args(["-P", shell.trim()]).output().unwrap();
    let pid = String::from_utf8_lossy(&o.stdout).split_whitespace().next().expect("the lab's pid").to_string();
    assert!(Command::new("kill").args(["-TERM", &pid]).status().unwrap().success());
    let t0 = Instant::now();
    while !d.path().join("done").exists() {
        assert!(t0.elapsed() < Duration::from_secs(60), "SIGTERM did not end the lab:\n{}", t.capture());
        std::thread::sleep(Duration::from_millis(100));
    }
    assert_eq!(wait_file(&d.path().join("done")).trim(), "EXIT=75");
    let stty = wait_file(&d.path().join("stty"));
    assert!(stty.contains(" icanon") && stty.contains(" echo"), "terminal left in raw mode: {stty}");
    let o = common::mimic().arg("status").arg(&runs).arg("--json").output().unwrap();
    let status = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(status.contains("\"state\": \"stopped\""), "the run is stopped at a checkpoint: {status}");
    let cp: mimic::evolve::store::Checkpoint =
        ron::from_str(&std::fs::read_to_string(run.join("checkpoint.ron")).unwrap()).unwrap();
    let rows = std::fs::read_to_string(&history).unwrap().lines().count() as u32 - 1;
    assert!(
        cp.generations_done >= 2 && cp.generations_done == rows,
        "checkpoint {} vs {rows} rows",
        cp.generations_done
    );
}

/// Starts the lab of `script` in a new tmux server at `w`×`h`; returns it once the
/// Arena is drawn.
/// A tmux server of its own for each start: a loop that starts one after another must
/// not reach the server the last one's `kill-server` is still taking down.
fn start(name: &str, w: u16, h: u16, script: &str) -> Tmux {
    static N: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let t = Tmux { sock: format!("mimic-{name}-{}-{n}", std::process::id()) };
    t.run(&["new-session", "-d", "-s", "lab", "-x", &w.to_string(), "-y", &h.to_string(), "sh", "-c", script]);
    t
}

/// The bytes the lab writes to its terminal for `secs` seconds (tmux `pipe-pane`).
fn raw_output(t: &Tmux, d: &Path, secs: f64) -> Vec<u8> {
    let f = d.join(format!("raw-{}", std::process::id()));
    t.run(&["pipe-pane", "-t", "lab", "-o", &format!("cat > {}", f.display())]);
    std::thread::sleep(Duration::from_secs_f64(secs));
    t.run(&["pipe-pane", "-t", "lab"]);
    std::thread::sleep(Duration::from_millis(200));
    std::fs::read(&f).unwrap_or_default()
}

fn quit_and_check(t: &Tmux, d: &Path) {
    t.keys("q");
    assert_eq!(wait_file(&d.join("done")).trim(), "EXIT=0");
    let stty = wait_file(&d.join("stty"));
    assert!(stty.contains(" icanon") && stty.contains(" echo"), "terminal left in raw mode: {stty}");
    assert_eq!(t.run(&["display", "-p", "-t", "lab", "#{alternate_on}"]).trim(), "0", "main screen restored");
    assert_eq!(t.run(&["display", "-p", "-t", "lab", "#{mouse_any_flag}"]).trim(), "0", "mouse capture off");
}

/// Item 7: `mimic --ascii` is `mimic tui --ascii`, and what it writes to the terminal is
/// pure ASCII: every byte below 0x80 while the trial plays, the help and the tables
/// pop-up are drawn, and on the screen tmux shows.
#[test]
fn bare_ascii_writes_nothing_but_ascii() {
    if no_tmux() {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let t = start("ascii", 80, 24, &lab_script_with(d.path(), false, "", "--ascii"));
    t.wait_for("Arena");
    let f = d.path().join("raw");
    t.run(&["pipe-pane", "-t", "lab", "-o", &format!("cat > {}", f.display())]);
    std::thread::sleep(Duration::from_millis(1500));
    for k in ["i", "?", "Escape", "T", "j", "Escape", "l", "l", "l"] {
        t.keys(k);
        std::thread::sleep(Duration::from_millis(400));
    }
    t.run(&["pipe-pane", "-t", "lab"]);
    std::thread::sleep(Duration::from_millis(200));
    let raw = std::fs::read(&f).unwrap();
    assert!(raw.len() > 1000, "the lab drew {} bytes", raw.len());
    let bad: Vec<(usize, u8)> = raw.iter().copied().enumerate().filter(|(_, b)| *b >= 0x80).take(5).collect();
    assert!(bad.is_empty(), "non-ASCII bytes at {bad:?}");
    let screen = t.capture();
    assert!(screen.is_ascii() && screen.contains("+-"), "{screen}");
    quit_and_check(&t, d.path());
}

/// Item 7: TERM=dumb gets one clear line and exit 2, the terminal untouched.
#[test]
fn term_dumb_is_refused_in_one_line() {
    if no_tmux() {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let t = start("dumb", 80, 24, &lab_script_with(d.path(), false, "TERM=dumb", "tui"));
    assert_eq!(wait_file(&d.path().join("done")).trim(), "EXIT=2");
    // Joined as written (tmux wraps it at 80 columns).
    let s = t.run(&["capture-pane", "-p", "-J", "-t", "lab"]);
    let lines: Vec<&str> = s.lines().filter(|l| l.contains("mimic")).collect();
    assert_eq!(lines.len(), 1, "{s}");
    assert!(lines[0].starts_with("mimic: error: TERM=dumb: this terminal cannot draw the lab"), "{s}");
    assert_eq!(t.run(&["display", "-p", "-t", "lab", "#{alternate_on}"]).trim(), "0");
}

/// Item 7: colours in the codes the terminal advertises: basic SGR codes for TERM=xterm
/// (8 colours), 256-colour codes for xterm-256color, 24-bit ones for COLORTERM=truecolor.
#[test]
fn colour_codes_follow_term() {
    if no_tmux() {
        return;
    }
    let has = |raw: &[u8], pat: &[u8]| raw.windows(pat.len()).any(|w| w == pat);
    // A basic foreground colour first in an SGR sequence: ESC [ 3N or 9N, N in 0..=7
    // (39 is the reset), then `;` or `m`.
    let basic = |raw: &[u8]| {
        raw.windows(5).any(|w| {
            w[0] == 0x1b
                && w[1] == b'['
                && matches!(w[2], b'3' | b'9')
                && (b'0'..=b'7').contains(&w[3])
                && matches!(w[4], b'm' | b';')
        })
    };
    for (env, want, not) in [
        ("NO_COLOR= TERM=xterm COLORTERM=", "basic", &b"38;5;"[..]),
        ("NO_COLOR= TERM=xterm-256color COLORTERM=", "38;5;", b"38;2;"),
        ("NO_COLOR= TERM=xterm-256color COLORTERM=truecolor", "38;2;", b"38;5;"),
    ] {
        let want_ok = |raw: &[u8]| if want == "basic" { basic(raw) } else { has(raw, want.as_bytes()) };
        let d = tempfile::tempdir().unwrap();
        let t = start("colour", 80, 24, &lab_script_with(d.path(), false, env, "tui"));
        t.wait_for("Arena");
        let raw = raw_output(&t, d.path(), 1.5);
        assert!(raw.len() > 500, "{env}: {} bytes", raw.len());
        assert!(want_ok(&raw) && !has(&raw, not), "{env}: {:?}", String::from_utf8_lossy(&raw[..300.min(raw.len())]));
        quit_and_check(&t, d.path());
    }
}

/// Item 6: the mouse: capture is on (tmux sees the lab ask for mouse events), a click
/// on the Runs pane focuses it (its hint in the status line), and `--no-mouse` leaves
/// the mouse to the terminal. The terminal gets it back on quit.
#[test]
fn a_click_focuses_a_pane_and_no_mouse_turns_capture_off() {
    if no_tmux() {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let t = start("mouse", 80, 24, &lab_script(d.path(), false));
    let s = t.wait_for("Arena");
    assert!(s.lines().last().unwrap().contains("Arena:"), "{s}");
    assert_eq!(t.run(&["display", "-p", "-t", "lab", "#{mouse_any_flag}"]).trim(), "1");
    // A left click at column 10, row 19 (1-based), in SGR mouse encoding: the Runs pane.
    t.run(&["send-keys", "-t", "lab", "-l", "\x1b[<0;10;19M\x1b[<0;10;19m"]);
    wait_screen(&t, 10, "the Runs pane's hint after the click", |s| {
        s.lines().last().is_some_and(|l| l.contains("Runs: j/k run"))
    });
    quit_and_check(&t, d.path());

    let d = tempfile::tempdir().unwrap();
    let t = start("nomouse", 80, 24, &lab_script_with(d.path(), false, "", "tui --no-mouse"));
    t.wait_for("Arena");
    assert_eq!(t.run(&["display", "-p", "-t", "lab", "#{mouse_any_flag}"]).trim(), "0");
    quit_and_check(&t, d.path());
}

/// Item 7: the layout, the speed and the attached dirs are remembered (in the data dir
/// XDG_DATA_HOME gives, never in the repository) from one lab to the next; a corrupt
/// file is one note and the lab goes on.
#[test]
fn settings_are_remembered_from_one_lab_to_the_next() {
    if no_tmux() {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let script = lab_script(d.path(), false);
    let t = start("remember", 80, 24, &script);
    t.wait_for("Arena");
    t.keys("+");
    t.keys("+");
    t.keys("l");
    wait_screen(&t, 10, "the monitor layout", |s| s.contains("Tables") && !s.contains("Arena"));
    quit_and_check(&t, d.path());
    let file = d.path().join("data/mimic/lab.ron");
    let saved = std::fs::read_to_string(&file).expect("lab.ron in the data dir");
    assert!(saved.contains("\"monitor\"") && saved.contains("speed: Some(5)"), "{saved}");
    drop(t);

    std::fs::remove_file(d.path().join("done")).unwrap();
    let t = start("remember2", 80, 24, &script);
    let s = wait_screen(&t, 15, "the remembered layout", |s| s.contains("Tables") && s.contains("Runs"));
    assert!(!s.contains("Arena") && s.lines().last().unwrap().contains("×5"), "{s}");
    quit_and_check(&t, d.path());
    drop(t);

    std::fs::write(&file, "(layout: Some(\"monitor\"), speed: ").unwrap();
    std::fs::remove_file(d.path().join("done")).unwrap();
    let t = start("remember3", 80, 24, &script);
    let s = t.wait_for("cannot be read");
    assert!(s.contains("Note") && s.contains("lab.ron"), "{s}");
    t.keys("Escape");
    wait_screen(&t, 10, "the lab after the note", |s| s.contains("Arena") && !s.contains("Note"));
    quit_and_check(&t, d.path());
}
