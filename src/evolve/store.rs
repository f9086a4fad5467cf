//! Run directories and saved files: `run.ron` (all settings), `history.csv`,
//! `checkpoint.ron` (everything a bit-identical resume needs), `best.ron`, and genome
//! and config files. Every file is written through `crate::io` (a temp file and a
//! rename), so a kill never leaves a half-written file.

use crate::brain::Genome;
use crate::config::Config;
use crate::error::{Error, Result};
use crate::io::{lock_file, read_text, ron_error, write_atomic};
use crate::phase::Phase;
use serde::{de::DeserializeOwned, Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Bumped whenever saved files or the model change meaning.
pub const FORMAT_VERSION: u32 = 1;
/// A run directory's description file ([`RunInfo`]), written once at its start.
pub const RUN_FILE: &str = "run.ron";
/// A run directory's state after its last completed generation ([`Checkpoint`]), rewritten each
/// generation.
pub const CHECKPOINT_FILE: &str = "checkpoint.ron";
/// A run directory's per-generation log ([`HistoryRow`]s under [`HISTORY_HEADER`]).
pub const HISTORY_FILE: &str = "history.csv";
/// A run directory's best genome so far ([`GenomeFile`]), rewritten each generation.
pub const BEST_FILE: &str = "best.ron";
/// history.csv's header line: generation, best, mean and worst fitness, and the generation's
/// seconds.
pub const HISTORY_HEADER: &str = "generation,best,mean,worst,seconds";

/// A saved genome (a champion, a run's best, a seeding genome). An unknown field is
/// refused, as in configs: a typo (`fitnes:`) must not be dropped silently.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GenomeFile {
    /// The 69 genes ([`Genome`]).
    pub genes: Genome,
    /// Its fitness when it was saved (what the run scored it), if known.
    #[serde(default)]
    pub fitness: Option<f64>,
    /// The generation it was found in (0-based), if known.
    #[serde(default)]
    pub generation: Option<u32>,
    /// The phase it was evolved in, if known.
    #[serde(default)]
    pub phase: Option<Phase>,
    /// Free text saying where it comes from (empty if nothing).
    #[serde(default)]
    pub note: String,
}

/// `run.ron`: what the run is, written once at its start.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunInfo {
    pub(crate) format: u32,
    pub(crate) mimic_version: String,
    /// The phase the run evolves: 1 (individual learning) or 2 (social learning).
    pub phase: Phase,
    pub(crate) seed: u64,
    /// Generations to evaluate in total.
    pub generations: u32,
    /// Phase 2: the genome whose mutants form generation 0.
    pub(crate) seed_genome: Option<GenomeFile>,
    /// The settings the run evolves with, as they were at its start.
    pub config: Config,
}

/// `checkpoint.ron`: the state after a completed generation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Checkpoint {
    pub(crate) format: u32,
    pub(crate) phase: Phase,
    pub(crate) seed: u64,
    /// Generations evaluated so far; `population` is the one to evaluate next.
    pub generations_done: u32,
    /// The genomes of the generation to evaluate next, in population order.
    pub population: Vec<Genome>,
    /// Fitness of the last evaluated generation, in population order.
    pub last_fitness: Vec<f64>,
    /// The best genome found so far, with its fitness and generation (none before the first
    /// generation).
    pub best: Option<GenomeFile>,
    /// What it was written with (`seal`), so a resume can tell an edited file from a
    /// build that evaluates differently; absent in checkpoints of older mimics.
    #[serde(default)]
    pub seal: Option<Seal>,
}

/// A checkpoint's record of itself: digests of its numbers and the run's settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Seal {
    /// FNV-1a of the bits of every gene, in population order.
    pub(crate) population: String,
    /// FNV-1a of the bits of `last_fitness`.
    pub(crate) last_fitness: String,
    /// run.ron's settings when this checkpoint was written.
    pub config: Config,
}

