//! The probe's sensor model from its calibration file: the codec reads the file, the
//! solver builds the model, and an error names the file.

use std::path::Path;

use boresight_solver::ProbeModel;
use boresight_types::calibration::CalibrationUncertainty;

use crate::PipelineError;

/// Reads a probe's calibration file and builds its sensor model; errors name the file.
pub fn load_probe(path: &Path) -> Result<ProbeModel, PipelineError> {
    let spec = boresight_formats::read_calibration(path)?;
    ProbeModel::from_spec(&spec).map_err(|source| PipelineError::Probe {
        path: path.to_path_buf(),
        source,
    })
}

/// [`load_probe`], and the file's `[uncertainty]` section when it has one (what the probe's
/// own uncertainty is built from, docs/model.md#the-probes-own-uncertainty).
pub fn load_calibration(
    path: &Path,
) -> Result<(ProbeModel, Option<CalibrationUncertainty>), PipelineError> {
    let spec = boresight_formats::read_calibration(path)?;
    let probe = ProbeModel::from_spec(&spec).map_err(|source| PipelineError::Probe {
        path: path.to_path_buf(),
        source,
    })?;
    Ok((probe, spec.uncertainty))
}
