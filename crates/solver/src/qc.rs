//! Survey quality control (docs/model.md#quality-control): every station is compared with the site's
//! reference; a failed check flags the station, it never drops it.

use std::fmt;

use crate::BodyAngles;

/// One quality flag, as written in the `qc` column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum QcFlag {
    /// |G_total − G| beyond tolerance.
    Gravity = 1,
    /// |B_total − B| beyond tolerance.
    Field = 2,
    /// |dip − ν| beyond tolerance.
    Dip = 4,
    /// Inclination below the limit: magnetic toolface and azimuth are not trusted.
    LowInclination = 8,
    /// The readings of the station scattered more than a still tool's.
    Noisy = 16,
    /// The log was cut inside this station.
    Truncated = 32,
    /// Weak geometry: the tool axis within [`QcLimits::east_west`] of horizontal magnetic
    /// east-west, where an axial field error turns into azimuth fastest and multi-station
    /// analysis cannot see it (docs/model.md#multi-station-analysis).
    EastWest = 64,
    /// A continuous-mode station whose bin lost more than 30% of its samples to
    /// accelerations beyond the noise.
    Moving = 128,
}

impl QcFlag {
    /// Every flag, in the order the `qc` column lists them.
    pub const ALL: [QcFlag; 8] = [
        QcFlag::Gravity,
        QcFlag::Field,
        QcFlag::Dip,
        QcFlag::LowInclination,
        QcFlag::Noisy,
        QcFlag::Truncated,
        QcFlag::EastWest,
        QcFlag::Moving,
    ];

    /// The name in the `qc` column (docs/reference/columns.md#qc-flags).
    pub fn name(self) -> &'static str {
        match self {
            QcFlag::Gravity => "G",
            QcFlag::Field => "B",
            QcFlag::Dip => "DIP",
            QcFlag::LowInclination => "LOWINC",
            QcFlag::Noisy => "NOISY",
            QcFlag::Truncated => "TRUNCATED",
            QcFlag::EastWest => "EW",
            QcFlag::Moving => "MOVING",
        }
    }

    /// The flag of a name in the `qc` column.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|f| f.name() == name)
    }
}

/// A set of flags; empty for a station that passes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct QcFlags(u8);

impl QcFlags {
    /// No flag.
    pub fn empty() -> Self {
        Self(0)
    }

    /// Adds a flag.
    pub fn insert(&mut self, flag: QcFlag) {
        self.0 |= flag as u8;
    }

    /// Whether the set holds `flag`.
    pub fn contains(self, flag: QcFlag) -> bool {
        self.0 & flag as u8 != 0
    }

    /// Whether the station passes.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The flags held, in the `qc` column's order.
    pub fn iter(self) -> impl Iterator<Item = QcFlag> {
        QcFlag::ALL.into_iter().filter(move |f| self.contains(*f))
    }

    /// Reads the `;`-joined form back; `None` names an unknown flag.
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut flags = Self::empty();
        for part in text.split(';').map(str::trim).filter(|p| !p.is_empty()) {
            flags.insert(QcFlag::from_name(part).ok_or_else(|| part.to_string())?);
        }
        Ok(flags)
    }
}

impl fmt::Display for QcFlags {
    /// The `qc` column: names joined by `;`, empty when the station passes.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, flag) in self.iter().enumerate() {
            if i > 0 {
                f.write_str(";")?;
            }
            f.write_str(flag.name())?;
        }
        Ok(())
    }
}

/// References and tolerances. Units: g, nT, radians. A reference that is `None` is not
/// checked (the field and dip are unknown until given or taken from WMM).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QcLimits {
    /// Reference gravity, g.
    pub gravity: f64,
    /// Reference total field, nT; not checked without one.
    pub b_total: Option<f64>,
    /// Reference dip, rad; not checked without one.
    pub dip: Option<f64>,
    /// Gravity tolerance, g.
    pub tol_gravity: f64,
    /// Total-field tolerance, nT.
    pub tol_b_total: f64,
    /// Dip tolerance, rad.
    pub tol_dip: f64,
    /// Below this inclination the azimuth is not trusted (`LOWINC`).
    pub low_inclination: f64,
    /// Within this angle of horizontal magnetic east-west the geometry is weak (`EW`): the
    /// OWSG axial-correction codes leave out 15° around it.
    pub east_west: f64,
}

impl QcLimits {
    /// Default gravity tolerance, g (3 mg).
    pub const DEFAULT_TOL_GRAVITY_G: f64 = 0.003;
    /// Default total-field tolerance, nT (ISCWSA eBook §22-1).
    pub const DEFAULT_TOL_B_TOTAL_NT: f64 = 300.0;
    /// Default dip tolerance, degrees (ISCWSA eBook §22-1).
    pub const DEFAULT_TOL_DIP_DEG: f64 = 0.25;
    /// Default inclination below which azimuth and toolface are flagged `LOWINC`, degrees.
    pub const DEFAULT_LOW_INC_DEG: f64 = 0.5;
    /// Default angle from horizontal magnetic east-west flagged `EW`, degrees.
    pub const DEFAULT_EAST_WEST_DEG: f64 = 15.0;
}

