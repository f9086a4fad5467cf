//! `mimic tui`: open the lab, optionally watching run directories.

use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Watch these run directories (or directories whose subdirectories are runs).
    #[arg(long, num_args = 1..)]
    attach: Vec<PathBuf>,
    /// Pure ASCII output: no box lines, braille, arrows or other non-ASCII glyphs.
    #[arg(long)]
    ascii: bool,
    /// No mouse capture (clicks focus panes and pick runs, the wheel scrolls, otherwise).
    #[arg(long)]
    no_mouse: bool,
    /// Pane layout to open on (default, monitor, trial, lab, or one of yours).
    #[arg(long)]
    layout: Option<String>,
    /// Where runs started from the lab go (default: the user data dir).
    #[arg(long)]
    out: Option<PathBuf>,
    /// The key map to use instead of ~/.config/mimic/keys.ron (see docs/lab.md).
    #[arg(long, value_name = "FILE")]
    keys: Option<PathBuf>,
    /// Run, with no screen, the battery the lab handed to the background on quitting
    /// (`results/background-SECS.ron`), save its table where the lab keeps results, and
    /// remove FILE. The lab starts this itself; rerun it by hand if it was stopped.
    #[arg(long, value_name = "FILE", hide = true)]
    finish_battery: Option<PathBuf>,
}

pub fn main(a: Args) -> mimic::Result<()> {
    if let Some(file) = a.finish_battery {
        let stop = super::stop_flag();
        crate::tui::background::finish(&file, &stop)?;
        return Ok(());
    }
    crate::tui::run(crate::tui::Options {
        attach: a.attach,
        ascii: a.ascii,
        layout: a.layout,
        out: a.out,
        no_mouse: a.no_mouse,
        remember: crate::tui::remember::path(),
        keys: a.keys.or_else(|| crate::tui::keyfile::path().filter(|p| p.exists())),
    })
}
