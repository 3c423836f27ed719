//! North references (docs/model.md#north-references): declination, grid convergence, and the site's field
//! from the World Magnetic Model.

use std::f64::consts::PI;

use thiserror::Error;
use world_magnetic_model::GeomagneticField;
use world_magnetic_model::time::{Date, Month};
use world_magnetic_model::uom::si::angle::{degree, radian};
use world_magnetic_model::uom::si::f32::{Angle, Length};
use world_magnetic_model::uom::si::length::meter;
use world_magnetic_model::uom::si::magnetic_flux_density::nanotesla;

use crate::angle::wrap_tau;

/// Magnetic to true (declination, east positive) and true to grid (convergence), radians.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NorthReference {
    /// Declination, rad, east positive.
    pub declination: f64,
    /// Grid convergence, rad.
    pub grid_convergence: f64,
}

impl NorthReference {
    /// A reference of a declination and a grid convergence, radians.
    pub fn new(declination: f64, grid_convergence: f64) -> Self {
        Self {
            declination,
            grid_convergence,
        }
    }

    /// True azimuth = magnetic + declination; grid = true − convergence; in [0, 2π).
    #[inline]
    pub fn azimuth_from_magnetic(&self, azimuth_mag: f64) -> f64 {
        wrap_tau(azimuth_mag + self.declination - self.grid_convergence)
    }
}

/// The geomagnetic reference at a site and date.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SiteField {
    /// Radians, east positive.
    pub declination: f64,
    /// Radians, positive down.
    pub dip: f64,
    /// nT.
    pub b_total: f64,
    /// WMM's own 1σ uncertainty of the declination, radians.
    pub declination_uncertainty: f64,
}

#[derive(Debug, Clone, PartialEq, Error)]
/// Why the World Magnetic Model could not be evaluated.
pub enum WmmError {
    #[error("latitude {0}° is outside [-90, 90]")]
    /// A latitude outside [−90°, 90°].
    Latitude(f64),
    #[error("longitude {0}° is outside [-180, 180]")]
    /// A longitude outside [−180°, 180°].
    Longitude(f64),
    #[error("invalid date {year:04}-{month:02}-{day:02}")]
    /// Not a calendar date.
    Date {
        /// Year.
        year: i32,
        /// Month.
        month: u8,
        /// Day.
        day: u8,
    },
    #[error("the World Magnetic Model cannot be evaluated there and then: {0}")]
    /// The model refused the place or date (outside its years, too deep).
    Model(String),
}

/// Declination, dip and total field from WMM2025 (2025-2029) or WMM2020 (2020-2024),
/// evaluated at the wellhead. `altitude_m` is above the WGS 84 ellipsoid (at least -1 km).
/// The model works in f32: about 1e-5° of declination, far below its own uncertainty.
pub fn wmm_field(
    latitude_deg: f64,
    longitude_deg: f64,
    altitude_m: f64,
    (year, month, day): (i32, u8, u8),
) -> Result<SiteField, WmmError> {
    if !(-90.0..=90.0).contains(&latitude_deg) {
        return Err(WmmError::Latitude(latitude_deg));
    }
    if !(-180.0..=180.0).contains(&longitude_deg) {
        return Err(WmmError::Longitude(longitude_deg));
    }
    let bad_date = || WmmError::Date { year, month, day };
    let month_enum = Month::try_from(month).map_err(|_| bad_date())?;
    let date = Date::from_calendar_date(year, month_enum, day).map_err(|_| bad_date())?;
    let field = GeomagneticField::new(
        Length::new::<meter>(altitude_m as f32),
        Angle::new::<degree>(latitude_deg as f32),
        Angle::new::<degree>(longitude_deg as f32),
        date,
    )
    .map_err(|e| WmmError::Model(e.to_string()))?;
    let rad = |a: Angle| f64::from(a.get::<radian>());
    Ok(SiteField {
        declination: rad(field.declination()),
        dip: rad(field.inclination()).clamp(-PI / 2.0, PI / 2.0),
        b_total: f64::from(field.f().get::<nanotesla>()),
        declination_uncertainty: rad(field.declination_uncertainty()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_azimuth_subtracts_convergence() {
        let n = NorthReference::new(2f64.to_radians(), 3f64.to_radians());
        let a = n.azimuth_from_magnetic(0.5f64.to_radians());
        assert!((a.to_degrees() - 359.5).abs() < 1e-12);
    }

    /// WMM2025 technical report, table 6 (test values, as printed to 0.1 nT and 0.01°):
    /// 2025.0, h = 0 km: (80°N, 0°E) F 55 178.5 nT, I 83.21°, D 1.28°;
    /// (80°S, 120°W) F 54 698.2 nT, I -72.00°, D 68.78°.
    #[test]
    fn wmm_matches_the_technical_report() {
        for (lat, lon, f, i, d) in [
            (80.0, 0.0, 55_178.5, 83.21, 1.28),
            (-80.0, -120.0, 54_698.2, -72.00, 68.78),
        ] {
            let s = wmm_field(lat, lon, 0.0, (2025, 1, 1)).expect("valid site"); // ok: test
            // f32 model and printed rounding: 0.1 nT + f32 noise, 0.005° + f32 noise.
            assert!((s.b_total - f).abs() < 0.1, "{s:?}");
            assert!((s.dip.to_degrees() - i).abs() < 0.006, "{s:?}");
            assert!((s.declination.to_degrees() - d).abs() < 0.006, "{s:?}");
        }
    }

    #[test]
    fn wmm_refuses_bad_input() {
        assert!(matches!(
            wmm_field(91.0, 0.0, 0.0, (2025, 1, 1)),
            Err(WmmError::Latitude(_))
        ));
        assert!(matches!(
            wmm_field(10.0, 0.0, 0.0, (2025, 2, 30)),
            Err(WmmError::Date { .. })
        ));
        assert!(matches!(
            wmm_field(10.0, 0.0, 0.0, (1990, 2, 1)),
            Err(WmmError::Model(_))
        ));
    }
}