fn digest<'a>(xs: impl Iterator<Item = &'a f64>) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for x in xs {
        for b in x.to_bits().to_le_bytes() {
            h = (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    format!("{h:016x}")
}

impl Checkpoint {
    /// Records its digests and the run's settings, just before it is saved.
    pub fn seal(&mut self, config: &Config) {
        self.seal = Some(Seal {
            population: digest(self.population.iter().flat_map(|g| g.genes().iter())),
            last_fitness: digest(self.last_fitness.iter()),
            config: config.clone(),
        });
    }

    /// What was changed after mimic wrote this checkpoint (of the run `info`): a field of
    /// checkpoint.ron, or a setting in run.ron. `None` if nothing was, or if the checkpoint
    /// is too old to tell.
    pub(crate) fn tampering(&self, info: &RunInfo) -> Option<String> {
        let s = self.seal.as_ref()?;
        if digest(self.population.iter().flat_map(|g| g.genes().iter())) != s.population {
            return Some(format!("{CHECKPOINT_FILE}: the population was edited after mimic wrote it"));
        }
        if digest(self.last_fitness.iter()) != s.last_fitness {
            return Some(format!("{CHECKPOINT_FILE}: last_fitness was edited after mimic wrote it"));
        }
        let changed = info.config.differences_from(&s.config);
        if !changed.is_empty() {
            let was = s.config.differences_from(&info.config);
            return Some(format!(
                "{RUN_FILE}: settings changed since the checkpoint was written: {} (was {})",
                changed.join(", "),
                was.join(", ")
            ));
        }
        None
    }
}

/// One line of history.csv: one evaluated generation's fitness summary and time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HistoryRow {
    /// The generation (0-based).
    pub generation: u32,
    /// Its best fitness.
    pub best: f64,
    /// Its mean fitness.
    pub mean: f64,
    /// Its worst fitness.
    pub worst: f64,
    /// Wall-clock seconds its evaluation and breeding took.
    pub seconds: f64,
}

impl HistoryRow {
    /// One data line of history.csv, checked as a resume checks it: five columns, the
    /// generation `want`, finite fitness values and a finite, non-negative time. The one
    /// parser of a history's rows (a resume, `mimic status`, the lab's live curves).
    pub fn parse(line: &str, want: u32) -> Result<HistoryRow> {
        let v: Vec<&str> = line.split(',').map(str::trim).collect();
        if v.len() != 5 {
            return Err(Error::input(format!("expected 5 columns ({HISTORY_HEADER}), found {}", v.len())));
        }
        let generation: u32 = v[0].parse().map_err(|_| Error::input(format!("not a generation number: {:?}", v[0])))?;
        if generation != want {
            return Err(Error::input(format!(
                "generation {generation} where generation {want} belongs (rows missing, repeated or out of order)"
            )));
        }
        let mut x = [0.0; 4];
        for (k, name) in ["best", "mean", "worst", "seconds"].iter().enumerate() {
            let f: f64 =
                v[k + 1].parse().map_err(|_| Error::input(format!("{name} is not a number: {:?}", v[k + 1])))?;
            if !f.is_finite() || (k == 3 && f < 0.0) {
                return Err(Error::input(format!(
                    "{name} {f} is not a finite{} value",
                    if k == 3 { ", non-negative" } else { "" }
                )));
            }
            x[k] = f;
        }
        Ok(HistoryRow { generation, best: x[0], mean: x[1], worst: x[2], seconds: x[3] })
    }
}

/// Loads a model config (RON `Config`; unnamed settings keep the SPEC defaults) and checks
/// it: an unknown setting (a typo would otherwise be ignored silently) or a value out of
/// range gets one line naming the file.
pub fn load_config(path: &Path) -> Result<Config> {
    let text = read_text(path, "config")?;
    let mut cfg: Config = parse_with_config(&text, path, "config")?;
    // A config file lists the settings it changes: one that does not name the kernel gets
    // the default for new runs. A whole config written before the setting existed (every
    // other setting named but the later phase2_fitness: a copy of an old run's,
    // saved/replications/seed-2026/config-*.ron) was computed under the kernel of that time.
    let parsed = ron::from_str::<ron::Value>(&text).ok();
    if !parsed.as_ref().is_some_and(|v| names_setting(v, "kernel")) {
        let whole = parsed.as_ref().is_some_and(|v| {
            Config::FIELDS.iter().filter(|&&f| f != "kernel" && f != "phase2_fitness").all(|f| names_setting(v, f))
        });
        cfg.kernel = if whole { crate::config::Kernel::unnamed() } else { Config::default().kernel };
    }
    cfg.validate().map_err(|e| e.context(path.display()))?;
    Ok(cfg)
}

/// Whether a parsed config names `setting`.
fn names_setting(v: &ron::Value, setting: &str) -> bool {
    match v {
        ron::Value::Map(m) => m.keys().any(|k| matches!(k, ron::Value::String(s) if s == setting)),
        _ => false,
    }
}

/// Parses the RON text of `path` (a `what`) that holds a `Config`, as `io::load_ron` does,
/// except that a setting `Config` does not have (it denies unknown fields) gets a line of
/// its own naming the setting.
fn parse_with_config<T: DeserializeOwned>(text: &str, path: &Path, what: &str) -> Result<T> {
    ron::from_str(text).map_err(|e| match &e.code {
        ron::Error::NoSuchStructField { found, outer: Some(outer), .. } if outer == "Config" => Error::input(format!(
            "{}: config: unknown setting `{found}` (settings are named as in `mimic`'s run.ron files, e.g. population, max_steps)",
            path.display()
        )),
        _ => ron_error(path, what, &e),
    })
}

/// Loads and checks a genome file: RON `GenomeFile`, or a bare list of 69 genes.
pub fn load_genome(path: &Path) -> Result<GenomeFile> {
    let text = read_text(path, "genome")?;
    parse_genome(&text).map_err(|e| e.context(path.display()))
}

/// [`GenomeFile`] with its genes not yet checked, so that a genome file's bad gene is
/// named as before (`gene 7 is 1.5, …`), not as a parse error at a line and column.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct UncheckedGenomeFile {
    genes: Vec<f64>,
    #[serde(default)]
    fitness: Option<f64>,
    #[serde(default)]
    generation: Option<u32>,
    #[serde(default)]
    phase: Option<Phase>,
    #[serde(default)]
    note: String,
}

