//! `mimic export`: a genome's controller as JSON, NPZ or C (docs/export.md).

use mimic::export::{default_name, write_new, Export, Format};
use mimic::genome_source::GenomeSource;
use mimic::{Model, Result};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    #[arg(long, help = super::GENOME_HELP)]
    genome: PathBuf,
    /// json (the decoded controller, its genes and settings; reads back as --genome), npz
    /// (the same arrays for numpy.load), or c (a C99 controller: FILE.c and FILE.h).
    #[arg(long)]
    format: Format,
    /// Where to write (C: the .c file; its header goes beside it as .h). Default: the
    /// genome's file name (a run directory's name) with the format's extension, here.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Overwrite existing files (without it, an existing output is refused).
    #[arg(long)]
    force: bool,
    /// Model settings (RON `Config`) to export the controller under; default: the
    /// genome's (as `mimic trial` takes them).
    #[arg(long)]
    config: Option<PathBuf>,
    /// The kernel the controller runs under (scalar, batched: double; batched-f32: float);
    /// default: the settings'.
    #[arg(long)]
    kernel: Option<mimic::config::Kernel>,
}

pub fn main(a: Args) -> Result<()> {
    let out = a.out.clone().unwrap_or_else(|| default_name(&a.genome, a.format));
    super::check_output("--out", Some(&out))?;
    let resolved = GenomeSource::resolve(&a.genome)?;
    let cfg = resolved.settings(a.config.as_deref(), a.kernel)?;
    // The settings must make a model (an IR table that can be read), as `trial` checks.
    Model::new(cfg.clone()).map_err(|e| e.context(a.config.as_deref().unwrap_or(&a.genome).display()))?;
    let path = a.genome.display().to_string();
    let e = Export { genome: &resolved.genome, config: &cfg, path: &path, form: resolved.source.name() };
    let files = e.files(a.format, &out)?;
    write_new(&files, a.force)?;
    let names: Vec<String> = files.iter().map(|(p, _)| p.display().to_string()).collect();
    eprintln!(
        "exported {} ({}, kernel {}, {}) as {}: wrote {}",
        path,
        resolved.source.name(),
        cfg.kernel.name(),
        mimic::export::controller::Precision::of(&cfg).name(),
        a.format.ext(),
        names.join(" and ")
    );
    Ok(())
}
