//! Options shared by several commands, and their conversion to the libraries' types
//! (degrees to radians happen here, at the edge).

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use boresight_pipeline::{
    ErrorModel, Field, RunVar, StationConfig, StationMode, UncertaintySettings, Units,
};
use boresight_solver::{NorthReference, ProbeModel, QcLimits, SiteField, SolveModel, wmm_field};
use boresight_survey::{Method, TieIn};
use clap::ValueEnum;

/// Depth and position unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum UnitsArg {
    #[default]
    M,
    Ft,
}

impl From<UnitsArg> for Units {
    fn from(u: UnitsArg) -> Units {
        match u {
            UnitsArg::M => Units::M,
            UnitsArg::Ft => Units::Ft,
        }
    }
}

/// The misalignment solve (domain.md §3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum ModelArg {
    #[default]
    Exact,
    #[value(name = "paper-eq10")]
    PaperEq10,
}

impl From<ModelArg> for SolveModel {
    fn from(m: ModelArg) -> Self {
        match m {
            ModelArg::Exact => SolveModel::Exact,
            ModelArg::PaperEq10 => SolveModel::PaperEq10,
        }
    }
}

/// Accelerometer unit of a raw log.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum AccelUnit {
    /// g, gravity convention.
    #[default]
    G,
    /// m/s², gravity convention (divided by 9.80665).
    Mps2,
}

impl AccelUnit {
    pub fn to_g(self) -> f64 {
        match self {
            AccelUnit::G => 1.0,
            AccelUnit::Mps2 => 1.0 / 9.80665,
        }
    }
}

#[derive(Debug, Clone, clap::Args)]
pub struct SensorArgs {
    /// The probe's sensor model (TOML); absent = an ideal orthogonal probe.
    #[arg(long, value_name = "PROBE.toml")]
    pub calibration: Option<PathBuf>,
    /// Misalignment solve: exact (S⁻¹) or the paper's eq. 10 as printed, for comparison.
    #[arg(long, value_enum, default_value_t = ModelArg::Exact)]
    pub model: ModelArg,
    /// Unit of the accelerometer readings.
    #[arg(long, value_enum, default_value_t = AccelUnit::G)]
    pub accel_unit: AccelUnit,
}

impl SensorArgs {
    /// The settings of a solve, for an output file's metadata.
    pub fn metadata(&self, solver: &boresight_solver::Solver) -> Vec<(String, String)> {
        boresight_formats::render::solver_metadata(solver, self.calibration.as_deref())
    }

    pub fn probe(&self) -> Result<ProbeModel> {
        match &self.calibration {
            Some(path) => Ok(ProbeModel::load(path)?),
            None => Ok(ProbeModel::ideal()),
        }
    }
}

/// A site for the World Magnetic Model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Site {
    pub latitude: f64,
    pub longitude: f64,
    pub altitude_m: f64,
}

fn parse_site(text: &str) -> Result<Site, String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let number = |s: &str| {
        s.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("'{s}' is not a number"))
    };
    match parts.as_slice() {
        [lat, lon] => Ok(Site {
            latitude: number(lat)?,
            longitude: number(lon)?,
            altitude_m: 0.0,
        }),
        [lat, lon, alt] => Ok(Site {
            latitude: number(lat)?,
            longitude: number(lon)?,
            altitude_m: number(alt)?,
        }),
        _ => Err("expected LAT,LON or LAT,LON,ALT_M (degrees, metres)".to_string()),
    }
}

fn parse_date(text: &str) -> Result<(i32, u8, u8), String> {
    let bad = || format!("'{text}' is not a date of the form YYYY-MM-DD");
    let mut it = text.trim().splitn(3, '-');
    let year = it.next().and_then(|s| s.parse().ok()).ok_or_else(bad)?;
    let month = it.next().and_then(|s| s.parse().ok()).ok_or_else(bad)?;
    let day = it.next().and_then(|s| s.parse().ok()).ok_or_else(bad)?;
    Ok((year, month, day))
}

/// A finite number (clap's f64 parser accepts NaN and inf).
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

#[derive(Debug, Clone, clap::Args)]
pub struct NorthArgs {
    /// Magnetic declination in degrees, east positive (overrides the WMM value).
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true)]
    pub declination: Option<f64>,
    /// Wellhead for the World Magnetic Model: declination, dip and B_total.
    #[arg(long, value_name = "LAT,LON[,ALT_M]", value_parser = parse_site, requires = "date", allow_hyphen_values = true)]
    pub site: Option<Site>,
    /// Survey date for the World Magnetic Model.
    #[arg(long, value_name = "YYYY-MM-DD", value_parser = parse_date, requires = "site")]
    pub date: Option<(i32, u8, u8)>,
    /// Grid convergence in degrees: azimuths become grid (grid = true − convergence).
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true)]
    pub grid_convergence: Option<f64>,
}

