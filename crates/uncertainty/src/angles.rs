//! Each station's angular uncertainty (docs/model.md#survey-legs): what every term of a model
//! does to the inclination and azimuth measured there, its magnitude times its inclination
//! and azimuth weights. The σ of a station's angles, and the overlap QC of two runs (whose
//! shared terms cancel in their difference), are made from these.

use crate::UncertaintyError;
use crate::field::Field;
use crate::gyro_weights::GyroWeights;
use crate::model::{ErrorModel, Propagation};
use crate::propagate::{check, used_columns};
use crate::survey::{Survey, Virtual};
use crate::weights::{BLOCK, BlockWeights, Bound, bind, fill_virtual_columns};

/// Every term's error in the inclination and azimuth of every station, rad: for term `t`
/// at station `k`, `inc[k][t]` and `azi[k][t]`. A term that acts on position directly
/// (XCLA, XCLH: the survey interval's shape, not a measured angle) has none. An error is
/// NaN where its weight is not finite (an azimuth at a vertical station, where it is
/// undefined; a weight of the interval above at a first station, which has none).
#[derive(Debug, Clone, PartialEq)]
pub struct AngleErrors {
    /// The terms: name and propagation, in the model's order.
    pub terms: Vec<(String, Propagation)>,
    /// Inclination errors, station × term.
    pub inc: Vec<Vec<f64>>,
    /// Azimuth errors, station × term.
    pub azi: Vec<Vec<f64>>,
}

impl AngleErrors {
    /// The 1σ inclination and azimuth of each station, rad (every term independent at one
    /// station): `[σ_inc, σ_azi]`, NaN where one of its errors is.
    pub fn sigmas(&self) -> Vec<[f64; 2]> {
        let rss = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        self.inc
            .iter()
            .zip(&self.azi)
            .map(|(i, a)| [rss(i), rss(a)])
            .collect()
    }
}

/// The angle errors of `model` at every station of `survey`.
pub fn angle_errors(
    model: &ErrorModel,
    field: &Field,
    survey: &Survey<'_>,
) -> Result<AngleErrors, UncertaintyError> {
    check(model, field, survey, &[])?;
    let bound = bind(model, field)?;
    let used = used_columns(&bound);
    let n = survey.md.len();
    let mut weights = BlockWeights::new(bound.len(), model.given.len());
    let mut errors = AngleErrors::of(model, n);
    let gyro = GyroWeights::new(model, field, survey, 0..n)?;
    let mut acc = gyro.as_ref().map(GyroWeights::start);
    let mut start = 0;
    while start < n {
        let end = (start + BLOCK).min(n);
        weights.evaluate(&bound, &model.given, &used, survey, field, start, end);
        if let (Some(g), Some(a)) = (&gyro, acc.as_mut()) {
            g.apply(&bound, &mut weights, survey, start, end, a);
        }
        errors.add_rows(&bound, &weights, end - start);
        start = end;
    }
    Ok(errors)
}

/// The angle errors of `model` at `points` between the stations of `survey`, each as a
/// station there (its interval's upper station the one above it).
pub fn angle_errors_at(
    model: &ErrorModel,
    field: &Field,
    survey: &Survey<'_>,
    points: &[Virtual],
) -> Result<AngleErrors, UncertaintyError> {
    check(model, field, survey, points)?;
    if GyroWeights::has_continuous(model) {
        // Each point as the last station of the survey cut there.
        let rows = crate::propagate::at_points_as_stations(survey, points, |sub| {
            let e = angle_errors(model, field, sub)?;
            Ok(e.inc.into_iter().zip(e.azi).collect())
        })?;
        let (inc, azi) = rows.into_iter().unzip();
        return Ok(AngleErrors {
            inc,
            azi,
            ..AngleErrors::of(model, 0)
        });
    }
    let bound = bind(model, field)?;
    let used = used_columns(&bound);
    let mut weights = BlockWeights::new(bound.len(), model.given.len());
    let mut errors = AngleErrors::of(model, points.len());
    for block in points.chunks(BLOCK) {
        fill_virtual_columns(&mut weights.cols, survey, field, &model.given, block);
        weights.weights(&bound, &used, block.len());
        errors.add_rows(&bound, &weights, block.len());
    }
    Ok(errors)
}

impl AngleErrors {
    /// The rows `rows`, in that order.
    pub fn rows(&self, rows: &[usize]) -> AngleErrors {
        self.compose(rows.iter().map(|&r| (self, r)))
    }

    /// Rows taken from several evaluations of the same model, in the order given:
    /// (evaluation, row).
    pub fn compose<'a>(&self, rows: impl Iterator<Item = (&'a AngleErrors, usize)>) -> AngleErrors {
        let (mut inc, mut azi) = (Vec::new(), Vec::new());
        for (from, r) in rows {
            inc.push(from.inc[r].clone());
            azi.push(from.azi[r].clone());
        }
        AngleErrors {
            terms: self.terms.clone(),
            inc,
            azi,
        }
    }

    /// Room for `rows` rows of `model`'s terms.
    fn of(model: &ErrorModel, rows: usize) -> Self {
        AngleErrors {
            terms: model
                .terms
                .iter()
                .map(|t| (t.name.clone(), t.propagation))
                .collect(),
            inc: Vec::with_capacity(rows),
            azi: Vec::with_capacity(rows),
        }
    }

    /// The rows of a block of weights: magnitude times weight, NaN where a weight is not
    /// finite, nothing for a position-direct term or a bias (which adds no uncertainty).
    fn add_rows(&mut self, bound: &[Bound], weights: &BlockWeights, rows: usize) {
        let times = |sigma: f64, w: f64| if w.is_finite() { sigma * w } else { f64::NAN };
        for j in 0..rows {
            let (row_inc, row_azi) = bound
                .iter()
                .enumerate()
                .map(|(t, b)| match b.position_direct || b.bias {
                    true => (0.0, 0.0),
                    false => (
                        times(b.sigma, weights.w[t][1][j]),
                        times(b.sigma, weights.w[t][2][j]),
                    ),
                })
                .unzip();
            self.inc.push(row_inc);
            self.azi.push(row_azi);
        }
    }
}
