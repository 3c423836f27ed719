//! Reading LAS 2.0 (docs/reference/formats.md#las-20-surveys): the directional surveys
//! people are sent, as a table of named columns.
//!
//! A small reader beside the writer rather than a crate: the crates named `las` read LiDAR
//! point clouds, a different format, and no well-log LAS crate is kept up. LAS 2.0 is line
//! based: `~V`ersion, `~W`ell, `~C`urve, `~P`arameter and `~O`ther sections of
//! `MNEM.UNIT  DATA : DESCRIPTION` lines, in any order, then `~A`SCII data last, one depth
//! per line or wrapped (`WRAP. YES`: the depth on a line of its own, the other values on the
//! lines after it). `#` lines are comments.
//!
//! The curves a survey needs are found by mnemonic and alias and take the names the rest
//! of the tool reads: `md` (DEPT, DEPTH, MD, DMEA), `inc` (INC, INCL, DEVI, INCLINATION),
//! `azi` (AZI, AZIM, HAZI, DAZI, AZIMUTH), and the listing's positions `tvd` (TVD), `north`
//! (+N/-S, N/S, NS, NORTH, DISPNS), `east` (+E/-W, E/W, EW, EAST, DISPEW), `dls` and `vsec`
//! (VSEC, VS). Depths and positions keep the depth curve's unit (F, FT, M; positions in
//! another length unit are converted to it); angles come out in degrees (DEG or RAD
//! given). The header's field (`MFLD`, `MDIP`, `MDEC`, `GRDC`, `LATI`, `LONG`, and common
//! variants) goes into the metadata as `las_*` keys.

use std::path::Path;

use boresight_types::Units;

use crate::error::{FormatError, Result};
use crate::table::{Table, Values};

/// A curve's role by its mnemonic: the name the tool gives it.
fn canonical(mnemonic: &str) -> Option<&'static str> {
    let m = mnemonic.trim().to_ascii_uppercase();
    Some(match m.as_str() {
        "DEPT" | "DEPTH" | "MD" | "DMEA" => "md",
        "INC" | "INCL" | "DEVI" | "INCLINATION" => "inc",
        "AZI" | "AZIM" | "HAZI" | "DAZI" | "AZIMUTH" => "azi",
        "TVD" => "tvd",
        "+N/-S" | "N/S" | "NS" | "NORTH" | "DISPNS" => "north",
        "+E/-W" | "E/W" | "EW" | "EAST" | "DISPEW" => "east",
        "DLS" => "dls",
        "VSEC" | "VS" => "vsec",
        _ => return None,
    })
}

/// The header items of the field the survey was made in, by mnemonic, and their metadata
/// keys.
const FIELD_ITEMS: [(&[&str], &str); 6] = [
    (&["MFLD", "MAGF", "BTOT", "BTOTAL"], "las_b_total_nt"),
    (&["MDIP", "DIP", "MAGDIP"], "las_dip_deg"),
    (&["MDEC", "DECL", "MAGDEC", "DEC"], "las_declination_deg"),
    (
        &["GRDC", "GCONV", "CONV", "GRIDCONV"],
        "las_grid_convergence_deg",
    ),
    (&["LATI", "LAT"], "las_latitude_deg"),
    (&["LONG", "LON"], "las_longitude_deg"),
];

/// Degrees per unit of an angle unit as LAS files write it.
fn angle_factor(unit: &str) -> Option<f64> {
    match unit.trim().to_ascii_uppercase().as_str() {
        "DEG" | "DEGA" | "DEGREE" | "DEGREES" | "D" | "°" => Some(1.0),
        "RAD" | "RADIAN" | "RADIANS" => Some(180.0 / std::f64::consts::PI),
        _ => None,
    }
}

/// One `MNEM.UNIT  DATA : DESCRIPTION` line: mnemonic, unit, data (the description is
/// after the last colon, as LAS 2.0 has it).
fn header_line(line: &str) -> Option<(&str, &str, &str)> {
    let (mnemonic, rest) = line.trim_start().split_once('.')?;
    let (unit, rest) = match rest.find(char::is_whitespace) {
        Some(i) => (&rest[..i], &rest[i..]),
        None => (rest, ""),
    };
    let data = match rest.rfind(':') {
        Some(i) => &rest[..i],
        None => rest,
    };
    Some((mnemonic.trim(), unit.trim(), data.trim()))
}

