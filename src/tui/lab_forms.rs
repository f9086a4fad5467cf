//! The lab's forms: what each asks (its fields and their defaults), and what the app does
//! with the answers. The form widget itself is `dialog.rs`.

use super::app::{App, Request};
use super::batteries::Battery;
use super::dialog::{
    AttachField, BatteryField, Choices, Dialog, EvolveField, Field, FieldId, Form, FormKind, TrialField,
};
use super::shipped::NamedGenome;
use super::stepper::{LightPlace, TrialSpec};
use mimic::phase::Phase;
use mimic::task::demo::Demonstrator;
use mimic::task::{Behaviour, Condition, TrialKind};
use std::path::PathBuf;

/// The trial form's "trial": one robot's trial kind, or a social run teaching a behaviour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrialChoice {
    Alone(TrialKind),
    Social(Behaviour),
}

impl Choices for TrialChoice {
    const ALL: &'static [TrialChoice] = &[
        TrialChoice::Alone(TrialKind::Phototaxis),
        TrialChoice::Alone(TrialKind::Antiphototaxis),
        TrialChoice::Alone(TrialKind::Tone),
        TrialChoice::Social(Behaviour::Phototaxis),
        TrialChoice::Social(Behaviour::Antiphototaxis),
    ];
    fn label(self) -> String {
        match self {
            TrialChoice::Alone(TrialKind::Phototaxis) => "phototaxis",
            TrialChoice::Alone(TrialKind::Antiphototaxis) => "antiphototaxis",
            TrialChoice::Alone(TrialKind::Tone) => "tone",
            TrialChoice::Social(Behaviour::Phototaxis) => "social: demo phototaxis + 8 copies",
            TrialChoice::Social(Behaviour::Antiphototaxis) => "social: demo anti + 8 copies",
        }
        .into()
    }
}

/// The trial form's "light": where it starts for individual trials, or a social run's
/// condition (`Condition::ALL`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightChoice {
    Alone(LightPlace),
    Social(Condition),
}

impl Choices for LightChoice {
    const ALL: &'static [LightChoice] = &[
        LightChoice::Alone(LightPlace::Random),
        LightChoice::Alone(LightPlace::Front),
        LightChoice::Alone(LightPlace::Behind),
        LightChoice::Social(Condition::ALL[0]),
        LightChoice::Social(Condition::ALL[1]),
        LightChoice::Social(Condition::ALL[2]),
        LightChoice::Social(Condition::ALL[3]),
    ];
    fn label(self) -> String {
        match self {
            LightChoice::Alone(LightPlace::Random) => "random bearing".into(),
            LightChoice::Alone(LightPlace::Front) => "in front (F, 1 robot)".into(),
            LightChoice::Alone(LightPlace::Behind) => "behind (B, 1 robot)".into(),
            LightChoice::Social(c) => format!("social {}", c.name()),
        }
    }
}

/// The trial form offers only a light its trial can take: a social run one of the four
/// conditions, a trial alone one of the three light fields. After a change of trial the
/// light moves on (`forward`, else back) to the first that fits; cycling the light skips
/// the others, so "in front (F, 1 robot)" is never a social run's choice.
pub fn keep_light_fitting(f: &mut Form, forward: bool) {
    if f.kind != FormKind::Trial {
        return;
    }
    let social = matches!(f.pick::<TrialChoice>(TrialField::Trial), TrialChoice::Social(_));
    let Some(field) = f.fields.iter_mut().find(|x| x.id == FieldId::Trial(TrialField::Light)) else { return };
    if let super::dialog::Value::Choice { sel, .. } = &mut field.value {
        let n = LightChoice::ALL.len();
        for _ in 0..n {
            if matches!(LightChoice::ALL[*sel], LightChoice::Social(_)) == social {
                break;
            }
            *sel = if forward { (*sel + 1) % n } else { (*sel + n - 1) % n };
        }
    }
}

/// The "demonstrator" of the trial form (a social run) and the battery form (Table 2, 2'):
/// a kind of `Demonstrator`, shown by its command-line name (`--demonstrator KIND`); a
/// stop-K probe's K is a number field of its own, below it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DemonstratorChoice {
    Is(Demonstrator),
    StopsAfterK,
}

/// The K a form offers for stop-K before one is typed.
pub const STOP_AFTER_DEFAULT: u32 = 100;

