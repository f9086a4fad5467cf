//! The `mimic` binary: CLI parsing (clap derive) and dispatch; nothing else.
//! With no arguments it opens the lab (the TUI).

mod cli;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "mimic",
    version,
    about = "A terminal lab for evolutionary robotics: individual and social learning in simulated e-pucks"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Evolve controllers (phase 1: individual learning; phase 2: social learning).
    Evolve(cli::evolve::Args),
    /// Record one trial, one CSV row per step per robot.
    Trial(cli::trial::Args),
    /// Run the paper's whole experiment: both phases, selection, batteries, report.
    Replicate(cli::replicate::Args),
    /// Run the speed workloads (W1 and one phase-1 generation).
    Bench(cli::bench::Args),
    /// Post-evaluation batteries of one genome: Table 1, Table 2, demo-length sweep.
    PostEval(cli::posteval::Args),
    /// Open the lab (the default with no subcommand).
    Tui(cli::tui::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        None => mimic::tui::run(Default::default()),
        Some(Command::Evolve(a)) => cli::evolve::main(a),
        Some(Command::Trial(a)) => cli::trial::main(a),
        Some(Command::Bench(a)) => cli::bench::main(a),
        Some(Command::Replicate(a)) => cli::replicate::main(a),
        Some(Command::PostEval(a)) => cli::posteval::main(a),
        Some(Command::Tui(a)) => cli::tui::main(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            if matches!(e, mimic::Error::Stopped) {
                eprintln!("mimic: stopped by a signal after a checkpoint; run the same command again to continue");
                return ExitCode::from(75);
            }
            eprintln!("mimic: error: {e}");
            ExitCode::from(if e.is_input() { 2 } else { 1 })
        }
    }
}
