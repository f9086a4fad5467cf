//! The batteries and the phase-2 evaluation as a user runs them, on the lab's opening
//! agent (the third replication's battery agent 3, embedded with its phase-2 settings):
//! the decision table (every demonstrator kind, both behaviours, 4 conditions), Table 2
//! with its controls, Table 1, fresh phase-2 evaluations and one phase-2 generation of
//! the agent and 79 of its mutants. Each is timed with the robot-steps it ran and how
//! full its lanes were (`batch::occupancy`).

use crate::batch::occupancy::{self, Counts};
use crate::brain::Genome;
use crate::config::{Config, Kernel};
use crate::evolve::{ga, reevaluate, run};
use crate::model::Model;
use crate::phase::Phase;
use crate::posteval::{decision, individual, social, Options};
use crate::rng::{stream, Purpose};
use crate::task::demo::Demonstrator;
use crate::task::Behaviour;
use crate::Result;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// saved/replications/seed-7021-controls/champions/phase2/agent-3.ron and its
/// replication's phase-2 settings, embedded so `mimic bench` runs anywhere.
const AGENT: &str = include_str!("../../saved/replications/seed-7021-controls/champions/phase2/agent-3.ron");
const CONFIG: &str = include_str!("../../saved/replications/seed-7021-controls/config-2.ron");

/// The agent's genes.
pub(crate) fn agent() -> Genome {
    crate::evolve::store::parse_genome(AGENT).expect("the embedded agent parses").genes
}

/// The agent's phase-2 settings under `kernel`.
pub fn model(kernel: Kernel) -> Result<Model> {
    let cfg: Config = ron::from_str(CONFIG).expect("the embedded config parses");
    Model::new(Config { kernel, ..cfg })
}

/// A workload's wall seconds, and the lane counts it ran.
#[derive(Clone, Copy, Debug)]
pub struct Timed {
    /// Wall-clock seconds the workload took.
    pub seconds: f64,
    /// The lane-steps, live lane-steps and robot-steps it ran.
    pub counts: Counts,
}

impl Timed {
    /// Wall nanoseconds per robot-step: what the C reference's W1 figure measures.
    pub fn ns_per_robot_step(&self) -> f64 {
        1e9 * self.seconds / self.counts.robot_steps.max(1) as f64
    }
}

/// Times `f`, with the lane counts of what it ran (the process-wide counts are cleared
/// first; nothing else may run batches meanwhile).
pub fn timed(f: impl FnOnce() -> Result<()>) -> Result<Timed> {
    occupancy::take();
    let t0 = Instant::now();
    f()?;
    let seconds = t0.elapsed().as_secs_f64();
    Ok(Timed { seconds, counts: occupancy::take() })
}

fn options(reps: u32, threads: usize) -> Options {
    Options { reps, seed: 7022, threads }
}

/// The decision table of the agent at `reps` repetitions (seed 7022, as its replication's
/// batteries), the stop-after-K rows at `decision::STOPS`.
pub fn decision(model: &Model, reps: u32, threads: usize) -> Result<Timed> {
    let p = agent().decode(model.cfg.dt);
    let kinds = decision::kinds(&decision::STOPS);
    timed(|| decision::run(model, &p, &options(reps, threads), &kinds, &AtomicBool::new(false), |_, _| {}).map(drop))
}

/// Table 2 of both behaviours with the ghost and still controls.
pub fn table2_control(model: &Model, reps: u32, threads: usize) -> Result<Timed> {
    let p = agent().decode(model.cfg.dt);
    let spec = social::Spec {
        behaviours: &[Behaviour::Phototaxis, Behaviour::Antiphototaxis],
        demonstrator: Demonstrator::Real,
        control: true,
    };
    timed(|| social::run(model, &p, &options(reps, threads), spec, &AtomicBool::new(false), |_, _| {}).map(drop))
}

/// Table 1.
pub fn table1(model: &Model, reps: u32, threads: usize) -> Result<Timed> {
    let p = agent().decode(model.cfg.dt);
    timed(|| individual::run(model, &p, &options(reps, threads), &AtomicBool::new(false), |_, _| {}).map(drop))
}

/// `evals` fresh phase-2 evaluations of the agent.
pub fn phase2_evals(model: &Model, evals: u32, threads: usize) -> Result<Timed> {
    let pool = run::pool(threads)?;
    let g = agent();
    timed(|| {
        std::hint::black_box(reevaluate::fitness_samples(model, Phase::Two, &g, evals, 1, &pool));
        Ok(())
    })
}

/// Seconds for one phase-2 generation of the agent and 79 of its mutants at `threads`
/// threads (the median of `reps`).
pub fn phase2_generation(model: &Model, threads: usize, reps: usize) -> Result<f64> {
    let g = agent();
    let mut pop = vec![g.clone()];
    pop.extend(ga::mutants(&model.cfg, &g, model.cfg.population - 1, &mut stream(1, Purpose::SeedMutants, &[])));
    super::generation::time_generation(model, Phase::Two, &pop, threads, reps)
}
