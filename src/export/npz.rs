//! NPZ files (what `numpy.savez` writes and `numpy.load` reads): a zip archive of `.npy`
//! arrays, each written by `npyz`, stored uncompressed by `zip`, with the 1980 timestamp
//! `zip` writes by default (so the same arrays give the same bytes). `Npz` builds one
//! in memory; `controller` is the controller export's arrays (docs/export.md).

use super::controller::{
    connected, input_name, neuron_name, Controller, Role, MOTOR_OFFSET, MOTOR_SCALE, WHEEL_CM_PER_STEP,
};
use super::json::Document;
use super::FORMAT_VERSION;
use crate::brain::ctrnn::{FIRST_MOTOR, NEURONS, SENSORY};
use crate::error::{Error, Result};
use npyz::WriterBuilder;
use std::io::{Cursor, Write};

/// An NPZ archive being built in memory.
pub(crate) struct Npz {
    zip: zip::ZipWriter<Cursor<Vec<u8>>>,
}

impl Default for Npz {
    fn default() -> Npz {
        Npz::new()
    }
}

/// What writing into memory can fail with: only a bug (a shape that does not fit the data).
fn bug(e: impl std::fmt::Display) -> Error {
    Error::system(format!("writing an NPZ array: {e}"))
}

impl Npz {
    pub(crate) fn new() -> Npz {
        Npz { zip: zip::ZipWriter::new(Cursor::new(Vec::new())) }
    }

    /// Adds the array `name` of `shape` (C order; `&[]` for a scalar) with the dtype `dtype`.
    fn add<'a, T: npyz::Serialize + ?Sized + 'a>(
        &mut self,
        name: &str,
        dtype: npyz::DType,
        shape: &[u64],
        data: impl ExactSizeIterator<Item = &'a T>,
    ) -> Result<()> {
        let want: u64 = shape.iter().product();
        if want != data.len() as u64 {
            return Err(bug(format!("{name}: shape {shape:?} holds {want} values, not {}", data.len())));
        }
        let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
        self.zip.start_file(npyz::npz::file_name_from_array_name(name), options).map_err(bug)?;
        let mut bytes = Vec::new();
        let mut w = npyz::WriteOptions::new().dtype(dtype).shape(shape).writer(&mut bytes).begin_nd().map_err(bug)?;
        for row in data {
            w.push(row).map_err(bug)?;
        }
        w.finish().map_err(bug)?;
        self.zip.write_all(&bytes).map_err(bug)
    }

    pub(crate) fn f64s(&mut self, name: &str, shape: &[u64], data: &[f64]) -> Result<()> {
        self.add(name, npyz::DType::Plain("<f8".parse().expect("a dtype")), shape, data.iter())
    }

    pub(crate) fn i64s(&mut self, name: &str, shape: &[u64], data: &[i64]) -> Result<()> {
        self.add(name, npyz::DType::Plain("<i8".parse().expect("a dtype")), shape, data.iter())
    }

    pub(crate) fn u8s(&mut self, name: &str, shape: &[u64], data: &[u8]) -> Result<()> {
        self.add(name, npyz::DType::Plain("|u1".parse().expect("a dtype")), shape, data.iter())
    }

    /// Unicode strings (numpy's `<U` dtype, as wide as the longest).
    pub(crate) fn strs<S: AsRef<str>>(&mut self, name: &str, shape: &[u64], data: &[S]) -> Result<()> {
        let width = data.iter().map(|s| s.as_ref().chars().count()).max().unwrap_or(0).max(1);
        let dtype = npyz::DType::Plain(format!("<U{width}").parse().expect("a dtype"));
        self.add(name, dtype, shape, data.iter().map(|s| s.as_ref()))
    }

    pub(crate) fn str(&mut self, name: &str, s: &str) -> Result<()> {
        self.strs(name, &[], &[s])
    }

    pub(crate) fn finish(self) -> Result<Vec<u8>> {
        Ok(self.zip.finish().map_err(bug)?.into_inner())
    }
}

/// The controller export's arrays: the decoded controller (docs/export.md, "NPZ") and, in
/// `controller_json`, the whole JSON export.
pub(crate) fn controller(c: &Controller, doc: &Document) -> Result<Vec<u8>> {
    let mut z = Npz::new();
    let n = NEURONS as u64;
    z.i64s("format_version", &[], &[FORMAT_VERSION as i64])?;
    z.f64s("genes", &[c.genes.len() as u64], &c.genes)?;
    let names: Vec<String> = (0..NEURONS).map(neuron_name).collect();
    z.strs("name", &[n], &names)?;
    let roles: Vec<&str> = (0..NEURONS).map(|i| Role::of(i).name()).collect();
    z.strs("role", &[n], &roles)?;
    z.f64s("tau", &[n], &c.tau)?;
    z.f64s("rate", &[n], &c.params.rate)?;
    z.f64s("bias", &[n], &c.params.bias)?;
    z.f64s("gain", &[n], &c.gain())?;
    z.f64s("weights", &[n, n], c.weights().as_flattened())?;
    let links: Vec<u8> = (0..NEURONS).flat_map(|i| (0..NEURONS).map(move |j| connected(i, j) as u8)).collect();
    z.u8s("connected", &[n, n], &links)?;
    let inputs: Vec<i64> = (0..SENSORY as i64).collect();
    z.i64s("input_neuron", &[SENSORY as u64], &inputs)?;
    let input_names: Vec<&str> = (0..SENSORY).map(input_name).collect();
    z.strs("input_name", &[SENSORY as u64], &input_names)?;
    z.i64s("output_neuron", &[2], &[FIRST_MOTOR as i64, FIRST_MOTOR as i64 + 1])?;
    z.f64s("motor_scale", &[], &[MOTOR_SCALE])?;
    z.f64s("motor_offset", &[], &[MOTOR_OFFSET])?;
    z.f64s("wheel_cm_per_step", &[], &[WHEEL_CM_PER_STEP])?;
    z.f64s("dt", &[], &[c.dt])?;
    z.str("precision", c.precision.name())?;
    z.str("kernel", c.kernel)?;
    z.str("controller_json", &doc.to_json())?;
    z.finish()
}
