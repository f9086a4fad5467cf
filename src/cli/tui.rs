//! `mimic tui`: open the lab, optionally watching run directories.

use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Watch these run directories (or directories whose subdirectories are runs).
    #[arg(long, num_args = 1..)]
    attach: Vec<PathBuf>,
    /// ASCII markers, for terminals without braille glyphs.
    #[arg(long)]
    ascii: bool,
    /// Pane layout to open on (default, monitor, trial, lab, or one of yours).
    #[arg(long)]
    layout: Option<String>,
    /// Where runs started from the lab go (default: the user data dir).
    #[arg(long)]
    out: Option<PathBuf>,
}

pub fn main(a: Args) -> mimic::Result<()> {
    mimic::tui::run(mimic::tui::Options { attach: a.attach, ascii: a.ascii, layout: a.layout, out: a.out })
}
