//! Bad input through the real binary (issue #2): a missing, unreadable or corrupt
//! genome/checkpoint/config, a run directory written by another version or with other
//! settings, wrong or contradictory flags → exit code 2, ONE line on stderr naming the
//! file or flag and what is wrong, and nothing overwritten.

mod common;

use common::{files, mimic};
use std::path::Path;
use std::process::Stdio;

/// Runs mimic in `cwd` and checks: exit code 2, one stderr line starting `mimic: error: `
/// that contains every string of `names`, nothing written to stdout, and no file under
/// `cwd` created, changed or removed.
fn refused(cwd: &Path, args: &[&str], names: &[&str]) -> String {
    let before = files(cwd);
    let out = mimic().args(args).current_dir(cwd).stdin(Stdio::null()).output().unwrap();
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "mimic {args:?}: {err}");
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 1, "mimic {args:?}: one line wanted, got {err:?}");
    assert!(lines[0].starts_with("mimic: error: "), "{err}");
    for n in names {
        assert!(lines[0].contains(n), "mimic {args:?}: {err:?} does not name {n:?}");
    }
    assert!(out.stdout.is_empty(), "mimic {args:?} printed {:?}", String::from_utf8_lossy(&out.stdout));
    let after = files(cwd);
    let changed: Vec<_> = before.keys().chain(after.keys()).filter(|k| before.get(*k) != after.get(*k)).collect();
    assert!(changed.is_empty(), "mimic {args:?} touched {changed:?}");
    lines[0].to_string()
}

fn genes(n: usize, v: f64) -> String {
    let g: Vec<String> = (0..n).map(|_| format!("{v}")).collect();
    format!("(genes: [{}])\n", g.join(", "))
}

/// A temp dir holding a good genome `good.ron`, a CSV that must survive (`keep.csv`), and
/// a finished 1-generation run `run/` (population 4, so it takes milliseconds).
fn fixture() -> tempfile::TempDir {
    let tmp = tempfile::tempdir().unwrap();
    let p = tmp.path();
    std::fs::write(p.join("good.ron"), genes(69, 0.5)).unwrap();
    std::fs::write(p.join("keep.csv"), "keep me\n").unwrap();
    std::fs::write(p.join("small.ron"), "(population: 4, elite: 1)\n").unwrap();
    let out = mimic()
        .args(["evolve", "--phase", "1", "--seed", "5", "--generations", "1", "--out", "run", "--config", "small.ron"])
        .args(["--threads", "1", "--quiet"])
        .current_dir(p)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    tmp
}

fn edit(path: &Path, from: &str, to: &str) {
    let t = std::fs::read_to_string(path).unwrap();
    assert!(t.contains(from), "{} has no {from:?}", path.display());
    std::fs::write(path, t.replacen(from, to, 1)).unwrap();
}

// ---- genome files -------------------------------------------------------------------

#[test]
fn missing_genome() {
    let t = fixture();
    refused(t.path(), &["trial", "--genome", "nope.ron", "--csv", "keep.csv"], &["nope.ron", "no such"]);
}

#[test]
fn genome_with_68_genes() {
    let t = fixture();
    std::fs::write(t.path().join("g68.ron"), genes(68, 0.5)).unwrap();
    refused(t.path(), &["trial", "--genome", "g68.ron", "--csv", "keep.csv"], &["g68.ron", "69", "68"]);
    // A bare list is a genome file too, and checked the same way.
    std::fs::write(t.path().join("list.ron"), format!("[{}]", vec!["0.5"; 70].join(","))).unwrap();
    refused(t.path(), &["trial", "--genome", "list.ron", "--csv", "keep.csv"], &["list.ron", "70"]);
}

#[test]
fn gene_outside_0_1() {
    let t = fixture();
    let mut g: Vec<String> = vec!["0.5".into(); 69];
    g[7] = "1.5".into();
    std::fs::write(t.path().join("g15.ron"), format!("(genes: [{}])", g.join(", "))).unwrap();
    refused(t.path(), &["trial", "--genome", "g15.ron", "--csv", "keep.csv"], &["g15.ron", "gene 7", "1.5"]);
    g[7] = "-0.1".into();
    std::fs::write(t.path().join("gneg.ron"), format!("(genes: [{}])", g.join(", "))).unwrap();
    refused(t.path(), &["trial", "--genome", "gneg.ron", "--csv", "keep.csv"], &["gneg.ron", "gene 7"]);
}

#[test]
fn corrupt_genome() {
    let t = fixture();
    std::fs::write(t.path().join("bad.ron"), "(genes: [0.5, 0.5,").unwrap();
    refused(t.path(), &["trial", "--genome", "bad.ron", "--csv", "keep.csv"], &["bad.ron", "not a valid genome"]);
    std::fs::write(t.path().join("empty.ron"), "").unwrap();
    refused(t.path(), &["trial", "--genome", "empty.ron", "--csv", "keep.csv"], &["empty.ron"]);
    // One rule for unknown fields, as in configs: a misspelt field is refused by name,
    // for every command that reads a genome.
    let list = format!("[{}]", vec!["0.5"; 69].join(", "));
    std::fs::write(t.path().join("typo.ron"), format!("(genes: {list}, fitnes: 0.9)")).unwrap();
    for args in [
        vec!["trial", "--genome", "typo.ron", "--csv", "keep.csv"],
        vec!["post-eval", "individual", "--genome", "typo.ron", "--reps", "1"],
        vec![
            "evolve",
            "--phase",
            "2",
            "--seed",
            "3",
            "--seed-genome",
            "typo.ron",
            "--generations",
            "1",
            "--out",
            "typo-run",
        ],
    ] {
        refused(t.path(), &args, &["typo.ron", "fitnes"]);
    }
    std::fs::write(t.path().join("ok.ron"), format!("(genes: {list}, fitness: Some(0.9))")).unwrap();
    let o = mimic().args(["trial", "--genome", "ok.ron", "--csv", "ok.csv"]).current_dir(t.path()).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn unreadable_genome() {
    use std::os::unix::fs::PermissionsExt;
    let t = fixture();
    let p = t.path().join("locked.ron");
    std::fs::write(&p, genes(69, 0.5)).unwrap();
    std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o000)).unwrap();
    if std::fs::read(&p).is_ok() {
        eprintln!("skipped unreadable_genome: this user (root?) can read a mode-000 file");
        return;
    }
    refused(t.path(), &["trial", "--genome", "locked.ron", "--csv", "keep.csv"], &["locked.ron", "cannot read"]);
    std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o600)).unwrap();
}

