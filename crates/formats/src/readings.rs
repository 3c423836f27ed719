//! Station readings already averaged (`boresight solve`'s input): md, gx, gy, gz (g),
//! bx, by, bz (nT) and an optional temp_c, through the one delimited-text reader.

use std::path::Path;

use boresight_reader::delimited::Delimited;
use boresight_types::StationReading;

use crate::error::{FormatError, Result};

/// Reads the station readings of a CSV file; the accelerometer columns are multiplied by
/// `accel_to_g`.
pub fn read_station_readings(path: &Path, accel_to_g: f64) -> Result<Vec<StationReading>> {
    let bytes = std::fs::read(path).map_err(|e| FormatError::io(path, e))?;
    station_readings(path, &bytes, accel_to_g)
}

/// The station readings of a CSV text (`path` names it in errors).
pub fn station_readings(path: &Path, bytes: &[u8], accel_to_g: f64) -> Result<Vec<StationReading>> {
    let text = |e| FormatError::text(path, e);
    let Some(reader) = Delimited::new(bytes).map_err(text)? else {
        return Err(FormatError::invalid(path, "empty file (no header)"));
    };
    let mut idx = [0usize; 7];
    for (slot, name) in idx
        .iter_mut()
        .zip(["md", "gx", "gy", "gz", "bx", "by", "bz"])
    {
        *slot = reader.find(name).ok_or_else(|| {
            FormatError::invalid(
                path,
                format!(
                    "no column '{name}' (the header has: {})",
                    reader.names().join(", ")
                ),
            )
        })?;
    }
    let temp = reader.find("temp_c");
    let mut stations = Vec::new();
    reader
        .for_each_row(&mut |row| {
            let mut v = [0.0; 7];
            for (slot, &i) in v.iter_mut().zip(&idx) {
                *slot = row.number(i)?;
            }
            let [md, gx, gy, gz, bx, by, bz] = v;
            stations.push(StationReading {
                md,
                accel: [gx * accel_to_g, gy * accel_to_g, gz * accel_to_g],
                mag: [bx, by, bz],
                temp: temp.map_or(Ok(None), |i| row.optional_number(i))?,
            });
            Ok(())
        })
        .map_err(text)?;
    if stations.is_empty() {
        return Err(FormatError::invalid(path, "no station rows"));
    }
    Ok(stations)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn readings_follow_the_shared_rules() {
        let p = Path::new("raw.csv");
        let text = "\u{feff}# stations\nmd;gx;gy;gz;bx;by;bz;temp_c\n100;0;0;1;20000;0;40000;\n130;0;0.1;1;20000;1;40000;41.5\n";
        let got = station_readings(p, text.as_bytes(), 1.0).expect("readings"); // ok: test
        assert_eq!(got.len(), 2);
        assert_eq!(
            (got[0].md, got[0].temp, got[1].temp),
            (100.0, None, Some(41.5))
        );
        assert_eq!(got[1].accel, [0.0, 0.1, 1.0]);
        let e = station_readings(p, b"md,gx,gy,gz,bx,by,bz\n1,0,0,1,abc,0,0\n", 1.0)
            .expect_err("bad cell");
        assert_eq!(
            e.to_string(),
            "raw.csv: line 2, column 'bx': 'abc' is not a finite number"
        );
        let e = station_readings(p, b"md,gx,gy,gz,bx,by\n", 1.0).expect_err("no bz");
        assert!(e.to_string().contains("no column 'bz'"), "{e}");
        let e = station_readings(p, b"md,gx,gy,gz,bx,by,bz\n", 1.0).expect_err("no rows");
        assert_eq!(e.to_string(), "raw.csv: no station rows");
    }
}
