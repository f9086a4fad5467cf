//! Watching run directories written by `mimic evolve` (or another lab): poll each
//! `history.csv` for a new size or mtime about once a second and read only the new
//! tail. A directory without `run.ron` is watched as all the run directories up to two
//! levels below it, including ones that appear later — a `mimic replicate` directory
//! (`phase1/run-KK`, `phase2/run-KK`, written by many Slurm tasks at once) shows one curve
//! per run, even before its first run exists.
//!
//! Each poll also asks `evolve::status` what every run is doing (the rows of `mimic
//! status`, for the Runs pane): a run's files are parsed again only when one of them
//! changes; its state (the lock, its note, a live pipeline, when it last wrote) is judged
//! every poll; a row is sent only when it changed (a stalled one every poll, its "last
//! write … ago" counting on), so an idle lab stays idle.

use mimic::evolve::status::{self, Record, RunStatus};
use mimic::evolve::store::{HistoryRow, RunDir, CHECKPOINT_FILE, HISTORY_FILE, RUN_FILE};
use mimic::phase::Phase;
use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};
use std::time::SystemTime;

/// New rows of one run directory.
#[derive(Clone, Debug, PartialEq)]
pub struct HistoryUpdate {
    pub dir: PathBuf,
    /// The file was replaced by a shorter one: drop the rows kept so far.
    pub reset: bool,
    pub rows: Vec<HistoryRow>,
    /// (phase, total generations) from `run.ron`, when readable.
    pub meta: Option<(Phase, u32)>,
    /// What is wrong with the run's files, if anything (the run is shown as failed with
    /// this reason; the rows before the problem are kept).
    pub problem: Option<String>,
}

/// What a run is doing now, as `mimic status` says it (`status.run`: its path relative to
/// the root it was found under, or its directory's name if it is that root).
#[derive(Clone, Debug, PartialEq)]
pub struct StatusUpdate {
    pub dir: PathBuf,
    pub status: RunStatus,
}

/// The run directories under `root`: itself if it holds a run, else those among its
/// subdirectories and theirs (sorted) — of a replicate, only its phase1/ and phase2/ runs
/// (not pilot or scratch runs a researcher keeps beside them).
pub fn expand(root: &Path) -> Vec<PathBuf> {
    if root.join(RUN_FILE).exists() {
        return vec![root.to_path_buf()];
    }
    let subdirs = |d: &Path| -> Vec<PathBuf> {
        let Ok(rd) = std::fs::read_dir(d) else { return vec![] };
        rd.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.is_dir()).collect()
    };
    let top = if root.join(mimic::replicate::plan::PLAN_FILE).exists() {
        vec![root.join("phase1"), root.join("phase2")]
    } else {
        subdirs(root)
    };
    let mut v = vec![];
    for d in top {
        if d.join(RUN_FILE).exists() {
            v.push(d);
        } else {
            v.extend(subdirs(&d).into_iter().filter(|p| p.join(RUN_FILE).exists()));
        }
    }
    v.sort();
    v
}

/// Whether `root` can be watched: it holds runs, or it is a replicate whose runs have not
/// started yet (its `replicate.ron` is there).
pub fn watchable(root: &Path) -> bool {
    root.join(mimic::replicate::plan::PLAN_FILE).exists() || !expand(root).is_empty()
}

/// A curve's name: the directory's name, with its phase directory in a replicate
/// (`p1/run-03`), so the runs of both phases stay apart.
pub fn label(dir: &Path) -> String {
    let name = dir.file_name().map_or("run".into(), |n| n.to_string_lossy().into_owned());
    match dir.parent().and_then(|p| p.file_name()).and_then(|n| n.to_str()) {
        Some(ph @ ("phase1" | "phase2")) => format!("p{}/{name}", &ph[5..]),
        _ => name,
    }
}

struct Tail {
    dir: PathBuf,
    offset: u64,
    seen: Option<(u64, SystemTime)>,
    /// The last whole line read, ending at `offset`: if the file no longer holds it
    /// there, it was replaced by another history (not grown), and is read again.
    last: String,
    /// The generation the next row must have.
    next: u32,
    /// The problem last reported (reported once, until the files change).
    problem: Option<String>,
    /// A history.csv was there once.
    ever: bool,
    /// The run's name in the Runs pane.
    name: String,
    /// The run's files as last read, and their (size, mtime) then.
    record: Option<(Stamp, Record)>,
    /// The status row last sent.
    sent: Option<RunStatus>,
}

type Stamp = [Option<(u64, SystemTime)>; 3];

