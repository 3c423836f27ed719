//! Library errors in this command line's words. The libraries say what is wrong and name
//! the value at fault; the binary adds which option fixes it (`--skip-corrupt`, `--msa`,
//! `--min-still`, ...), so that a library caller never gets advice about options it does
//! not have.

use boresight_pipeline::{Assumption, ModelError, PipelineError, ReadError, UncertaintyError};
use boresight_solver::msa::MsaError;

/// `cause`'s message with the option that fixes it, when it is an error this binary knows
/// a hint for.
pub fn in_cli_words(cause: &(dyn std::error::Error + 'static)) -> Option<String> {
    if let Some(e) = cause.downcast_ref::<PipelineError>() {
        return pipeline(e);
    }
    if let Some(e) = cause.downcast_ref::<ReadError>() {
        return read(e);
    }
    if let Some(e) = cause.downcast_ref::<MsaError>() {
        return Some(msa(e));
    }
    match cause.downcast_ref::<ModelError>() {
        Some(ModelError::HashMismatch {
            file,
            declared,
            computed,
        }) => {
            return Some(format!(
                "{file}: its content does not match its hash_value (declared {declared}, \
                 content {computed}): not the published file; --accept-modified-model uses it \
                 anyway"
            ));
        }
        Some(e @ ModelError::UnknownModel { .. }) => {
            return Some(format!(
                "--error-model: {e}; `boresight models` lists them with their long names"
            ));
        }
        _ => {}
    }
    cause.downcast_ref::<UncertaintyError>().map(uncertainty)
}

/// A run's assumption as a warning with the options that replace it by a value.
pub fn assumption(a: &Assumption) -> String {
    let fix = match a {
        Assumption::DeclinationZero => {
            "give --declination, or --site and --date; --declination 0 says the survey is \
             magnetic"
        }
        Assumption::IdealProbe => "give the probe's --calibration PROBE.toml",
        Assumption::RunMedian(_) | Assumption::FieldUnchecked => {
            "give --ref-b-total and --ref-dip, or --site and --date"
        }
        a @ Assumption::GravityScale { .. } if a.reads_mps2_as_g() => "give --accel-unit mps2",
        Assumption::GravityScale { .. } => "give --accel-unit g",
    };
    format!("{a} ({fix})")
}

fn pipeline(e: &PipelineError) -> Option<String> {
    match e {
        PipelineError::Read(r) => read(r),
        PipelineError::NoStations { path } => Some(format!(
            "{}: no stations found (no still of at least the --min-still duration)",
            path.display()
        )),
        PipelineError::NoDepth { path, columns } if columns.is_empty() => Some(format!(
            "{}: the log has no depth, so its stations have no MD (looked for /depth or \
             /probe/depth; --depth-topic names another; a stand run? see `boresight calibrate`)",
            path.display()
        )),
        PipelineError::NoDepth { path, columns } => Some(format!(
            "{}: the log has no depth, so its stations have no MD (looked for the column md_m, \
             in metres; the header has: {}; rename the depth column md_m)",
            path.display(),
            columns.join(", ")
        )),
        PipelineError::Msa { path, source } => {
            Some(format!("{}: --msa: {}", path.display(), msa(source)))
        }
        PipelineError::Uncertainty(source) => {
            Some(format!("--error-model: {}", uncertainty(source)))
        }
        PipelineError::LogUncertainty { path, source } => Some(format!(
            "{}: --error-model: {}",
            path.display(),
            uncertainty(source)
        )),
        _ => None,
    }
}

fn read(e: &ReadError) -> Option<String> {
    match e {
        ReadError::Crc {
            path,
            offset,
            stored,
            computed,
        } => Some(format!(
            "{}: chunk at byte {offset}: CRC mismatch (stored {stored:#010x}, computed \
             {computed:#010x}); --skip-corrupt goes on without it",
            path.display()
        )),
        ReadError::Corrupt {
            path,
            offset,
            message,
        } => Some(format!(
            "{}: byte {offset}: {message} (--skip-corrupt goes on without it)",
            path.display()
        )),
        _ => None,
    }
}

fn msa(e: &MsaError) -> String {
    match e {
        MsaError::NoReference => "multi-station analysis needs the reference field: \
                                  --ref-b-total and --ref-dip, or --site and --date"
            .to_string(),
        e => e.to_string(),
    }
}

fn uncertainty(e: &UncertaintyError) -> String {
    match e {
        UncertaintyError::MissingRunValue { model, what } => {
            format!("model {model}: its formulas use {what}; give it (--latitude or --site)")
        }
        UncertaintyError::NoToolface { model, terms } => format!(
            "model {model}: terms {} use the toolface (TF), and a station list has none: \
             --toolface borehole takes the toolface of the hole's own curvature (SPE 67616 \
             Table 3), or process the log, whose stations have their own",
            terms.join(", ")
        ),
        e => e.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use std::path::PathBuf;

    use super::*;

    #[test]
    fn library_errors_get_the_option_that_fixes_them() {
        let e = PipelineError::Msa {
            path: PathBuf::from("run.csv"),
            source: MsaError::NoReference,
        };
        let text = in_cli_words(&e).expect("a hint"); // ok: test
        assert!(text.starts_with("run.csv: --msa: ") && text.contains("--ref-b-total"));
        assert!(
            !e.to_string().contains("--"),
            "the library says no option: {e}"
        );
        let e = ReadError::Corrupt {
            path: PathBuf::from("a.mcap"),
            offset: 12,
            message: "bad zstd".into(),
        };
        assert_eq!(
            in_cli_words(&e).as_deref(),
            Some("a.mcap: byte 12: bad zstd (--skip-corrupt goes on without it)")
        );
        let e = PipelineError::NoStations {
            path: PathBuf::from("x.csv"),
        };
        assert!(in_cli_words(&e).is_some_and(|t| t.contains("--min-still")));
    }
}
