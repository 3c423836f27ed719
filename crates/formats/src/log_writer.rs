//! Writing probe logs in the three formats the reader reads: what `simulate` makes, and
//! what the tests build in memory. MCAP JSON channels carry jsonschema schemas (Foxglove
//! plots them); ROS 2 channels carry the ros2msg definitions a ROS 2 recorder writes.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::{Seek, Write};

use boresight_types::{STANDARD_GRAVITY, Sample};

/// The log formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogFormat {
    /// CSV: `time_s, gx..bz, md_m, temp_c`.
    Csv,
    /// MCAP with JSON messages on `/probe/*`.
    McapJson,
    /// MCAP as a ROS 2 recorder writes it (CDR).
    McapRos2,
}

/// MCAP layout options.
#[derive(Debug, Clone, PartialEq)]
pub struct McapOptions {
    /// Chunk size in bytes (None = no chunks).
    pub chunk_size: Option<u64>,
    /// "zstd", "lz4" or "" (none).
    pub compression: &'static str,
    /// Write the summary and index (a recorder that loses power writes none).
    pub summary: bool,
}

impl Default for McapOptions {
    fn default() -> Self {
        Self {
            chunk_size: Some(256 * 1024),
            compression: "zstd",
            summary: true,
        }
    }
}

#[derive(Debug, thiserror::Error)]
/// A log that could not be written.
pub enum WriteError {
    #[error(transparent)]
    /// The file could not be written.
    Io(#[from] std::io::Error),
    #[error("mcap: {0}")]
    /// The MCAP writer refused a record.
    Mcap(#[from] mcap::McapError),
}

/// The `ros2msg` definition of `sensor_msgs/msg/Imu`, as a ROS 2 recorder writes it.
pub const IMU_SCHEMA: &str = "std_msgs/Header header\n\ngeometry_msgs/Quaternion orientation\nfloat64[9] orientation_covariance # Row major about x, y, z axes\n\ngeometry_msgs/Vector3 angular_velocity\nfloat64[9] angular_velocity_covariance # Row major about x, y, z axes\n\ngeometry_msgs/Vector3 linear_acceleration\nfloat64[9] linear_acceleration_covariance # Row major x, y z\n\n================================================================================\nMSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n\n================================================================================\nMSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n\n================================================================================\nMSG: geometry_msgs/Quaternion\nfloat64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n\n================================================================================\nMSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n";
/// The `ros2msg` definition of `sensor_msgs/msg/MagneticField`.
pub const MAGNETIC_FIELD_SCHEMA: &str = "std_msgs/Header header\n\ngeometry_msgs/Vector3 magnetic_field\n\nfloat64[9] magnetic_field_covariance\n\n================================================================================\nMSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n\n================================================================================\nMSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n\n================================================================================\nMSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n";
/// The `ros2msg` definition of `std_msgs/msg/Float64`.
pub const FLOAT64_SCHEMA: &str = "float64 data\n";
/// The `ros2msg` definition of `sensor_msgs/msg/Temperature`.
pub const TEMPERATURE_SCHEMA: &str = "std_msgs/Header header\n\nfloat64 temperature\n\nfloat64 variance\n\n================================================================================\nMSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n\n================================================================================\nMSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n";

fn xyz_schema(title: &str, unit: &str) -> String {
    format!(
        r#"{{"title":"{title}","type":"object","properties":{{"x":{{"type":"number","description":"{unit}"}},"y":{{"type":"number","description":"{unit}"}},"z":{{"type":"number","description":"{unit}"}}}},"required":["x","y","z"]}}"#
    )
}

/// A CDR writer (little endian, alignment from the end of the encapsulation header).
struct CdrOut(Vec<u8>);

impl CdrOut {
    fn new() -> Self {
        CdrOut(vec![0x00, 0x01, 0x00, 0x00])
    }
    fn align(&mut self, n: usize) {
        while !(self.0.len() - 4).is_multiple_of(n) {
            self.0.push(0);
        }
    }
    fn u32(&mut self, v: u32) {
        self.align(4);
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.align(8);
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn header(&mut self, t_ns: i64, frame: &str) {
        let sec = t_ns.div_euclid(1_000_000_000);
        self.u32(sec as i32 as u32);
        self.u32(t_ns.rem_euclid(1_000_000_000) as u32);
        self.u32(frame.len() as u32 + 1);
        self.0.extend_from_slice(frame.as_bytes());
        self.0.push(0);
    }
}

/// `sensor_msgs/msg/Imu` with `linear_acceleration` = the specific force of `accel_g`.
pub fn imu_cdr(t_ns: i64, accel_g: [f64; 3]) -> Vec<u8> {
    let mut c = CdrOut::new();
    c.header(t_ns, "probe");
    for v in [0.0, 0.0, 0.0, 1.0] {
        c.f64(v);
    }
    for _ in 0..9 {
        c.f64(0.0);
    }
    for _ in 0..3 {
        c.f64(0.0);
    }
    c.f64(-1.0); // angular velocity unknown (REP-145: covariance[0] = -1)
    for _ in 0..8 {
        c.f64(0.0);
    }
    for v in accel_g {
        c.f64(-v * STANDARD_GRAVITY);
    }
    for _ in 0..9 {
        c.f64(0.0);
    }
    c.0
}

/// `sensor_msgs/msg/MagneticField` from nT.
pub fn magnetic_field_cdr(t_ns: i64, nt: [f64; 3]) -> Vec<u8> {
    let mut c = CdrOut::new();
    c.header(t_ns, "probe");
    for v in nt {
        c.f64(v * 1e-9);
    }
    for _ in 0..9 {
        c.f64(0.0);
    }
    c.0
}

/// `std_msgs/msg/Float64` holding `v` (the depth channel: MD in m).
pub fn float64_cdr(v: f64) -> Vec<u8> {
    let mut c = CdrOut::new();
    c.f64(v);
    c.0
}

/// `sensor_msgs/msg/Temperature` of `celsius` at `t_ns`.
pub fn temperature_cdr(t_ns: i64, celsius: f64) -> Vec<u8> {
    let mut c = CdrOut::new();
    c.header(t_ns, "probe");
    c.f64(celsius);
    c.f64(0.0);
    c.0
}

/// One channel's topic, schema and encoding.
struct ChannelSpec {
    topic: &'static str,
    schema_name: &'static str,
    schema_encoding: &'static str,
    schema: String,
    message_encoding: &'static str,
}

fn channel_specs(format: LogFormat) -> [ChannelSpec; 4] {
    match format {
        LogFormat::McapRos2 => [
            ChannelSpec {
                topic: "/imu",
                schema_name: "sensor_msgs/msg/Imu",
                schema_encoding: "ros2msg",
                schema: IMU_SCHEMA.into(),
                message_encoding: "cdr",
            },
            ChannelSpec {
                topic: "/mag",
                schema_name: "sensor_msgs/msg/MagneticField",
                schema_encoding: "ros2msg",
                schema: MAGNETIC_FIELD_SCHEMA.into(),
                message_encoding: "cdr",
            },
            ChannelSpec {
                topic: "/depth",
                schema_name: "std_msgs/msg/Float64",
                schema_encoding: "ros2msg",
                schema: FLOAT64_SCHEMA.into(),
                message_encoding: "cdr",
            },
            ChannelSpec {
                topic: "/temperature",
                schema_name: "sensor_msgs/msg/Temperature",
                schema_encoding: "ros2msg",
                schema: TEMPERATURE_SCHEMA.into(),
                message_encoding: "cdr",
            },
        ],
        _ => [
            ChannelSpec {
                topic: "/probe/accel",
                schema_name: "boresight.Accel",
                schema_encoding: "jsonschema",
                schema: xyz_schema("Accelerometers, gravity convention", "g"),
                message_encoding: "json",
            },
            ChannelSpec {
                topic: "/probe/mag",
                schema_name: "boresight.Mag",
                schema_encoding: "jsonschema",
                schema: xyz_schema("Fluxgates", "nT"),
                message_encoding: "json",
            },
            ChannelSpec {
                topic: "/probe/depth",
                schema_name: "boresight.Depth",
                schema_encoding: "jsonschema",
                schema: r#"{"title":"Measured depth","type":"object","properties":{"md_m":{"type":"number","description":"m"}},"required":["md_m"]}"#.into(),
                message_encoding: "json",
            },
            ChannelSpec {
                topic: "/probe/temperature",
                schema_name: "boresight.Temperature",
                schema_encoding: "jsonschema",
                schema: r#"{"title":"Probe temperature","type":"object","properties":{"celsius":{"type":"number"}},"required":["celsius"]}"#.into(),
                message_encoding: "json",
            },
        ],
    }
}

/// Writes samples as a probe log. Depth and temperature go out only every
/// `slow_every`-th sample (a depth encoder is slower than the sensors).
pub struct LogWriter<W: Write + Seek> {
    format: LogFormat,
    csv: Option<W>,
    mcap: Option<mcap::Writer<W>>,
    channel_ids: [u16; 4],
    slow_every: u64,
    count: u64,
    sequence: u32,
}

impl<W: Write + Seek> std::fmt::Debug for LogWriter<W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LogWriter")
            .field("format", &self.format)
            .finish()
    }
}

impl<W: Write + Seek> LogWriter<W> {
    /// A writer of `format` into `out`: depth and temperature channels when asked for, the slow channels every `slow_every` samples.
    pub fn new(
        out: W,
        format: LogFormat,
        options: &McapOptions,
        with_depth: bool,
        with_temperature: bool,
        slow_every: u64,
    ) -> Result<Self, WriteError> {
        let mut w = Self {
            format,
            csv: None,
            mcap: None,
            channel_ids: [u16::MAX; 4],
            slow_every: slow_every.max(1),
            count: 0,
            sequence: 0,
        };
        if format == LogFormat::Csv {
            let mut out = out;
            let mut header = String::from("time_s,gx,gy,gz,bx,by,bz");
            if with_depth {
                header.push_str(",md_m");
            }
            if with_temperature {
                header.push_str(",temp_c");
            }
            writeln!(out, "{header}")?;
            w.csv = Some(out);
            return Ok(w);
        }
        let compression = match options.compression {
            "zstd" => Some(mcap::Compression::Zstd),
            "lz4" => Some(mcap::Compression::Lz4),
            _ => None,
        };
        let mut writer = mcap::WriteOptions::new()
            .compression(compression)
            .chunk_size(options.chunk_size)
            .use_chunks(options.chunk_size.is_some())
            .emit_summary_records(options.summary)
            .emit_summary_offsets(options.summary)
            .emit_message_indexes(options.summary)
            .emit_chunk_indexes(options.summary)
            .profile(if format == LogFormat::McapRos2 {
                "ros2"
            } else {
                ""
            })
            .library(concat!("boresight ", env!("CARGO_PKG_VERSION")))
            .create(out)?;
        for (k, spec) in channel_specs(format).into_iter().enumerate() {
            if (k == 2 && !with_depth) || (k == 3 && !with_temperature) {
                continue;
            }
            let schema = writer.add_schema(
                spec.schema_name,
                spec.schema_encoding,
                spec.schema.as_bytes(),
            )?;
            w.channel_ids[k] =
                writer.add_channel(schema, spec.topic, spec.message_encoding, &BTreeMap::new())?;
        }
        w.mcap = Some(writer);
        Ok(w)
    }

