//! The CLI, end to end, through the built binary (assert_cmd).

mod calibrate;
mod clearance;
mod continuous;
mod defects;
mod docs;
mod errors;
mod first_hour;
mod fuzz_regressions;
mod las;
mod msa;
mod own_uncertainty;
mod plot;
mod process;
mod scan;
mod solve;
mod trajectory;
mod uncertainty;
mod util;
mod well;
