//! One lab session, as the named steps of its event loop: start the threads and the
//! watchers; draw when a frame is due; apply each event to the `App`; serve the requests
//! the app queued (`requests.rs`); and, on quit or a signal, wind down: stop or detach
//! the lab's own runs, and hand a running battery to the background if the user asked.

use super::app::App;
use super::event::{self, Event};
use super::evolution::{self, OwnRun};
use super::{background, data_base, job, render, save_result, terminal, watch, Options};
use mimic::{Error, Result};
use std::io::Write;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{mpsc, Arc};
use std::time::{Duration, Instant};

/// What the loop keeps between events: the channels, the lab's own runs and battery job,
/// and when it last drew.
pub struct Session<'a> {
    pub(super) opts: &'a Options,
    pub(super) tx: mpsc::Sender<Event>,
    rx: mpsc::Receiver<Event>,
    /// Directories for the history watcher to follow.
    pub(super) watch_tx: mpsc::Sender<PathBuf>,
    /// Where runs started here go (`--out`, else the data dir's runs/).
    pub(super) runs_base: PathBuf,
    pub(super) jobs: job::SingleJob,
    /// The runs this lab started or resumed, by the id their events carry.
    pub(super) own: Vec<OwnRun>,
    /// The last battery started, as a background process would run it (quit, then `d`).
    pub(super) battery: Option<background::Handoff>,
    /// `MIMIC_TTY_STATS`: a line per second of the bytes written to the terminal.
    stats: Option<std::fs::File>,
    bytes: Arc<AtomicU64>,
    t0: Instant,
    ticks: u64,
    /// Something changed since the last frame.
    pub(super) dirty: bool,
    last_draw: Option<Instant>,
    /// The signal that ended the session, if one did.
    signalled: Option<i32>,
}