    /// Writes one sample (the slow channels every `slow_every`-th).
    pub fn write(&mut self, s: &Sample) -> Result<(), WriteError> {
        let slow = self.count.is_multiple_of(self.slow_every);
        self.count += 1;
        if let Some(out) = self.csv.as_mut() {
            let mut line = format!(
                "{},{},{},{},{},{},{}",
                s.t_ns as f64 * 1e-9,
                s.accel[0],
                s.accel[1],
                s.accel[2],
                s.mag[0],
                s.mag[1],
                s.mag[2]
            );
            if let Some(md) = s.md {
                let _ = write!(line, ",{md}");
            }
            if let Some(t) = s.temp {
                let _ = write!(line, ",{t}");
            }
            writeln!(out, "{line}")?;
            return Ok(());
        }
        let ros = self.format == LogFormat::McapRos2;
        let (a, m) = (s.accel, s.mag);
        let mut messages: Vec<(usize, Vec<u8>)> = vec![
            (
                0,
                if ros {
                    imu_cdr(s.t_ns, a)
                } else {
                    format!(r#"{{"x":{},"y":{},"z":{}}}"#, a[0], a[1], a[2]).into_bytes()
                },
            ),
            (
                1,
                if ros {
                    magnetic_field_cdr(s.t_ns, m)
                } else {
                    format!(r#"{{"x":{},"y":{},"z":{}}}"#, m[0], m[1], m[2]).into_bytes()
                },
            ),
        ];
        if slow {
            if let Some(md) = s.md {
                messages.push((
                    2,
                    if ros {
                        float64_cdr(md)
                    } else {
                        format!(r#"{{"md_m":{md}}}"#).into_bytes()
                    },
                ));
            }
            if let Some(t) = s.temp {
                messages.push((
                    3,
                    if ros {
                        temperature_cdr(s.t_ns, t)
                    } else {
                        format!(r#"{{"celsius":{t}}}"#).into_bytes()
                    },
                ));
            }
        }
        let writer = self
            .mcap
            .as_mut()
            .ok_or_else(|| std::io::Error::other("writer finished"))?;
        for (k, data) in messages {
            let channel_id = self.channel_ids[k];
            if channel_id == u16::MAX {
                continue;
            }
            self.sequence += 1;
            let t = u64::try_from(s.t_ns).unwrap_or(0);
            writer.write_to_known_channel(
                &mcap::records::MessageHeader {
                    channel_id,
                    sequence: self.sequence,
                    log_time: t,
                    publish_time: t,
                },
                &data,
            )?;
        }
        Ok(())
    }

    /// Finishes the file (summary and footer, unless told not to) and returns the output.
    pub fn finish(mut self) -> Result<W, WriteError> {
        if let Some(mut out) = self.csv.take() {
            out.flush()?;
            return Ok(out);
        }
        let mut writer = self
            .mcap
            .take()
            .ok_or_else(|| std::io::Error::other("writer finished"))?;
        writer.finish()?;
        Ok(writer.into_inner())
    }
}
