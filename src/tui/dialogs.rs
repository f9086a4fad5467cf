//! The lab's forms: what each asks, and what the app does with the answers.

use super::app::{App, Request};
use super::forms::{Dialog, Field, Form, FormKind};
use super::shipped::NamedGenome;
use super::stepper::{LightPlace, TrialSpec};
use crate::phase::Phase;
use crate::task::{Behaviour, Condition, TrialKind};
use std::path::PathBuf;

const KINDS: &[&str] =
    &["phototaxis", "antiphototaxis", "tone", "social: demo phototaxis + 8 copies", "social: demo anti + 8 copies"];
const LIGHTS: &[&str] = &[
    "random bearing",
    "in front (F, 1 robot)",
    "behind (B, 1 robot)",
    "social FL",
    "social FR",
    "social BL",
    "social BR",
];
/// In `batteries::ALL` order.
pub const BATTERIES: &[&str] = &[
    "Table 1: individual (F/B)",
    "Table 2: social, antiphototaxis",
    "Table 2': social, phototaxis",
    "Table 2 + no-contact control",
    "Fig. 6b: demo-length sweep, anti",
    "Fig. 6a: demo-length sweep, photo",
];

impl App {
    /// Opens the form of `kind`, filled in with what the lab shows now.
    pub fn open_form(&mut self, kind: FormKind) {
        match kind {
            FormKind::Trial => {
                self.refresh_genomes();
                let s = &self.stepper.spec;
                let names = self.genome_names();
                let (kind, light) = match s.social {
                    Some((b, c)) => (3 + (b == Behaviour::Antiphototaxis) as usize, 3 + c.index()),
                    None => (
                        match s.kind {
                            TrialKind::Phototaxis => 0,
                            TrialKind::Antiphototaxis => 1,
                            TrialKind::Tone => 2,
                        },
                        match s.light {
                            LightPlace::Random => 0,
                            LightPlace::Front => 1,
                            LightPlace::Behind => 2,
                        },
                    ),
                };
                let fields = vec![
                    Field::choice("genome", &names, s.genome),
                    Field::choice("robots", &["1", "2", "3"], s.robots - 1),
                    Field::choice("trial", KINDS, kind),
                    Field::choice("light", LIGHTS, light),
                    Field::number("seed", s.seed, 0, u64::MAX / 16),
                ];
                self.dialog = Some(Dialog::Form(Form::new(FormKind::Trial, "Step a trial", fields)));
            }
            FormKind::Evolve => {
                self.refresh_genomes();
                let names = self.genome_names();
                let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as u64;
                let fields = vec![
                    Field::choice("phase", &["1 individual", "2 social"], 0),
                    Field::number("seed", 1, 0, u64::MAX / 16),
                    Field::number("generations", 100, 1, 1_000_000),
                    Field::number("threads", 1, 1, cores.max(1)),
                    // Phase 2 starts from a phase-1 champion: the first shipped seeding genome.
                    Field::choice("phase-2 seed genome", &names, seeding_default(&names)),
                ];
                self.dialog = Some(Dialog::Form(Form::new(FormKind::Evolve, "New evolution run", fields)));
            }
            FormKind::Attach => {
                // The directories attached before (in earlier labs too), newest first;
                // Enter attaches the one shown unless a path is typed below it.
                let mut fields = vec![];
                if !self.recent.is_empty() {
                    let shown: Vec<String> = self.recent.iter().map(|d| d.display().to_string()).collect();
                    let names: Vec<&str> = shown.iter().map(String::as_str).collect();
                    fields.push(Field::choice("attached before", &names, 0));
                }
                fields.push(Field::text("or type a run dir", ""));
                self.dialog = Some(Dialog::Form(Form::new(FormKind::Attach, "Attach to a run", fields)));
            }
            FormKind::Battery => {
                self.refresh_genomes();
                let names = self.genome_names();
                let fields = vec![
                    Field::choice("battery", BATTERIES, 0),
                    Field::choice("genome", &names, self.stepper.spec.genome),
                    Field::number("repetitions", 1000, 1, 100_000),
                ];
                self.dialog = Some(Dialog::Form(Form::new(FormKind::Battery, "Post-evaluation battery", fields)));
            }
        }
    }

