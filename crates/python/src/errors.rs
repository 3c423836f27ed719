//! Python exceptions, one class per kind of failure, each with the library's message (the
//! file, line, term or value at fault): `BoresightError` and under it `InputError` (a file
//! or table that cannot be read or surveyed), `ModelError` (an error model unknown, not
//! supported or failing) and `SetupError` (settings that contradict each other or the
//! physics).

use boresight_formats::FormatError;
use boresight_pipeline::{ModelError as LibraryModelError, PipelineError, SetupError as Setup};
use pyo3::PyErr;
use pyo3::create_exception;
use pyo3::exceptions::PyException;

create_exception!(
    _boresight,
    BoresightError,
    PyException,
    "Every error of boresight."
);
create_exception!(
    _boresight,
    InputError,
    BoresightError,
    "A log, survey or table that cannot be read, or whose stations make no trajectory."
);
create_exception!(
    _boresight,
    ModelError,
    BoresightError,
    "An error model that is unknown, not supported, or fails on this survey."
);
create_exception!(
    _boresight,
    SetupError,
    BoresightError,
    "Settings that contradict each other or the physics (a dip beyond 90°, a model that needs a field not given)."
);

/// A pipeline error as the exception of its kind.
pub fn pipeline(e: PipelineError) -> PyErr {
    let text = e.to_string();
    match e {
        PipelineError::Setup(_) => SetupError::new_err(text),
        PipelineError::Uncertainty(_) | PipelineError::LogUncertainty { .. } => {
            ModelError::new_err(text)
        }
        _ => InputError::new_err(text),
    }
}

/// A file-format error: bad input.
pub fn format(e: FormatError) -> PyErr {
    InputError::new_err(e.to_string())
}

/// A set-up error.
pub fn setup(e: Setup) -> PyErr {
    SetupError::new_err(e.to_string())
}

/// An error model that cannot be used.
pub fn model(e: LibraryModelError) -> PyErr {
    ModelError::new_err(e.to_string())
}

/// Bad input given as a table.
pub fn input(text: impl Into<String>) -> PyErr {
    InputError::new_err(text.into())
}

/// A bad argument value: a `ValueError`, as Python's own functions raise.
pub fn argument(text: impl Into<String>) -> PyErr {
    pyo3::exceptions::PyValueError::new_err(text.into())
}
