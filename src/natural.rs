//! Natural order of names: runs of digits compare as numbers, so `run-2` comes before
//! `run-10` (and `p1/run-9` before `p1/run-10`); otherwise character by character, case
//! first ignored, then kept, so the order is total.

use std::cmp::Ordering;

/// `a` against `b` in natural order.
pub fn cmp(a: &str, b: &str) -> Ordering {
    let (mut x, mut y) = (a.chars().peekable(), b.chars().peekable());
    loop {
        match (x.peek().copied(), y.peek().copied()) {
            (None, None) => return a.cmp(b),
            (None, Some(_)) => return Ordering::Less,
            (Some(_), None) => return Ordering::Greater,
            (Some(c), Some(d)) if c.is_ascii_digit() && d.is_ascii_digit() => {
                let num = |it: &mut std::iter::Peekable<std::str::Chars>| {
                    let mut s = String::new();
                    while let Some(c) = it.peek().copied().filter(char::is_ascii_digit) {
                        s.push(c);
                        it.next();
                    }
                    s
                };
                let (m, n) = (num(&mut x), num(&mut y));
                let (m0, n0) = (m.trim_start_matches('0'), n.trim_start_matches('0'));
                let o = m0.len().cmp(&n0.len()).then_with(|| m0.cmp(n0));
                if o != Ordering::Equal {
                    return o;
                }
            }
            (Some(c), Some(d)) => {
                let o = c.to_lowercase().cmp(d.to_lowercase());
                if o != Ordering::Equal {
                    return o;
                }
                x.next();
                y.next();
            }
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn numbers_compare_as_numbers() {
        let mut v = vec!["run-10", "run-2", "Run-3", "run-02x", "p1/run-9", "p1/run-10", "run-1"];
        v.sort_by(|a, b| super::cmp(a, b));
        assert_eq!(v, ["p1/run-9", "p1/run-10", "run-1", "run-2", "run-02x", "Run-3", "run-10"]);
        assert_eq!(super::cmp("a", "a"), std::cmp::Ordering::Equal);
    }
}
