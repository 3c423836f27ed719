//! Station readings (what `solve` reads).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = boresight_formats::station_readings("fuzz.csv".as_ref(), data, 1.0);
});
