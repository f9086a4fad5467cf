//! What a run directory is doing, read from its files without touching them (`mimic
//! status`): generation, the best fitness so far and the last generation's mean, recent seconds per
//! generation, ETA, and a state — `running` (a process holds the run's lock, or its
//! history grows at its own pace: a run on another cluster node, whose lock this machine
//! cannot see), `queued` (a live `mimic replicate` pipeline holds the plan the run belongs
//! to and evolves its runs in turn), `stopped` (nobody writes it and it is not finished),
//! `done`, or `error` (a file cannot be read; the reason is kept).

use super::store::{HistoryRow, RunDir, HISTORY_FILE, RUN_FILE};
use crate::phase::Phase;
use std::path::{Path, PathBuf};
use std::time::SystemTime;

#[derive(Clone, Debug, PartialEq)]
pub enum State {
    Running,
    /// Not evolving this moment, but a live whole-pipeline `mimic replicate` holds the
    /// plan it belongs to and will evolve it in turn.
    Queued,
    Stopped,
    Done,
    Error(String),
}

impl State {
    pub fn name(&self) -> &'static str {
        match self {
            State::Running => "running",
            State::Queued => "queued",
            State::Stopped => "stopped",
            State::Done => "done",
            State::Error(_) => "error",
        }
    }
}

/// One run's row: what its files say, and what it is doing.
#[derive(Clone, Debug, PartialEq)]
pub struct RunStatus {
    /// The run's path relative to the root it was found under (the root itself: its path).
    pub run: String,
    /// Phase, generation/target, best so far, last mean, recent s/gen.
    pub record: Record,
    pub eta_seconds: Option<f64>,
    pub state: State,
}

impl RunStatus {
    /// The row's numbers as text — phase, generation/target, best, mean, s/gen, ETA ("-"
    /// where unknown) — with `digits` decimals of fitness: one formatter for `mimic
    /// status` and the lab's Runs pane.
    pub fn cells(&self, digits: usize) -> [String; 6] {
        let f = |v: Option<f64>, p: usize| v.map_or("-".to_string(), |x| format!("{x:.p$}"));
        let r = &self.record;
        [
            r.phase.map_or("-".into(), |p| p.to_string()),
            format!("{}/{}", r.generation, r.generations),
            f(r.best, digits),
            f(r.mean, digits),
            f(r.seconds_per_generation, 2),
            self.eta_seconds.map_or("-".into(), crate::evolve::run::human_duration),
        ]
    }
}

/// The run directories at or below `root` (depth ≤ 4, sorted by path): `root` itself if it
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
        subs.sort();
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
    #[cfg(target_os = "linux")]
    {
        use std::os::unix::fs::MetadataExt;
        let Ok(m) = std::fs::metadata(dir.join("lock")) else { return false };
        let Ok(locks) = std::fs::read_to_string("/proc/locks") else { return false };
        let ino = m.ino();
        // "1: FLOCK  ADVISORY  WRITE 1234 00:2f:123456 0 EOF": major:minor:inode.
        locks.lines().any(|l| {
            l.split_whitespace().nth(5).and_then(|f| f.rsplit(':').next()).and_then(|i| i.parse::<u64>().ok())
                == Some(ino)
        })
    }
    #[cfg(not(target_os = "linux"))]
    {
        let _ = dir;
        false
    }
}

/// What a run's files say, read and checked (the costly part of a status: run.ron and
/// history.csv and checkpoint.ron are parsed: `RunDir::checkpoint_generation`).
/// The lab keeps one per watched run and reads it again only when a file changes;
/// [`state`] is cheap and asked every poll.
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    pub phase: Option<Phase>,
    /// Generations done (the checkpoint's), and the run's target.
    pub generation: u32,
    pub generations: u32,
    pub best: Option<f64>,
    pub mean: Option<f64>,
    /// Mean seconds of the last (up to) 10 generations.
    pub seconds_per_generation: Option<f64>,
    /// Why the files cannot be read, if they cannot.
    pub error: Option<String>,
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

/// What the run in `dir`, whose files say `r`, is doing: `error` if they cannot be read,
/// `done` at its target, `running` if a process here holds its lock (or, last evolved on
/// another host, its history grows at its pace), `queued` in a live pipeline, else `stopped`.
pub fn state(dir: &Path, r: &Record) -> State {
    if let Some(e) = &r.error {
        State::Error(e.clone())
    } else if r.generation >= r.generations {
        State::Done
    } else if lock_held(dir) || (elsewhere(dir) && growing(&dir.join(HISTORY_FILE), r.seconds_per_generation)) {
        State::Running
    } else if in_live_plan(dir) {
        State::Queued
    } else {
        State::Stopped
    }
}

/// The row of a run named `name`: its files' numbers, its state, and an ETA at its recent
/// pace while it is running or queued (0 when done, none when stopped or broken).
pub fn row(name: String, r: &Record, state: State) -> RunStatus {
    let eta_seconds = match state {
        State::Running | State::Queued => {
            r.seconds_per_generation.map(|per| per * r.generations.saturating_sub(r.generation) as f64)
        }
        State::Done => Some(0.0),
        State::Stopped | State::Error(_) => None,
    };
    RunStatus { run: name, record: r.clone(), eta_seconds, state }
}

/// The status of the run in `dir`, named `name`.
pub fn status(dir: &Path, name: String) -> RunStatus {
    let r = Record::read(dir);
    let s = state(dir, &r);
    row(name, &r, s)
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

/// Whether the run's lock file names another host than this one (its last evolving
/// process ran there: its lock cannot be seen from here).
fn elsewhere(dir: &Path) -> bool {
    let Ok(text) = std::fs::read_to_string(dir.join("lock")) else { return false };
    match (text.split_whitespace().next(), crate::io::hostname()) {
        (Some(h), Some(me)) => h != me,
        _ => false,
    }
}

/// Whether history.csv was written within three of its generations (and a minute).
fn growing(history: &Path, per: Option<f64>) -> bool {
    let Some(per) = per else { return false };
    let Ok(m) = std::fs::metadata(history).and_then(|m| m.modified()) else { return false };
    let age = SystemTime::now().duration_since(m).map(|d| d.as_secs_f64()).unwrap_or(0.0);
    age <= 3.0 * per + 60.0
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
            assert!(matches!(state(&dir.path, &r), State::Error(ref m) if m.contains(says)), "{why}: {r:?}");
        }
        std::fs::remove_file(&file).unwrap();
        assert!(same("gone").is_err());
    }
}
