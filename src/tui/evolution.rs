//! Evolution runs started from the lab: created with `evolve::run::create` and driven
//! by `evolve::run::run` on a background thread — the same code as `mimic evolve`, so
//! every generation is checkpointed and `mimic evolve --resume DIR` continues a run the
//! lab was quit in. A stopped run is resumed in the lab with `OwnRun::resume` (`R` in the
//! Runs pane), and quitting with `d` hands each live run to a detached `mimic evolve
//! --resume` ([`detach`]).

use mimic::evolve::run::{self, Progress, RunSpec};
use mimic::evolve::store::RunDir;
use mimic::Error;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::thread::JoinHandle;

#[derive(Clone, Debug, PartialEq)]
pub enum EvoMsg {
    Progress(Progress),
    /// Finished all generations.
    Done,
    /// Stopped on request after a checkpoint.
    Stopped,
    Failed(String),
}

pub struct OwnRun {
    pub dir: PathBuf,
    /// The worker threads it evolves with (a detached run keeps them).
    pub threads: usize,
    stop: Arc<AtomicBool>,
    /// Returns whether the run ended because it was asked to stop (at a checkpoint).
    handle: Option<JoinHandle<bool>>,
    stopped: Option<bool>,
}

/// Where the lab puts runs it starts: `<data dir>/runs`.
pub fn default_runs_dir() -> PathBuf {
    super::project_dirs().map(|d| d.data_dir().join("runs")).unwrap_or_else(|| PathBuf::from("mimic-runs"))
}

/// A fresh directory name under `base` for a run.
pub fn fresh_dir(base: &Path, spec: &RunSpec) -> PathBuf {
    let stem = format!("phase{}-seed{}-g{}", spec.phase, spec.seed, spec.generations);
    let mut p = base.join(&stem);
    let mut k = 2;
    while p.exists() {
        p = base.join(format!("{stem}-{k}"));
        k += 1;
    }
    p
}

impl OwnRun {
    /// Creates the run directory and starts evolving on a background thread.
    pub fn start(
        dir: PathBuf,
        spec: &RunSpec,
        threads: usize,
        send: impl Fn(EvoMsg) + Send + 'static,
    ) -> mimic::Result<OwnRun> {
        run::create(&RunDir::new(&dir), spec)?;
        OwnRun::spawn(dir, threads, send)
    }

    /// Resumes the stopped run in `dir` on a background thread, as `mimic evolve --resume
    /// DIR` does: the same checks first (its run.ron, checkpoint and history are read
    /// before anything is written), then `run::run`, which takes the run's lock — a run
    /// another process is evolving is refused here, as the CLI refuses it.
    pub fn resume(dir: PathBuf, threads: usize, send: impl Fn(EvoMsg) + Send + 'static) -> mimic::Result<OwnRun> {
        let rd = RunDir::new(&dir);
        let info = rd.load_info()?;
        let cp = rd.load_checkpoint(&info)?;
        rd.load_history(cp.generations_done)?;
        if cp.generations_done >= info.generations {
            return Err(Error::input(format!("{}: finished already (nothing to resume)", dir.display())));
        }
        if mimic::evolve::status::lock_held(&dir) {
            return Err(Error::input(format!("{}: another mimic process is evolving this run", dir.display())));
        }
        OwnRun::spawn(dir, threads, send)
    }

    fn spawn(dir: PathBuf, threads: usize, send: impl Fn(EvoMsg) + Send + 'static) -> mimic::Result<OwnRun> {
        let rd = RunDir::new(&dir);
        let stop = Arc::new(AtomicBool::new(false));
        let s = stop.clone();
        let handle = std::thread::Builder::new()
            .name("mimic-evolve".into())
            .spawn(move || {
                let r = run::run(&rd, threads, None, &s, |p| send(EvoMsg::Progress(*p)));
                // The lock is released here, before the message: whoever hears `Stopped`
                // can take the run over.
                let stopped = matches!(r, Err(Error::Stopped));
                send(match r {
                    Ok(_) => EvoMsg::Done,
                    Err(Error::Stopped) => EvoMsg::Stopped,
                    Err(e) => EvoMsg::Failed(e.to_string()),
                });
                stopped
            })
            .map_err(|e| Error::system(format!("cannot start the evolution thread: {e}")))?;
        Ok(OwnRun { dir, threads, stop, handle: Some(handle), stopped: None })
    }

    /// Asks the run to stop at its next generation boundary.
    pub fn stop(&self) {
        self.stop.store(true, Ordering::SeqCst);
    }

    /// Whether it was asked to stop (`x`, or the lab quitting).
    pub fn stopping(&self) -> bool {
        self.stop.load(Ordering::SeqCst)
    }

    pub fn finished(&self) -> bool {
        self.handle.as_ref().is_none_or(|h| h.is_finished())
    }

    /// Stops and waits up to `wait` for the current generation to finish. Nothing is
    /// lost either way: the last checkpoint stands, and files are written atomically.
    pub fn stop_and_wait(&mut self, wait: std::time::Duration) {
        self.stop();
        let t0 = std::time::Instant::now();
        while !self.finished() && t0.elapsed() < wait {
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        if self.finished() {
            if let Some(h) = self.handle.take() {
                self.stopped = Some(h.join().unwrap_or(false));
            }
        }
    }

    /// Whether its thread has ended (joined by `stop_and_wait`) because it was asked to
    /// stop: the run is unfinished, at a checkpoint, and its lock is free.
    pub fn stopped_at_checkpoint(&self) -> bool {
        self.stopped == Some(true)
    }
}

/// Starts `mimic evolve --resume DIR --quiet` (this same executable) for a run the lab
/// stopped, detached from the lab: its own process group (so neither the lab's exit nor
/// the terminal's hangup reaches it), stdin from /dev/null, stdout and stderr appended to
/// `DIR/evolve.log`. Call it only once the lab's thread has released the run's lock
/// (`stopped_at_checkpoint`): the new process takes it, and `mimic status` and the next
/// lab see the run as `running`. Returns the process id.
pub fn detach(dir: &Path, threads: usize) -> mimic::Result<u32> {
    let log_path = dir.join("evolve.log");
    let log =
        std::fs::OpenOptions::new().create(true).append(true).open(&log_path).map_err(|e| Error::io(&log_path, e))?;
    let threads = threads.to_string();
    let args = [
        "evolve".as_ref(),
        "--resume".as_ref(),
        dir.as_os_str(),
        "--threads".as_ref(),
        threads.as_ref(),
        "--quiet".as_ref(),
    ];
    super::detached::spawn(&args, log, &log_path, &format!("mimic evolve --resume {}", dir.display()))
}
