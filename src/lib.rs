//! mimic — a terminal lab for evolutionary robotics: individual and social learning in
//! simulated e-puck robots controlled by 16-neuron CTRNNs.
//!
//! Data flows one way: `sim` ← `brain` ← `task` ← `evolve` ← faces (CLI, TUI, tests).
//! Nothing lower imports anything higher; the core never imports the TUI (`tui`).

// Lints allowed crate-wide, each with its reason (CI runs `cargo clippy --all-targets --
// -D warnings`). The last four are single sites in files other work is changing now.
#![allow(clippy::needless_range_loop)] // structure-of-arrays lane loops index several arrays by one lane
#![allow(clippy::neg_cmp_op_on_partial_ord)] // `!(a < b)` on purpose: it is true for NaN, `a >= b` is not
#![allow(clippy::excessive_precision)] // published coefficients and reference values, typed as printed
#![allow(clippy::identity_op)] // brain/genome.rs, a test: gene indices as the table writes them (`+ 0`, `1 *`)

pub mod batch;
pub mod bench;
pub mod brain;
pub mod clock;
pub mod config;
pub mod error;
pub mod evolve;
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
pub mod tui;

pub use config::Config;
pub use error::{Error, Result};
pub use model::Model;
pub use phase::Phase;
