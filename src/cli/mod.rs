//! Handlers of the headless commands: each turns parsed flags into core calls.
pub mod bench;
pub mod choose;
pub mod eval;
pub mod evolve;
pub mod export;
pub mod merge;
pub mod posteval;
pub mod replicate;
pub mod slurm;
pub mod status;
pub mod trial;
pub mod trial_social;
pub mod tui;

use clap::builder::{PossibleValuesParser, TypedValueParser};
use mimic::task::{Behaviour, Condition};
use mimic::{Error, Result};

/// A core enum read by its `FromStr` from one of its `names`, which clap lists as the
/// possible values in `--help` and in the error for any other value.
fn by_name<T>(names: impl IntoIterator<Item = &'static str>) -> impl TypedValueParser<Value = T>
where
    T: std::str::FromStr + Clone + Send + Sync + 'static,
    T::Err: std::fmt::Debug,
{
    PossibleValuesParser::new(names).map(|name| name.parse::<T>().expect("a possible value parses"))
}

/// `--behaviour`, `--social`: photo or anti ([`Behaviour::name`]).
pub fn behaviour() -> impl TypedValueParser<Value = Behaviour> {
    by_name(Behaviour::ALL.map(Behaviour::name))
}

/// `--condition`: FL, FR, BL or BR ([`Condition::name`]; with `ignore_case`, either case).
pub fn condition() -> impl TypedValueParser<Value = Condition> {
    by_name(Condition::ALL.map(|c| c.name()))
}

/// A whole number for `flag` in 1..=max, one clear line otherwise.
pub fn count(flag: &str, text: &str, max: u64) -> Result<u64> {
    match text.trim().parse::<i128>() {
        Ok(v) if v >= 1 && v <= max as i128 => Ok(v as u64),
        Ok(v) => Err(Error::input(format!("{flag} must be in 1..={max}, not {v}"))),
        Err(_) => Err(Error::input(format!("{flag} must be a whole number in 1..={max}, not {text:?}"))),
    }
}

/// `--threads`, the one flag of every command that works in parallel (flattened into
/// its arguments): read as text, so that a bad value, negative or not a number, gets
/// `count`'s line like any other count.
#[derive(clap::Args)]
pub struct Threads {
    /// Worker threads (results do not depend on it); default: all cores.
    #[arg(long, allow_hyphen_values = true)]
    threads: Option<String>,
}

impl Threads {
    /// The thread count: a whole number in 1..=1024, or all cores when not given.
    pub fn get(&self) -> Result<usize> {
        match &self.threads {
            Some(t) => Ok(count("--threads", t, 1024)? as usize),
            None => Ok(std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)),
        }
    }
}

/// `--genome`'s help, the same for every command that takes a genome
/// (`mimic::genome_source::GenomeSource::resolve` reads it).
pub const GENOME_HELP: &str = "Genome file (RON; inside a run directory with its run.ron's settings, inside a replication with the replication's settings of the phase it records, else the defaults), a run directory (its best.ron, with its run.ron's settings), or a replication's agent file (phase2/run-NN/agent.ron, batteries/agent-K.ron, with the replication's phase-2 settings); --config replaces those settings";

/// An output file flag, checked before any work: not a directory, and not under a file.
/// (A missing parent directory is made when the file is written.)
pub fn check_output(flag: &str, path: Option<&std::path::Path>) -> Result<()> {
    let Some(p) = path else { return Ok(()) };
    if p.is_dir() {
        return Err(Error::input(format!("{flag} {}: is a directory; give a file path", p.display())));
    }
    if let Some(parent) = p.ancestors().skip(1).find(|a| !a.as_os_str().is_empty() && a.exists()) {
        if !parent.is_dir() {
            return Err(Error::input(format!(
                "{flag} {}: {} is a file, not a directory",
                p.display(),
                parent.display()
            )));
        }
    }
    Ok(())
}

/// A flag set by SIGTERM or SIGINT, or by SIGHUP (the terminal or the SSH link went away)
/// unless the process was started to ignore it (`nohup`): long commands finish the
/// generation (or chunk) under way, checkpoint, record a clean stop and exit with code 75
/// so a scheduler knows the work is not done.
pub fn stop_flag() -> std::sync::Arc<std::sync::atomic::AtomicBool> {
    let flag = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let hup = (!ignored(signal_hook::consts::SIGHUP)).then_some(signal_hook::consts::SIGHUP);
    for sig in [signal_hook::consts::SIGTERM, signal_hook::consts::SIGINT].into_iter().chain(hup) {
        // A second signal kills at once (files are atomic, so nothing is half-written).
        let _ = signal_hook::flag::register_conditional_shutdown(sig, 130, flag.clone());
        let _ = signal_hook::flag::register(sig, flag.clone());
    }
    flag
}

/// Whether `sig` is ignored in this process (`nohup` ignores SIGHUP): a handler installed
/// over it would undo what the user asked for.
fn ignored(sig: libc::c_int) -> bool {
    // SAFETY: sigaction with a null new action only reads the current one into `old`.
    unsafe {
        let mut old: libc::sigaction = std::mem::zeroed();
        libc::sigaction(sig, std::ptr::null(), &mut old) == 0 && old.sa_sigaction == libc::SIG_IGN
    }
}

#[cfg(test)]
mod tests {
    use clap::builder::TypedValueParser;
    use mimic::task::{Behaviour, Condition};

    fn parse<T>(p: impl TypedValueParser<Value = T>, text: &str) -> Option<T> {
        let arg = clap::Arg::new("x").ignore_case(true);
        p.parse_ref(&clap::Command::new("t"), Some(&arg), std::ffi::OsStr::new(text)).ok()
    }

    fn names<T>(p: impl TypedValueParser<Value = T>) -> Vec<String> {
        p.possible_values().unwrap().map(|v| v.get_name().to_string()).collect()
    }

    #[test]
    fn the_clis_names_are_the_types_names() {
        assert_eq!(names(super::behaviour()), Behaviour::ALL.map(|b| b.name().to_string()));
        assert_eq!(names(super::condition()), Condition::ALL.map(|c| c.name().to_string()));
        for b in Behaviour::ALL {
            assert_eq!(parse(super::behaviour(), b.name()), Some(b));
        }
        for c in Condition::ALL {
            assert_eq!(parse(super::condition(), &c.name().to_lowercase()), Some(c));
        }
        assert_eq!(parse(super::behaviour(), "both"), None);
    }
}
