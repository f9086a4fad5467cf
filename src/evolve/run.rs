//! A run: start or resume a run directory, evaluate generations in parallel, breed,
//! checkpoint after every generation, report progress. The CLI and the TUI's
//! background runs both call this.

use super::ga;
use super::jobs::{self, Evaluation};
use super::store::{
    Checkpoint, GenomeFile, HistoryRow, RunDir, RunInfo, BEST_FILE, CHECKPOINT_FILE, FORMAT_VERSION, RUN_FILE,
};
use crate::brain::Genome;
use crate::config::Config;
use crate::error::{Error, Result};
use crate::model::Model;
use crate::phase::Phase;
use crate::rng::{stream, Purpose};
use crate::task::demo::Demonstrator;
use crate::task::{phase1, phase2};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// What a new run is.
#[derive(Clone, Debug)]
pub struct RunSpec {
    /// The phase to evolve.
    pub phase: Phase,
    /// The run's base seed: every stream of the run (set-ups, noise, breeding) derives from it.
    pub seed: u64,
    /// Generations to evaluate in total.
    pub generations: u32,
    /// The settings to evolve with (saved in run.ron).
    pub config: Config,
    /// Phase 2: the genome whose mutants form generation 0 (none for phase 1).
    pub seed_genome: Option<GenomeFile>,
}

/// One generation's report.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    /// The generation just evaluated (0-based).
    pub generation: u32,
    /// Generations the run evaluates in total.
    pub generations: u32,
    /// The generation's best fitness.
    pub best: f64,
    /// The generation's mean fitness.
    pub mean: f64,
    /// The generation's worst fitness.
    pub worst: f64,
    /// Wall-clock seconds the generation took.
    pub seconds: f64,
    /// Estimated seconds to the run's end, at the pace of the last (up to) 10 generations.
    pub eta_seconds: f64,
}

impl Progress {
    /// The report as one line of text (`gen 5/100 best … ETA 3m20s`), as `mimic evolve` prints it.
    pub fn line(&self) -> String {
        format!(
            "gen {:>5}/{:<5} best {:.4} mean {:.4} worst {:.4}  {:.2}s  ETA {}",
            self.generation,
            self.generations,
            self.best,
            self.mean,
            self.worst,
            self.seconds,
            human_duration(self.eta_seconds)
        )
    }
}

/// A duration of `s` seconds, rounded, as `1h05m` or `3m20s` (negative counts as 0).
pub fn human_duration(s: f64) -> String {
    let s = s.max(0.0).round() as u64;
    if s >= 3600 {
        format!("{}h{:02}m", s / 3600, (s % 3600) / 60)
    } else {
        format!("{}m{:02}s", s / 60, s % 60)
    }
}

