//! The real `mimic` binary: evolve determinism across thread counts, resume after a
//! SIGKILL and extension, `mimic trial --csv`, `mimic bench --json`.

mod common;

use common::{mimic, run_ok};
use mimic::evolve::store::{RunDir, BEST_FILE, CHECKPOINT_FILE, HISTORY_FILE, RUN_FILE};
use mimic::task::record::StepRecord;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn evolve_new(dir: &Path, seed: u64, generations: u32, threads: u32) {
    evolve_new_with(dir, seed, generations, threads, &[]);
}

fn evolve_new_with(dir: &Path, seed: u64, generations: u32, threads: u32, extra: &[&str]) {
    let (s, g, t) = (seed.to_string(), generations.to_string(), threads.to_string());
    let d = dir.to_str().unwrap();
    let mut args = vec!["evolve", "--phase", "1", "--seed", &s, "--generations", &g, "--out", d, "--threads", &t];
    args.extend_from_slice(extra);
    args.push("--quiet");
    run_ok(&args);
}

fn bytes(dir: &Path, name: &str) -> Vec<u8> {
    std::fs::read(dir.join(name)).unwrap_or_else(|e| panic!("{}: {e}", dir.join(name).display()))
}

/// history.csv without its `seconds` column (wall time is the one thing allowed to differ).
fn history(dir: &Path) -> Vec<String> {
    let text = String::from_utf8(bytes(dir, HISTORY_FILE)).unwrap();
    text.lines()
        .map(|l| {
            let cols: Vec<&str> = l.split(',').collect();
            assert_eq!(cols.len(), 5, "{l}");
            cols[..4].join(",")
        })
        .collect()
}

fn assert_same_run(a: &Path, b: &Path) {
    for f in [RUN_FILE, CHECKPOINT_FILE, BEST_FILE] {
        assert!(bytes(a, f) == bytes(b, f), "{f} differs between {} and {}", a.display(), b.display());
    }
    assert_eq!(history(a), history(b));
}

fn generations_done(dir: &Path) -> u32 {
    let d = RunDir::new(dir);
    d.load_checkpoint(&d.load_info().unwrap()).unwrap().generations_done
}

#[test]
fn evolve_is_byte_identical_for_one_and_two_threads() {
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    evolve_new(&a, 11, 3, 1);
    evolve_new(&b, 11, 3, 2);
    assert_same_run(&a, &b);
    let h = history(&a);
    assert_eq!(h[0], "generation,best,mean,worst");
    assert_eq!(h.len(), 4, "a header and one row per generation: {h:?}");
    assert_eq!(generations_done(&a), 3);
}

