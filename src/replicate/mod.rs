//! `mimic replicate`: the paper's whole experiment as a resumable pipeline —
//! phase-1 runs → seeding genomes → phase-2 runs → best agents → batteries → imitating
//! runs → report.
pub mod agent_genome;
pub mod batteries;
pub mod criterion;
pub mod earlier;
pub mod imitation;
pub mod learnt;
pub mod open;
pub mod pipeline;
pub mod plan;
pub mod plots;
pub mod publish;
pub mod refresh;
pub mod report;
pub mod reuse;
pub mod select;
pub mod slurm;
pub mod stages;
pub mod summary;
pub mod targets;

use crate::evolve::run::Progress;
use crate::phase::Phase;

/// What the pipeline reports while it works (every stage sends these; the CLI prints
/// them, the lab shows them).
#[derive(Clone, Debug)]
pub enum Event {
    /// A stage started (its name and a one-line description).
    Stage(String),
    /// A generation of run `run` of phase `phase` finished.
    Generation {
        /// The phase of the run.
        phase: Phase,
        /// The run (0-based, in its phase).
        run: u32,
        /// The generation's report.
        progress: Progress,
    },
    /// A line worth showing the user.
    Note(String),
}
