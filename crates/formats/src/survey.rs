//! Reading a station list (md, inc, azi) for `trajectory` (docs/reference/formats.md#surveys-trajectory-clearance-checks-golden-file).
//!
//! CSV goes through the project's one delimited-text reader
//! ([`boresight_reader::delimited`]): read whole, cut into pieces at line ends and read
//! in parallel, a plain line's numbers in one walk, because a million-station survey
//! should read in tens of milliseconds. Parquet and JSON go through the table reader.

use std::path::{Path, PathBuf};

use boresight_reader::delimited::Delimited;
use boresight_types::Units;

use crate::error::{FormatError, Result};
use crate::read::{read_table, table_from_bytes};
use crate::table::{Table, TableFormat, Values};

/// The three columns, in degrees and the file's length unit, and where the well starts.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SurveyColumns {
    /// Measured depths.
    pub md: Vec<f64>,
    /// Inclinations, degrees.
    pub inc: Vec<f64>,
    /// Azimuths, degrees.
    pub azi: Vec<f64>,
    /// Where the rows came from, to name a row's line in an error.
    pub rows: RowSource,
    /// The length unit the file declares (WITSML's `uom`, the `units` metadata of a
    /// Parquet file this tool wrote); `None` for CSV and JSON, whose numbers are taken to
    /// be in the run's unit.
    pub units: Option<Units>,
    /// The first station's TVD, north and east, when the file lists them (`tvd`,
    /// `north`/`ns`/`dispNs`, `east`/`ew`/`dispEw`, any case; never a grid's
    /// `Northing`/`Easting`): where the well is tied in. In the same unit as `md`.
    pub slot: Option<[f64; 3]>,
    /// The field the file's header says the survey was made in (a LAS file's `MFLD`,
    /// `MDIP`, `MDEC`, ...), for a run that is not given it.
    pub field: HeaderField,
    /// Whether the file says what unit its angles are in (a header's `inc (deg)`, WITSML's
    /// and LAS's units); a file that does not is read as degrees.
    pub angles_declared: bool,
}

/// What a survey file's header says of the field it was made in: nT and degrees, each
/// when present.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct HeaderField {
    /// Total magnetic field, nT (`MFLD`).
    pub b_total_nt: Option<f64>,
    /// Magnetic dip, degrees (`MDIP`).
    pub dip_deg: Option<f64>,
    /// Declination, degrees east (`MDEC`).
    pub declination_deg: Option<f64>,
    /// Grid convergence, degrees (`GRDC`).
    pub grid_convergence_deg: Option<f64>,
    /// Latitude of the site, degrees (`LATI`).
    pub latitude_deg: Option<f64>,
    /// Longitude of the site, degrees (`LONG`).
    pub longitude_deg: Option<f64>,
}

impl HeaderField {
    /// The values of a table's `las_*` metadata.
    fn of(table: &Table) -> Self {
        let number = |key: &str| table.meta(key).and_then(|v| v.parse::<f64>().ok());
        HeaderField {
            b_total_nt: number("las_b_total_nt"),
            dip_deg: number("las_dip_deg"),
            declination_deg: number("las_declination_deg"),
            grid_convergence_deg: number("las_grid_convergence_deg"),
            latitude_deg: number("las_latitude_deg"),
            longitude_deg: number("las_longitude_deg"),
        }
    }
}

/// How row numbers map to lines of the file, worked out only when an error needs it
/// (a million-row survey should not carry a million line numbers).
#[derive(Debug, Clone, Default, PartialEq)]
pub enum RowSource {
    /// Row r is the r-th data row after the header of this CSV file.
    Csv(PathBuf),
    /// Row r is record r + 1 (Parquet, JSON).
    #[default]
    Records,
    /// Row r is on line `lines[r]` of the file (LAS).
    Lines(Vec<u32>),
}