/// Parses a genome file's text (also used for genomes embedded in the binary).
pub fn parse_genome(text: &str) -> Result<GenomeFile> {
    let u = match ron::from_str::<UncheckedGenomeFile>(text) {
        Ok(g) => g,
        Err(e) => match ron::from_str::<Vec<f64>>(text) {
            Ok(genes) => {
                UncheckedGenomeFile { genes, fitness: None, generation: None, phase: None, note: String::new() }
            }
            Err(_) => {
                return Err(Error::input(format!(
                    "not a valid genome file (line {}, column {}: {})",
                    e.span.start.line, e.span.start.col, e.code
                )))
            }
        },
    };
    let genes = Genome::new(u.genes)?;
    Ok(GenomeFile { genes, fitness: u.fitness, generation: u.generation, phase: u.phase, note: u.note })
}

/// Why a run.ron or checkpoint.ron that did not parse was refused, when it is a genome
/// (its length or a gene's range; `Genome` is checked as it is read): `run.ron`'s
/// `seed_genome`, or checkpoint genome i, named as the file's other checks name them.
fn bad_genome_in(p: &Path, text: &str) -> Option<Error> {
    #[derive(Deserialize)]
    struct Genes {
        #[serde(default)]
        seed_genome: Option<UncheckedGenomeFile>,
        #[serde(default)]
        population: Vec<Vec<f64>>,
    }
    let g: Genes = ron::from_str(text).ok()?;
    if let Some(e) = g.seed_genome.and_then(|s| Genome::check(&s.genes).err()) {
        return Some(Error::from(e).context(format_args!("{}: seed_genome", p.display())));
    }
    let (i, e) = g.population.iter().enumerate().find_map(|(i, v)| Genome::check(v).err().map(|e| (i, e)))?;
    Some(Error::from(e).context(format_args!("{}: genome {i}", p.display())))
}