#[test]
fn resume_after_sigkill_and_extension_match_an_uninterrupted_run() {
    // A population of 24 keeps the 20-odd generations below quick; nothing here depends
    // on its size (the thread test above uses the SPEC's 80).
    let tmp = tempfile::tempdir().unwrap();
    let cfg = tmp.path().join("pop24.ron");
    std::fs::write(&cfg, "(population: 24)\n").unwrap();
    let c = cfg.to_str().unwrap();
    let whole = tmp.path().join("whole");
    evolve_new_with(&whole, 21, 5, 2, &["--config", c]);
    assert_eq!(generations_done(&whole), 5);

    // Killed with SIGKILL once the first generation is in history.csv (which is written
    // before checkpoint.ron, so this often lands between the two), resumed and killed
    // again once the second is in, then resumed to the end.
    let killed = tmp.path().join("killed");
    let k = killed.to_str().unwrap();
    let new_run =
        ["evolve", "--phase", "1", "--seed", "21", "--generations", "5", "--threads", "2", "--config", c, "--out", k];
    let done = kill_after_rows(&new_run, &killed, 1);
    assert!(done < 5, "killed mid-run, after {done} generations");
    let done2 = kill_after_rows(&["evolve", "--resume", k, "--threads", "2"], &killed, 2);
    assert!(done2 < 5 && done2 >= done, "killed mid-run again, after {done2} generations");
    // SIGTERM: the generation under way finishes and is checkpointed, then exit 75.
    let mut child = mimic().args(["evolve", "--resume", k, "--quiet"]).stdin(Stdio::null()).spawn().unwrap();
    wait_for_rows(&mut child, &killed, 3);
    let term = Command::new("kill").args(["-TERM", &child.id().to_string()]).status().unwrap();
    assert!(term.success());
    let status = child.wait().unwrap();
    let done3 = generations_done(&killed);
    if status.code() == Some(75) {
        assert_eq!(history(&killed).len() - 1, done3 as usize, "a stopped run's history and checkpoint agree");
        assert!(done3 < 5);
    } else {
        assert!(status.success(), "SIGTERM: {status:?}");
        assert_eq!(done3, 5, "only a finished run may exit 0 after SIGTERM");
    }
    let out = run_ok(&["evolve", "--resume", k, "--threads", "1"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("done: 5 generations"));
    assert_same_run(&whole, &killed);

    // A 3-generation run extended to 5 is the 5-generation run (run.ron included).
    let ext = tmp.path().join("ext");
    evolve_new_with(&ext, 21, 3, 1, &["--config", c]);
    run_ok(&["evolve", "--resume", ext.to_str().unwrap(), "--generations", "5", "--quiet"]);
    assert_same_run(&whole, &ext);

    // Resuming a finished run changes nothing.
    let before: Vec<Vec<u8>> =
        [RUN_FILE, CHECKPOINT_FILE, BEST_FILE, HISTORY_FILE].iter().map(|f| bytes(&whole, f)).collect();
    run_ok(&["evolve", "--resume", whole.to_str().unwrap(), "--quiet"]);
    let after: Vec<Vec<u8>> =
        [RUN_FILE, CHECKPOINT_FILE, BEST_FILE, HISTORY_FILE].iter().map(|f| bytes(&whole, f)).collect();
    assert!(before == after, "a finished run was rewritten");
}

/// Spawns mimic, SIGKILLs it as soon as history.csv holds `rows` rows, and returns the
/// generations its checkpoint holds.
fn kill_after_rows(args: &[&str], dir: &Path, rows: usize) -> u32 {
    let mut child = mimic().args(args).arg("--quiet").stdin(Stdio::null()).stderr(Stdio::null()).spawn().unwrap();
    wait_for_rows(&mut child, dir, rows);
    child.kill().unwrap(); // SIGKILL on Unix
    child.wait().unwrap();
    generations_done(dir)
}

/// Waits until history.csv holds `rows` rows (the child must still be running).
fn wait_for_rows(child: &mut std::process::Child, dir: &Path, rows: usize) {
    let t0 = Instant::now();
    loop {
        let n = std::fs::read_to_string(dir.join(HISTORY_FILE)).map(|t| t.lines().count()).unwrap_or(0);
        if n > rows {
            return;
        }
        assert!(child.try_wait().unwrap().is_none(), "the run ended before history.csv had {rows} rows");
        assert!(t0.elapsed() < Duration::from_secs(120), "no progress after 120 s");
        std::thread::sleep(Duration::from_millis(2));
    }
}

fn genome_file(dir: &Path) -> std::path::PathBuf {
    // Mid-range genes: a controller that moves, so the trial is not trivial.
    let genes: Vec<String> = (0..69).map(|i| format!("{}", 0.3 + 0.4 * ((i * 37 % 69) as f64 / 68.0))).collect();
    let p = dir.join("g.ron");
    std::fs::write(&p, format!("(genes: [{}], note: \"test\")\n", genes.join(", "))).unwrap();
    p
}

/// Runs `mimic trial` and checks the CSV: the header, then for every step 0..=S one row
/// per robot in robot order, every row as wide as the header. Returns (rows, S, stderr).
fn trial_csv(dir: &Path, robots: usize, extra: &[&str]) -> (Vec<Vec<String>>, usize, String) {
    let g = genome_file(dir);
    let csv = dir.join(format!("t{robots}{}.csv", extra.join("")));
    let r = robots.to_string();
    let mut args = vec!["trial", "--genome", g.to_str().unwrap(), "--robots", &r, "--csv", csv.to_str().unwrap()];
    args.extend_from_slice(extra);
    let out = run_ok(&args);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert_eq!(header, StepRecord::csv_header());
    let width = header.split(',').count();
    assert_eq!(width, 7 + 11 + 16 + 2);
    let rows: Vec<Vec<String>> = lines.map(|l| l.split(',').map(String::from).collect()).collect();
    assert!(rows.iter().all(|r| r.len() == width));
    assert_eq!(rows.len() % robots, 0);
    let steps = rows.len() / robots - 1;
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row[0], (k / robots).to_string(), "step column");
        assert_eq!(row[1], (k % robots).to_string(), "robot column");
        assert!(row[2..].iter().all(|v| v.parse::<f64>().is_ok_and(f64::is_finite)), "{row:?}");
    }
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains(&format!(": {steps} steps, ended")), "stderr {err:?} vs {steps} steps");
    (rows, steps, err)
}

