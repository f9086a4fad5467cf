//! What the lab does for the requests its keys and forms queue (`app::Request`): start,
//! resume and stop evolution runs, attach directories, start and cancel a battery, export
//! a genome. The app only asks; the session owns the threads and processes.

use super::app::{App, Request, RunCurve, RunState};
use super::dialog::Dialog;
use super::event::Event;
use super::evolution::{self, OwnRun};
use super::session::Session;
use super::{background, batteries, data_base, export};
use mimic::evolve::run::RunSpec;
use mimic::Config;

impl Session<'_> {
    /// Does what `req` asks; what came of it goes to the app's notice (or a message).
    pub fn serve(&mut self, app: &mut App, req: Request) {
        match req {
            Request::StartRun { phase, seed, generations, threads, seed_genome } => {
                let spec = RunSpec {
                    phase,
                    seed,
                    generations,
                    config: Config::default(),
                    seed_genome: seed_genome.map(|i| app.genomes[i].file.clone()),
                };
                let dir = evolution::fresh_dir(&self.runs_base, &spec);
                let id = self.own.len();
                let txe = self.tx.clone();
                match OwnRun::start(dir.clone(), &spec, threads, move |m| {
                    let _ = txe.send(Event::Evolution(id, m));
                }) {
                    Ok(r) => {
                        self.own.push(r);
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
                        app.runs_view.sel = app.runs.len() - 1;
                        // Its Runs row: the same status as an attached run's.
                        let _ = self.watch_tx.send(dir.clone());
                        app.notice = Some(format!("evolving in {}", dir.display()));
                    }
                    Err(e) => app.dialog = Some(Dialog::Message(e.to_string())),
                }
            }
            Request::Attach(p) => {
                app.notice = Some(format!("watching {}", p.display()));
                let _ = self.watch_tx.send(p);
            }
            Request::StopRun(id) => {
                if let Some(r) = self.own.get(id) {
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
                let id = self.own.len();
                let txe = self.tx.clone();
                // One thread, as the `e` form's default (results do not depend on it).
                match OwnRun::resume(dir.clone(), 1, move |m| {
                    let _ = txe.send(Event::Evolution(id, m));
                }) {
                    Ok(r) => {
                        self.own.push(r);
                        app.mark_own(&dir, id);
                        let _ = self.watch_tx.send(dir.clone());
                        app.notice = Some(format!("resumed {}", dir.display()));
                    }
                    Err(e) => app.notice = Some(e.to_string()),
                }
            }
            Request::Battery { kind, genome, reps, demonstrator, seed } => {
                let g = &app.genomes[genome.min(app.genomes.len() - 1)];
                match batteries::make(kind, g, reps, demonstrator, seed) {
                    Ok(j) => {
                        self.jobs.spawn(j);
                        self.battery = Some(background::Handoff::new(kind, g, reps, demonstrator, seed));
                    }
                    Err(e) => app.dialog = Some(Dialog::Message(e)),
                }
            }
            Request::CancelJob => self.jobs.cancel(),
            Request::Export(i) => {
                let g = &app.genomes[i.min(app.genomes.len() - 1)];
                app.notice = Some(match export::write(&data_base(self.opts).join("exports"), g) {
                    Ok(said) => said,
                    Err(e) => format!("could not export {}: {e}", g.name),
                });
            }
        }
    }
}
