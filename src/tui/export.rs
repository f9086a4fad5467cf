//! The lab's export key (`E`): the genome on screen as JSON, NPZ and C (`mimic::export`,
//! as `mimic export` writes them) into the data dir's `exports/`, under a name no earlier
//! export took (nothing is overwritten); the one line it returns says where they went.

use super::shipped::NamedGenome;
use mimic::error::Result;
use mimic::export::{write_new, Export, Format};
use std::path::{Path, PathBuf};

/// The file stem of genome `name` (`shipped/7021/agent-1` → `shipped-7021-agent-1`).
fn stem(name: &str) -> String {
    name.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' || c == '_' { c } else { '-' }).collect()
}

/// What a lab genome was, as the JSON's `source.form` says it.
fn form(name: &str) -> &'static str {
    if name.starts_with("shipped/") {
        "shipped genome"
    } else {
        "run directory"
    }
}

/// Writes the three exports of `g` into `dir`, as `STEM.json`, `STEM.npz`, `STEM.c` and
/// `STEM.h` (STEM-2, -3, … if an earlier export has the name); says where.
pub fn write(dir: &Path, g: &NamedGenome) -> Result<String> {
    let e = Export { genome: &g.file, config: &g.model.cfg, path: &g.name, form: form(&g.name) };
    let base = stem(&g.name);
    let taken = |s: &str| ["json", "npz", "c", "h"].iter().any(|x| dir.join(format!("{s}.{x}")).exists());
    let s = (1..).map(|k| if k == 1 { base.clone() } else { format!("{base}-{k}") }).find(|s| !taken(s));
    let s = s.expect("a free name");
    let mut files = vec![];
    for f in Format::ALL {
        files.extend(e.files(f, &dir.join(format!("{s}.{}", f.ext())))?);
    }
    write_new(&files, false)?;
    let at: PathBuf = dir.join(format!("{s}.{{json,npz,c,h}}"));
    Ok(format!(
        "exported {} ({}) to {}",
        g.name,
        mimic::export::controller::Precision::of(&g.model.cfg).name(),
        at.display()
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The lab's opening genome goes out in all three formats, the JSON reads back as
    /// it, and a second export takes a new name instead of overwriting the first.
    #[test]
    fn exports_the_genome_on_screen_without_overwriting() {
        let tmp = tempfile::tempdir().unwrap();
        let g = &crate::tui::shipped::genomes()[0];
        let said = write(tmp.path(), g).unwrap();
        assert!(
            said.contains("shipped/7021-controls/agent-3")
                && said.contains("shipped-7021-controls-agent-3.{json,npz,c,h}"),
            "{said}"
        );
        for x in ["json", "npz", "c", "h"] {
            assert!(tmp.path().join(format!("shipped-7021-controls-agent-3.{x}")).exists(), "{x}");
        }
        let json = std::fs::read_to_string(tmp.path().join("shipped-7021-controls-agent-3.json")).unwrap();
        let (genome, cfg) = mimic::export::json::read(&json).unwrap();
        assert_eq!(genome, g.file);
        assert_eq!(cfg, g.model.cfg);
        let again = write(tmp.path(), g).unwrap();
        assert!(again.contains("shipped-7021-controls-agent-3-2.{json,npz,c,h}"), "{again}");
        assert_eq!(std::fs::read_to_string(tmp.path().join("shipped-7021-controls-agent-3.json")).unwrap(), json);
    }
}