impl DemonstratorChoice {
    /// The choice that shows `d`, and its K if it is stop-K.
    pub fn of(d: Demonstrator) -> (DemonstratorChoice, Option<u32>) {
        match d {
            Demonstrator::StopsAfter(k) => (DemonstratorChoice::StopsAfterK, Some(k)),
            d => (DemonstratorChoice::Is(d), None),
        }
    }
    /// The demonstrator chosen, `k` the K of stop-K.
    pub fn with(self, k: u32) -> Demonstrator {
        match self {
            DemonstratorChoice::Is(d) => d,
            DemonstratorChoice::StopsAfterK => Demonstrator::StopsAfter(k),
        }
    }
}

impl Choices for DemonstratorChoice {
    const ALL: &'static [DemonstratorChoice] = &[
        DemonstratorChoice::Is(Demonstrator::Real),
        DemonstratorChoice::Is(Demonstrator::Ghost),
        DemonstratorChoice::Is(Demonstrator::Still),
        DemonstratorChoice::Is(Demonstrator::Circle),
        DemonstratorChoice::Is(Demonstrator::Walk),
        DemonstratorChoice::StopsAfterK,
    ];
    fn label(self) -> String {
        match self {
            DemonstratorChoice::Is(d) => d.name(),
            DemonstratorChoice::StopsAfterK => "stop-K (K below)".into(),
        }
    }
}

/// A form's demonstrator choice showing `d`, and the K field below it.
fn demonstrator_fields(who: impl Into<FieldId>, k: impl Into<FieldId>, d: Demonstrator) -> [Field; 2] {
    let (choice, stop) = DemonstratorChoice::of(d);
    let k = Field::number(k, stop.unwrap_or(STOP_AFTER_DEFAULT) as u64, 0, u32::MAX as u64);
    [Field::pick(who, choice), k]
}

/// The demonstrator a form's choice `who` and K field `k` give.
fn demonstrator_of(f: &Form, who: impl Into<FieldId>, k: impl Into<FieldId>) -> Demonstrator {
    let k = u32::try_from(f.number(k)).unwrap_or(u32::MAX);
    f.pick::<DemonstratorChoice>(who).with(k)
}

/// The trial form's number of robots.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Robots(pub usize);

impl Choices for Robots {
    const ALL: &'static [Robots] = &[Robots(1), Robots(2), Robots(3)];
    fn label(self) -> String {
        self.0.to_string()
    }
}

/// The evolution form's phase (as `mimic evolve --phase`).
impl Choices for Phase {
    const ALL: &'static [Phase] = &Phase::ALL;
    fn label(self) -> String {
        match self {
            Phase::One => "1 individual".into(),
            Phase::Two => "2 social".into(),
        }
    }
}

/// The battery form's batteries, in `batteries::ALL` order.
impl Choices for Battery {
    const ALL: &'static [Battery] = &super::batteries::ALL;
    fn label(self) -> String {
        match self {
            Battery::Individual => "Table 1: individual (F/B)",
            Battery::SocialAnti => "Table 2: social, antiphototaxis",
            Battery::SocialPhoto => "Table 2': social, phototaxis",
            Battery::Control => "Table 2 + no-contact control",
            Battery::SweepAnti => "Fig. 6b: demo-length sweep, anti",
            Battery::SweepPhoto => "Fig. 6a: demo-length sweep, photo",
        }
        .into()
    }
}