/// A run's directory: where its run.ron, checkpoint.ron, history.csv and best.ron live.
pub struct RunDir {
    /// The directory.
    pub path: PathBuf,
}

impl RunDir {
    /// The run directory at `path` (nothing is read or created).
    pub fn new(path: impl Into<PathBuf>) -> RunDir {
        RunDir { path: path.into() }
    }
    /// The path of the file `name` in the run directory.
    pub fn file(&self, name: &str) -> PathBuf {
        self.path.join(name)
    }
    pub(crate) fn exists(&self) -> bool {
        self.file(RUN_FILE).exists()
    }

    /// An exclusive advisory lock on the run (`DIR/lock`), held while it evolves; the OS
    /// releases it when the process dies, so a killed run never leaves a stale lock.
    pub fn lock(&self) -> Result<std::fs::File> {
        let p = self.file("lock");
        let f = lock_file(&p, || format!("{}: another mimic process is evolving this run", self.path.display()))?;
        self.remove_stale_temps();
        Ok(f)
    }

    /// Temp files of the run's own files (`.checkpoint.ron.tmpPID`, …) left by a process
    /// killed mid-write. Only the lock holder writes those files, so with the lock held
    /// none of them can be in use; the renamed originals are intact.
    fn remove_stale_temps(&self) {
        let Ok(rd) = std::fs::read_dir(&self.path) else { return };
        for e in rd.flatten() {
            let name = e.file_name();
            let Some(n) = name.to_str() else { continue };
            let own = [RUN_FILE, CHECKPOINT_FILE, HISTORY_FILE, BEST_FILE]
                .iter()
                .any(|f| n.strip_prefix('.').and_then(|r| r.strip_prefix(f)).is_some_and(|r| r.starts_with(".tmp")));
            if own {
                let _ = std::fs::remove_file(e.path());
            }
        }
    }

    /// Loads `run.ron` and checks it was written by this format of mimic.
    pub fn load_info(&self) -> Result<RunInfo> {
        let p = self.file(RUN_FILE);
        if !p.exists() {
            return Err(Error::input(format!("{}: not a run directory (no {RUN_FILE})", self.path.display())));
        }
        let text = std::fs::read_to_string(&p)
            .map_err(|e| Error::input(format!("{}: cannot read run description: {e}", p.display())))?;
        // Check the version first, so an older layout gets a version message, not a parse error.
        if let Ok(h) = ron::from_str::<HeadOnly>(&text) {
            if h.format != FORMAT_VERSION {
                return Err(Error::input(format!(
                    "{}: written by mimic {} (format {}); this mimic {} reads format {FORMAT_VERSION} — rerun it with the version that wrote it",
                    p.display(), h.mimic_version, h.format, env!("CARGO_PKG_VERSION")
                )));
            }
        }
        let info: RunInfo =
            parse_with_config(&text, &p, "run description").map_err(|e| bad_genome_in(&p, &text).unwrap_or(e))?;
        info.config.validate().map_err(|e| e.context(p.display()))?;
        // The seeding genome was checked as it was read, like any genome file (a gene of
        // 2.0 is refused: `bad_genome_in` names it).
        if info.seed_genome.is_none() && info.phase == Phase::Two {
            return Err(Error::input(format!("{}: a phase-2 run without a seed_genome", p.display())));
        }
        Ok(info)
    }

