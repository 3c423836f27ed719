//! CSV logs: read, find stations, solve, inspect.
#![no_main]

mod common;

libfuzzer_sys::fuzz_target!(|data: &[u8]| common::run_log("fuzz.csv", data));
