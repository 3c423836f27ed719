//! WITSML 1.4.1.1 trajectories (docs/reference/formats.md#outputs): a `trajectorys` document
//! with one `trajectory` and a `trajectoryStation` per row, elements in the order of the
//! schema (`obj_trajectory.xsd`, `cs_trajectoryStation.xsd`), `uom` values of the WITSML unit
//! dictionary. Written and read with quick-xml (a streaming writer and a reader over the
//! bytes, no DOM): a million-station trajectory goes out without a tree in memory.
//!
//! A table maps to the schema by its column names: `md, tvd, inc -> incl, azi, toolface ->
//! gtf, north -> dispNs, east -> dispEw, vsec -> vertSect, dls`; `g_total, b_total, dip` of
//! `process` -> `valid` (the field the station measured); `nn ne nv ee ev vv` (an error
//! model) -> `matrixCov`; `qc` -> the station's `commonData/comments`. The raw sensor means
//! (`Table::extra`, `gx .. bz`) -> `rawData`, and the reference field of the run's metadata
//! -> `gravTotalFieldReference`, `magTotalFieldReference`, `magDipAngleReference`.

use std::borrow::Cow;
use std::io::Write;
use std::path::Path;

use quick_xml::Reader;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};

use crate::error::{FormatError, Result};
use crate::table::{Table, Values};

const NAMESPACE: &str = "http://www.witsml.org/schemas/1series";
const VERSION: &str = "1.4.1.1";
const FT: f64 = 0.3048;

/// A station value of column `name`, row `i`, when the column is there and the value finite.
fn cell(table: &Table, name: &str, i: usize) -> Option<f64> {
    table.column(name)?.number(i)
}

fn meta_number(table: &Table, key: &str) -> Option<f64> {
    table
        .meta(key)
        .and_then(|v| v.trim().parse::<f64>().ok())
        .filter(|x| x.is_finite())
}

/// The shortest text that reads back to the same f64 (xsd:double).
fn number(x: f64) -> String {
    crate::shortest::shortest(x)
}

struct Doc<W: Write> {
    xml: quick_xml::Writer<W>,
}

impl<W: Write> Doc<W> {
    fn start(&mut self, name: &str, attrs: &[(&str, &str)]) -> std::io::Result<()> {
        let e = BytesStart::new(name).with_attributes(attrs.iter().copied());
        self.xml.write_event(Event::Start(e))
    }

    fn end(&mut self, name: &str) -> std::io::Result<()> {
        self.xml.write_event(Event::End(BytesEnd::new(name)))
    }

    fn text(&mut self, name: &str, text: &str) -> std::io::Result<()> {
        self.xml
            .create_element(name)
            .write_text_content(BytesText::new(text))?;
        Ok(())
    }

    fn measure(&mut self, name: &str, uom: &str, value: Option<f64>) -> std::io::Result<()> {
        if let Some(v) = value {
            self.xml
                .create_element(name)
                .with_attribute(("uom", uom))
                .write_text_content(BytesText::new(&number(v)))?;
        }
        Ok(())
    }
}

/// Units of one document: lengths, areas and dog-leg severity in the run's units.
struct Uoms {
    length: &'static str,
    area: &'static str,
    dls: &'static str,
}

impl Uoms {
    fn of(table: &Table) -> Uoms {
        if table.meta("units") == Some("ft") {
            Uoms {
                length: "ft",
                area: "ft2",
                dls: "dega/100ft",
            }
        } else {
            Uoms {
                length: "m",
                area: "m2",
                dls: "dega/30m",
            }
        }
    }
}

