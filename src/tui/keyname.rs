//! Keys as text: `parse_key`, the one parser of key names (the defaults in `keys.rs` and
//! the user's `keys.ron` both go through it), and the names the help, the status line
//! and the dialogs show (`key_name`, `short_name`), with `normal`, the form in which two
//! keys compare equal.

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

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

/// A key as the map compares it: Shift is dropped where the key itself carries it (an
/// upper-case letter, Shift-Tab), and only Ctrl, Alt and Shift count.
pub fn normal(k: KeyEvent) -> (KeyCode, KeyModifiers) {
    let mut m = k.modifiers & (KeyModifiers::CONTROL | KeyModifiers::ALT | KeyModifiers::SHIFT);
    if matches!(k.code, KeyCode::Char(_) | KeyCode::BackTab) {
        m -= KeyModifiers::SHIFT;
    }
    (k.code, m)
}

/// A key as the help names it.
pub fn key_name(k: KeyEvent) -> String {
    let (code, m) = normal(k);
    let base = match code {
        KeyCode::Char(' ') => "space".into(),
        KeyCode::Char(c) => c.to_string(),
        KeyCode::BackTab => "S-Tab".into(),
        KeyCode::PageDown => "PgDn".into(),
        KeyCode::PageUp => "PgUp".into(),
        KeyCode::Down => "↓".into(),
        KeyCode::Up => "↑".into(),
        KeyCode::Left => "←".into(),
        KeyCode::Right => "→".into(),
        KeyCode::F(n) => format!("F{n}"),
        KeyCode::Delete => "Del".into(),
        KeyCode::Insert => "Ins".into(),
        k => format!("{k:?}"),
    };
    let mut s = String::new();
    if m.contains(KeyModifiers::CONTROL) {
        s.push_str("Ctrl-");
    }
    if m.contains(KeyModifiers::SHIFT) {
        s.push_str("S-");
    }
    s + &base
}

/// A key as the status line names it (shorter where it can be).
pub fn short_name(k: KeyEvent) -> String {
    match key_name(k).as_str() {
        "space" => "spc".into(),
        n => n.into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tui::keys::{KeyMap, ACTIONS};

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
                let n = key_name(*key);
                let again = match n.as_str() {
                    "S-Tab" => "shift-tab".to_string(),
                    n => n.replace("PgDn", "pgdn").replace("PgUp", "pgup"),
                };
                assert_eq!(parse_key(&again), Ok(*key), "{n}");
            }
        }
    }
}
