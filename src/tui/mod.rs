//! The lab: `mimic` with no arguments. The core computes; this module asks and draws.
//!
//! Threads (after bottom): input, tick, the history watcher, evolution runs and one
//! battery job all send one `Event` enum down one channel; `event_loop` below blocks on it
//! (its steps are `session.rs`, the requests it serves `requests.rs`),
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
pub mod detached;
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
pub mod requests;
pub mod results;
pub mod run_curve;
pub mod saved_results;
pub mod session;
pub mod shipped;
pub mod shipped_results;
pub mod social;
pub mod stepper;
pub mod terminal;
pub mod theme;
pub mod trial_run;
pub mod views;
pub mod watch;

#[cfg(test)]
mod tests;

use app::App;
use dialog::Dialog;
use mimic::{Error, Result};
use std::path::PathBuf;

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
        app.tables.put(t);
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
            app.layouts.all.retain(|x| x.name != name);
            app.layouts.all.push(parsed);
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
            let names: Vec<_> = app.layouts.all.iter().map(|l| l.name.as_str()).collect();
            return Err(Error::input(format!("no layout named {l:?}; there are: {}", names.join(", "))));
        }
    }
    // Attached runs: their table is the first thing shown.
    if !opts.attach.is_empty() {
        app.layouts.focus_pane(layout::PaneKind::Runs);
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

/// The lab's event loop: each turn draws when due, waits for one event, applies it to the
/// `App` and serves what the app asked for; a quit (or a signal) winds the session down.
fn event_loop(
    term: &mut terminal::Term,
    app: &mut App,
    opts: &Options,
    bytes: std::sync::Arc<std::sync::atomic::AtomicU64>,
    notes: &mut Vec<String>,
) -> Result<()> {
    let mut s = session::Session::start(opts, bytes)?;
    loop {
        s.draw_if_due(term, app)?;
        let Some(ev) = s.next_event() else { break };
        s.apply(app, ev);
        s.serve_requests(app);
        if app.quit {
            break;
        }
    }
    s.wind_down(term, app, notes)
}

/// Where the lab keeps what it makes: `--out`, else the user's data dir.
pub(crate) fn data_base(opts: &Options) -> PathBuf {
    opts.out
        .clone()
        .or_else(|| project_dirs().map(|d| d.data_dir().to_path_buf()))
        .unwrap_or_else(|| PathBuf::from("."))
}

pub(crate) fn save_result(opts: &Options, t: &results::TableView, app: &mut App) {
    let secs = mimic::io::unix_now();
    if let Err(e) = saved_results::save(&data_base(opts), t, secs) {
        app.notice = Some(format!("could not save the result: {e}"));
    }
}
