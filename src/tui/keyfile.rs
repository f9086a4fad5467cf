//! `keys.ron`: the user's rebinding of the lab's keys, in the user's config dir
//! (`~/.config/mimic/keys.ron` on Linux) or named by `--keys`:
//!
//! ```text
//! (bindings: { "quit": ["q", "ctrl-c"], "play": ["p"] })
//! ```
//!
//! An action named replaces all of its default keys; actions not named keep theirs. A
//! file that cannot be used (corrupt RON, an unknown action, a key that does not parse,
//! one key for two actions of overlapping scopes) is refused with one line naming it,
//! before the terminal is taken over. Key strings are read by `parse_key`, the one
//! parser (the defaults in `keys.rs` go through it too).

use super::keys::{Action, KeyMap, Scope, ACTIONS};
use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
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

const NAMED: &str = "a character, or enter, esc, tab, space, backspace, up, down, left, right, home, end, \
                     pgup, pgdn, delete, insert, f1-f24, with ctrl- or shift- before it";

/// One key: `"q"`, `"T"`, `"ctrl-c"`, `"shift-tab"`, `"enter"`, `"left"`, `"f5"`, `"space"`…
pub fn parse_key(s: &str) -> Result<KeyEvent, String> {
    let mut rest = s;
    let mut m = KeyModifiers::NONE;
    loop {
        let lower = rest.to_ascii_lowercase();
        if rest.chars().count() > 1 && (lower.starts_with("ctrl-") || lower.starts_with("shift-")) {
            let (mod_, n) =
                if lower.starts_with("ctrl-") { (KeyModifiers::CONTROL, 5) } else { (KeyModifiers::SHIFT, 6) };
            m |= mod_;
            rest = &rest[n..];
        } else if lower.starts_with("alt-") && rest.len() > 4 {
            return Err(format!("{s:?}: Alt keys cannot be bound (the terminal sends Alt-x as Esc, then x)"));
        } else {
            break;
        }
    }
    let mut chars = rest.chars();
    let code = match (chars.next(), chars.next()) {
        (None, _) => return Err(format!("{s:?}: no key named")),
        (Some(c), None) => match c {
            '←' => KeyCode::Left,
            '→' => KeyCode::Right,
            '↑' => KeyCode::Up,
            '↓' => KeyCode::Down,
            c if c.is_control() => return Err(format!("{s:?}: a control character is not a key name ({NAMED})")),
            c => KeyCode::Char(c),
        },
        _ => match rest.to_ascii_lowercase().as_str() {
            "enter" | "return" => KeyCode::Enter,
            "esc" | "escape" => KeyCode::Esc,
            "tab" => KeyCode::Tab,
            "backtab" => KeyCode::BackTab,
            "space" => KeyCode::Char(' '),
            "backspace" => KeyCode::Backspace,
            "up" => KeyCode::Up,
            "down" => KeyCode::Down,
            "left" => KeyCode::Left,
            "right" => KeyCode::Right,
            "home" => KeyCode::Home,
            "end" => KeyCode::End,
            "pgup" | "pageup" => KeyCode::PageUp,
            "pgdn" | "pagedown" => KeyCode::PageDown,
            "delete" | "del" => KeyCode::Delete,
            "insert" | "ins" => KeyCode::Insert,
            f if f.starts_with('f') && f[1..].parse::<u8>().is_ok_and(|n| (1..=24).contains(&n)) => {
                KeyCode::F(f[1..].parse().unwrap())
            }
            _ => return Err(format!("{s:?} is not a key ({NAMED})")),
        },
    };
    // As the terminal sends them: Shift-Tab is BackTab, Shift-a is A, Ctrl-C is Ctrl-c.
    let code = match code {
        KeyCode::Tab if m.contains(KeyModifiers::SHIFT) => KeyCode::BackTab,
        KeyCode::Char(c) if m.contains(KeyModifiers::CONTROL) => KeyCode::Char(c.to_ascii_lowercase()),
        KeyCode::Char(c) if m.contains(KeyModifiers::SHIFT) => KeyCode::Char(c.to_ascii_uppercase()),
        c => c,
    };
    if matches!(code, KeyCode::Char(_) | KeyCode::BackTab) {
        m -= KeyModifiers::SHIFT;
    }
    Ok(KeyEvent::new(code, m))
}