/// Creates a run directory: a checkpoint holding generation 0, an empty history, and
/// last `run.ron`, whose rename makes the directory a run. Refuses a directory that holds
/// a run, or files of one without its `run.ron` — unless they are what an interrupted
/// creation leaves (a generation-0 checkpoint, no history rows, no best genome), which
/// holds nothing that is not made again from the seed.
pub fn create(dir: &RunDir, spec: &RunSpec) -> Result<()> {
    if dir.exists() {
        return Err(Error::input(format!(
            "{}: already holds a run; continue it with `mimic evolve --resume {}` or choose another --out",
            dir.path.display(),
            dir.path.display()
        )));
    }
    let present: Vec<&str> =
        [CHECKPOINT_FILE, super::store::HISTORY_FILE, BEST_FILE].into_iter().filter(|f| dir.file(f).exists()).collect();
    if !present.is_empty() && !interrupted_creation(dir) {
        return Err(Error::input(format!(
            "{}: holds files of a run ({}) but no {RUN_FILE}: a damaged run; move them away or choose another --out",
            dir.path.display(),
            present.join(", ")
        )));
    }
    match (spec.phase, &spec.seed_genome) {
        (Phase::Two, None) => return Err(Error::input("phase 2 needs --seed-genome FILE")),
        (Phase::One, Some(_)) => {
            return Err(Error::input("--seed-genome is for phase 2; phase 1 starts from random genomes"))
        }
        (Phase::Two, Some(g)) if g.phase == Some(Phase::Two) => {
            return Err(Error::input(
                "the seed genome is a phase-2 genome; phase 2 starts from mutants of a phase-1 genome",
            ))
        }
        _ => {}
    }
    let model = Model::new(spec.config.clone())?;
    let info = RunInfo {
        format: FORMAT_VERSION,
        mimic_version: env!("CARGO_PKG_VERSION").to_string(),
        phase: spec.phase,
        seed: spec.seed,
        generations: spec.generations,
        seed_genome: spec.seed_genome.clone(),
        config: spec.config.clone(),
    };
    let n = model.cfg.population;
    let population: Vec<Genome> = match &spec.seed_genome {
        None => {
            (0..n).map(|k| ga::random_genome(&mut stream(spec.seed, Purpose::InitialPopulation, &[k as u64]))).collect()
        }
        Some(g) => ga::mutants(&model.cfg, &g.genes, n, &mut stream(spec.seed, Purpose::SeedMutants, &[])),
    };
    let cp = Checkpoint {
        format: FORMAT_VERSION,
        phase: spec.phase,
        seed: spec.seed,
        generations_done: 0,
        population,
        last_fitness: vec![],
        best: None,
        seal: None,
    };
    let mut cp = cp;
    cp.seal(&spec.config);
    let write = || -> Result<()> {
        std::fs::create_dir_all(&dir.path).map_err(|e| Error::io(&dir.path, e))?;
        crate::io::save_ron(&dir.file(CHECKPOINT_FILE), &cp)?;
        dir.save_history(&[])?;
        crate::io::save_ron(&dir.file(RUN_FILE), &info)
    };
    write().map_err(|e| match e {
        // A write that failed (a full disk): the file the user knows, and how to go on. An
        // interrupted creation is started again by the same command.
        e @ Error::Io { .. } => Error::system(format!(
            "{e}; the run {} was not created yet: once that is fixed, give the same command again",
            dir.path.display()
        )),
        e => e,
    })
}

/// Whether the run files in `dir` (it has no `run.ron`) are an interrupted creation's: no
/// best genome, a history.csv that is empty or exactly the header, and a checkpoint (if any) that is
/// unreadable — cut by the kill — or at generation 0.
fn interrupted_creation(dir: &RunDir) -> bool {
    if dir.file(BEST_FILE).exists() {
        return false;
    }
    // History is written whole (temp file and rename): what a creation leaves is the
    // header alone. Any other history.csv (a row, or some other file of that name) is
    // not ours to overwrite.
    if let Ok(text) = std::fs::read_to_string(dir.file(super::store::HISTORY_FILE)) {
        if !text.trim().is_empty() && text.trim() != super::store::HISTORY_HEADER {
            return false;
        }
    } else if dir.file(super::store::HISTORY_FILE).exists() {
        return false;
    }
    match std::fs::read_to_string(dir.file(CHECKPOINT_FILE)) {
        Err(_) => !dir.file(CHECKPOINT_FILE).exists(),
        Ok(text) => ron::from_str::<Checkpoint>(&text).is_ok_and(|c| c.generations_done == 0),
    }
}

/// The fitness genome `index` of generation `generation` was given (the same as its entry
/// in `evaluate_generation`).
pub(crate) fn fitness_of(model: &Model, info: &RunInfo, genome: &Genome, generation: u32, index: usize) -> f64 {
    let (seed, g, i) = (info.seed, generation as u64, index as u64);
    let salt = if model.cfg.shared_setups { 0 } else { i + 1 };
    match info.phase {
        Phase::One => phase1::evaluate(model, genome, &phase1::setups(model, seed, g, salt), seed, g, i),
        Phase::Two => phase2::evaluate(model, genome, &phase2::Setups::new(model, seed, g, salt), seed, g, i).fitness,
    }
}

/// The environment variable that lets a run resume although this build gives its last
/// elite another fitness than the run recorded (see `check_same_bits`).
pub(crate) const ALLOW_OTHER_BITS: &str = "MIMIC_ALLOW_OTHER_BITS";

