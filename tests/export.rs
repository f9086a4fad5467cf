//! `mimic export` (issue #28): the JSON export matches its schema (schemas/) and reads
//! back as every `--genome` takes it with the same bits (a trial's CSV byte for byte, an
//! evaluation's numbers); the NPZ exports hold the JSON's and the CSV's values; bad input
//! gets one line and exit code 2, and no output is overwritten without --force.

mod common;
mod export_common;

use common::output;
use export_common::{agent_2026, agent_7021, ok, read_npz, DIR};
use mimic::genome_source::GenomeSource;
use std::path::Path;

fn schema() -> jsonschema::Validator {
    let text = std::fs::read_to_string(format!("{DIR}/schemas/controller.schema.json")).unwrap();
    jsonschema::validator_for(&serde_json::from_str(&text).unwrap()).unwrap()
}

fn export(genome: &str, format: &str, out: &Path, extra: &[&str]) {
    let mut args = vec!["export", "--genome", genome, "--format", format, "--out", out.to_str().unwrap()];
    args.extend(extra);
    ok(&args);
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Every shipped form exported (f64 kernels, and f32 by --kernel) is valid by the schema,
/// and the schema refuses what is not an export (so the check can fail).
#[test]
fn json_exports_match_the_schema() {
    let tmp = tempfile::tempdir().unwrap();
    let v = schema();
    let run_dir = tmp.path().join("run");
    ok(&["evolve", "--phase", "1", "--seed", "3", "--generations", "1", "--out", run_dir.to_str().unwrap(), "--quiet"]);
    // The shipped agents' kernels are batched and scalar; a genome file outside any run
    // or replication, and a new run, have the defaults' batched-f32.
    for (k, (genome, extra, want)) in [
        (agent_7021(), vec![], "f64"),
        (agent_2026(), vec![], "f64"),
        (agent_7021(), vec!["--kernel", "batched-f32"], "f32"),
        (format!("{DIR}/saved/demo.ron"), vec![], "f32"),
        (run_dir.display().to_string(), vec![], "f32"),
    ]
    .into_iter()
    .enumerate()
    {
        let out = tmp.path().join(format!("e{k}.json"));
        export(&genome, "json", &out, &extra);
        let doc = json(&out);
        let errors: Vec<String> = v.iter_errors(&doc).map(|e| e.to_string()).collect();
        assert!(errors.is_empty(), "{genome} {extra:?}: {errors:?}");
        assert_eq!(doc["controller"]["precision"], want, "{genome} {extra:?}");
    }
    let good = json(&tmp.path().join("e0.json"));
    let mut short = good.clone();
    short["genome"]["genes"].as_array_mut().unwrap().pop();
    let mut precision = good.clone();
    precision["controller"]["precision"] = "f16".into();
    let mut extra_field = good.clone();
    extra_field["controller"]["weights"]["scale"] = 1.into();
    let mut out_of_range = good;
    out_of_range["genome"]["genes"][3] = 1.5.into();
    for bad in [short, precision, extra_field, out_of_range] {
        assert!(!v.is_valid(&bad));
    }
}

/// genome → JSON → genome is the same genome file and settings, bit for bit; and the
/// JSON's decoded numbers are the ones mimic decodes (by hand for a few).
#[test]
fn json_reads_back_to_the_same_genome_and_settings() {
    let tmp = tempfile::tempdir().unwrap();
    for (k, genome) in [agent_7021(), agent_2026(), format!("{DIR}/saved/switcher.ron")].iter().enumerate() {
        let out = tmp.path().join(format!("g{k}.json"));
        export(genome, "json", &out, &[]);
        let a = GenomeSource::resolve(Path::new(genome)).unwrap();
        let b = GenomeSource::resolve(&out).unwrap();
        assert_eq!(b.source, GenomeSource::Exported);
        let bits =
            |g: &mimic::evolve::store::GenomeFile| g.genes.genes().iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&b.genome), bits(&a.genome), "{genome}");
        assert_eq!(b.genome, a.genome, "{genome}: the genome file's record too");
        assert_eq!(b.settings(None, None).unwrap(), a.settings(None, None).unwrap(), "{genome}");
        // Exported again from the export: the same controller and genome (only the source differs).
        let again = tmp.path().join(format!("h{k}.json"));
        export(out.to_str().unwrap(), "json", &again, &[]);
        let (x, y) = (json(&out), json(&again));
        assert_eq!(x["controller"], y["controller"]);
        assert_eq!(x["genome"], y["genome"]);
        assert_eq!(x["config"], y["config"]);
        assert_eq!(y["source"]["form"], "exported controller");
        // By hand: τ of neuron 3 and the inter 12 → motor 15 weight from their genes.
        let genes = a.genome.genes.genes();
        let tau3 = 10f64.powf(-1.0 + 2.6 * genes[48 + 3]);
        assert_eq!(x["controller"]["neuron"][3]["tau_s"].as_f64().unwrap(), tau3);
        assert_eq!(x["controller"]["weights"]["matrix"][15][12].as_f64().unwrap(), -10.0 + 20.0 * genes[42 + 2 + 1]);
        assert_eq!(x["controller"]["weights"]["matrix"][12][2].as_f64().unwrap(), -8.0 + 16.0 * genes[2 * 3 + 1]);
    }
}

