//! The lab's tests: screens (insta snapshots in snapshots/), keys, runs and batteries,
//! driven through `App` with no terminal (`support`); the tests that drive the real
//! binary in tmux stay in tests/ (tui_tmux.rs, tui_run_states.rs).

mod background;
mod evolution;
mod fitness;
mod keymap;
mod keys;
mod lab_trial;
mod manners;
mod run_dirs;
mod runs;
mod screens;
mod settings;
mod social;
mod support;
