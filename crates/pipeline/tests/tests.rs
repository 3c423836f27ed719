//! One test binary for the pipeline crate.

mod calibrate;
mod process;