/// `mimic trial --genome exported.json` writes the CSV of the genome it came from byte
/// for byte (a phase-1 tone trial, 3 robots, and a social repetition), and `mimic eval`
/// prints the same fitness bits.
#[test]
fn an_export_runs_as_its_genome_in_every_command() {
    let tmp = tempfile::tempdir().unwrap();
    let t = |n: &str| tmp.path().join(n).display().to_string();
    for (k, (genome, extra)) in
        [(agent_7021(), vec![]), (agent_2026(), vec!["--kernel", "batched-f32"])].iter().enumerate()
    {
        let exported = t(&format!("x{k}.json"));
        export(genome, "json", Path::new(&exported), extra);
        for (n, args) in [
            vec!["--tone", "--seed", "4"],
            vec!["--robots", "3", "--behaviour", "anti", "--seed", "9"],
            vec!["--social", "anti", "--condition", "FR", "--seed", "2026", "--rep", "1"],
        ]
        .iter()
        .enumerate()
        {
            let (a, b) = (t(&format!("a{k}{n}.csv")), t(&format!("b{k}{n}.csv")));
            // The exported kernel is the genome's unless --kernel changed it: run both under it.
            let run = |g: &str, csv: &str| {
                let mut v = vec!["trial", "--genome", g, "--csv", csv];
                v.extend(args);
                if g == genome {
                    v.extend(extra);
                }
                ok(&v);
            };
            run(genome, &a);
            run(&exported, &b);
            assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap(), "{genome} {extra:?} {args:?}");
        }
        let eval = |g: &str| {
            let mut v = vec!["eval", "--phase", "1", "--genome", g, "--reps", "2", "--seed", "5", "--json"];
            if g == genome {
                v.extend(extra);
            }
            let out = output(&v);
            assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
            let mut j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
            j.as_object_mut().unwrap().remove("seconds"); // the time it took
            j
        };
        assert_eq!(eval(genome), eval(&exported), "{genome}");
    }
}

