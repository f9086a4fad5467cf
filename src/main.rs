//! The `mimic` binary: CLI parsing (clap derive) and dispatch; nothing else.
//! With no arguments it opens the lab (the TUI).

mod cli;
mod tui;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "mimic",
    version,
    about = "A terminal lab for evolutionary robotics: individual and social learning in simulated e-pucks"
)]
#[command(args_conflicts_with_subcommands = true)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// With no subcommand, `mimic` is `mimic tui`, and takes its flags (--attach, --ascii, …).
    #[command(flatten)]
    tui: cli::tui::Args,
}

#[derive(Subcommand)]
enum Command {
    /// Evolve controllers (phase 1: individual learning; phase 2: social learning).
    Evolve(cli::evolve::Args),
    /// Record one trial, one CSV row per step per robot.
    Trial(cli::trial::Args),
    /// Export a genome's controller: JSON, NPZ (numpy) or a C99 controller for robot firmware.
    Export(cli::export::Args),
    /// Run the paper's whole experiment: both phases, selection, batteries, report.
    Replicate(cli::replicate::Args),
    /// Run the speed workloads (W1 and one phase-1 generation).
    Bench(cli::bench::Args),
    /// One line per run at or below each DIR: generation, best, s/gen, ETA, running/queued/stopped/done/error.
    Status(cli::status::Args),
    /// Re-score a genome over N fresh evaluations: mean, sd and standard error of its fitness.
    Eval(cli::eval::Args),
    /// Post-evaluation batteries of one genome: Table 1, Table 2, demo-length sweep.
    PostEval(cli::posteval::Args),
    /// Pick a phase-2 run's agent as the replication does (best.ron and final elite, by post-evaluation).
    Choose(cli::choose::Args),
    /// Write (and with --submit, submit) Slurm job arrays of a replication.
    Slurm(cli::slurm::Args),
    /// Join the partial results of a battery's chunks into its table (same bytes as one run).
    Merge(cli::merge::Args),
    /// Open the lab (the default with no subcommand).
    Tui(cli::tui::Args),
}

/// Every command takes negative numbers as values, so `--generations -1` is refused by
/// the flag's own check, naming the flag, not as an unknown argument `-1`.
fn negatives(c: clap::Command) -> clap::Command {
    c.allow_negative_numbers(true).mut_subcommands(negatives)
}

fn main() -> ExitCode {
    use clap::{CommandFactory, FromArgMatches};
    // Rust ignores SIGPIPE, so printing into a closed pipe (`mimic status | head`) would
    // panic; as a Unix command, end quietly instead.
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to its default, before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let parsed = negatives(Cli::command()).try_get_matches().and_then(|m| Cli::from_arg_matches(&m));
    let cli = match parsed {
        Ok(c) => c,
        Err(e) => return usage_error(e),
    };
    let result = match cli.command {
        None => cli::tui::main(cli.tui),
        Some(Command::Evolve(a)) => cli::evolve::main(a),
        Some(Command::Trial(a)) => cli::trial::main(a),
        Some(Command::Export(a)) => cli::export::main(a),
        Some(Command::Bench(a)) => cli::bench::main(a),
        Some(Command::Replicate(a)) => cli::replicate::main(a),
        Some(Command::PostEval(a)) => cli::posteval::main(a),
        Some(Command::Eval(a)) => cli::eval::main(a),
        Some(Command::Status(a)) => cli::status::main(a),
        Some(Command::Choose(a)) => cli::choose::main(a),
        Some(Command::Tui(a)) => cli::tui::main(a),
        Some(Command::Slurm(a)) => cli::slurm::main(a),
        Some(Command::Merge(a)) => cli::merge::main(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            if matches!(e, mimic::Error::Stopped) {
                eprintln!("mimic: stopped by a signal; all finished work is checkpointed (continue with `mimic evolve --resume DIR`, or rerun the same replicate command)");
                return ExitCode::from(75);
            }
            eprintln!("mimic: error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}

/// clap's errors, in one line: its message, its tips, and where the help is. Help and
/// version requests print as clap prints them.
fn usage_error(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        // `mimic post-eval` without its subcommand: the help is the answer.
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            return ExitCode::from(2);
        }
        _ => {}
    }
    let text = e.render().to_string();
    // The first paragraph is the message (a list of missing arguments continues it on
    // indented lines); tips stand in paragraphs of their own.
    let mut parts: Vec<String> = vec![];
    let mut in_message = false;
    for line in text.lines().map(str::trim) {
        if let Some(m) = line.strip_prefix("error: ") {
            parts.push(m.to_string());
            in_message = true;
        } else if let Some(t) = line.strip_prefix("tip: ") {
            parts.push(t.to_string());
            in_message = false;
        } else if line.is_empty() {
            in_message = false;
        } else if in_message {
            if let Some(last) = parts.last_mut() {
                last.push(' ');
                last.push_str(line);
            }
        }
    }
    if parts.is_empty() {
        parts.push(text.lines().next().unwrap_or("bad arguments").to_string());
    }
    // The help of the deepest subcommand named on the command line.
    let mut cmd = <Cli as clap::CommandFactory>::command();
    let mut help = String::from("mimic");
    for a in std::env::args().skip(1) {
        let Some(sub) = cmd.find_subcommand(&a).cloned() else { break };
        help.push(' ');
        help.push_str(&a);
        cmd = sub;
    }
    help.push_str(" --help");
    eprintln!("mimic: error: {}; see `{help}`", parts.join("; "));
    ExitCode::from(2)
}