fn stamp(dir: &Path) -> Stamp {
    [RUN_FILE, CHECKPOINT_FILE, HISTORY_FILE]
        .map(|f| std::fs::metadata(dir.join(f)).ok().map(|m| (m.len(), m.modified().unwrap_or(SystemTime::UNIX_EPOCH))))
}

/// A run's name: its path relative to `root`, or its directory's name if it is `root`.
fn name_under(root: &Path, dir: &Path) -> String {
    match dir.strip_prefix(root) {
        Ok(rel) if !rel.as_os_str().is_empty() => rel.display().to_string(),
        _ => dir.file_name().map_or_else(|| dir.display().to_string(), |n| n.to_string_lossy().into_owned()),
    }
}

#[derive(Default)]
pub struct Watcher {
    roots: Vec<PathBuf>,
    tails: Vec<Tail>,
}

impl Watcher {
    /// Adds a root; returns false (and adds nothing) if it is not [`watchable`].
    pub fn add(&mut self, root: PathBuf) -> bool {
        let ok = watchable(&root);
        if ok && !self.roots.contains(&root) {
            self.roots.push(root);
        }
        ok
    }

    /// One poll of every watched directory: the updates since the last poll.
    pub fn poll(&mut self) -> Vec<HistoryUpdate> {
        for r in &self.roots {
            for d in expand(r) {
                if !self.tails.iter().any(|t| t.dir == d) {
                    self.tails.push(Tail {
                        name: name_under(r, &d),
                        record: None,
                        sent: None,
                        dir: d,
                        offset: 0,
                        seen: None,
                        last: String::new(),
                        next: 0,
                        problem: None,
                        ever: false,
                    });
                }
            }
        }
        self.tails.iter_mut().filter_map(poll_one).collect()
    }

    /// The status rows that changed since the last call, for the runs [`poll`] found: the
    /// same rows as `mimic status` (`evolve::status`), each run's files read again only if
    /// one changed.
    ///
    /// [`poll`]: Watcher::poll
    pub fn statuses(&mut self) -> Vec<StatusUpdate> {
        let mut rows = vec![];
        let mut dirs = vec![];
        for t in &mut self.tails {
            let now = stamp(&t.dir);
            if t.record.as_ref().is_none_or(|(s, _)| *s != now) {
                t.record = Some((now, Record::read(&t.dir)));
            }
            let r = &t.record.as_ref().expect("just read").1;
            rows.push(status::observe(&t.dir, t.name.clone(), r));
            dirs.push(t.dir.clone());
        }
        status::pipeline_etas(&dirs, &mut rows);
        let mut out = vec![];
        for (t, row) in self.tails.iter_mut().zip(rows) {
            // A stalled row is sent every poll: its "last write … ago" counts on.
            if t.sent.as_ref() != Some(&row) || row.state == status::State::Stalled {
                t.sent = Some(row.clone());
                out.push(StatusUpdate { dir: t.dir.clone(), status: row });
            }
        }
        out
    }
}

fn poll_one(t: &mut Tail) -> Option<HistoryUpdate> {
    let p = t.dir.join(HISTORY_FILE);
    let meta = || RunDir::new(&t.dir).load_info().ok().map(|i| (i.phase, i.generations));
    let md = match std::fs::metadata(&p) {
        Ok(md) if md.is_file() => md,
        // A run that had a history and lost it (or whose directory went) is said so once.
        other => {
            let gone = if !t.dir.exists() {
                "the run directory is gone"
            } else if other.is_ok() {
                "history.csv is not a file"
            } else if t.ever {
                "history.csv is gone"
            } else {
                "no history.csv"
            };
            return report(t, gone.into(), meta(), false);
        }
    };
    let now = (md.len(), md.modified().unwrap_or(SystemTime::UNIX_EPOCH));
    if t.seen == Some(now) {
        return None;
    }
    let first = t.seen.is_none();
    t.seen = Some(now);
    t.ever = true;
    let mut f = std::fs::File::open(&p).ok()?;
    // Still the history read so far? Its last line must end where reading stopped;
    // otherwise the file was replaced (shorter, or another run's longer one): read it all.
    let back = t.last.len() as u64;
    let mut same = md.len() >= t.offset;
    if same && back > 0 {
        let mut prev = vec![0; back as usize];
        same = f.seek(SeekFrom::Start(t.offset - back)).is_ok()
            && f.read_exact(&mut prev).is_ok()
            && prev == t.last.as_bytes();
    }
    let reset = !same;
    if reset {
        (t.offset, t.last, t.next, t.problem) = (0, String::new(), 0, None);
    }
    f.seek(SeekFrom::Start(t.offset)).ok()?;
    let mut bytes = vec![];
    f.read_to_end(&mut bytes).ok()?;
    let Ok(buf) = String::from_utf8(bytes) else {
        return report(t, "history.csv is not text".into(), meta(), reset);
    };
    // Only whole lines: a line without its newline is read again next time.
    let whole = buf.rfind('\n').map_or(0, |i| i + 1);
    let mut rows = vec![];
    let mut problem = None;
    let mut used = 0;
    for line in buf[..whole].split_inclusive('\n') {
        let text = line.trim_end();
        if t.offset == 0 && used == 0 && !text.starts_with(|c: char| c.is_ascii_digit() || c == '-') {
            used += line.len(); // the header
            t.last = line.to_string();
            continue;
        }
        match HistoryRow::parse(text, t.next) {
            Ok(r) => {
                rows.push(r);
                t.next += 1;
                used += line.len();
                t.last = line.to_string();
            }
            Err(e) => {
                problem = Some(format!("history.csv, generation {}: {e}", t.next));
                break;
            }
        }
    }
    t.offset += used as u64;
    if let Some(e) = problem {
        let mut u = report(t, e, meta(), reset)?;
        u.rows = rows;
        return Some(u);
    }
    t.problem = None;
    if rows.is_empty() && !reset && !first {
        return None;
    }
    Some(HistoryUpdate { dir: t.dir.clone(), reset, rows, meta: meta(), problem: None })
}

