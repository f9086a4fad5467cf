//! Watching run directories written by `mimic evolve` (or another lab): poll each
//! `history.csv` for a new size or mtime about once a second and read only the new
//! tail. A directory without `run.ron` is watched as all the run directories up to two
//! levels below it, including ones that appear later — a `mimic replicate` directory
//! (`phase1/run-KK`, `phase2/run-KK`, written by many Slurm tasks at once) shows one curve
//! per run, even before its first run exists.

use crate::evolve::store::{HistoryRow, RunDir, HISTORY_FILE, RUN_FILE};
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
    pub meta: Option<(u8, u32)>,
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
    let top = if root.join(crate::replicate::plan::PLAN_FILE).exists() {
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
    root.join(crate::replicate::plan::PLAN_FILE).exists() || !expand(root).is_empty()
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
}

/// Parses one `history.csv` data line.
pub fn parse_row(line: &str) -> Option<HistoryRow> {
    let v: Vec<f64> = line.split(',').map(|s| s.trim().parse::<f64>()).collect::<Result<_, _>>().ok()?;
    (v.len() == 5).then(|| HistoryRow { generation: v[0] as u32, best: v[1], mean: v[2], worst: v[3], seconds: v[4] })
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
                    self.tails.push(Tail { dir: d, offset: 0, seen: None });
                }
            }
        }
        self.tails.iter_mut().filter_map(poll_one).collect()
    }
}

fn poll_one(t: &mut Tail) -> Option<HistoryUpdate> {
    let p = t.dir.join(HISTORY_FILE);
    let md = std::fs::metadata(&p).ok()?;
    let now = (md.len(), md.modified().unwrap_or(SystemTime::UNIX_EPOCH));
    if t.seen == Some(now) {
        return None;
    }
    let first = t.seen.is_none();
    t.seen = Some(now);
    let reset = md.len() < t.offset;
    if reset {
        t.offset = 0;
    }
    let mut f = std::fs::File::open(&p).ok()?;
    f.seek(SeekFrom::Start(t.offset)).ok()?;
    let mut buf = String::new();
    f.read_to_string(&mut buf).ok()?;
    // Only whole lines: a line without its newline is read again next time.
    let whole = buf.rfind('\n').map_or(0, |i| i + 1);
    t.offset += whole as u64;
    let rows: Vec<HistoryRow> = buf[..whole].lines().filter_map(parse_row).collect();
    if rows.is_empty() && !reset && !first {
        return None;
    }
    let meta = RunDir::new(&t.dir).load_info().ok().map(|i| (i.phase, i.generations));
    Some(HistoryUpdate { dir: t.dir.clone(), reset, rows, meta })
}

/// Polls on its own thread: every second, and at once when a root arrives on `add`.
pub fn spawn(
    add: std::sync::mpsc::Receiver<PathBuf>,
    send: impl Fn(Vec<HistoryUpdate>) -> bool + Send + 'static,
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
                if !u.is_empty() && !send(u) {
                    return;
                }
            }
        })
        .expect("spawn watcher thread")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::evolve::store::HISTORY_HEADER;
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
        std::fs::write(d.path().join(crate::replicate::plan::PLAN_FILE), "()").unwrap();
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
}
