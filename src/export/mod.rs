//! Controllers and trials out of mimic (docs/export.md): a genome's decoded controller as
//! JSON (`json`, which also reads back as a genome), NPZ (`npz`) or a C99 controller for
//! robot firmware (`c`), all from one description (`controller`); and a recorded trial's
//! arrays as NPZ (`trace`). Every file is written through `io::write_atomic`, and an
//! existing one only when asked to (`write_new`).

pub mod c;
pub mod controller;
pub mod json;
pub mod npz;
pub mod trace;

use crate::config::Config;
use crate::error::{Error, Result};
use crate::evolve::store::GenomeFile;
use std::path::{Path, PathBuf};

/// The version of the export formats (JSON `format_version`, NPZ `format_version`); a
/// reader refuses another.
pub(crate) const FORMAT_VERSION: u32 = 1;

/// What `mimic export --format` takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// The controller as JSON (docs/export.md).
    Json,
    /// The controller's arrays as a NumPy `.npz`.
    Npz,
    /// The controller as C source (docs/export.md).
    C,
}

impl Format {
    /// Every format, in `--format`'s order.
    pub const ALL: [Format; 3] = [Format::Json, Format::Npz, Format::C];

    /// The file extension (and the name `--format` takes).
    pub fn ext(self) -> &'static str {
        match self {
            Format::Json => "json",
            Format::Npz => "npz",
            Format::C => "c",
        }
    }
}

impl std::str::FromStr for Format {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Format, String> {
        Format::ALL
            .into_iter()
            .find(|f| f.ext().eq_ignore_ascii_case(s))
            .ok_or_else(|| format!("unknown format {s:?} (json, npz or c)"))
    }
}

/// A genome to export: the genome file, the settings it runs under, and where it came
/// from (the path as given and its form, e.g. "agent file"), which the files record.
pub struct Export<'a> {
    /// The genome file to export.
    pub genome: &'a GenomeFile,
    /// The settings it runs under.
    pub config: &'a Config,
    /// Its path as given.
    pub path: &'a str,
    /// Its form, e.g. "agent file".
    pub form: &'a str,
}

impl Export<'_> {
    pub(crate) fn document(&self) -> json::Document {
        json::Document::new(self.genome, self.config, self.path, self.form)
    }

    /// The files of `format` written at `out`, as (path, bytes): for C, the source at `out`
    /// and its header beside it with the extension `.h`.
    pub fn files(&self, format: Format, out: &Path) -> Result<Vec<(PathBuf, Vec<u8>)>> {
        let doc = self.document();
        Ok(match format {
            Format::Json => vec![(out.to_path_buf(), doc.to_json().into_bytes())],
            Format::Npz => {
                let c = controller::Controller::new(&self.genome.genes, self.config);
                vec![(out.to_path_buf(), npz::controller(&c, &doc)?)]
            }
            Format::C => {
                let header = out.with_extension("h");
                if header == out {
                    return Err(Error::input(format!(
                        "{}: the C export's --out names the .c file (its header goes beside it as .h)",
                        out.display()
                    )));
                }
                let name = header.file_name().and_then(|n| n.to_str()).unwrap_or("mimic_ctrl.h").to_string();
                let c = controller::Controller::new(&self.genome.genes, self.config);
                let origin = format!("{} ({})", self.path, self.form);
                let (h, src) = c::files(&c, self.config, &name, &origin);
                vec![(out.to_path_buf(), src.into_bytes()), (header, h.into_bytes())]
            }
        })
    }
}

/// Writes `files` (each through a temp file and a rename); with `force` false, refuses
/// before writing any if one of them exists, naming it.
pub fn write_new(files: &[(PathBuf, Vec<u8>)], force: bool) -> Result<()> {
    for (p, _) in files {
        if p.is_dir() {
            return Err(Error::input(format!("{}: is a directory; give a file path", p.display())));
        }
        if !force && p.exists() {
            return Err(Error::input(format!("{}: exists; --force overwrites it", p.display())));
        }
    }
    for (p, bytes) in files {
        crate::io::write_atomic(p, bytes)?;
    }
    Ok(())
}

/// The default file name of an export of the genome at `genome_path`: its file stem (a
/// run directory: its name), then `.ext`.
pub fn default_name(genome_path: &Path, format: Format) -> PathBuf {
    let stem = if genome_path.is_dir() { genome_path.file_name() } else { genome_path.file_stem() };
    let stem = stem.and_then(|s| s.to_str()).filter(|s| !s.is_empty() && *s != "..").unwrap_or("controller");
    PathBuf::from(format!("{stem}.{}", format.ext()))
}
