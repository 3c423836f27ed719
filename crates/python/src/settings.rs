//! Keyword arguments to the pipeline's set-up: the same library constructors the command
//! line calls (`ReferenceField::resolve`, `QcLimits`, `UncertaintySettings::new`), degrees
//! to radians here at the edge, every default the library's own constant.

use boresight_pipeline::{
    ErrorModel, FieldValues, ReferenceField, Site, UncertaintyOptions, UncertaintySettings, Units,
};
use boresight_solver::QcLimits;
use boresight_survey::{Method, TieIn};
use pyo3::PyResult;

use crate::errors;

/// The reference field's arguments, shared by every function that takes a field.
#[derive(Debug, Clone, Default)]
pub struct FieldArgs {
    pub ref_gravity: Option<f64>,
    pub ref_b_total: Option<f64>,
    pub ref_dip: Option<f64>,
    pub declination: Option<f64>,
    pub grid_convergence: Option<f64>,
    /// (latitude, longitude[, altitude m]) degrees.
    pub site: Option<Vec<f64>>,
    /// `YYYY-MM-DD`.
    pub date: Option<String>,
}

impl FieldArgs {
    /// The run's reference field, resolved once (WMM at the site on the date).
    pub fn resolve(&self) -> PyResult<ReferenceField> {
        let site = match (&self.site, &self.date) {
            (None, None) => None,
            (Some(s), Some(d)) => Some(site(s, d)?),
            _ => return Err(errors::argument("site and date go together")),
        };
        let values = FieldValues {
            gravity_g: self.ref_gravity,
            b_total_nt: self.ref_b_total,
            dip_deg: self.ref_dip,
            declination_deg: self.declination,
            grid_convergence_deg: self.grid_convergence,
            site,
        };
        ReferenceField::resolve(&values).map_err(errors::setup)
    }
}

fn site(values: &[f64], date: &str) -> PyResult<Site> {
    let (latitude_deg, longitude_deg, altitude_m) = match values {
        [lat, lon] => (*lat, *lon, 0.0),
        [lat, lon, alt] => (*lat, *lon, *alt),
        _ => {
            return Err(errors::argument(
                "site is (latitude, longitude[, altitude_m])",
            ));
        }
    };
    Ok(Site {
        latitude_deg,
        longitude_deg,
        altitude_m,
        date: parse_date(date)?,
    })
}

/// `YYYY-MM-DD` (the date's validity is WMM's to check).
fn parse_date(text: &str) -> PyResult<(i32, u8, u8)> {
    let bad = || errors::argument(format!("date '{text}': give YYYY-MM-DD"));
    let mut parts = text.trim().splitn(3, '-');
    let mut next = || parts.next().ok_or_else(bad);
    let year = next()?.parse().map_err(|_| bad())?;
    let month = next()?.parse().map_err(|_| bad())?;
    let day = next()?.parse().map_err(|_| bad())?;
    Ok((year, month, day))
}

/// `"m"` or `"ft"`.
pub fn units(text: &str) -> PyResult<Units> {
    Units::from_symbol(text)
        .ok_or_else(|| errors::argument(format!("units '{text}': give 'm' or 'ft'")))
}

/// The trajectory method by the command line's name.
pub fn method(text: &str) -> PyResult<Method> {
    Ok(match text {
        "minimum-curvature" => Method::MinimumCurvature,
        "tangential" => Method::Tangential,
        "balanced-tangential" => Method::BalancedTangential,
        "average-angle" => Method::AverageAngle,
        "radius-of-curvature" => Method::RadiusOfCurvature,
        _ => {
            return Err(errors::argument(format!(
                "method '{text}': minimum-curvature, tangential, balanced-tangential, \
                 average-angle or radius-of-curvature"
            )));
        }
    })
}

/// A tie-in (md, inc, azi, tvd, north, east), angles in degrees.
pub fn tie_in(values: Option<Vec<f64>>) -> PyResult<Option<TieIn>> {
    match values.as_deref() {
        None => Ok(None),
        Some(&[md, inc, azi, tvd, north, east]) => Ok(Some(TieIn {
            md,
            inc: inc.to_radians(),
            azi: azi.to_radians(),
            tvd,
            north,
            east,
        })),
        Some(_) => Err(errors::argument(
            "tie_in is (md, inc, azi, tvd, north, east), angles in degrees",
        )),
    }
}

/// QC limits from the reference field and the given tolerances (degrees), the library's
/// defaults for the rest.
pub fn qc_limits(
    reference: &ReferenceField,
    tol_g: Option<f64>,
    tol_b: Option<f64>,
    tol_dip: Option<f64>,
) -> QcLimits {
    let d = QcLimits::default();
    reference.qc_limits(QcLimits {
        tol_gravity: tol_g.unwrap_or(d.tol_gravity),
        tol_b_total: tol_b.unwrap_or(d.tol_b_total),
        tol_dip: tol_dip.map_or(d.tol_dip, f64::to_radians),
        ..d
    })
}

/// The error model by name or path, evaluated in `reference`; `None` without one.
pub fn uncertainty(
    name: Option<&str>,
    reference: &ReferenceField,
    latitude: Option<f64>,
    sigma: Option<f64>,
) -> PyResult<Option<UncertaintySettings>> {
    let Some(name) = name else {
        return Ok(None);
    };
    if name.eq_ignore_ascii_case(OWN_MODEL) {
        return Err(errors::argument(
            "error_model='calibration' is the probe's own uncertainty, built from a log's stations and its calibration: give it to process_log",
        ));
    }
    let model = ErrorModel::find(name).map_err(errors::model)?;
    UncertaintySettings::new(model, reference, &options(latitude, sigma))
        .map(Some)
        .map_err(errors::setup)
}

/// The name of the probe's own terms (`process_log(error_model="calibration")`).
pub const OWN_MODEL: &str = "calibration";

/// The evaluation's options: latitude (degrees) and the ellipse's σ.
pub fn options(latitude: Option<f64>, sigma: Option<f64>) -> UncertaintyOptions {
    UncertaintyOptions {
        latitude_deg: latitude,
        ellipse_sigma: sigma.unwrap_or(UncertaintyOptions::default().ellipse_sigma),
        ..UncertaintyOptions::default()
    }
}