/// Before a resume: the best genome of the last generation is carried unchanged into the
/// checkpoint's population (the elite), so evaluating it again must give the fitness the
/// run recorded for it, bit for bit. If it does not, this build (or this machine's libm)
/// evaluates differently from the one that wrote the run, and going on would mix two
/// models in one run — refused with a message naming the run, unless `ALLOW_OTHER_BITS=1`.
pub(crate) fn check_same_bits(dir: &RunDir, model: &Model, info: &RunInfo, cp: &Checkpoint) -> Result<()> {
    if cp.generations_done == 0 || model.cfg.elite == 0 || cp.last_fitness.is_empty() || cp.population.is_empty() {
        return Ok(());
    }
    let best = ga::ranking(&cp.last_fitness)[0];
    let recorded = cp.last_fitness[best];
    let now = fitness_of(model, info, &cp.population[0], cp.generations_done - 1, best);
    if now.to_bits() == recorded.to_bits() || std::env::var(ALLOW_OTHER_BITS).is_ok_and(|v| v == "1") {
        return Ok(());
    }
    Err(Error::input(format!(
        "{}: this build of mimic evaluates the run's last best genome to {now:?}, but the run recorded {recorded:?} \
         (generation {}); it was written by mimic {} and another build or another libm would mix two models in one \
         run. Resume it with the build that wrote it, start a new run, or set {ALLOW_OTHER_BITS}=1 to go on anyway",
        dir.path.display(),
        cp.generations_done - 1,
        info.mimic_version
    )))
}

/// Fitness of every genome of one generation, in population order. Streams are keyed
/// by (seed, generation, genome index, trial), so the result is the same for any pool.
pub(crate) fn evaluate_generation(
    model: &Model,
    info: &RunInfo,
    pop: &[Genome],
    generation: u32,
    pool: &rayon::ThreadPool,
) -> Vec<f64> {
    let shared = model.cfg.shared_setups;
    let evals: Vec<Evaluation> = pop
        .iter()
        .enumerate()
        .map(|(i, genome)| Evaluation {
            genome,
            generation: generation as u64,
            index: i as u64,
            salt: if shared { 0 } else { i as u64 + 1 },
        })
        .collect();
    pool.install(|| jobs::fitnesses(model, info.phase, info.seed, &evals, Demonstrator::Real))
}

/// A rayon pool of `threads` worker threads (named `mimic-eval-N`) for evaluating generations.
pub fn pool(threads: usize) -> Result<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(|i| format!("mimic-eval-{i}"))
        .build()
        .map_err(|e| Error::system(format!("cannot start {threads} threads: {e}")))
}

/// Runs generations until `info.generations` (or `until`, if given, is reached) or
/// `stop` is set. Checkpoints after every generation; calls `report` after each.
pub fn run(
    dir: &RunDir,
    threads: usize,
    until: Option<u32>,
    stop: &AtomicBool,
    report: impl FnMut(&Progress),
) -> Result<Checkpoint> {
    run_partial(dir, threads, until, None, stop, report)
}

/// As `run`, but also pauses (returns Ok) once `pause_at` generations are done, without
/// changing the run's target: pipelines use it to advance many runs in turn.
pub(crate) fn run_partial(
    dir: &RunDir,
    threads: usize,
    until: Option<u32>,
    pause_at: Option<u32>,
    stop: &AtomicBool,
    mut report: impl FnMut(&Progress),
) -> Result<Checkpoint> {
    let mut info = dir.load_info()?;
    let mut lock = dir.lock()?;
    let model = Model::new(info.config.clone()).map_err(|e| e.context(dir.file(RUN_FILE).display()))?;
    let cp = dir.load_checkpoint(&info)?;
    let go_on = std::env::var(ALLOW_OTHER_BITS).is_ok_and(|v| v == "1");
    if let Some(what) = cp.tampering(&info).filter(|_| !go_on) {
        return Err(Error::input(format!(
            "{}: {what}; put it back as it was, start a new run, or set {ALLOW_OTHER_BITS}=1 to go on anyway",
            dir.path.display()
        )));
    }
    check_same_bits(dir, &model, &info, &cp)?;
    let history = dir.load_history(cp.generations_done)?;
    crate::io::mark_lock_owner(&mut lock);
    let r = evolve(dir, &mut info, until, pause_at, cp, history, &model, threads, stop, &mut report);
    // The clean-stop record `mimic status` reads (a run gone without one was killed).
    match &r {
        Ok(cp) if cp.generations_done >= info.generations => crate::io::mark_lock_end(&mut lock, "done"),
        Ok(_) => crate::io::mark_lock_end(&mut lock, "paused"),
        Err(Error::Stopped) => crate::io::mark_lock_end(&mut lock, "stopped"),
        Err(_) => {}
    }
    r.map_err(|e| match e {
        // A write that failed (a full disk): the file the user knows, and how to go on.
        e @ Error::Io { .. } => Error::system(format!(
            "{e}; the last checkpoint stands: once that is fixed, resume with `mimic evolve --resume {}`",
            dir.path.display()
        )),
        e => e,
    })
}