/// One line and exit code 2 for a bad genome path, an unknown format, an existing output
/// (untouched) and an edited export; --force overwrites.
#[test]
fn bad_input_is_one_line_and_nothing_is_overwritten() {
    let tmp = tempfile::tempdir().unwrap();
    let fail = |args: &[&str], says: &str| {
        let out = output(args);
        let err = String::from_utf8_lossy(&out.stderr).to_string();
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: one line, not {err}");
        assert!(err.contains(says), "{args:?}: {err}");
    };
    let out = tmp.path().join("a.json");
    let o = out.to_str().unwrap();
    fail(&["export", "--genome", "no/such.ron", "--format", "json", "--out", o], "no/such.ron: no such genome file");
    let g = agent_7021();
    fail(&["export", "--genome", &g, "--format", "xml", "--out", o], "unknown format \"xml\"");
    assert!(!out.exists());
    std::fs::write(&out, "keep").unwrap();
    fail(&["export", "--genome", &g, "--format", "json", "--out", o], "exists; --force overwrites it");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "keep");
    // The C export writes two files: an existing header alone is refused too.
    let c = tmp.path().join("k.c");
    std::fs::write(tmp.path().join("k.h"), "keep").unwrap();
    fail(&["export", "--genome", &g, "--format", "c", "--out", c.to_str().unwrap()], "k.h: exists");
    assert!(!c.exists(), "nothing written when one output exists");
    ok(&["export", "--genome", &g, "--format", "json", "--out", o, "--force"]);
    let mut doc = json(&out);
    assert_eq!(doc["format_version"], 1);
    // An edited weight is refused where an export is read, naming the file.
    doc["controller"]["weights"]["matrix"][11][0] = 0.25.into();
    let edited = tmp.path().join("edited.json");
    std::fs::write(&edited, serde_json::to_string(&doc).unwrap()).unwrap();
    let e = edited.to_str().unwrap();
    fail(
        &["trial", "--genome", e, "--csv", tmp.path().join("t.csv").to_str().unwrap()],
        "not what its genes decode to",
    );
    std::fs::write(&edited, "{\"format\": \"other\"}").unwrap();
    fail(&["eval", "--phase", "1", "--genome", e], "not a mimic controller export");
    std::fs::write(&edited, "{ not json").unwrap();
    fail(&["eval", "--phase", "1", "--genome", e], "not valid JSON (line 1");
}