/// The table of a LAS 2.0 file (`path` names it in errors): one column per curve, the
/// survey's curves under the tool's names, NULL values missing; the depth unit as `units`
/// and the header's field as `las_*` metadata; each row's line in the file as the extra
/// column `line`.
pub(crate) fn las_table(path: &Path, bytes: &[u8]) -> Result<Table> {
    let text = String::from_utf8_lossy(bytes);
    let bad = |line: usize, message: String| {
        FormatError::invalid(path, format!("line {line}: {message}"))
    };
    let mut section = ' ';
    let mut wrapped = false;
    let mut null: Option<f64> = None;
    let mut metadata: Vec<(String, String)> = Vec::new();
    // (mnemonic, unit, line) of each curve, in order.
    let mut curves: Vec<(String, String, usize)> = Vec::new();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let mut lines_of_rows: Vec<u32> = Vec::new();
    let mut pending: Vec<f64> = Vec::new();
    let mut pending_line = 0;
    let mut saw_data = false;
    for (k, raw) in text.lines().enumerate() {
        let n = k + 1;
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if let Some(rest) = line.strip_prefix('~') {
            if saw_data {
                return Err(bad(
                    n,
                    "a section after ~ASCII, which must be the last".into(),
                ));
            }
            section = rest.chars().next().map_or(' ', |c| c.to_ascii_uppercase());
            if section == 'A' {
                if curves.is_empty() {
                    return Err(bad(
                        n,
                        "data before a ~Curve section: no curves named".into(),
                    ));
                }
                saw_data = true;
            }
            continue;
        }
        match section {
            'V' | 'W' | 'C' | 'P' | 'O' => {}
            'A' => {
                for token in line.split_whitespace() {
                    let value: f64 = token.parse().map_err(|_| {
                        let curve = curves
                            .get(pending.len())
                            .map_or_else(String::new, |c| format!(" (curve {})", c.0));
                        bad(n, format!("'{token}' is not a number{curve}"))
                    })?;
                    if pending.is_empty() {
                        pending_line = n;
                    }
                    pending.push(value);
                    if pending.len() == curves.len() {
                        rows.push(std::mem::take(&mut pending));
                        lines_of_rows.push(u32::try_from(pending_line).unwrap_or(u32::MAX));
                    }
                }
                if !wrapped && !pending.is_empty() {
                    return Err(bad(
                        n,
                        format!(
                            "{} values, the ~Curve section names {} curves",
                            pending.len(),
                            curves.len()
                        ),
                    ));
                }
                continue;
            }
            _ => return Err(bad(n, "a line before any section (~V, ~W, ~C, ~A)".into())),
        }
        if section == 'O' {
            continue;
        }
        let Some((mnemonic, unit, data)) = header_line(line) else {
            return Err(bad(
                n,
                format!("not a 'MNEM.UNIT  DATA : DESCRIPTION' line: '{line}'"),
            ));
        };
        let upper = mnemonic.to_ascii_uppercase();
        match section {
            'V' if upper == "VERS" => {
                let version: f64 = data.parse().unwrap_or(0.0);
                if version >= 3.0 {
                    return Err(bad(
                        n,
                        format!("LAS {data}: this reader reads LAS 2.0 (and 1.2)"),
                    ));
                }
            }
            'V' if upper == "WRAP" => wrapped = data.eq_ignore_ascii_case("YES"),
            'W' if upper == "NULL" => {
                null = Some(
                    data.parse()
                        .map_err(|_| bad(n, format!("NULL '{data}' is not a number")))?,
                );
            }
            'W' => {
                if let Some((_, key)) = FIELD_ITEMS
                    .iter()
                    .find(|(names, _)| names.contains(&upper.as_str()))
                    && let Ok(value) = data.parse::<f64>()
                    && value.is_finite()
                {
                    metadata.push(((*key).to_string(), value.to_string()));
                }
            }
            'C' => curves.push((mnemonic.to_string(), unit.to_string(), n)),
            _ => {}
        }
    }
    if curves.is_empty() {
        return Err(FormatError::invalid(
            path,
            "no ~Curve section: not a LAS file with curves",
        ));
    }
    if !saw_data {
        return Err(FormatError::invalid(
            path,
            "no ~ASCII section: the file holds no data",
        ));
    }
    if !pending.is_empty() {
        return Err(bad(
            pending_line,
            format!(
                "the last depth has {} of its {} values",
                pending.len(),
                curves.len()
            ),
        ));
    }
    // The depth curve: the one named as such, else the first (LAS's index).
    let depth = curves
        .iter()
        .position(|c| canonical(&c.0) == Some("md"))
        .unwrap_or(0);
    let depth_units = Units::from_symbol(&curves[depth].1).ok_or_else(|| {
        bad(
            curves[depth].2,
            format!(
                "unknown unit '{}' of the depth curve {} (F, FT or M)",
                curves[depth].1, curves[depth].0
            ),
        )
    })?;
    metadata.insert(0, ("units".into(), depth_units.name().into()));
    let mut table = Table::default();
    for (i, (mnemonic, unit, line)) in curves.iter().enumerate() {
        let role = if i == depth {
            Some("md")
        } else {
            canonical(mnemonic)
        };
        let factor = match role {
            Some("inc" | "azi") => angle_factor(unit).ok_or_else(|| {
                bad(
                    *line,
                    format!("unknown angle unit '{unit}' of curve {mnemonic} (DEG or RAD)"),
                )
            })?,
            Some("tvd" | "north" | "east" | "vsec") => {
                let u = Units::from_symbol(unit).ok_or_else(|| {
                    bad(
                        *line,
                        format!("unknown length unit '{unit}' of curve {mnemonic} (F, FT or M)"),
                    )
                })?;
                u.factor_to(depth_units)
            }
            _ => 1.0,
        };
        let values: Vec<Option<f64>> = rows
            .iter()
            .map(|r| {
                let v = r.get(i).copied().unwrap_or(f64::NAN);
                (Some(v) != null && v.is_finite()).then_some(v * factor)
            })
            .collect();
        if matches!(role, Some("md" | "inc" | "azi"))
            && let Some(r) = values.iter().position(Option::is_none)
        {
            return Err(bad(
                lines_of_rows[r] as usize,
                format!("{mnemonic} is NULL: a station needs its depth, inclination and azimuth"),
            ));
        }
        let name = role.map_or_else(|| mnemonic.to_ascii_lowercase(), str::to_string);
        table.push(&name, Values::OptF64(values));
    }
    table.metadata = metadata;
    table
        .extra
        .push(("line".into(), Values::U32(lines_of_rows)));
    Ok(table)
}

