//! MCAP logs, indexed or linear, chunked or not, JSON or ROS 2 CDR: read, find stations,
//! solve, inspect.
#![no_main]

mod common;

libfuzzer_sys::fuzz_target!(|data: &[u8]| common::run_log("fuzz.mcap", data));
