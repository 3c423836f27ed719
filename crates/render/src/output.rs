//! Each command's finished table: its columns (covariance columns included when an error
//! model was evaluated) and its metadata, so that a front end only calls the pipeline and
//! writes what comes back.

use std::path::Path;

use boresight_formats::Table;
use boresight_pipeline::{
    Covariance, Processed, Settings, SolvedReading, StationMode, UncertaintySettings,
};
use boresight_solver::Solver;
use boresight_solver::msa::MsaFit;
use boresight_survey::{Point, TieIn, Trajectory};

use crate::metadata::{reference_metadata, solver_metadata};
use crate::msa::msa_metadata;
use crate::process::{process_table, solve_table};
use crate::trajectory::{RowKinds, station_rows, trajectory_metadata, trajectory_table};
use crate::uncertainty::{
    bias_columns, covariance_columns, uncertainty_columns, uncertainty_metadata,
};

/// `solve`'s table: one row per reading, and as metadata the tool, the input, the solve's
/// settings (model, declination, calibration file) and the MSA fit when there was one.
pub fn solve_output(
    solved: &[SolvedReading],
    fit: Option<&MsaFit>,
    solver: &Solver,
    calibration: Option<&Path>,
    input: &Path,
) -> Table {
    let mut table = solve_table(solved);
    table.metadata = vec![
        ("tool".into(), boresight_formats::tool()),
        ("input".into(), input.display().to_string()),
    ];
    table.metadata.extend(solver_metadata(solver, calibration));
    table.metadata.extend(msa_metadata(fit));
    table
}

/// `process`'s table of one log: the trajectory with what each station measured, the
/// covariance columns when the settings named an error model, and the run's settings as
/// metadata (the trajectory's, the solve's, the reference field, the MSA fit, the station
/// mode, the model).
pub fn process_output(p: &Processed, settings: &Settings, input: &Path) -> Table {
    let mut table = process_table(p);
    let rows = RowKinds {
        tie_in_rows: p.tie_in_rows(),
        station_type: "magnetic multi-shot",
    };
    let mut m = trajectory_metadata(
        &p.trajectory,
        &settings.tie_in,
        &input.display().to_string(),
        rows,
    );
    m.extend(solver_metadata(
        &settings.solver,
        settings.calibration.as_deref(),
    ));
    m.extend(reference_metadata(&settings.limits));
    m.extend(msa_metadata(p.msa.as_ref()));
    m.push((
        "stations".into(),
        match settings.mode {
            StationMode::Stops => "stops".into(),
            StationMode::Every(m) => format!("every:{m}"),
        },
    ));
    if let (Some(u), Some(covariance)) = (&settings.uncertainty, &p.uncertainty) {
        let columns = uncertainty_columns(&p.trajectory, covariance, u.ellipse_sigma);
        table.columns.extend(columns.columns);
        let model = covariance.own.as_ref().map_or(&u.model, |o| &o.model);
        m.extend(uncertainty_metadata(model, &u.field, u.ellipse_sigma));
        if let Some(own) = &covariance.own {
            m.extend(own_metadata(own, model));
        }
    }
    table.metadata = m;
    table
}

/// What the probe's own terms were (docs/reference/columns.md#metadata): the terms of the
/// base model they replaced, and the sources added.
fn own_metadata(
    own: &boresight_pipeline::OwnModel,
    model: &boresight_pipeline::ErrorModel,
) -> Vec<(String, String)> {
    let added: Vec<&str> = model
        .terms
        .iter()
        .filter(|t| t.is_given())
        .map(|t| t.name.as_str())
        .collect();
    vec![
        ("error_model_replaced".into(), own.replaced.join(",")),
        ("error_model_own_sources".into(), added.join(",")),
    ]
}

/// Which rows `trajectory` writes.
#[derive(Debug, Clone, Copy)]
pub enum Rows<'a> {
    /// The stations, `tie_in_rows` of them (0 or 1) an inserted tie-in.
    Stations {
        /// Rows before the first station.
        tie_in_rows: usize,
    },
    /// Points on the arc (`--at`, `--step`).
    Points(&'a [Point]),
}

/// The uncertainty of each row `trajectory` writes: the model evaluated, its covariance at
/// each row and, for a model with bias terms, the survey bias at each row.
#[derive(Debug, Clone, Copy)]
pub struct RowUncertainty<'a> {
    /// The model and field evaluated.
    pub settings: &'a UncertaintySettings,
    /// One per row.
    pub covariances: &'a [Covariance],
    /// One per row (north, east, vertical), when the model has bias terms.
    pub bias: Option<&'a [[f64; 3]]>,
}

/// `trajectory`'s table: the stations (their columns moved, not copied) or points on the
/// arc, with the covariance of each row when an error model was evaluated (and the bias of
/// a model with bias terms), and the metadata.
pub fn trajectory_output(
    t: Trajectory,
    rows: Rows<'_>,
    tie_in: &TieIn,
    input: &str,
    uncertainty: Option<RowUncertainty<'_>>,
) -> Table {
    let kinds = RowKinds {
        tie_in_rows: match rows {
            Rows::Stations { tie_in_rows } => tie_in_rows,
            Rows::Points(_) => 0,
        },
        station_type: "unknown",
    };
    let mut metadata = trajectory_metadata(&t, tie_in, input, kinds);
    let covariance = uncertainty.map(|r| {
        let (u, covariances) = (r.settings, r.covariances);
        let mut columns = match rows {
            Rows::Points(points) => {
                let inc: Vec<f64> = points.iter().map(|p| p.inc).collect();
                let azi: Vec<f64> = points.iter().map(|p| p.azi).collect();
                covariance_columns(covariances, &inc, &azi, u.ellipse_sigma)
            }
            Rows::Stations { .. } => {
                let s = t.stations();
                covariance_columns(
                    covariances,
                    &s.inc_radians(),
                    &s.azi_radians(),
                    u.ellipse_sigma,
                )
            }
        };
        if let Some(bias) = r.bias {
            columns.columns.extend(bias_columns(bias).columns);
        }
        metadata.extend(uncertainty_metadata(&u.model, &u.field, u.ellipse_sigma));
        columns
    });
    let mut table = match rows {
        Rows::Points(points) => trajectory_table(points, t.units()),
        Rows::Stations { .. } => station_rows(t),
    };
    if let Some(extra) = covariance {
        table.columns.extend(extra.columns);
    }
    table.metadata = metadata;
    table
}
