//! Each pane's own state and the keys that only change it, one view per pane: what the
//! panes (`panes/`, the drawing) read and `App` holds. A view imports neither the app
//! nor the panes, so keys and drawing stay apart.

pub mod arena;
pub mod fitness;
pub mod layouts;
pub mod neurons;
pub mod runs;
pub mod table;

pub use arena::ArenaView;
pub use fitness::FitnessView;
pub use layouts::Layouts;
pub use neurons::NeuronView;
pub use runs::RunsView;
pub use table::TablesView;
