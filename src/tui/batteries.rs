//! The plug between the Battery menu and `posteval`: a menu choice becomes a `Job`
//! that runs the battery's own `run` (the same as `mimic post-eval`) on a worker, with
//! progress through the job's lock and the cancel flag (`C`, then `y`), and returns its table
//! in the paper's layout. Table 2 and Table 2' take a demonstrator (the trained one, the
//! ghost or a probe, as `social::Spec` does); their name and table say which when it is
//! not the trained one.

use super::job::{Job, JobProgress};
use super::results::{Row, TableKind, TableView};
use super::shipped::NamedGenome;
use mimic::posteval::{individual, social, sweep, Options};
use mimic::task::demo::{Condition, Demonstrator};
use mimic::task::Behaviour;
use mimic::Error;
use std::sync::atomic::AtomicBool;
use std::sync::Mutex;

/// The batteries the menu offers (the battery form lists them in `ALL` order).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Battery {
    Individual,
    SocialAnti,
    SocialPhoto,
    /// Table 2 (antiphototaxis) with the §9 no-contact control beside it.
    Control,
    /// Figs. 6b/6a: copy success per demo length L = 1..=SWEEP_MAX_LEN.
    SweepAnti,
    SweepPhoto,
}

pub const ALL: [Battery; 6] = [
    Battery::Individual,
    Battery::SocialAnti,
    Battery::SocialPhoto,
    Battery::Control,
    Battery::SweepAnti,
    Battery::SweepPhoto,
];

impl Battery {
    /// What the battery is, in the words of the menu (status line, progress bar).
    pub fn name(self) -> &'static str {
        match self {
            Battery::Individual => "Table 1 (individual learning)",
            Battery::SocialAnti => "Table 2 (social, antiphototaxis)",
            Battery::SocialPhoto => "Table 2' (social, phototaxis)",
            Battery::Control => "Table 2 + controls (ghost, still)",
            Battery::SweepAnti => "demo-length sweep, antiphototaxis",
            Battery::SweepPhoto => "demo-length sweep, phototaxis",
        }
    }
    /// Whether it takes a demonstrator other than the trained one: Table 2 and Table 2'.
    /// Not the controls' battery, whose S_control and S_still stand beside the trained
    /// demonstrator's S (as `post-eval social` takes no `--demonstrator` with `--control`).
    pub fn takes_demonstrator(self) -> bool {
        matches!(self, Battery::SocialAnti | Battery::SocialPhoto)
    }
    /// The table it fills.
    pub fn table(self) -> TableKind {
        match self {
            Battery::Individual => TableKind::Individual,
            Battery::SocialAnti | Battery::Control => TableKind::SocialAnti,
            Battery::SocialPhoto => TableKind::SocialPhoto,
            Battery::SweepAnti => TableKind::SweepAnti,
            Battery::SweepPhoto => TableKind::SweepPhoto,
        }
    }
}

/// Demo lengths of the menu's sweep (the paper's 1..30, as `mimic post-eval sweep`).
pub const SWEEP_MAX_LEN: u32 = 30;

/// The battery form's default seed: the same as `mimic post-eval`'s default.
pub const SEED: u64 = 1;

struct BatteryJob {
    battery: Battery,
    genome: NamedGenome,
    reps: u32,
    demonstrator: Demonstrator,
    seed: u64,
}

/// The job for `battery` at `reps` repetitions and `seed`, with `demonstrator` in its
/// demo-trials (only `Real` unless `Battery::takes_demonstrator`).
pub fn make(
    battery: Battery,
    genome: &NamedGenome,
    reps: u64,
    demonstrator: Demonstrator,
    seed: u64,
) -> Result<Box<dyn Job>, String> {
    let reps = u32::try_from(reps).map_err(|_| "too many repetitions".to_string())?;
    if !battery.takes_demonstrator() && demonstrator != Demonstrator::Real {
        return Err(format!("{} runs with the real demonstrator only, not {demonstrator}", battery.name()));
    }
    Ok(Box::new(BatteryJob { battery, genome: genome.clone(), reps, demonstrator, seed }))
}

/// A Table-2 row's 8 cells with only the two S columns (F, B) filled.
fn in_s_columns<T>(f: Option<T>, b: Option<T>) -> Vec<Option<T>> {
    let mut v: Vec<Option<T>> = (0..8).map(|_| None).collect();
    v[0] = f;
    v[4] = b;
    v
}

fn vals(v: &[f64]) -> Vec<Option<f64>> {
    v.iter().map(|x| Some(*x)).collect()
}

impl Job for BatteryJob {
    fn name(&self) -> String {
        let g = self.genome.name.strip_prefix("shipped/").unwrap_or(&self.genome.name);
        match self.demonstrator {
            Demonstrator::Real => format!("{} · {g}", self.battery.name()),
            d => format!("{} · {g} · demonstrator {d}", self.battery.name()),
        }
    }

