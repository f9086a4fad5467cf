//! Colours and styles in one place. `NO_COLOR` turns every colour off; otherwise the
//! colours are those the terminal advertises (`COLORTERM`, `TERM`: 8, 16, 256 colours or
//! truecolour, see [`Depth::from_env`]); selection and focus are shown with
//! REVERSED/BOLD so they survive without colour.

use ratatui::style::{Color, Modifier, Style};

/// How many colours the terminal says it has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Depth {
    /// No colour at all (`TERM=vt100`, or `NO_COLOR`).
    None,
    /// The 8 basic colours (`TERM=xterm`, `linux`, `screen`…): no bright ones, no grey.
    Ansi8,
    /// 8 basic and 8 bright colours (`TERM=*-16color`).
    Ansi16,
    /// `TERM=*-256color`.
    Ansi256,
    /// `COLORTERM=truecolor` or `24bit`.
    TrueColor,
}

impl Depth {
    /// What `COLORTERM` and `TERM` advertise.
    pub fn from_env() -> Depth {
        let get = |k: &str| std::env::var(k).unwrap_or_default().to_lowercase();
        Depth::of(&get("TERM"), &get("COLORTERM"))
    }
    pub fn of(term: &str, colorterm: &str) -> Depth {
        if matches!(colorterm, "truecolor" | "24bit") || term.ends_with("-direct") {
            return Depth::TrueColor;
        }
        if term.contains("256color") {
            return Depth::Ansi256;
        }
        if term.contains("16color") || term.contains("88color") {
            return Depth::Ansi16;
        }
        let mono = ["", "dumb", "vt52", "vt100", "vt102", "vt220", "vt320", "xterm-mono", "xterm-old"];
        if mono.contains(&term) || term.ends_with("-m") || term.ends_with("-mono") {
            return Depth::None;
        }
        Depth::Ansi8
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Theme {
    pub color: bool,
    pub depth: Depth,
}

/// A named colour as 24-bit RGB (xterm's default palette), for truecolour terminals.
fn rgb(c: Color) -> Color {
    let (r, g, b) = match c {
        Color::Black => (0, 0, 0),
        Color::Red => (205, 0, 0),
        Color::Green => (0, 205, 0),
        Color::Yellow => (205, 205, 0),
        Color::Blue => (0, 0, 238),
        Color::Magenta => (205, 0, 205),
        Color::Cyan => (0, 205, 205),
        Color::Gray => (229, 229, 229),
        Color::DarkGray => (127, 127, 127),
        Color::LightRed => (255, 0, 0),
        Color::LightGreen => (0, 255, 0),
        Color::LightYellow => (255, 255, 0),
        Color::LightBlue => (92, 92, 255),
        Color::LightMagenta => (255, 0, 255),
        Color::LightCyan => (0, 255, 255),
        Color::White => (255, 255, 255),
        c => return c,
    };
    Color::Rgb(r, g, b)
}

/// A named colour among the 8 basic ones (bright → its basic colour; grey → none).
fn basic(c: Color) -> Color {
    match c {
        Color::LightRed => Color::Red,
        Color::LightGreen => Color::Green,
        Color::LightYellow => Color::Yellow,
        Color::LightBlue => Color::Blue,
        Color::LightMagenta => Color::Magenta,
        Color::LightCyan => Color::Cyan,
        Color::White => Color::Gray,
        Color::DarkGray => Color::Reset,
        c => c,
    }
}

impl Theme {
    /// Colour unless the `NO_COLOR` environment variable is set (to anything non-empty),
    /// as many colours as the terminal advertises.
    pub fn from_env() -> Theme {
        let no_color = std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty());
        Theme::with_depth(if no_color { Depth::None } else { Depth::from_env() })
    }
    pub fn with_depth(depth: Depth) -> Theme {
        Theme { color: depth != Depth::None, depth }
    }
    /// Colour (256 colours) or none: the screen tests' two themes.
    #[cfg(test)]
    pub fn new(color: bool) -> Theme {
        Theme::with_depth(if color { Depth::Ansi256 } else { Depth::None })
    }
    #[cfg(test)]
    pub fn plain() -> Theme {
        Theme::new(false)
    }
    fn c(&self, c: Color) -> Color {
        match self.depth {
            Depth::None => Color::Reset,
            Depth::Ansi8 => basic(c),
            Depth::Ansi16 | Depth::Ansi256 => c,
            Depth::TrueColor => rgb(c),
        }
    }
    fn fg(&self, c: Color) -> Style {
        match self.depth {
            Depth::None => Style::default(),
            // No grey among 8 colours: faint instead.
            Depth::Ansi8 if c == Color::DarkGray => Style::default().add_modifier(Modifier::DIM),
            _ => Style::default().fg(self.c(c)),
        }
    }
    /// The light's glyph colour.
    pub fn sun(&self) -> Style {
        self.fg(Color::Yellow)
    }
    pub fn selected(&self) -> Style {
        Style::default().add_modifier(Modifier::REVERSED)
    }
    pub fn border(&self, focused: bool) -> Style {
        if focused {
            self.fg(Color::Cyan).add_modifier(Modifier::BOLD)
        } else {
            self.fg(Color::DarkGray)
        }
    }
    pub fn title(&self, focused: bool) -> Style {
        if focused {
            Style::default().add_modifier(Modifier::BOLD | Modifier::REVERSED)
        } else {
            Style::default().add_modifier(Modifier::BOLD)
        }
    }
    pub fn dim(&self) -> Style {
        self.fg(Color::DarkGray)
    }
    pub fn warn(&self) -> Style {
        self.fg(Color::Yellow).add_modifier(Modifier::BOLD)
    }
    pub fn tone(&self) -> Style {
        self.fg(Color::Magenta).add_modifier(Modifier::BOLD | Modifier::REVERSED)
    }
    /// Curve colours of watched run `i`: (best, mean).
    pub fn run(&self, i: usize) -> (Color, Color) {
        const P: [(Color, Color); 4] = [
            (Color::LightGreen, Color::Green),
            (Color::LightCyan, Color::Cyan),
            (Color::LightMagenta, Color::Magenta),
            (Color::LightYellow, Color::Yellow),
        ];
        let (a, b) = P[i % P.len()];
        (self.c(a), self.c(b))
    }
    /// The curves of the runs not selected, when one is (the selected one keeps its colour).
    pub fn dimmed_run(&self) -> Color {
        self.c(Color::DarkGray)
    }
    /// A run's state in the Runs pane (its symbol and word say it without colour).
    pub fn state(&self, s: &mimic::evolve::status::State) -> Style {
        use mimic::evolve::status::State;
        match s {
            State::Running => self.fg(Color::Green),
            State::Stalled => self.fg(Color::Magenta).add_modifier(Modifier::BOLD),
            State::Queued => self.fg(Color::Cyan),
            State::Stopped => self.fg(Color::Yellow),
            State::Killed => self.fg(Color::Red),
            State::Error(_) => self.fg(Color::Red).add_modifier(Modifier::BOLD),
            State::Done => Style::default(),
        }
    }
    pub fn reference(&self) -> Color {
        self.c(Color::DarkGray)
    }
    pub fn light(&self) -> Color {
        self.c(Color::Yellow)
    }
    pub fn far_circle(&self) -> Color {
        self.c(Color::DarkGray)
    }
    pub fn demonstrator(&self) -> Color {
        self.c(Color::LightRed)
    }
    pub fn learner(&self) -> Color {
        self.c(Color::LightCyan)
    }
    pub fn clone_robot(&self, i: usize) -> Color {
        self.c([Color::LightGreen, Color::LightBlue, Color::LightMagenta][i % 3])
    }
    pub fn trail(&self) -> Color {
        self.c(Color::Gray)
    }
    pub fn group(&self, neuron: usize) -> Style {
        self.fg(match neuron {
            0..=10 => Color::Green,
            11..=13 => Color::Cyan,
            _ => Color::Magenta,
        })
    }
}
