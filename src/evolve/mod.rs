//! Evolution: the GA operators, the generation loop of a run, and run directories.
pub mod ga;
mod jobs;
pub mod reevaluate;
pub mod run;
pub mod status;
pub mod stop;
pub mod store;