/// Writes `table` as a WITSML 1.4.1.1 `trajectorys` document; `path` names the trajectory
/// (its stem) when the metadata has no input file.
pub fn write_witsml(table: &Table, out: &mut dyn Write, path: &Path) -> std::io::Result<()> {
    let mut doc = Doc {
        xml: quick_xml::Writer::new_with_indent(out, b' ', 1),
    };
    let u = Uoms::of(table);
    let stem = |p: &Path| {
        p.file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "trajectory".into())
    };
    let name = table
        .meta("input")
        .map_or_else(|| stem(path), |input| stem(Path::new(input)));
    let well = table
        .meta("well")
        .map_or_else(|| name.clone(), str::to_string);
    let uid = |s: &str| -> String {
        s.chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
            .take(64)
            .collect()
    };
    doc.xml
        .write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    doc.start("trajectorys", &[("xmlns", NAMESPACE), ("version", VERSION)])?;
    let (uid_well, uid_traj) = (uid(&well), uid(&name));
    doc.start(
        "trajectory",
        &[
            ("uidWell", &uid_well),
            ("uidWellbore", &uid_well),
            ("uid", &uid_traj),
        ],
    )?;
    doc.text("nameWell", &well)?;
    doc.text("nameWellbore", &well)?;
    doc.text("name", &name)?;
    doc.text("objectGrowing", "false")?;
    let rows = table.rows();
    let mds: Vec<f64> = (0..rows).filter_map(|i| cell(table, "md", i)).collect();
    let (md_min, md_max) =
        mds.iter()
            .fold((None, None), |(lo, hi): (Option<f64>, Option<f64>), &m| {
                (
                    Some(lo.map_or(m, |l| l.min(m))),
                    Some(hi.map_or(m, |h| h.max(m))),
                )
            });
    doc.measure("mdMn", u.length, md_min)?;
    doc.measure("mdMx", u.length, md_max)?;
    doc.measure("magDeclUsed", "dega", meta_number(table, "declination_deg"))?;
    let convergence = meta_number(table, "grid_convergence_deg");
    doc.measure("gridConUsed", "dega", convergence)?;
    doc.measure("aziVertSect", "dega", meta_number(table, "vs_azimuth_deg"))?;
    doc.measure("dispNsVertSectOrig", u.length, Some(0.0))?;
    doc.measure("dispEwVertSectOrig", u.length, Some(0.0))?;
    let grid = convergence.is_some_and(|c| c != 0.0);
    doc.text("aziRef", if grid { "grid north" } else { "true north" })?;

    let tie_in_rows = table
        .meta("tie_in_rows")
        .and_then(|v| v.parse::<usize>().ok())
        .unwrap_or(0);
    let station_type = table.meta("station_type").unwrap_or("unknown");
    let processed = table.column("g_total").is_some();
    let reference = [
        (
            "gravTotalFieldReference",
            "gn",
            meta_number(table, "ref_gravity_g"),
        ),
        (
            "magTotalFieldReference",
            "nT",
            meta_number(table, "ref_b_total_nt"),
        ),
        (
            "magDipAngleReference",
            "dega",
            meta_number(table, "ref_dip_deg"),
        ),
    ];
    let msa = table.meta("msa").is_some_and(|v| v != "off");
    // Every covariance column there is (a document read with only some of them writes
    // back the same ones).
    let has_cov = ["nn", "ne", "nv", "ee", "ev", "vv"]
        .iter()
        .any(|c| table.column(c).is_some());
    let raw = [
        ("gravAxialRaw", "gz", "gn"),
        ("gravTran1Raw", "gx", "gn"),
        ("gravTran2Raw", "gy", "gn"),
        ("magAxialRaw", "bz", "nT"),
        ("magTran1Raw", "bx", "nT"),
        ("magTran2Raw", "by", "nT"),
    ];
    let extra = |name: &str, i: usize| -> Option<f64> {
        let (_, values) = table.extra.iter().find(|(n, _)| n == name)?;
        values.number(i)
    };
    let text_column = |name: &str| match table.column(name) {
        Some(Values::Str(v)) => Some(v),
        _ => None,
    };
    let qc = text_column("qc");
    // A survey program's rows (`well`): each station's type and tool, its leg and run.
    let row_types = text_column("station_type");
    let tools = text_column("tool");
    let runs = text_column("run");
    let legs = table.column("leg");
    for i in 0..rows {
        let uid = format!("stn-{}", i + 1);
        doc.start("trajectoryStation", &[("uid", &uid)])?;
        let tie_in = i < tie_in_rows;
        let row_type = row_types
            .and_then(|v| v.get(i))
            .map_or(station_type, String::as_str);
        doc.text(
            "typeTrajStation",
            if tie_in { "tie in point" } else { row_type },
        )?;
        doc.measure("md", u.length, cell(table, "md", i))?;
        doc.measure("tvd", u.length, cell(table, "tvd", i))?;
        doc.measure("incl", "dega", cell(table, "inc", i))?;
        doc.measure("azi", "dega", cell(table, "azi", i))?;
        doc.measure("gtf", "dega", cell(table, "toolface", i))?;
        doc.measure("dispNs", u.length, cell(table, "north", i))?;
        doc.measure("dispEw", u.length, cell(table, "east", i))?;
        doc.measure("vertSect", u.length, cell(table, "vsec", i))?;
        doc.measure("dls", u.dls, cell(table, "dls", i))?;
        if let Some(tool) = tools.and_then(|v| v.get(i)).filter(|t| !t.is_empty()) {
            doc.text("iscwsaToolErrorModel", tool)?;
        }
        if processed && !tie_in {
            let flag = |b: bool| if b { "true" } else { "false" };
            doc.text("magXAxialCorUsed", "false")?;
            doc.text("sagCorUsed", "false")?;
            doc.text("magDrlstrCorUsed", flag(msa))?;
            doc.text("MSACorUsed", flag(msa))?;
            for (name, uom, value) in reference {
                doc.measure(name, uom, value)?;
            }
            if raw.iter().any(|(_, col, _)| extra(col, i).is_some()) {
                doc.start("rawData", &[])?;
                for (name, col, uom) in raw {
                    doc.measure(name, uom, extra(col, i))?;
                }
                doc.end("rawData")?;
            }
            doc.start("valid", &[])?;
            doc.measure("magTotalFieldCalc", "nT", cell(table, "b_total", i))?;
            doc.measure("magDipAngleCalc", "dega", cell(table, "dip", i))?;
            doc.measure("gravTotalFieldCalc", "gn", cell(table, "g_total", i))?;
            doc.end("valid")?;
        }
        if has_cov {
            doc.start("matrixCov", &[])?;
            for (name, col) in [
                ("varianceNN", "nn"),
                ("varianceNE", "ne"),
                ("varianceNVert", "nv"),
                ("varianceEE", "ee"),
                ("varianceEVert", "ev"),
                ("varianceVertVert", "vv"),
            ] {
                doc.measure(name, u.area, cell(table, col, i))?;
            }
            doc.end("matrixCov")?;
        }
        let mut comments = Vec::new();
        if let Some(leg) = legs.and_then(|v| v.number(i)) {
            comments.push(format!("leg {leg}"));
        }
        if let Some(run) = runs.and_then(|v| v.get(i)).filter(|r| !r.is_empty()) {
            comments.push(format!("run {run}"));
        }
        if let Some(flags) = qc.and_then(|v| v.get(i)).filter(|f| !f.is_empty()) {
            comments.push(format!("qc: {flags}"));
        }
        if !comments.is_empty() {
            doc.start("commonData", &[])?;
            doc.text("comments", &comments.join("; "))?;
            doc.end("commonData")?;
        }
        doc.end("trajectoryStation")?;
    }
    doc.start("commonData", &[])?;
    doc.text("sourceName", &crate::tool())?;
    let settings: Vec<String> = table
        .metadata
        .iter()
        .map(|(k, v)| format!("{k}={v}"))
        .collect();
    if !settings.is_empty() {
        doc.text("comments", &settings.join("; "))?;
    }
    doc.end("commonData")?;
    doc.end("trajectory")?;
    doc.end("trajectorys")?;
    doc.xml.get_mut().write_all(b"\n")
}

