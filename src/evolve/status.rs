//! What a run directory is doing, read from its files without touching them (`mimic
//! status`, the lab's Runs pane): generation, the best fitness so far and the last
//! generation's mean, recent seconds per generation, ETA, when it last wrote, and a state
//! judged from evidence ([`observe`]; the rules are docs/lab.md's):
//!
//! - `running`: a process holds the run's lock and the run wrote within its stall bound
//!   (max(60 s, 5 × its median s/gen), `stall_bound`); or, last evolved on another host
//!   whose lock this machine cannot see, its files were written within that bound;
//! - `stalled`: the lock is held (or the other host's process never let go) but nothing
//!   was written past the bound — SIGSTOPped, a full disk, a dead NFS mount;
//! - `queued`: a live whole-pipeline `mimic replicate` holds the plan the run belongs to
//!   and evolves its runs in turn;
//! - `stopped`: its last process let go cleanly (SIGTERM, SIGINT, SIGHUP, the lab's quit, a
//!   pipeline's turn), recorded in its lock file — or no process ever evolved it, or an
//!   older mimic did, which kept no record;
//! - `killed`: the process that evolved it is gone without that record, and the run is
//!   not finished;
//! - `done`: it reached its generations (shown with the time it finished);
//! - `error`: a file cannot be read (the reason is kept).

use super::store::{HistoryRow, RunDir, BEST_FILE, CHECKPOINT_FILE, HISTORY_FILE, RUN_FILE};
use crate::io::LockNote;
use crate::phase::Phase;
use std::path::{Path, PathBuf};
use std::time::SystemTime;

/// What a run is doing, judged from its files and its lock (the rules: the module's head).
#[derive(Clone, Debug, PartialEq)]
pub enum State {
    /// Its lock is held and it wrote within the stall bound.
    Running,
    /// Its lock is held but nothing was written past the stall bound.
    Stalled,
    /// Not evolving this moment, but a live whole-pipeline `mimic replicate` holds the
    /// plan it belongs to and will evolve it in turn.
    Queued,
    /// It was stopped cleanly before its last generation (it can be resumed).
    Stopped,
    /// Its process is gone without a clean stop, unfinished.
    Killed,
    /// It has evaluated all its generations.
    Done,
    /// Its files cannot be read or disagree; the text says why.
    Error(String),
}

impl State {
    /// The state's name as the status table shows it (`running`, `stalled`, …).
    pub fn name(&self) -> &'static str {
        match self {
            State::Running => "running",
            State::Stalled => "stalled",
            State::Queued => "queued",
            State::Stopped => "stopped",
            State::Killed => "killed",
            State::Done => "done",
            State::Error(_) => "error",
        }
    }

    /// The state's mark beside its name, in Unicode and in ASCII (`--ascii`): a state
    /// reads apart without colour too.
    pub fn symbol(&self, ascii: bool) -> &'static str {
        let (unicode, plain) = match self {
            State::Running => ("●", ">"),
            State::Stalled => ("‖", "?"),
            State::Queued => ("○", "."),
            State::Stopped => ("■", "="),
            State::Killed => ("✗", "x"),
            State::Done => ("✓", "+"),
            State::Error(_) => ("!", "!"),
        };
        if ascii {
            plain
        } else {
            unicode
        }
    }

    /// Whether `mimic evolve --resume` (the lab's resume key) can continue it.
    pub fn resumable(&self) -> bool {
        matches!(self, State::Stopped | State::Killed)
    }
}

/// The environment variable that replaces the stall bound's 60-second floor (seconds),
/// for tests that SIGSTOP a run and cannot wait a minute.
pub(crate) const STALL_FLOOR_ENV: &str = "MIMIC_STALL_SECONDS";

/// How long a run may go without writing before it reads `stalled`: max(60 s, 5 × the
/// median of its recent seconds per generation) (the floor: `MIMIC_STALL_SECONDS`).
pub(crate) fn stall_bound(median_seconds: Option<f64>) -> f64 {
    let floor = std::env::var(STALL_FLOOR_ENV).ok().and_then(|v| v.parse::<f64>().ok()).filter(|f| *f >= 0.0);
    floor.unwrap_or(60.0).max(5.0 * median_seconds.unwrap_or(0.0))
}

