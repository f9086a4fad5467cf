//! Terminal set-up and restore, the panic hook, and the byte counter. Every frame is
//! wrapped in a synchronized update (where the terminal is one that knows it) so slow
//! links never show a half-drawn screen; colours are written in the codes the terminal
//! advertises (`theme::Depth`: 8 and 16 colours get the basic `ESC[3Nm`/`ESC[9Nm`
//! codes, not the 256-colour ones crossterm writes); the bytes written are counted, and
//! with `MIMIC_TTY_STATS=FILE` logged once a second. Mouse capture is on unless
//! `--no-mouse`; every way out (quit, a signal, an error, a panic on any thread)
//! restores the terminal.

use super::theme::Depth;
use crossterm::event::{DisableMouseCapture, EnableMouseCapture};
use crossterm::terminal::{BeginSynchronizedUpdate, EndSynchronizedUpdate};
use crossterm::{cursor, execute, terminal};
use std::io::{self, Write};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;

/// Counts the bytes it passes to stdout; holds a frame until it is flushed, so its
/// colour codes can be rewritten whole.
pub struct Counting {
    out: io::Stdout,
    pub bytes: Arc<AtomicU64>,
    pending: Vec<u8>,
    /// 8 or 16 colours: rewrite crossterm's `38;5;N` / `48;5;N` (N < 16) as basic codes.
    basic: bool,
}

impl Write for Counting {
    fn write(&mut self, b: &[u8]) -> io::Result<usize> {
        self.pending.extend_from_slice(b);
        Ok(b.len())
    }
    fn flush(&mut self) -> io::Result<()> {
        let data = std::mem::take(&mut self.pending);
        let data = if self.basic { basic_colours(&data) } else { data };
        self.out.write_all(&data)?;
        self.bytes.fetch_add(data.len() as u64, Ordering::Relaxed);
        self.out.flush()
    }
}

impl Drop for Counting {
    fn drop(&mut self) {
        let _ = self.flush();
    }
}

/// In every SGR sequence (`ESC[…m`), `38;5;N` → `3N` (N < 8) or `9(N-8)` (N < 16), and
/// the same for the background (`48;5;N` → `4N` / `10(N-8)`); everything else is
/// passed as it is (ratatui writes `ESC[38;5;2;49m`: a colour and a reset together).
pub fn basic_colours(s: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(s.len());
    let mut i = 0;
    while i < s.len() {
        if s[i] == 0x1b && s.get(i + 1) == Some(&b'[') {
            let body = &s[i + 2..];
            let n = body.iter().take_while(|b| b.is_ascii_digit() || **b == b';').count();
            if body.get(n) == Some(&b'm') {
                let params: Vec<&str> = std::str::from_utf8(&body[..n]).unwrap_or("").split(';').collect();
                let mut outp: Vec<String> = vec![];
                let mut k = 0;
                while k < params.len() {
                    let p = params[k];
                    let idx = params.get(k + 2).and_then(|v| v.parse::<u32>().ok());
                    if (p == "38" || p == "48") && params.get(k + 1) == Some(&"5") && idx.is_some_and(|v| v < 16) {
                        let v = idx.unwrap();
                        let code = match (p == "38", v < 8) {
                            (true, true) => 30 + v,
                            (true, false) => 90 + v - 8,
                            (false, true) => 40 + v,
                            (false, false) => 100 + v - 8,
                        };
                        outp.push(code.to_string());
                        k += 3;
                    } else if (p == "38" || p == "48") && params.get(k + 1) == Some(&"5") {
                        outp.extend(params[k..(k + 3).min(params.len())].iter().map(|x| x.to_string()));
                        k += 3;
                    } else if (p == "38" || p == "48") && params.get(k + 1) == Some(&"2") {
                        outp.extend(params[k..(k + 5).min(params.len())].iter().map(|x| x.to_string()));
                        k += 5;
                    } else {
                        outp.push(p.to_string());
                        k += 1;
                    }
                }
                out.extend_from_slice(format!("\x1b[{}m", outp.join(";")).as_bytes());
                i += 2 + n + 1;
                continue;
            }
        }
        out.push(s[i]);
        i += 1;
    }
    out
}

