//! The unit of each output column, as a CSV units row spells it (`--units-row`;
//! docs/reference/columns.md): lengths in the run's unit, angles in degrees, DLS per 30 m
//! or per 100 ft, covariances in the length unit squared. LAS spells its own
//! (`crate::las`).

/// The unit of `column` in a table whose lengths are in feet (`feet`) or metres; empty for
/// a column without one (`samples`, `qc`, `offset`, `source`).
pub fn column_unit(column: &str, feet: bool) -> &'static str {
    let length = if feet { "ft" } else { "m" };
    match column {
        "md" | "tvd" | "north" | "east" | "vsec" | "sigma_h" | "sigma_l" | "sigma_a"
        | "ellipse_major" | "ellipse_minor" | "ref_md" | "ref_tvd" | "ref_north" | "ref_east"
        | "offset_md" | "offset_tvd" | "offset_north" | "offset_east" | "cc_dist" | "ref_pcr"
        | "offset_pcr" => length,
        "inc" | "azi" | "toolface" | "azi_mag" | "dip" | "ellipse_azi" | "azi_raw" | "bearing"
        | "inc_floor" | "azi_floor" | "dip_floor" => "deg",
        "dls" if feet => "deg/100ft",
        "dls" => "deg/30m",
        "g_total" => "g",
        "b_total" => "nT",
        "temp" | "temp_c" => "degC",
        "nn" | "ee" | "vv" | "ne" | "nv" | "ev" | "hh" | "ll" | "aa" | "hl" | "ha" | "la" => {
            if feet { "ft2" } else { "m2" }
        }
        "md_m" => "m",
        "gx" | "gy" | "gz" => "g",
        "bx" | "by" | "bz" => "nT",
        "time_s" => "s",
        _ => "",
    }
}

/// How a text table (CSV, JSON) is written.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct TextOptions {
    /// Decimals of every number; `None`: the shortest form that reads back exactly.
    pub precision: Option<usize>,
    /// A row of units under a CSV header (`m,deg,deg,...`); the readers of this tool skip
    /// it. JSON and the other formats carry units their own way.
    pub units_row: bool,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_documented_column_has_its_unit() {
        assert_eq!(column_unit("md", false), "m");
        assert_eq!(column_unit("md", true), "ft");
        assert_eq!(column_unit("dls", true), "deg/100ft");
        assert_eq!(column_unit("nn", false), "m2");
        assert_eq!(column_unit("cc_dist", true), "ft");
        assert_eq!(column_unit("qc", false), "");
    }

    #[test]
    fn a_units_row_is_written_under_the_header_and_read_past() {
        use crate::{Table, Values, csv_table};
        let mut table = Table::default();
        table.push("md", Values::F64(vec![0.0, 30.0]));
        table.push("inc", Values::F64(vec![-0.00001, 1.25]));
        table.push("qc", Values::Str(vec![String::new(), "LOWINC".into()]));
        table.metadata.push(("units".into(), "ft".into()));
        let mut out = Vec::new();
        let options = TextOptions {
            precision: Some(3),
            units_row: true,
        };
        table.write_csv_with(&mut out, &options).expect("written"); // ok: test
        let text = String::from_utf8(out).expect("utf-8"); // ok: test
        // No "-0.000": a sign on a zero says nothing.
        assert_eq!(
            text,
            "md,inc,qc\nft,deg,\n0.000,0.000,\n30.000,1.250,LOWINC\n"
        );
        let back = csv_table(std::path::Path::new("t.csv"), text.as_bytes()).expect("read"); // ok: test
        assert_eq!(back.rows(), 2);
        assert_eq!(
            back.column("inc").and_then(|v| v.as_f64()),
            Some(vec![0.0, 1.25])
        );
    }
}