impl App {
    /// Opens the form of `kind`, filled in with what the lab shows now.
    pub fn open_form(&mut self, kind: FormKind) {
        match kind {
            FormKind::Trial => {
                self.refresh_genomes();
                let s = &self.stepper.spec;
                let names = self.genome_names();
                let (trial, light) = match s.social {
                    Some((b, c)) => (TrialChoice::Social(b), LightChoice::Social(c)),
                    None => (TrialChoice::Alone(s.kind), LightChoice::Alone(s.light)),
                };
                let mut fields = vec![
                    Field::list(TrialField::Genome, &names, s.genome),
                    Field::pick(TrialField::Robots, Robots(s.robots)),
                    Field::pick(TrialField::Trial, trial),
                    Field::pick(TrialField::Light, light),
                ];
                fields.extend(demonstrator_fields(TrialField::Demonstrator, TrialField::StopAfter, s.demonstrator));
                fields.push(Field::number(TrialField::Seed, s.seed, 0, u64::MAX / 16));
                self.dialog = Some(Dialog::Form(Form::new(FormKind::Trial, "Step a trial", fields)));
            }
            FormKind::Evolve => {
                self.refresh_genomes();
                let seeds: Vec<&str> =
                    self.seeding_genomes().into_iter().map(|i| self.genomes[i].name.as_str()).collect();
                let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as u64;
                let fields = vec![
                    Field::pick(EvolveField::Phase, Phase::One),
                    Field::number(EvolveField::Seed, 1, 0, u64::MAX / 16),
                    Field::number(EvolveField::Generations, 100, 1, 1_000_000),
                    Field::number(EvolveField::Threads, 1, 1, cores.max(1)),
                    // Phase 2 starts from a phase-1 genome: only those are offered, the first
                    // shipped seeding genome first.
                    Field::list(EvolveField::SeedGenome, &seeds, 0),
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
                    fields.push(Field::list(AttachField::Recent, &names, 0));
                }
                fields.push(Field::text(AttachField::Typed, ""));
                self.dialog = Some(Dialog::Form(Form::new(FormKind::Attach, "Attach to a run", fields)));
            }
            FormKind::Battery => {
                self.refresh_genomes();
                let names = self.genome_names();
                let mut fields = vec![
                    Field::pick(BatteryField::Battery, Battery::Individual),
                    Field::list(BatteryField::Genome, &names, self.stepper.spec.genome),
                ];
                let real = Demonstrator::Real;
                fields.extend(demonstrator_fields(BatteryField::Demonstrator, BatteryField::StopAfter, real));
                fields.push(Field::number(BatteryField::Repetitions, 1000, 1, 100_000));
                fields.push(Field::number(BatteryField::Seed, super::batteries::SEED, 0, u64::MAX / 16));
                self.dialog = Some(Dialog::Form(Form::new(FormKind::Battery, "Post-evaluation battery", fields)));
            }
        }
    }