#[cfg(test)]
mod tests {
    use super::*;

    const VENDOR: &str = "~Version Information
 VERS.   2.0 : CWLS LOG ASCII STANDARD - VERSION 2.0
 WRAP.   NO  : One line per depth step
~Well Information
 STRT.F   0.0 : START DEPTH
 NULL.    -999.25 : NULL VALUE
 MFLD.nT  50210.5 : Magnetic field
 MDIP.deg 65.3 : Magnetic dip
 MDEC.deg 3.51 : Magnetic declination
 GRDC.deg -0.42 : Grid correction
 LATI.deg 37.5 : Latitude
~Curve Information
 DEPT.F     : Measured depth
 INC.deg    : Inclination
 AZI.deg    : Azimuth
 TVD.ft     : True vertical depth
 +N/-S.ft   : Northing
 +E/-W.ft   : Easting
 DLS.°/100' : Dogleg severity
# a comment between sections
~ASCII
 0.0   0.0   0.0   0.0   0.0   0.0 -999.25
 100.0 1.5  45.0  99.99  0.93  0.93  1.5
";

    #[test]
    fn a_vendor_survey_reads_with_its_units_and_field() {
        let t = las_table(Path::new("v.las"), VENDOR.as_bytes()).expect("table"); // ok: test
        let names: Vec<&str> = t.columns.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["md", "inc", "azi", "tvd", "north", "east", "dls"]);
        assert_eq!(t.meta("units"), Some("ft"));
        assert_eq!(t.meta("las_declination_deg"), Some("3.51"));
        assert_eq!(t.meta("las_b_total_nt"), Some("50210.5"));
        assert_eq!(
            t.column("dls"),
            Some(&Values::OptF64(vec![None, Some(1.5)]))
        );
        assert_eq!(
            t.column("north"),
            Some(&Values::OptF64(vec![Some(0.0), Some(0.93)]))
        );
    }

    #[test]
    fn wrapped_radians_and_metres_convert() {
        let text = "~V\n VERS. 2.0 :\n WRAP. YES :\n~W\n NULL. -999.25 :\n~C\n MD.M :\n INCL.RAD :\n HAZI.RAD :\n TVD.FT :\n~A\n0\n0 0 0\n100\n0.5 1.0\n328.08398950131\n";
        let t = las_table(Path::new("w.las"), text.as_bytes()).expect("table"); // ok: test
        assert_eq!(t.meta("units"), Some("m"));
        let Some(Values::OptF64(inc)) = t.column("inc") else {
            panic!("no inc");
        };
        assert!((inc[1].unwrap_or(0.0) - 0.5f64.to_degrees()).abs() < 1e-12);
        let Some(Values::OptF64(tvd)) = t.column("tvd") else {
            panic!("no tvd");
        };
        assert!((tvd[1].unwrap_or(0.0) - 100.0).abs() < 1e-9);
        assert_eq!(t.extra[0].1, Values::U32(vec![12, 14]));
    }

    #[test]
    fn bad_files_name_the_line() {
        let error = |text: &str| {
            las_table(Path::new("b.las"), text.as_bytes())
                .expect_err("refused")
                .to_string()
        };
        assert_eq!(
            error("~V\n VERS. 2.0 :\n~A\n1 2 3\n"),
            "b.las: line 3: data before a ~Curve section: no curves named"
        );
        assert!(error("~V\n VERS. 2.0 :\n").contains("no ~Curve section"));
        let e = error("~C\n DEPT.F :\n INC.DEG :\n AZI.DEG :\n~A\n0 0 0\n10 x 0\n");
        assert_eq!(e, "b.las: line 7: 'x' is not a number (curve INC)");
        let e = error("~C\n DEPT.FURLONG :\n INC.DEG :\n AZI.DEG :\n~A\n0 0 0\n");
        assert!(
            e.starts_with("b.las: line 2: unknown unit 'FURLONG'"),
            "{e}"
        );
        let e = error("~C\n DEPT.F :\n INC.GRAD :\n AZI.DEG :\n~A\n0 0 0\n");
        assert!(
            e.starts_with("b.las: line 3: unknown angle unit 'GRAD'"),
            "{e}"
        );
        let e = error("~C\n DEPT.F :\n INC.DEG :\n AZI.DEG :\n~A\n0 0\n");
        assert_eq!(
            e,
            "b.las: line 6: 2 values, the ~Curve section names 3 curves"
        );
        // Found by the `las` fuzz target (kept in fuzz/regressions/las): a ~Curve section
        // after the data made the curves outnumber the rows' values.
        let e = error("~C\n MD.M :\n~A\n0\n~C\n INC.DEG :\n");
        assert_eq!(
            e,
            "b.las: line 5: a section after ~ASCII, which must be the last"
        );
        let e = error("~V\n VERS. 3.0 :\n");
        assert!(e.contains("LAS 3.0"), "{e}");
        let e =
            error("~W\n NULL. -999.25 :\n~C\n DEPT.F :\n INC.DEG :\n AZI.DEG :\n~A\n0 -999.25 0\n");
        assert!(e.starts_with("b.las: line 8: INC is NULL"), "{e}");
    }
}
