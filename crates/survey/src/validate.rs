//! Checks of the input a trajectory is computed from: the tie-in and each station, naming
//! the row at fault.

use std::f64::consts::{PI, TAU};

use crate::SurveyError;
use crate::stations::{Station, TieIn, north_is_zero};

pub(crate) fn check_tie_in(t: &TieIn) -> Result<(), SurveyError> {
    for (column, v) in [
        ("tie-in MD", t.md),
        ("tie-in inclination", t.inc),
        ("tie-in azimuth", t.azi),
        ("tie-in TVD", t.tvd),
        ("tie-in north", t.north),
        ("tie-in east", t.east),
    ] {
        if !v.is_finite() {
            return Err(SurveyError::NonFinite { row: 0, column });
        }
    }
    checked(
        0,
        &Station {
            md: t.md,
            inc: t.inc,
            azi: t.azi,
        },
        None,
    )
    .map(|_| ())
}

/// The station, validated, with 2π read as 0.
#[inline]
pub(crate) fn checked(
    row: usize,
    s: &Station,
    previous_md: Option<f64>,
) -> Result<Station, SurveyError> {
    if !s.md.is_finite() {
        return Err(SurveyError::NonFinite { row, column: "md" });
    }
    if !s.inc.is_finite() {
        return Err(SurveyError::NonFinite { row, column: "inc" });
    }
    if !s.azi.is_finite() {
        return Err(SurveyError::NonFinite { row, column: "azi" });
    }
    if !(0.0..=PI).contains(&s.inc) {
        return Err(SurveyError::Inclination {
            row,
            value: s.inc.to_degrees(),
        });
    }
    if !(0.0..=TAU).contains(&s.azi) {
        return Err(SurveyError::Azimuth {
            row,
            value: s.azi.to_degrees(),
        });
    }
    if let Some(previous) = previous_md
        && s.md <= previous
    {
        return Err(SurveyError::MdNotIncreasing {
            row,
            md: s.md,
            previous,
        });
    }
    Ok(Station {
        azi: north_is_zero(s.azi),
        ..*s
    })
}