/// One run's row: what its files say, and what it is doing.
#[derive(Clone, Debug, PartialEq)]
pub struct RunStatus {
    /// The run's path relative to the root it was found under (the root itself: its path).
    pub run: String,
    /// Phase, generation/target, best so far, last mean, recent s/gen.
    pub record: Record,
    /// Estimated seconds to the run's end, while it is running or queued.
    pub eta_seconds: Option<f64>,
    /// What it is doing.
    pub state: State,
    /// When the run last wrote any of its files (its lock's note included); for a `done`
    /// run, when it finished.
    pub last_write: Option<SystemTime>,
}

impl RunStatus {
    /// The row's numbers as text — phase, generation/target, best, mean, s/gen, ETA ("-"
    /// where unknown; a done run's finish time, local: `18:40` today, else `12-23`) —
    /// with `digits` decimals of fitness: one formatter for `mimic status` and the lab's
    /// Runs pane.
    pub fn cells(&self, digits: usize) -> [String; 6] {
        let f = |v: Option<f64>, p: usize| v.map_or("-".to_string(), |x| format!("{x:.p$}"));
        let r = &self.record;
        let eta = match (&self.state, self.last_write) {
            (State::Done, Some(t)) => crate::clock::local_short(crate::clock::unix(t)),
            _ => self.eta_seconds.map_or("-".into(), crate::evolve::run::human_duration),
        };
        [
            r.phase.map_or("-".into(), |p| p.to_string()),
            format!("{}/{}", r.generation, r.generations),
            f(r.best, digits),
            f(r.mean, digits),
            f(r.seconds_per_generation, 2),
            eta,
        ]
    }

    /// Seconds since the run last wrote (none if it never did).
    pub fn last_write_seconds(&self) -> Option<f64> {
        self.last_write.map(crate::clock::age_seconds)
    }

    /// What the state column says beyond the state's name: `last write 4m12s ago` for a
    /// stalled run, `finished 2026-12-23 18:40` for a done one, the error's reason.
    pub fn detail(&self) -> Option<String> {
        match &self.state {
            State::Stalled => {
                self.last_write_seconds().map(|s| format!("last write {} ago", crate::evolve::run::human_duration(s)))
            }
            State::Done => {
                self.last_write.map(|t| format!("finished {}", crate::clock::local_minute(crate::clock::unix(t))))
            }
            State::Error(e) => Some(e.clone()),
            _ => None,
        }
    }
}

/// The run directories at or below `root` (depth ≤ 4, in natural order: run-2 before run-10): `root` itself if it
/// holds a run.ron, else every directory below it that does (not descending into runs).
pub fn find_runs(root: &Path) -> Vec<PathBuf> {
    fn walk(d: &Path, depth: u32, out: &mut Vec<PathBuf>) {
        if d.join(RUN_FILE).is_file() {
            out.push(d.to_path_buf());
            return;
        }
        if depth == 0 {
            return;
        }
        let Ok(rd) = std::fs::read_dir(d) else { return };
        let mut subs: Vec<PathBuf> = rd
            .filter_map(|e| e.ok())
            .filter(|e| e.file_type().is_ok_and(|t| t.is_dir()))
            .map(|e| e.path())
            .filter(|p| !p.file_name().is_some_and(|n| n.to_string_lossy().starts_with('.')))
            .collect();
        subs.sort_by(|a, b| crate::natural::cmp(&a.to_string_lossy(), &b.to_string_lossy()));
        for s in subs {
            walk(&s, depth - 1, out);
        }
    }
    let mut out = vec![];
    walk(root, 4, &mut out);
    out
}

/// Whether a process on this machine holds the run's lock (read from /proc/locks, so
/// probing never gets in an evolving process's way; false where that is not readable).
pub fn lock_held(dir: &Path) -> bool {
    lock_holder(dir).is_some()
}

