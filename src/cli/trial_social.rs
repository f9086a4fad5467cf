//! `mimic trial --social`: record one repetition of the Social battery (Table 2) to
//! CSV — the demonstrator's training trials, the demo-trial and the 8 copy-trials, every
//! step of every robot, each row tagged with its segment and the robot's role. It is the
//! very episode `mimic post-eval social --seed S` scores as repetition R, so a trace
//! explains a table's number (and `--ghost` the no-contact control's). The `distance`
//! column is the trial's own (`Stage::record`): in the demo rows, the learner's to the
//! light on both robots' rows.

use mimic::export::trace::Trace;
use mimic::io::write_atomic;
use mimic::posteval::repetition::{episode, RepSource};
use mimic::task::demo::Demonstrator;
use mimic::task::episode::Stage;
use mimic::task::record::StepRecord;
use mimic::task::{Behaviour, Condition};
use mimic::{Error, Model, Result};
use std::fmt::Write;
use std::path::Path;

/// What to record.
pub struct Request {
    pub behaviour: Behaviour,
    pub condition: Condition,
    pub seed: u64,
    pub rep: u32,
    pub demonstrator: Demonstrator,
    pub demo_length: Option<u32>,
}

/// Where a trial goes: a CSV, an NPZ (`export::trace`), or both.
#[derive(Clone, Copy)]
pub struct Outputs<'a> {
    pub csv: Option<&'a Path>,
    pub npz: Option<&'a Path>,
}

impl Outputs<'_> {
    /// Writes the CSV text `csv` and the NPZ `npz` makes (each only if asked for);
    /// returns the files written, for the summary line.
    pub fn write(&self, csv: &str, npz: impl FnOnce() -> Result<Vec<u8>>) -> Result<String> {
        let mut wrote = vec![];
        if let Some(p) = self.csv {
            write_atomic(p, csv.as_bytes())?;
            wrote.push(p.display().to_string());
        }
        if let Some(p) = self.npz {
            write_atomic(p, &npz()?)?;
            wrote.push(p.display().to_string());
        }
        Ok(wrote.join(" and "))
    }
}

fn push(out: &mut String, trace: &mut Trace, trial: &str, stage: &Stage) {
    if let Some(r) = stage.record() {
        let roles = stage.roles();
        for (row, role) in r.csv_rows().iter().zip(roles) {
            let _ = writeln!(out, "{trial},{role},{row}");
        }
        trace.push(trial, roles, &r);
    }
}

/// Records the episode to `out`; returns the summary printed to stderr.
pub fn run(model: &Model, params: &mimic::brain::CtrnnParams, q: &Request, out: Outputs) -> Result<String> {
    let c = q.condition;
    let model = model.for_batteries();
    if let Some(l) = q.demo_length {
        if !(1..=model.cfg.max_steps).contains(&l) {
            return Err(Error::input(format!("--demo-length must be in 1..={}, not {l}", model.cfg.max_steps)));
        }
    }
    let src = RepSource { seed: q.seed, behaviour: q.behaviour, condition: c, rep: q.rep };
    let mut ep = episode(&model, params, src, q.demonstrator, q.demo_length);
    let mut csv = format!("segment,role,{}\n", StepRecord::csv_header());
    let mut trace = Trace::new();
    let mut name = ep.trial_name().expect("an episode starts with training");
    push(&mut csv, &mut trace, &name, &ep.stage);
    let mut trainings = 1;
    // Each copy-trial's initial and final learner–light distances.
    let mut copy_light = vec![];
    while ep.step_seen(|st| {
        push(&mut csv, &mut trace, &name, st);
        if let Stage::Copy(t) = st {
            if t.inner.end.is_some() {
                copy_light.push((t.dll0, t.inner.d));
            }
        }
    }) {
        // A trial that ended has been replaced by the next one, at its set-up.
        let now = ep.trial_name().expect("running");
        if now != name {
            name = now;
            trainings += matches!(ep.stage, Stage::Training(_)) as u32;
            push(&mut csv, &mut trace, &name, &ep.stage);
        }
    }
    let mut s = format!(
        "social {} {}{}, seed {} rep {}: demonstrator {} after {trainings} training trial(s)\n",
        q.behaviour.name(),
        c.name(),
        match q.demonstrator {
            Demonstrator::Real => String::new(),
            Demonstrator::Ghost => " (ghost demonstrator)".into(),
            Demonstrator::Still => " (still demonstrator)".into(),
            Demonstrator::StopsAfter(k) => format!(" (the demonstrator stops after {k} steps)"),
            d => format!(" ({})", d.describe()),
        },
        q.seed,
        q.rep,
        if ep.training.outcome == Some(true) { "taught" } else { "NOT taught" },
    );
    if let Some(d) = ep.demo {
        let reached = |r: bool| if r { "reached" } else { "did not reach" };
        let _ = writeln!(
            s,
            "demo: {} steps, demonstrator {} its goal, learner {} its goal, learner–demonstrator {:.1} cm at the end, Eq. 5 score {:.3}",
            d.steps,
            reached(d.demonstrator_reached_goal),
            reached(d.learner_reached_goal),
            d.end_distance,
            d.score
        );
    }
    for (k, ((cs, score), (d0, d))) in ep.copies.iter().zip(&ep.copy_scores).zip(&copy_light).enumerate() {
        let pct = |n: u32| 100.0 * n as f64 / cs.steps.max(1) as f64;
        let _ = writeln!(
            s,
            "copy {}: {}, {} steps, light {d0:.1} → {d:.1} cm, forward {:.0} %, backward {:.0} %, Eq. 6 score {score:.3}",
            k + 1,
            if cs.success { "success" } else { "failure" },
            cs.steps,
            pct(cs.forward),
            pct(cs.backward),
        );
    }
    let ok = ep.copies.iter().filter(|c| c.success).count();
    let s = format!("{s}{ok}/{} copy-trials succeeded", ep.copies.len());
    let wrote = out.write(&csv, || trace.npz(&s, &[]))?;
    Ok(format!("{s}; wrote {wrote}"))
}