/// The controller NPZ holds the JSON's numbers, bit for bit, under the names of
/// docs/export.md; the trial NPZ holds the CSV's columns (every value, every row).
#[test]
fn npz_exports_hold_the_json_and_the_csv() {
    let tmp = tempfile::tempdir().unwrap();
    let g = agent_7021();
    let (j, z) = (tmp.path().join("c.json"), tmp.path().join("c.npz"));
    export(&g, "json", &j, &[]);
    export(&g, "npz", &z, &[]);
    let doc = json(&j);
    let a = read_npz(&z);
    let f = |v: &serde_json::Value| v.as_f64().unwrap();
    let genes: Vec<f64> = doc["genome"]["genes"].as_array().unwrap().iter().map(f).collect();
    assert_eq!(a["genes"].shape, [69]);
    assert_eq!(a["genes"].numbers(), genes);
    let neurons = doc["controller"]["neuron"].as_array().unwrap();
    for (name, key) in [("tau", "tau_s"), ("rate", "rate"), ("bias", "bias"), ("gain", "gain")] {
        let want: Vec<f64> = neurons.iter().map(|n| f(&n[key])).collect();
        assert_eq!(a[name].shape, [16]);
        assert_eq!(a[name].numbers(), want, "{name}");
    }
    let roles: Vec<&str> = neurons.iter().map(|n| n["role"].as_str().unwrap()).collect();
    assert_eq!(a["role"].text(), roles);
    let w: Vec<f64> = doc["controller"]["weights"]["matrix"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|r| r.as_array().unwrap().iter().map(f))
        .collect();
    assert_eq!(a["weights"].shape, [16, 16]);
    assert_eq!(a["weights"].numbers(), w);
    assert_eq!(a["dt"].shape, Vec::<u64>::new());
    assert_eq!(a["dt"].numbers(), [0.1]);
    assert_eq!(a["precision"].text(), ["f64"]);
    assert_eq!(a["output_neuron"].numbers(), [14.0, 15.0]);
    let inner: serde_json::Value = serde_json::from_str(&a["controller_json"].text()[0]).unwrap();
    assert_eq!(inner["controller"], doc["controller"]);

    // The trial arrays against the CSV, a 3-robot trial and a social repetition.
    for (k, args) in
        [vec!["--robots", "3", "--seed", "7"], vec!["--social", "photo", "--condition", "BL", "--seed", "11"]]
            .iter()
            .enumerate()
    {
        let (csv, npz) = (tmp.path().join(format!("t{k}.csv")), tmp.path().join(format!("t{k}.npz")));
        let mut v = vec!["trial", "--genome", &g, "--csv", csv.to_str().unwrap(), "--npz", npz.to_str().unwrap()];
        v.extend(args);
        let said = ok(&v);
        let a = read_npz(&npz);
        let text = std::fs::read_to_string(&csv).unwrap();
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let social = header[0] == "segment";
        let skip = if social { 2 } else { 0 };
        let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
        let r = a["pose"].shape[1] as usize;
        let t = a["step"].shape[0] as usize;
        assert_eq!(r, if social { 2 } else { 3 });
        assert_eq!(a["neurons"].shape, [t as u64, r as u64, 16]);
        assert_eq!(a["ir"].shape, [t as u64, r as u64, 8]);
        assert_eq!(a["light"].shape, [t as u64, r as u64, 2]);
        assert_eq!(a["motors"].shape, [t as u64, r as u64, 2]);
        assert_eq!(a["robots"].numbers().iter().sum::<f64>() as usize, rows.len(), "one CSV row per robot per record");
        assert!(said.contains(&a["verdict"].text()[0]), "{said}");
        // Walk the CSV: rows of one record share its step (robot 0 starts a record).
        let mut rec = usize::MAX;
        for row in &rows {
            let robot: usize = row[skip + 1].parse().unwrap();
            if robot == 0 {
                rec = rec.wrapping_add(1);
            }
            let col = |name: &str| row[header.iter().position(|h| *h == name).unwrap()].parse::<f64>().unwrap();
            let at = |name: &str, width: usize, i: usize| a[name].numbers()[(rec * r + robot) * width + i];
            assert_eq!(a["step"].numbers()[rec], col("step"));
            assert_eq!(a["distance"].numbers()[rec].to_bits(), col("distance").to_bits());
            assert_eq!(a["tone"].numbers()[rec], col("tone"));
            for (i, c) in ["x", "y", "theta"].iter().enumerate() {
                assert_eq!(at("pose", 3, i).to_bits(), col(c).to_bits(), "{c} at record {rec}");
            }
            for i in 0..8 {
                assert_eq!(at("ir", 8, i).to_bits(), col(&format!("ir{i}")).to_bits());
            }
            assert_eq!(at("light", 2, 0).to_bits(), col("al0").to_bits());
            assert_eq!(at("light", 2, 1).to_bits(), col("al1").to_bits());
            assert_eq!(at("sound", 1, 0).to_bits(), col("ss").to_bits());
            for i in 0..16 {
                assert_eq!(at("neurons", 16, i).to_bits(), col(&format!("y{i}")).to_bits(), "y{i} at record {rec}");
            }
            assert_eq!(at("motors", 2, 0).to_bits(), col("ml").to_bits());
            assert_eq!(at("motors", 2, 1).to_bits(), col("mr").to_bits());
            if social {
                assert_eq!(a["segment"].text()[rec], row[0]);
                assert_eq!(a["role"].text()[rec * r + robot], row[1]);
            }
        }
        assert_eq!(rec + 1, t, "every record in the CSV");
        if social {
            // A one-robot segment's missing robot is NaN with no role.
            let solo = (0..t).find(|&i| a["robots"].numbers()[i] == 1.0).unwrap();
            assert!(a["neurons"].numbers()[(solo * r + 1) * 16].is_nan());
            assert_eq!(a["role"].text()[solo * r + 1], "");
        }
    }
}