#[test]
fn trial_writes_one_row_per_step_per_robot() {
    let tmp = tempfile::tempdir().unwrap();
    for robots in 1..=3 {
        let (rows, steps, _) = trial_csv(tmp.path(), robots, &[]);
        assert!((1..=600).contains(&steps));
        assert!(rows.iter().all(|r| r[6] == "0"), "no tone in a phototaxis trial");
        // Step 0 is the set-up: the robots start within 1 cm of each other.
        if robots > 1 {
            let (x0, y0): (f64, f64) = (rows[0][2].parse().unwrap(), rows[0][3].parse().unwrap());
            let (x1, y1): (f64, f64) = (rows[1][2].parse().unwrap(), rows[1][3].parse().unwrap());
            let gap = ((x1 - x0).powi(2) + (y1 - y0).powi(2)).sqrt() - 7.0;
            assert!((0.0..1.0).contains(&gap), "{gap}");
        }
    }
    // A tone trial: the tone column (and the SS input) is 1 for 30..=40 steps at its end.
    for robots in [1, 3] {
        let (rows, steps, err) = trial_csv(tmp.path(), robots, &["--tone"]);
        assert!(err.contains("ToneEnded"), "{err}");
        let toned: Vec<usize> =
            rows.iter().step_by(robots).filter(|r| r[6] == "1").map(|r| r[0].parse().unwrap()).collect();
        assert!((30..=40).contains(&toned.len()), "{} tone steps", toned.len());
        assert_eq!(*toned.last().unwrap(), steps, "the trial ends with the tone");
        assert!(toned.windows(2).all(|w| w[1] == w[0] + 1), "one contiguous tone");
        let ss = 7 + 10;
        assert!(rows.iter().all(|r| r[ss].parse::<f64>().unwrap() == r[6].parse::<f64>().unwrap()));
    }
    // Same flags, same file.
    let a = std::fs::read(tmp.path().join("t2.csv")).unwrap();
    trial_csv(tmp.path(), 2, &[]);
    assert!(a == std::fs::read(tmp.path().join("t2.csv")).unwrap());
}

