//! What a trial asks and how it is scored: the trial itself, the §7 rules of an
//! individual trial, the scores of Eq. 2–6, and the phase evaluations.
pub mod individual;
pub mod phase1;
pub mod phase2;
pub mod record;
pub mod score;
pub mod setup;
pub mod trial;

pub use individual::{EndReason, IndividualTrial, TrialKind};
pub use trial::Trial;
