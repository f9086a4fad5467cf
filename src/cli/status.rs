//! `mimic status DIR…`: one line per run found at or below each DIR — what the lab's
//! runs table shows, printed once for cron, Slurm logs and scripts: running, stalled (with
//! when it last wrote), queued, stopped, killed (with how to resume it), done (with when it
//! finished), error (with why); `--json` adds `last_write_seconds`.

use mimic::evolve::status::{find_runs, pipeline_etas, resume_hint, status, RunStatus, State};
use mimic::{Error, Result};
use std::path::Path;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Run directories, or directories holding runs (a replication, a folder of runs).
    #[arg(required = true)]
    dirs: Vec<PathBuf>,
    /// Print a JSON array, one object per run.
    #[arg(long)]
    json: bool,
}

pub fn main(a: Args) -> Result<()> {
    let mut rows: Vec<RunStatus> = vec![];
    let mut run_dirs: Vec<PathBuf> = vec![];
    for d in &a.dirs {
        if !d.is_dir() {
            let what = if d.exists() {
                "not a directory (a run or replication directory is wanted)"
            } else {
                "no such directory"
            };
            return Err(Error::input(format!("{}: {what}", d.display())));
        }
        for r in find_runs(d) {
            let name = match r.strip_prefix(d) {
                Ok(rel) if !rel.as_os_str().is_empty() => rel.display().to_string(),
                _ => r.display().to_string(),
            };
            rows.push(status(&r, name));
            run_dirs.push(r);
        }
    }
    pipeline_etas(&run_dirs, &mut rows);
    if rows.is_empty() {
        let names: Vec<String> = a.dirs.iter().map(|d| d.display().to_string()).collect();
        return Err(Error::input(format!("no run found in {} (a run directory holds run.ron)", names.join(", "))));
    }
    if a.json {
        let items: Vec<String> = rows.iter().zip(&run_dirs).map(|(r, d)| json(r, d)).collect();
        println!("[{}]", items.join(",\n "));
        return Ok(());
    }
    let w = rows.iter().map(|r| r.run.chars().count()).max().unwrap_or(3).max(3);
    println!(
        "{:<w$}  phase  {:>11}  {:>7}  {:>7}  {:>6}  {:>8}  state",
        "run", "generation", "best", "mean", "s/gen", "ETA"
    );
    for (r, d) in rows.iter().zip(&run_dirs) {
        let state = match (&r.state, r.detail()) {
            (State::Killed, _) => format!("killed: resume with {}", resume_hint(d)),
            (s, Some(why)) => format!("{}: {why}", s.name()),
            (s, None) => s.name().to_string(),
        };
        let [phase, generation, best, mean, per, eta] = r.cells(4);
        println!("{:<w$}  {phase:>5}  {generation:>11}  {best:>7}  {mean:>7}  {per:>6}  {eta:>8}  {state}", r.run);
    }
    Ok(())
}

fn json(r: &RunStatus, dir: &Path) -> String {
    let num = |v: Option<f64>| match v {
        Some(x) if x.is_finite() => format!("{x}"),
        _ => "null".into(),
    };
    let esc = |s: &str| s.replace('\\', "\\\\").replace('"', "\\\"").replace('\n', " ");
    let mut extra = String::new();
    match &r.state {
        State::Error(e) => extra.push_str(&format!(", \"error\": \"{}\"", esc(e))),
        State::Done => {
            if let Some(t) = r.last_write {
                extra.push_str(&format!(", \"finished_at\": \"{}\"", mimic::clock::utc_iso(mimic::clock::unix(t))))
            }
        }
        s if s.resumable() => extra.push_str(&format!(", \"resume\": \"{}\"", esc(&resume_hint(dir)))),
        _ => {}
    }
    format!(
        "{{\"run\": \"{}\", \"phase\": {}, \"generation\": {}, \"generations\": {}, \"best\": {}, \"mean\": {}, \"seconds_per_generation\": {}, \"eta_seconds\": {}, \"last_write_seconds\": {}, \"state\": \"{}\"{extra}}}",
        esc(&r.run),
        r.record.phase.map_or("null".into(), |p| p.to_string()),
        r.record.generation,
        r.record.generations,
        num(r.record.best),
        num(r.record.mean),
        num(r.record.seconds_per_generation),
        num(r.eta_seconds),
        num(r.last_write_seconds().map(|s| s.floor())),
        r.state.name()
    )
}
