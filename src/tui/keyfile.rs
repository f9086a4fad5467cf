//! `keys.ron`: the user's rebinding of the lab's keys, in the user's config dir
//! (`~/.config/mimic/keys.ron` on Linux) or named by `--keys`:
//!
//! ```text
//! (bindings: { "quit": ["q", "ctrl-c"], "play": ["p"] })
//! ```
//!
//! An action named replaces all of its default keys; actions not named keep theirs. A
//! file that cannot be used (corrupt RON, an unknown action, a key that does not parse,
//! one key for two actions read in one place: a pane, the global keys, a dialog; quit's
//! Ctrl-C for any other action, since it quits from anywhere) is refused with one line naming it,
//! before the terminal is taken over. Key strings are read by `keyname::parse_key`,
//! the one parser (the defaults in `keys.rs` go through it too).

use super::keyname::{key_name, parse_key};
use super::keys::{quits_anywhere, Action, KeyMap, Scope, ACTIONS, CLOSE_DIALOGS};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct KeysFile {
    bindings: BTreeMap<String, Vec<String>>,
}

/// The file in the user's config dir (it need not exist).
pub fn path() -> Option<PathBuf> {
    super::project_dirs().map(|d| d.config_dir().join("keys.ron"))
}

/// The key map of `text` (the file `p`'s): the defaults with its rebindings, or the one
/// line that says what is wrong.
pub fn parse(p: &Path, text: &str) -> mimic::Result<KeyMap> {
    let bad = |why: String| mimic::Error::input(format!("{}: {why}", p.display()));
    let f: KeysFile = ron::from_str(text).map_err(|e| {
        bad(format!(
            "not a valid key map (line {}, column {}: {}); the format is (bindings: {{ \"play\": [\"space\"] }})",
            e.span.start.line, e.span.start.col, e.code
        ))
    })?;
    let mut map = KeyMap::default();
    for (name, keys) in &f.bindings {
        let Some(a) = Action::by_name(name) else {
            let names: Vec<&str> = ACTIONS.iter().map(|i| i.name).collect();
            return Err(bad(format!("no action named {name:?}; the actions are: {}", names.join(", "))));
        };
        if keys.is_empty() {
            return Err(bad(format!("{name:?} has no keys (an action needs at least one)")));
        }
        let keys = keys
            .iter()
            .map(|k| parse_key(k))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| bad(format!("{name:?}: {e}")))?;
        map.bind(a, keys);
    }
    if let Some((k, a, b)) = map.conflict() {
        let both = match (a.scope(), b.scope()) {
            // Ctrl-C quits from anywhere: the other action would never get it.
            (_, s) if a == Action::Quit && s != Scope::Global && quits_anywhere(k) => {
                format!("{} quits from anywhere, {} too", key_name(k), scope_words(s))
            }
            (Scope::Panes(x), Scope::Panes(y)) => {
                let p = x.iter().find(|p| y.contains(p)).map_or("a", |p| p.title());
                format!("both in the {p} pane")
            }
            (Scope::Dialogs(x), Scope::Dialogs(y)) => {
                let d = x.iter().find(|d| y.iter().any(|e| d.meets(*e))).map_or("a dialog", |d| d.title());
                format!("both in the {d}")
            }
            // Close and a dialog's action: both in a dialog Close cancels.
            (_, Scope::Dialogs(x)) | (Scope::Dialogs(x), _) => {
                let d = x.iter().find(|d| CLOSE_DIALOGS.iter().any(|c| c.meets(**d))).map_or("a dialog", |d| d.title());
                format!("both in the {d}")
            }
            _ => "both global".to_string(),
        };
        return Err(bad(format!(
            "{} is bound to both {:?} and {:?} ({both}); give one of them another key",
            key_name(k),
            a.name(),
            b.name()
        )));
    }
    Ok(map)
}

/// Where an action of scope `s` is read, as a conflict's message names it: "the Runs
/// pane", "the form".
fn scope_words(s: Scope) -> String {
    match s {
        Scope::Panes(ps) => ps.first().map_or("a pane".to_string(), |p| format!("the {} pane", p.title())),
        Scope::Dialogs(ds) => ds.first().map_or("a dialog".to_string(), |d| format!("the {}", d.title())),
        Scope::Global => "anywhere".to_string(),
    }
}

/// The key map of the file `p` (a missing or unreadable file is an error too).
pub fn load(p: &Path) -> mimic::Result<KeyMap> {
    let text = mimic::io::read_text(p, "key map")?;
    parse(p, &text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_files_get_one_line_naming_the_file_and_the_fault() {
        let p = Path::new("/home/u/.config/mimic/keys.ron");
        for (text, says) in [
            ("(bindings: { \"play\": [\"p\"] ", "line 1"),
            ("(bindings: { \"plya\": [\"p\"] })", "no action named \"plya\"; the actions are: quit, help"),
            ("(bindings: { \"play\": [\"spcae\"] })", "\"play\": \"spcae\" is not a key"),
            ("(bindings: { \"play\": [] })", "\"play\" has no keys"),
            ("(bindings: { \"play\": [\"alt-p\"] })", "Alt keys cannot be bound"),
            ("(bindings: { \"play\": [\"q\"] })", "q is bound to both \"quit\" and \"play\" (both global)"),
            (
                "(bindings: { \"rates\": [\"j\"] })",
                "j is bound to both \"rates\" and \"select_down\" (both in the Neurons pane)",
            ),
            (
                "(bindings: { \"field_next\": [\"enter\"] })",
                "Enter is bound to both \"dialog_ok\" and \"field_next\" (both in the form)",
            ),
            (
                "(bindings: { \"dialog_ok\": [\"esc\"] })",
                "Esc is bound to both \"close\" and \"dialog_ok\" (both in the menu)",
            ),
            ("(bindings: { \"number_up\": [\"left\"] })", "both \"number_down\" and \"number_up\" (both in the form)"),
            ("(keys: {})", "line 1"),
        ] {
            let e = parse(p, text).err().unwrap_or_else(|| panic!("{text} was taken"));
            assert!(e.is_input(), "{text}: {e}");
            let e = e.to_string();
            assert!(
                e.starts_with("/home/u/.config/mimic/keys.ron: ") && e.contains(says) && !e.contains('\n'),
                "{text}: {e}"
            );
        }
        // A dialog's key may be a global or a pane one's (it comes first in its dialog),
        // and a choice's a number's (never both selected).
        assert!(parse(p, "(bindings: { \"menu_next\": [\"n\"], \"choice_next\": [\"+\"] })").is_ok());
        // A pane's key may be a global one's too: it comes first in its pane.
        assert!(parse(p, "(bindings: { \"zoom_in\": [\"space\"] })").is_ok());
        assert_eq!(parse(p, "(bindings: {})").ok(), Some(KeyMap::default()));
    }
}