/// A station's values as read, in the document's own units until the end.
#[derive(Default)]
struct StationValues {
    line: usize,
    /// Each field's number and the factor of its uom to metres, degrees, degrees per 30 m
    /// or m² (converted once, at the end, to the document's unit).
    values: [Option<(f64, f64)>; FIELDS.len()],
}

/// What a reader takes from a station: element (under `trajectoryStation`, or under
/// `matrixCov`), table column, and the kind of unit.
const FIELDS: [(&str, &str, Kind); 14] = [
    ("md", "md", Kind::Length),
    ("incl", "inc", Kind::Angle),
    ("azi", "azi", Kind::Angle),
    ("tvd", "tvd", Kind::Length),
    ("dispNs", "north", Kind::Length),
    ("dispEw", "east", Kind::Length),
    ("dls", "dls", Kind::Dls),
    ("vertSect", "vsec", Kind::Length),
    ("varianceNN", "nn", Kind::Area),
    ("varianceEE", "ee", Kind::Area),
    ("varianceVertVert", "vv", Kind::Area),
    ("varianceNE", "ne", Kind::Area),
    ("varianceNVert", "nv", Kind::Area),
    ("varianceEVert", "ev", Kind::Area),
];

#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    Length,
    Angle,
    Dls,
    Area,
}

