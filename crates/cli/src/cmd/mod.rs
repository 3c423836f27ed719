//! One module per subcommand: `Args` (clap), `run` (I/O and wiring) and pure functions
//! that build the output table, so that tests can call them without files.

pub mod calibrate;
pub mod check;
pub mod clearance;
pub mod inspect;
pub mod models;
pub mod plot;
pub mod process;
pub mod scan;
pub mod shell;
pub mod simulate;
pub mod solve;
pub mod trajectory;
pub mod well;
