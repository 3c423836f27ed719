//! The position-uncertainty columns (docs/reference/columns.md),
//! the per-source table and the metadata that names the model exactly.

use boresight_formats::{Table, Values};
use boresight_pipeline::{Covariance, ErrorModel, Field, HashCheck, PositionUncertainty};
use boresight_survey::Trajectory;

/// Rows of covariance per piece of parallel work: below it a split wakes the other thread
/// for less work than the wake-up costs (a clearance-sized well of 81 stations).
const MIN_PARALLEL_ROWS: usize = 1024;

/// The covariance columns (docs/reference/columns.md), one row per row of the
/// trajectory, to append to its table: `nn ee vv ne nv ev` (NEV), `hh ll aa hl ha la`
/// (hole frame), `sigma_h sigma_l sigma_a` (1σ) and the horizontal ellipse at `sigma` σ
/// (`ellipse_azi` in degrees from the survey's north).
/// A model with bias terms adds `bias_north bias_east bias_tvd`: the survey bias, from the
/// surveyed position to the most likely one (docs/reference/columns.md).
pub fn uncertainty_columns(t: &Trajectory, u: &PositionUncertainty, sigma: f64) -> Table {
    let stations = t.stations();
    let mut table = covariance_columns(
        &u.covariances,
        &stations.inc_radians(),
        &stations.azi_radians(),
        sigma,
    );
    if let Some(bias) = &u.bias {
        table.columns.extend(bias_columns(bias).columns);
    }
    table
}

/// `bias_north bias_east bias_tvd`: the survey bias of each row, from the surveyed
/// position to the most likely one.
pub fn bias_columns(bias: &[[f64; 3]]) -> Table {
    let mut table = Table::default();
    for (i, name) in ["bias_north", "bias_east", "bias_tvd"]
        .into_iter()
        .enumerate()
    {
        table.push(name, Values::F64(bias.iter().map(|b| b[i]).collect()));
    }
    table
}

/// [`uncertainty_columns`] for any rows: their covariances and directions (radians).
pub fn covariance_columns(
    covariances: &[Covariance],
    inc: &[f64],
    azi: &[f64],
    sigma: f64,
) -> Table {
    use rayon::prelude::*;
    const NAMES: [&str; 18] = [
        "nn",
        "ee",
        "vv",
        "ne",
        "nv",
        "ev",
        "hh",
        "ll",
        "aa",
        "hl",
        "ha",
        "la",
        "sigma_h",
        "sigma_l",
        "sigma_a",
        "ellipse_major",
        "ellipse_minor",
        "ellipse_azi",
    ];
    // Each row's 18 values (NEV, HLA, the σ along H, L, A, the ellipse) worked out in
    // parallel, pieces of rows at a time, each written straight into its columns: on a
    // 100 k-station trajectory these were 14 % of the command's cycles, all on one core
    // (the Parquet run's median 342 -> 328 ms over 9 interleaved runs); through a table of
    // rows laid out as columns after, 14 MB more to fill and read back.
    let n = covariances.len();
    let mut columns: Vec<Vec<f64>> = (0..NAMES.len()).map(|_| vec![0.0; n]).collect();
    let mut pieces: Vec<Vec<&mut [f64]>> = (0..n.div_ceil(MIN_PARALLEL_ROWS))
        .map(|_| Vec::with_capacity(NAMES.len()))
        .collect();
    for column in &mut columns {
        for (piece, part) in pieces.iter_mut().zip(column.chunks_mut(MIN_PARALLEL_ROWS)) {
            piece.push(part);
        }
    }
    pieces
        .into_par_iter()
        .enumerate()
        .for_each(|(p, mut piece)| {
            let from = p * MIN_PARALLEL_ROWS;
            let rows = piece.first().map_or(0, |part| part.len());
            for j in 0..rows {
                let k = from + j;
                let c = &covariances[k];
                let nev = c.nev_terms();
                let hla = c.hla_terms(inc[k], azi[k]);
                let (major, minor, ellipse_azi) = c.horizontal_ellipse(sigma);
                let values = nev
                    .into_iter()
                    .chain(hla)
                    .chain(hla[..3].iter().map(|&v| sigma_of(v)))
                    .chain([major, minor, ellipse_azi.to_degrees()]);
                for (part, v) in piece.iter_mut().zip(values) {
                    part[j] = v;
                }
            }
        });
    let mut table = Table::default();
    for (name, column) in NAMES.into_iter().zip(columns) {
        table.push(name, Values::F64(column));
    }
    table
}