// ---- run directories ----------------------------------------------------------------

#[test]
fn resume_without_run_ron() {
    let t = fixture();
    std::fs::create_dir(t.path().join("empty")).unwrap();
    refused(t.path(), &["evolve", "--resume", "empty"], &["empty", "run.ron"]);
    refused(t.path(), &["evolve", "--resume", "nowhere"], &["nowhere", "run.ron"]);
}

#[test]
fn corrupt_checkpoint() {
    let t = fixture();
    std::fs::write(t.path().join("run/checkpoint.ron"), "(format: 1, phase: 1, seed:").unwrap();
    refused(t.path(), &["evolve", "--resume", "run"], &["checkpoint.ron", "not a valid checkpoint"]);
    // With a new total, run.ron must not be rewritten either.
    refused(t.path(), &["evolve", "--resume", "run", "--generations", "4"], &["checkpoint.ron"]);
    std::fs::remove_file(t.path().join("run/checkpoint.ron")).unwrap();
    refused(t.path(), &["evolve", "--resume", "run", "--generations", "4"], &["checkpoint.ron", "no such"]);
}

#[test]
fn corrupt_history() {
    let t = fixture();
    std::fs::write(t.path().join("run/history.csv"), "generation,best,mean,worst,seconds\n0,0.1,zz,0,1\n").unwrap();
    refused(t.path(), &["evolve", "--resume", "run", "--generations", "3"], &["history.csv", "line 2"]);
}

/// history.csv is the record of a run: resume checks it against the checkpoint (one
/// row per generation 0..g, in order, whole generation numbers, finite values) and
/// refuses anything else, naming the file (and the line), with no byte changed.
#[test]
fn history_that_disagrees_with_the_checkpoint() {
    let t = tempfile::tempdir().unwrap();
    let p = t.path();
    std::fs::write(p.join("small.ron"), "(population: 4, elite: 1)\n").unwrap();
    let out = mimic()
        .args(["evolve", "--phase", "1", "--seed", "5", "--generations", "3", "--out", "run", "--config", "small.ron"])
        .args(["--threads", "1", "--quiet"])
        .current_dir(p)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let h = p.join("run/history.csv");
    let good = std::fs::read_to_string(&h).unwrap();
    let rows: Vec<&str> = good.lines().collect();
    assert_eq!(rows.len(), 4, "{good}");
    let with = |f: &dyn Fn(&mut Vec<String>)| {
        let mut v: Vec<String> = rows.iter().map(|s| s.to_string()).collect();
        f(&mut v);
        v.join("\n") + "\n"
    };
    let cases: Vec<(&str, Vec<u8>, Vec<&str>)> = vec![
        ("NaN", with(&|v| v[2] = "1,NaN,0.2,0.1,0.5".into()).into_bytes(), vec!["line 3", "best NaN"]),
        ("inf seconds", with(&|v| v[3] = "2,0.3,0.2,0.1,inf".into()).into_bytes(), vec!["line 4", "seconds"]),
        ("generation -5", with(&|v| v[2] = v[2].replacen('1', "-5", 1)).into_bytes(), vec!["line 3", "\"-5\""]),
        ("generation 1.7", with(&|v| v[2] = v[2].replacen('1', "1.7", 1)).into_bytes(), vec!["line 3", "\"1.7\""]),
        (
            "duplicated",
            with(&|v| v.insert(2, v[1].clone())).into_bytes(),
            vec!["line 3", "generation 0 where generation 1"],
        ),
        ("deleted", with(&|v| drop(v.remove(2))).into_bytes(), vec!["line 3", "generation 2 where generation 1"]),
        ("header only", with(&|v| v.truncate(1)).into_bytes(), vec!["0 generations recorded", "generation 3"]),
        ("one row short", with(&|v| v.truncate(3)).into_bytes(), vec!["2 generations recorded", "generation 3"]),
        ("empty", vec![], vec!["0 generations recorded"]),
        ("wrong header", with(&|v| v[0] = "gen,b,m,w,s".into()).into_bytes(), vec!["line 1", "header"]),
        ("binary", vec![0xff], vec!["line 1", "not text"]),
    ];
    for (name, bytes, names) in cases {
        std::fs::write(&h, &bytes).unwrap();
        let mut want = vec!["history.csv"];
        want.extend(names);
        let line = refused(p, &["evolve", "--resume", "run", "--generations", "5"], &want);
        eprintln!("{name}: {line}");
    }
    std::fs::remove_file(&h).unwrap();
    refused(p, &["evolve", "--resume", "run", "--generations", "5"], &["history.csv", "0 generations recorded"]);
    std::fs::create_dir(&h).unwrap();
    refused(p, &["evolve", "--resume", "run", "--generations", "5"], &["history.csv", "cannot read"]);
    std::fs::remove_dir(&h).unwrap();
    // A row past the checkpoint (a crash between the two writes) is evaluated again.
    let extra = good.clone() + "3,0.5,0.4,0.3,0.010\n";
    std::fs::write(&h, extra).unwrap();
    let out =
        mimic().args(["evolve", "--resume", "run", "--generations", "4", "--quiet"]).current_dir(p).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let after = std::fs::read_to_string(&h).unwrap();
    assert_eq!(after.lines().count(), 5);
    assert!(after.starts_with(&good), "the recorded rows are kept as they were");
    assert!(!after.contains("3,0.5,0.4,0.3,0.010"), "the uncheckpointed row is replaced by its re-evaluation");
}

