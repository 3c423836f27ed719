//! Options shared by several commands, and their conversion to the pipeline's set-up
//! (degrees to radians happen here, at the edge). Every default is the library's own
//! (`QcLimits::DEFAULT_*`, `StationConfig::DEFAULT_*`, ...), never a copy.

mod parse;

use std::path::PathBuf;

use anyhow::{Result, anyhow, bail};
use boresight_formats::{HeaderField, TextOptions};
use boresight_pipeline::{
    ClearanceSettings, ErrorModel, FieldValue, FieldValues, LoadOptions, ReadOptions,
    ReferenceField, SetupError, StationConfig, StationMode, UncertaintyOptions,
    UncertaintySettings, Units, XCL_TORTUOSITY_DEG_PER_100FT, load_probe,
};
use boresight_solver::{ProbeModel, QcLimits, SolveModel};
use boresight_survey::{Method, TieIn};
use clap::ValueEnum;

use parse::{SiteArg, parse_date, parse_site, parse_station_mode, parse_tie_in};
pub use parse::{finite, non_negative, parse_alarm_rule, positive};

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

/// The misalignment solve (docs/model.md#tilted-fluxgates).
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
            AccelUnit::Mps2 => 1.0 / boresight_pipeline::STANDARD_GRAVITY,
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
    pub fn probe(&self) -> Result<ProbeModel> {
        match &self.calibration {
            Some(path) => Ok(load_probe(path)?),
            None => Ok(ProbeModel::ideal()),
        }
    }
}

#[derive(Debug, Clone, clap::Args)]
pub struct NorthArgs {
    /// Magnetic declination in degrees, east positive (overrides the WMM value).
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true)]
    pub declination: Option<f64>,
    /// Wellhead for the World Magnetic Model: declination, dip and B_total.
    #[arg(long, value_name = "LAT,LON[,ALT_M]", value_parser = parse_site, requires = "date", allow_hyphen_values = true)]
    pub site: Option<SiteArg>,
    /// Survey date for the World Magnetic Model.
    #[arg(long, value_name = "YYYY-MM-DD", value_parser = parse_date, requires = "site")]
    pub date: Option<(i32, u8, u8)>,
    /// Grid convergence in degrees: azimuths become grid (grid = true − convergence).
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true)]
    pub grid_convergence: Option<f64>,
}

impl NorthArgs {
    /// The run's reference field from these options and the given field values, resolved
    /// once (WMM at the site); errors say which option to change.
    pub fn reference(
        &self,
        gravity_g: f64,
        b_total_nt: Option<f64>,
        dip_deg: Option<f64>,
    ) -> Result<ReferenceField> {
        let values = FieldValues {
            gravity_g: Some(gravity_g),
            b_total_nt,
            dip_deg,
            declination_deg: self.declination,
            grid_convergence_deg: self.grid_convergence,
            site: match (self.site, self.date) {
                (Some(s), Some(date)) => Some(s.on(date)),
                _ => None,
            },
        };
        ReferenceField::resolve(&values).map_err(|e| setup_error(e, None))
    }
}

/// A set-up error in the words of this command line: the option that fixes it.
/// `error_model` is the model as the user named it.
pub fn setup_error(e: SetupError, error_model: Option<&str>) -> anyhow::Error {
    let model = error_model.unwrap_or("?");
    match e {
        SetupError::DipOutOfRange { dip_deg } => {
            anyhow!(
                "--ref-dip {}: a dip lies within [-90, 90] degrees",
                boresight_types::Shortest(dip_deg)
            )
        }
        SetupError::Wmm(e) => anyhow!("--site/--date: {e}"),
        SetupError::StandNeeds(FieldValue::BTotal) => anyhow!(
            "calibrate needs the stand's field: --ref-b-total and --ref-dip, or --site and --date"
        ),
        SetupError::StandNeeds(FieldValue::Dip) => {
            anyhow!("calibrate needs the stand's dip: --ref-dip, or --site and --date")
        }
        SetupError::ModelNeedsField { .. } => anyhow!(
            "--error-model {model}: the model's terms use the magnetic field; give \
             --ref-b-total and --ref-dip, or --site and --date"
        ),
        SetupError::ModelNeedsDeclination { .. } => anyhow!(
            "--error-model {model}: the model's terms use the magnetic azimuth; give \
             --declination (0 if the survey is magnetic), or --site and --date"
        ),
        e @ SetupError::NotPositive { .. } => anyhow!("{e}"),
    }
}