/// Metadata naming the error model exactly (id, revision, declared hash, the SHA-256 of
/// the file used) and the field it was evaluated in.
pub fn uncertainty_metadata(
    model: &ErrorModel,
    field: &Field,
    sigma: f64,
) -> Vec<(String, String)> {
    let mut m = vec![
        ("error_model".into(), model.id.clone()),
        ("error_model_name".into(), model.short_name.clone()),
        ("error_model_revision".into(), model.revision.clone()),
        ("error_model_library".into(), model.library.clone()),
        (
            "error_model_hash".into(),
            model.declared_hash.clone().unwrap_or_default(),
        ),
        ("error_model_file_sha256".into(), model.file_sha256.clone()),
        ("error_model_origin".into(), model.origin.clone()),
        ("error_gravity_mps2".into(), field.gravity.to_string()),
        ("error_b_total_nt".into(), field.b_total.to_string()),
        ("error_dip_deg".into(), field.dip.to_degrees().to_string()),
        (
            "error_declination_deg".into(),
            field.declination.to_degrees().to_string(),
        ),
        (
            "error_grid_convergence_deg".into(),
            field.convergence.to_degrees().to_string(),
        ),
        ("ellipse_sigma".into(), sigma.to_string()),
    ];
    // A model used although its content is not what its hash says: said where it was used.
    if let HashCheck::MismatchAccepted { .. } = model.hash_check {
        m.push(("error_model_hash_check".into(), model.hash_check.describe()));
    }
    // Parameters the model does not give, taken from the defaults (--xcl-tortuosity).
    if !model.assumed.is_empty() {
        let assumed: Vec<String> = model.assumed.iter().map(ToString::to_string).collect();
        m.push(("error_model_assumed".into(), assumed.join("; ")));
    }
    m
}

/// Every source's covariance at every station (`--error-sources`): `md, source, nn, ee,
/// vv, ne, nv, ev`, in the run's units².
pub fn error_sources_table(t: &Trajectory, u: &PositionUncertainty, model: &ErrorModel) -> Table {
    let md = t.stations().md();
    let mut table = Table::default();
    table.push(
        "md",
        Values::F64(u.sources.iter().map(|s| md[s.row]).collect()),
    );
    table.push(
        "source",
        Values::Str(
            u.sources
                .iter()
                .map(|s| model.terms[s.term].name.clone())
                .collect(),
        ),
    );
    for (i, name) in ["nn", "ee", "vv", "ne", "nv", "ev"].into_iter().enumerate() {
        table.push(
            name,
            Values::F64(u.sources.iter().map(|s| s.nev[i]).collect()),
        );
    }
    table
}

/// 1σ of a variance: a rounding error below zero is 0, and a variance that is not a number
/// gives a σ that is not one either (never a 0 that hides it).
/// The σ multiple of a trajectory table's ellipses where its metadata does not say it (a
/// CSV file): the semi-major axis over the 1σ one of the horizontal covariance (`nn`, `ee`,
/// `ne`) of the first row that has one, rounded to 0.01.
pub fn ellipse_sigma_of(t: &Table) -> Option<f64> {
    let col = |c: &str| t.column(c).and_then(|v| v.as_f64());
    let (nn, ee, ne, major) = (col("nn")?, col("ee")?, col("ne")?, col("ellipse_major")?);
    (0..major.len()).find_map(|i| {
        let (a, b, c) = (nn[i], ee[i], ne[i]);
        let largest = 0.5 * (a + b) + (0.5 * (a - b)).hypot(c);
        let k = major[i] / largest.sqrt();
        (largest > 0.0 && k.is_finite()).then(|| (k * 100.0).round() / 100.0)
    })
}

fn sigma_of(variance: f64) -> f64 {
    if variance.is_nan() {
        f64::NAN
    } else {
        variance.max(0.0).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sigma_never_hides_a_missing_variance() {
        assert_eq!(sigma_of(4.0), 2.0);
        assert_eq!(sigma_of(-1e-18), 0.0);
        assert!(sigma_of(f64::NAN).is_nan());
    }
}
