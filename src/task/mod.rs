//! What a trial asks and how it is scored: the trial itself, the §7 rules of an
//! individual trial, the demo- and copy-trials of §8, demonstrator training, the scores
//! of Eq. 2–6, and the phase evaluations.
pub mod copy;
pub mod demo;
pub mod episode;
pub mod individual;
pub mod phase1;
pub mod phase2;
pub mod probe;
pub mod record;
pub mod score;
pub mod setup;
pub mod training;
pub mod trial;

pub use copy::{CopySetup, CopyTrial};
pub use demo::{Condition, DemoEnd, DemoSetup, DemoTrial, DEMONSTRATOR, LEARNER};
pub use individual::{Behaviour, EndReason, Facing, IndividualTrial, TrialKind};
pub use trial::Trial;
