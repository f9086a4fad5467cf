//! `mimic post-eval …` and phase-2 `mimic evolve` from the outside: CSV headers,
//! thread-independent output, and one clear line with exit code 2 for bad input.

mod common;

use common::output;
use std::path::Path;
use std::process::Output;

fn genome_file(dir: &Path, name: &str, genes: &[f64]) -> String {
    let p = dir.join(name);
    let list: Vec<String> = genes.iter().map(|g| g.to_string()).collect();
    std::fs::write(&p, format!("[{}]", list.join(","))).unwrap();
    p.display().to_string()
}

/// Exit code 2 and exactly one stderr line containing every `needle`.
fn bad(out: Output, needles: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "stderr: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    for n in needles {
        assert!(err.contains(n), "{n:?} not in {err}");
    }
}

#[test]
fn bad_input_gets_one_line_and_exit_2() {
    let t = tempfile::tempdir().unwrap();
    let good = genome_file(t.path(), "good.ron", &[0.5; 69]);
    let short = genome_file(t.path(), "short.ron", &[0.5; 68]);
    let mut over = vec![0.5; 69];
    over[7] = 1.5;
    let over = genome_file(t.path(), "over.ron", &over);
    bad(output(&["post-eval", "individual", "--genome", &short]), &["short.ron", "69"]);
    bad(output(&["post-eval", "social", "--genome", &over]), &["over.ron", "gene 7"]);
    bad(output(&["post-eval", "individual", "--genome", "/nonexistent/g.ron"]), &["/nonexistent/g.ron"]);
    for reps in ["0", "-5", "99999999999", "many"] {
        bad(output(&["post-eval", "individual", "--genome", &good, "--reps", reps]), &["--reps", reps]);
    }
    bad(output(&["post-eval", "social", "--genome", &good, "--reps", "0"]), &["--reps"]);
    bad(output(&["post-eval", "sweep", "--genome", &good, "--max-len", "0"]), &["--max-len"]);
    bad(output(&["post-eval", "sweep", "--genome", &good, "--max-len", "601"]), &["--max-len"]);
    bad(output(&["post-eval", "individual", "--genome", &good, "--threads", "0"]), &["--threads"]);
    // A phase-1 run directory is not a phase-2 run, and a phase-2 run seeds nothing.
    let p1 = t.path().join("p1").display().to_string();
    let out = output(&["evolve", "--phase", "1", "--seed", "1", "--generations", "1", "--out", &p1, "--quiet"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    bad(output(&["evolve", "--resume", &p1, "--phase", "2"]), &["--phase 2", "--resume", "phase-1"]);
    bad(output(&["evolve", "--resume", &p1, "--seed-genome", &good]), &["--seed-genome", "--resume"]);
    let p1_empty = t.path().join("p1e");
    std::fs::create_dir(&p1_empty).unwrap();
    std::fs::copy(t.path().join("p1/run.ron"), p1_empty.join("run.ron")).unwrap();
    let p1e = p1_empty.display().to_string();
    bad(
        output(&[
            "evolve",
            "--phase",
            "2",
            "--seed-genome",
            &p1e,
            "--seed",
            "1",
            "--generations",
            "1",
            "--out",
            &t.path().join("x").display().to_string(),
        ]),
        &["--seed-genome", "best.ron"],
    );
    let p2 = t.path().join("p2").display().to_string();
    let out = output(&[
        "evolve",
        "--phase",
        "2",
        "--seed-genome",
        &good,
        "--seed",
        "1",
        "--generations",
        "1",
        "--out",
        &p2,
        "--quiet",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let p3 = t.path().join("p3").display().to_string();
    bad(
        output(&["evolve", "--phase", "2", "--seed-genome", &p2, "--seed", "1", "--generations", "1", "--out", &p3]),
        &["phase-2 run"],
    );
}

#[test]
fn csv_headers_and_thread_independent_output() {
    let t = tempfile::tempdir().unwrap();
    let genes: Vec<f64> = (0..69).map(|i| ((i * 37 % 69) as f64) / 69.0).collect();
    let g = genome_file(t.path(), "g.ron", &genes);
    let csv = t.path().join("out.csv").display().to_string();
    let run = |args: &[&str], threads: &str| {
        let mut a = args.to_vec();
        a.extend_from_slice(&["--genome", &g, "--reps", "2", "--threads", threads, "--csv", &csv, "--quiet"]);
        let out = output(&a);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        (String::from_utf8(out.stdout).unwrap(), std::fs::read_to_string(&csv).unwrap())
    };
    let cases: [(&[&str], &str); 3] = [
        (&["post-eval", "individual"], "condition,S,E1,E2,S_lo,S_hi,E1_lo,E1_hi,E2_lo,E2_hi\n"),
        (
            &["post-eval", "social", "--behaviour", "anti", "--control"],
            "behaviour,condition,S,E3,E4,E5,S_control,S_still,S_lo,",
        ),
        (
            &["post-eval", "sweep", "--max-len", "3", "--behaviour", "photo"],
            "behaviour,condition,L,S,forward,backward,S_lo,S_hi\n",
        ),
    ];
    for (args, header) in cases {
        let one = run(args, "1");
        assert!(one.1.starts_with(header), "{}", one.1);
        assert_eq!(one, run(args, "2"), "{args:?}");
    }
}

/// `post-eval social --per-rep FILE` prints and writes the same table as without it, and
/// its rows name the repetitions behind the table's classes: for the shipped seed-2026
/// agent 0, phototaxis FL repetitions 7 and 35 of seed 2027 are E3 (docs/replication.md).
#[test]
fn per_rep_keeps_the_table_and_names_the_e3_repetitions() {
    let t = tempfile::tempdir().unwrap();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("saved/replications/seed-2026");
    let (g, c) = (dir.join("batteries/agent-0.ron"), dir.join("config-2.ron"));
    let (g, c) = (g.display().to_string(), c.display().to_string());
    let csv = t.path().join("t2.csv").display().to_string();
    let reps = t.path().join("reps.csv").display().to_string();
    let base = [
        "post-eval",
        "social",
        "--genome",
        &g,
        "--config",
        &c,
        "--reps",
        "40",
        "--seed",
        "2027",
        "--behaviour",
        "photo",
        "--threads",
        "2",
        "--csv",
        &csv,
        "--quiet",
    ];
    let run = |extra: &[&str]| {
        let out = output(&[&base[..], extra].concat());
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        (String::from_utf8(out.stdout).unwrap(), std::fs::read_to_string(&csv).unwrap())
    };
    let plain = run(&[]);
    assert_eq!(run(&["--per-rep", &reps]), plain);
    let rows = std::fs::read_to_string(&reps).unwrap();
    let lines: Vec<&str> = rows.lines().collect();
    assert_eq!(lines[0], "behaviour,condition,rep,trained,demonstrator_reached_goal,end_distance,S,E3,E4,E5,class");
    assert_eq!(lines.len(), 1 + 4 * 40);
    let e3: Vec<&str> =
        lines.iter().filter(|l| l.starts_with("photo,FL,") && l.ends_with(",0,8,0,0,E3")).copied().collect();
    assert_eq!(e3.len(), 2, "{e3:?}");
    assert!(e3[0].starts_with("photo,FL,7,1,1,") && e3[1].starts_with("photo,FL,35,1,1,"), "{e3:?}");
    let chunked = output(&[&base[..12], &["--chunk", "0/2", "--out-partial", &csv, "--per-rep", &reps]].concat());
    bad(chunked, &["--per-rep", "--chunk"]);
}