/// The process on this machine that holds the lock file in `dir` (its pid, as
/// /proc/locks gives it; `Some(0)` if the kernel does not say whose it is).
pub(crate) fn lock_holder(dir: &Path) -> Option<u32> {
    #[cfg(target_os = "linux")]
    {
        use std::os::unix::fs::MetadataExt;
        let m = std::fs::metadata(dir.join("lock")).ok()?;
        let locks = std::fs::read_to_string("/proc/locks").ok()?;
        let ino = m.ino();
        // "1: FLOCK  ADVISORY  WRITE 1234 00:2f:123456 0 EOF": pid, major:minor:inode.
        locks.lines().find_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            let inode = f.get(5).and_then(|f| f.rsplit(':').next()).and_then(|i| i.parse::<u64>().ok());
            (inode == Some(ino)).then(|| f.get(4).and_then(|p| p.parse::<u32>().ok()).unwrap_or(0))
        })
    }
    #[cfg(not(target_os = "linux"))]
    {
        let _ = dir;
        None
    }
}

/// What a run's files say, read and checked (the costly part of a status: run.ron and
/// history.csv and checkpoint.ron are parsed: `RunDir::checkpoint_generation`).
/// The lab keeps one per watched run and reads it again only when a file changes;
/// [`observe`] is cheap and asked every poll.
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    /// The phase the run evolves (none if run.ron cannot be read).
    pub phase: Option<Phase>,
    /// Generations done (the checkpoint's), and the run's target.
    pub generation: u32,
    /// Generations the run evaluates in total.
    pub generations: u32,
    /// The best fitness of any generation so far (none before the first).
    pub best: Option<f64>,
    /// The last generation's mean fitness (none before the first).
    pub mean: Option<f64>,
    /// Mean seconds of the last (up to) 10 generations.
    pub seconds_per_generation: Option<f64>,
    /// Their median (the stall bound's measure: one slow generation does not move it).
    pub(crate) median_seconds: Option<f64>,
    /// Why the files cannot be read, if they cannot.
    pub(crate) error: Option<String>,
}

impl Record {
    /// The numbers of a run from its history (generations 0..`history.len()` done): the
    /// best fitness so far (the largest `best` of any generation, what the report counts),
    /// the last generation's mean.
    pub fn from_history(phase: Option<Phase>, generations: u32, history: &[HistoryRow]) -> Record {
        let recent: Vec<f64> = history.iter().rev().take(10).map(|r| r.seconds).filter(|s| s.is_finite()).collect();
        Record {
            phase,
            generation: history.len() as u32,
            generations,
            best: history.iter().map(|h| h.best).reduce(f64::max),
            mean: history.last().map(|l| l.mean),
            seconds_per_generation: (!recent.is_empty()).then(|| recent.iter().sum::<f64>() / recent.len() as f64),
            median_seconds: median(&recent),
            error: None,
        }
    }

    /// Reads the run in `dir`; what cannot be read is kept in `error` (with what was read
    /// before it: the phase and target of a run whose checkpoint is broken).
    pub fn read(dir: &Path) -> Record {
        let mut r = Record {
            phase: None,
            generation: 0,
            generations: 0,
            best: None,
            mean: None,
            seconds_per_generation: None,
            median_seconds: None,
            error: None,
        };
        let rd = RunDir::new(dir);
        let info = match rd.load_info() {
            Ok(i) => i,
            Err(e) => {
                r.error = Some(e.to_string());
                return r;
            }
        };
        r.phase = Some(info.phase);
        r.generations = info.generations;
        r.generation = match rd.checkpoint_generation(&info) {
            Ok(g) => g,
            Err(e) => {
                r.error = Some(e.to_string());
                return r;
            }
        };
        match rd.load_history(r.generation) {
            Ok(h) => Record::from_history(r.phase, r.generations, &h),
            Err(e) => {
                r.error = Some(e.to_string());
                r
            }
        }
    }
}

fn median(xs: &[f64]) -> Option<f64> {
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    match n {
        0 => None,
        _ if n % 2 == 1 => Some(v[n / 2]),
        _ => Some((v[n / 2 - 1] + v[n / 2]) / 2.0),
    }
}

/// When the run in `dir` last wrote any of its files: its history, checkpoint, best
/// genome, settings, or its lock's note (taken at a start, a resume and a clean stop).
pub(crate) fn last_write(dir: &Path) -> Option<SystemTime> {
    [HISTORY_FILE, CHECKPOINT_FILE, BEST_FILE, RUN_FILE, "lock"]
        .iter()
        .filter_map(|f| std::fs::metadata(dir.join(f)).and_then(|m| m.modified()).ok())
        .max()
}

