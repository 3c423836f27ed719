//! Value parsers of the command line: numbers that must be finite or positive, a site, a
//! date, a tie-in, a station mode. clap's own f64 parser takes NaN and inf.

use boresight_pipeline::{Site, StationMode};
use boresight_survey::TieIn;

/// `--rule stop=1.0,review=1.5`: the alarm rule's limits, either or both named (the other
/// keeps its default), review at least stop.
pub fn parse_alarm_rule(text: &str) -> Result<boresight_pipeline::AlarmRule, String> {
    let mut rule = boresight_pipeline::AlarmRule::default();
    for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let (key, value) = part
            .split_once('=')
            .ok_or_else(|| format!("'{part}': expected stop=SF or review=SF"))?;
        let v = positive(value)?;
        match key.trim().to_ascii_lowercase().as_str() {
            "stop" => rule.stop = v,
            "review" => rule.review = v,
            other => return Err(format!("'{other}': the rule's limits are stop and review")),
        }
    }
    if rule.review < rule.stop {
        return Err(format!(
            "review ({}) below stop ({}): the review limit is at least the stop limit",
            rule.review, rule.stop
        ));
    }
    Ok(rule)
}

/// A finite number.
pub fn finite(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(format!("'{text}' is not a finite number")),
    }
}

/// A positive, finite number.
pub fn positive(text: &str) -> Result<f64, String> {
    match finite(text)? {
        v if v > 0.0 => Ok(v),
        _ => Err(format!("'{text}' must be positive")),
    }
}

/// A finite number that is not negative.
pub fn non_negative(text: &str) -> Result<f64, String> {
    match finite(text)? {
        v if v >= 0.0 => Ok(v),
        _ => Err(format!("'{text}' must not be negative")),
    }
}

/// `LAT,LON[,ALT_M]` (degrees, metres), without its date.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SiteArg {
    pub latitude: f64,
    pub longitude: f64,
    pub altitude_m: f64,
}

impl SiteArg {
    /// The site with its survey date, for the World Magnetic Model.
    pub fn on(self, date: (i32, u8, u8)) -> Site {
        Site {
            latitude_deg: self.latitude,
            longitude_deg: self.longitude,
            altitude_m: self.altitude_m,
            date,
        }
    }
}

pub fn parse_site(text: &str) -> Result<SiteArg, String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let number = |s: &str| {
        s.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("'{s}' is not a number"))
    };
    match parts.as_slice() {
        [lat, lon] => Ok(SiteArg {
            latitude: number(lat)?,
            longitude: number(lon)?,
            altitude_m: 0.0,
        }),
        [lat, lon, alt] => Ok(SiteArg {
            latitude: number(lat)?,
            longitude: number(lon)?,
            altitude_m: number(alt)?,
        }),
        _ => Err("expected LAT,LON or LAT,LON,ALT_M (degrees, metres)".to_string()),
    }
}

pub fn parse_date(text: &str) -> Result<(i32, u8, u8), String> {
    let bad = || format!("'{text}' is not a date of the form YYYY-MM-DD");
    let mut it = text.trim().splitn(3, '-');
    let year = it.next().and_then(|s| s.parse().ok()).ok_or_else(bad)?;
    let month = it.next().and_then(|s| s.parse().ok()).ok_or_else(bad)?;
    let day = it.next().and_then(|s| s.parse().ok()).ok_or_else(bad)?;
    Ok((year, month, day))
}

pub fn parse_station_mode(text: &str) -> Result<StationMode, String> {
    StationMode::parse(text)
}

/// `MD,INC,AZI,TVD,NORTH,EAST`, angles in degrees.
pub fn parse_tie_in(text: &str) -> Result<TieIn, String> {
    let v: Vec<f64> = text.split(',').map(finite).collect::<Result<_, _>>()?;
    match v.as_slice() {
        [md, inc, azi, tvd, north, east] => Ok(TieIn {
            md: *md,
            inc: inc.to_radians(),
            azi: azi.to_radians(),
            tvd: *tvd,
            north: *north,
            east: *east,
        }),
        _ => Err("expected MD,INC,AZI,TVD,NORTH,EAST (six numbers)".into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alarm_rules_parse() {
        let r = parse_alarm_rule("stop=1.0,review=1.5").expect("the default"); // ok: test
        assert_eq!((r.stop, r.review), (1.0, 1.5));
        let r = parse_alarm_rule("review=2").expect("review alone"); // ok: test
        assert_eq!((r.stop, r.review), (1.0, 2.0));
        for bad in [
            "stop=2",
            "stop",
            "halt=1",
            "stop=-1",
            "stop=nan",
            "review=0.5",
        ] {
            assert!(parse_alarm_rule(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn sites_and_dates_parse() {
        assert_eq!(
            parse_site("60.5,-3.25"),
            Ok(SiteArg {
                latitude: 60.5,
                longitude: -3.25,
                altitude_m: 0.0
            })
        );
        assert_eq!(parse_site("1,2,30").map(|s| s.altitude_m), Ok(30.0));
        assert!(parse_site("1").is_err() && parse_site("a,b").is_err());
        assert_eq!(parse_date("2026-03-04"), Ok((2026, 3, 4)));
        assert!(parse_date("2026-03").is_err());
        assert!(finite("nan").is_err() && finite("inf").is_err() && finite("-2.5") == Ok(-2.5));
        assert_eq!(parse_station_mode("every:10"), Ok(StationMode::Every(10.0)));
        assert!(parse_tie_in("1,2,3").is_err());
    }
}