impl SurveyColumns {
    /// Converts the MDs and the slot together, from the unit the file declares to `units`
    /// (the one conversion path of a survey's lengths); the declared unit when there was
    /// something to convert.
    pub fn convert_to(&mut self, units: Units) -> Option<Units> {
        let declared = self.units.filter(|u| *u != units)?;
        let factor = declared.factor_to(units);
        self.md.iter_mut().for_each(|md| *md *= factor);
        if let Some(slot) = &mut self.slot {
            slot.iter_mut().for_each(|v| *v *= factor);
        }
        self.units = Some(units);
        Some(declared)
    }

    /// Whether every angle lies where radians would (inclinations within 0..π, azimuths
    /// within 0..2π) in a file that does not say its angle unit: a survey in radians read
    /// as degrees gives a well that barely leaves the vertical, so the reader says so.
    pub fn looks_like_radians(&self) -> bool {
        !self.angles_declared
            && self.inc.len() >= 2
            && self
                .inc
                .iter()
                .all(|i| (0.0..=std::f64::consts::PI).contains(i))
            && self
                .azi
                .iter()
                .all(|a| (0.0..=std::f64::consts::TAU).contains(a))
            && self.inc.iter().chain(&self.azi).any(|x| *x > 0.0)
    }

    /// "line N" (CSV) or "record N" of row `r`.
    pub fn place_of_row(&self, r: usize) -> String {
        let line = match &self.rows {
            RowSource::Records => return format!("record {}", r + 1),
            RowSource::Lines(lines) => lines.get(r).map(|l| *l as usize),
            RowSource::Csv(path) => std::fs::read(path).ok().and_then(|bytes| {
                Delimited::new(&bytes)
                    .ok()
                    .flatten()
                    .and_then(|d| d.line_of_row(r))
            }),
        };
        line.map_or_else(|| format!("row {}", r + 1), |l| format!("line {l}"))
    }
}

const ROLES: [(&str, &[&str]); 3] = [
    ("md", &["md", "depth", "measured_depth"]),
    ("inc", &["inc", "incl", "inclination", "devi"]),
    ("azi", &["azi", "az", "azimuth", "azim"]),
];

/// A header name reduced to compare with the aliases: lower case, units in brackets and a
/// `_deg`/`_m`/`_ft` or `_true`/`_grid` suffix removed (`Measured Depth ( ft )` ->
/// `measured_depth`, `azi_true_deg` -> `azi`).
fn normalized(name: &str) -> String {
    let mut out = String::new();
    let mut depth = 0;
    for c in name.chars() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth = (depth - 1).max(0),
            _ if depth == 0 => out.push(c.to_ascii_lowercase()),
            _ => {}
        }
    }
    let mut s = out.split_whitespace().collect::<Vec<_>>().join("_");
    for suffix in ["_deg", "_rad", "_m", "_ft"] {
        if let Some(t) = s.strip_suffix(suffix) {
            s = t.to_string();
        }
    }
    for suffix in ["_true", "_grid", "_magnetic"] {
        if let Some(t) = s.strip_suffix(suffix) {
            s = t.to_string();
        }
    }
    s
}

/// A unit that a header name states, in brackets or as a suffix (`Measured Depth ( ft )`,
/// `inc [rad]`, `md_m`, `azi_deg`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Stated {
    /// A length unit.
    Length(Units),
    /// Degrees.
    Degrees,
    /// Radians.
    Radians,
}

/// The unit `name` states, when it states one this reader knows; a bracket that holds
/// anything else (`MD (RKB)`) states none.
fn stated_unit(name: &str) -> Option<Stated> {
    let lower = name.trim().to_ascii_lowercase();
    let inside = lower.find(['(', '[']).and_then(|open| {
        let rest = &lower[open + 1..];
        rest.find([')', ']'])
            .map(|close| rest[..close].trim().to_string())
    });
    let word = match inside {
        Some(w) => w,
        None => lower.rsplit_once('_').map(|(_, w)| w.to_string())?,
    };
    unit_word(&word)
}

/// The unit a word names (a header's bracket, a units row's cell), any case.
fn unit_word(word: &str) -> Option<Stated> {
    if let Some(units) = Units::from_symbol(word) {
        return Some(Stated::Length(units));
    }
    match word.trim().to_ascii_lowercase().as_str() {
        "deg" | "degree" | "degrees" | "°" | "dega" => Some(Stated::Degrees),
        "rad" | "radian" | "radians" => Some(Stated::Radians),
        _ => None,
    }
}