pub type Term = ratatui::Terminal<ratatui::backend::CrosstermBackend<Counting>>;

/// Whether frames are wrapped in synchronized updates (`?2026`): not on the consoles
/// and old terminals that do not know it.
static SYNC: AtomicBool = AtomicBool::new(true);

pub fn sync_for(term: &str) -> bool {
    let old = ["linux", "vt", "ansi", "screen", "cons", "dumb", "sun", "wy", "eterm"];
    !term.is_empty() && !old.iter().any(|p| term.starts_with(p))
}

/// `TERM=dumb`: the lab is refused in one line (it needs a cursor it can move).
pub fn refuse(term: Option<&str>) -> Option<String> {
    (term == Some("dumb")).then(|| {
        "TERM=dumb: this terminal cannot draw the lab (no cursor movement, no screen); \
         run it in a terminal emulator (TERM=xterm-256color…), or use the headless commands \
         (mimic status DIR, mimic trial, mimic post-eval)"
            .to_string()
    })
}

pub fn restore() {
    let _ = terminal::disable_raw_mode();
    let _ = execute!(
        io::stdout(),
        EndSynchronizedUpdate,
        DisableMouseCapture,
        terminal::LeaveAlternateScreen,
        cursor::Show
    );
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

pub fn setup(depth: Depth, mouse: bool) -> io::Result<(Term, Arc<AtomicU64>)> {
    let term = std::env::var("TERM").unwrap_or_default();
    SYNC.store(sync_for(&term), Ordering::Relaxed);
    let r = (|| {
        terminal::enable_raw_mode()?;
        let bytes = Arc::new(AtomicU64::new(0));
        let basic = matches!(depth, Depth::Ansi8 | Depth::Ansi16);
        let mut w = Counting { out: io::stdout(), bytes: bytes.clone(), pending: vec![], basic };
        execute!(w, terminal::EnterAlternateScreen, cursor::Hide)?;
        if mouse {
            execute!(w, EnableMouseCapture)?;
        }
        let t = ratatui::Terminal::new(ratatui::backend::CrosstermBackend::new(w))?;
        Ok((t, bytes))
    })();
    if r.is_err() {
        restore();
    }
    r
}

/// One frame inside a synchronized update.
pub fn frame(t: &mut Term, draw: impl FnOnce(&mut ratatui::Frame)) -> io::Result<()> {
    let sync = SYNC.load(Ordering::Relaxed);
    if sync {
        execute!(t.backend_mut(), BeginSynchronizedUpdate)?;
    }
    t.draw(draw)?;
    if sync {
        execute!(t.backend_mut(), EndSynchronizedUpdate)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn basic_colours_rewrites_only_the_16_colour_codes() {
        let s = b"a\x1b[38;5;2mb\x1b[38;5;10mc\x1b[48;5;1m\x1b[48;5;9m\x1b[38;5;200m\x1b[39m\x1b[38;2;1;2;3m";
        let out = basic_colours(s);
        assert_eq!(out, b"a\x1b[32mb\x1b[92mc\x1b[41m\x1b[101m\x1b[38;5;200m\x1b[39m\x1b[38;2;1;2;3m".to_vec());
        // A colour and a reset in one sequence, and cursor moves left alone.
        let s = b"\x1b[2;54H\x1b[38;5;2;49m357\x1b[38;5;14;48;5;0;1m\x1b[39;49m";
        assert_eq!(basic_colours(s), b"\x1b[2;54H\x1b[32;49m357\x1b[96;40;1m\x1b[39;49m".to_vec());
    }

    #[test]
    fn dumb_is_refused_in_one_line_and_old_terminals_get_no_sync() {
        let r = refuse(Some("dumb")).unwrap();
        assert!(!r.contains('\n') && r.contains("TERM=dumb"));
        assert_eq!(refuse(Some("xterm")), None);
        assert_eq!(refuse(None), None);
        assert!(!sync_for("linux") && !sync_for("vt100") && !sync_for("screen"));
        assert!(sync_for("xterm-256color") && sync_for("tmux-256color"));
    }
}