/// The key map of `text` (the file `p`'s): the defaults with its rebindings, or the one
/// line that says what is wrong.
pub fn parse(p: &Path, text: &str) -> Result<KeyMap, String> {
    let bad = |why: String| format!("{}: {why}", p.display());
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
            (Scope::Panes(x), Scope::Panes(y)) => {
                let p = x.iter().find(|p| y.contains(p)).map_or("a", |p| p.title());
                format!("both in the {p} pane")
            }
            _ => "both global".to_string(),
        };
        return Err(bad(format!(
            "{} is bound to both {:?} and {:?} ({both}); give one of them another key",
            super::keys::key_name(k),
            a.name(),
            b.name()
        )));
    }
    Ok(map)
}

/// The key map of the file `p` (a missing or unreadable file is an error too).
pub fn load(p: &Path) -> crate::Result<KeyMap> {
    let text = crate::io::read_text(p, "key map")?;
    parse(p, &text).map_err(crate::Error::input)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_strings() {
        let k = |c, m| KeyEvent::new(c, m);
        let none = KeyModifiers::NONE;
        assert_eq!(parse_key("q"), Ok(k(KeyCode::Char('q'), none)));
        assert_eq!(parse_key("T"), Ok(k(KeyCode::Char('T'), none)));
        assert_eq!(parse_key("shift-t"), Ok(k(KeyCode::Char('T'), none)));
        assert_eq!(parse_key("ctrl-c"), Ok(k(KeyCode::Char('c'), KeyModifiers::CONTROL)));
        assert_eq!(parse_key("Ctrl-C"), Ok(k(KeyCode::Char('c'), KeyModifiers::CONTROL)));
        assert_eq!(parse_key("shift-tab"), Ok(k(KeyCode::BackTab, none)));
        assert_eq!(parse_key("enter"), Ok(k(KeyCode::Enter, none)));
        assert_eq!(parse_key("left"), Ok(k(KeyCode::Left, none)));
        assert_eq!(parse_key("F5"), Ok(k(KeyCode::F(5), none)));
        assert_eq!(parse_key("space"), Ok(k(KeyCode::Char(' '), none)));
        assert_eq!(parse_key("-"), Ok(k(KeyCode::Char('-'), none)));
        assert_eq!(parse_key("ctrl--"), Ok(k(KeyCode::Char('-'), KeyModifiers::CONTROL)));
        assert_eq!(parse_key("shift-left"), Ok(k(KeyCode::Left, KeyModifiers::SHIFT)));
        for bad in ["", "spcae", "f0", "f25", "alt-x", "ctrl-", "\t"] {
            assert!(parse_key(bad).is_err(), "{bad:?} parsed");
        }
        // Every key the help names is read back as itself.
        let m = KeyMap::default();
        for i in ACTIONS {
            for key in m.keys(i.action) {
                let n = crate::tui::keys::key_name(*key);
                let again = match n.as_str() {
                    "S-Tab" => "shift-tab".to_string(),
                    n => n.replace("PgDn", "pgdn").replace("PgUp", "pgup"),
                };
                assert_eq!(parse_key(&again), Ok(*key), "{n}");
            }
        }
    }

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
            ("(keys: {})", "line 1"),
        ] {
            let e = parse(p, text).err().unwrap_or_else(|| panic!("{text} was taken"));
            assert!(
                e.starts_with("/home/u/.config/mimic/keys.ron: ") && e.contains(says) && !e.contains('\n'),
                "{text}: {e}"
            );
        }
        // A pane's key may be a global one's too: it comes first in its pane.
        assert!(parse(p, "(bindings: { \"zoom_in\": [\"space\"] })").is_ok());
        assert_eq!(parse(p, "(bindings: {})"), Ok(KeyMap::default()));
    }
}
