//! What the export tests share: running `mimic` to success (with `common`, which each
//! test file declares too), the shipped agents they export, and reading an NPZ back with
//! the crates mimic writes it with (zip + npyz).
#![allow(dead_code)] // each test file uses part of it

use std::collections::BTreeMap;
use std::path::Path;

pub const DIR: &str = env!("CARGO_MANIFEST_DIR");

/// The lab's opening agent (kernel Batched: f64) and a seed-2026 agent (Scalar: f64).
pub fn agent_7021() -> String {
    format!("{DIR}/saved/replications/seed-7021/champions/phase2/agent-1.ron")
}
pub fn agent_2026() -> String {
    format!("{DIR}/saved/replications/seed-2026/champions/phase2/agent-0.ron")
}

/// Runs `mimic args`, which must succeed; its stderr.
pub fn ok(args: &[&str]) -> String {
    let out = crate::common::output(args);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(out.status.success(), "mimic {args:?}: {err}");
    err
}

/// One array of an NPZ: its shape and its values (numbers as f64, strings as text).
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    Numbers(Vec<f64>),
    Text(Vec<String>),
}

#[derive(Debug, Clone)]
pub struct Array {
    pub shape: Vec<u64>,
    pub dtype: String,
    pub values: Values,
}

impl Array {
    pub fn numbers(&self) -> &[f64] {
        match &self.values {
            Values::Numbers(v) => v,
            Values::Text(_) => panic!("a text array"),
        }
    }
    pub fn text(&self) -> &[String] {
        match &self.values {
            Values::Text(v) => v,
            Values::Numbers(_) => panic!("a number array"),
        }
    }
}

/// Every array of the NPZ at `path`, by name.
pub fn read_npz(path: &Path) -> BTreeMap<String, Array> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let names: Vec<String> = zip.file_names().map(|n| n.unwrap().into_owned()).collect();
    let mut out = BTreeMap::new();
    for name in names {
        let array = npyz::npz::array_name_from_file_name(&name).expect("only .npy entries").to_string();
        let npy = npyz::NpyFile::new(zip.by_name(&name).unwrap()).unwrap();
        let shape = npy.shape().to_vec();
        let dtype = npy.dtype().descr();
        let values = if dtype.contains('U') {
            Values::Text(npy.into_vec::<String>().unwrap())
        } else if dtype.contains("f8") {
            Values::Numbers(npy.into_vec::<f64>().unwrap())
        } else if dtype.contains("i8") {
            Values::Numbers(npy.into_vec::<i64>().unwrap().into_iter().map(|x| x as f64).collect())
        } else if dtype.contains("u1") {
            Values::Numbers(npy.into_vec::<u8>().unwrap().into_iter().map(f64::from).collect())
        } else {
            panic!("{array}: dtype {dtype}")
        };
        out.insert(array, Array { shape, dtype, values });
    }
    out
}