#[test]
fn run_written_by_an_older_version() {
    let t = fixture();
    edit(&t.path().join("run/run.ron"), "format: 1", "format: 0");
    edit(&t.path().join("run/run.ron"), "mimic_version: \"0.1.0\"", "mimic_version: \"0.0.7\"");
    let msg =
        refused(t.path(), &["evolve", "--resume", "run", "--generations", "3"], &["run.ron", "format 0", "0.0.7"]);
    assert!(msg.contains(env!("CARGO_PKG_VERSION")), "{msg}");
}

/// A checkpoint or run.ron edited after mimic wrote them is named, file and field, not
/// blamed on another build: a gene, a fitness, a setting.
#[test]
fn edited_checkpoint_or_run_ron_names_the_file_and_field() {
    let t = fixture();
    let cp = t.path().join("run/checkpoint.ron");
    let text = std::fs::read_to_string(&cp).unwrap();
    let c: mimic::evolve::store::Checkpoint = ron::from_str(&text).unwrap();
    let gene = format!("{:?}", c.population[3].genes()[5]);
    let fit = format!("{:?}", c.last_fitness[2]);
    let pos = text.find("last_fitness").unwrap();
    let cases = [
        ("a gene", text.replacen(&gene, "0.123", 1), "checkpoint.ron: the population was edited"),
        (
            "a fitness",
            format!("{}{}", &text[..pos], text[pos..].replacen(&fit, "0.5", 1)),
            "checkpoint.ron: last_fitness was edited",
        ),
    ];
    for (what, edited, want) in cases {
        assert_ne!(edited, text, "{what}: the edit did nothing");
        std::fs::write(&cp, &edited).unwrap();
        let msg = refused(t.path(), &["evolve", "--resume", "run", "--generations", "3"], &[want]);
        assert!(!msg.contains("another build"), "{what}: {msg}");
    }
    std::fs::write(&cp, &text).unwrap();
    let run = t.path().join("run/run.ron");
    let info = std::fs::read_to_string(&run).unwrap();
    let c_max = info.lines().find(|l| l.trim_start().starts_with("c_max:")).unwrap().trim().to_string();
    edit(&run, &c_max, "c_max: 7.5,");
    refused(
        t.path(),
        &["evolve", "--resume", "run", "--generations", "3"],
        &["run.ron: settings changed", "c_max=7.5", "(was c_max="],
    );
    std::fs::write(&run, &info).unwrap();
    let out = mimic()
        .args(["evolve", "--resume", "run", "--generations", "3", "--quiet"])
        .current_dir(t.path())
        .output()
        .unwrap();
    assert!(out.status.success(), "put back, it resumes: {}", String::from_utf8_lossy(&out.stderr));
}

