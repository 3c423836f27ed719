//! The well file (docs/reference/formats.md#well-file): a wellbore's survey program in TOML,
//! read into the plain [`WellFile`]. Paths are resolved against the file's folder; every
//! fault names the line and the key (and the leg) at fault. What needs other files (a
//! leg's stations, a parent's own program) is the pipeline's.

use std::ops::Range;
use std::path::{Path, PathBuf};

use boresight_types::{Share, Units};
use serde::Deserialize;
use toml::Spanned;

use crate::error::{FormatError, Result};

/// A wellbore's survey program, as its well file gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct WellFile {
    /// The file itself.
    pub path: PathBuf,
    /// The well's name.
    pub name: String,
    /// The length unit of the file's MDs and positions.
    pub units: Units,
    /// The position of the first station: TVD, north, east (zero when not given).
    pub slot: [f64; 3],
    /// A sidetrack's parent and kick-off, instead of a slot.
    pub parent: Option<Sidetrack>,
    /// What the error models and north references need.
    pub field: WellField,
    /// The legs, shallow first (at least one).
    pub legs: Vec<WellLeg>,
}

/// A sidetrack's parent well and the MD on it where this well leaves it.
#[derive(Debug, Clone, PartialEq)]
pub struct Sidetrack {
    /// The parent's well file.
    pub file: PathBuf,
    /// The kick-off MD on the parent, in the file's units.
    pub kick_off: f64,
    /// The line of `parent` in the file.
    pub line: usize,
}

/// The `[field]` table: the run's reference values, in the units people give them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WellField {
    /// Total magnetic field, nT.
    pub b_total_nt: Option<f64>,
    /// Magnetic dip, degrees.
    pub dip_deg: Option<f64>,
    /// Declination, degrees east.
    pub declination_deg: Option<f64>,
    /// Latitude, degrees north.
    pub latitude_deg: Option<f64>,
    /// A wellhead (latitude, longitude in degrees, altitude in m) for the WMM field.
    pub site: Option<[f64; 3]>,
    /// The survey date for the WMM field: (year, month, day).
    pub date: Option<(i32, u8, u8)>,
    /// Gravity, m/s².
    pub gravity_mps2: Option<f64>,
    /// Grid convergence, degrees.
    pub grid_convergence_deg: Option<f64>,
}

/// One leg: where its stations come from, its tool and run, how far it is definitive and
/// how its tie to the leg above shares errors.
#[derive(Debug, Clone, PartialEq)]
pub struct WellLeg {
    /// 1-based, in file order.
    pub number: usize,
    /// The line of its `[[leg]]` header.
    pub line: usize,
    /// Its stations.
    pub source: LegSource,
    /// Its tool's error model (a bundled id or short name, or a model file), if named.
    pub tool: Option<String>,
    /// Its run; consecutive legs of the same tool and run are one survey.
    pub run: Option<String>,
    /// Definitive down to this MD (file units); `None`: its last station.
    pub to: Option<f64>,
    /// The tie to the leg above.
    pub share: Share,
}

