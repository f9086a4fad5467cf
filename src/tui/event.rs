//! One enum of events down one channel (after bottom): keys from the input thread,
//! ticks, evolution progress, watched history rows, finished jobs. The main loop blocks
//! on the channel and redraws only when an event changed something.

use super::evolution::EvoMsg;
use super::results::TableView;
use super::watch::{HistoryUpdate, StatusUpdate};
use crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use std::sync::mpsc::Sender;
use std::time::Duration;

#[derive(Debug)]
pub enum Event {
    Key(KeyEvent),
    /// A click or the wheel (with mouse capture on).
    Mouse(crossterm::event::MouseEvent),
    Resize,
    /// Every `TICK`: steps a playing trial, reads job progress.
    Tick,
    /// Progress of own evolution run `id`.
    Evolution(usize, EvoMsg),
    History(Vec<HistoryUpdate>),
    /// Status rows of watched runs that changed (the Runs pane).
    Status(Vec<StatusUpdate>),
    JobDone(String, Result<TableView, String>),
    /// SIGTERM, SIGHUP (the SSH link dropped), SIGINT or SIGQUIT from outside: the lab
    /// ends as `q` ends it, and the terminal is restored.
    Signal(i32),
}

/// 10 ticks a second: a playing trial at speed 1 is real time (dt = 0.1 s), and no
/// more than ~10 frames a second are drawn.
pub const TICK: Duration = Duration::from_millis(100);

pub fn spawn_input(tx: Sender<Event>) {
    std::thread::Builder::new()
        .name("mimic-input".into())
        .spawn(move || loop {
            let evs = match crossterm::event::read() {
                Ok(crossterm::event::Event::Key(k)) if k.kind != KeyEventKind::Release => {
                    split_alt(k).into_iter().flatten().map(Event::Key).collect()
                }
                Ok(crossterm::event::Event::Resize(..)) => vec![Event::Resize],
                // Moves and drags are not used: only what a click or the wheel does.
                Ok(crossterm::event::Event::Mouse(m))
                    if !matches!(
                        m.kind,
                        crossterm::event::MouseEventKind::Moved | crossterm::event::MouseEventKind::Drag(_)
                    ) =>
                {
                    vec![Event::Mouse(m)]
                }
                Ok(_) => continue,
                Err(_) => return,
            };
            for ev in evs {
                if tx.send(ev).is_err() {
                    return;
                }
            }
        })
        .expect("spawn input thread");
}

/// Esc and the next key arriving in one read (a slow SSH link, tmux, a fast typist:
/// Esc closes the help, `l` switches layout) reach crossterm as Alt+key. The lab binds
/// no Alt keys, so such a key is given back as the two keys that were typed.
pub fn split_alt(k: KeyEvent) -> [Option<KeyEvent>; 2] {
    if !k.modifiers.contains(KeyModifiers::ALT) || !matches!(k.code, KeyCode::Char(_)) {
        return [Some(k), None];
    }
    let esc = KeyEvent::new_with_kind(KeyCode::Esc, KeyModifiers::NONE, k.kind);
    [Some(esc), Some(KeyEvent::new_with_kind(k.code, k.modifiers - KeyModifiers::ALT, k.kind))]
}

/// Signals that end the lab arrive as [`Event::Signal`] (none of them kills it with
/// the terminal left raw on the alternate screen).
pub fn spawn_signals(tx: Sender<Event>) -> std::io::Result<()> {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
    let mut signals = signal_hook::iterator::Signals::new([SIGTERM, SIGHUP, SIGINT, SIGQUIT])?;
    std::thread::Builder::new().name("mimic-signals".into()).spawn(move || {
        for s in signals.forever() {
            if tx.send(Event::Signal(s)).is_err() {
                return;
            }
        }
    })?;
    Ok(())
}

pub fn spawn_tick(tx: Sender<Event>) {
    std::thread::Builder::new()
        .name("mimic-tick".into())
        .spawn(move || loop {
            std::thread::sleep(TICK);
            if tx.send(Event::Tick).is_err() {
                return;
            }
        })
        .expect("spawn tick thread");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alt_key_is_esc_then_the_key() {
        let alt_l = KeyEvent::new(KeyCode::Char('l'), KeyModifiers::ALT);
        let [a, b] = split_alt(alt_l);
        assert_eq!(a.unwrap().code, KeyCode::Esc);
        assert_eq!(b.unwrap(), KeyEvent::new(KeyCode::Char('l'), KeyModifiers::NONE));
        let ctrl_alt = KeyEvent::new(KeyCode::Char('x'), KeyModifiers::ALT | KeyModifiers::CONTROL);
        assert_eq!(split_alt(ctrl_alt)[1].unwrap().modifiers, KeyModifiers::CONTROL);
        let plain = KeyEvent::new(KeyCode::Char('q'), KeyModifiers::NONE);
        assert_eq!(split_alt(plain), [Some(plain), None]);
        let alt_up = KeyEvent::new(KeyCode::Up, KeyModifiers::ALT);
        assert_eq!(split_alt(alt_up), [Some(alt_up), None]);
    }
}