#[test]
fn bench_json_prints_one_object_with_the_five_keys() {
    let out = run_ok(&[
        "bench",
        "--json",
        "--seconds",
        "0.05",
        "--reps",
        "1",
        "--generation-reps",
        "1",
        "--battery-reps",
        "4",
    ]);
    let stdout = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 1, "{stdout:?}");
    let obj = lines[0].trim();
    assert!(obj.starts_with('{') && obj.ends_with('}'), "{obj}");
    let mut keys = vec![];
    for kv in obj[1..obj.len() - 1].split(',') {
        let (k, v) = kv.split_once(':').unwrap_or_else(|| panic!("{kv}"));
        let k = k.trim();
        assert!(k.starts_with('"') && k.ends_with('"'), "{k}");
        let k = k.trim_matches('"').to_string();
        if k == "kernel" {
            assert_eq!(v.trim(), "\"batched-f32\"", "the default kernel");
        } else {
            let v: f64 = v.trim().parse().unwrap_or_else(|_| panic!("not a number: {v}"));
            assert!(v.is_finite() && v > 0.0, "{k} = {v}");
        }
        keys.push(k);
    }
    // The five keys of earlier versions first, then the real workload and the kernel.
    let want = [
        "w1_ns_per_robot_step_1",
        "w1_ns_per_robot_step_2",
        "w1_ns_per_robot_step_3",
        "generation_s_threads_1",
        "generation_s_threads_2",
        "generation_evolved_s_threads_1",
        "generation_evolved_s_threads_2",
        "eval_seed0_s_threads_1",
        "eval_seed0_ns_per_robot_step",
        "eval_seed0_lane_occupancy",
        "phase2_generation_s_threads_1",
        "phase2_generation_s_threads_2",
        "phase2_evals_100_s_threads_2",
        "phase2_lane_occupancy",
        "decision_s_threads_1",
        "decision_s_threads_2",
        "decision_ns_per_robot_step",
        "decision_lane_occupancy",
        "table2_control_s_threads_1",
        "table2_control_s_threads_2",
        "table2_control_ns_per_robot_step",
        "table2_control_lane_occupancy",
        "table1_s_threads_1",
        "table1_s_threads_2",
        "table1_ns_per_robot_step",
        "table1_lane_occupancy",
        "battery_reps",
        "replication_hours_estimate",
        "kernel",
    ];
    assert_eq!(keys, want);
}

/// `mimic` is `mimic tui`, flags included: `mimic --attach DIR` checks DIR as
/// `mimic tui --attach DIR` does (here before any terminal is touched).
#[test]
fn bare_mimic_takes_the_labs_flags() {
    let run = |args: &[&str]| {
        let o = mimic().args(args).stdin(Stdio::null()).output().unwrap();
        (o.status.code(), String::from_utf8(o.stderr).unwrap())
    };
    let bare = run(&["--attach", "/nonexistent-mimic-dir"]);
    assert_eq!(bare, run(&["tui", "--attach", "/nonexistent-mimic-dir"]));
    assert_eq!(bare.0, Some(2));
    assert!(bare.1.contains("/nonexistent-mimic-dir: not a run directory"), "{}", bare.1);
    let (code, err) = run(&["--ascii", "evolve"]);
    assert_eq!(code, Some(2), "{err}");
}

/// `--threads` is one flag: every command that takes it refuses the same bad values with
/// the same line, exit 2, before any work (nothing written to the `--out` given).
#[test]
fn threads_is_one_flag_with_one_message() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("out");
    let (o, g) = (out.to_str().unwrap(), concat!(env!("CARGO_MANIFEST_DIR"), "/saved/demo.ron"));
    let commands: [&[&str]; 6] = [
        &["evolve", "--phase", "1", "--out", o],
        &["replicate", "--out", o],
        &["eval", "--phase", "1", "--genome", g],
        &["post-eval", "individual", "--genome", g],
        &["post-eval", "social", "--genome", g],
        &["choose", "--run", o],
    ];
    for (value, line) in [
        ("0", "mimic: error: --threads must be in 1..=1024, not 0"),
        ("-1", "mimic: error: --threads must be in 1..=1024, not -1"),
        ("1025", "mimic: error: --threads must be in 1..=1024, not 1025"),
        ("two", "mimic: error: --threads must be a whole number in 1..=1024, not \"two\""),
    ] {
        for c in commands {
            let o = mimic().args(c).args(["--threads", value]).stdin(Stdio::null()).output().unwrap();
            let err = String::from_utf8(o.stderr).unwrap();
            assert_eq!((o.status.code(), err.trim_end()), (Some(2), line), "mimic {c:?} --threads {value}");
        }
    }
    assert!(!out.exists());
}
