//! The CLI, end to end, through the built binary (assert_cmd).

mod errors;
mod process;
mod solve;
mod trajectory;
mod util;
