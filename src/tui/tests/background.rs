//! A battery handed to the background on quitting (`q`, then `d` in the lab): the
//! detached `mimic tui --finish-battery FILE` runs it and saves the table the lab would
//! have shown, bit for bit, where the next lab finds it; FILE is then removed.

use crate::tui::background::{self, Handoff};
use crate::tui::batteries::{self, Battery};
use crate::tui::job::JobProgress;
use crate::tui::{saved_results, shipped};
use mimic::task::demo::Demonstrator;
use std::sync::atomic::AtomicBool;
use std::sync::Mutex;

#[test]
fn a_background_battery_saves_the_labs_table_for_the_next_lab() {
    let tmp = tempfile::tempdir().unwrap();
    let g = &shipped::genomes()[0];
    let h = Handoff::new(Battery::SocialAnti, g, 3, Demonstrator::Still, 7022);
    let file = background::write(tmp.path(), &h).unwrap();
    assert!(file.starts_with(tmp.path().join("results")), "{}", file.display());
    let out = super::support::mimic().arg("tui").arg("--finish-battery").arg(&file).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(err.contains("done, table in"), "{err}");
    assert!(!file.exists(), "the request is removed once its table is saved");
    // What the lab itself computes for the same request.
    let lab = batteries::make(Battery::SocialAnti, g, 3, Demonstrator::Still, 7022)
        .unwrap()
        .run(&Mutex::new(JobProgress::default()), &AtomicBool::new(false))
        .unwrap();
    let (saved, bad) = saved_results::load_latest(tmp.path());
    assert!(bad.is_empty(), "{bad:?}");
    assert_eq!(saved, vec![lab], "the next lab shows the table the lab would have shown");
    // A broken request is one line naming the file, and nothing is written.
    std::fs::write(&file, "(battery: Nonsense").unwrap();
    let out = super::support::mimic().arg("tui").arg("--finish-battery").arg(&file).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.trim().lines().count() == 1 && err.contains(&*file.to_string_lossy()), "{err}");
}
