//! What a trajectory is computed from: the survey stations (measured depth and direction,
//! kept as columns in the unit a file gives them) and the tie-in point it starts from
//! (docs/model.md#minimum-curvature).

use std::f64::consts::{PI, TAU};

use boresight_types::Units;
use rayon::prelude::*;

use crate::SurveyError;

/// One survey station: measured depth and direction (radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Station {
    /// Measured depth, in the stations' length unit.
    pub md: f64,
    /// Inclination, [0, π].
    pub inc: f64,
    /// Azimuth, [0, 2π] (2π is read as 0).
    pub azi: f64,
}

/// The unit a column of angles is kept in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AngleUnit {
    #[default]
    /// Radians.
    Radians,
    /// Degrees (as a survey file gives them).
    Degrees,
}

impl AngleUnit {
    /// Radians per unit: multiplying by it is what `f64::to_radians` does, to the bit.
    #[inline(always)]
    pub(crate) fn radians_per_unit(self) -> f64 {
        match self {
            AngleUnit::Radians => 1.0,
            AngleUnit::Degrees => PI / 180.0,
        }
    }

    /// A value in this unit, from radians.
    pub(crate) fn of_radians(self, x: f64) -> f64 {
        match self {
            AngleUnit::Radians => x,
            AngleUnit::Degrees => x.to_degrees(),
        }
    }
}

/// Stations as three columns of equal length. The angles may be kept in degrees, as a
/// survey file gives them: the kernel converts each value as it reads it (the same
/// multiplication as `to_radians`), so a million-station survey needs no radian copy,
/// and the columns written back out are the numbers that were read.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Stations {
    pub(crate) md: Vec<f64>,
    pub(crate) inc: Vec<f64>,
    pub(crate) azi: Vec<f64>,
    pub(crate) unit: AngleUnit,
    /// The length unit of `md` (and so of every position computed from it).
    pub(crate) units: Units,
}

impl Stations {
    /// The columns as given, angles in radians; fails when their lengths differ.
    pub fn new(md: Vec<f64>, inc: Vec<f64>, azi: Vec<f64>) -> Result<Self, SurveyError> {
        Self::with_unit(md, inc, azi, AngleUnit::Radians)
    }

    /// The columns as given, angles in degrees; fails when their lengths differ.
    pub fn from_degrees(md: Vec<f64>, inc: Vec<f64>, azi: Vec<f64>) -> Result<Self, SurveyError> {
        Self::with_unit(md, inc, azi, AngleUnit::Degrees)
    }

    fn with_unit(
        md: Vec<f64>,
        inc: Vec<f64>,
        azi: Vec<f64>,
        unit: AngleUnit,
    ) -> Result<Self, SurveyError> {
        if md.len() != inc.len() || md.len() != azi.len() {
            return Err(SurveyError::ColumnLengths {
                md: md.len(),
                inc: inc.len(),
                azi: azi.len(),
            });
        }
        Ok(Self {
            md,
            inc,
            azi,
            unit,
            units: Units::M,
        })
    }

    /// Empty columns with room for `n` stations, angles in radians.
    pub fn with_capacity(n: usize) -> Self {
        Self {
            md: Vec::with_capacity(n),
            inc: Vec::with_capacity(n),
            azi: Vec::with_capacity(n),
            unit: AngleUnit::Radians,
            units: Units::M,
        }
    }

    /// The same stations with their MDs declared to be in `units` (metres unless said):
    /// the trajectory computed from them carries the unit on, and so do its positions.
    /// The numbers are not converted.
    pub fn in_units(mut self, units: Units) -> Self {
        self.units = units;
        self
    }

    /// The length unit of the MDs.
    pub fn units(&self) -> Units {
        self.units
    }

    /// Appends a station given in radians.
    pub fn push(&mut self, s: Station) {
        self.md.push(s.md);
        self.inc.push(self.unit.of_radians(s.inc));
        self.azi.push(self.unit.of_radians(s.azi));
    }

    /// Number of stations.
    pub fn len(&self) -> usize {
        self.md.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.md.is_empty()
    }

    /// Station `i`, angles in radians.
    pub fn get(&self, i: usize) -> Option<Station> {
        let k = self.unit.radians_per_unit();
        Some(Station {
            md: *self.md.get(i)?,
            inc: *self.inc.get(i)? * k,
            azi: *self.azi.get(i)? * k,
        })
    }

    /// The unit of [`Stations::inc`] and [`Stations::azi`].
    pub fn unit(&self) -> AngleUnit {
        self.unit
    }

    /// The MDs.
    pub fn md(&self) -> &[f64] {
        &self.md
    }

    /// Inclinations in [`Stations::unit`].
    pub fn inc(&self) -> &[f64] {
        &self.inc
    }

    /// Azimuths in [`Stations::unit`].
    pub fn azi(&self) -> &[f64] {
        &self.azi
    }

    /// Inclinations in radians (a copy, converted as [`Stations::get`] converts).
    pub fn inc_radians(&self) -> Vec<f64> {
        self.radians(&self.inc)
    }

    /// Azimuths in radians (a copy, converted as [`Stations::get`] converts).
    pub fn azi_radians(&self) -> Vec<f64> {
        self.radians(&self.azi)
    }

    fn radians(&self, column: &[f64]) -> Vec<f64> {
        match self.unit {
            AngleUnit::Radians => column.to_vec(),
            AngleUnit::Degrees => {
                let k = self.unit.radians_per_unit();
                column.iter().map(|v| v * k).collect()
            }
        }
    }

    /// Puts a station (radians) in front.
    pub(crate) fn insert_first(&mut self, s: Station) {
        self.md.insert(0, s.md);
        self.inc.insert(0, self.unit.of_radians(s.inc));
        self.azi.insert(0, self.unit.of_radians(s.azi));
    }

    /// Rewrites every azimuth of a full turn (2π, 360°) as 0.
    pub(crate) fn full_turns_to_zero(&mut self) {
        let k = self.unit.radians_per_unit();
        self.azi
            .par_iter_mut()
            .filter(|a| **a * k == TAU)
            .for_each(|a| *a = 0.0);
    }
}

impl FromIterator<Station> for Stations {
    fn from_iter<I: IntoIterator<Item = Station>>(iter: I) -> Self {
        let iter = iter.into_iter();
        let mut out = Stations::with_capacity(iter.size_hint().0);
        for s in iter {
            out.push(s);
        }
        out
    }
}

impl From<&[Station]> for Stations {
    fn from(rows: &[Station]) -> Self {
        rows.iter().copied().collect()
    }
}

impl From<&Vec<Station>> for Stations {
    fn from(rows: &Vec<Station>) -> Self {
        rows.iter().copied().collect()
    }
}

impl From<Vec<Station>> for Stations {
    fn from(rows: Vec<Station>) -> Self {
        rows.into_iter().collect()
    }
}

impl<const N: usize> From<&[Station; N]> for Stations {
    fn from(rows: &[Station; N]) -> Self {
        rows.iter().copied().collect()
    }
}

/// The known point the survey starts from.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TieIn {
    /// MD of the tie-in point.
    pub md: f64,
    /// Its inclination, rad.
    pub inc: f64,
    /// Its azimuth, rad.
    pub azi: f64,
    /// Its TVD.
    pub tvd: f64,
    /// Its north coordinate.
    pub north: f64,
    /// Its east coordinate.
    pub east: f64,
}

/// An azimuth of 2π is north.
#[inline(always)]
pub(crate) fn north_is_zero(azi: f64) -> f64 {
    if azi == TAU { 0.0 } else { azi }
}
