//! The lab: `mimic` with no arguments. The core computes; this module asks and draws.
//!
//! Threads (after bottom): input, tick, the history watcher, evolution runs and one
//! battery job all send one `Event` enum down one channel; the loop below blocks on it,
//! updates the `App` and redraws only when something changed, at most ~10 frames a
//! second, each inside a synchronized update.
//!
//! ```text
//! ┌ Arena ───────────────────┬ Neurons ─────────┐
//! │   ☼  (goal, 1.5·d0)      │ IR0 ▁▂▃…         │
//! │        o→ trail          ├ Fitness ─────────┤
//! │                          │ ⣀⣠⠤⠒ best/mean   │
//! └──────────────────────────┴──────────────────┘
//!  ▶ shipped/phase2/agent-0 seed 1 step 42/600 ×1 │ ?:help q:quit …      (status line)
//! ```

pub mod app;
pub mod background;
pub mod batteries;
pub mod dialog;
pub mod event;
pub mod evolution;
pub mod export;
pub mod job;
pub mod keyfile;
pub mod keyname;
pub mod keys;
pub mod lab_forms;
pub mod layout;
pub mod panes;
pub mod remember;
pub mod render;
pub mod results;
pub mod saved_results;
pub mod shipped;
pub mod shipped_results;
pub mod social;
pub mod stepper;
pub mod terminal;
pub mod theme;
pub mod trial_run;
pub mod watch;

#[cfg(test)]
mod tests;

use app::{App, Request, RunCurve, RunState};
use dialog::Dialog;
use event::Event;
use evolution::OwnRun;
use mimic::evolve::run::RunSpec;
use mimic::{Config, Error, Result};
use std::io::Write;
use std::path::PathBuf;
use std::sync::mpsc;
use std::time::{Duration, Instant};

#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Run directories (or directories of run directories) to watch.
    pub attach: Vec<PathBuf>,
    /// ASCII markers for terminals without braille.
    pub ascii: bool,
    /// Layout to open on.
    pub layout: Option<String>,
    /// Where runs started from the lab go (default: the data dir).
    pub out: Option<PathBuf>,
    /// No mouse capture (the terminal's own selection keeps working).
    pub no_mouse: bool,
    /// The file of what the lab remembers between starts (`remember::path()` for the
    /// binary; none in tests).
    pub remember: Option<PathBuf>,
    /// The key map to read (`--keys`, or `keyfile::path()` if it exists, for the
    /// binary); none: the default keys.
    pub keys: Option<PathBuf>,
}

/// The user's config and data dirs (`directories`), the one place they are named.
pub(crate) fn project_dirs() -> Option<directories::ProjectDirs> {
    directories::ProjectDirs::from("org", "mimic", "mimic")
}