/// A build (or libm) that gives the run's last best genome another fitness than the run
/// recorded would mix two models in one run: refused, unless the user says go on.
#[test]
fn resume_with_a_build_that_evaluates_differently() {
    let t = fixture();
    let cp = t.path().join("run/checkpoint.ron");
    let mut c: mimic::evolve::store::Checkpoint = ron::from_str(&std::fs::read_to_string(&cp).unwrap()).unwrap();
    let best = mimic::evolve::ga::ranking(&c.last_fitness)[0];
    let recorded = c.last_fitness[best];
    // The same run as another build would have written it: its fitness one ulp off, and
    // sealed by that build (so it is not an edited file).
    let off = f64::from_bits(recorded.to_bits() + 1);
    c.last_fitness[best] = off;
    let config = c.seal.clone().expect("a checkpoint of this mimic is sealed").config;
    c.seal(&config);
    std::fs::write(&cp, ron::ser::to_string_pretty(&c, Default::default()).unwrap()).unwrap();
    let msg = refused(
        t.path(),
        &["evolve", "--resume", "run", "--generations", "2"],
        &["run", "evaluates", "MIMIC_ALLOW_OTHER_BITS=1"],
    );
    assert!(msg.contains(&format!("{recorded:?}")) && msg.contains(&format!("{off:?}")), "{msg}");
    let out = mimic()
        .args(["evolve", "--resume", "run", "--generations", "2", "--quiet"])
        .env("MIMIC_ALLOW_OTHER_BITS", "1")
        .current_dir(t.path())
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // Untouched, the run resumes as always.
    let u = fixture();
    let out = mimic()
        .args(["evolve", "--resume", "run", "--generations", "2", "--quiet"])
        .current_dir(u.path())
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn run_ron_corrupt_or_with_an_unknown_setting() {
    let t = fixture();
    edit(&t.path().join("run/run.ron"), "population: 4", "populaton: 4");
    refused(t.path(), &["evolve", "--resume", "run"], &["run.ron", "populaton"]);
    std::fs::write(t.path().join("run/run.ron"), "(format: 1, phase: ").unwrap();
    refused(t.path(), &["evolve", "--resume", "run"], &["run.ron"]);
}

#[test]
fn checkpoint_population_disagrees_with_run_ron() {
    let t = fixture();
    edit(&t.path().join("run/run.ron"), "population: 4", "population: 6");
    refused(t.path(), &["evolve", "--resume", "run", "--generations", "2"], &["checkpoint.ron", "4", "6"]);
}

#[test]
fn checkpoint_of_another_run() {
    let t = fixture();
    edit(&t.path().join("run/run.ron"), "seed: 5", "seed: 6");
    refused(t.path(), &["evolve", "--resume", "run", "--generations", "2"], &["checkpoint.ron", "another run"]);
}

#[test]
fn out_on_a_directory_that_holds_a_run() {
    let t = fixture();
    refused(
        t.path(),
        &["evolve", "--phase", "1", "--seed", "9", "--generations", "2", "--out", "run"],
        &["run", "already holds a run", "--resume"],
    );
}

#[test]
fn resume_generations_below_those_done() {
    let t = fixture();
    refused(t.path(), &["evolve", "--resume", "run", "--generations", "0"], &["--generations 0", "1 generations"]);
}

// ---- flags --------------------------------------------------------------------------

#[test]
fn contradictory_flags() {
    let t = fixture();
    refused(t.path(), &["evolve", "--resume", "run", "--seed", "3"], &["--resume", "--seed"]);
    // --phase with --resume is allowed when it agrees with the run (scripts pass it).
    refused(t.path(), &["evolve", "--resume", "run", "--phase", "2"], &["--phase 2", "phase-1 run"]);
    refused(t.path(), &["evolve", "--resume", "run", "--seed-genome", "good.ron"], &["--seed-genome"]);
    refused(t.path(), &["evolve", "--resume", "run", "--config", "small.ron"], &["--resume", "--config"]);
    refused(
        t.path(),
        &["trial", "--genome", "good.ron", "--csv", "keep.csv", "--tone", "--behaviour", "anti"],
        &["--tone", "--behaviour"],
    );
}

#[test]
fn wrong_flag_values() {
    let t = fixture();
    let new = ["evolve", "--phase", "1", "--seed", "1", "--generations", "1", "--out", "new"];
    refused(t.path(), &[&new[..], &["--threads", "0"]].concat(), &["--threads", "0"]);
    refused(t.path(), &["evolve", "--resume", "run", "--generations", "3", "--threads", "0"], &["--threads"]);
    refused(t.path(), &["evolve", "--phase", "3", "--seed", "1", "--generations", "1", "--out", "new"], &["--phase"]);
    refused(t.path(), &["evolve", "--phase", "1", "--seed", "x", "--generations", "1", "--out", "new"], &["--seed"]);
    refused(t.path(), &["evolve", "--phase", "1", "--seed", "1", "--out", "new"], &["--generations"]);
    refused(t.path(), &["evolve", "--sed", "1"], &["--sed", "--seed"]);
    refused(t.path(), &["trial", "--genome", "good.ron", "--csv", "keep.csv", "--robots", "4"], &["--robots", "4"]);
    refused(t.path(), &["trial", "--genome", "good.ron", "--csv", "keep.csv", "--robots", "0"], &["--robots"]);
    refused(t.path(), &["trial", "--genome", "good.ron", "--csv", "keep.csv", "--behaviour", "up"], &["--behaviour"]);
    refused(t.path(), &["trial", "--genome", "good.ron"], &["--csv"]);
    refused(t.path(), &["nonsense"], &["nonsense", "mimic --help"]);
    // A benchmark that would never end (it used to run forever).
    refused(t.path(), &["bench", "--seconds", "inf"], &["--seconds", "inf"]);
    refused(t.path(), &["bench", "--seconds", "0"], &["--seconds"]);
    refused(t.path(), &["evolve", "--bogus"], &["--bogus", "mimic evolve --help"]);
    refused(t.path(), &["post-eval", "individual"], &["--genome", "mimic post-eval individual --help"]);
    // An --out that is a file, a --csv that is a directory (no temp file may be left).
    refused(
        t.path(),
        &["evolve", "--phase", "1", "--seed", "1", "--generations", "1", "--out", "good.ron"],
        &["--out good.ron", "is a file"],
    );
    refused(t.path(), &["trial", "--genome", "good.ron", "--csv", "run"], &["--csv run", "directory"]);
}

/// A key map the lab cannot use (issue #16): refused before the terminal is taken
/// over, with one line naming the file and the fault, from `--keys` or the config dir.
#[test]
fn bad_key_maps() {
    let t = tempfile::tempdir().unwrap();
    let p = t.path();
    for (i, (text, says)) in [
        (r#"(bindings: { "play": ["p"] "#, "line 1"),
        (r#"(bindings: { "plya": ["p"] })"#, "no action named \"plya\""),
        (r#"(bindings: { "play": ["ctrl-"] })"#, "\"play\": \"ctrl-\""),
        (r#"(bindings: { "play": ["spcae"] })"#, "\"spcae\" is not a key"),
        (r#"(bindings: { "help": ["q"] })"#, "q is bound to both \"quit\" and \"help\""),
    ]
    .into_iter()
    .enumerate()
    {
        let f = format!("keys{i}.ron");
        std::fs::write(p.join(&f), text).unwrap();
        refused(p, &["--keys", &f], &[&f, says]);
        refused(p, &["tui", "--keys", &f], &[&f, says]);
    }
    refused(p, &["--keys", "absent.ron"], &["absent.ron", "no such"]);
    // keys.ron in the config dir, without --keys.
    let cfg = p.join("cfg");
    std::fs::create_dir_all(cfg.join("mimic")).unwrap();
    std::fs::write(cfg.join("mimic/keys.ron"), r#"(bindings: { "quit": ["bogus"] })"#).unwrap();
    let out = mimic().env("XDG_CONFIG_HOME", &cfg).current_dir(p).stdin(Stdio::null()).output().unwrap();
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("cfg/mimic/keys.ron: \"quit\": \"bogus\" is not a key"), "{err}");
}

#[test]
fn bad_config_files() {
    let t = fixture();
    let p = t.path();
    fn new(cfg: &str) -> Vec<&str> {
        vec!["evolve", "--phase", "1", "--seed", "1", "--generations", "1", "--out", "new", "--config", cfg]
    }
    std::fs::write(p.join("pop1.ron"), "(population: 1)").unwrap();
    refused(p, &new("pop1.ron"), &["pop1.ron", "population"]);
    std::fs::write(p.join("typo.ron"), "(populaton: 10)").unwrap();
    refused(p, &new("typo.ron"), &["typo.ron", "populaton"]);
    std::fs::write(p.join("type.ron"), "(population: \"many\")").unwrap();
    refused(p, &new("type.ron"), &["type.ron"]);
    std::fs::write(p.join("prob.ron"), "(mutation_prob: 1.5)").unwrap();
    refused(p, &new("prob.ron"), &["prob.ron", "mutation_prob", "[0, 1]"]);
    refused(p, &new("absent.ron"), &["absent.ron", "no such"]);
    // Every number has a range, named in the message; NaN and inf fail it; sums that
    // would overflow do not pass.
    for (i, (text, name)) in [
        ("(dt: inf)", "dt"),
        ("(mutation_sigma: NaN)", "mutation_sigma"),
        ("(gate: MeanScore(NaN))", "gate"),
        ("(ir_noise: -0.1)", "ir_noise"),
        ("(al_range_cm: -1.0)", "al_range_cm"),
        ("(c_max: -2.0)", "c_max"),
        ("(follow_cm: -5.0)", "follow_cm"),
        ("(al_half_field_deg: -30.0)", "al_half_field_deg"),
        ("(population: 1000000000000)", "population"),
        ("(population: 18446744073709551615)", "population"),
        ("(tone_latest_onset: 4294967295)", "tone_latest_onset"),
        ("(demo_gap_min_cm: -1.0)", "demo_gap_min_cm"),
    ]
    .into_iter()
    .enumerate()
    {
        let f = format!("range{i}.ron");
        std::fs::write(p.join(&f), text).unwrap();
        refused(p, &new(&f), &[&f, name]);
    }
}

#[test]
fn help_and_version_still_print_in_full() {
    let out = mimic().args(["evolve", "--help"]).output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).contains("--resume"));
    let out = mimic().arg("--version").output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).contains(env!("CARGO_PKG_VERSION")));
}

/// An output that is a file, and an empty run: refused before anything runs or is written.
#[test]
fn outputs_that_are_files_and_empty_runs() {
    let t = fixture();
    let p = t.path();
    refused(p, &["replicate", "--out", "keep.csv"], &["--out keep.csv", "is a file"]);
    refused(p, &["slurm", "replicate", "--out", "keep.csv", "--partition", "p"], &["keep.csv", "is a file"]);
    // --publish: a target that is a file, or nothing to publish, refused before the plan
    // (replicate.ron) is written — into a run directory, or a fresh --out.
    refused(p, &["replicate", "--out", "run", "--publish", "keep.csv"], &["--publish keep.csv", "not a directory"]);
    refused(p, &["replicate", "--out", "fresh", "--publish", "pub"], &["--publish pub", "fresh", "no replication"]);
    assert!(!p.join("fresh").exists() && !p.join("pub").exists());
    refused(
        p,
        &["evolve", "--phase", "1", "--seed", "1", "--generations", "0", "--out", "empty"],
        &["--generations", "at least 1"],
    );
}

/// `mimic evolve` of a short phase-1 run under small.ron (in the current directory) into
/// `out`: the run the fault-injection tests strike.
fn small_run(seed: &str, generations: &str, out: &str) -> Vec<String> {
    ["evolve", "--phase", "1", "--seed", seed, "--generations", generations, "--config", "small.ron", "--quiet"]
        .iter()
        .map(|s| s.to_string())
        .chain(["--threads".into(), "1".into(), "--out".into(), out.into()])
        .collect()
}

/// What must come out the same of an interrupted run and an uninterrupted one: the
/// checkpoint, the best genome and the history without its seconds column.
fn run_bits(dir: &Path) -> (Vec<u8>, Vec<u8>, Vec<String>) {
    let h = std::fs::read_to_string(dir.join("history.csv")).unwrap();
    let fit: Vec<String> = h.lines().map(|l| l.rsplit_once(',').unwrap().0.to_string()).collect();
    (std::fs::read(dir.join("checkpoint.ron")).unwrap(), std::fs::read(dir.join("best.ron")).unwrap(), fit)
}

/// A SIGKILL at each rename of a new run (strace's fault injection) never leaves a
/// directory that can get stuck: killed before run.ron is in place, the same command
/// starts the run again; killed later, `--resume` finishes it. Either way the run ends on
/// the bits of an uninterrupted one. A directory with a real run's files but no run.ron
/// is refused, naming them.
#[test]
fn kill_at_each_rename_of_run_creation() {
    if std::process::Command::new("strace").arg("-V").output().is_err() {
        eprintln!("note: strace is not installed; the kill-at-each-rename case is not run (.ci/run installs it)");
        return;
    }
    let t = tempfile::tempdir().unwrap();
    let p = t.path();
    std::fs::write(p.join("small.ron"), "(population: 4, elite: 1)\n").unwrap();
    let args = |out: &str| small_run("5", "2", out);
    let ok = |a: &[String]| {
        let o = mimic().args(a).current_dir(p).output().unwrap();
        assert!(o.status.success(), "{a:?}: {}", String::from_utf8_lossy(&o.stderr));
    };
    ok(&args("whole"));
    let result = |d: &str| run_bits(&p.join(d));
    let want = result("whole");
    for k in 1..=5 {
        let d = format!("k{k}");
        let o = std::process::Command::new("strace")
            .args(["-f", "-o", "/dev/null", "-e", "trace=rename,renameat,renameat2"])
            .arg("-e")
            .arg(format!("inject=rename,renameat,renameat2:signal=KILL:when={k}"))
            .arg(env!("CARGO_BIN_EXE_mimic"))
            .args(args(&d))
            .current_dir(p)
            .output()
            .unwrap();
        assert!(!o.status.success(), "kill at rename {k} did not happen");
        if p.join(&d).join("run.ron").exists() {
            let o = mimic().args(["evolve", "--resume", &d, "--quiet"]).current_dir(p).output().unwrap();
            assert!(o.status.success(), "rename {k}: resume: {}", String::from_utf8_lossy(&o.stderr));
        } else {
            ok(&args(&d));
        }
        assert!(result(&d) == want, "killed at rename {k}, then finished: not the uninterrupted run's bits");
    }
    // A real run's files without its run.ron: refused, naming them, nothing touched.
    std::fs::remove_file(p.join("whole/run.ron")).unwrap();
    let a = args("whole");
    let a: Vec<&str> = a.iter().map(|s| s.as_str()).collect();
    refused(p, &a, &["whole", "checkpoint.ron", "no run.ron"]);
}

/// A full disk at each fsync and at each rename of a short run (strace's fault injection,
/// ENOSPC): the run stops with one line naming the run's own file (never the temp file),
/// saying there is no space and how to go on; once there is room, `--resume` (or, if it
/// stopped before its run.ron was in place, the same command) ends on the bits of an
/// uninterrupted run. Every call is struck in turn until a run no longer meets one.
#[test]
fn disk_full_at_each_fsync_and_rename() {
    if std::process::Command::new("strace").arg("-V").output().is_err() {
        eprintln!("note: strace is not installed; the disk-full cases are not run (.ci/run installs it)");
        return;
    }
    let t = tempfile::tempdir().unwrap();
    let p = t.path();
    std::fs::write(p.join("small.ron"), "(population: 4, elite: 1)\n").unwrap();
    let args = |out: &str| small_run("6", "3", out);
    let o = mimic().args(args("whole")).current_dir(p).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let result = |d: &str| run_bits(&p.join(d));
    let want = result("whole");
    let mut struck = 0;
    for calls in ["fsync,fdatasync", "rename,renameat,renameat2"] {
        for k in 1..=200 {
            let d = format!("{}-{k}", &calls[..5]);
            let o = std::process::Command::new("strace")
                .args(["-f", "-o", "/dev/null", "-e"])
                .arg(format!("trace={calls}"))
                .arg("-e")
                .arg(format!("inject={calls}:error=ENOSPC:when={k}"))
                .arg(env!("CARGO_BIN_EXE_mimic"))
                .args(args(&d))
                .current_dir(p)
                .output()
                .unwrap();
            if o.status.success() {
                // No k-th call to strike: every one before it was.
                assert!(k > 3, "{calls}: only {} calls", k - 1);
                assert!(result(&d) == want, "{calls} {k}: no error, yet not the uninterrupted run's bits");
                break;
            }
            struck += 1;
            let err = String::from_utf8_lossy(&o.stderr);
            let line = err.trim();
            assert_eq!(line.lines().count(), 1, "{calls} {k}: one line:\n{err}");
            assert!(line.contains("No space left on device"), "{calls} {k}: {line}");
            assert!(!line.contains(".tmp"), "{calls} {k}: names the temp file: {line}");
            let how =
                line.contains("resume with `mimic evolve --resume") || line.contains("give the same command again");
            assert!(line.contains(&d) && how, "{calls} {k}: names the run and how to go on: {line}");
            let again = if p.join(&d).join("run.ron").exists() {
                vec!["evolve".to_string(), "--resume".into(), d.clone(), "--quiet".into()]
            } else {
                args(&d)
            };
            let o = mimic().args(&again).current_dir(p).output().unwrap();
            assert!(o.status.success(), "{calls} {k}: {again:?}: {}", String::from_utf8_lossy(&o.stderr));
            assert!(result(&d) == want, "{calls} {k}: disk full, then finished: not the uninterrupted run's bits");
            assert!(k < 200, "{calls}: still striking at call 200");
        }
    }
    eprintln!("disk full: {struck} fsync and rename calls struck, each resumed to the same bits");
    assert!(struck >= 10, "only {struck} calls struck");
}

/// An output path that is a directory, or lies under a file, is refused before any work
/// (post-eval --csv and --out-partial, choose --out, merge --csv).
#[test]
fn output_paths_checked_before_the_work() {
    let t = fixture();
    let p = t.path();
    std::fs::create_dir(p.join("adir")).unwrap();
    let pe = |flag: &str, path: &str| {
        vec![
            "post-eval".to_string(),
            "individual".into(),
            "--genome".into(),
            "good.ron".into(),
            "--reps".into(),
            "2".into(),
            flag.into(),
            path.into(),
        ]
    };
    for (flag, path, says) in [
        ("--csv", "adir", "is a directory"),
        ("--csv", "keep.csv/t.csv", "is a file"),
        ("--out-partial", "adir", "is a directory"),
    ] {
        let a = pe(flag, path);
        let a: Vec<&str> = a.iter().map(|s| s.as_str()).collect();
        refused(p, &a, &[flag, path, says]);
    }
    refused(p, &["choose", "--run", "run", "--reps", "2", "--out", "adir"], &["--out", "adir", "is a directory"]);
    // (The trial used to run first, then fail with exit 1 "File exists".)
    refused(
        p,
        &["trial", "--genome", "good.ron", "--csv", "keep.csv/t.csv"],
        &["--csv", "keep.csv/t.csv", "is a file"],
    );
    refused(p, &["merge", "nothing.ron", "--csv", "adir"], &["--csv", "adir", "is a directory"]);
    // `status` on a file says so (it said "no such directory").
    refused(p, &["status", "keep.csv"], &["keep.csv", "not a directory"]);
    refused(p, &["status", "nowhere"], &["nowhere", "no such directory"]);
}

/// `mimic merge` checks its partials before it adds them: the format, the slice's shape
/// and size, and counts that add up — each refused in one line naming the file.
#[test]
fn merge_refuses_partials_that_do_not_add_up() {
    let t = fixture();
    let p = t.path();
    for k in 0..2 {
        let o = mimic()
            .args(["post-eval", "individual", "--genome", "good.ron", "--reps", "4", "--quiet"])
            .args(["--chunk", &format!("{k}/2"), "--out-partial", &format!("p{k}.ron")])
            .current_dir(p)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let good = std::fs::read_to_string(p.join("p1.ron")).unwrap();
    let row = good.lines().find(|l| l.contains("(scored: ")).unwrap().trim().trim_end_matches(',').to_string();
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        ("format 2", good.replacen("format: 1,", "format: 2,", 1), vec!["format 2"]),
        ("4e9 chunks", good.replacen("chunks: 2,", "chunks: 4000000000,", 1), vec!["chunks 4000000000"]),
        ("S > scored", good.replacen(&row, &row.replacen("successes: ", "successes: 9", 1), 1), vec!["S + E1 + E2"]),
        ("a group short", good.replacen(&format!("{row},"), "", 1), vec!["2 conditions × 8 groups"]),
        (
            "no per-run sums",
            good.replace("runs: 2,", "runs: 0,"),
            vec!["no per-repetition sums", "evaluate the slice again"],
        ),
        ("impossible squares", good.replacen("sq: (", "sq: (999", 1), vec!["sum of squares"]),
    ];
    for (name, text, names) in cases {
        assert_ne!(text, good, "{name}: the edit did nothing");
        std::fs::write(p.join("bad.ron"), text).unwrap();
        let mut want = vec!["bad.ron"];
        want.extend(names);
        let line = refused(p, &["merge", "p0.ron", "bad.ron"], &want);
        eprintln!("{name}: {line}");
    }
    let o = mimic().args(["merge", "p0.ron", "p1.ron"]).current_dir(p).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // A Table-2 slice with the controls from before the still-demonstrator control (no
    // `still` counts) is refused by name; today's slices merge, with S_still.
    for k in 0..2 {
        let o = mimic()
            .args(["post-eval", "social", "--genome", "good.ron", "--behaviour", "anti", "--control", "--reps", "2"])
            .args(["--quiet", "--chunk", &format!("{k}/2"), "--out-partial", &format!("s{k}.ron")])
            .current_dir(p)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let good = std::fs::read_to_string(p.join("s1.ron")).unwrap();
    let at = good.find("still: [").expect("a slice with --control holds the still counts");
    let end = at + good[at..].find(']').unwrap() + 1;
    let old = format!("{}{}", &good[..at], good[end..].trim_start_matches(','));
    std::fs::write(p.join("old.ron"), old).unwrap();
    refused(
        p,
        &["merge", "s0.ron", "old.ron"],
        &["old.ron", "no still-demonstrator counts", "evaluate the slice again"],
    );
    let o = mimic().args(["merge", "s0.ron", "s1.ron", "--csv", "s.csv"]).current_dir(p).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(p.join("s.csv")).unwrap();
    assert!(csv.starts_with("behaviour,condition,S,E3,E4,E5,S_control,S_still,S_lo,"), "{csv}");
}

/// A negative number for a numeric flag is refused by that flag's check, naming it (not
/// as an unknown argument "-1").
#[test]
fn negative_numbers_name_their_flag() {
    let t = fixture();
    let p = t.path();
    for (args, flag) in [
        (vec!["evolve", "--phase", "1", "--generations", "-1", "--out", "x"], "--generations"),
        (vec!["evolve", "--phase", "1", "--seed", "-1", "--out", "x"], "--seed"),
        (vec!["evolve", "--resume", "run", "--threads", "-1"], "--threads"),
        (vec!["trial", "--genome", "good.ron", "--csv", "t.csv", "--robots", "-1"], "--robots"),
        (vec!["post-eval", "individual", "--genome", "good.ron", "--reps", "-2"], "--reps"),
        (vec!["trial", "--genome", "good.ron", "--csv", "t.csv", "--social", "anti", "--rep", "-1"], "--rep"),
        (
            vec!["post-eval", "individual", "--genome", "good.ron", "--chunk", "-1/2", "--out-partial", "z.ron"],
            "--chunk",
        ),
    ] {
        let line = refused(p, &args, &[flag]);
        assert!(!line.contains("unexpected argument"), "{args:?}: {line}");
    }
}

/// Every setting of every stage of a replication is checked before anything runs or is
/// written: a sweep longer than a demo-trial, a NaN check level, a stage that needs an
/// earlier one on a fresh directory.
#[test]
fn replicate_checks_every_stage_first() {
    let t = fixture();
    let p = t.path();
    for (extra, names) in [
        (vec!["--sweep-max-len", "0"], vec!["--sweep-max-len", "1..=600"]),
        (vec!["--sweep-max-len", "601"], vec!["--sweep-max-len", "601"]),
        (vec!["--check-min-s", "NaN"], vec!["--check-min-s", "NaN"]),
        (vec!["--select-threshold", "inf"], vec!["--select-threshold"]),
        (vec!["--sweep-reps", "0"], vec!["--sweep-reps"]),
        (vec!["--generations-1", "0"], vec!["--generations-1 must be ≥ 1"]),
        (vec!["--generations-2", "0"], vec!["--generations-2 must be ≥ 1"]),
        (vec!["--runs-2", "0"], vec!["--runs-2 must be ≥ 1"]),
        (vec!["--stage", "phase2"], vec!["--stage phase2", "holds no replication yet"]),
    ] {
        let mut a = vec!["replicate", "--out", "rep", "--quiet"];
        a.extend(extra);
        refused(p, &a, &names);
        assert!(!p.join("rep").exists());
    }
}

/// Inputs that used to crash or hang: a FIFO given as a genome or IR table (reading it
/// would wait forever), and an IR table whose header announces more data than it holds
/// (an allocation abort) or counts that are not whole numbers. One line, exit 2, at once.
#[test]
fn fifo_inputs_and_hostile_ir_headers() {
    let t = fixture();
    let p = t.path();
    let fifo = p.join("pipe");
    assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    // `refused` reads every file of the directory: keep the FIFO out of it.
    let q = tempfile::tempdir().unwrap();
    std::fs::rename(&fifo, q.path().join("pipe")).unwrap();
    let pipe = q.path().join("pipe").display().to_string();
    refused(p, &["eval", "--phase", "1", "--genome", &pipe, "--reps", "1"], &["pipe", "not a regular file"]);
    refused(p, &["post-eval", "individual", "--genome", &pipe, "--reps", "1"], &["pipe", "not a regular file"]);
    std::fs::write(p.join("fifo-ir.ron"), format!("(ir_table_file: Some({pipe:?}))\n")).unwrap();
    refused(
        p,
        &["eval", "--phase", "1", "--genome", "good.ron", "--reps", "1", "--config", "fifo-ir.ron"],
        &["pipe", "not a regular file"],
    );
    // A table the parser takes but the sensors cannot use: an interval of 0 (a division
    // by zero at every look-up), a negative or infinite distance, a NaN reading.
    let block = |r: &str| format!("TURN 0\n{r}\n{r}\n");
    let ok_row = "0.5 0.5 0.1 0 0 0.1 0.5 0.5";
    for (header, row, says) in [
        ("8 2 2 0 0", ok_row, "interval must be a finite number of mm > 0, not 0"),
        ("8 2 2 0 -5", ok_row, "interval"),
        ("8 2 2 0 inf", ok_row, "interval"),
        ("8 2 2 -10 5", ok_row, "first distance"),
        ("8 2 2 NaN 5", ok_row, "first distance"),
        ("8 2 2 0 5", "NaN 0.5 0.1 0 0 0.1 0.5 0.5", "TURN block 1, angle 1: a reading is not a number"),
    ] {
        std::fs::write(p.join("t.sample"), format!("{header}\n{}{}", block(row), block(row))).unwrap();
        std::fs::write(p.join("t.ron"), "(ir_table_file: Some(\"t.sample\"))\n").unwrap();
        refused(
            p,
            &["eval", "--phase", "1", "--genome", "good.ron", "--reps", "1", "--config", "t.ron"],
            &["t.sample", says],
        );
    }
    for (header, says) in [
        ("8 2 1000000000 0 5", "announces 1000000000 distances"),
        ("8 2 1e19 0 5", "whole numbers"),
        ("8 2.5 3 0 5", "whole numbers"),
    ] {
        std::fs::write(p.join("h.sample"), format!("{header}\n")).unwrap();
        std::fs::write(p.join("h.ron"), "(ir_table_file: Some(\"h.sample\"))\n").unwrap();
        refused(
            p,
            &["eval", "--phase", "1", "--genome", "good.ron", "--reps", "1", "--config", "h.ron"],
            &["h.sample", says],
        );
    }
}

/// A phase-2 run.ron whose seeding genome was edited out of range (a gene of 2.0, NaN)
/// is refused on resume like any genome file, naming run.ron; nothing is written.
#[test]
fn phase2_run_ron_with_a_bad_seed_genome() {
    let t = fixture();
    let p = t.path();
    let o = mimic()
        .args(["evolve", "--phase", "2", "--seed-genome", "good.ron", "--seed", "1", "--generations", "1"])
        .args(["--out", "p2", "--config", "small.ron", "--threads", "1", "--quiet"])
        .current_dir(p)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let run = p.join("p2/run.ron");
    let good = std::fs::read_to_string(&run).unwrap();
    let at = good.find("seed_genome").unwrap();
    for bad in ["2.0", "NaN"] {
        let edited = format!("{}{}", &good[..at], good[at..].replacen("0.5", bad, 1));
        std::fs::write(&run, edited).unwrap();
        refused(p, &["evolve", "--resume", "p2", "--generations", "2"], &["p2/run.ron", "seed_genome", "gene 0"]);
    }
}

/// A directory whose history.csv is not a creation's bare header (rows, or some other
/// file of that name) is not an interrupted creation: a new run there is refused, and
/// the file is kept.
#[test]
fn a_history_csv_that_is_not_a_bare_header_is_not_overwritten() {
    let t = fixture();
    let p = t.path();
    for (d, text) in [("notes", "x\n"), ("rows", "generation,best,mean,worst,seconds\n0,0.1,0.1,0.1,1.0\n")] {
        std::fs::create_dir(p.join(d)).unwrap();
        std::fs::write(p.join(d).join("history.csv"), text).unwrap();
        refused(
            p,
            &["evolve", "--phase", "1", "--seed", "6", "--generations", "1", "--out", d, "--config", "small.ron"],
            &[d, "history.csv", "no run.ron"],
        );
    }
}

/// Every command that takes a genome resolves it one way (`GenomeSource::resolve`):
/// `trial` takes a run directory and a replication's agent file as post-eval does, and
/// `evolve --seed-genome` a phase-1 run directory; an agent file is resolved there too and
/// refused as the phase-2 genome it is, in one line.
#[test]
fn trial_and_seed_genome_take_a_run_dir_and_an_agent_file() {
    let t = fixture();
    let p = t.path();
    let agent = concat!(env!("CARGO_MANIFEST_DIR"), "/saved/replications/seed-2026/batteries/agent-0.ron");
    for g in ["run", agent] {
        let o = mimic().args(["trial", "--genome", g, "--csv", "t.csv"]).current_dir(p).output().unwrap();
        assert!(o.status.success(), "trial --genome {g}: {}", String::from_utf8_lossy(&o.stderr));
    }
    let seeded = |genome: &str, out: &str| {
        let mut v = vec!["evolve", "--phase", "2", "--seed", "1", "--generations", "1", "--config", "small.ron"];
        v.extend(["--threads", "1", "--quiet", "--seed-genome", genome, "--out", out]);
        v.into_iter().map(String::from).collect::<Vec<_>>()
    };
    let o = mimic().args(seeded("run", "p2")).current_dir(p).output().unwrap();
    assert!(o.status.success(), "--seed-genome run: {}", String::from_utf8_lossy(&o.stderr));
    let args = seeded(agent, "p3");
    refused(p, &args.iter().map(String::as_str).collect::<Vec<_>>(), &["agent-0.ron", "phase-2 agent"]);
}

/// `--layout NAME` naming a user layout file that is there but does not parse says so —
/// the file and its RON error — not "no layout named" (issue #27, item 6).
#[test]
fn a_layout_file_that_does_not_parse_is_named_as_such() {
    let t = tempfile::tempdir().unwrap();
    let dir = t.path().join("cfg/mimic/layouts");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("broken.ron"), "(root: Row([").unwrap();
    let lab = |layout: &str| {
        mimic()
            .env("XDG_CONFIG_HOME", t.path().join("cfg"))
            .env("XDG_DATA_HOME", t.path().join("data"))
            .env("TERM", "xterm")
            .args(["tui", "--layout", layout])
            .stdin(Stdio::null())
            .output()
            .unwrap()
    };
    let o = lab("broken");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("broken.ron does not parse (line 1, column"), "{err}");
    assert!(!err.contains("no layout named"), "{err}");
    let o = lab("nothere");
    assert!(String::from_utf8_lossy(&o.stderr).contains("no layout named \"nothere\""));
    // A path to a layout file is read as it is: broken, it is named with its RON error;
    // missing, it is named as such.
    let o = lab(&dir.join("broken.ron").to_string_lossy());
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("broken.ron: does not parse (line 1, column"), "{err}");
    let o = lab("gone/wide.ron");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.code() == Some(2) && err.contains("--layout gone/wide.ron: cannot read it"), "{err}");
}
