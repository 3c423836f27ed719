//! The reference field and frame an error model is evaluated in
//! (docs/model.md#position-uncertainty). There is no default: every value is the run's.

/// The reference field and frame a model is evaluated in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Field {
    /// Gravity, m/s².
    pub gravity: f64,
    /// Total magnetic field, nT.
    pub b_total: f64,
    /// Magnetic dip, rad.
    pub dip: f64,
    /// Declination, rad, east positive: true azimuth = magnetic + declination.
    pub declination: f64,
    /// Grid convergence, rad: a survey in grid azimuths has true = grid + convergence.
    pub convergence: f64,
    /// Latitude, rad (gyro terms).
    pub latitude: Option<f64>,
    /// Stations with an inclination below this (rad) are vertical: terms with singular
    /// forms use them (ISCWSA workbooks: 0.0001°).
    pub vertical_inc_limit: f64,
    /// What the first row (the tie-in) contributes.
    pub tie_on: TieOn,
    /// The slot allowance of a survey from the surface (the first station's attitude
    /// error over the whole first leg): `None` = the model's own rule (ISCWSA Rev 5 and
    /// later), `Some` to force it on or off (the ISCWSA clearance standard set lists Rev 4
    /// covariances made with it).
    pub first_station_allowance: Option<bool>,
    /// Where each station's uncertainty is reckoned along the hole.
    pub depth_at: DepthAt,
}

/// Where along the hole a station's uncertainty (and bias) is reckoned: SPE 67616 Table 3's
/// "S" and "D" options (docs/model.md#uncertainty-at-an-assigned-depth).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DepthAt {
    /// At the point where the survey was taken (the usual).
    #[default]
    Survey,
    /// At the along-hole depth assigned to the station: its own depth error does not move
    /// it along the hole (Eqs. ), only the errors above it do.
    Assigned,
}

/// What the survey's first row (its tie-in) contributes to the uncertainty below it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TieOn {
    /// Its position and direction are exact: errors start at the second row.
    #[default]
    Exact,
    /// It is a survey station of the same run: its attitude error acts on the first leg,
    /// correlated with the rest of each term (a well cut at a kick-off, re-zeroed there:
    /// the station of the parent survey keeps its error on the leg below).
    Station,
    /// Its attitude error over the first leg is carried as a separate, uncorrelated
    /// contribution (ISCWSA Current Common Practice in Collision Avoidance, 2017, §2.8: a
    /// tie-on surveyed by another run, such as a sidetrack's kick-off on its parent).
    Uncorrelated,
}

impl Field {
    /// The field of a run: gravity (m/s²), total field (nT) and dip (rad), in the survey's
    /// own north (no declination, no grid convergence) until said otherwise, no latitude,
    /// stations vertical below 0.0001° (the ISCWSA workbooks' limit), the tie-in exact and
    /// the model's own rule for the slot allowance.
    pub fn new(gravity: f64, b_total: f64, dip: f64) -> Self {
        Self {
            gravity,
            b_total,
            dip,
            declination: 0.0,
            convergence: 0.0,
            latitude: None,
            vertical_inc_limit: 0.0001f64.to_radians(),
            tie_on: TieOn::Exact,
            first_station_allowance: None,
            depth_at: DepthAt::Survey,
        }
    }
}