    fn genome_names(&self) -> Vec<&str> {
        self.genomes.iter().map(|g| g.name.as_str()).collect()
    }

    /// Adds the best genome of every watched run that has one, with its run.ron's
    /// settings (as `--genome DIR` resolves it).
    pub fn refresh_genomes(&mut self) {
        for r in &self.runs {
            let Some(dir) = &r.dir else { continue };
            let Ok(g) = NamedGenome::load(format!("run/{}", r.label), dir) else { continue };
            match self.genomes.iter_mut().find(|h| h.name == g.name) {
                Some(h) => *h = g,
                None => self.genomes.push(g),
            }
        }
    }

    pub(super) fn submit(&mut self, f: Form) {
        let refuse = |app: &mut App, msg: &str| {
            if let Some(Dialog::Form(g)) = app.dialog.as_mut() {
                g.error = Some(msg.to_string());
            }
        };
        match f.kind {
            FormKind::Trial => {
                let (k, l) = (f.choice(2), f.choice(3));
                let robots = f.choice(1) + 1;
                let mut spec = TrialSpec { genome: f.choice(0), robots, seed: f.number(4), ..TrialSpec::default() };
                if k >= 3 {
                    if l < 3 {
                        return refuse(self, "a social run needs a condition: FL, FR, BL or BR");
                    }
                    let b = if k == 3 { Behaviour::Phototaxis } else { Behaviour::Antiphototaxis };
                    spec.social = Some((b, Condition::ALL[l - 3]));
                    spec.robots = 2;
                    self.neurons.robot = 1;
                } else {
                    spec.kind = [TrialKind::Phototaxis, TrialKind::Antiphototaxis, TrialKind::Tone][k];
                    spec.light = match l {
                        0 => LightPlace::Random,
                        1 => LightPlace::Front,
                        2 => LightPlace::Behind,
                        _ => return refuse(self, "FL/FR/BL/BR are for social runs"),
                    };
                    if robots > 1 && spec.light != LightPlace::Random {
                        return refuse(self, "light in front / behind is for one robot (§9)");
                    }
                }
                self.dialog = None;
                self.stepper.auto_next = false;
                self.stepper.playing = true;
                self.start_trial(spec);
            }
            FormKind::Evolve => {
                let phase = Phase::ALL[f.choice(0)];
                self.dialog = None;
                self.requests.push(Request::StartRun {
                    phase,
                    seed: f.number(1),
                    generations: f.number(2) as u32,
                    threads: f.number(3) as usize,
                    seed_genome: match phase {
                        Phase::One => None,
                        Phase::Two => Some(f.choice(4)),
                    },
                });
            }
            FormKind::Attach => {
                let typed = f.text(f.fields.len() - 1).trim();
                let p = if !typed.is_empty() {
                    PathBuf::from(shellexpand_home(typed))
                } else if f.fields.len() > 1 {
                    self.recent[f.choice(0).min(self.recent.len() - 1)].clone()
                } else {
                    return refuse(self, "type a directory");
                };
                if !super::watch::watchable(&p) {
                    return refuse(self, &format!("{}: no run.ron here or in its subdirectories", p.display()));
                }
                self.dialog = None;
                self.remember_attached(p.clone());
                self.requests.push(Request::Attach(p));
            }
            FormKind::Battery => {
                self.dialog = None;
                // Its progress, then its table, in view whatever the layout.
                if let Some(b) = super::batteries::ALL.get(f.choice(0)) {
                    if !self.tables.iter().any(|t| t.kind == b.table()) {
                        self.put_table(super::results::TableView::empty(b.table()));
                    }
                    self.show_table(b.table());
                }
                self.requests.push(Request::Battery { kind: f.choice(0), genome: f.choice(1), reps: f.number(2) });
            }
        }
    }
}

fn shellexpand_home(p: &str) -> String {
    match (p.strip_prefix("~/"), std::env::var("HOME")) {
        (Some(rest), Ok(h)) => format!("{h}/{rest}"),
        _ => p.to_string(),
    }
}

/// The genome a new phase-2 run is seeded from by default: the first shipped phase-1
/// seeding genome (the lab itself opens on the best phase-2 agent), else the first.
fn seeding_default(names: &[&str]) -> usize {
    names.iter().position(|n| n.starts_with("shipped/phase1/")).unwrap_or(0)
}
