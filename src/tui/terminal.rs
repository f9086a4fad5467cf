//! Terminal set-up and restore, the panic hook, and the byte counter. Every frame is
//! wrapped in a synchronized update so slow links never show a half-drawn screen; the
//! bytes written are counted, and with `MIMIC_TTY_STATS=FILE` logged once a second.

use crossterm::terminal::{BeginSynchronizedUpdate, EndSynchronizedUpdate};
use crossterm::{cursor, execute, terminal};
use std::io::{self, Write};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// Counts the bytes it passes to stdout.
pub struct Counting {
    out: io::Stdout,
    pub bytes: Arc<AtomicU64>,
}

impl Write for Counting {
    fn write(&mut self, b: &[u8]) -> io::Result<usize> {
        let n = self.out.write(b)?;
        self.bytes.fetch_add(n as u64, Ordering::Relaxed);
        Ok(n)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.out.flush()
    }
}

pub type Term = ratatui::Terminal<ratatui::backend::CrosstermBackend<Counting>>;

pub fn restore() {
    let _ = terminal::disable_raw_mode();
    let _ = execute!(io::stdout(), EndSynchronizedUpdate, terminal::LeaveAlternateScreen, cursor::Show);
}

/// Restores the terminal before the panic message is printed, on any thread, then
/// ends the process: a worker that panics must not leave the lab hung in raw mode.
pub fn install_panic_hook() {
    let prev = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        restore();
        prev(info);
        eprintln!("mimic: internal error (a bug); the terminal was restored. Runs keep their last checkpoint.");
        std::process::exit(101);
    }));
}

pub fn setup() -> io::Result<(Term, Arc<AtomicU64>)> {
    terminal::enable_raw_mode()?;
    let bytes = Arc::new(AtomicU64::new(0));
    let mut w = Counting { out: io::stdout(), bytes: bytes.clone() };
    execute!(w, terminal::EnterAlternateScreen, cursor::Hide)?;
    let t = ratatui::Terminal::new(ratatui::backend::CrosstermBackend::new(w))?;
    Ok((t, bytes))
}

/// One frame inside a synchronized update.
pub fn frame(t: &mut Term, draw: impl FnOnce(&mut ratatui::Frame)) -> io::Result<()> {
    execute!(t.backend_mut(), BeginSynchronizedUpdate)?;
    t.draw(draw)?;
    execute!(t.backend_mut(), EndSynchronizedUpdate)?;
    Ok(())
}