#[derive(Debug, Clone, clap::Args)]
pub struct QcArgs {
    #[command(flatten)]
    pub field: FieldArgs,
    /// Gravity tolerance in g.
    #[arg(long, value_name = "G", value_parser = positive, default_value_t = QcLimits::DEFAULT_TOL_GRAVITY_G)]
    pub tol_g: f64,
    /// Total-field tolerance in nT.
    #[arg(long, value_name = "NT", value_parser = positive, default_value_t = QcLimits::DEFAULT_TOL_B_TOTAL_NT)]
    pub tol_b: f64,
    /// Dip tolerance in degrees.
    #[arg(long, value_name = "DEG", value_parser = positive, default_value_t = QcLimits::DEFAULT_TOL_DIP_DEG)]
    pub tol_dip: f64,
    /// Below this inclination (degrees) azimuth and toolface are flagged LOWINC.
    #[arg(long, value_name = "DEG", value_parser = finite, default_value_t = QcLimits::DEFAULT_LOW_INC_DEG)]
    pub low_inc: f64,
    /// Within this angle (degrees) of horizontal magnetic east-west a station is flagged EW
    /// (weak geometry; left out of --msa's fit).
    #[arg(long, value_name = "DEG", value_parser = positive, default_value_t = QcLimits::DEFAULT_EAST_WEST_DEG)]
    pub ew_angle: f64,
    /// Exit with status 3 when any station is flagged.
    #[arg(long)]
    pub strict: bool,
}

impl QcArgs {
    /// The reference field of a run that is quality-controlled.
    pub fn reference(&self, north: &NorthArgs) -> Result<ReferenceField> {
        self.field.reference(north)
    }

    /// The QC limits: the reference's values, these tolerances.
    pub fn limits(&self, reference: &ReferenceField) -> QcLimits {
        reference.qc_limits(QcLimits {
            tol_gravity: self.tol_g,
            tol_b_total: self.tol_b,
            tol_dip: self.tol_dip.to_radians(),
            low_inclination: self.low_inc.to_radians(),
            east_west: self.ew_angle.to_radians(),
            ..QcLimits::default()
        })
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
    pub fn options(&self, accel: AccelUnit) -> ReadOptions {
        ReadOptions {
            accel_topic: self.accel_topic.clone(),
            mag_topic: self.mag_topic.clone(),
            depth_topic: self.depth_topic.clone(),
            temp_topic: self.temp_topic.clone(),
            accel_to_g: accel.to_g(),
            skip_corrupt: self.skip_corrupt,
            ..ReadOptions::default()
        }
    }
}

/// Station detection (docs/model.md#stations).
#[derive(Debug, Clone, clap::Args)]
pub struct DetectArgs {
    /// stops (where the tool stood still) or every:M (one per M m of depth while moving).
    #[arg(long, value_name = "stops|every:M", value_parser = parse_station_mode, default_value = "stops")]
    pub stations: StationMode,
    /// Shortest still kept, seconds (after trimming).
    #[arg(long, value_name = "S", value_parser = positive, default_value_t = StationConfig::DEFAULT_MIN_STILL_S)]
    pub min_still: f64,
    /// Seconds trimmed at each end of a still.
    #[arg(long, value_name = "S", value_parser = finite, default_value_t = StationConfig::DEFAULT_TRIM_S)]
    pub trim: f64,
    /// Largest depth change within a still, m.
    #[arg(long, value_name = "M", value_parser = positive, default_value_t = StationConfig::DEFAULT_DEPTH_TOLERANCE_M)]
    pub still_depth: f64,
    /// Largest accelerometer change within a still, g.
    #[arg(long, value_name = "G", value_parser = positive, default_value_t = StationConfig::DEFAULT_ACCEL_TOLERANCE_G)]
    pub still_accel: f64,
    /// Largest fluxgate change within a still, nT.
    #[arg(long, value_name = "NT", value_parser = positive, default_value_t = StationConfig::DEFAULT_MAG_TOLERANCE_NT)]
    pub still_mag: f64,
    /// Scatter above which a station is flagged NOISY: accelerometer, g (1σ, worst axis).
    #[arg(long, value_name = "G", value_parser = positive, default_value_t = StationConfig::DEFAULT_NOISY_ACCEL_G)]
    pub noisy_g: f64,
    /// Scatter above which a station is flagged NOISY: fluxgates, nT.
    #[arg(long, value_name = "NT", value_parser = positive, default_value_t = StationConfig::DEFAULT_NOISY_MAG_NT)]
    pub noisy_nt: f64,
}

impl DetectArgs {
    pub fn config(&self) -> StationConfig {
        StationConfig::with_seconds(
            self.min_still,
            self.trim,
            self.still_depth,
            self.still_accel,
            self.still_mag,
            self.noisy_g,
            self.noisy_nt,
        )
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

/// The reference field: what QC checks against, what a stand is calibrated in, what an
/// error model is evaluated in.
#[derive(Debug, Clone, clap::Args)]
pub struct FieldArgs {
    /// Reference gravity in g.
    #[arg(long, value_name = "G", value_parser = positive, default_value_t = ReferenceField::DEFAULT_GRAVITY_G)]
    pub ref_gravity: f64,
    /// Reference total field in nT (default: WMM at --site).
    #[arg(long, value_name = "NT", value_parser = positive)]
    pub ref_b_total: Option<f64>,
    /// Reference dip in degrees (default: WMM at --site).
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true)]
    pub ref_dip: Option<f64>,
}

impl FieldArgs {
    /// The run's reference field, resolved once (WMM at the site).
    pub fn reference(&self, north: &NorthArgs) -> Result<ReferenceField> {
        north.reference(self.ref_gravity, self.ref_b_total, self.ref_dip)
    }