/// The header's units applied to the three columns: the MD column's length unit returned
/// (converted later with the slot, [`SurveyColumns::convert_to`]), angles stated in radians
/// converted to degrees here; and whether either angle column stated its unit.
fn apply_header_units(
    names: &[String],
    units_row: Option<&[String]>,
    idx: [usize; 3],
    inc: &mut [f64],
    azi: &mut [f64],
) -> (Option<Units>, bool) {
    let stated_unit = |i: usize| {
        stated_unit(&names[i])
            .or_else(|| units_row.and_then(|u| u.get(i)).and_then(|w| unit_word(w)))
    };
    let units = match stated_unit(idx[0]) {
        Some(Stated::Length(u)) => Some(u),
        _ => None,
    };
    let mut declared = false;
    for (k, column) in [(1, inc), (2, azi)] {
        match stated_unit(idx[k]) {
            Some(Stated::Radians) => {
                column.iter_mut().for_each(|x| *x = x.to_degrees());
                declared = true;
            }
            Some(Stated::Degrees) => declared = true,
            _ => {}
        }
    }
    (units, declared)
}

/// The index of each role's column: an exact alias first, else a normalized one.
fn find_columns(path: &Path, names: &[String]) -> Result<[usize; 3]> {
    let mut found = [0usize; 3];
    for (k, (role, aliases)) in ROLES.iter().enumerate() {
        let exact: Vec<usize> = (0..names.len())
            .filter(|&i| {
                aliases
                    .iter()
                    .any(|a| names[i].trim().eq_ignore_ascii_case(a))
            })
            .collect();
        let loose: Vec<usize> = (0..names.len())
            .filter(|&i| aliases.contains(&normalized(&names[i]).as_str()))
            .collect();
        found[k] = match (exact.as_slice(), loose.as_slice()) {
            ([i, ..], _) => *i,
            ([], [i]) => *i,
            ([], [a, b, ..]) => {
                return Err(FormatError::invalid(
                    path,
                    format!(
                        "both '{}' and '{}' could be the {role} column; rename one",
                        names[*a], names[*b]
                    ),
                ));
            }
            ([], []) => {
                return Err(FormatError::invalid(
                    path,
                    format!(
                        "no {role} column (looked for {}; the header has: {})",
                        aliases.join(", "),
                        names.join(", ")
                    ),
                ));
            }
        };
    }
    Ok(found)
}

/// Reads a survey: CSV, JSON (a list of records) or Parquet, by extension.
pub fn read_survey(path: &Path) -> Result<SurveyColumns> {
    match survey_format(path)? {
        TableFormat::Csv => {
            let bytes = boresight_reader::read_file(path)?;
            parse_csv(path, &bytes)
        }
        _ => from_table(path, read_table(path)?),
    }
}

/// The survey held in `bytes`, in the format that `path`'s extension names (`path` names
/// it in errors). No I/O: what the fuzz targets call.
pub fn survey_from_bytes(path: &Path, bytes: Vec<u8>) -> Result<SurveyColumns> {
    match survey_format(path)? {
        TableFormat::Csv => parse_csv(path, &bytes),
        _ => from_table(path, table_from_bytes(path, bytes)?),
    }
}

/// The survey held in a table already read (a caller's Arrow table, say): its md, inc and
/// azi columns by the same aliases as a file's, its metadata's `units`, its first row's
/// position. `name` names it in errors.
pub fn survey_from_table(name: &Path, table: Table) -> Result<SurveyColumns> {
    from_table(name, table)
}

fn survey_format(path: &Path) -> Result<TableFormat> {
    TableFormat::from_path(path).map_err(|_| {
        FormatError::invalid(
            path,
            "unknown survey format (a .csv, .parquet, .json, .xml (WITSML) or .las (LAS 2.0) file)",
        )
    })
}

