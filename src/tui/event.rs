//! One enum of events down one channel (after bottom): keys from the input thread,
//! ticks, evolution progress, watched history rows, finished jobs. The main loop blocks
//! on the channel and redraws only when an event changed something.

use super::evolution::EvoMsg;
use super::results::TableView;
use super::watch::HistoryUpdate;
use crossterm::event::{KeyEvent, KeyEventKind};
use std::sync::mpsc::Sender;
use std::time::Duration;

#[derive(Debug)]
pub enum Event {
    Key(KeyEvent),
    Resize,
    /// Every `TICK`: steps a playing trial, reads job progress.
    Tick,
    /// Progress of own evolution run `id`.
    Evolution(usize, EvoMsg),
    History(Vec<HistoryUpdate>),
    JobDone(String, Result<TableView, String>),
}

/// 10 ticks a second: a playing trial at speed 1 is real time (dt = 0.1 s), and no
/// more than ~10 frames a second are drawn.
pub const TICK: Duration = Duration::from_millis(100);

pub fn spawn_input(tx: Sender<Event>) {
    std::thread::Builder::new()
        .name("mimic-input".into())
        .spawn(move || loop {
            let ev = match crossterm::event::read() {
                Ok(crossterm::event::Event::Key(k)) if k.kind != KeyEventKind::Release => Event::Key(k),
                Ok(crossterm::event::Event::Resize(..)) => Event::Resize,
                Ok(_) => continue,
                Err(_) => return,
            };
            if tx.send(ev).is_err() {
                return;
            }
        })
        .expect("spawn input thread");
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
