//! mimic — a terminal lab for evolutionary robotics: individual and social learning in
//! simulated e-puck robots controlled by 16-neuron CTRNNs.
//!
//! Data flows one way: `sim` ← `brain` ← `task` ← `evolve` ← faces (CLI, TUI, tests).
//! Nothing lower imports anything higher. The faces (the lab, `src/tui`, and the CLI,
//! `src/cli`) are modules of the binary (`src/main.rs`), which this library cannot name.

// No lint is allowed crate-wide: each `#[allow]` sits on the item it is for, with its
// reason on its line (CI runs `cargo clippy --all-targets -- -D warnings`).

pub mod batch;
pub mod bench;
pub mod brain;
pub mod clock;
pub mod config;
pub mod error;
pub mod evolve;
pub mod export;
pub mod genome_source;
pub mod io;
pub mod libm_bits;
pub mod model;
pub mod natural;
pub mod phase;
pub mod posteval;
pub mod replicate;
pub mod rng;
pub mod sim;
pub mod task;

pub use config::Config;
pub use error::{Error, Result};
pub use model::Model;
pub use phase::Phase;
