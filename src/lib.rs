//! mimic — a terminal lab for evolutionary robotics: individual and social learning in
//! simulated e-puck robots controlled by 16-neuron CTRNNs.
//!
//! Data flows one way: `sim` ← `brain` ← `task` ← `evolve` ← faces (CLI, TUI, tests).
//! Nothing lower imports anything higher. The faces (the lab, `src/tui`, and the CLI,
//! `src/cli`) are modules of the binary (`src/main.rs`), which this library cannot name.
//!
//! # Start here
//!
//! The types a user of the model needs are re-exported at the top:
//!
//! - [`Config`] (the model's settings, as a run.ron or `--config` file holds them) and
//!   [`Model`] (a config made ready to run: [`Model::new`] validates it and builds its
//!   sensors);
//! - [`Genome`] (69 genes in [0, 1]; [`Genome::decode`] gives the CTRNN's parameters)
//!   and [`GenomeFile`] (a saved one, with its fitness and phase);
//! - [`Phase`] (1, individual learning; 2, social learning);
//! - [`Trial`] (robots under their CTRNNs, stepped one world step at a time) and
//!   [`Episode`] (a social-learning episode: teach, demo, copy);
//! - the post-evaluation batteries (SPEC §9): their shared [`BatteryOptions`], the specs
//!   [`SocialSpec`] and [`SweepSpec`], and the results [`Table1`], [`Table2`], [`Sweep`]
//!   and [`DecisionTable`], each battery run by the `run` of its module in [`posteval`]
//!   (`posteval::report` prints them beside the paper's numbers);
//! - [`Error`] and [`Result`]: every fallible call's, its kind giving the CLI its exit code.
//!
//! `examples/table2.rs` runs Table 2 of a shipped agent through the library.

#![warn(missing_docs)]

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

pub use brain::Genome;
pub use config::Config;
pub use error::{Error, Result};
pub use evolve::store::GenomeFile;
pub use model::Model;
pub use phase::Phase;
pub use posteval::decision::DecisionTable;
pub use posteval::individual::Table1;
pub use posteval::social::{Spec as SocialSpec, Table2};
pub use posteval::sweep::{Spec as SweepSpec, Sweep};
pub use posteval::Options as BatteryOptions;
pub use task::episode::Episode;
pub use task::Trial;
