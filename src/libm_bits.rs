//! Whether this machine's libm gives the bits of the one every shipped number was made
//! with (glibc 2.36 on x86_64 with FMA: Debian 12's libc6).
//!
//! The model calls libm's `exp` (the σ of every neuron, also through `fastexp`, which
//! copies its bits), `sin`/`cos` (`sincos`), `atan2` and `tanh`. Each is correctly rounded
//! almost everywhere but not always, and libms differ in the last bit on some inputs; a
//! trial is chaotic enough that one such bit changes its end. So a run is resumed only
//! under the bits it was made with (`evolve/run.rs`'s guard), and a test that pins a value
//! made here — the W1 check sums of the C reference, a shipped battery table, a snapshot
//! of a trial — cannot hold on another libm. Those tests ask `matches_reference` and skip
//! with the reason where it says no; the rest of the suite (the rules, determinism across
//! thread counts, one kernel against the other, resume) holds on any libm.

use std::sync::OnceLock;

/// The digest of [`probe`] on the reference machine.
const REFERENCE: u64 = 0x6652_2137_51c5_20bf;

/// An FNV-1a digest of the bits libm gives for 4,096 inputs of each function the model
/// calls, over the ranges the model uses them in.
pub(crate) fn probe() -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut mix = |x: f64| {
        for b in x.to_bits().to_le_bytes() {
            h ^= b as u64;
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    };
    let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..4096 {
        let (a, b, c) = (next(), next(), next());
        let bb = std::hint::black_box;
        mix(bb(-40.0 + 80.0 * a).exp());
        let t = bb(-8.0 + 16.0 * b);
        mix(t.sin());
        mix(t.cos());
        let (s, c2) = bb(-3.5 + 7.0 * c).sin_cos();
        mix(s);
        mix(c2);
        mix(bb(-1.0 + 2.0 * a).atan2(bb(-1.0 + 2.0 * b)));
        mix(bb(-5.0 + 10.0 * c).tanh());
    }
    h
}

/// Whether this libm gives the reference bits (computed once).
pub(crate) fn matches_reference() -> bool {
    static M: OnceLock<bool> = OnceLock::new();
    *M.get_or_init(|| probe() == REFERENCE)
}

/// For tests that pin values made on the reference machine: true to go on; false (after
/// printing why) to skip.
pub fn pinned_test_can_run(what: &str) -> bool {
    if matches_reference() {
        return true;
    }
    eprintln!(
        "skipped: {what} pins values made with glibc 2.36's libm, and this machine's libm gives other bits \
         (probe {:#018x}, reference {REFERENCE:#018x}); mimic itself runs, but numbers made here differ in the last bits",
        probe()
    );
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    /// glibc's version string, where the C library is glibc.
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    fn glibc_version() -> Option<String> {
        extern "C" {
            fn gnu_get_libc_version() -> *const std::ffi::c_char;
        }
        // SAFETY: glibc returns a static NUL-terminated string.
        Some(unsafe { std::ffi::CStr::from_ptr(gnu_get_libc_version()) }.to_string_lossy().into_owned())
    }
    #[cfg(not(all(target_os = "linux", target_env = "gnu")))]
    fn glibc_version() -> Option<String> {
        None
    }

    /// On the reference libm the probe must give the recorded digest (else REFERENCE is
    /// stale, or this glibc 2.36 is built otherwise, and the skips would hide real
    /// failures).
    #[test]
    fn glibc_2_36_with_fma_gives_the_reference_digest() {
        let fma = cfg!(target_arch = "x86_64") && {
            #[cfg(target_arch = "x86_64")]
            {
                is_x86_feature_detected!("fma") && is_x86_feature_detected!("avx2")
            }
            #[cfg(not(target_arch = "x86_64"))]
            {
                false
            }
        };
        let v = glibc_version();
        if v.as_deref() != Some("2.36") || !fma || std::env::var_os("LD_PRELOAD").is_some_and(|p| !p.is_empty()) {
            eprintln!(
                "skipped: not the reference libm (glibc {v:?}, FMA {fma}, LD_PRELOAD {:?})",
                std::env::var_os("LD_PRELOAD")
            );
            return;
        }
        assert_eq!(
            probe(),
            REFERENCE,
            "glibc 2.36 with FMA gave another digest: update REFERENCE only if the shipped numbers were remade"
        );
        assert!(matches_reference());
    }
}