pub(crate) fn from_table(path: &Path, table: Table) -> Result<SurveyColumns> {
    let names: Vec<String> = table.columns.iter().map(|(n, _)| n.clone()).collect();
    let idx = find_columns(path, &names)?;
    let column = |k: usize| -> Result<Vec<f64>> {
        let (name, values) = &table.columns[idx[k]];
        let v = values
            .as_f64()
            .ok_or_else(|| FormatError::invalid(path, format!("column '{name}' is not numeric")))?;
        if let Some(row) = v.iter().position(|x| x.is_nan())
            && matches!(values, Values::OptF64(_) | Values::F64(_))
        {
            return Err(FormatError::invalid(
                path,
                format!("row {}: column '{name}' is empty or not a number", row + 1),
            ));
        }
        Ok(v)
    };
    let (mut inc, mut azi) = (column(1)?, column(2)?);
    let (header_units, header_angles) = apply_header_units(&names, None, idx, &mut inc, &mut azi);
    let declared = match table.meta("units") {
        Some("m") => Some(Units::M),
        Some("ft") => Some(Units::Ft),
        _ => None,
    };
    // A file that declares its unit in its metadata (WITSML's uom, LAS's curves, this
    // tool's Parquet) declares its angles' too.
    let angles_declared = header_angles || declared.is_some();
    Ok(SurveyColumns {
        md: column(0)?,
        inc,
        azi,
        rows: match table.extra.iter().find(|(n, _)| n == "line") {
            Some((_, Values::U32(lines))) => RowSource::Lines(lines.clone()),
            _ => RowSource::Records,
        },
        units: declared.or(header_units),
        slot: table_slot(path, &table)?,
        field: HeaderField::of(&table),
        angles_declared,
    })
}

/// The columns of a slot, each by its aliases: local offsets from the well's reference,
/// never map coordinates (a listing's `Northing`/`Easting` are a grid's, in another frame
/// and often another unit).
const SLOT: [&[&str]; 3] = [
    &["tvd", "true_vertical_depth"],
    &["north", "ns", "dispns", "n"],
    &["east", "ew", "dispew", "e"],
];

/// Whether a header name is one of `aliases`.
fn is_one_of(name: &str, aliases: &[&str]) -> bool {
    let n = normalized(name);
    aliases
        .iter()
        .any(|a| name.trim().eq_ignore_ascii_case(a) || n == *a)
}

fn table_slot(path: &Path, table: &Table) -> Result<Option<[f64; 3]>> {
    let first = |aliases: &[&str]| -> Result<Option<f64>> {
        let Some((name, values)) = table.columns.iter().find(|(n, _)| is_one_of(n, aliases)) else {
            return Ok(None);
        };
        let v = values
            .as_f64()
            .ok_or_else(|| FormatError::invalid(path, format!("column '{name}' is not numeric")))?;
        match v.first() {
            Some(x) if x.is_finite() => Ok(Some(*x)),
            Some(_) => Err(FormatError::invalid(
                path,
                format!("row 1: column '{name}' is empty or not a number"),
            )),
            None => Ok(None),
        }
    };
    let [tvd, north, east] = [first(SLOT[0])?, first(SLOT[1])?, first(SLOT[2])?];
    Ok(match (tvd, north, east) {
        (Some(t), Some(n), Some(e)) => Some([t, n, e]),
        _ => None,
    })
}

