//! Battery results the lab keeps: each finished battery is written to
//! `results/KIND-SECONDS.ron` under the data dir (or `--out`), and when the lab opens the
//! newest file of each kind is shown again, so a 1000-repetition table is not lost by
//! quitting.

use super::results::TableView;
use mimic::io::{load_ron, save_ron};
use mimic::Result;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// `base/results`.
pub fn dir(base: &Path) -> PathBuf {
    base.join("results")
}

/// Writes `t` as `results/KIND-SECONDS.ron` (atomically); returns the path.
pub fn save(base: &Path, t: &TableView, secs: u64) -> Result<PathBuf> {
    let p = dir(base).join(format!("{:?}-{secs}.ron", t.kind).to_lowercase());
    save_ron(&p, t)?;
    Ok(p)
}

/// The newest saved table of each kind in `base/results` (none if the directory does not
/// exist), and one message per file that could not be read (it is skipped, not deleted).
pub fn load_latest(base: &Path) -> (Vec<TableView>, Vec<String>) {
    let Ok(rd) = std::fs::read_dir(dir(base)) else { return (vec![], vec![]) };
    // kind name → (seconds, path) of the newest file.
    let mut newest: BTreeMap<String, (u64, PathBuf)> = BTreeMap::new();
    for e in rd.flatten() {
        let p = e.path();
        let Some(stem) = p.file_name().and_then(|n| n.to_str()).and_then(|n| n.strip_suffix(".ron")) else {
            continue;
        };
        let Some((kind, secs)) = stem.rsplit_once('-') else { continue };
        let Ok(secs) = secs.parse::<u64>() else { continue };
        if newest.get(kind).is_none_or(|(s, _)| secs > *s) {
            newest.insert(kind.to_string(), (secs, p));
        }
    }
    let mut tables = vec![];
    let mut errors = vec![];
    for (_, (_, p)) in newest {
        match load_ron::<TableView>(&p, "saved battery result") {
            Ok(t) => tables.push(t),
            Err(e) => errors.push(format!("{e} (skipped)")),
        }
    }
    (tables, errors)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tui::results::{Row, TableKind};

    fn table(kind: TableKind, s: f64) -> TableView {
        TableView {
            kind,
            about: format!("s {s}"),
            ours: vec![Row { label: "x".into(), values: vec![Some(s)], ..Default::default() }],
        }
    }

    #[test]
    fn newest_of_each_kind_comes_back() {
        let d = tempfile::tempdir().unwrap();
        save(d.path(), &table(TableKind::Individual, 0.5), 100).unwrap();
        save(d.path(), &table(TableKind::Individual, 0.9), 200).unwrap();
        save(d.path(), &table(TableKind::SweepAnti, 0.3), 150).unwrap();
        let (mut t, e) = load_latest(d.path());
        assert!(e.is_empty(), "{e:?}");
        t.sort_by_key(|t| format!("{:?}", t.kind));
        assert_eq!(t, vec![table(TableKind::Individual, 0.9), table(TableKind::SweepAnti, 0.3)]);
    }

    #[test]
    fn a_corrupt_file_is_named_and_skipped_and_kept() {
        let d = tempfile::tempdir().unwrap();
        save(d.path(), &table(TableKind::SocialAnti, 0.7), 10).unwrap();
        let bad = dir(d.path()).join("individual-20.ron");
        std::fs::write(&bad, "TableView(kind: Individual, about: ").unwrap();
        let (t, e) = load_latest(d.path());
        assert_eq!(t, vec![table(TableKind::SocialAnti, 0.7)]);
        assert_eq!(e.len(), 1);
        assert!(e[0].contains("individual-20.ron"), "{}", e[0]);
        assert!(bad.exists());
    }

    #[test]
    fn no_results_dir_is_not_an_error() {
        let d = tempfile::tempdir().unwrap();
        assert_eq!(load_latest(&d.path().join("nothing")), (vec![], vec![]));
    }
}