impl Default for QcLimits {
    /// 1 g, 3 mg, 300 nT, 0.25° (ISCWSA eBook §22-1), `LOWINC` below 0.5°, `EW` within 15°.
    fn default() -> Self {
        Self {
            gravity: 1.0,
            b_total: None,
            dip: None,
            tol_gravity: Self::DEFAULT_TOL_GRAVITY_G,
            tol_b_total: Self::DEFAULT_TOL_B_TOTAL_NT,
            tol_dip: Self::DEFAULT_TOL_DIP_DEG.to_radians(),
            low_inclination: Self::DEFAULT_LOW_INC_DEG.to_radians(),
            east_west: Self::DEFAULT_EAST_WEST_DEG.to_radians(),
        }
    }
}

impl QcLimits {
    /// The flags that the solved angles earn. A NaN fails every check it enters.
    pub fn check(&self, angles: &BodyAngles) -> QcFlags {
        let mut flags = QcFlags::empty();
        let within = |value: f64, reference: f64, tol: f64| (value - reference).abs() <= tol;
        if !within(angles.g_total, self.gravity, self.tol_gravity) {
            flags.insert(QcFlag::Gravity);
        }
        if let Some(b) = self.b_total
            && !within(angles.b_total, b, self.tol_b_total)
        {
            flags.insert(QcFlag::Field);
        }
        if let Some(dip) = self.dip
            && !within(angles.dip, dip, self.tol_dip)
        {
            flags.insert(QcFlag::Dip);
        }
        if angles.inclination.is_nan() || angles.inclination < self.low_inclination {
            flags.insert(QcFlag::LowInclination);
        }
        if near_east_west(angles.inclination, angles.azimuth_mag, self.east_west) {
            flags.insert(QcFlag::EastWest);
        }
        flags
    }
}

/// Whether the tool axis (inclination, magnetic azimuth) lies within `limit` of horizontal
/// magnetic east-west: `1 - sin²I·sin²Am` is the squared sine of the angle between the two
/// (docs/model.md#multi-station-analysis), and an axial field error moves the azimuth by `1/(that sine)` times more
/// than it moves B_total.
pub fn near_east_west(inclination: f64, azimuth_mag: f64, limit: f64) -> bool {
    let s = inclination.sin() * azimuth_mag.sin();
    1.0 - s * s < limit.sin().powi(2)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn angles(inc_deg: f64, g: f64, b: f64, dip_deg: f64) -> BodyAngles {
        BodyAngles {
            inclination: inc_deg.to_radians(),
            toolface: 0.0,
            azimuth_mag: 0.0,
            dip: dip_deg.to_radians(),
            g_total: g,
            b_total: b,
        }
    }

    #[test]
    fn flags_follow_the_tolerances() {
        let limits = QcLimits {
            b_total: Some(50_000.0),
            dip: Some(70f64.to_radians()),
            ..QcLimits::default()
        };
        assert!(
            limits
                .check(&angles(30.0, 1.002, 50_250.0, 70.2))
                .is_empty()
        );
        let f = limits.check(&angles(0.3, 1.004, 49_600.0, 69.7));
        assert_eq!(f.to_string(), "G;B;DIP;LOWINC");
        // Horizontal, heading magnetic east (and 10° off it): weak geometry.
        let mut east = angles(90.0, 1.0, 50_000.0, 70.0);
        east.azimuth_mag = 100f64.to_radians();
        assert_eq!(limits.check(&east).to_string(), "EW");
        east.azimuth_mag = 260f64.to_radians();
        assert_eq!(limits.check(&east).to_string(), "EW");
        // 60° inclination heading due east: 30° from the east-west line.
        east.inclination = 60f64.to_radians();
        east.azimuth_mag = 90f64.to_radians();
        assert!(limits.check(&east).is_empty());
        assert_eq!(QcFlags::parse("G;B;DIP;LOWINC"), Ok(f));
        let nan = limits.check(&angles(f64::NAN, f64::NAN, f64::NAN, f64::NAN));
        assert_eq!(nan.to_string(), "G;B;DIP;LOWINC");
    }

    #[test]
    fn unknown_references_are_not_checked() {
        let f = QcLimits::default().check(&angles(30.0, 1.0, 1.0, -80.0));
        assert!(f.is_empty());
        assert_eq!(QcFlags::parse("G;XYZ"), Err("XYZ".to_string()));
    }
}