/// The factor from `uom` to metres, degrees, degrees per 30 m or m² (`None`: not a unit of
/// that kind that the reader knows).
fn factor(kind: Kind, uom: &str) -> Option<f64> {
    Some(match (kind, uom) {
        (Kind::Length, "m")
        | (Kind::Angle, "dega")
        | (Kind::Dls, "dega/30m")
        | (Kind::Area, "m2") => 1.0,
        (Kind::Length, "ft") => FT,
        (Kind::Length, "km") => 1000.0,
        (Kind::Length, "cm") => 0.01,
        (Kind::Length, "in") => 0.0254,
        (Kind::Angle, "rad") => 180.0 / std::f64::consts::PI,
        (Kind::Angle, "gon") => 0.9,
        (Kind::Dls, "dega/100ft") => 30.0 / (100.0 * FT),
        (Kind::Dls, "dega/10m") => 3.0,
        (Kind::Dls, "dega/ft") => 30.0 / FT,
        (Kind::Dls, "dega/m") => 30.0,
        (Kind::Dls, "rad/m") => 30.0 * 180.0 / std::f64::consts::PI,
        (Kind::Area, "ft2") => FT * FT,
        _ => return None,
    })
}

fn line_at(bytes: &[u8], offset: usize) -> usize {
    1 + memchr::memchr_iter(b'\n', &bytes[..offset.min(bytes.len())]).count()
}