/// An update saying what is wrong, once per problem.
fn report(t: &mut Tail, problem: String, meta: Option<(Phase, u32)>, reset: bool) -> Option<HistoryUpdate> {
    if t.problem.as_deref() == Some(problem.as_str()) && !reset {
        return None;
    }
    t.problem = Some(problem.clone());
    // The file changes under us once it is fixed: look at it again then.
    t.seen = None;
    Some(HistoryUpdate { dir: t.dir.clone(), reset, rows: vec![], meta, problem: Some(problem) })
}

/// Polls on its own thread: every second, and at once when a root arrives on `add`;
/// `send` gets what changed (new history rows, status rows) when anything did.
pub fn spawn(
    add: std::sync::mpsc::Receiver<PathBuf>,
    send: impl Fn(Vec<HistoryUpdate>, Vec<StatusUpdate>) -> bool + Send + 'static,
) -> std::thread::JoinHandle<()> {
    std::thread::Builder::new()
        .name("mimic-watch".into())
        .spawn(move || {
            let mut w = Watcher::default();
            loop {
                match add.recv_timeout(std::time::Duration::from_secs(1)) {
                    Ok(root) => {
                        w.add(root);
                    }
                    Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {}
                    Err(_) => return,
                }
                let u = w.poll();
                let st = w.statuses();
                let quiet = u.is_empty() && st.is_empty();
                if !quiet && !send(u, st) {
                    return;
                }
            }
        })
        .expect("spawn watcher thread")
}

#[cfg(test)]
mod tests {
    use super::*;
    use mimic::evolve::store::HISTORY_HEADER;
    #[test]
    fn reads_only_new_whole_lines_and_expands_replicates() {
        let d = tempfile::tempdir().unwrap();
        let run = d.path().join("run-0");
        std::fs::create_dir_all(&run).unwrap();
        std::fs::write(run.join(RUN_FILE), "not parsed here").unwrap();
        let h = run.join(HISTORY_FILE);
        std::fs::write(&h, format!("{HISTORY_HEADER}\n0,0.5,0.25,0.1,1.000\n1,0.6")).unwrap();
        let mut w = Watcher::default();
        assert!(w.add(d.path().to_path_buf()), "a replicate dir of run dirs");
        let u = w.poll();
        assert_eq!(u.len(), 1);
        assert_eq!(u[0].rows.len(), 1);
        assert!(w.poll().is_empty(), "nothing changed");
        std::fs::write(&h, format!("{HISTORY_HEADER}\n0,0.5,0.25,0.1,1.000\n1,0.6,0.3,0.1,1.000\n")).unwrap();
        let u = w.poll();
        assert_eq!(u[0].rows, vec![HistoryRow { generation: 1, best: 0.6, mean: 0.3, worst: 0.1, seconds: 1.0 }]);
        std::fs::write(&h, format!("{HISTORY_HEADER}\n")).unwrap();
        assert!(w.poll()[0].reset);
        assert!(!w.add(d.path().join("nothing")));
    }

