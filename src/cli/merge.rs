//! `mimic merge`: joins the partial results of a battery's slices (`post-eval … --chunk K/N
//! --out-partial FILE`) into the table one machine prints, byte for byte.

use mimic::io::{load_ron, write_atomic};
use mimic::posteval::partial::{merge, Partial};
use mimic::Result;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// The partial result files, one per chunk 0..N (any order).
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// Also write the table as CSV here.
    #[arg(long)]
    csv: Option<PathBuf>,
}

pub fn main(a: Args) -> Result<()> {
    super::check_output("--csv", a.csv.as_deref())?;
    let parts: Vec<Partial> = a.files.iter().map(|f| load_ron(f, "partial result")).collect::<Result<_>>()?;
    let names: Vec<String> = a.files.iter().map(|f| f.display().to_string()).collect();
    let (text, csv) = merge(&parts, &names)?.text_and_csv();
    print!("{text}");
    if let Some(p) = &a.csv {
        write_atomic(p, csv.as_bytes())?;
    }
    Ok(())
}