impl<'a> Session<'a> {
    /// Starts the input, tick and signal threads and the history watcher (on `--attach`'s
    /// directories and the lab's own runs dir).
    pub fn start(opts: &'a Options, bytes: Arc<AtomicU64>) -> Result<Session<'a>> {
        let (tx, rx) = mpsc::channel::<Event>();
        event::spawn_input(tx.clone());
        event::spawn_tick(tx.clone());
        event::spawn_signals(tx.clone()).map_err(|e| Error::system(format!("cannot watch for signals: {e}")))?;
        let (watch_tx, watch_rx) = mpsc::channel::<PathBuf>();
        let txw = tx.clone();
        watch::spawn(watch_rx, move |u, st| {
            (u.is_empty() || txw.send(Event::History(u)).is_ok())
                && (st.is_empty() || txw.send(Event::Status(st)).is_ok())
        });
        for d in &opts.attach {
            let _ = watch_tx.send(d.clone());
        }
        // The lab's own runs dir is watched from the start: the runs of earlier sessions are
        // listed with their state (running if a process holds its lock — a detached run —,
        // stopped, done, error), so the directory itself is the lab's index of its runs and
        // no other index file is kept. (A dir with no run yet is not watched; each run
        // started here is added as it is made.)
        let runs_base = opts.out.clone().unwrap_or_else(evolution::default_runs_dir);
        if runs_base.is_dir() {
            let _ = watch_tx.send(runs_base.clone());
        }
        let txj = tx.clone();
        let jobs = job::SingleJob::new(Box::new(move |n, r| {
            let _ = txj.send(Event::JobDone(n, r));
        }));
        Ok(Session {
            opts,
            tx,
            rx,
            watch_tx,
            runs_base,
            jobs,
            own: vec![],
            battery: None,
            stats: std::env::var_os("MIMIC_TTY_STATS").and_then(|p| std::fs::File::create(p).ok()),
            bytes,
            t0: Instant::now(),
            ticks: 0,
            dirty: true,
            last_draw: None,
            signalled: None,
        })
    }

    /// Draws the app if something changed, at most one frame a tick.
    pub fn draw_if_due(&mut self, term: &mut terminal::Term, app: &App) -> Result<()> {
        if self.dirty && self.last_draw.is_none_or(|t| t.elapsed() >= event::TICK.mul_f64(0.9)) {
            terminal::frame(term, |f| render::draw(app, f.area(), f.buffer_mut()))
                .map_err(|e| Error::system(format!("terminal: {e}")))?;
            self.dirty = false;
            self.last_draw = Some(Instant::now());
        }
        Ok(())
    }

    /// The next event, waiting for it; `None` when every sender is gone.
    pub fn next_event(&self) -> Option<Event> {
        self.rx.recv().ok()
    }

    /// Applies `ev` to the app (a signal quits it).
    pub fn apply(&mut self, app: &mut App, ev: Event) {
        self.dirty |= match ev {
            Event::Key(k) => app.key(k),
            Event::Mouse(m) => app.mouse(m),
            Event::Resize => true,
            Event::Signal(s) => {
                self.signalled = Some(s);
                app.quit = true;
                false
            }
            Event::Tick => {
                self.ticks += 1;
                if let (Some(f), true) = (self.stats.as_mut(), self.ticks.is_multiple_of(10)) {
                    let b = self.bytes.load(Ordering::Relaxed);
                    let _ = writeln!(f, "{:.1} {b}", self.t0.elapsed().as_secs_f64());
                }
                let p = self.jobs.is_running().then(|| self.jobs.progress.lock().unwrap().clone());
                app.tick() | app.set_job(p)
            }
            Event::Evolution(id, m) => app.on_evolution(id, m),
            Event::History(u) => app.on_history(u),
            Event::Status(s) => app.on_status(s),
            Event::JobDone(n, r) => {
                if let Ok(t) = &r {
                    save_result(self.opts, t, app);
                }
                app.on_job_done(n, r)
            }
        };
    }

    /// Serves every request the app queued (`requests.rs`).
    pub fn serve_requests(&mut self, app: &mut App) {
        let reqs: Vec<_> = app.requests.drain(..).collect();
        for req in reqs {
            self.dirty = true;
            self.serve(app, req);
        }
    }

    /// Ends the session. Quitting loses nothing: each run stops at its next generation
    /// boundary (or, on `s` or a signal, is left mid-generation after 3 s, its last
    /// checkpoint intact) and resumes with `R` in the lab or `mimic evolve --resume`. On
    /// `d` (detach) the lab waits for each live run's checkpoint, so that its lock is
    /// free, and hands it to a detached `mimic evolve --resume DIR`; a battery still
    /// running goes on in its own process. What became of each goes into `notes`.
    pub fn wind_down(mut self, term: &mut terminal::Term, app: &mut App, notes: &mut Vec<String>) -> Result<()> {
        let detach = app.detach && self.signalled.is_none();
        let own = &mut self.own;
        let alive: Vec<usize> = (0..own.len()).filter(|&i| !own[i].finished() && !own[i].stopping()).collect();
        for r in own.iter() {
            r.stop();
        }
        if detach && !alive.is_empty() {
            app.dialog = None;
            app.help = false;
            app.notice = Some(format!("detaching: waiting for {} run(s) to reach a checkpoint…", alive.len()));
            let _ = terminal::frame(term, |f| render::draw(app, f.area(), f.buffer_mut()));
        }
        let wait = Duration::from_secs(if detach { 600 } else { 3 });
        let deadline = Instant::now() + wait;
        for r in own.iter_mut() {
            r.stop_and_wait(deadline.saturating_duration_since(Instant::now()));
        }
        for &i in &alive {
            let r = &own[i];
            let d = r.dir.display();
            if !r.stopped_at_checkpoint() {
                if !r.finished() {
                    notes.push(format!(
                        "{d}: left mid-generation, its last checkpoint intact: mimic evolve --resume {d}"
                    ));
                }
            } else if detach {
                match evolution::detach(&r.dir, r.threads) {
                    Ok(pid) => notes.push(format!(
                        "{d}: goes on in the background (pid {pid}, log in evolve.log): mimic status {d}"
                    )),
                    Err(e) => notes.push(format!("{e}; resume it with mimic evolve --resume {d}")),
                }
            } else {
                notes.push(format!(
                    "{d}: stopped at a checkpoint: R in the lab's Runs pane or mimic evolve --resume {d}"
                ));
            }
        }
        self.jobs.cancel();
        // A battery still running when the user chose to detach goes on in its own process,
        // from its first repetition (the lab's partial counts go with the lab).
        if let (true, Some(_), Some(h)) = (detach, &app.job, self.battery.take()) {
            let base = data_base(self.opts);
            notes.push(match background::write(&base, &h).and_then(|f| background::spawn(&f).map(|p| (f, p))) {
                Ok((f, (pid, log))) => format!(
                    "{}: finishes in the background (pid {pid}, log {}); the next lab shows its table (or: mimic tui --finish-battery {})",
                    h.battery.name(),
                    log.display(),
                    f.display()
                ),
                Err(e) => format!("{}: could not go on in the background: {e}", h.battery.name()),
            });
        }
        // Ended by a signal: the caller restores the terminal, and the exit says so (75).
        match self.signalled {
            Some(_) => Err(Error::Stopped),
            None => Ok(()),
        }
    }
}