    /// The run's reference field, the survey file's header (`header`, of the file
    /// `source`) giving what neither an option nor a site does, each value so taken said on
    /// stderr; and the latitude (given, else the header's), for the error model.
    pub fn reference_with_header(
        &self,
        north: &NorthArgs,
        latitude_given: Option<f64>,
        header: &HeaderField,
        source: &str,
    ) -> Result<(ReferenceField, Option<f64>)> {
        let from_site = north.site.is_some();
        let mut said = Vec::new();
        let mut offer =
            |given: Option<f64>, header: Option<f64>, what: &str, item: &str| match (given, header)
            {
                (None, Some(v)) if !from_site => {
                    said.push(format!("{what} {v} from its header ({item})"));
                    Some(v)
                }
                (given, _) => given,
            };
        let b_total = offer(
            self.ref_b_total,
            header.b_total_nt,
            "total field (nT)",
            "MFLD",
        );
        let dip = offer(self.ref_dip, header.dip_deg, "dip (°)", "MDIP");
        let mut north = north.clone();
        north.declination = offer(
            north.declination,
            header.declination_deg,
            "declination (°)",
            "MDEC",
        );
        north.grid_convergence = offer(
            north.grid_convergence,
            header.grid_convergence_deg,
            "grid convergence (°)",
            "GRDC",
        );
        let latitude = offer(latitude_given, header.latitude_deg, "latitude (°)", "LATI");
        for s in &said {
            eprintln!("{source}: {s}, as no option gives it");
        }
        Ok((north.reference(self.ref_gravity, b_total, dip)?, latitude))
    }
}

/// Position uncertainty by an ISCWSA error model (docs/guide/error-model.md).
#[derive(Debug, Clone, clap::Args)]
pub struct ErrorModelArgs {
    /// ISCWSA error model: a bundled OWSG tool code by id or short name (A001Mc, MWD+SRGM,
    /// ...), iscwsa-mwd-rev4, or a model file in the ISCWSA JSON format; for process also
    /// `calibration`, the probe's own terms (its calibration's covariance and its stations'
    /// noise). Adds the covariance columns nn..la, sigma_h/l/a and the horizontal ellipse.
    #[arg(long, value_name = "NAME|FILE.json")]
    pub error_model: Option<String>,
    /// The ellipse columns at K σ.
    #[arg(long, value_name = "K", value_parser = positive, default_value_t = UncertaintyOptions::default().ellipse_sigma)]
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
    /// Use a model or library file whose content does not match its declared hash_value
    /// (edited by hand); the outputs' metadata records it.
    #[arg(long, requires = "error_model")]
    pub accept_modified_model: bool,
    /// The tortuosity of the survey-interval terms XCLA and XCLH, in °/100 ft, for a model
    /// that uses them without giving it (the inclination-only A027Ub and A028Ub); a note
    /// and the outputs' metadata say it was taken. The default is the value of every
    /// published model that gives one.
    #[arg(long, value_name = "DEG/100FT", value_parser = non_negative,
          default_value_t = XCL_TORTUOSITY_DEG_PER_100FT)]
    pub xcl_tortuosity: f64,
    /// The toolface the Rev 0-2 sensor terms (the ISCWSA MWD Rev0-Rev2 models) read:
    /// measured = each station's own, as process solves it (a station list has none, and
    /// such a model is refused on it); borehole = the toolface of the hole's own curvature
    /// at each station, as SPE 67616 Table 3 takes it.
    #[arg(long, value_enum, default_value_t = ToolfaceArg::Measured)]
    pub toolface: ToolfaceArg,
}

