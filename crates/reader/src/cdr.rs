//! ROS 2 CDR (XCDR1, as rmw_fastrtps writes it) for the few messages a probe log needs.
//!
//! A payload starts with a 4-byte encapsulation header (`00 01` little endian, `00 00` big
//! endian, then two option bytes); every primitive is aligned to its size, counted from
//! the end of that header. Only the fields the tool uses are read; the layout is fixed by
//! the message definition, which the reader checks in the schema before trusting it.

/// Why a payload could not be read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CdrError(pub String);

/// A cursor over one CDR payload.
#[derive(Debug)]
pub struct Cdr<'a> {
    data: &'a [u8],
    /// Position relative to the end of the encapsulation header.
    pos: usize,
    little: bool,
}

impl<'a> Cdr<'a> {
    /// A reader of one CDR payload: its encapsulation header checked (little endian only).
    pub fn new(payload: &'a [u8]) -> Result<Self, CdrError> {
        let header = payload.get(..4).ok_or_else(|| {
            CdrError(format!(
                "{} bytes: shorter than the CDR header",
                payload.len()
            ))
        })?;
        let little = match (header[0], header[1]) {
            (0x00, 0x01) => true,
            (0x00, 0x00) => false,
            // Parameter lists (PL_CDR BE/LE): members come as id-length pairs, not in the
            // fixed layout read here. Refused rather than misread.
            (0x00, b @ (0x02 | 0x03)) => {
                return Err(CdrError(format!(
                    "PL_CDR encapsulation 00 {b:02x} (parameter list): only plain CDR (00 00, 00 01) is read"
                )));
            }
            (a, b) => {
                return Err(CdrError(format!(
                    "unknown CDR encapsulation {a:02x} {b:02x}"
                )));
            }
        };
        Ok(Self {
            data: &payload[4..],
            pos: 0,
            little,
        })
    }

    fn align(&mut self, n: usize) {
        self.pos = self.pos.div_ceil(n) * n;
    }

    fn take<const N: usize>(&mut self) -> Result<[u8; N], CdrError> {
        self.align(N);
        let bytes = self.data.get(self.pos..self.pos + N).ok_or_else(|| {
            CdrError(format!(
                "payload ends at byte {} of {}",
                self.pos + 4,
                self.pos + 4 + N
            ))
        })?;
        self.pos += N;
        let mut out = [0u8; N];
        out.copy_from_slice(bytes);
        Ok(out)
    }

    /// The next `uint32`, aligned.
    pub fn u32(&mut self) -> Result<u32, CdrError> {
        let b = self.take::<4>()?;
        Ok(if self.little {
            u32::from_le_bytes(b)
        } else {
            u32::from_be_bytes(b)
        })
    }

    /// The next `float64`, aligned.
    pub fn f64(&mut self) -> Result<f64, CdrError> {
        let b = self.take::<8>()?;
        Ok(if self.little {
            f64::from_le_bytes(b)
        } else {
            f64::from_be_bytes(b)
        })
    }

    /// Skips `n` f64 values (aligned).
    pub fn skip_f64(&mut self, n: usize) -> Result<(), CdrError> {
        self.align(8);
        let end = self.pos + 8 * n;
        if end > self.data.len() {
            return Err(CdrError(format!(
                "payload ends at byte {} of {}",
                self.data.len() + 4,
                end + 4
            )));
        }
        self.pos = end;
        Ok(())
    }

    /// Skips a string: u32 length (with the NUL), then the bytes.
    pub fn skip_string(&mut self) -> Result<(), CdrError> {
        let n = self.u32()? as usize;
        let end = self
            .pos
            .checked_add(n)
            .filter(|e| *e <= self.data.len())
            .ok_or_else(|| CdrError(format!("string of {n} bytes runs past the payload")))?;
        self.pos = end;
        Ok(())
    }

    /// `std_msgs/Header`: stamp (int32 sec, uint32 nanosec), frame_id.
    pub fn skip_header(&mut self) -> Result<(), CdrError> {
        self.u32()?;
        self.u32()?;
        self.skip_string()
    }

    /// A `geometry_msgs/Vector3`: three `float64`.
    pub fn vector3(&mut self) -> Result<[f64; 3], CdrError> {
        Ok([self.f64()?, self.f64()?, self.f64()?])
    }
}

/// `sensor_msgs/msg/Imu` -> `linear_acceleration` (m/s², specific force).
pub fn imu_linear_acceleration(payload: &[u8]) -> Result<[f64; 3], CdrError> {
    let mut c = Cdr::new(payload)?;
    c.skip_header()?;
    c.skip_f64(4 + 9 + 3 + 9)?; // orientation, its covariance, angular_velocity, its covariance
    c.vector3()
}

/// `sensor_msgs/msg/MagneticField` -> `magnetic_field` (tesla).
pub fn magnetic_field(payload: &[u8]) -> Result<[f64; 3], CdrError> {
    let mut c = Cdr::new(payload)?;
    c.skip_header()?;
    c.vector3()
}

/// `std_msgs/msg/Float64` -> `data`.
pub fn float64(payload: &[u8]) -> Result<f64, CdrError> {
    Cdr::new(payload)?.f64()
}

/// `sensor_msgs/msg/Temperature` -> `temperature` (°C).
pub fn temperature(payload: &[u8]) -> Result<f64, CdrError> {
    let mut c = Cdr::new(payload)?;
    c.skip_header()?;
    c.f64()
}

