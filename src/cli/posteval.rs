//! `mimic post-eval individual|social|sweep`: the §9 batteries on one genome.

use super::count;
use mimic::config::Kernel;
use mimic::genome_source::GenomeSource;
use mimic::io::{load_ron, write_atomic};
use mimic::posteval::partial::{self, Partial};
use mimic::posteval::{decision, individual, per_rep, report, social, sweep, Options, MAX_REPS};
use mimic::task::demo::Demonstrator;
use mimic::task::Behaviour;
use mimic::{Error, Model, Result};
use std::io::Write;
use std::path::{Path, PathBuf};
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
        #[arg(long, value_enum, default_value_t = Taught::Both)]
        behaviour: Taught,
        /// Add the two controls from the same taught demonstrators: the no-contact control
        /// (a ghost demonstrator) as S_control and a still demonstrator (motors at zero) as
        /// S_still.
        #[arg(long)]
        control: bool,
        /// A probe instead of the usual demonstrator: it drives for the first K steps of
        /// every demo-trial, then its motors are held at zero (0: still throughout).
        /// Not with --control, --chunk or --out-partial. The same as --demonstrator stop-K.
        #[arg(long, value_name = "K", conflicts_with = "control")]
        stop_after: Option<u32>,
        /// The demonstrator of every demo-trial: real (as trained), ghost, still, circle,
        /// walk or stop-K (docs/model.md, "Probe demonstrators"). Not with --control
        /// (which adds ghost and still beside the real one), --chunk or --out-partial.
        #[arg(long, value_name = "KIND", conflicts_with_all = ["control", "stop_after"])]
        demonstrator: Option<Demonstrator>,
        /// Also write one CSV row per behaviour × group × repetition here: its demo-trial
        /// (trained, demonstrator reached its goal, end distance) and its 8 copy-trials'
        /// classes (S, E3, E4, E5). The table is the same with or without it. Not with
        /// --chunk or --out-partial.
        #[arg(long, value_name = "FILE")]
        per_rep: Option<PathBuf>,
    },
    /// The decision table: after a real phototaxis or antiphototaxis demonstration, a
    /// ghost, a still, a circling and a random-walk probe, and a demonstrator that stops
    /// after K steps, the fraction of copy-trials ending in phototaxis, antiphototaxis or
    /// neither (95 % intervals), per condition, and the learnt rule in one sentence.
    Decision {
        #[command(flatten)]
        common: Common,
        /// The K of the stop-after-K rows, comma-separated [default: 1,2,5,10,15,20,30,60].
        #[arg(long, value_name = "K,K,…", value_delimiter = ',')]
        stops: Option<Vec<u32>>,
    },
    /// Figs. 6/7: copy success and forward/backward fractions per demo length L.
    Sweep {
        #[command(flatten)]
        common: Common,
        #[arg(long, value_enum, default_value_t = Taught::Both)]
        behaviour: Taught,
        /// Longest demo-trial, steps (L = 1..=max).
        #[arg(long, default_value = "30", allow_hyphen_values = true)]
        max_len: String,
        /// The demonstrator of the demo-trials: real (as trained), ghost, still, circle,
        /// walk or stop-K. Not with --chunk or --out-partial.
        #[arg(long, value_name = "KIND")]
        demonstrator: Option<Demonstrator>,
    },
}

#[derive(clap::Args)]
struct Common {
    #[arg(long, help = super::GENOME_HELP)]
    genome: PathBuf,
    /// Repetitions per evaluation group.
    #[arg(long, default_value = "1000", allow_hyphen_values = true)]
    reps: String,
    /// Seed of every trial condition (the same for any genome).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    #[command(flatten)]
    threads: super::Threads,
    /// Model settings (RON `Config`); default: the run's, or the SPEC defaults.
    #[arg(long)]
    config: Option<PathBuf>,
    /// The simulation kernel (scalar: libm's sincos/atan2; batched: mimic's vector ones;
    /// batched-f32: batched with the controller in f32);
    /// default: the run's or the config's, else batched-f32.
    #[arg(long)]
    kernel: Option<Kernel>,
    /// Also write the table as CSV here.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Evaluate only slice K of N of the repetitions (K in 0..N), e.g. 3/8 — one work unit
    /// of a battery spread over machines; needs --out-partial. `mimic merge` joins the slices.
    /// (Hyphen values are taken, so `-1/2` is refused by --chunk's own check, naming it.)
    #[arg(long, allow_hyphen_values = true)]
    chunk: Option<String>,
    /// Write this slice's counts here (RON) instead of printing the table. A file that
    /// already holds this slice means the work is done: nothing is evaluated again.
    #[arg(long)]
    out_partial: Option<PathBuf>,
    /// No progress on stderr.
    #[arg(long)]
    quiet: bool,
}

/// `--behaviour`: one of the two behaviours, or both.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum Taught {
    Anti,
    Photo,
    Both,
}

fn behaviours(t: Taught) -> Vec<Behaviour> {
    match t {
        Taught::Anti => vec![Behaviour::Antiphototaxis],
        Taught::Photo => vec![Behaviour::Phototaxis],
        Taught::Both => Behaviour::ALL.to_vec(),
    }
}

