//! The run's set-up, resolved once for every command and library caller: the reference
//! field (given values, or the World Magnetic Model at a site and date) with its range
//! checks, the north reference and QC limits made from it, the stand's field for a
//! calibration and the field an error model is evaluated in
//! (docs/model.md#north-references, docs/model.md#quality-control).

use boresight_solver::calibrate::Reference;
use boresight_solver::{NorthReference, QcLimits, SiteField, WmmError, wmm_field};
use boresight_types::Shortest;

/// A wellhead for the World Magnetic Model: degrees, metres above the WGS 84 ellipsoid,
/// and the survey date.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Site {
    /// Latitude, degrees north.
    pub latitude_deg: f64,
    /// Longitude, degrees east.
    pub longitude_deg: f64,
    /// Altitude above the ellipsoid, m.
    pub altitude_m: f64,
    /// Survey date (year, month, day).
    pub date: (i32, u8, u8),
}

/// The reference values a run is given, in the units people give them (g, nT, degrees);
/// any of them may be missing.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FieldValues {
    /// Gravity, g (1 g when not given).
    pub gravity_g: Option<f64>,
    /// Total magnetic field, nT.
    pub b_total_nt: Option<f64>,
    /// Magnetic dip, degrees, positive down.
    pub dip_deg: Option<f64>,
    /// Declination, degrees east (overrides WMM's).
    pub declination_deg: Option<f64>,
    /// Grid convergence, degrees.
    pub grid_convergence_deg: Option<f64>,
    /// A wellhead and date whose WMM field fills in what is not given.
    pub site: Option<Site>,
}

/// What is wrong with a run's set-up, naming the value at fault. The messages name the
/// value, not how a particular front end spells its option.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SetupError {
    /// A dip outside [−90°, 90°].
    #[error("reference dip {}°: a dip lies within [-90, 90] degrees", Shortest(*dip_deg))]
    DipOutOfRange {
        /// The dip given, degrees.
        dip_deg: f64,
    },
    /// A gravity or total field that is not a positive finite number.
    #[error("reference {what} {}: must be a positive, finite number", Shortest(*value))]
    NotPositive {
        /// Which value.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// The World Magnetic Model could not be evaluated at the site.
    #[error("the site's field: {0}")]
    Wmm(WmmError),
    /// A calibration needs the stand's total field and dip.
    #[error("a calibration needs the stand's {0}: give it, or a site and date")]
    StandNeeds(FieldValue),
    /// The error model's terms use the magnetic field, and none was given.
    #[error(
        "error model {model}: its terms use the magnetic field, and the run has no reference field (total field and dip, or a site and date)"
    )]
    ModelNeedsField {
        /// The model's id.
        model: String,
    },
    /// The error model's terms use the magnetic azimuth, and no declination was given.
    #[error(
        "error model {model}: its terms use the magnetic azimuth, and the run has no declination (0 if the survey is magnetic), nor a site and date"
    )]
    ModelNeedsDeclination {
        /// The model's id.
        model: String,
    },
}

/// A value of the reference field, for what a set-up lacks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FieldValue {
    /// The total magnetic field.
    BTotal,
    /// The magnetic dip.
    Dip,
}

impl std::fmt::Display for FieldValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            FieldValue::BTotal => "total field",
            FieldValue::Dip => "dip",
        })
    }
}

/// The reference field of a run, resolved once: what was given first, then WMM at the site.
/// Angles in radians, the field in nT, gravity in g.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceField {
    /// Gravity, g.
    pub gravity: f64,
    /// Total magnetic field, nT, when given or known from the site.
    pub b_total: Option<f64>,
    /// Magnetic dip, rad, when given or known from the site.
    pub dip: Option<f64>,
    /// The declination given, rad (a given value wins over WMM's).
    pub declination_given: Option<f64>,
    /// Grid convergence, rad (0 when not given).
    pub grid_convergence: f64,
    /// The site and its WMM field, when a site was given.
    pub site: Option<(Site, SiteField)>,
}

impl ReferenceField {
    /// Gravity when none is given, g.
    pub const DEFAULT_GRAVITY_G: f64 = 1.0;

