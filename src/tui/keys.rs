//! Every key of the lab, in one table: the help overlay lists it and the status line
//! takes its hints from it, so the two never disagree with the code in `app.rs`.

/// (keys, what they do, where they apply).
pub const KEYS: &[(&str, &str, &str)] = &[
    ("q  Ctrl-c", "quit (a running evolution stops at its last checkpoint)", "anywhere"),
    ("?", "this help", "anywhere"),
    ("Tab  Shift-Tab", "focus the next / previous pane", "anywhere"),
    ("Esc", "close a dialog; cancel a running battery", "anywhere"),
    ("m  Enter", "menu of everything the lab can do", "anywhere"),
    ("l", "next pane layout", "anywhere"),
    ("f", "freeze the display (work goes on)", "anywhere"),
    ("space", "play / pause the trial", "trial"),
    ("→ .  ← ,", "step forward / back", "trial"),
    ("Home", "back to step 0", "trial"),
    ("n", "restart with a new seed", "trial"),
    ("r", "restart with the same seed", "trial"),
    ("+ -", "faster / slower", "trial"),
    ("t", "choose genome, trial kind and seed", "trial"),
    ("z  Z", "zoom in / out", "arena"),
    ("c", "follow the robots on / off", "arena"),
    ("s", "neuron states / firing rates", "neurons"),
    ("j k  ↓ ↑", "select a neuron / a run", "neurons, fitness"),
    ("Enter", "enlarge the selected neuron", "neurons"),
    ("o", "next robot's neurons", "neurons"),
    ("e", "new evolution run", "anywhere"),
    ("a", "attach to run directories", "anywhere"),
    ("d", "dots instead of braille", "fitness"),
    ("x", "stop the selected own evolution", "fitness"),
    ("b", "run a post-evaluation battery", "anywhere"),
];

/// The short hints of the status line, most important first (dropped from the end
/// when the line is narrow).
pub const HINTS: &[(&str, &str)] =
    &[("?", "help"), ("q", "quit"), ("spc", "play"), ("←→", "step"), ("m", "menu"), ("l", "layout"), ("f", "freeze")];