    /// The genomes a phase-2 run can be seeded from, as indices into `genomes`: every one
    /// not evolved in phase 2 (the shipped phase-1 champions come first; the lab's own
    /// phase-1 runs' best genomes follow once attached).
    fn seeding_genomes(&self) -> Vec<usize> {
        let phase = |i: usize| self.genomes[i].file.phase;
        let mut v: Vec<usize> = (0..self.genomes.len()).filter(|&i| phase(i) != Some(Phase::Two)).collect();
        v.sort_by_key(|&i| phase(i) != Some(Phase::One)); // stable: phase 1 first, each in order
        v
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
                let Robots(robots) = f.pick(TrialField::Robots);
                let genome = f.index(TrialField::Genome).unwrap_or(0);
                let mut spec = TrialSpec { genome, robots, seed: f.number(TrialField::Seed), ..TrialSpec::default() };
                let who = demonstrator_of(&f, TrialField::Demonstrator, TrialField::StopAfter);
                match (f.pick(TrialField::Trial), f.pick(TrialField::Light)) {
                    (TrialChoice::Social(_), LightChoice::Alone(_)) => {
                        return refuse(self, "a social run needs a condition: FL, FR, BL or BR");
                    }
                    (TrialChoice::Social(b), LightChoice::Social(c)) => {
                        spec.social = Some((b, c));
                        spec.demonstrator = who;
                        spec.robots = 2;
                        self.neurons.robot = 1;
                    }
                    (TrialChoice::Alone(_), LightChoice::Social(_)) => {
                        return refuse(self, "FL/FR/BL/BR are for social runs");
                    }
                    (TrialChoice::Alone(_), LightChoice::Alone(_)) if who != Demonstrator::Real => {
                        return refuse(self, "the demonstrator is for social runs: set it to real");
                    }
                    (TrialChoice::Alone(kind), LightChoice::Alone(light)) => {
                        spec.kind = kind;
                        spec.light = light;
                        if robots > 1 && light != LightPlace::Random {
                            return refuse(self, "light in front / behind is for one robot (§9)");
                        }
                    }
                }
                self.dialog = None;
                self.stepper.auto_next = false;
                self.stepper.playing = true;
                self.start_trial(spec);
            }
            FormKind::Evolve => {
                let phase: Phase = f.pick(EvolveField::Phase);
                self.dialog = None;
                self.requests.push(Request::StartRun {
                    phase,
                    seed: f.number(EvolveField::Seed),
                    generations: f.number(EvolveField::Generations) as u32,
                    threads: f.number(EvolveField::Threads) as usize,
                    seed_genome: match phase {
                        Phase::One => None,
                        Phase::Two => {
                            let seeds = self.seeding_genomes();
                            seeds.get(f.index(EvolveField::SeedGenome).unwrap_or(0)).copied()
                        }
                    },
                });
            }
            FormKind::Attach => {
                let typed = f.text(AttachField::Typed).trim();
                let p = if !typed.is_empty() {
                    PathBuf::from(shellexpand_home(typed))
                } else if let Some(i) = f.index(AttachField::Recent) {
                    self.recent[i.min(self.recent.len() - 1)].clone()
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
                let b: Battery = f.pick(BatteryField::Battery);
                let demonstrator = demonstrator_of(&f, BatteryField::Demonstrator, BatteryField::StopAfter);
                if !b.takes_demonstrator() && demonstrator != Demonstrator::Real {
                    return refuse(self, "only Table 2 and 2' take another demonstrator: set it to real");
                }
                self.dialog = None;
                // Its progress, then its table, in view whatever the layout.
                if !self.tables.all.iter().any(|t| t.kind == b.table()) {
                    self.tables.put(super::results::TableView::empty(b.table()));
                }
                self.show_table(b.table());
                self.requests.push(Request::Battery {
                    kind: b,
                    genome: f.index(BatteryField::Genome).unwrap_or(0),
                    reps: f.number(BatteryField::Repetitions),
                    demonstrator,
                    seed: f.number(BatteryField::Seed),
                });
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

#[cfg(test)]
mod tests {
    use super::*;

    fn labels<T: Choices>() -> Vec<String> {
        T::ALL.iter().map(|o| o.label()).collect()
    }

    /// The typed choices show the words the forms always showed, in the same order.
    #[test]
    fn choices_keep_their_labels_and_order() {
        let trial = [
            "phototaxis",
            "antiphototaxis",
            "tone",
            "social: demo phototaxis + 8 copies",
            "social: demo anti + 8 copies",
        ];
        assert_eq!(labels::<TrialChoice>(), trial);
        let light = [
            "random bearing",
            "in front (F, 1 robot)",
            "behind (B, 1 robot)",
            "social FL",
            "social FR",
            "social BL",
            "social BR",
        ];
        assert_eq!(labels::<LightChoice>(), light);
        assert_eq!(labels::<Robots>(), ["1", "2", "3"]);
        assert_eq!(labels::<Phase>(), ["1 individual", "2 social"]);
        let batteries = [
            "Table 1: individual (F/B)",
            "Table 2: social, antiphototaxis",
            "Table 2': social, phototaxis",
            "Table 2 + no-contact control",
            "Fig. 6b: demo-length sweep, anti",
            "Fig. 6a: demo-length sweep, photo",
        ];
        assert_eq!(labels::<Battery>(), batteries);
    }

    /// The demonstrator choice shows the command line's names (each parses back to its
    /// kind), and reads back every demonstrator it is opened on, stop-K with its K.
    #[test]
    fn the_demonstrator_choice_names_and_reads_back_every_kind() {
        let shown = labels::<DemonstratorChoice>();
        assert_eq!(shown, ["real", "ghost", "still", "circle", "walk", "stop-K (K below)"]);
        for (c, l) in DemonstratorChoice::ALL.iter().zip(&shown) {
            if let DemonstratorChoice::Is(d) = c {
                assert_eq!(l.parse::<Demonstrator>(), Ok(*d));
            }
        }
        use Demonstrator::*;
        for d in [Real, Ghost, Still, Circle, Walk, StopsAfter(0), StopsAfter(250)] {
            let [who, k] = demonstrator_fields(TrialField::Demonstrator, TrialField::StopAfter, d);
            let f = Form::new(FormKind::Trial, "t", vec![who, k]);
            assert_eq!(demonstrator_of(&f, TrialField::Demonstrator, TrialField::StopAfter), d);
        }
    }

    /// A form is read by field name, wherever the field is: the attach form without
    /// directories attached before has only the typed one.
    #[test]
    fn a_form_is_read_by_field_not_position() {
        let f = Form::new(FormKind::Attach, "Attach to a run", vec![Field::text(AttachField::Typed, "~/runs")]);
        assert_eq!(f.text(AttachField::Typed), "~/runs");
        assert_eq!(f.index(AttachField::Recent), None);
        let f = Form::new(
            FormKind::Battery,
            "Post-evaluation battery",
            vec![
                Field::pick(BatteryField::Battery, Battery::SweepAnti),
                Field::list(BatteryField::Genome, &["a", "b"], 1),
                Field::number(BatteryField::Repetitions, 7, 1, 100),
            ],
        );
        assert_eq!(f.pick::<Battery>(BatteryField::Battery), Battery::SweepAnti);
        assert_eq!(f.index(BatteryField::Genome), Some(1));
        assert_eq!(f.number(BatteryField::Repetitions), 7);
        assert_eq!(f.fields[0].label(), "battery");
    }
}
