//! `mimic post-eval individual|social|sweep`: the §9 batteries on one genome.

use mimic::evolve::store::{load_genome, load_ron, write_atomic, RunDir, BEST_FILE};
use mimic::posteval::{individual, report, social, sweep, Options, MAX_REPS};
use mimic::task::Behaviour;
use mimic::{Config, Error, Model, Result};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::time::Instant;

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    battery: Battery,
}

#[derive(clap::Subcommand)]
enum Battery {
    /// Table 1: individual learning, light in front (F) and behind (B).
    Individual {
        #[command(flatten)]
        common: Common,
    },
    /// Table 2: social learning per group FL FR BL BR (S, E3, E4, E5).
    Social {
        #[command(flatten)]
        common: Common,
        /// Which behaviour the demonstrator is taught: anti, photo or both.
        #[arg(long, default_value = "both", value_parser = ["anti", "photo", "both"])]
        behaviour: String,
        /// Add the no-contact control (ghost demonstrator) as S_control.
        #[arg(long)]
        control: bool,
    },
    /// Figs. 6/7: copy success and forward/backward fractions per demo length L.
    Sweep {
        #[command(flatten)]
        common: Common,
        #[arg(long, default_value = "both", value_parser = ["anti", "photo", "both"])]
        behaviour: String,
        /// Longest demo-trial, steps (L = 1..=max).
        #[arg(long, default_value = "30", allow_hyphen_values = true)]
        max_len: String,
    },
}

#[derive(clap::Args)]
struct Common {
    /// Genome file (RON), or a run directory (its best.ron and its settings).
    #[arg(long)]
    genome: PathBuf,
    /// Repetitions per evaluation group.
    #[arg(long, default_value = "1000", allow_hyphen_values = true)]
    reps: String,
    /// Seed of every trial condition (the same for any genome).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Worker threads (results do not depend on it).
    #[arg(long, allow_hyphen_values = true)]
    threads: Option<String>,
    /// Model settings (RON `Config`); default: the run's, or the SPEC defaults.
    #[arg(long)]
    config: Option<PathBuf>,
    /// Also write the table as CSV here.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// No progress on stderr.
    #[arg(long)]
    quiet: bool,
}

/// A whole number for `flag` in 1..=max, one clear line otherwise.
fn count(flag: &str, text: &str, max: u64) -> Result<u64> {
    match text.trim().parse::<i128>() {
        Ok(v) if v >= 1 && v <= max as i128 => Ok(v as u64),
        Ok(v) => Err(Error::input(format!("{flag} must be in 1..={max}, not {v}"))),
        Err(_) => Err(Error::input(format!("{flag} must be a whole number in 1..={max}, not {text:?}"))),
    }
}

fn behaviours(s: &str) -> Vec<Behaviour> {
    match s {
        "anti" => vec![Behaviour::Antiphototaxis],
        "photo" => vec![Behaviour::Phototaxis],
        _ => vec![Behaviour::Phototaxis, Behaviour::Antiphototaxis],
    }
}

struct Loaded {
    model: Model,
    params: mimic::brain::CtrnnParams,
    opt: Options,
    label: String,
}

fn load(c: &Common) -> Result<Loaded> {
    let reps = count("--reps", &c.reps, MAX_REPS as u64)? as u32;
    let threads = match &c.threads {
        Some(t) => count("--threads", t, 1024)? as usize,
        None => super::default_threads(),
    };
    let (genome, run_cfg) = if c.genome.is_dir() {
        let dir = RunDir::new(&c.genome);
        let info = dir.load_info()?;
        let best = dir.file(BEST_FILE);
        if !best.exists() {
            return Err(Error::input(format!("{}: run has no {BEST_FILE} yet", c.genome.display())));
        }
        (load_genome(&best)?, Some(info.config))
    } else {
        (load_genome(&c.genome)?, None)
    };
    let cfg: Config = match (&c.config, run_cfg) {
        (Some(p), _) => load_ron(p, "config")?,
        (None, Some(rc)) => rc,
        (None, None) => Config::default(),
    };
    let model = Model::new(cfg).map_err(Error::input)?;
    let params = genome.genes.decode(model.cfg.dt);
    Ok(Loaded { model, params, opt: Options { reps, seed: c.seed, threads }, label: c.genome.display().to_string() })
}

/// A progress printer for stderr: at most ~4 updates a second, one line rewritten.
fn progress(name: &'static str, quiet: bool) -> impl FnMut(u64, u64) {
    let t0 = Instant::now();
    let mut last = 0.0f64;
    move |done, total| {
        if quiet {
            return;
        }
        let el = t0.elapsed().as_secs_f64();
        if done < total && el - last < 0.25 {
            return;
        }
        last = el;
        let eta = if done > 0 { el * (total - done) as f64 / done as f64 } else { 0.0 };
        eprint!("\r{name}: {done}/{total} ({:.0}%)  {el:.1}s  ETA {:.0}s   ", 100.0 * done as f64 / total as f64, eta);
        if done == total {
            eprintln!();
        }
        let _ = std::io::stderr().flush();
    }
}

fn finish(c: &Common, text: String, csv: Option<String>, label: &str, t0: Instant) -> Result<()> {
    print!("{text}");
    if let (Some(path), Some(body)) = (&c.csv, csv) {
        write_atomic(Path::new(path), body.as_bytes())?;
    }
    if !c.quiet {
        eprintln!("{label}: {:.1}s", t0.elapsed().as_secs_f64());
    }
    Ok(())
}

pub fn main(a: Args) -> Result<()> {
    let stop = AtomicBool::new(false);
    let t0 = Instant::now();
    match a.battery {
        Battery::Individual { common } => {
            let l = load(&common)?;
            let t = individual::run(&l.model, &l.params, &l.opt, &stop, progress("individual", common.quiet))?;
            finish(&common, report::table1(&t), Some(individual::csv(&t)), &l.label, t0)
        }
        Battery::Social { common, behaviour, control } => {
            let l = load(&common)?;
            let bs = behaviours(&behaviour);
            let t = social::run(&l.model, &l.params, &l.opt, &bs, control, &stop, progress("social", common.quiet))?;
            finish(&common, report::table2(&t), Some(social::csv(&t)), &l.label, t0)
        }
        Battery::Sweep { common, behaviour, max_len } => {
            let l = load(&common)?;
            let max = count("--max-len", &max_len, l.model.cfg.max_steps as u64)? as u32;
            let bs = behaviours(&behaviour);
            let t = sweep::run(&l.model, &l.params, &l.opt, &bs, max, &stop, progress("sweep", common.quiet))?;
            finish(&common, report::sweep(&t), Some(sweep::csv(&t)), &l.label, t0)
        }
    }
}
