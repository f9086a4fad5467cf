//! What the tests that drive the `mimic` binary share (`mod common;` in each): the
//! binary, running it, a short evolution under small settings, and a directory's files.
#![allow(dead_code)] // each test file uses part of it

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// The binary under test.
pub const MIMIC: &str = env!("CARGO_BIN_EXE_mimic");

/// A command of the binary under test, to add arguments to.
pub fn mimic() -> Command {
    Command::new(MIMIC)
}

/// `mimic args`, run to its end: its exit status, stdout and stderr.
pub fn output(args: &[&str]) -> Output {
    mimic().args(args).output().unwrap()
}

/// `mimic args` with stdin closed, which must succeed; its output.
pub fn run_ok(args: &[&str]) -> Output {
    let out = mimic().args(args).stdin(Stdio::null()).output().expect("mimic runs");
    assert!(out.status.success(), "mimic {args:?} failed: {}", String::from_utf8_lossy(&out.stderr));
    out
}

/// Settings small enough for runs a test watches live (`write_small` puts them in small.ron).
pub const SMALL: &str = "(population: 10, elite: 1, max_steps: 120, tone_latest_onset: 60)";

/// `root/small.ron`, holding `SMALL`.
pub fn write_small(root: &Path) {
    std::fs::write(root.join("small.ron"), SMALL).unwrap();
}

/// A quiet one-thread phase-1 evolution of `generations` generations under
/// `root/small.ron` into `root/name`, not started yet.
pub fn evolve(root: &Path, name: &str, seed: u32, generations: u32) -> Command {
    let mut c = mimic();
    c.args(["evolve", "--phase", "1", "--quiet", "--threads", "1"])
        .args(["--seed", &seed.to_string(), "--generations", &generations.to_string()])
        .arg("--config")
        .arg(root.join("small.ron"))
        .arg("--out")
        .arg(root.join(name));
    c
}

/// Every file under `dir` (hidden ones too) with its bytes, by path.
pub fn files(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut todo = vec![dir.to_path_buf()];
    while let Some(d) = todo.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                todo.push(p);
            } else {
                // A file that cannot be read (its mode changed by a test) counts as empty.
                out.insert(p.clone(), std::fs::read(&p).unwrap_or_default());
            }
        }
    }
    out
}