    /// Reads checkpoint.ron and checks it against the run's `info` and its genomes.
    pub fn load_checkpoint(&self, info: &RunInfo) -> Result<Checkpoint> {
        let p = self.file(CHECKPOINT_FILE);
        let text = read_text(&p, "checkpoint")?;
        let c: Checkpoint = ron::from_str(&text)
            .map_err(|e| bad_genome_in(&p, &text).unwrap_or_else(|| ron_error(&p, "checkpoint", &e)))?;
        if c.format != FORMAT_VERSION || c.phase != info.phase || c.seed != info.seed {
            return Err(Error::input(format!(
                "{}: belongs to another run (format {}, phase {}, seed {}) than {RUN_FILE} (phase {}, seed {})",
                p.display(),
                c.format,
                c.phase,
                c.seed,
                info.phase,
                info.seed
            )));
        }
        if c.population.len() != info.config.population {
            return Err(Error::input(format!(
                "{}: population of {} genomes, run.ron says {}",
                p.display(),
                c.population.len(),
                info.config.population
            )));
        }
        // Each genome was checked as it was read (`bad_genome_in` names a bad one).
        Ok(c)
    }

    /// The checkpoint's generations done, for `mimic status` and the lab's watcher, with
    /// every check a resume makes of the file ([`load_checkpoint`]: its head against
    /// run.ron, the population's size, each genome's length and range), so that a
    /// checkpoint whose head is intact but whose genes are not is an error here too, with
    /// the resume's reason. The whole file is parsed (a run's checkpoint is ~140 kB of
    /// genes, a few milliseconds): once per `mimic status`, and in the lab only when one
    /// of the run's files changed size or mtime (its watcher keeps the last reading).
    ///
    /// [`load_checkpoint`]: RunDir::load_checkpoint
    pub(crate) fn checkpoint_generation(&self, info: &RunInfo) -> Result<u32> {
        self.load_checkpoint(info).map(|c| c.generations_done)
    }

    /// Every row of `history.csv`, checked: the header, then one row per generation 0, 1,
    /// 2, … in order, five columns, a whole generation number and finite values. A
    /// missing file is an empty history (a run created but never evolved); any other
    /// problem is refused with the file and line.
    pub fn read_history(&self) -> Result<Vec<HistoryRow>> {
        read_history_file(&self.file(HISTORY_FILE))
    }
}

/// `rows` as history.csv holds them: the header, then one line per generation (the one
/// writer of the format; [`HistoryRow::parse`] reads a line back).
pub(crate) fn history_text(rows: &[HistoryRow]) -> String {
    let mut s = String::from(HISTORY_HEADER);
    s.push('\n');
    for r in rows {
        s.push_str(&format!("{},{},{},{},{:.3}\n", r.generation, r.best, r.mean, r.worst, r.seconds));
    }
    s
}

/// [`RunDir::read_history`] of any file in history.csv's format (a published
/// replication's `histories/phaseP-run-KK.csv`).
pub(crate) fn read_history_file(p: &Path) -> Result<Vec<HistoryRow>> {
    let bytes = match std::fs::read(p) {
        Ok(b) => b,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(vec![]),
        Err(e) => return Err(Error::input(format!("{}: cannot read the run's history: {e}", p.display()))),
    };
    let bad = |line: usize, what: Error| what.context(format!("{}: line {line}", p.display()));
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        let line = bytes[..e.valid_up_to()].iter().filter(|&&b| b == b'\n').count() + 1;
        bad(line, Error::input("not text (the history is damaged)"))
    })?;
    let mut lines = text.lines();
    match lines.next() {
        None => return Ok(vec![]),
        Some(h) if h.trim() == HISTORY_HEADER => {}
        Some(h) => return Err(bad(1, Error::input(format!("expected the header {HISTORY_HEADER:?}, found {h:?}")))),
    }
    let mut rows = vec![];
    for (n, line) in lines.enumerate() {
        rows.push(HistoryRow::parse(line, rows.len() as u32).map_err(|e| bad(n + 2, e))?);
    }
    Ok(rows)
}