/// `--toolface`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum ToolfaceArg {
    #[default]
    Measured,
    Borehole,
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
    /// The name of the probe's own terms (docs/guide/own-uncertainty.md): `process` builds
    /// them from a log's stations.
    pub const OWN: &'static str = "calibration";

    /// Whether the model named is the probe's own.
    pub fn is_own(&self) -> bool {
        self.error_model
            .as_deref()
            .is_some_and(|n| n.eq_ignore_ascii_case(Self::OWN))
    }

    /// The model and its field, when one was asked for; refused, naming the options that
    /// would give it, when the model's formulas need a reference the run does not have.
    pub fn settings(&self, reference: &ReferenceField) -> Result<Option<UncertaintySettings>> {
        let Some(name) = &self.error_model else {
            return Ok(None);
        };
        if self.is_own() {
            bail!(
                "--error-model calibration is the probe's own uncertainty, built from a log's stations and its calibration: use it with process"
            );
        }
        let options =
            LoadOptions::with_xcl_tortuosity(self.accept_modified_model, self.xcl_tortuosity);
        let model = ErrorModel::find_with_options(name, &options)?;
        for a in &model.assumed {
            eprintln!(
                "error model {}: {} not given by the model, {} {} taken (--xcl-tortuosity)",
                model.id, a.name, a.value, a.unit
            );
        }
        UncertaintySettings::new(model, reference, &self.options())
            .map(Some)
            .map_err(|e| setup_error(e, Some(name)))
    }

    /// The evaluation's options.
    pub fn options(&self) -> UncertaintyOptions {
        UncertaintyOptions {
            gravity_mps2: self.gravity_mps2,
            latitude_deg: self.latitude,
            first_station_allowance: match self.first_station_allowance {
                AllowanceArg::Auto => None,
                AllowanceArg::On => Some(true),
                AllowanceArg::Off => Some(false),
            },
            per_source: self.error_sources.is_some(),
            ellipse_sigma: self.sigma,
            borehole_toolface: self.toolface == ToolfaceArg::Borehole,
        }
    }
}

/// The separation factor's terms (docs/guide/clearance.md): `clearance` and `scan`.
#[derive(Debug, Clone, clap::Args)]
pub struct SeparationArgs {
    /// Hole diameter of the reference well, inches.
    #[arg(long, value_name = "IN", value_parser = non_negative, default_value_t = ClearanceSettings::default().ref_hole_in)]
    pub ref_hole: f64,
    /// Hole diameter of the offset wells, inches.
    #[arg(long, value_name = "IN", value_parser = non_negative, default_value_t = ClearanceSettings::default().offset_hole_in)]
    pub offset_hole: f64,
    /// The separation factor's scaling factor k.
    #[arg(long, value_name = "K", value_parser = positive, default_value_t = ClearanceSettings::default().k)]
    pub k: f64,
    /// Project-ahead uncertainty σ_pa, m.
    #[arg(long, value_name = "M", value_parser = non_negative, default_value_t = ClearanceSettings::default().sigma_pa_m)]
    pub sigma_pa: f64,
    /// Surface margin S_m, m.
    #[arg(long, value_name = "M", value_parser = non_negative, default_value_t = ClearanceSettings::default().surface_margin_m)]
    pub surface_margin: f64,
}

impl SeparationArgs {
    /// The terms as the pipeline takes them.
    pub fn settings(&self) -> ClearanceSettings {
        ClearanceSettings {
            k: self.k,
            sigma_pa_m: self.sigma_pa,
            surface_margin_m: self.surface_margin,
            ref_hole_in: self.ref_hole,
            offset_hole_in: self.offset_hole,
        }
    }

    /// The note for a run without hole diameters.
    pub fn hole_note(&self, command: &str) {
        if self.ref_hole == 0.0 && self.offset_hole == 0.0 {
            eprintln!("{command}: hole diameters 0 (give --ref-hole and --offset-hole, inches)");
        }
    }
}

/// How CSV and JSON outputs are written.
#[derive(Debug, Clone, clap::Args)]
pub struct TextArgs {
    /// Decimals in CSV and JSON (default: the shortest form that reads back exactly).
    #[arg(long, value_name = "N")]
    pub precision: Option<usize>,
    /// A row of units under the CSV header (m, deg, deg/30m, nT, ...); this tool's readers
    /// skip it and honour its units.
    #[arg(long)]
    pub units_row: bool,
}

impl TextArgs {
    /// The formats' options.
    pub fn options(&self) -> TextOptions {
        TextOptions {
            precision: self.precision,
            units_row: self.units_row,
        }
    }
}

/// The file stem of a log, for names made from it.
pub fn stem(path: &std::path::Path) -> String {
    path.file_stem()
        .map_or_else(|| "log".into(), |s| s.to_string_lossy().to_string())
}

/// Names for files given on the command line (logs' outputs in the `-o` folder, offset
/// wells): each file's stem, made unique in input order when two share one (`run`,
/// `run-2`, `run-3`, ...), so that no output overwrites another and no two wells merge.
pub fn unique_stems(logs: &[PathBuf]) -> Vec<String> {
    let mut taken = std::collections::HashSet::new();
    logs.iter()
        .map(|path| {
            let base = stem(path);
            let mut name = base.clone();
            let mut k = 1;
            while !taken.insert(name.clone()) {
                k += 1;
                name = format!("{base}-{k}");
            }
            name
        })
        .collect()
}
