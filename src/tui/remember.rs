//! What the lab remembers from one start to the next: the layout, the trial's speed and
//! the directories attached, in `lab.ron` in the user's data dir (`directories`:
//! `~/.local/share/mimic/lab.ron` on Linux; never in the repository). Written when the
//! lab ends; a file that cannot be read gets one note and the lab opens as new.

use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Remembered {
    /// The layout's name.
    pub layout: Option<String>,
    /// Steps per tick of the trial (one of `stepper::SPEEDS`).
    pub speed: Option<u32>,
    /// Attached directories, newest first.
    pub attached: Vec<PathBuf>,
}

/// The file in the user's data dir.
pub fn path() -> Option<PathBuf> {
    super::project_dirs().map(|d| d.data_dir().join("lab.ron"))
}

/// What `p` remembers: nothing if there is no file; nothing and one note if it cannot be
/// read or parsed.
pub fn load(p: &Path) -> (Remembered, Option<String>) {
    if !p.exists() {
        return (Remembered::default(), None);
    }
    let bad = |why: String| {
        let note = format!(
            "{}: what the lab remembered (layout, speed, attached dirs) cannot be read: {why}; \
             starting afresh (the file is replaced when the lab ends)",
            p.display()
        );
        (Remembered::default(), Some(note))
    };
    match mimic::io::read_text(p, "remembered settings") {
        Ok(text) => match ron::from_str::<Remembered>(&text) {
            Ok(r) => (r, None),
            Err(e) => bad(format!("line {}, column {}: {}", e.span.start.line, e.span.start.col, e.code)),
        },
        Err(e) => bad(e.to_string()),
    }
}

/// Writes `r` to `p` (atomically: temp file and rename).
pub fn save(p: &Path, r: &Remembered) -> mimic::Result<()> {
    mimic::io::save_ron(p, r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_missing_and_corrupt() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("lab.ron");
        assert_eq!(load(&p), (Remembered::default(), None));
        let r = Remembered { layout: Some("monitor".into()), speed: Some(5), attached: vec!["/tmp/runs".into()] };
        save(&p, &r).unwrap();
        assert_eq!(load(&p), (r, None));
        std::fs::write(&p, "(layout: Some(\"monitor\", speed: ").unwrap();
        let (got, note) = load(&p);
        assert_eq!(got, Remembered::default());
        let note = note.unwrap();
        assert!(note.contains("lab.ron") && note.contains("line 1") && !note.contains('\n'), "{note}");
    }
}