struct Loaded {
    model: Model,
    params: mimic::brain::CtrnnParams,
    opt: Options,
    label: String,
    genes: Vec<f64>,
}

fn load(c: &Common) -> Result<Loaded> {
    super::check_output("--csv", c.csv.as_deref())?;
    super::check_output("--out-partial", c.out_partial.as_deref())?;
    let reps = count("--reps", &c.reps, MAX_REPS as u64)? as u32;
    let threads = c.threads.get()?;
    let genome = GenomeSource::resolve(&c.genome)?;
    let model = Model::new(genome.settings(c.config.as_deref(), c.kernel)?)?;
    let genome = genome.genome;
    let params = genome.genes.decode(model.cfg.dt);
    Ok(Loaded {
        model,
        params,
        opt: Options { reps, seed: c.seed, threads },
        label: c.genome.display().to_string(),
        genes: genome.genes.genes().to_vec(),
    })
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

/// One slice of a battery to evaluate into a partial file.
struct Slice {
    file: PathBuf,
    header: Partial,
}

/// The slice asked by --chunk/--out-partial, if any; `Ok(None)` also when it is already done.
fn slice_of(c: &Common, l: &Loaded, kind: partial::Counts) -> Result<Option<Option<Slice>>> {
    let (k, n) = match (&c.chunk, &c.out_partial) {
        (None, None) => return Ok(None),
        (Some(_), None) => return Err(Error::input("--chunk needs --out-partial FILE (where the slice's counts go)")),
        (Some(s), Some(_)) => partial::parse_chunk(s)?,
        (None, Some(_)) => (0, 1),
    };
    if c.csv.is_some() {
        return Err(Error::input("--csv goes with the whole table: give it to `mimic merge`, not to a slice"));
    }
    if n > l.opt.reps {
        return Err(Error::input(format!("--chunk {k}/{n}: more chunks than --reps {}", l.opt.reps)));
    }
    let file = c.out_partial.clone().unwrap_or_default();
    let header = partial::new(l.label.clone(), l.genes.clone(), l.model.cfg.clone(), &l.opt, (k, n), kind);
    if file.exists() {
        let old: Partial = load_ron(&file, "partial result")?;
        if !old.same_unit(&header) {
            return Err(Error::input(format!(
                "{}: holds another slice or battery; remove it or choose another --out-partial",
                file.display()
            )));
        }
        if !c.quiet {
            eprintln!("{}: chunk {k}/{n} is already done", file.display());
        }
        return Ok(Some(None));
    }
    Ok(Some(Some(Slice { file, header })))
}

fn save_slice(c: &Common, s: Slice, counts: partial::Counts, t0: Instant) -> Result<()> {
    let p = Partial { counts, ..s.header };
    mimic::io::save_ron(&s.file, &p)?;
    if !c.quiet {
        eprintln!(
            "{}: chunk {}/{} (repetitions {}..{} of {}) in {:.1}s",
            s.file.display(),
            p.chunk,
            p.chunks,
            p.first_rep,
            p.end_rep,
            p.reps,
            t0.elapsed().as_secs_f64()
        );
    }
    Ok(())
}

pub fn main(a: Args) -> Result<()> {
    // SIGTERM/SIGINT: stop between work chunks with exit code 75; a slice is written only
    // when whole, so a stopped slice runs again from its start.
    let stop = super::stop_flag();
    let t0 = Instant::now();
    match a.battery {
        Battery::Individual { common } => {
            let l = load(&common)?;
            let pr = progress("individual", common.quiet);
            match slice_of(&common, &l, partial::Counts::Individual(vec![]))? {
                Some(None) => Ok(()),
                Some(Some(s)) => {
                    let r = partial::slice(l.opt.reps, s.header.chunk, s.header.chunks);
                    let c = individual::count(&l.model, &l.params, &l.opt, r, &stop, pr)?;
                    save_slice(&common, s, partial::Counts::Individual(c), t0)
                }
                None => {
                    let t = individual::run(&l.model, &l.params, &l.opt, &stop, pr)?;
                    finish(&common, report::table1(&t), Some(individual::csv(&t)), &l.label, t0)
                }
            }
        }
        Battery::Decision { common, stops } => {
            if common.chunk.is_some() || common.out_partial.is_some() {
                return Err(Error::input("the decision table runs on one machine: no --chunk or --out-partial"));
            }
            let l = load(&common)?;
            let stops = stops.unwrap_or_else(|| decision::STOPS.to_vec());
            if let Some(k) = stops.iter().find(|&&k| k > l.model.cfg.max_steps) {
                return Err(Error::input(format!(
                    "--stops {k}: a demo-trial has at most {} steps",
                    l.model.cfg.max_steps
                )));
            }
            let pr = progress("decision", common.quiet);
            let t = decision::run(&l.model, &l.params, &l.opt, &decision::kinds(&stops), &stop, pr)?;
            finish(&common, decision::text(&t), Some(decision::csv(&t)), &l.label, t0)
        }
        Battery::Social { common, behaviour, demonstrator: Some(who), .. } => {
            if common.chunk.is_some() || common.out_partial.is_some() {
                return Err(Error::input("--demonstrator runs on one machine: no --chunk or --out-partial"));
            }
            let l = load(&common)?;
            let pr = progress("social", common.quiet);
            let bs = behaviours(behaviour);
            let spec = social::Spec { behaviours: &bs, demonstrator: who, control: false };
            let t = social::run(&l.model, &l.params, &l.opt, spec, &stop, pr)?;
            finish(&common, report::table2(&t), Some(social::csv(&t)), &l.label, t0)
        }
        Battery::Social { common, behaviour, control, stop_after, per_rep: Some(file), .. } => {
            if common.chunk.is_some() || common.out_partial.is_some() {
                return Err(Error::input("--per-rep runs on one machine: no --chunk or --out-partial"));
            }
            super::check_output("--per-rep", Some(&file))?;
            let l = load(&common)?;
            let bs = behaviours(behaviour);
            let demonstrator = stop_after.map_or(Demonstrator::Real, Demonstrator::StopsAfter);
            let spec = social::Spec { behaviours: &bs, demonstrator, control };
            let pr = progress("social", common.quiet);
            let (t, out) = social::run_with_outcomes(&l.model, &l.params, &l.opt, spec, &stop, pr)?;
            write_atomic(&file, per_rep::csv(&l.opt, spec, &out, l.model.cfg.follow_cm).as_bytes())?;
            finish(&common, report::table2(&t), Some(social::csv(&t)), &l.label, t0)
        }
        Battery::Social { common, behaviour, stop_after: Some(k), .. } => {
            if common.chunk.is_some() || common.out_partial.is_some() {
                return Err(Error::input("--stop-after runs on one machine: no --chunk or --out-partial"));
            }
            let l = load(&common)?;
            let who = Demonstrator::StopsAfter(k);
            let pr = progress("social", common.quiet);
            let bs = behaviours(behaviour);
            let spec = social::Spec { behaviours: &bs, demonstrator: who, control: false };
            let t = social::run(&l.model, &l.params, &l.opt, spec, &stop, pr)?;
            finish(&common, report::table2(&t), Some(social::csv(&t)), &l.label, t0)
        }
        Battery::Social { common, behaviour, control, stop_after: None, per_rep: None, .. } => {
            let l = load(&common)?;
            let bs = behaviours(behaviour);
            let pr = progress("social", common.quiet);
            let spec = social::Spec { behaviours: &bs, control, ..Default::default() };
            let kind = |counts: &[social::GroupCounts]| partial::Counts::social(spec, counts);
            match slice_of(&common, &l, kind(&[]))? {
                Some(None) => Ok(()),
                Some(Some(s)) => {
                    let r = partial::slice(l.opt.reps, s.header.chunk, s.header.chunks);
                    let c = social::count(&l.model, &l.params, &l.opt, spec, r, &stop, pr)?;
                    save_slice(&common, s, kind(&c), t0)
                }
                None => {
                    let t = social::run(&l.model, &l.params, &l.opt, spec, &stop, pr)?;
                    finish(&common, report::table2(&t), Some(social::csv(&t)), &l.label, t0)
                }
            }
        }
        Battery::Sweep { common, behaviour, max_len, demonstrator: Some(who) } => {
            if common.chunk.is_some() || common.out_partial.is_some() {
                return Err(Error::input("--demonstrator runs on one machine: no --chunk or --out-partial"));
            }
            let l = load(&common)?;
            let max = count("--max-len", &max_len, l.model.cfg.max_steps as u64)? as u32;
            let bs = behaviours(behaviour);
            let pr = progress("sweep", common.quiet);
            let t = sweep::run_with(&l.model, &l.params, &l.opt, &bs, max, who, &stop, pr)?;
            finish(&common, report::sweep(&t), Some(sweep::csv(&t)), &l.label, t0)
        }
        Battery::Sweep { common, behaviour, max_len, demonstrator: None } => {
            let l = load(&common)?;
            let max = count("--max-len", &max_len, l.model.cfg.max_steps as u64)? as u32;
            let bs = behaviours(behaviour);
            let pr = progress("sweep", common.quiet);
            let kind = |counts| partial::Counts::Sweep { behaviours: bs.clone(), max_len: max, counts };
            match slice_of(&common, &l, kind(vec![]))? {
                Some(None) => Ok(()),
                Some(Some(s)) => {
                    let r = partial::slice(l.opt.reps, s.header.chunk, s.header.chunks);
                    let spec = sweep::Spec { behaviours: &bs, max_len: max };
                    let c = sweep::count(&l.model, &l.params, &l.opt, spec, r, &stop, pr)?;
                    save_slice(&common, s, kind(c), t0)
                }
                None => {
                    let t = sweep::run(&l.model, &l.params, &l.opt, &bs, max, &stop, pr)?;
                    finish(&common, report::sweep(&t), Some(sweep::csv(&t)), &l.label, t0)
                }
            }
        }
    }
}
