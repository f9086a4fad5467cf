//! `mimic trial`: record one individual trial to CSV (or, with `--social`, one
//! repetition of the Social battery: `trial_social.rs`).

use mimic::brain::CtrnnState;
use mimic::export::trace::Trace;
use mimic::rng::{stream, Purpose};
use mimic::task::demo::Demonstrator;
use mimic::task::record::StepRecord;
use mimic::task::{setup, Behaviour, Condition, IndividualTrial, TrialKind};
use mimic::{Error, Model, Result};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    #[arg(long, help = super::GENOME_HELP)]
    genome: PathBuf,
    /// 1, 2 or 3 clones.
    #[arg(long, default_value_t = 1, conflicts_with = "social")]
    robots: usize,
    /// A tone trial (the tone sounds half-way to the light).
    #[arg(long, conflicts_with_all = ["behaviour", "social"])]
    tone: bool,
    /// What the trial rewards when there is no tone: photo or anti.
    #[arg(long, value_parser = super::behaviour(), conflicts_with = "social")]
    behaviour: Option<Behaviour>,
    /// Record one repetition of the Social battery instead: the demonstrator is taught
    /// photo or anti, then the demo-trial and the 8 copy-trials (the episode `mimic
    /// post-eval social --seed S` scores as repetition --rep).
    #[arg(long, value_parser = super::behaviour())]
    social: Option<Behaviour>,
    /// With --social: FL, FR, BL or BR (light in front/behind; demonstrator left/right).
    #[arg(long, value_parser = super::condition(), ignore_case = true, default_value_t = Condition::ALL[0], requires = "social")]
    condition: Condition,
    /// With --social: which repetition of the battery.
    #[arg(long, default_value_t = 0, requires = "social")]
    rep: u32,
    /// With --social: the no-contact control's ghost demonstrator.
    #[arg(long, requires = "social", conflicts_with = "still")]
    ghost: bool,
    /// With --social: the still-demonstrator control (its motors held at zero for the
    /// whole demo-trial).
    #[arg(long, requires = "social", conflicts_with = "stop_after")]
    still: bool,
    /// With --social: a probe, the demonstrator drives for K steps of the demo-trial and
    /// is still (motors at zero) for the rest.
    #[arg(long, value_name = "K", requires = "social", conflicts_with = "ghost")]
    stop_after: Option<u32>,
    /// With --social: the demonstrator of the demo-trial: real (as trained), ghost, still,
    /// circle, walk, or stop-K (drives K steps, then still); docs/model.md, "Probe
    /// demonstrators". --ghost, --still and --stop-after K are the same as ghost, still, stop-K.
    #[arg(long, value_name = "KIND", requires = "social", conflicts_with_all = ["ghost", "still", "stop_after"])]
    demonstrator: Option<Demonstrator>,
    /// With --social: cut the demo-trial after this many steps (as the sweep does).
    #[arg(long, requires = "social")]
    demo_length: Option<u32>,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Where to write the CSV.
    #[arg(long, required_unless_present = "npz")]
    csv: Option<PathBuf>,
    /// Where to write the same columns as NumPy arrays (NPZ: pose, ir, light, sound,
    /// neurons, motors, … and the verdict; docs/export.md).
    #[arg(long)]
    npz: Option<PathBuf>,
    /// Model settings (RON `Config`, e.g. the `config` of the run the genome came from:
    /// for a shipped phase-2 agent, saved/replications/seed-2026/config-2.ron); default:
    /// the run's or the agent's, else the SPEC's.
    #[arg(long)]
    config: Option<PathBuf>,
    /// The simulation kernel (scalar, batched or batched-f32); default: the config's, else batched-f32.
    /// A trial is the same bits as that trial in an evaluation under the same kernel.
    #[arg(long)]
    kernel: Option<mimic::config::Kernel>,
}

pub fn main(a: Args) -> Result<()> {
    if !(1..=3).contains(&a.robots) {
        return Err(Error::input(format!("--robots must be 1, 2 or 3, not {}", a.robots)));
    }
    if let Some(csv) = a.csv.as_ref().filter(|c| c.is_dir()) {
        return Err(Error::input(format!("--csv {}: is a directory; name the CSV file to write", csv.display())));
    }
    // Under a file (`keep.csv/t.csv`): refused now, not after the trial has run.
    super::check_output("--csv", a.csv.as_deref())?;
    super::check_output("--npz", a.npz.as_deref())?;
    let out = super::trial_social::Outputs { csv: a.csv.as_deref(), npz: a.npz.as_deref() };
    let resolved = mimic::genome_source::GenomeSource::resolve(&a.genome)?;
    // A model error (an IR table that cannot be read) names the file whose settings asked for it.
    let model = Model::new(resolved.settings(a.config.as_deref(), a.kernel)?)
        .map_err(|e| e.context(a.config.as_deref().unwrap_or(&a.genome).display()))?;
    let g = resolved.genome;
    let params = g.genes.decode(model.cfg.dt);
    if let Some(behaviour) = a.social {
        let q = super::trial_social::Request {
            behaviour,
            condition: a.condition,
            seed: a.seed,
            rep: a.rep,
            demonstrator: match (a.demonstrator, a.ghost, a.still, a.stop_after) {
                (Some(d), ..) => d,
                (_, true, _, _) => Demonstrator::Ghost,
                (_, _, true, _) => Demonstrator::Still,
                (_, _, _, Some(k)) => Demonstrator::StopsAfter(k),
                _ => Demonstrator::Real,
            },
            demo_length: a.demo_length,
        };
        eprintln!("{}", super::trial_social::run(&model, &params, &q, out)?);
        return Ok(());
    }
    let kind = match (a.tone, a.behaviour) {
        (true, _) => TrialKind::Tone,
        (false, Some(Behaviour::Antiphototaxis)) => TrialKind::Antiphototaxis,
        _ => TrialKind::Phototaxis,
    };
    let n = a.robots as u64;
    let s = setup::individual(&model.cfg, a.robots, &mut stream(a.seed, Purpose::SingleTrial, &[n, 0]));
    let noise = stream(a.seed, Purpose::SingleTrial, &[n, 1]);
    let mut t = IndividualTrial::new(
        &model.cfg,
        model.sensors.clone(),
        &s,
        kind,
        [CtrnnState::reset(&params); 3],
        &params,
        noise,
    );
    let mut csv = StepRecord::csv_header();
    csv.push('\n');
    let mut trace = Trace::new();
    let mut push = |t: &IndividualTrial| {
        let r = StepRecord::of(&t.trial, t.d);
        for row in r.csv_rows() {
            csv.push_str(&row);
            csv.push('\n');
        }
        trace.push("", &[], &r);
    };
    push(&t);
    let end = loop {
        let e = t.step();
        push(&t);
        if let Some(e) = e {
            break e;
        }
    };
    let verdict = format!(
        "{kind:?} trial, {} robot(s), seed {}: {} steps, ended {end:?}, score {:.4}, d0 {:.2} → {:.2} cm",
        a.robots,
        a.seed,
        t.trial.steps,
        t.score(),
        t.d0,
        t.d,
    );
    let scalars = [("score", t.score()), ("d0", t.d0)];
    let wrote = out.write(&csv, || trace.npz(&verdict, &scalars))?;
    eprintln!("{verdict}, wrote {wrote}");
    Ok(())
}
