//! The plug between the Battery menu and the posteval module: a menu choice becomes a
//! `Job` that runs the battery and returns its table. Until posteval is in this build,
//! `make` returns None and the lab says so.

use super::job::Job;
use super::shipped::NamedGenome;

/// The job for battery `kind` (index into `dialogs::BATTERIES`), or why there is none.
pub fn make(kind: usize, genome: &NamedGenome, reps: u64) -> Result<Box<dyn Job>, String> {
    let _ = (kind, genome, reps);
    Err("batteries need the posteval module (branch social); the menu and job plumbing are ready for it".into())
}