impl NorthArgs {
    /// The WMM field at the site, when a site was given.
    pub fn site_field(&self) -> Result<Option<SiteField>> {
        match (self.site, self.date) {
            (Some(s), Some(date)) => wmm_field(s.latitude, s.longitude, s.altitude_m, date)
                .map(Some)
                .context("--site/--date"),
            _ => Ok(None),
        }
    }

    pub fn north(&self, site: Option<&SiteField>) -> NorthReference {
        let declination = match (self.declination, site) {
            (Some(d), _) => d.to_radians(),
            (None, Some(s)) => s.declination,
            (None, None) => 0.0,
        };
        NorthReference::new(
            declination,
            self.grid_convergence.unwrap_or(0.0).to_radians(),
        )
    }
}

#[derive(Debug, Clone, clap::Args)]
pub struct QcArgs {
    /// Reference gravity in g.
    #[arg(long, value_name = "G", value_parser = positive, default_value = "1.0")]
    pub ref_gravity: f64,
    /// Reference total field in nT (default: WMM at --site, else not checked).
    #[arg(long, value_name = "NT", value_parser = positive)]
    pub ref_b_total: Option<f64>,
    /// Reference dip in degrees (default: WMM at --site, else not checked).
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true)]
    pub ref_dip: Option<f64>,
    /// Gravity tolerance in g.
    #[arg(long, value_name = "G", value_parser = positive, default_value = "0.003")]
    pub tol_g: f64,
    /// Total-field tolerance in nT.
    #[arg(long, value_name = "NT", value_parser = positive, default_value = "300")]
    pub tol_b: f64,
    /// Dip tolerance in degrees.
    #[arg(long, value_name = "DEG", value_parser = positive, default_value = "0.25")]
    pub tol_dip: f64,
    /// Below this inclination (degrees) azimuth and toolface are flagged LOWINC.
    #[arg(long, value_name = "DEG", value_parser = finite, default_value = "0.5")]
    pub low_inc: f64,
    /// Within this angle (degrees) of horizontal magnetic east-west a station is flagged EW
    /// (weak geometry; left out of --msa's fit).
    #[arg(long, value_name = "DEG", value_parser = positive, default_value = "15")]
    pub ew_angle: f64,
    /// Exit with status 3 when any station is flagged.
    #[arg(long)]
    pub strict: bool,
}

