//! Evolution runs started from the lab: created with `evolve::run::create` and driven
//! by `evolve::run::run` on a background thread — the same code as `mimic evolve`, so
//! every generation is checkpointed and `mimic evolve --resume DIR` continues a run the
//! lab was quit in.

use crate::evolve::run::{self, Progress, RunSpec};
use crate::evolve::store::RunDir;
use crate::Error;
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
    stop: Arc<AtomicBool>,
    handle: Option<JoinHandle<()>>,
}

/// Where the lab puts runs it starts: `<data dir>/runs`.
pub fn default_runs_dir() -> PathBuf {
    directories::ProjectDirs::from("org", "mimic", "mimic")
        .map(|d| d.data_dir().join("runs"))
        .unwrap_or_else(|| PathBuf::from("mimic-runs"))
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
    ) -> crate::Result<OwnRun> {
        let rd = RunDir::new(&dir);
        run::create(&rd, spec)?;
        let stop = Arc::new(AtomicBool::new(false));
        let s = stop.clone();
        let handle = std::thread::Builder::new()
            .name("mimic-evolve".into())
            .spawn(move || {
                let r = run::run(&rd, threads, None, &s, |p| send(EvoMsg::Progress(*p)));
                send(match r {
                    Ok(_) => EvoMsg::Done,
                    Err(Error::Stopped) => EvoMsg::Stopped,
                    Err(e) => EvoMsg::Failed(e.to_string()),
                })
            })
            .map_err(|e| Error::input(format!("cannot start the evolution thread: {e}")))?;
        Ok(OwnRun { dir, stop, handle: Some(handle) })
    }

    /// Asks the run to stop at its next generation boundary.
    pub fn stop(&self) {
        self.stop.store(true, Ordering::SeqCst);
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
                let _ = h.join();
            }
        }
    }
}