fn csv_slot(path: &Path, bytes: &[u8]) -> Result<Option<[f64; 3]>> {
    let text = |e| FormatError::text(path, e);
    let Some(reader) = Delimited::new(bytes).map_err(text)? else {
        return Ok(None);
    };
    let find = |aliases: &[&str]| reader.names().iter().position(|n| is_one_of(n, aliases));
    let (Some(t), Some(n), Some(e)) = (find(SLOT[0]), find(SLOT[1]), find(SLOT[2])) else {
        return Ok(None);
    };
    let mut slot = None;
    // The walk stops at the first row: its visit hands back the sentinel error `stop`.
    let stop = "the first row was read";
    let walked = reader.for_each_row(&mut |row| {
        let value = |i: usize| -> std::result::Result<f64, _> {
            row.optional_number(i)?
                .ok_or_else(|| row.error(Some(i), "empty or not a number"))
        };
        slot = Some([value(t)?, value(n)?, value(e)?]);
        Err(row.error(None, stop))
    });
    match walked {
        Err(e) if slot.is_some() && e.message == stop => Ok(slot),
        Err(e) => Err(text(e)),
        Ok(()) => Ok(None),
    }
}
/// A CSV survey: the header's md, inc and azi columns, every row's numbers.
fn parse_csv(path: &Path, bytes: &[u8]) -> Result<SurveyColumns> {
    let text = |e| FormatError::text(path, e);
    let Some(reader) = Delimited::new(bytes).map_err(text)? else {
        return Err(FormatError::invalid(path, "empty file (no header)"));
    };
    let idx = find_columns(path, reader.names())?;
    let [md, mut inc, mut azi] = reader.numeric_columns(idx).map_err(text)?;
    let (units, angles_declared) =
        apply_header_units(reader.names(), reader.units(), idx, &mut inc, &mut azi);
    Ok(SurveyColumns {
        md,
        inc,
        azi,
        rows: RowSource::Csv(path.to_path_buf()),
        units,
        // The first data row of the same bytes: the file is read once.
        slot: csv_slot(path, bytes)?,
        field: HeaderField::default(),
        angles_declared,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_normalize_to_aliases() {
        assert_eq!(normalized("Measured Depth ( ft )"), "measured_depth");
        assert_eq!(normalized("Inclination ( deg )"), "inclination");
        assert_eq!(normalized("Azimuth Grid ( deg )"), "azimuth");
        assert_eq!(normalized("azi_true_deg"), "azi");
        assert_eq!(normalized("inc_deg"), "inc");
        assert_eq!(normalized("MD"), "md");
    }

    #[test]
    fn csv_surveys_read_and_name_bad_cells() {
        let p = Path::new("s.csv");
        let ok = parse_csv(
            p,
            b"# comment\nMD,Incl,Az,other\n0,0,0,x\n# note\n\n100,1.5,359.5,y\r\n",
        )
        .expect("ok"); // ok: test
        assert_eq!(ok.md, vec![0.0, 100.0]);
        assert_eq!(ok.azi, vec![0.0, 359.5]);
        // Quoted fields take the same reader.
        let quoted = parse_csv(p, b"md,inc,azi\n0,0,0\n\"10\",1,0\n").expect("ok"); // ok: test
        assert_eq!(quoted.md, vec![0.0, 10.0]);
        let quoted = parse_csv(p, b"\"md\",inc,azi\n0,0,0\n").expect("ok"); // ok: test
        assert_eq!(quoted.md, vec![0.0]);
        let e = parse_csv(p, b"md,inc,azi\n0,0,0\n10,abc,0\n").expect_err("bad cell");
        assert_eq!(
            e.to_string(),
            "s.csv: line 3, column 'inc': 'abc' is not a finite number"
        );
        let e = parse_csv(p, b"md,inc,azi\n0,0\n").expect_err("short row");
        assert!(e.to_string().starts_with("s.csv: line 2: 2 fields"), "{e}");
        let e = parse_csv(p, b"md,inclination\n").expect_err("no azi");
        assert!(e.to_string().contains("no azi column"), "{e}");
        let e = parse_csv(p, b"md,inc,azi\n0,nan,0\n").expect_err("nan");
        assert!(e.to_string().contains("line 2"), "{e}");
        let e = parse_csv(p, b"").expect_err("empty");
        assert_eq!(e.to_string(), "s.csv: empty file (no header)");
    }

    #[test]
    fn units_in_the_header_are_honoured() {
        let p = Path::new("s.csv");
        let s = parse_csv(
            p,
            b"Measured Depth ( ft ),Inclination (rad),Azimuth [radians]\n0,0,0\n100,0.5,3\n",
        )
        .expect("ok"); // ok: test
        assert_eq!(s.units, Some(Units::Ft));
        assert_eq!(s.inc, vec![0.0, 0.5_f64.to_degrees()]);
        assert_eq!(s.azi, vec![0.0, 3.0_f64.to_degrees()]);
        assert!(s.angles_declared && !s.looks_like_radians());
        let s = parse_csv(p, b"md_m,inc_deg,azi\n0,0,0\n100,0.5,3\n").expect("ok"); // ok: test
        assert_eq!(
            (s.units, s.inc[1], s.angles_declared),
            (Some(Units::M), 0.5, true)
        );
        // A bracket that holds no unit states none; angles that all fit radians are suspect.
        let s = parse_csv(p, b"MD (RKB),inc,azi\n0,0,0\n100,0.5,3\n200,1.2,3.1\n").expect("ok"); // ok: test
        assert_eq!(s.units, None);
        assert!(s.looks_like_radians());
        let s = parse_csv(p, b"md,inc,azi\n0,0,0\n100,0.5,30\n").expect("ok"); // ok: test
        assert!(!s.looks_like_radians());
        // A units row under the header (`--units-row`) says them too.
        let s = parse_csv(p, b"md,inc,azi,qc\nft,rad,deg,\n0,0,0,\n100,0.5,30,B\n").expect("ok"); // ok: test
        assert_eq!(
            (s.units, s.md.len(), s.angles_declared),
            (Some(Units::Ft), 2, true)
        );
        assert_eq!(s.inc[1], 0.5_f64.to_degrees());
    }

    #[test]
    fn the_slot_converts_with_the_mds() {
        let mut s = SurveyColumns {
            md: vec![0.0, 1000.0],
            inc: vec![0.0, 1.0],
            azi: vec![0.0, 2.0],
            units: Some(Units::Ft),
            slot: Some([100.0, 10.0, -20.0]),
            ..SurveyColumns::default()
        };
        assert_eq!(s.convert_to(Units::Ft), None);
        assert_eq!(s.convert_to(Units::M), Some(Units::Ft));
        let f = Units::Ft.factor_to(Units::M);
        assert_eq!(s.md, vec![0.0, 1000.0 * f]);
        assert_eq!(s.slot, Some([100.0 * f, 10.0 * f, -20.0 * f]));
        assert_eq!(s.units, Some(Units::M));
    }

    #[test]
    fn separators_and_a_byte_order_mark_are_taken_from_the_header() {
        let want = SurveyColumns {
            md: vec![0.0, 100.0],
            inc: vec![0.0, 5.5],
            azi: vec![0.0, 45.25],
            rows: RowSource::Csv("s.csv".into()),
            units: None,
            slot: None,
            field: HeaderField::default(),
            angles_declared: false,
        };
        for text in [
            "\u{feff}MD,Incl,Azim\r\n0,0,0\r\n100,5.5,45.25\r\n",
            "\u{feff}# exported\nMD;Incl;Azim;TVD\n0;0;0;0\n100;5.5;45.25;99.8\n",
            "md\tinc (deg)\tazi (deg)\n0\t0\t0\n 100 \t 5.5\t45.25\n",
            "\u{feff}\"MD\";\"Inc\";\"Azi\"\n0;0;0\n100;5.5;45.25\n",
        ] {
            let mut got = parse_csv(Path::new("s.csv"), text.as_bytes()).expect("ok"); // ok: test
            let declared = std::mem::take(&mut got.angles_declared);
            assert_eq!(declared, text.contains("(deg)"), "{text:?}");
            assert_eq!(got, want, "{text:?}");
        }
        // A decimal comma in a semicolon file is named, not misread.
        let e = parse_csv(Path::new("s.csv"), b"md;inc;azi\n0;0;0\n100;5,5;45\n")
            .expect_err("decimal comma");
        assert_eq!(
            e.to_string(),
            "s.csv: line 3, column 'inc': '5,5' is not a finite number"
        );
    }

    #[test]
    fn a_row_is_placed_on_its_line_after_a_mark_and_comments() {
        let dir = tempfile::tempdir().expect("temp dir"); // ok: test
        let path = dir.path().join("q.csv");
        std::fs::write(
            &path,
            "\u{feff}# exported\nmd,inc,azi\n# note\n0,0,0\n100,5,45\n",
        )
        .expect("write"); // ok: test
        let got = read_survey(&path).expect("survey"); // ok: test
        assert_eq!(got.place_of_row(1), "line 5");
        assert_eq!(got.place_of_row(0), "line 4");
    }
}