/// Builds the app the way the binary opens it (also used by tests, without a terminal).
pub fn build_app(opts: &Options) -> Result<App> {
    // A key map that cannot be used stops the lab before it starts (exit 2, one line).
    let keys = match &opts.keys {
        Some(p) => keyfile::load(p)?,
        None => keys::KeyMap::default(),
    };
    let user_layouts = project_dirs().map(|d| d.config_dir().join("layouts"));
    let (layouts, mut errors) = layout::load_all(user_layouts.as_deref());
    let mut app = App::new(shipped::genomes(), layouts, theme::Theme::from_env(), opts.ascii);
    app.keys = keys;
    let (saved, bad) = saved_results::load_latest(&data_base(opts));
    for t in saved {
        app.put_table(t);
    }
    errors.extend(bad);
    if let Some(p) = &opts.remember {
        let (r, note) = remember::load(p);
        errors.extend(note);
        if let Some(l) = r.layout.as_deref().filter(|_| opts.layout.is_none()) {
            // A remembered layout that is gone (a user file removed) is just not used.
            app.set_layout(l);
        }
        if let Some(i) = r.speed.and_then(|v| stepper::SPEEDS.iter().position(|&s| s == v)) {
            app.stepper.speed = i;
        }
        app.recent = r.attached;
    }
    for d in opts.attach.iter().rev() {
        app.remember_attached(d.clone());
    }
    if let Some(l) = &opts.layout {
        // A path to a layout file (`--layout my.ron`, `--layout ~/x/wide.ron`) is read as
        // it is, named after its file, beside the shipped and the user's layouts.
        let file = std::path::Path::new(l);
        if l.ends_with(".ron") || l.contains('/') {
            let text = std::fs::read_to_string(file)
                .map_err(|e| Error::input(format!("--layout {l}: cannot read it: {e}")))?;
            let name = file.file_stem().and_then(|s| s.to_str()).unwrap_or(l).to_string();
            let parsed = layout::PaneLayout::parse(&name, &text)
                .map_err(|e| Error::input(format!("--layout {l}: does not parse ({e})")))?;
            app.layouts.retain(|x| x.name != name);
            app.layouts.push(parsed);
            app.set_layout(&name);
        } else if !app.set_layout(l) {
            // A user layout file of that name that is there but cannot be used: say why.
            let file = user_layouts.as_deref().map(|d| d.join(format!("{l}.ron")));
            if let Some(f) = file.filter(|f| f.exists()) {
                let at = f.display().to_string();
                let why = errors.iter().find_map(|e| e.strip_prefix(&at)).unwrap_or("").to_string();
                let why = why.trim_end_matches("; using the shipped layouts").trim_start_matches(": ");
                return Err(Error::input(format!("--layout {l}: {at} does not parse ({why})")));
            }
            let names: Vec<_> = app.layouts.iter().map(|l| l.name.as_str()).collect();
            return Err(Error::input(format!("no layout named {l:?}; there are: {}", names.join(", "))));
        }
    }
    // Attached runs: their table is the first thing shown.
    if !opts.attach.is_empty() {
        if let Some(i) = app.current_layout().panes().iter().position(|&p| p == layout::PaneKind::Runs) {
            app.focus = i;
        }
    }
    if !errors.is_empty() {
        app.dialog = Some(Dialog::Message(errors.join("\n")));
    }
    for d in &opts.attach {
        if !watch::watchable(d) {
            return Err(Error::input(format!(
                "{}: not a run directory (no run.ron in it or two levels below, no replicate.ron)",
                d.display()
            )));
        }
    }
    Ok(app)
}

pub fn run(opts: Options) -> Result<()> {
    let mut app = build_app(&opts)?;
    if let Some(why) = terminal::refuse(std::env::var("TERM").ok().as_deref()) {
        return Err(Error::input(why));
    }
    terminal::install_panic_hook();
    let (mut term, bytes) = terminal::setup(app.theme.depth, !opts.no_mouse)
        .map_err(|e| Error::system(format!("cannot set up the terminal: {e}")))?;
    let mut notes = vec![];
    let r = event_loop(&mut term, &mut app, &opts, bytes, &mut notes);
    drop(term);
    terminal::restore();
    if let Some(p) = &opts.remember {
        let r = remember::Remembered {
            layout: Some(app.current_layout().name.clone()),
            speed: Some(stepper::SPEEDS[app.stepper.speed]),
            attached: app.recent.clone(),
        };
        if let Err(e) = remember::save(p, &r) {
            notes.push(format!("could not remember the lab's settings: {e}"));
        }
    }
    // What became of the lab's own runs, on the main screen where it stays readable.
    for n in notes {
        eprintln!("{n}");
    }
    r
}

