//! Wall-clock times as people read them: a moment (seconds since 1970) in the machine's
//! local time (`18:40`, `12-23 18:40`) and in UTC as ISO 8601 (`2026-12-23T18:40:12Z`),
//! and how long ago it was. It knows no model types and imports nothing of the crate.

use std::time::{SystemTime, UNIX_EPOCH};

/// Seconds since 1970 of `t` (0 before it).
pub fn unix(t: SystemTime) -> u64 {
    t.duration_since(UNIX_EPOCH).map_or(0, |d| d.as_secs())
}

/// Seconds from `t` to now (0 if `t` is in the future: a clock skewed between hosts).
pub(crate) fn age_seconds(t: SystemTime) -> f64 {
    SystemTime::now().duration_since(t).map_or(0.0, |d| d.as_secs_f64())
}

/// (year, month, day, hour, minute, second) of `t` in local time (UTC where the local
/// zone cannot be read).
fn local_parts(t: u64) -> (i64, u32, u32, u32, u32, u32) {
    #[cfg(unix)]
    {
        let secs = t as libc::time_t;
        // SAFETY: localtime_r writes only into the `tm` we own; both pointers are valid.
        let mut tm: libc::tm = unsafe { std::mem::zeroed() };
        let ok = unsafe { !libc::localtime_r(&secs, &mut tm).is_null() };
        if ok {
            return (
                tm.tm_year as i64 + 1900,
                tm.tm_mon as u32 + 1,
                tm.tm_mday as u32,
                tm.tm_hour as u32,
                tm.tm_min as u32,
                tm.tm_sec as u32,
            );
        }
    }
    utc_parts(t)
}

/// (year, month, day, hour, minute, second) of `t` in UTC (Howard Hinnant's
/// days-to-civil algorithm).
fn utc_parts(t: u64) -> (i64, u32, u32, u32, u32, u32) {
    let days = (t / 86_400) as i64;
    let s = t % 86_400;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let y = yoe + era * 400 + i64::from(m <= 2);
    (y, m, d, (s / 3600) as u32, (s % 3600 / 60) as u32, (s % 60) as u32)
}

/// `2026-12-23T18:40:12Z`.
pub fn utc_iso(t: u64) -> String {
    let (y, mo, d, h, mi, s) = utc_parts(t);
    format!("{y:04}-{mo:02}-{d:02}T{h:02}:{mi:02}:{s:02}Z")
}

/// `2026-12-23 18:40` in local time.
pub(crate) fn local_minute(t: u64) -> String {
    let (y, mo, d, h, mi, _) = local_parts(t);
    format!("{y:04}-{mo:02}-{d:02} {h:02}:{mi:02}")
}

/// In at most 5 columns, local time: `18:40` if `t` is today, else `12-23`.
pub(crate) fn local_short(t: u64) -> String {
    let (y, mo, d, h, mi, _) = local_parts(t);
    let (ny, nm, nd, ..) = local_parts(unix(SystemTime::now()));
    if (y, mo, d) == (ny, nm, nd) {
        format!("{h:02}:{mi:02}")
    } else {
        format!("{mo:02}-{d:02}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn utc_dates_are_the_calendars() {
        assert_eq!(utc_iso(0), "1970-01-01T00:00:00Z");
        assert_eq!(utc_iso(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(utc_iso(1_798_051_212), "2026-12-23T18:40:12Z");
    }
}