fn judge(dir: &Path, r: &Record, written: Option<SystemTime>) -> State {
    if let Some(e) = &r.error {
        return State::Error(e.clone());
    }
    if r.generation >= r.generations {
        return State::Done;
    }
    let fresh = written.is_some_and(|t| crate::clock::age_seconds(t) <= stall_bound(r.median_seconds));
    if lock_held(dir) {
        return if fresh { State::Running } else { State::Stalled };
    }
    let note = LockNote::read(&dir.join("lock"));
    if elsewhere(&note) && note.end.is_none() {
        // Its process ran on another host: this one cannot see it, only its writes.
        if fresh {
            return State::Running;
        }
        if note.started.is_some() {
            return State::Stalled;
        }
    }
    if in_live_plan(dir) {
        State::Queued
    } else if note.end.is_none() && note.started.is_some() {
        State::Killed
    } else {
        State::Stopped
    }
}

/// The row of a run named `name`: its files' numbers, its state, and an ETA at its recent
/// pace while it is running or queued (none otherwise: a done run shows when it finished).
pub fn row(name: String, r: &Record, state: State) -> RunStatus {
    let eta_seconds = match state {
        State::Running | State::Queued => {
            r.seconds_per_generation.map(|per| per * r.generations.saturating_sub(r.generation) as f64)
        }
        _ => None,
    };
    RunStatus { run: name, record: r.clone(), eta_seconds, state, last_write: None }
}

/// The row of the run in `dir`, named `name`, whose files say `r`: its state judged now,
/// with when it last wrote (a done run: when it finished, its lock's `done` note if any).
pub fn observe(dir: &Path, name: String, r: &Record) -> RunStatus {
    let written = last_write(dir);
    let mut row = row(name, r, judge(dir, r, written));
    row.last_write = match row.state {
        State::Done => LockNote::read(&dir.join("lock"))
            .end
            .filter(|(how, _)| how == "done")
            .map(|(_, t)| SystemTime::UNIX_EPOCH + std::time::Duration::from_secs(t))
            .or(written),
        _ => written,
    };
    row
}

/// The status of the run in `dir`, named `name`.
pub fn status(dir: &Path, name: String) -> RunStatus {
    observe(dir, name, &Record::read(dir))
}

/// How to continue a stopped or killed run in `dir`: its own resume, or (a run of a
/// replication plan) the plan's command again.
pub fn resume_hint(dir: &Path) -> String {
    let plan = dir.ancestors().skip(1).take(2).find(|d| d.join("replicate.ron").is_file());
    match plan {
        Some(p) => {
            format!("mimic evolve --resume {} (or rerun `mimic replicate --out {}`)", dir.display(), p.display())
        }
        None => format!("mimic evolve --resume {}", dir.display()),
    }
}

/// A live pipeline evolves its runs one at a time, in turns that keep them level, so a
/// run in it finishes when the whole phase does: the ETA of each running or queued run of
/// a live plan becomes the sum of its phase's remaining evaluation times (`dirs[i]` is
/// the directory of `rows[i]`).
pub fn pipeline_etas(dirs: &[PathBuf], rows: &mut [RunStatus]) {
    let live: Vec<bool> = dirs
        .iter()
        .zip(rows.iter())
        .map(|(d, r)| matches!(r.state, State::Running | State::Queued) && in_live_plan(d))
        .collect();
    let group = |d: &Path| d.parent().map(Path::to_path_buf);
    let own: Vec<Option<f64>> = rows.iter().map(|r| r.eta_seconds).collect();
    for i in 0..rows.len() {
        if !live[i] {
            continue;
        }
        let g = group(&dirs[i]);
        let total: f64 = (0..rows.len()).filter(|&j| live[j] && group(&dirs[j]) == g).filter_map(|j| own[j]).sum();
        rows[i].eta_seconds = Some(total);
    }
}

/// Whether the run lies in a replication plan (a `replicate.ron` in its parent or
/// grandparent: `OUT/phase1/run-03`) whose pipeline lock a process on this machine holds.
fn in_live_plan(dir: &Path) -> bool {
    dir.ancestors().skip(1).take(2).any(|d| d.join("replicate.ron").is_file() && lock_held(d))
}

