//! The ROS 2 CDR decoder: every message type the reader decodes, and the schema check.
#![no_main]

use boresight_reader::cdr;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = cdr::imu_linear_acceleration(data);
    let _ = cdr::magnetic_field(data);
    let _ = cdr::float64(data);
    let _ = cdr::temperature(data);
    if let Ok(text) = std::str::from_utf8(data) {
        for schema in [
            "sensor_msgs/msg/Imu",
            "sensor_msgs/msg/MagneticField",
            "std_msgs/msg/Float64",
        ] {
            let _ = cdr::check_schema(schema, text);
        }
    }
});