/// The generations of `run_partial`, once the run's lock is taken and marked.
#[allow(clippy::too_many_arguments)] // run_partial's own state, handed over once
fn evolve(
    dir: &RunDir,
    info: &mut RunInfo,
    until: Option<u32>,
    pause_at: Option<u32>,
    mut cp: Checkpoint,
    mut history: Vec<HistoryRow>,
    model: &Model,
    threads: usize,
    stop: &AtomicBool,
    report: &mut impl FnMut(&Progress),
) -> Result<Checkpoint> {
    if let Some(u) = until {
        if u != info.generations {
            info.generations = u;
            crate::io::save_ron(&dir.file(RUN_FILE), &*info)?;
        }
    }
    let pool = pool(threads)?;
    let mut recent: Vec<f64> = history.iter().rev().take(10).map(|r| r.seconds).collect();
    let end = pause_at.map_or(info.generations, |p| p.min(info.generations));
    while cp.generations_done < end {
        if stop.load(Ordering::Relaxed) {
            return Err(Error::Stopped);
        }
        let t0 = Instant::now();
        let g = cp.generations_done;
        let fitness = evaluate_generation(model, info, &cp.population, g, &pool);
        let order = ga::ranking(&fitness);
        let (best, worst) = (fitness[order[0]], fitness[*order.last().unwrap()]);
        let mean = fitness.iter().sum::<f64>() / fitness.len() as f64;
        if cp.best.as_ref().is_none_or(|b| b.fitness.unwrap_or(f64::MIN) < best) {
            cp.best = Some(GenomeFile {
                genes: cp.population[order[0]].clone(),
                fitness: Some(best),
                generation: Some(g),
                phase: Some(info.phase),
                note: format!("best of run seed {} phase {} at generation {g}", info.seed, info.phase),
            });
        }
        let next = ga::next_generation(
            &model.cfg,
            &cp.population,
            &fitness,
            &mut stream(info.seed, Purpose::Breeding, &[g as u64]),
        );
        cp.population = next;
        cp.last_fitness = fitness;
        cp.generations_done = g + 1;
        let seconds = t0.elapsed().as_secs_f64();
        history.push(HistoryRow { generation: g, best, mean, worst, seconds });
        dir.save_history(&history)?;
        if let Some(b) = &cp.best {
            crate::io::save_ron(&dir.file(BEST_FILE), b)?;
        }
        cp.seal(&info.config);
        crate::io::save_ron(&dir.file(CHECKPOINT_FILE), &cp)?;
        recent.insert(0, seconds);
        recent.truncate(10);
        let per = recent.iter().sum::<f64>() / recent.len() as f64;
        report(&Progress {
            generation: g,
            generations: info.generations,
            best,
            mean,
            worst,
            seconds,
            eta_seconds: per * (info.generations - cp.generations_done) as f64,
        });
    }
    Ok(cp)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::evolve::ga;

    /// Phase 2 starts from mutants of a phase-1 genome (docs/model.md, "Start"): a
    /// phase-2 genome is refused before anything is written, whichever face asks.
    #[test]
    fn a_phase_2_run_is_not_seeded_with_a_phase_2_genome() {
        let t = tempfile::tempdir().unwrap();
        let genome = |phase| GenomeFile {
            genes: ga::random_genome(&mut stream(3, Purpose::InitialPopulation, &[0])),
            fitness: None,
            generation: None,
            phase,
            note: String::new(),
        };
        let spec =
            |g| RunSpec { phase: Phase::Two, seed: 1, generations: 1, config: Config::default(), seed_genome: Some(g) };
        let dir = RunDir::new(t.path().join("p2"));
        let e = create(&dir, &spec(genome(Some(Phase::Two)))).unwrap_err().to_string();
        assert!(e.contains("phase-2 genome") && e.contains("phase-1"), "{e}");
        assert!(!dir.path.exists());
        create(&dir, &spec(genome(Some(Phase::One)))).unwrap();
        assert!(dir.file(RUN_FILE).exists());
    }
}
