//! A stand run to the probe's sensor model (docs/model.md#sensor-model-and-calibration):
//! stills found, then fitted.

use boresight_reader::{Log, ReadOptions, ReadReport};
use boresight_solver::calibrate::{Calibration, Reference, Still, calibrate};
use boresight_stations::{StationConfig, StationFinder, StillDetector};

use crate::{PipelineError, find_stations};

/// A fitted stand run.
#[derive(Debug)]
pub struct CalibrationRun {
    /// Stills found and fitted.
    pub stills: usize,
    /// The fit: the model, residuals, standard errors and correlations.
    pub calibration: Calibration,
    /// What the read found besides the samples.
    pub report: ReadReport,
}

/// Finds the stills of a stand run and fits both triads to the reference field. A fit that
/// cannot meet the invariants (over 100 nT or 0.5° rms left) gets a warning: the reference
/// or the stills are wrong.
pub fn calibrate_log(
    log: &Log,
    read: &ReadOptions,
    detect: StationConfig,
    reference: &Reference,
) -> Result<CalibrationRun, PipelineError> {
    let finder = StationFinder::Stills(StillDetector::new(detect));
    let (stills, report) = find_stations(log, read, finder, &mut |_| {})?;
    let points: Vec<Still> = stills
        .iter()
        .map(|s| Still {
            accel: s.accel,
            mag: s.mag,
        })
        .collect();
    let mut calibration =
        calibrate(&points, reference).map_err(|source| PipelineError::Calibration {
            path: log.path().to_path_buf(),
            source,
        })?;
    if calibration.after.field.0 > 100.0 || calibration.after.dip.0.to_degrees() > 0.5 {
        calibration.warnings.push(format!(
            "the fit leaves {:.0} nT and {:.2}° rms: check the reference total field and dip, and that the stills are still",
            calibration.after.field.0,
            calibration.after.dip.0.to_degrees()
        ));
    }
    Ok(CalibrationRun {
        stills: points.len(),
        calibration,
        report,
    })
}
