//! The two phases of the experiment: 1, individual learning (from random genomes), and
//! 2, social learning (from a phase-1 genome's mutants). Files and the CLI name a phase
//! by its number, so it reads and writes exactly the integer `1` or `2` (run.ron
//! `phase: 1`, a genome file's `phase: Some(2)`), prints as that number, and parses
//! from it; any other number is refused with `phase must be 1 or 2, not N`.

use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;
use std::str::FromStr;

/// A phase of the experiment: 1, individual learning, or 2, social learning (written and parsed as
/// the number).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Phase {
    /// Phase 1: individual learning.
    One,
    /// Phase 2: social learning.
    Two,
}

impl Phase {
    /// Both phases, in order.
    pub const ALL: [Phase; 2] = [Phase::One, Phase::Two];

    /// The phase's number, as files and messages write it.
    pub(crate) fn number(self) -> u8 {
        match self {
            Phase::One => 1,
            Phase::Two => 2,
        }
    }
}

impl TryFrom<u8> for Phase {
    type Error = String;
    fn try_from(n: u8) -> Result<Phase, String> {
        match n {
            1 => Ok(Phase::One),
            2 => Ok(Phase::Two),
            n => Err(format!("phase must be 1 or 2, not {n}")),
        }
    }
}

/// `1` or `2` (padding and width apply, as to the number).
impl fmt::Display for Phase {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.number(), f)
    }
}

/// What a `u8` parses from (`1`, `2`; so `01` and `+2` too, as `--phase` took them).
impl FromStr for Phase {
    type Err = String;
    fn from_str(s: &str) -> Result<Phase, String> {
        s.parse::<u8>()
            .ok()
            .and_then(|n| Phase::try_from(n).ok())
            .ok_or_else(|| format!("phase must be 1 or 2, not {s}"))
    }
}

impl Serialize for Phase {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_u8(self.number())
    }
}

impl<'de> Deserialize<'de> for Phase {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Phase, D::Error> {
        Phase::try_from(u8::deserialize(d)?).map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::Phase;

    #[test]
    fn reads_and_writes_the_number() {
        for (p, n) in [(Phase::One, "1"), (Phase::Two, "2")] {
            assert_eq!(p.to_string(), n);
            assert_eq!(n.parse::<Phase>(), Ok(p));
            assert_eq!(ron::to_string(&p).unwrap(), n);
            assert_eq!(ron::from_str::<Phase>(n).unwrap(), p);
            assert_eq!(ron::to_string(&Some(p)).unwrap(), format!("Some({n})"));
        }
        assert_eq!(format!("{:>3}", Phase::Two), "  2");
        assert_eq!("3".parse::<Phase>(), Err("phase must be 1 or 2, not 3".to_string()));
        let e = ron::from_str::<Phase>("3").unwrap_err().to_string();
        assert!(e.contains("phase must be 1 or 2, not 3"), "{e}");
    }
}
