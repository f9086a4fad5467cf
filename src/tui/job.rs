//! Background jobs launched from menus (post-evaluation batteries), after gitui's
//! `AsyncSingleJob`: at most one job runs; asking for another while one runs keeps only
//! the newest pending request; progress is read through a lock; `C` then `y` sets a cancel flag
//! the job checks between repetitions.

use super::results::TableView;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

/// Progress a job reports, read by the UI on every tick.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct JobProgress {
    pub name: String,
    pub done: u64,
    pub total: u64,
    /// When the job began (set by [`SingleJob::spawn`]): what its ETA is reckoned from.
    pub started: Option<std::time::Instant>,
}

impl JobProgress {
    /// Seconds left at the pace so far, once anything is done (`None` before, or when
    /// nothing says when it began).
    pub fn eta_seconds(&self) -> Option<f64> {
        let t0 = self.started?;
        (self.done > 0 && self.total >= self.done)
            .then(|| t0.elapsed().as_secs_f64() * (self.total - self.done) as f64 / self.done as f64)
    }

    /// `1480/4000 · ETA 6s` (without the ETA until one is known).
    pub fn counts_text(&self) -> String {
        match self.eta_seconds() {
            Some(e) => format!("{}/{} · ETA {}", self.done, self.total, mimic::evolve::run::human_duration(e)),
            None => format!("{}/{}", self.done, self.total),
        }
    }

    pub fn ratio(&self) -> f64 {
        if self.total == 0 {
            0.0
        } else {
            (self.done as f64 / self.total as f64).clamp(0.0, 1.0)
        }
    }
}

/// A battery the lab can run: the posteval module computes, this only drives it.
pub trait Job: Send + 'static {
    fn name(&self) -> String;
    /// Runs to the end or until `cancel` is set (then returns `Err("cancelled")`),
    /// updating `progress` as it goes.
    fn run(&mut self, progress: &Mutex<JobProgress>, cancel: &AtomicBool) -> Result<TableView, String>;
}

pub type Done = Box<dyn Fn(String, Result<TableView, String>) + Send + Sync>;

pub struct SingleJob {
    pending: Arc<Mutex<Option<Box<dyn Job>>>>,
    running: Arc<AtomicBool>,
    pub progress: Arc<Mutex<JobProgress>>,
    cancel: Arc<AtomicBool>,
    done: Arc<Done>,
}

impl SingleJob {
    pub fn new(done: Done) -> SingleJob {
        SingleJob {
            pending: Arc::new(Mutex::new(None)),
            running: Arc::new(AtomicBool::new(false)),
            progress: Arc::new(Mutex::new(JobProgress::default())),
            cancel: Arc::new(AtomicBool::new(false)),
            done: Arc::new(done),
        }
    }

    pub fn is_running(&self) -> bool {
        self.running.load(Ordering::SeqCst)
    }

    /// Cancels the running job (a pending one is dropped too). Under the pending lock, so
    /// it cannot fall between the worker taking a job and clearing the flag for it.
    pub fn cancel(&self) {
        let mut p = self.pending.lock().unwrap();
        p.take();
        self.cancel.store(true, Ordering::SeqCst);
    }

    /// Runs `job` now, or after the running one (replacing any older pending job).
    pub fn spawn(&self, job: Box<dyn Job>) {
        *self.pending.lock().unwrap() = Some(job);
        if self.running.swap(true, Ordering::SeqCst) {
            return;
        }
        let (pending, running, progress, cancel, done) =
            (self.pending.clone(), self.running.clone(), self.progress.clone(), self.cancel.clone(), self.done.clone());
        std::thread::Builder::new()
            .name("mimic-job".into())
            .spawn(move || loop {
                // Take the job and clear the cancel flag for it in one step (see `cancel`).
                let next = {
                    let mut p = pending.lock().unwrap();
                    let j = p.take();
                    if j.is_some() {
                        cancel.store(false, Ordering::SeqCst);
                    }
                    j
                };
                let Some(mut job) = next else {
                    running.store(false, Ordering::SeqCst);
                    // A job pushed between the take and the store would be stranded: retry once.
                    if pending.lock().unwrap().is_some() && !running.swap(true, Ordering::SeqCst) {
                        continue;
                    }
                    return;
                };
                let name = job.name();
                *progress.lock().unwrap() =
                    JobProgress { name: name.clone(), done: 0, total: 0, started: Some(std::time::Instant::now()) };
                let r = job.run(&progress, &cancel);
                done(name, r);
            })
            .expect("spawn job thread");
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tui::results::TableKind;
    use std::sync::mpsc;

    struct Count(u64, u64);
    impl Job for Count {
        fn name(&self) -> String {
            format!("count {}", self.0)
        }
        fn run(&mut self, p: &Mutex<JobProgress>, cancel: &AtomicBool) -> Result<TableView, String> {
            for i in 0..self.0 {
                if cancel.load(Ordering::SeqCst) {
                    return Err("cancelled".into());
                }
                std::thread::sleep(std::time::Duration::from_millis(self.1));
                let mut g = p.lock().unwrap();
                g.done = i + 1;
                g.total = self.0;
            }
            Ok(TableView::empty(TableKind::Individual))
        }
    }

    #[test]
    fn keeps_only_the_newest_pending_job_and_cancels() {
        let (tx, rx) = mpsc::channel();
        let tx = Mutex::new(tx);
        let j = SingleJob::new(Box::new(move |n, r| tx.lock().unwrap().send((n, r.is_ok())).unwrap()));
        let wait = std::time::Duration::from_secs(60);
        let started = |name: &str| {
            let t0 = std::time::Instant::now();
            while j.progress.lock().unwrap().name != name && t0.elapsed() < wait {
                std::thread::sleep(std::time::Duration::from_millis(1));
            }
        };
        j.spawn(Box::new(Count(20, 5)));
        started("count 20");
        j.spawn(Box::new(Count(1, 0)));
        j.spawn(Box::new(Count(2, 0)));
        let a = rx.recv_timeout(wait).unwrap();
        let b = rx.recv_timeout(wait).unwrap();
        assert_eq!(a, ("count 20".into(), true));
        assert_eq!(b, ("count 2".into(), true), "count 1 was replaced while pending");
        assert_eq!(j.progress.lock().unwrap().done, 2);
        j.spawn(Box::new(Count(1000, 2)));
        // Cancel once it runs (a pending job is dropped by cancel without a report).
        started("count 1000");
        j.cancel();
        assert_eq!(rx.recv_timeout(wait).unwrap(), ("count 1000".into(), false));
    }

    #[test]
    fn a_cancel_right_after_spawn_is_never_lost() {
        // Either the job is dropped while pending (no report) or it runs and sees the
        // flag (reports cancelled); it never runs to the end.
        for _ in 0..200 {
            let (tx, rx) = mpsc::channel();
            let tx = Mutex::new(tx);
            let j = SingleJob::new(Box::new(move |n, r| tx.lock().unwrap().send((n, r.is_ok())).unwrap()));
            j.spawn(Box::new(Count(50, 1)));
            j.cancel();
            let t0 = std::time::Instant::now();
            while j.is_running() && t0.elapsed() < std::time::Duration::from_secs(60) {
                std::thread::sleep(std::time::Duration::from_millis(1));
            }
            if let Ok(r) = rx.try_recv() {
                assert_eq!(r, ("count 50".into(), false));
            }
        }
    }
}
