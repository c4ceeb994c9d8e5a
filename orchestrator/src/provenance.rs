//! When and by what a report was written, and about which boom: the line under a report's
//! title that `report.html`'s running header repeats ([`written_line`], [`boom_subject`]).

use crate::error::{Error, Result};
use std::time::{SystemTime, UNIX_EPOCH};

/// The start of the line [`written_line`] writes; [`crate::html`] finds the line by it.
pub const WRITTEN_BY: &str = "Written by boomsim ";

/// `Written by boomsim VERSION on YYYY-MM-DD at HH:MM UTC; SUBJECT.` — the time now, or the
/// environment's `SOURCE_DATE_EPOCH` (seconds since 1970, UTC) where set, so that a rerun
/// can write the same bytes.
pub fn written_line(subject: &str) -> String {
    let seconds = source_date().ok().flatten().unwrap_or_else(|| {
        SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map_or(0, |d| d.as_secs() as i64)
    });
    format!(
        "{WRITTEN_BY}{} on {}; {subject}.",
        env!("CARGO_PKG_VERSION"),
        utc(seconds)
    )
}

/// The boom a report is about: its sections' lengths (m, joint 2 outwards).
pub fn boom_subject(lengths: &[f64]) -> String {
    format!(
        "the boom: {} sections, {:.2} m from joint 2 to the tip (boom.l[2..{}])",
        lengths.len(),
        lengths.iter().sum::<f64>(),
        lengths.len() + 1
    )
}

/// The environment's `SOURCE_DATE_EPOCH` (seconds since 1970, UTC): None if unset or empty,
/// an error naming it if it is not a whole number (the commands that write a report check
/// it before their work).
pub fn source_date() -> Result<Option<i64>> {
    match std::env::var("SOURCE_DATE_EPOCH") {
        Err(_) => Ok(None),
        Ok(s) if s.trim().is_empty() => Ok(None),
        Ok(s) => s.trim().parse::<i64>().map(Some).map_err(|_| {
            Error::Input(format!(
                "SOURCE_DATE_EPOCH = {s:?}: not a whole number of seconds since 1970-01-01 UTC"
            ))
        }),
    }
}

/// `YYYY-MM-DD at HH:MM UTC` of `seconds` since 1970-01-01 00:00 UTC (the proleptic
/// Gregorian calendar; days to dates after H. Hinnant's `civil_from_days`).
pub fn utc(seconds: i64) -> String {
    let (days, of_day) = (seconds.div_euclid(86_400), seconds.rem_euclid(86_400));
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02} at {:02}:{:02} UTC",
        of_day / 3600,
        of_day % 3600 / 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dates_are_the_calendars() {
        assert_eq!(utc(0), "1970-01-01 at 00:00 UTC");
        assert_eq!(utc(951_782_400), "2000-02-29 at 00:00 UTC"); // a leap day of a 400-year
        assert_eq!(utc(1_798_072_200), "2026-12-24 at 00:30 UTC");
        assert_eq!(utc(4_107_542_399), "2100-02-28 at 23:59 UTC"); // 2100 is no leap year
        assert_eq!(utc(4_107_542_400), "2100-03-01 at 00:00 UTC");
        assert_eq!(utc(-1), "1969-12-31 at 23:59 UTC");
    }
}