fn event_loop(
    term: &mut terminal::Term,
    app: &mut App,
    opts: &Options,
    bytes: std::sync::Arc<std::sync::atomic::AtomicU64>,
    notes: &mut Vec<String>,
) -> Result<()> {
    let (tx, rx) = mpsc::channel::<Event>();
    event::spawn_input(tx.clone());
    event::spawn_tick(tx.clone());
    event::spawn_signals(tx.clone()).map_err(|e| Error::system(format!("cannot watch for signals: {e}")))?;
    let mut signalled = None;
    let (watch_tx, watch_rx) = mpsc::channel::<PathBuf>();
    let txw = tx.clone();
    watch::spawn(watch_rx, move |u, st| {
        (u.is_empty() || txw.send(Event::History(u)).is_ok()) && (st.is_empty() || txw.send(Event::Status(st)).is_ok())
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
    let mut own: Vec<OwnRun> = vec![];
    // The last battery started, as a background process would run it (quit, then `d`).
    let mut battery: Option<background::Handoff> = None;
    let mut stats = std::env::var_os("MIMIC_TTY_STATS").and_then(|p| std::fs::File::create(p).ok());
    let t0 = Instant::now();
    let mut ticks = 0u64;
    let mut dirty = true;
    let mut last_draw: Option<Instant> = None;
    let io = |e: std::io::Error| Error::system(format!("terminal: {e}"));
    loop {
        if dirty && last_draw.is_none_or(|t| t.elapsed() >= event::TICK.mul_f64(0.9)) {
            terminal::frame(term, |f| render::draw(app, f.area(), f.buffer_mut())).map_err(io)?;
            dirty = false;
            last_draw = Some(Instant::now());
        }
        let Ok(ev) = rx.recv() else { break };
        dirty |= match ev {
            Event::Key(k) => app.key(k),
            Event::Mouse(m) => app.mouse(m),
            Event::Resize => true,
            Event::Signal(s) => {
                signalled = Some(s);
                app.quit = true;
                false
            }
            Event::Tick => {
                ticks += 1;
                if let (Some(f), true) = (stats.as_mut(), ticks.is_multiple_of(10)) {
                    let b = bytes.load(std::sync::atomic::Ordering::Relaxed);
                    let _ = writeln!(f, "{:.1} {b}", t0.elapsed().as_secs_f64());
                }
                let p = jobs.is_running().then(|| jobs.progress.lock().unwrap().clone());
                app.tick() | app.set_job(p)
            }
            Event::Evolution(id, m) => app.on_evolution(id, m),
            Event::History(u) => app.on_history(u),
            Event::Status(s) => app.on_status(s),
            Event::JobDone(n, r) => {
                if let Ok(t) = &r {
                    save_result(opts, t, app);
                }
                app.on_job_done(n, r)
            }
        };
        let reqs: Vec<Request> = app.requests.drain(..).collect();
        for req in reqs {
            dirty = true;
            match req {
                Request::StartRun { phase, seed, generations, threads, seed_genome } => {
                    let spec = RunSpec {
                        phase,
                        seed,
                        generations,
                        config: Config::default(),
                        seed_genome: seed_genome.map(|i| app.genomes[i].file.clone()),
                    };
                    let dir = evolution::fresh_dir(&runs_base, &spec);
                    let id = own.len();
                    let txe = tx.clone();
                    match OwnRun::start(dir.clone(), &spec, threads, move |m| {
                        let _ = txe.send(Event::Evolution(id, m));
                    }) {
                        Ok(r) => {
                            own.push(r);
                            let label = dir.file_name().map_or("run".into(), |n| n.to_string_lossy().into_owned());
                            app.runs.push(RunCurve {
                                label,
                                dir: Some(dir.clone()),
                                phase,
                                generations,
                                rows: vec![],
                                state: RunState::Running,
                                eta_seconds: None,
                                own: Some(id),
                                status: None,
                            });
                            app.run_sel = app.runs.len() - 1;
                            // Its Runs row: the same status as an attached run's.
                            let _ = watch_tx.send(dir.clone());
                            app.notice = Some(format!("evolving in {}", dir.display()));
                        }
                        Err(e) => app.dialog = Some(Dialog::Message(e.to_string())),
                    }
                }
                Request::Attach(p) => {
                    app.notice = Some(format!("watching {}", p.display()));
                    let _ = watch_tx.send(p);
                }
                Request::StopRun(id) => {
                    if let Some(r) = own.get(id) {
                        r.stop();
                    }
                }
                Request::SignalRun { dir, pid } => {
                    app.notice = Some(match mimic::evolve::stop::stop(&dir, pid) {
                        Ok(()) => format!("sent SIGTERM to pid {pid}: {} stops after this generation", dir.display()),
                        Err(e) => e.to_string(),
                    });
                }
                Request::ResumeRun(dir) => {
                    let id = own.len();
                    let txe = tx.clone();
                    // One thread, as the `e` form's default (results do not depend on it).
                    match OwnRun::resume(dir.clone(), 1, move |m| {
                        let _ = txe.send(Event::Evolution(id, m));
                    }) {
                        Ok(r) => {
                            own.push(r);
                            app.mark_own(&dir, id);
                            let _ = watch_tx.send(dir.clone());
                            app.notice = Some(format!("resumed {}", dir.display()));
                        }
                        Err(e) => app.notice = Some(e.to_string()),
                    }
                }
                Request::Battery { kind, genome, reps, demonstrator, seed } => {
                    let g = &app.genomes[genome.min(app.genomes.len() - 1)];
                    match batteries::make(kind, g, reps, demonstrator, seed) {
                        Ok(j) => {
                            jobs.spawn(j);
                            battery = Some(background::Handoff::new(kind, g, reps, demonstrator, seed));
                        }
                        Err(e) => app.dialog = Some(Dialog::Message(e)),
                    }
                }
                Request::CancelJob => jobs.cancel(),
                Request::Export(i) => {
                    let g = &app.genomes[i.min(app.genomes.len() - 1)];
                    app.notice = Some(match export::write(&data_base(opts).join("exports"), g) {
                        Ok(said) => said,
                        Err(e) => format!("could not export {}: {e}", g.name),
                    });
                }
            }
        }
        if app.quit {
            break;
        }
    }
    // Quitting loses nothing: each run stops at its next generation boundary (or, on `s`
    // or a signal, is left mid-generation after 3 s, its last checkpoint intact) and
    // resumes with `R` in the lab or `mimic evolve --resume`. On `d` (detach) the lab
    // waits for each live run's checkpoint, so that its lock is free, and hands it to a
    // detached `mimic evolve --resume DIR`.
    let detach = app.detach && signalled.is_none();
    let alive: Vec<usize> = (0..own.len()).filter(|&i| !own[i].finished() && !own[i].stopping()).collect();
    for r in &own {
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
    for r in &mut own {
        r.stop_and_wait(deadline.saturating_duration_since(Instant::now()));
    }
    for &i in &alive {
        let r = &own[i];
        let d = r.dir.display();
        if !r.stopped_at_checkpoint() {
            if !r.finished() {
                notes.push(format!("{d}: left mid-generation, its last checkpoint intact: mimic evolve --resume {d}"));
            }
        } else if detach {
            match evolution::detach(&r.dir, r.threads) {
                Ok(pid) => notes
                    .push(format!("{d}: goes on in the background (pid {pid}, log in evolve.log): mimic status {d}")),
                Err(e) => notes.push(format!("{e}; resume it with mimic evolve --resume {d}")),
            }
        } else {
            notes.push(format!("{d}: stopped at a checkpoint: R in the lab's Runs pane or mimic evolve --resume {d}"));
        }
    }
    jobs.cancel();
    // A battery still running when the user chose to detach goes on in its own process,
    // from its first repetition (the lab's partial counts go with the lab).
    if let (true, Some(_), Some(h)) = (detach, &app.job, battery) {
        let base = data_base(opts);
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
    match signalled {
        Some(_) => Err(Error::Stopped),
        None => Ok(()),
    }
}

/// Where the lab keeps what it makes: `--out`, else the user's data dir.
fn data_base(opts: &Options) -> PathBuf {
    opts.out
        .clone()
        .or_else(|| project_dirs().map(|d| d.data_dir().to_path_buf()))
        .unwrap_or_else(|| PathBuf::from("."))
}

fn save_result(opts: &Options, t: &results::TableView, app: &mut App) {
    let secs = mimic::io::unix_now();
    if let Err(e) = saved_results::save(&data_base(opts), t, secs) {
        app.notice = Some(format!("could not save the result: {e}"));
    }
}