    /// Checks the given values and evaluates WMM at the site, once.
    pub fn resolve(values: &FieldValues) -> Result<Self, SetupError> {
        let gravity = values.gravity_g.unwrap_or(Self::DEFAULT_GRAVITY_G);
        if !(gravity.is_finite() && gravity > 0.0) {
            return Err(SetupError::NotPositive {
                what: "gravity",
                value: gravity,
            });
        }
        if let Some(b) = values.b_total_nt
            && !(b.is_finite() && b > 0.0)
        {
            return Err(SetupError::NotPositive {
                what: "total field",
                value: b,
            });
        }
        let site = match values.site {
            Some(s) => {
                let field = wmm_field(s.latitude_deg, s.longitude_deg, s.altitude_m, s.date)
                    .map_err(SetupError::Wmm)?;
                Some((s, field))
            }
            None => None,
        };
        if let Some(dip) = values.dip_deg
            && !(-90.0..=90.0).contains(&dip)
        {
            return Err(SetupError::DipOutOfRange { dip_deg: dip });
        }
        let wmm = site.map(|(_, f)| f);
        Ok(Self {
            gravity,
            b_total: values.b_total_nt.or(wmm.map(|s| s.b_total)),
            dip: values.dip_deg.map(f64::to_radians).or(wmm.map(|s| s.dip)),
            declination_given: values.declination_deg.map(f64::to_radians),
            grid_convergence: values.grid_convergence_deg.unwrap_or(0.0).to_radians(),
            site,
        })
    }

    /// Nothing known but 1 g: what a caller that sets the solver's north itself starts from.
    pub const fn unknown() -> Self {
        Self {
            gravity: Self::DEFAULT_GRAVITY_G,
            b_total: None,
            dip: None,
            declination_given: None,
            grid_convergence: 0.0,
            site: None,
        }
    }

    /// The field in use in words, each value with where it came from (given, or the World
    /// Magnetic Model at the site on the date), for a run's summary.
    pub fn describe(&self) -> String {
        let wmm = |given: bool| if given { "given" } else { "WMM" };
        let mut parts = Vec::new();
        match (self.declination_given, self.site_field()) {
            (Some(d), _) => parts.push(format!("declination {:.2}° (given)", d.to_degrees())),
            (None, Some(f)) => parts.push(format!(
                "declination {:.2}° ±{:.2}° (WMM)",
                f.declination.to_degrees(),
                f.declination_uncertainty.to_degrees()
            )),
            (None, None) => parts.push("declination 0 (none given: azimuths magnetic)".into()),
        }
        let from_site = self.site_field();
        if let Some(dip) = self.dip {
            let given = from_site.is_none_or(|f| f.dip != dip);
            parts.push(format!("dip {:.2}° ({})", dip.to_degrees(), wmm(given)));
        }
        if let Some(b) = self.b_total {
            let given = from_site.is_none_or(|f| f.b_total != b);
            parts.push(format!("B_total {b:.0} nT ({})", wmm(given)));
        }
        if self.grid_convergence != 0.0 {
            parts.push(format!(
                "grid convergence {:.2}°",
                self.grid_convergence.to_degrees()
            ));
        }
        let mut text = parts.join(", ");
        if let Some((site, _)) = &self.site {
            let (y, m, d) = site.date;
            text.push_str(&format!(
                "; WMM2025 at {:.4}°, {:.4}°, {} m on {y:04}-{m:02}-{d:02}",
                site.latitude_deg,
                site.longitude_deg,
                boresight_types::Shortest(site.altitude_m)
            ));
        }
        text
    }

    /// The WMM field at the site, when one was given.
    pub fn site_field(&self) -> Option<&SiteField> {
        self.site.as_ref().map(|(_, f)| f)
    }

    /// The declination in use: given, else WMM's at the site, else 0 (a magnetic survey).
    pub fn declination(&self) -> f64 {
        self.declination_given
            .or(self.site_field().map(|s| s.declination))
            .unwrap_or(0.0)
    }

    /// Whether the declination is known (given, or from a site), rather than taken as 0.
    pub fn declination_known(&self) -> bool {
        self.declination_given.is_some() || self.site.is_some()
    }

    /// The north reference that turns magnetic azimuths into true or grid ones.
    pub fn north(&self) -> NorthReference {
        NorthReference::new(self.declination(), self.grid_convergence)
    }

    /// QC limits with these reference values and the given tolerances.
    pub fn qc_limits(&self, tolerances: QcLimits) -> QcLimits {
        QcLimits {
            gravity: self.gravity,
            b_total: self.b_total,
            dip: self.dip,
            ..tolerances
        }
    }

    /// The stand's field for a calibration: gravity, total field and dip, all needed.
    pub fn stand(&self) -> Result<Reference, SetupError> {
        let b_total = self
            .b_total
            .ok_or(SetupError::StandNeeds(FieldValue::BTotal))?;
        let dip = self.dip.ok_or(SetupError::StandNeeds(FieldValue::Dip))?;
        Ok(Reference {
            gravity: self.gravity,
            b_total,
            dip,
        })
    }

    /// The latitude of the site, rad.
    pub fn latitude(&self) -> Option<f64> {
        self.site.map(|(s, _)| s.latitude_deg.to_radians())
    }
}