impl RunDir {
    /// The history of generations 0..`upto` (what a checkpoint at generation `upto` has
    /// done), checked as [`read_history`]. Rows past `upto` are a generation written just
    /// before a crash, before its checkpoint: it is evaluated again, to the same bits. Fewer
    /// rows than `upto` are refused: the record of the run is not complete.
    ///
    /// [`read_history`]: RunDir::read_history
    pub fn load_history(&self, upto: u32) -> Result<Vec<HistoryRow>> {
        let mut rows = self.read_history()?;
        if rows.len() < upto as usize {
            return Err(Error::input(format!(
                "{}: {} generations recorded, but {CHECKPOINT_FILE} is at generation {upto}: the run's history is incomplete",
                self.file(HISTORY_FILE).display(),
                rows.len()
            )));
        }
        rows.truncate(upto as usize);
        Ok(rows)
    }

    /// Writes history.csv with `rows`, atomically (a temporary file renamed over it).
    pub fn save_history(&self, rows: &[HistoryRow]) -> Result<()> {
        write_atomic(&self.file(HISTORY_FILE), history_text(rows).as_bytes())
    }
}

#[derive(Deserialize)]
struct HeadOnly {
    format: u32,
    #[serde(default)]
    mimic_version: String,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::to_ron;
    #[test]
    fn genome_file_roundtrips_bit_exact() {
        let genes: Vec<f64> = (0..69).map(|i| (i as f64 * 0.1234567891234).fract()).collect();
        let g = GenomeFile {
            genes: Genome::new(genes).unwrap(),
            fitness: Some(0.123456789012345),
            generation: Some(3),
            phase: Some(Phase::One),
            note: "x".into(),
        };
        let back = parse_genome(&to_ron(&g)).unwrap();
        assert_eq!(back, g);
    }
    #[test]
    fn bad_genomes_are_named() {
        assert!(parse_genome("(genes: [0.5])").unwrap_err().to_string().contains("69"));
        assert!(parse_genome("garbage(").unwrap_err().to_string().contains("not a valid genome"));
        let list = format!("[{}]", vec!["0.5"; 69].join(","));
        assert!(parse_genome(&list).is_ok());
    }
    #[test]
    fn taking_the_lock_clears_temps_a_killed_writer_left() {
        let d = tempfile::tempdir().unwrap();
        let run = RunDir::new(d.path().to_path_buf());
        for f in [".checkpoint.ron.tmp4242", ".history.csv.tmp7", ".best.ron.tmp1", "other.tmp3", ".notes.md.tmp9"] {
            std::fs::write(d.path().join(f), "partial").unwrap();
        }
        std::fs::write(d.path().join(CHECKPOINT_FILE), "intact").unwrap();
        let _lock = run.lock().unwrap();
        let mut left: Vec<String> =
            std::fs::read_dir(d.path()).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
        left.sort();
        assert_eq!(left, [".notes.md.tmp9", "checkpoint.ron", "lock", "other.tmp3"]);
        assert_eq!(std::fs::read_to_string(d.path().join(CHECKPOINT_FILE)).unwrap(), "intact");
    }
    #[test]
    fn config_typos_are_named() {
        let p = Path::new("c.ron");
        let c: Config = parse_with_config("(population: 10, max_steps: 5)", p, "config").unwrap();
        assert_eq!((c.population, c.max_steps), (10, 5));
        for text in ["(populaton: 10)", "Config(populaton: 10)", "(population: 10, populaton: 10)"] {
            let e = parse_with_config::<Config>(text, p, "config").unwrap_err().to_string();
            assert!(e.contains("c.ron: config: unknown setting `populaton` (settings are named"), "{e}");
        }
        // Inside a run.ron, too (its `config`).
        let e = parse_with_config::<Seal>("(population: \"\", last_fitness: \"\", config: (populaton: 4))", p, "seal")
            .unwrap_err()
            .to_string();
        assert!(e.contains("unknown setting `populaton`"), "{e}");
        // Any other fault is a plain parse error.
        let e = parse_with_config::<Config>("(population: x)", p, "config").unwrap_err().to_string();
        assert!(e.contains("c.ron: not a valid config (line 1, column"), "{e}");
    }
}