    #[test]
    fn a_replicate_is_watched_two_levels_down_before_and_after_its_runs_appear() {
        let d = tempfile::tempdir().unwrap();
        std::fs::write(d.path().join(mimic::replicate::plan::PLAN_FILE), "()").unwrap();
        let mut w = Watcher::default();
        assert!(w.add(d.path().to_path_buf()), "a replicate without runs yet");
        assert!(w.poll().is_empty());
        for run in ["phase1/run-00", "phase1/run-01", "phase2/run-00", "pilots/p2-c14"] {
            let r = d.path().join(run);
            std::fs::create_dir_all(&r).unwrap();
            std::fs::write(r.join(RUN_FILE), "").unwrap();
            std::fs::write(r.join(HISTORY_FILE), format!("{HISTORY_HEADER}\n0,0.5,0.25,0.1,1.000\n")).unwrap();
        }
        std::fs::create_dir_all(d.path().join("report/histories")).unwrap();
        let u = w.poll();
        let labels: Vec<String> = u.iter().map(|u| label(&u.dir)).collect();
        assert_eq!(labels, ["p1/run-00", "p1/run-01", "p2/run-00"], "pilot runs beside a replicate are not its runs");
        assert_eq!(expand(&d.path().join("phase1")).len(), 2);
    }
    /// What goes wrong with an attached run's files is said, never drawn as numbers or
    /// spliced into the curve: NaN rows, a generation out of order (4294967295 included),
    /// binary data, a history replaced by another run's longer one, a history deleted or
    /// made a directory, the run directory deleted.
    #[test]
    fn bad_or_replaced_histories_are_named_not_drawn() {
        let d = tempfile::tempdir().unwrap();
        let run = d.path().join("run-0");
        std::fs::create_dir_all(&run).unwrap();
        std::fs::write(run.join(RUN_FILE), "").unwrap();
        let h = run.join(HISTORY_FILE);
        let row = |g: u32, best: &str| format!("{g},{best},0.25,0.1,1.000\n");
        let write = |rows: &[String]| std::fs::write(&h, format!("{HISTORY_HEADER}\n{}", rows.concat())).unwrap();
        let mut w = Watcher::default();
        assert!(w.add(run.clone()));
        let problem = |w: &mut Watcher| -> (Vec<HistoryUpdate>, Option<String>) {
            // mtime granularity: make every write a new (size, mtime).
            std::thread::sleep(std::time::Duration::from_millis(15));
            let u = w.poll();
            let p = u.iter().find_map(|u| u.problem.clone());
            (u, p)
        };
        write(&[row(0, "0.5"), row(1, "0.6")]);
        let (u, p) = problem(&mut w);
        assert_eq!((u[0].rows.len(), p), (2, None));
        // Grown with a NaN row: the good rows come, the bad one is named.
        write(&[row(0, "0.5"), row(1, "0.6"), row(2, "0.7"), row(3, "NaN")]);
        let (u, p) = problem(&mut w);
        assert_eq!(u[0].rows.iter().map(|r| r.generation).collect::<Vec<_>>(), [2]);
        assert!(p.as_deref().is_some_and(|p| p.contains("generation 3") && p.contains("finite")), "{p:?}");
        assert!(problem(&mut w).0.is_empty(), "said once");
        for (bad, want) in [
            (row(4294967295, "0.8"), "generation 4294967295 where generation 3 belongs"),
            (row(7, "0.8"), "generation 7 where generation 3 belongs"),
        ] {
            write(&[row(0, "0.5"), row(1, "0.6"), row(2, "0.7"), bad]);
            let (_, p) = problem(&mut w);
            assert!(p.as_deref().is_some_and(|p| p.contains(want)), "{p:?}");
        }
        // Another run's longer history in its place: read again from the start, not spliced.
        write(&[row(0, "0.1"), row(1, "0.2"), row(2, "0.3"), row(3, "0.4"), row(4, "0.45")]);
        let (u, p) = problem(&mut w);
        assert!(u[0].reset && p.is_none(), "{u:?}");
        assert_eq!(u[0].rows.iter().map(|r| r.best).collect::<Vec<_>>(), [0.1, 0.2, 0.3, 0.4, 0.45]);
        std::fs::write(&h, [0xffu8, 0xfe, 0x00, b'\n']).unwrap();
        assert_eq!(problem(&mut w).1.as_deref(), Some("history.csv is not text"));
        std::fs::remove_file(&h).unwrap();
        assert_eq!(problem(&mut w).1.as_deref(), Some("history.csv is gone"));
        std::fs::create_dir(&h).unwrap();
        assert_eq!(problem(&mut w).1.as_deref(), Some("history.csv is not a file"));
        std::fs::remove_dir_all(&run).unwrap();
        assert_eq!(problem(&mut w).1.as_deref(), Some("the run directory is gone"));
    }
}