    fn run(&mut self, progress: &Mutex<JobProgress>, cancel: &AtomicBool) -> Result<TableView, String> {
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        let opt = Options { reps: self.reps, seed: self.seed, threads };
        let params = self.genome.file.genes.decode(self.genome.model.cfg.dt);
        let report = |d: u64, t: u64| {
            let mut p = progress.lock().unwrap();
            p.done = d;
            p.total = t;
        };
        let err = |e: Error| match e {
            Error::Stopped => "cancelled".to_string(),
            e => e.to_string(),
        };
        let name = self.genome.name.clone();
        // The genome's settings that differ from the defaults are named with its numbers
        // (as a replication's report names them): at least the kernel, when not the default.
        let changed = self.genome.model.for_batteries().cfg.differences_from_default();
        let mut about = format!(
            "{name} · {} repetitions · seed {} · {}",
            self.reps,
            self.seed,
            if changed.is_empty() { "default settings".to_string() } else { changed.join(", ") }
        );
        // The table's header names a demonstrator that is not the trained one, first (a
        // narrow pane cuts the line's end).
        if self.demonstrator != Demonstrator::Real {
            about = format!("demonstrator {} · {about}", self.demonstrator);
        }
        match self.battery {
            Battery::Individual => {
                let t = individual::run(&self.genome.model, &params, &opt, cancel, report).map_err(err)?;
                let (f, b) = (&t.rows[0], &t.rows[1]);
                let ci = |r: &individual::Row| r.counts.intervals().map_or(vec![None; 3], |c| c.map(Some).to_vec());
                let row =
                    Row { label: name, values: vals(&[f.s, f.e1, f.e2, b.s, b.e1, b.e2]), ci: [ci(f), ci(b)].concat() };
                Ok(TableView { kind: TableKind::Individual, about, ours: vec![row] })
            }
            Battery::SweepAnti | Battery::SweepPhoto => {
                let (b, kind) = match self.battery {
                    Battery::SweepAnti => (Behaviour::Antiphototaxis, TableKind::SweepAnti),
                    _ => (Behaviour::Phototaxis, TableKind::SweepPhoto),
                };
                let t =
                    sweep::run(&self.genome.model, &params, &opt, &[b], SWEEP_MAX_LEN, cancel, report).map_err(err)?;
                let ours = (1..=SWEEP_MAX_LEN)
                    .map(|l| {
                        let r = |c: Condition| t.rows.iter().find(|r| r.length == l && r.condition == c);
                        let conds = Condition::ALL;
                        Row {
                            label: format!("L {l}"),
                            values: conds.iter().map(|&c| r(c).map(|r| r.success)).collect(),
                            ci: conds.iter().map(|&c| r(c).and_then(|r| r.counts.interval())).collect(),
                        }
                    })
                    .collect();
                Ok(TableView { kind, about, ours })
            }
            bat => {
                let (b, kind, control) = match bat {
                    Battery::SocialPhoto => (Behaviour::Phototaxis, TableKind::SocialPhoto, false),
                    Battery::Control => (Behaviour::Antiphototaxis, TableKind::SocialAnti, true),
                    _ => (Behaviour::Antiphototaxis, TableKind::SocialAnti, false),
                };
                let spec = social::Spec { behaviours: &[b], demonstrator: self.demonstrator, control };
                let t = social::run(&self.genome.model, &params, &opt, spec, cancel, report).map_err(err)?;
                let by = |front, demonstrator_left| {
                    let c = Condition { front, demonstrator_left };
                    t.rows.iter().find(|r| r.condition == c).expect("four conditions")
                };
                let mut ours = vec![];
                for (side, left) in [("L", true), ("R", false)] {
                    let (f, bk) = (by(true, left), by(false, left));
                    let ci = |r: &social::Row| r.counts.intervals().map_or(vec![None; 4], |c| c.map(Some).to_vec());
                    ours.push(Row {
                        label: format!("{name} {side}"),
                        values: vals(&[f.s, f.e3, f.e4, f.e5, bk.s, bk.e3, bk.e4, bk.e5]),
                        ci: [ci(f), ci(bk)].concat(),
                    });
                    if control {
                        // The control's S in the S columns of F and B.
                        let first = |c: &Option<social::Counts>| c.and_then(|c| c.intervals()).map(|c| c[0]);
                        ours.push(Row {
                            label: format!("{side} S ghost"),
                            values: in_s_columns(f.s_control, bk.s_control),
                            ci: in_s_columns(first(&f.control), first(&bk.control)),
                        });
                        ours.push(Row {
                            label: format!("{side} S still"),
                            values: in_s_columns(f.s_still, bk.s_still),
                            ci: in_s_columns(first(&f.still), first(&bk.still)),
                        });
                    }
                }
                Ok(TableView { kind, about, ours })
            }
        }
    }
}