/// The lines a ros2msg schema must hold for the fixed layout above to be right.
pub fn expected_fields(schema_name: &str) -> &'static [&'static str] {
    match schema_name {
        "sensor_msgs/msg/Imu" => &[
            "std_msgs/Header header",
            "geometry_msgs/Quaternion orientation",
            "float64[9] orientation_covariance",
            "geometry_msgs/Vector3 angular_velocity",
            "float64[9] angular_velocity_covariance",
            "geometry_msgs/Vector3 linear_acceleration",
        ],
        "sensor_msgs/msg/MagneticField" => &[
            "std_msgs/Header header",
            "geometry_msgs/Vector3 magnetic_field",
        ],
        "std_msgs/msg/Float64" => &["float64 data"],
        "sensor_msgs/msg/Temperature" => &["std_msgs/Header header", "float64 temperature"],
        _ => &[],
    }
}

/// Checks a ros2msg schema text: every expected field line, in order, and nothing before
/// the first of them (the fields the tool skips must be the ones it expects).
pub fn check_schema(schema_name: &str, text: &str) -> Result<(), String> {
    let lines: Vec<String> = text
        .lines()
        .map(|l| {
            l.split('#')
                .next()
                .unwrap_or("")
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" ")
        })
        .take_while(|l| !l.starts_with("=="))
        .filter(|l| !l.is_empty() && !l.contains('='))
        .collect();
    let expected = expected_fields(schema_name);
    if expected.is_empty() {
        return Err(format!("no known layout for {schema_name}"));
    }
    for (k, want) in expected.iter().enumerate() {
        let normalized = |l: &str| {
            l.replace("Header header", "std_msgs/Header header")
                .replace("std_msgs/std_msgs/", "std_msgs/")
        };
        match lines.get(k) {
            Some(l) if normalized(l) == normalized(want) => {}
            Some(l) => {
                return Err(format!(
                    "field {} is '{l}', where {schema_name} has '{want}'",
                    k + 1
                ));
            }
            None => return Err(format!("the schema lacks '{want}'")),
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A Float64 by hand: header, then the f64 aligned to 8 after the header.
    #[test]
    fn float64_little_and_big_endian() {
        let mut le = vec![0, 1, 0, 0];
        le.extend_from_slice(&1234.5f64.to_le_bytes());
        assert_eq!(float64(&le), Ok(1234.5));
        let mut be = vec![0, 0, 0, 0];
        be.extend_from_slice(&1234.5f64.to_be_bytes());
        assert_eq!(float64(&be), Ok(1234.5));
        assert!(float64(&le[..7]).is_err());
        assert!(float64(&[7, 7, 0, 0]).is_err());
    }

    /// Parameter-list encapsulations are refused, not decoded as plain CDR.
    #[test]
    fn pl_cdr_is_refused() {
        for kind in [2u8, 3] {
            let mut p = vec![0, kind, 0, 0];
            p.extend_from_slice(&1234.5f64.to_le_bytes());
            let e = float64(&p).expect_err("PL_CDR");
            assert!(
                e.0.starts_with(&format!("PL_CDR encapsulation 00 0{kind}")),
                "{}",
                e.0
            );
        }
    }

    #[test]
    fn magnetic_field_after_a_header_with_frame_id() {
        let mut p = vec![0, 1, 0, 0];
        p.extend_from_slice(&7i32.to_le_bytes()); // sec
        p.extend_from_slice(&9u32.to_le_bytes()); // nanosec
        p.extend_from_slice(&4u32.to_le_bytes()); // "mag\0"
        p.extend_from_slice(b"mag\0");
        // 16 bytes so far: aligned for the f64s.
        for v in [1.5e-5, -2.5e-6, 4.0e-5] {
            p.extend_from_slice(&f64::to_le_bytes(v));
        }
        assert_eq!(magnetic_field(&p), Ok([1.5e-5, -2.5e-6, 4.0e-5]));
        // frame_id "ab\0" (3 bytes) leaves the f64s to be padded to 8.
        let mut q = vec![0, 1, 0, 0];
        q.extend_from_slice(&[0; 8]);
        q.extend_from_slice(&3u32.to_le_bytes());
        q.extend_from_slice(b"ab\0");
        q.extend_from_slice(&[0; 1]); // pad from 15 to 16
        for v in [1.0, 2.0, 3.0] {
            q.extend_from_slice(&f64::to_le_bytes(v));
        }
        assert_eq!(magnetic_field(&q), Ok([1.0, 2.0, 3.0]));
    }

    #[test]
    fn schema_checks() {
        let imu = "std_msgs/Header header\ngeometry_msgs/Quaternion orientation\nfloat64[9] orientation_covariance # row major\ngeometry_msgs/Vector3 angular_velocity\nfloat64[9] angular_velocity_covariance\ngeometry_msgs/Vector3 linear_acceleration\nfloat64[9] linear_acceleration_covariance\n================================================================================\nMSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n";
        assert_eq!(check_schema("sensor_msgs/msg/Imu", imu), Ok(()));
        let wrong = imu.replace("geometry_msgs/Vector3 angular_velocity\n", "");
        assert!(check_schema("sensor_msgs/msg/Imu", &wrong).is_err());
        assert_eq!(
            check_schema("std_msgs/msg/Float64", "float64 data\n"),
            Ok(())
        );
        assert!(check_schema("std_msgs/msg/Float64", "int32 data\n").is_err());
    }
}
