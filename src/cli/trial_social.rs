//! `mimic trial --social`: record one repetition of the Social battery (Table 2) to
//! CSV — the demonstrator's training trials, the demo-trial and the 8 copy-trials, every
//! step of every robot, each row tagged with its segment and the robot's role. It is the
//! very episode `mimic post-eval social --seed S` scores as repetition R, so a trace
//! explains a table's number (and `--ghost` the no-contact control's).

use mimic::evolve::store::write_atomic;
use mimic::posteval::social::{behaviour_name, episode, RepSource};
use mimic::task::episode::Stage;
use mimic::task::record::StepRecord;
use mimic::task::{Behaviour, Condition, TrialKind};
use mimic::{Error, Model, Result};
use std::fmt::Write;
use std::path::Path;

/// What to record.
pub struct Request<'a> {
    pub behaviour: Behaviour,
    pub condition: &'a str,
    pub seed: u64,
    pub rep: u32,
    pub ghost: bool,
    pub demo_length: Option<u32>,
}

fn condition(name: &str) -> Result<Condition> {
    Condition::ALL
        .into_iter()
        .find(|c| c.name().eq_ignore_ascii_case(name))
        .ok_or_else(|| Error::input(format!("--condition must be FL, FR, BL or BR, not {name:?}")))
}

/// The running trial's record and the role of each of its robots.
fn record(stage: &Stage) -> Option<(StepRecord, &'static [&'static str])> {
    match stage {
        Stage::Training(t) => Some((StepRecord::of(&t.trial, t.d), &["demonstrator"])),
        Stage::Demo(d) => Some((StepRecord::of(&d.trial, d.dl), &["demonstrator", "learner"])),
        Stage::Copy(c) => Some((StepRecord::of(&c.inner.trial, c.inner.d), &["learner"])),
        Stage::Done => None,
    }
}

fn push(out: &mut String, segment: &str, stage: &Stage) {
    if let Some((r, roles)) = record(stage) {
        for (row, role) in r.csv_rows().iter().zip(roles) {
            let _ = writeln!(out, "{segment},{role},{row}");
        }
    }
}

/// Records the episode to `csv`; returns the summary printed to stderr.
pub fn run(model: &Model, params: &mimic::brain::CtrnnParams, q: &Request, csv: &Path) -> Result<String> {
    let c = condition(q.condition)?;
    let model = model.for_batteries();
    let src = RepSource { seed: q.seed, behaviour: q.behaviour, condition: c, rep: q.rep };
    let mut ep = episode(&model, params, src, q.ghost, q.demo_length);
    let mut out = format!("segment,role,{}\n", StepRecord::csv_header());
    let mut summary = String::new();
    let (mut trainings, mut segment) = (0, String::new());
    // Names the trial now running (at its set-up) and records its step 0.
    let mut begin = |ep: &mimic::task::episode::Episode<RepSource>, out: &mut String, segment: &mut String| {
        *segment = match &ep.stage {
            Stage::Training(t) => {
                trainings += 1;
                let what = match t.kind {
                    TrialKind::Tone => "tone",
                    TrialKind::Phototaxis => "photo",
                    TrialKind::Antiphototaxis => "anti",
                };
                format!("training {trainings} ({what})")
            }
            Stage::Demo(_) => "demo".into(),
            Stage::Copy(_) => format!("copy {}", ep.copies.len() + 1),
            Stage::Done => return,
        };
        push(out, segment, &ep.stage);
    };
    begin(&ep, &mut out, &mut segment);
    let mut copies_seen = 0;
    // The running copy-trial's initial and current learner–light distances.
    let mut copy_light = (0.0, 0.0);
    loop {
        let running = ep.step_seen(|st| {
            push(&mut out, &segment, st);
            if let Stage::Copy(c) = st {
                copy_light = (c.dll0, c.inner.d);
            }
        });
        let moved_on = record(&ep.stage).is_some_and(|(r, _)| r.step == 0);
        if ep.demo.is_some() && segment == "demo" {
            let d = ep.demo.unwrap();
            let _ = writeln!(
                summary,
                "demo: {} steps, demonstrator {} its goal, learner {} its goal, learner–demonstrator {:.1} cm at the end, Eq. 5 score {:.3}",
                d.steps,
                if d.demonstrator_reached_goal { "reached" } else { "did not reach" },
                if d.learner_reached_goal { "reached" } else { "did not reach" },
                d.end_distance,
                d.score
            );
        }
        if ep.copies.len() > copies_seen {
            copies_seen = ep.copies.len();
            let k = copies_seen - 1;
            let cs = ep.copies[k];
            let _ = writeln!(
                summary,
                "copy {}: {}, {} steps, light {:.1} → {:.1} cm, forward {:.0} %, backward {:.0} %, Eq. 6 score {:.3}",
                k + 1,
                if cs.success { "success" } else { "failure" },
                cs.steps,
                copy_light.0,
                copy_light.1,
                100.0 * cs.forward as f64 / cs.steps.max(1) as f64,
                100.0 * cs.backward as f64 / cs.steps.max(1) as f64,
                ep.copy_scores[k]
            );
        }
        if !running || matches!(ep.stage, Stage::Done) {
            break;
        }
        if moved_on {
            begin(&ep, &mut out, &mut segment);
        }
    }
    write_atomic(csv, out.as_bytes())?;
    let trained = ep.training.outcome == Some(true);
    let head = format!(
        "social {} {}{}, seed {} rep {}: demonstrator {} after {} training trial(s)\n",
        behaviour_name(q.behaviour),
        c.name(),
        if q.ghost { " (ghost demonstrator)" } else { "" },
        q.seed,
        q.rep,
        if trained { "taught" } else { "NOT taught" },
        trainings
    );
    let ok = ep.copies.iter().filter(|c| c.success).count();
    Ok(format!("{head}{summary}{ok}/{} copy-trials succeeded; wrote {}", ep.copies.len(), csv.display()))
}