/// Where a leg's stations come from.
#[derive(Debug, Clone, PartialEq)]
pub enum LegSource {
    /// A station list, in any survey format the tool reads.
    Survey(PathBuf),
    /// A raw probe log, processed as `process` would.
    Log {
        /// The log.
        path: PathBuf,
        /// Its probe's calibration file.
        calibration: Option<PathBuf>,
        /// `stops` or `every:M`, as `process --stations`; `None`: stops.
        stations: Option<String>,
        /// Correct the azimuths by multi-station analysis.
        msa: bool,
    },
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Layout {
    name: Spanned<String>,
    units: Option<Spanned<String>>,
    slot: Option<Spanned<SlotLayout>>,
    parent: Option<Spanned<String>>,
    kick_off: Option<Spanned<f64>>,
    field: Option<FieldLayout>,
    leg: Option<Spanned<Vec<Spanned<LegLayout>>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SlotLayout {
    tvd: Option<f64>,
    north: Option<f64>,
    east: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FieldLayout {
    b_total: Option<Spanned<f64>>,
    dip: Option<Spanned<f64>>,
    declination: Option<Spanned<f64>>,
    latitude: Option<Spanned<f64>>,
    site: Option<Spanned<Vec<f64>>>,
    date: Option<Spanned<String>>,
    gravity_mps2: Option<Spanned<f64>>,
    grid_convergence: Option<Spanned<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LegLayout {
    survey: Option<Spanned<String>>,
    log: Option<Spanned<String>>,
    calibration: Option<Spanned<String>>,
    stations: Option<Spanned<String>>,
    msa: Option<Spanned<bool>>,
    tool: Option<Spanned<String>>,
    run: Option<String>,
    to: Option<Spanned<f64>>,
    share: Option<Spanned<String>>,
}

/// Reads a well file.
pub fn read_well_file(path: &Path) -> Result<WellFile> {
    let text = std::fs::read_to_string(path).map_err(|e| FormatError::io(path, e))?;
    well_from_toml(&text, path)
}

/// Parses the text of a well file; `origin` names it in errors and its folder resolves the
/// paths. No I/O: what the fuzz target calls.
pub fn well_from_toml(text: &str, origin: &Path) -> Result<WellFile> {
    let at = |span: Range<usize>, what: String| {
        FormatError::invalid(
            origin,
            format!("line {}, {what}", line_of(text, span.start)),
        )
    };
    let layout: Layout = toml::from_str(text).map_err(|e| {
        let message = e.message().trim().replace('\n', " ");
        match e.span() {
            Some(span) => at(span, message),
            None => FormatError::invalid(origin, message),
        }
    })?;
    let folder = origin.parent().unwrap_or(Path::new(""));
    let resolve = |p: &Spanned<String>, key: &str| -> Result<PathBuf> {
        if p.get_ref().trim().is_empty() {
            return Err(at(p.span(), format!("`{key}`: an empty path")));
        }
        Ok(folder.join(p.get_ref()))
    };
    let name = layout.name.get_ref().trim().to_string();
    if name.is_empty() {
        return Err(at(layout.name.span(), "`name`: empty".into()));
    }
    let units = match &layout.units {
        None => Units::M,
        Some(u) => match u.get_ref().as_str() {
            "m" => Units::M,
            "ft" => Units::Ft,
            other => {
                return Err(at(
                    u.span(),
                    format!("`units`: '{other}' is not a length unit (m or ft)"),
                ));
            }
        },
    };
    let slot = match &layout.slot {
        None => [0.0; 3],
        Some(s) => {
            let v = s.get_ref();
            let slot = [v.tvd, v.north, v.east].map(|x| x.unwrap_or(0.0));
            if !slot.iter().all(|x| x.is_finite()) {
                return Err(at(s.span(), "`slot`: not a finite position".into()));
            }
            slot
        }
    };
    let parent = match (&layout.parent, &layout.kick_off) {
        (None, None) => None,
        (Some(p), Some(k)) => {
            if let Some(s) = &layout.slot {
                return Err(at(
                    s.span(),
                    "`slot`: a sidetrack starts on its parent at the kick-off, not at a slot"
                        .into(),
                ));
            }
            if !k.get_ref().is_finite() || *k.get_ref() < 0.0 {
                return Err(at(
                    k.span(),
                    format!("`kick_off`: {} is not an MD >= 0", k.get_ref()),
                ));
            }
            let file = resolve(p, "parent")?;
            if file == origin {
                return Err(at(p.span(), "`parent`: the well file itself".into()));
            }
            Some(Sidetrack {
                file,
                kick_off: *k.get_ref(),
                line: line_of(text, p.span().start),
            })
        }
        (Some(p), None) => {
            return Err(at(p.span(), "`parent` without `kick_off`".into()));
        }
        (None, Some(k)) => {
            return Err(at(k.span(), "`kick_off` without `parent`".into()));
        }
    };
    let field = match layout.field {
        None => WellField::default(),
        Some(f) => field_values(f, &at)?,
    };
    let Some(legs_layout) = layout.leg else {
        return Err(FormatError::invalid(
            origin,
            "no [[leg]]: a well file lists its legs, shallow first",
        ));
    };
    if legs_layout.get_ref().is_empty() {
        return Err(at(legs_layout.span(), "`leg`: no legs".into()));
    }
    let mut legs: Vec<WellLeg> = Vec::new();
    for (i, spanned) in legs_layout.into_inner().into_iter().enumerate() {
        let number = i + 1;
        let line = line_of(text, spanned.span().start);
        let leg_at = |span: Range<usize>, what: String| at(span, format!("leg {number}, {what}"));
        let l = spanned.into_inner();
        let source = match (&l.survey, &l.log) {
            (Some(s), None) => {
                for (key, given) in [
                    ("calibration", l.calibration.as_ref().map(Spanned::span)),
                    ("stations", l.stations.as_ref().map(Spanned::span)),
                    ("msa", l.msa.as_ref().map(Spanned::span)),
                ] {
                    if let Some(span) = given {
                        return Err(leg_at(
                            span,
                            format!("`{key}`: only a leg of a raw log (`log`) has it"),
                        ));
                    }
                }
                LegSource::Survey(resolve(s, "survey").map_err(|e| in_leg(e, number))?)
            }
            (None, Some(log)) => LegSource::Log {
                path: resolve(log, "log").map_err(|e| in_leg(e, number))?,
                calibration: l
                    .calibration
                    .as_ref()
                    .map(|c| resolve(c, "calibration"))
                    .transpose()
                    .map_err(|e| in_leg(e, number))?,
                stations: l.stations.map(Spanned::into_inner),
                msa: l.msa.is_some_and(|m| *m.get_ref()),
            },
            (Some(_), Some(log)) => {
                return Err(leg_at(
                    log.span(),
                    "`log` and `survey`: a leg has one of them".into(),
                ));
            }
            (None, None) => {
                return Err(FormatError::invalid(
                    origin,
                    format!("line {line}, leg {number}: neither `survey` nor `log`"),
                ));
            }
        };
        let tool = match &l.tool {
            Some(t) if t.get_ref().trim().is_empty() => {
                return Err(leg_at(t.span(), "`tool`: empty".into()));
            }
            t => t.as_ref().map(|t| t.get_ref().trim().to_string()),
        };
        let to = match &l.to {
            None => None,
            Some(t) => {
                let v = *t.get_ref();
                if !v.is_finite() || v < 0.0 {
                    return Err(leg_at(t.span(), format!("`to`: {v} is not an MD >= 0")));
                }
                if let Some((above, above_to)) = legs
                    .iter()
                    .rev()
                    .find_map(|p| p.to.map(|to| (p.number, to)))
                    && v <= above_to
                {
                    return Err(leg_at(
                        t.span(),
                        format!(
                            "`to`: {v} is not below leg {above}'s `to` ({above_to}): legs go shallow first"
                        ),
                    ));
                }
                Some(v)
            }
        };
        let share = match &l.share {
            None => Share::default(),
            Some(s) if number == 1 && parent.is_none() => {
                return Err(leg_at(
                    s.span(),
                    "`share`: the first leg of a well from a slot has no tie above it".into(),
                ));
            }
            Some(s) => Share::parse(s.get_ref()).ok_or_else(|| {
                let names: Vec<&str> = Share::ALL.iter().map(|s| s.name()).collect();
                leg_at(
                    s.span(),
                    format!(
                        "`share`: '{}' is not one of {}",
                        s.get_ref(),
                        names.join(", ")
                    ),
                )
            })?,
        };
        if number > 1 && legs[0].tool.is_some() != tool.is_some() {
            return Err(FormatError::invalid(
                origin,
                format!(
                    "line {line}, leg {number}: `tool` is given for some legs and not others: name every leg's tool, or none"
                ),
            ));
        }
        legs.push(WellLeg {
            number,
            line,
            source,
            tool,
            run: l.run,
            to,
            share,
        });
    }
    if let Some(last) = legs.iter().take(legs.len() - 1).find(|l| l.to.is_none()) {
        return Err(FormatError::invalid(
            origin,
            format!(
                "line {}, leg {}: no `to`: every leg but the last says how far it is definitive",
                last.line, last.number
            ),
        ));
    }
    Ok(WellFile {
        path: origin.to_path_buf(),
        name,
        units,
        slot,
        parent,
        field,
        legs,
    })
}

/// The `[field]` values checked: finite, a site of three values, a date `YYYY-MM-DD`.
fn field_values(
    f: FieldLayout,
    at: &dyn Fn(Range<usize>, String) -> FormatError,
) -> Result<WellField> {
    let finite = |v: Option<Spanned<f64>>, key: &str| -> Result<Option<f64>> {
        match v {
            Some(x) if !x.get_ref().is_finite() => Err(at(
                x.span(),
                format!("`field.{key}`: {} is not a finite number", x.get_ref()),
            )),
            v => Ok(v.map(Spanned::into_inner)),
        }
    };
    let site = match f.site {
        None => None,
        Some(s) => match s.get_ref().as_slice() {
            [lat, lon, alt] if [lat, lon, alt].iter().all(|x| x.is_finite()) => {
                Some([*lat, *lon, *alt])
            }
            _ => {
                return Err(at(
                    s.span(),
                    "`field.site`: three finite numbers (latitude, longitude in degrees, altitude in m)".into(),
                ));
            }
        },
    };
    let date = match f.date {
        None => None,
        Some(d) => Some(parse_date(d.get_ref()).ok_or_else(|| {
            at(
                d.span(),
                format!("`field.date`: '{}' is not a date YYYY-MM-DD", d.get_ref()),
            )
        })?),
    };
    Ok(WellField {
        b_total_nt: finite(f.b_total, "b_total")?,
        dip_deg: finite(f.dip, "dip")?,
        declination_deg: finite(f.declination, "declination")?,
        latitude_deg: finite(f.latitude, "latitude")?,
        site,
        date,
        gravity_mps2: finite(f.gravity_mps2, "gravity_mps2")?,
        grid_convergence_deg: finite(f.grid_convergence, "grid_convergence")?,
    })
}

/// `YYYY-MM-DD`, a month 1-12 and a day 1-31.
fn parse_date(text: &str) -> Option<(i32, u8, u8)> {
    let mut parts = text.trim().splitn(3, '-');
    let year: i32 = parts.next()?.parse().ok()?;
    let month: u8 = parts.next()?.parse().ok()?;
    let day: u8 = parts.next()?.parse().ok()?;
    ((1..=12).contains(&month) && (1..=31).contains(&day)).then_some((year, month, day))
}

/// A path error inside a leg, naming the leg.
fn in_leg(e: FormatError, number: usize) -> FormatError {
    match e {
        FormatError::Invalid { path, message } => match message.split_once(", ") {
            Some((line, rest)) => FormatError::Invalid {
                path,
                message: format!("{line}, leg {number}, {rest}"),
            },
            None => FormatError::Invalid { path, message },
        },
        other => other,
    }
}

/// The 1-based line of a byte offset.
fn line_of(text: &str, offset: usize) -> usize {
    text.get(..offset)
        .unwrap_or(text)
        .bytes()
        .filter(|&b| b == b'\n')
        .count()
        + 1
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"
name = "A-12"
units = "m"
slot = { tvd = 0.0, north = 10.0, east = -5.0 }

[field]
b_total = 50000.0
dip = 72.0
declination = 1.5
latitude = 58.4

[[leg]]
survey = "gyro_top.csv"
tool = "A020Gb"
run = "gyro-1"
to = 600.0

[[leg]]
log = "run1.mcap"
calibration = "probe.toml"
stations = "stops"
msa = false
tool = "A001Mc"
run = "mwd-1"
share = "globals_shared"
"#;

    fn read(text: &str) -> Result<WellFile> {
        well_from_toml(text, Path::new("wells/A-12.toml"))
    }

    fn fault(text: &str) -> String {
        read(text).unwrap_err().to_string() // ok: test
    }

    #[test]
    fn the_contracts_example_reads() {
        let w = read(GOOD).expect("reads"); // ok: test
        assert_eq!(w.name, "A-12");
        assert_eq!(w.slot, [0.0, 10.0, -5.0]);
        assert_eq!(w.field.declination_deg, Some(1.5));
        assert_eq!(w.legs.len(), 2);
        assert_eq!(
            w.legs[0].source,
            LegSource::Survey(PathBuf::from("wells/gyro_top.csv"))
        );
        assert_eq!((w.legs[0].line, w.legs[1].line), (12, 18));
        assert_eq!(w.legs[0].to, Some(600.0));
        assert_eq!(w.legs[1].to, None);
        assert_eq!(w.legs[1].share, Share::GlobalsShared);
        assert!(matches!(
            &w.legs[1].source,
            LegSource::Log { calibration: Some(c), msa: false, .. } if c == Path::new("wells/probe.toml")
        ));
    }

    #[test]
    fn each_fault_names_its_line_leg_and_key() {
        let cases = [
            (
                GOOD.replace("to = 600.0", "to = -1.0"),
                "line 16, leg 1, `to`",
            ),
            (
                GOOD.replace("share = \"globals_shared\"", "share = \"some\""),
                "line 25, leg 2, `share`",
            ),
            (
                GOOD.replace("tool = \"A001Mc\"\n", ""),
                "leg 2: `tool` is given for some",
            ),
            (GOOD.replace("to = 600.0\n", ""), "leg 1: no `to`"),
            (
                GOOD.replace("units = \"m\"", "units = \"yd\""),
                "line 3, `units`",
            ),
            (
                GOOD.replace("survey = \"gyro_top.csv\"", "survey = \"\""),
                "line 13, leg 1, `survey`: an empty path",
            ),
            (
                GOOD.replace(
                    "survey = \"gyro_top.csv\"",
                    "survey = \"a.csv\"\nlog = \"b.mcap\"",
                ),
                "leg 1, `log` and `survey`",
            ),
            (
                GOOD.replace(
                    "survey = \"gyro_top.csv\"",
                    "survey = \"a.csv\"\nmsa = true",
                ),
                "leg 1, `msa`",
            ),
            (
                GOOD.replace("dip = 72.0", "dip = nan"),
                "line 8, `field.dip`",
            ),
            (GOOD.replace("latitude = 58.4", "colour = 1"), "line 10"),
            (
                format!("{GOOD}\n[[leg]]\nsurvey = \"c.csv\"\ntool = \"A001Mc\"\nto = 500.0\n"),
                "leg 3, `to`",
            ),
            (
                GOOD.replace(
                    "slot = { tvd = 0.0, north = 10.0, east = -5.0 }",
                    "parent = \"A-12.toml\"\nkick_off = 900.0",
                ),
                "`parent`: the well file itself",
            ),
            (
                GOOD.replace(
                    "slot = { tvd = 0.0, north = 10.0, east = -5.0 }",
                    "parent = \"A-1.toml\"",
                ),
                "`parent` without `kick_off`",
            ),
            (
                GOOD.split("[[leg]]").next().unwrap_or_default().to_string(),
                "no [[leg]]",
            ), // ok: test
            (GOOD.replace("name = \"A-12\"", "name = 12"), "line 2"),
        ];
        for (text, want) in cases {
            let got = fault(&text);
            assert!(got.contains(want), "{want:?} not in {got:?}");
            assert!(got.starts_with("wells/A-12.toml"), "{got}");
        }
    }

    #[test]
    fn a_sidetrack_names_its_parent() {
        let text = GOOD.replace(
            "slot = { tvd = 0.0, north = 10.0, east = -5.0 }",
            "parent = \"A-1.toml\"\nkick_off = 900.0",
        );
        let w = read(&text).expect("reads"); // ok: test
        let p = w.parent.expect("a parent"); // ok: test
        assert_eq!(p.file, PathBuf::from("wells/A-1.toml"));
        assert_eq!((p.kick_off, p.line), (900.0, 4));
    }
}