/// Reads the one trajectory of a WITSML 1.4.1.1 `trajectorys` document into a table:
/// `md, inc, azi` and, where every station has them, `tvd, north, east, dls, vsec` and the
/// covariance `nn .. ev`, in the units of the document's `md` (metadata `units`), angles in
/// degrees. An error names the line and the element at fault.
pub fn witsml_table(path: &Path, bytes: &[u8]) -> Result<Table> {
    let bad = |offset: usize, message: String| {
        FormatError::invalid(path, format!("line {}: {message}", line_at(bytes, offset)))
    };
    let mut reader = Reader::from_reader(bytes);
    reader.config_mut().trim_text(true);
    let mut stack: Vec<Vec<u8>> = Vec::new();
    let mut stations: Vec<StationValues> = Vec::new();
    let mut trajectories = 0usize;
    let mut current: Option<StationValues> = None;
    // The element being read: its field, its uom and where it started.
    let mut open: Option<(usize, String, usize)> = None;
    let mut text = String::new();
    let mut root_seen = false;
    let mut first_md_ft: Option<bool> = None;
    loop {
        // Where the next event starts: past the whitespace that text trimming drops.
        let mut offset = usize::try_from(reader.buffer_position()).unwrap_or(usize::MAX);
        while bytes.get(offset).is_some_and(u8::is_ascii_whitespace) {
            offset += 1;
        }
        let event = reader.read_event().map_err(|e| {
            bad(
                usize::try_from(reader.error_position()).unwrap_or(offset),
                format!("not well-formed XML: {e}"),
            )
        })?;
        match event {
            Event::Start(e) if !root_seen => {
                check_root(&e).map_err(|m| bad(offset, m))?;
                root_seen = true;
                stack.push(b"trajectorys".to_vec());
            }
            Event::Empty(e) if !root_seen => {
                check_root(&e).map_err(|m| bad(offset, m))?;
                root_seen = true;
            }
            Event::Start(e) => {
                let local = e.local_name().as_ref().to_vec();
                let parent = stack.last().map(Vec::as_slice);
                match (parent, local.as_slice()) {
                    (Some(b"trajectorys"), b"trajectory") => trajectories += 1,
                    (Some(b"trajectory"), b"trajectoryStation") => {
                        if trajectories > 1 {
                            return Err(bad(
                                offset,
                                "the document holds more than one <trajectory>; boresight reads one per file".into(),
                            ));
                        }
                        current = Some(StationValues {
                            line: line_at(bytes, offset),
                            ..StationValues::default()
                        });
                    }
                    (Some(b"trajectoryStation" | b"matrixCov"), field) if current.is_some() => {
                        if let Some(k) = FIELDS.iter().position(|(el, _, _)| el.as_bytes() == field)
                        {
                            let uom = match e.try_get_attribute("uom") {
                                Ok(Some(a)) => a
                                    .unescape_value()
                                    .map_err(|x| {
                                        bad(offset, format!("<{}>: uom: {x}", FIELDS[k].0))
                                    })?
                                    .into_owned(),
                                Ok(None) => {
                                    return Err(bad(
                                        offset,
                                        format!("<{}> has no uom attribute", FIELDS[k].0),
                                    ));
                                }
                                Err(x) => {
                                    return Err(bad(offset, format!("<{}>: {x}", FIELDS[k].0)));
                                }
                            };
                            if k == 0 && first_md_ft.is_none() {
                                first_md_ft = Some(uom.trim() == "ft");
                            }
                            open = Some((k, uom, offset));
                            text.clear();
                        }
                    }
                    _ => {}
                }
                stack.push(local);
            }
            Event::Text(t) if open.is_some() => {
                let piece: Cow<str> = t.decode().map_err(|x| bad(offset, format!("text: {x}")))?;
                text.push_str(&piece);
            }
            // A character or entity reference inside a number (`1&#48;` is 10).
            Event::GeneralRef(r) if open.is_some() => {
                let c = match r.resolve_char_ref() {
                    Ok(Some(c)) => Some(c),
                    Ok(None) => match &*r {
                        b"amp" => Some('&'),
                        b"lt" => Some('<'),
                        b"gt" => Some('>'),
                        b"quot" => Some('"'),
                        b"apos" => Some('\''),
                        _ => None,
                    },
                    Err(_) => None,
                };
                let c = c.ok_or_else(|| {
                    bad(
                        offset,
                        format!(
                            "unknown reference &{};",
                            String::from_utf8_lossy(r.as_ref())
                        ),
                    )
                })?;
                text.push(c);
            }
            Event::End(_) => {
                let closed = stack.pop();
                if let Some((k, uom, at)) =
                    open.take_if(|(k, _, _)| closed.as_deref() == Some(FIELDS[*k].0.as_bytes()))
                {
                    let (element, _, kind) = FIELDS[k];
                    let scale = factor(kind, uom.trim())
                        .ok_or_else(|| bad(at, format!("<{element}>: unknown uom '{uom}'")))?;
                    let value: f64 = text
                        .trim()
                        .parse()
                        .ok()
                        .filter(|v: &f64| v.is_finite())
                        .ok_or_else(|| {
                            bad(
                                at,
                                format!("<{element}>: '{}' is not a finite number", text.trim()),
                            )
                        })?;
                    if let Some(s) = current.as_mut() {
                        if s.values[k].is_some() {
                            return Err(bad(
                                at,
                                format!("<{element}> twice in one trajectoryStation"),
                            ));
                        }
                        s.values[k] = Some((value, scale));
                    }
                } else if closed.as_deref() == Some(b"trajectoryStation".as_slice())
                    && stack.last().map(Vec::as_slice) == Some(b"trajectory".as_slice())
                    && let Some(s) = current.take()
                {
                    for (k, name) in [(0, "md"), (1, "incl"), (2, "azi")] {
                        if s.values[k].is_none() {
                            return Err(FormatError::invalid(
                                path,
                                format!("line {}: trajectoryStation without <{name}>", s.line),
                            ));
                        }
                    }
                    stations.push(s);
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if !root_seen {
        return Err(FormatError::invalid(
            path,
            "no <trajectorys> element (not a WITSML trajectory document)",
        ));
    }
    if !stack.is_empty() {
        return Err(FormatError::invalid(
            path,
            "the document ends inside an element (file cut short?)",
        ));
    }
    if stations.is_empty() {
        return Err(FormatError::invalid(
            path,
            "no <trajectoryStation> in the document",
        ));
    }
    // Lengths in the unit of the first station's md (m unless it says ft). A value in that
    // unit already is taken as it is (the ratio of equal factors is exactly 1).
    let ft = first_md_ft == Some(true);
    let mut table = Table::default();
    table
        .metadata
        .push(("units".into(), if ft { "ft" } else { "m" }.into()));
    for (k, (_, column, kind)) in FIELDS.iter().enumerate() {
        if k >= 3 && stations.iter().any(|s| s.values[k].is_none()) {
            continue;
        }
        let target = match (kind, ft) {
            (Kind::Length, true) => FT,
            (Kind::Area, true) => FT * FT,
            (Kind::Dls, true) => factor(Kind::Dls, "dega/100ft").unwrap_or(1.0),
            _ => 1.0,
        };
        let values = stations
            .iter()
            .map(|s| s.values[k].map_or(f64::NAN, |(v, f)| v * (f / target)))
            .collect();
        table.push(column, Values::F64(values));
    }
    Ok(table)
}

fn check_root(e: &BytesStart) -> std::result::Result<(), String> {
    let name = e.local_name();
    if name.as_ref() == b"trajectorys" {
        Ok(())
    } else {
        Err(format!(
            "the root element is <{}>, not <trajectorys> (a WITSML 1.4.1.1 trajectory document)",
            String::from_utf8_lossy(name.as_ref())
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(units: &str) -> Table {
        let mut t = Table::default();
        t.push("md", Values::F64(vec![0.0, 100.0, 250.5]));
        t.push("inc", Values::F64(vec![0.0, 2.5, 10.123456789012345]));
        t.push("azi", Values::F64(vec![0.0, 45.0, 359.9]));
        t.push("tvd", Values::F64(vec![0.0, 99.97, 248.1]));
        t.push("north", Values::F64(vec![0.0, 1.54, -3.25e-7]));
        t.push("east", Values::F64(vec![0.0, 1.54, 20.0]));
        t.push("dls", Values::F64(vec![0.0, 0.75, 1.6]));
        t.push("vsec", Values::F64(vec![0.0, 2.0, 19.0]));
        t.push(
            "qc",
            Values::Str(vec![String::new(), "G;B".into(), String::new()]),
        );
        t.metadata = vec![
            ("units".into(), units.into()),
            ("tie_in_rows".into(), "1".into()),
            ("station_type".into(), "magnetic multi-shot".into()),
        ];
        t
    }

    fn write(t: &Table) -> String {
        let mut out = Vec::new();
        write_witsml(t, &mut out, Path::new("run.xml")).expect("write"); // ok: test
        String::from_utf8(out).expect("utf-8") // ok: test
    }

    #[test]
    fn a_table_goes_out_and_comes_back_with_the_same_numbers() {
        for units in ["m", "ft"] {
            let t = table(units);
            let xml = write(&t);
            assert!(xml.contains("<typeTrajStation>tie in point</typeTrajStation>"));
            assert!(xml.contains("<typeTrajStation>magnetic multi-shot</typeTrajStation>"));
            assert!(xml.contains("<comments>qc: G;B</comments>"));
            let dls = if units == "ft" {
                "dega/100ft"
            } else {
                "dega/30m"
            };
            assert!(
                xml.contains(&format!("<dls uom=\"{dls}\">0.75</dls>")),
                "{xml}"
            );
            let back = witsml_table(Path::new("run.xml"), xml.as_bytes()).expect("read"); // ok: test
            assert_eq!(
                back.metadata,
                vec![("units".to_string(), units.to_string())]
            );
            for name in ["md", "inc", "azi", "tvd", "north", "east", "dls", "vsec"] {
                let (a, b) = (t.column(name), back.column(name));
                let (Some(Values::F64(a)), Some(Values::F64(b))) = (a, b) else {
                    panic!("{name} missing"); // ok: test
                };
                // Same unit in and out, shortest round-trip text: the same f64s, bit for bit.
                assert_eq!(a, b, "{name}");
            }
        }
    }

    #[test]
    fn covariance_columns_become_matrix_cov_and_read_back() {
        let mut t = table("ft");
        let cov = [
            ("nn", 1.25),
            ("ee", 2.5),
            ("vv", 0.125),
            ("ne", -0.5),
            ("nv", 0.0625),
            ("ev", -0.03125),
        ];
        for (name, v) in cov {
            t.push(name, Values::F64(vec![v, 2.0 * v, 3.0 * v]));
        }
        let xml = write(&t);
        assert!(
            xml.contains(r#"<varianceNN uom="ft2">2.5</varianceNN>"#),
            "{xml}"
        );
        assert!(xml.contains(r#"<varianceNE uom="ft2">-1.0</varianceNE>"#));
        let back = witsml_table(Path::new("run.xml"), xml.as_bytes()).expect("read"); // ok: test
        for (name, _) in cov {
            assert_eq!(back.column(name), t.column(name), "{name}");
        }
    }

    #[test]
    fn a_document_with_part_of_a_covariance_writes_back_the_same_part() {
        // Found by the `witsml` fuzz target (fuzz/regressions/witsml/partial-covariance.xml):
        // the writer wrote matrixCov only when all six terms were there.
        let bytes = include_bytes!("../../../fuzz/regressions/witsml/partial-covariance.xml");
        let p = Path::new("x.xml");
        let t = witsml_table(p, bytes).expect("read"); // ok: test
        assert!(t.column("nn").is_some() && t.column("ee").is_none());
        let mut out = Vec::new();
        write_witsml(&t, &mut out, p).expect("write"); // ok: test
        let again = witsml_table(p, &out).expect("read again"); // ok: test
        assert_eq!(again.columns, t.columns);
    }

    #[test]
    fn uoms_are_converted_to_the_unit_of_md() {
        let xml = br#"<?xml version="1.0"?>
<trajectorys xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
 <trajectory uid="t"><nameWell>w</nameWell>
  <trajectoryStation uid="1"><typeTrajStation>unknown</typeTrajStation>
   <md uom="ft">1&#48;00</md><tvd uom="m">304.8</tvd><incl uom="rad">0.5</incl><azi uom="dega">10</azi>
  </trajectoryStation>
 </trajectory>
</trajectorys>"#;
        let t = witsml_table(Path::new("x.xml"), xml).expect("read"); // ok: test
        let col = |n: &str| t.column(n).and_then(Values::as_f64).expect("column"); // ok: test
        assert_eq!(col("md"), vec![1000.0]);
        assert!((col("tvd")[0] - 1000.0).abs() < 1e-9);
        assert!((col("inc")[0] - 0.5f64.to_degrees()).abs() < 1e-12);
        assert_eq!(t.metadata, vec![("units".to_string(), "ft".to_string())]);
    }

    #[test]
    fn a_malformed_document_is_named_by_line_and_element() {
        let cases: [(&[u8], &str); 8] = [
            (
                b"<trajectorys>\n<trajectory>\n<trajectoryStation>\n<md uom=\"m\">10</md>\n<incl uom=\"dega\">abc</incl>\n<azi uom=\"dega\">1</azi></trajectoryStation></trajectory></trajectorys>",
                "x.xml: line 5: <incl>: 'abc' is not a finite number",
            ),
            (
                b"<trajectorys><trajectory><trajectoryStation>\n<md uom=\"furlong\">1</md></trajectoryStation></trajectory></trajectorys>",
                "x.xml: line 2: <md>: unknown uom 'furlong'",
            ),
            (
                b"<trajectorys><trajectory>\n<trajectoryStation><md uom=\"m\">1</md><incl uom=\"dega\">1</incl></trajectoryStation></trajectory></trajectorys>",
                "x.xml: line 2: trajectoryStation without <azi>",
            ),
            (
                b"<trajectorys><trajectory><trajectoryStation>\n<md>1</md></trajectoryStation></trajectory></trajectorys>",
                "x.xml: line 2: <md> has no uom attribute",
            ),
            (b"<log>\n</log>", "x.xml: line 1: the root element is <log>, not <trajectorys> (a WITSML 1.4.1.1 trajectory document)"),
            (b"<trajectorys><trajectory>\n</trajectorys>", "x.xml: line 2: not well-formed XML"),
            (b"<trajectorys><trajectory></trajectory></trajectorys>", "x.xml: no <trajectoryStation> in the document"),
            (
                b"<trajectorys><trajectory><trajectoryStation>\n<md uom=\"m\">1&bogus;</md></trajectoryStation></trajectory></trajectorys>",
                "x.xml: line 2: unknown reference &bogus;",
            ),
        ];
        for (xml, want) in cases {
            let e = witsml_table(Path::new("x.xml"), xml).expect_err("malformed"); // ok: test
            assert!(e.to_string().starts_with(want), "{e} (wanted {want})");
        }
    }
}