/// Whether the run's lock names another host than this one (its last evolving process
/// ran there: its lock cannot be seen from here).
fn elsewhere(note: &LockNote) -> bool {
    match (&note.host, crate::io::hostname()) {
        (Some(h), Some(me)) => *h != me,
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `best` is the best so far, not the last generation's (elitism keeps the champion,
    /// but its fitness is re-measured each generation, so the last best can be lower).
    #[test]
    fn best_is_the_best_so_far_and_mean_the_last() {
        let h: Vec<HistoryRow> = [(0.5, 0.2), (0.8, 0.3), (0.7, 0.4)]
            .iter()
            .enumerate()
            .map(|(g, &(best, mean))| HistoryRow { generation: g as u32, best, mean, worst: 0.0, seconds: 2.0 })
            .collect();
        let r = Record::from_history(Some(Phase::One), 10, &h);
        assert_eq!((r.generation, r.best, r.mean, r.seconds_per_generation), (3, Some(0.8), Some(0.4), Some(2.0)));
        assert_eq!(row("x".into(), &r, State::Running).eta_seconds, Some(14.0));
        assert_eq!(row("x".into(), &r, State::Stopped).eta_seconds, None);
        assert_eq!(row("x".into(), &r, State::Done).eta_seconds, None, "a done run has no ETA");
        assert_eq!(Record::from_history(None, 10, &[]).best, None);
    }

    /// What the status says of a checkpoint (the generation, or the error) is what a
    /// resume's reading of it says: for a checkpoint as written, one cut short, another
    /// run's, one that is not there, and one whose head is intact but whose genes are not
    /// (a gene out of range, a genome short of a gene, a token that is no number).
    #[test]
    fn the_status_of_a_checkpoint_is_what_a_resume_finds() {
        use crate::evolve::run::{create, RunSpec};
        let t = tempfile::tempdir().unwrap();
        let dir = RunDir::new(t.path().join("run"));
        let config = crate::Config { population: 10, elite: 1, ..crate::Config::default() };
        create(&dir, &RunSpec { phase: Phase::One, seed: 5, generations: 3, config, seed_genome: None }).unwrap();
        let info = dir.load_info().unwrap();
        let same = |why: &str| {
            let whole = dir.load_checkpoint(&info).map(|c| c.generations_done).map_err(|e| e.to_string());
            assert_eq!(dir.checkpoint_generation(&info).map_err(|e| e.to_string()), whole, "{why}");
            whole
        };
        let file = dir.file(super::super::store::CHECKPOINT_FILE);
        let text = std::fs::read_to_string(&file).unwrap();
        std::fs::write(&file, text.replace("generations_done: 0", "generations_done: 2")).unwrap();
        assert_eq!(same("as written"), Ok(2));
        std::fs::write(&file, &text).unwrap();
        assert_eq!(Record::read(&dir.path).error, None);
        std::fs::write(&file, &text[..text.len() / 2]).unwrap();
        assert!(same("cut short").is_err());
        std::fs::write(&file, text.replace("seed: 5,", "seed: 6,")).unwrap();
        assert!(same("another run's").unwrap_err().contains("another run"));
        // The genes: the head and the file's end intact.
        let at = text.find("population:").unwrap();
        let (head, genes) = text.split_at(at);
        let first_gene = genes.find(|c: char| c.is_ascii_digit()).unwrap();
        let number_end = first_gene + genes[first_gene..].find([',', ']']).unwrap();
        for (why, bad, says) in [
            ("a gene out of range", "7.5".to_string(), "genome 0"),
            ("a token that is no number", "0.5x".to_string(), "not a valid checkpoint"),
            ("a genome short of a gene", String::new(), "genome 0"),
        ] {
            let mut g = genes.to_string();
            let cut = if bad.is_empty() {
                number_end + genes[number_end..].find(|c: char| c != ',' && c != ' ').unwrap()
            } else {
                number_end
            };
            g.replace_range(first_gene..cut, &bad);
            std::fs::write(&file, format!("{head}{g}")).unwrap();
            let e = same(why).unwrap_err();
            assert!(e.contains(says), "{why}: {e}");
            let r = Record::read(&dir.path);
            assert!(
                matches!(observe(&dir.path, String::new(), &r).state, State::Error(ref m) if m.contains(says)),
                "{why}: {r:?}"
            );
        }
        std::fs::remove_file(&file).unwrap();
        assert!(same("gone").is_err());
    }
}