/// How an error model is evaluated, besides the reference field: the options of
/// docs/guide/error-model.md.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UncertaintyOptions {
    /// Gravity in m/s² for the model (instead of the reference's, in g).
    pub gravity_mps2: Option<f64>,
    /// Latitude, degrees, for terms that use it (default: the site's).
    pub latitude_deg: Option<f64>,
    /// The slot allowance of a survey from the surface: `None` = the model's own rule.
    pub first_station_allowance: Option<bool>,
    /// Keep every source's share at every station.
    pub per_source: bool,
    /// The ellipse columns at this many σ.
    pub ellipse_sigma: f64,
    /// The Rev 0-2 sensor terms read the borehole's toolface (its own curvature) instead of
    /// the tool's measured one (docs/model.md#the-toolface-of-the-rev-0-2-terms).
    pub borehole_toolface: bool,
}

impl Default for UncertaintyOptions {
    /// The model's own rules, 1σ ellipses, no per-source shares.
    fn default() -> Self {
        Self {
            gravity_mps2: None,
            latitude_deg: None,
            first_station_allowance: None,
            per_source: false,
            ellipse_sigma: 1.0,
            borehole_toolface: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use boresight_types::STANDARD_GRAVITY;
    use boresight_uncertainty::ErrorModel;

    use super::*;
    use crate::UncertaintySettings;

    #[test]
    fn given_values_win_and_are_checked() {
        let values = FieldValues {
            b_total_nt: Some(50_000.0),
            dip_deg: Some(65.0),
            declination_deg: Some(3.5),
            ..FieldValues::default()
        };
        let r = ReferenceField::resolve(&values).expect("valid"); // ok: test
        assert_eq!(r.gravity, 1.0);
        assert_eq!(r.dip, Some(65f64.to_radians()));
        assert_eq!(r.north().declination, 3.5f64.to_radians());
        assert!(r.declination_known());
        let limits = r.qc_limits(QcLimits::default());
        assert_eq!(
            (limits.b_total, limits.tol_b_total),
            (Some(50_000.0), 300.0)
        );
        assert_eq!(
            r.stand().expect("complete"), // ok: test
            Reference {
                gravity: 1.0,
                b_total: 50_000.0,
                dip: 65f64.to_radians()
            }
        );
        for dip in [200.0, -90.5, f64::NAN] {
            let bad = FieldValues {
                dip_deg: Some(dip),
                ..values
            };
            assert!(matches!(
                ReferenceField::resolve(&bad),
                Err(SetupError::DipOutOfRange { .. })
            ));
        }
        let bad = FieldValues {
            b_total_nt: Some(-1.0),
            ..values
        };
        assert!(ReferenceField::resolve(&bad).is_err());
    }

    #[test]
    fn a_site_fills_in_what_is_not_given() {
        let site = Site {
            latitude_deg: 60.1,
            longitude_deg: 2.5,
            altitude_m: 0.0,
            date: (2026, 3, 1),
        };
        let values = FieldValues {
            dip_deg: Some(70.0),
            site: Some(site),
            ..FieldValues::default()
        };
        let r = ReferenceField::resolve(&values).expect("valid"); // ok: test
        let wmm = wmm_field(60.1, 2.5, 0.0, (2026, 3, 1)).expect("wmm"); // ok: test
        assert_eq!(r.b_total, Some(wmm.b_total));
        assert_eq!(r.dip, Some(70f64.to_radians()));
        assert_eq!(r.declination(), wmm.declination);
        assert_eq!(r.latitude(), Some(60.1f64.to_radians()));
        let none = ReferenceField::resolve(&FieldValues::default()).expect("valid"); // ok: test
        assert_eq!(none.declination(), 0.0);
        assert!(!none.declination_known());
        assert_eq!(
            none.stand(),
            Err(SetupError::StandNeeds(FieldValue::BTotal))
        );
    }

    #[test]
    fn an_error_model_is_refused_without_what_its_terms_use() {
        let model = ErrorModel::find("A001Mc").expect("bundled"); // ok: test
        let bare = ReferenceField::resolve(&FieldValues::default()).expect("valid"); // ok: test
        let e = UncertaintySettings::new(model.clone(), &bare, &UncertaintyOptions::default());
        assert!(
            matches!(e, Err(SetupError::ModelNeedsField { .. })),
            "{e:?}"
        );
        let field = ReferenceField::resolve(&FieldValues {
            b_total_nt: Some(50_000.0),
            dip_deg: Some(72.0),
            ..FieldValues::default()
        })
        .expect("valid"); // ok: test
        let e = UncertaintySettings::new(model.clone(), &field, &UncertaintyOptions::default());
        assert!(
            matches!(e, Err(SetupError::ModelNeedsDeclination { .. })),
            "{e:?}"
        );
        let full = ReferenceField {
            declination_given: Some(-0.07),
            ..field
        };
        let s = UncertaintySettings::new(model, &full, &UncertaintyOptions::default())
            .expect("complete"); // ok: test
        assert_eq!(s.field.gravity, STANDARD_GRAVITY);
        assert_eq!(s.field.b_total, 50_000.0);
        assert_eq!(s.field.declination, -0.07);
    }
}