impl QcArgs {
    pub fn limits(&self, site: Option<&SiteField>) -> Result<QcLimits> {
        if let Some(dip) = self.ref_dip
            && !(-90.0..=90.0).contains(&dip)
        {
            bail!("--ref-dip {dip}: a dip lies within [-90, 90] degrees");
        }
        Ok(QcLimits {
            gravity: self.ref_gravity,
            b_total: self.ref_b_total.or(site.map(|s| s.b_total)),
            dip: self.ref_dip.map(f64::to_radians).or(site.map(|s| s.dip)),
            tol_gravity: self.tol_g,
            tol_b_total: self.tol_b,
            tol_dip: self.tol_dip.to_radians(),
            low_inclination: self.low_inc.to_radians(),
            east_west: self.ew_angle.to_radians(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sites_and_dates_parse() {
        assert_eq!(
            parse_site("60.5,-3.25"),
            Ok(Site {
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
    }
}

/// How a log is read (channel choice, damaged chunks).
#[derive(Debug, Clone, clap::Args)]
pub struct LogArgs {
    /// Accelerometer topic (default: by schema sensor_msgs/msg/Imu, else /probe/accel).
    #[arg(long, value_name = "TOPIC")]
    pub accel_topic: Option<String>,
    /// Fluxgate topic (default: sensor_msgs/msg/MagneticField, else /probe/mag).
    #[arg(long, value_name = "TOPIC")]
    pub mag_topic: Option<String>,
    /// Depth topic (default: /depth with std_msgs/msg/Float64, else /probe/depth).
    #[arg(long, value_name = "TOPIC")]
    pub depth_topic: Option<String>,
    /// Temperature topic (default: sensor_msgs/msg/Temperature, else /probe/temperature).
    #[arg(long, value_name = "TOPIC")]
    pub temp_topic: Option<String>,
    /// Go on past an MCAP chunk with a bad CRC or compression, with a warning.
    #[arg(long)]
    pub skip_corrupt: bool,
}

impl LogArgs {
    pub fn options(&self, accel: AccelUnit) -> boresight_pipeline::ReadOptions {
        boresight_pipeline::ReadOptions {
            accel_topic: self.accel_topic.clone(),
            mag_topic: self.mag_topic.clone(),
            depth_topic: self.depth_topic.clone(),
            temp_topic: self.temp_topic.clone(),
            accel_to_g: accel.to_g(),
            skip_corrupt: self.skip_corrupt,
            ..boresight_pipeline::ReadOptions::default()
        }
    }
}

fn parse_station_mode(text: &str) -> Result<StationMode, String> {
    match text.trim() {
        "stops" => Ok(StationMode::Stops),
        t => match t.strip_prefix("every:").map(positive) {
            Some(Ok(m)) => Ok(StationMode::Every(m)),
            Some(Err(e)) => Err(e),
            None => Err("expected 'stops' or 'every:M' (M metres of depth)".into()),
        },
    }
}

/// Station detection (domain.md §7).
#[derive(Debug, Clone, clap::Args)]
pub struct DetectArgs {
    /// stops (where the tool stood still) or every:M (one per M m of depth while moving).
    #[arg(long, value_name = "stops|every:M", value_parser = parse_station_mode, default_value = "stops")]
    pub stations: StationMode,
    /// Shortest still kept, seconds (after trimming).
    #[arg(long, value_name = "S", value_parser = positive, default_value = "3")]
    pub min_still: f64,
    /// Seconds trimmed at each end of a still.
    #[arg(long, value_name = "S", value_parser = finite, default_value = "0.5")]
    pub trim: f64,
    /// Largest depth change within a still, m.
    #[arg(long, value_name = "M", value_parser = positive, default_value = "0.05")]
    pub still_depth: f64,
    /// Largest accelerometer change within a still, g.
    #[arg(long, value_name = "G", value_parser = positive, default_value = "0.02")]
    pub still_accel: f64,
    /// Largest fluxgate change within a still, nT.
    #[arg(long, value_name = "NT", value_parser = positive, default_value = "300")]
    pub still_mag: f64,
    /// Scatter above which a station is flagged NOISY: accelerometer, g (1σ, worst axis).
    #[arg(long, value_name = "G", value_parser = positive, default_value = "0.003")]
    pub noisy_g: f64,
    /// Scatter above which a station is flagged NOISY: fluxgates, nT.
    #[arg(long, value_name = "NT", value_parser = positive, default_value = "60")]
    pub noisy_nt: f64,
}

impl DetectArgs {
    pub fn config(&self) -> StationConfig {
        StationConfig {
            min_duration_ns: (self.min_still * 1e9) as i64,
            trim_ns: (self.trim.max(0.0) * 1e9) as i64,
            depth_tolerance: self.still_depth,
            accel_tolerance: self.still_accel,
            mag_tolerance: self.still_mag,
            noisy_accel: self.noisy_g,
            noisy_mag: self.noisy_nt,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum MethodArg {
    #[default]
    MinimumCurvature,
    Tangential,
    BalancedTangential,
    AverageAngle,
    RadiusOfCurvature,
}

impl From<MethodArg> for Method {
    fn from(m: MethodArg) -> Self {
        match m {
            MethodArg::MinimumCurvature => Method::MinimumCurvature,
            MethodArg::Tangential => Method::Tangential,
            MethodArg::BalancedTangential => Method::BalancedTangential,
            MethodArg::AverageAngle => Method::AverageAngle,
            MethodArg::RadiusOfCurvature => Method::RadiusOfCurvature,
        }
    }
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

/// The options of the trajectory that `trajectory` and `process` share.
#[derive(Debug, Clone, clap::Args)]
pub struct SurveyArgs {
    /// The known point the survey starts from (MD in --units, angles in degrees); inserted
    /// as the first row when its MD is above the first station.
    #[arg(long, value_name = "MD,INC,AZI,TVD,NORTH,EAST", value_parser = parse_tie_in, allow_hyphen_values = true)]
    pub tie_in: Option<TieIn>,
    /// Vertical-section azimuth in degrees (default: the closure azimuth at TD).
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true)]
    pub vs_azimuth: Option<f64>,
    /// Depth and position unit; DLS per 30 m or per 100 ft.
    #[arg(long, value_enum, default_value_t = UnitsArg::M)]
    pub units: UnitsArg,
    /// How the path between stations is modelled.
    #[arg(long, value_enum, default_value_t = MethodArg::MinimumCurvature)]
    pub method: MethodArg,
}

/// The reference field for `trajectory`'s error model (`process` has it from its QC
/// options).
#[derive(Debug, Clone, clap::Args)]
pub struct FieldArgs {
    /// Reference gravity in g, for the error model.
    #[arg(long, value_name = "G", value_parser = positive, default_value = "1.0")]
    pub ref_gravity: f64,
    /// Reference total field in nT, for the error model (default: WMM at --site).
    #[arg(long, value_name = "NT", value_parser = positive)]
    pub ref_b_total: Option<f64>,
    /// Reference dip in degrees, for the error model (default: WMM at --site).
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true)]
    pub ref_dip: Option<f64>,
}

/// Position uncertainty by an ISCWSA error model (interface.md, "Position uncertainty").
#[derive(Debug, Clone, clap::Args)]
pub struct ErrorModelArgs {
    /// ISCWSA error model: a bundled OWSG tool code by id or short name (A001Mc, MWD+SRGM,
    /// ...), iscwsa-mwd-rev4, or a model file in the ISCWSA JSON format. Adds the
    /// covariance columns nn..la, sigma_h/l/a and the horizontal ellipse.
    #[arg(long, value_name = "NAME|FILE.json")]
    pub error_model: Option<String>,
    /// The ellipse columns at K σ.
    #[arg(long, value_name = "K", value_parser = positive, default_value = "1")]
    pub sigma: f64,
    /// Also write every error source's covariance at every station (md, source, nn..ev;
    /// format from the extension).
    #[arg(long, value_name = "FILE", requires = "error_model")]
    pub error_sources: Option<PathBuf>,
    /// Gravity in m/s² for the error model (instead of --ref-gravity in g).
    #[arg(long, value_name = "MPS2", value_parser = positive)]
    pub gravity_mps2: Option<f64>,
    /// Latitude in degrees, for terms that use it (default: --site's).
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true)]
    pub latitude: Option<f64>,
    /// The slot allowance of a survey from the surface (the first station's attitude error
    /// over the whole first leg): auto = the model's rule (ISCWSA Rev 5 and later); on for
    /// the ISCWSA clearance standard set's Rev 4 listings.
    #[arg(long, value_enum, default_value_t = AllowanceArg::Auto)]
    pub first_station_allowance: AllowanceArg,
}

/// `--first-station-allowance`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum AllowanceArg {
    #[default]
    Auto,
    On,
    Off,
}

impl ErrorModelArgs {
    /// The model and its field, when one was asked for: refused, naming what is missing,
    /// when the model's formulas need a reference the options do not give.
    pub fn settings(
        &self,
        north: &NorthArgs,
        site: Option<&SiteField>,
        b_total: Option<f64>,
        dip_deg: Option<f64>,
        gravity_g: f64,
    ) -> Result<Option<UncertaintySettings>> {
        let Some(name) = &self.error_model else {
            return Ok(None);
        };
        let model = ErrorModel::find(name)?;
        let uses = model.run_vars();
        let b_total = b_total.or(site.map(|s| s.b_total));
        let dip = dip_deg.map(f64::to_radians).or(site.map(|s| s.dip));
        let needs_field = uses.contains(&RunVar::BField) || uses.contains(&RunVar::Dip);
        let (b_total, dip) = match (b_total, dip) {
            (Some(b), Some(d)) => (b, d),
            _ if needs_field => bail!(
                "--error-model {name}: the model's terms use the magnetic field; give \
                 --ref-b-total and --ref-dip, or --site and --date"
            ),
            _ => (0.0, 0.0),
        };
        if model.uses_magnetic_azimuth() && north.declination.is_none() && site.is_none() {
            bail!(
                "--error-model {name}: the model's terms use the magnetic azimuth; give \
                 --declination (0 if the survey is magnetic), or --site and --date"
            );
        }
        let reference = north.north(site);
        let latitude = self
            .latitude
            .or(north.site.map(|s| s.latitude))
            .map(f64::to_radians);
        let field = Field {
            gravity: self
                .gravity_mps2
                .unwrap_or(gravity_g * boresight_pipeline::STANDARD_GRAVITY),
            b_total,
            dip,
            declination: reference.declination,
            convergence: reference.grid_convergence,
            latitude,
            first_station_allowance: match self.first_station_allowance {
                AllowanceArg::Auto => None,
                AllowanceArg::On => Some(true),
                AllowanceArg::Off => Some(false),
            },
            ..Field::default()
        };
        Ok(Some(UncertaintySettings {
            model,
            field,
            per_source: self.error_sources.is_some(),
        }))
    }
}

/// The file stem of a log, for names made from it.
pub fn stem(path: &std::path::Path) -> String {
    path.file_stem()
        .map_or_else(|| "log".into(), |s| s.to_string_lossy().to_string())
}
