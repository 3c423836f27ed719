//! Gyro survey modes (docs/model.md#gyro-survey-modes; SPE 90408 Appendix C, Fig. C1): a
//! gyro model's stationary and continuous inclination ranges, read from its `gyro` block,
//! and the plan of a run: each station's mode and the initialisation its continuous terms
//! start from.

use crate::ModelError;
use crate::UncertaintyError;
use crate::survey::Survey;

/// The gyro axes a continuous range runs on (SPE 90408 Tables 6-8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum GyroAxes {
    /// Two gyros across the tool: `g = 1/sin I` (Table 7).
    Xy,
    /// One gyro along the tool: `g = 1/cos I` (Table 8).
    Z,
    /// Three gyros: `g = 1` (Table 6).
    Xyz,
}

impl GyroAxes {
    fn parse(text: &str) -> Option<Self> {
        Some(match text.to_ascii_lowercase().as_str() {
            "xy" => GyroAxes::Xy,
            "z" => GyroAxes::Z,
            "xyz" => GyroAxes::Xyz,
            _ => return None,
        })
    }

    /// The axes' name as the model files write it.
    pub fn name(self) -> &'static str {
        match self {
            GyroAxes::Xy => "xy",
            GyroAxes::Z => "z",
            GyroAxes::Xyz => "xyz",
        }
    }
}

/// What a gyro term is in the survey modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GyroRole {
    /// A stationary term (SPE 90408 Tables 3-5): an ordinary term at a station in
    /// stationary mode; with `init`, held from the last initialisation at a station in
    /// continuous mode (a random one then systematic, a new source per initialisation),
    /// else nothing there.
    Stationary {
        /// Held from the initialisation in continuous mode.
        init: bool,
    },
    /// A continuous term (Tables 6-8): its azimuth weight accumulates along the hole over
    /// each interval run in its axes' mode. The term's azimuth weight holds the
    /// interval's increment `x`: a drift is `h = h_prev + x`, a random walk
    /// `h = sqrt(h_prev² + x)`.
    Continuous {
        /// The axes whose mode accumulates it.
        axes: GyroAxes,
        /// A random walk (else a drift).
        walk: bool,
    },
}

/// One inclination range of the gyro block, radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GyroRange {
    /// The gyro axes in use.
    pub axes: GyroAxes,
    /// Where the range starts (it holds `start <= Inc < end`).
    pub start_inc: f64,
    /// Where it ends (the highest range also holds its end).
    pub end_inc: f64,
    /// The running speed of a continuous range, m/h.
    pub speed: Option<f64>,
}

/// A gyro model's survey modes: its `gyro` block, in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct GyroModes {
    /// The stationary (gyrocompassing) range, if the model has one.
    pub stationary: Option<GyroRange>,
    /// The continuous ranges.
    pub continuous: Vec<GyroRange>,
    /// The inclination at or below which a continuous run initialises (rad); `None`: at
    /// the first station of the run (the files' negative `init_inc`, "initialised at
    /// surface").
    pub init_inc: Option<f64>,
    /// The least MD between initialisations, m.
    pub min_distance: f64,
    /// The noise reduction factor of the stationary terms at an initialisation.
    pub init_factor: f64,
    /// The cant of the xy accelerometers (rad) and whether the tool turns 180° above 90°.
    pub cant: Option<(f64, bool)>,
}

/// The mode of a station.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GyroMode {
    /// Stationary (gyrocompassing).
    Stationary,
    /// Continuous, in range `i` of [`GyroModes::continuous`].
    Continuous(usize),
}

fn angle(v: &serde_json::Value, key: &str) -> Result<Option<f64>, String> {
    quantity(
        v,
        key,
        &[("deg", std::f64::consts::PI / 180.0), ("rad", 1.0)],
    )
}

/// `v[key]`: `{"value": x, "unit": u}` (or a bare number in the first unit), in SI.
fn quantity(
    v: &serde_json::Value,
    key: &str,
    units: &[(&str, f64)],
) -> Result<Option<f64>, String> {
    let Some(q) = v.get(key) else {
        return Ok(None);
    };
    let (value, unit) = match q {
        serde_json::Value::Number(n) => (n.as_f64(), units[0].0),
        q => (
            q.get("value").and_then(|x| x.as_f64()),
            q.get("unit").and_then(|u| u.as_str()).unwrap_or(units[0].0),
        ),
    };
    let value = value
        .filter(|x| x.is_finite())
        .ok_or_else(|| format!("'{key}' is not a finite number"))?;
    let scale = units
        .iter()
        .find(|(u, _)| *u == unit)
        .map(|(_, s)| *s)
        .ok_or_else(|| format!("'{key}': unit '{unit}' is not known"))?;
    Ok(Some(value * scale))
}

impl GyroModes {
    /// Reads a model's `gyro` block, refusing what SPE 90408 Table 11 does not allow
    /// (ranges that overlap or run backwards, two continuous ranges on the same axes, a
    /// continuous range without a running speed, continuous ranges without a minimum
    /// distance or with different initialisation inclinations).
    pub fn from_json(value: &serde_json::Value, file: &str) -> Result<Self, ModelError> {
        let bad = |message: String| ModelError::Gyro {
            file: file.to_string(),
            message,
        };
        let range = |v: &serde_json::Value, continuous: bool| -> Result<GyroRange, ModelError> {
            let axes = v
                .get("axes")
                .and_then(|a| a.as_str())
                .and_then(GyroAxes::parse)
                .ok_or_else(|| bad("a range without axes xy, z or xyz".into()))?;
            let start_inc = angle(v, "start_inc").map_err(&bad)?.unwrap_or(0.0);
            let end_inc = angle(v, "end_inc")
                .map_err(&bad)?
                .unwrap_or(std::f64::consts::PI);
            if start_inc.partial_cmp(&end_inc) != Some(std::cmp::Ordering::Less) {
                return Err(bad(format!(
                    "a range from {}° to {}° does not run forwards",
                    start_inc.to_degrees(),
                    end_inc.to_degrees()
                )));
            }
            let speed =
                quantity(v, "gyro_speed", &[("m/hr", 1.0), ("ft/hr", 0.3048)]).map_err(&bad)?;
            if continuous && !speed.is_some_and(|s| s > 0.0) {
                return Err(bad(format!(
                    "the continuous {} range has no running speed above 0",
                    axes.name()
                )));
            }
            Ok(GyroRange {
                axes,
                start_inc,
                end_inc,
                speed,
            })
        };
        let stationary = match value.get("stationary") {
            Some(s) if !s.is_null() => Some(range(s, false)?),
            _ => None,
        };
        let blocks: &[serde_json::Value] = value
            .get("continuous")
            .and_then(|c| c.as_array())
            .map_or(&[], |c| c.as_slice());
        let continuous = blocks
            .iter()
            .map(|b| range(b, true))
            .collect::<Result<Vec<_>, _>>()?;
        for (i, a) in continuous.iter().enumerate() {
            if continuous[..i].iter().any(|b| b.axes == a.axes) {
                return Err(bad(format!(
                    "two continuous ranges on the {} axes",
                    a.axes.name()
                )));
            }
        }
        let mut all: Vec<GyroRange> = stationary.iter().chain(&continuous).copied().collect();
        all.sort_by(|a, b| a.start_inc.total_cmp(&b.start_inc));
        for pair in all.windows(2) {
            if pair[1].start_inc < pair[0].end_inc {
                return Err(bad(format!(
                    "ranges overlap: {}° to {}° and {}° to {}°",
                    pair[0].start_inc.to_degrees(),
                    pair[0].end_inc.to_degrees(),
                    pair[1].start_inc.to_degrees(),
                    pair[1].end_inc.to_degrees()
                )));
            }
        }
        // One initialisation inclination per run, from the continuous ranges (the
        // stationary block's is kept in the file but not used: docs/model.md#gyro-survey-modes).
        let mut init_inc: Option<Option<f64>> = None;
        for b in blocks {
            // A negative value (unit "-" in the files: "-1 [Initialised at Surface]")
            // initialises at the first station.
            let raw = b
                .get("init_inc")
                .and_then(|q| q.get("value").or(Some(q)))
                .and_then(|x| x.as_f64());
            let here = match raw {
                Some(x) if x < 0.0 => None,
                _ => angle(b, "init_inc").map_err(&bad)?,
            };
            match init_inc {
                Some(seen) if seen != here => {
                    return Err(bad(
                        "the continuous ranges initialise at different inclinations".into(),
                    ));
                }
                _ => init_inc = Some(here),
            }
        }
        let min_distance =
            quantity(value, "min_distance", &[("m", 1.0), ("ft", 0.3048)]).map_err(&bad)?;
        if !continuous.is_empty() && min_distance.is_none() {
            return Err(bad(
                "continuous ranges without a minimum distance between initialisations".into(),
            ));
        }
        let init_factor = quantity(value, "init_factor", &[("-", 1.0)])
            .map_err(&bad)?
            .unwrap_or(1.0);
        let cant = angle(value, "accelerometer_cant").map_err(&bad)?.map(|c| {
            let switching = value
                .get("cant_switching")
                .and_then(|s| s.as_bool())
                .unwrap_or(false);
            (c, switching)
        });
        Ok(GyroModes {
            stationary,
            continuous,
            init_inc: init_inc.flatten(),
            min_distance: min_distance.unwrap_or(f64::INFINITY),
            init_factor,
            cant,
        })
    }

    /// The mode at inclination `inc`: the range that starts at or below it and ends above
    /// it (the highest range also holding its end); `None` outside every range.
    pub fn mode(&self, inc: f64) -> Option<GyroMode> {
        let top = self
            .stationary
            .iter()
            .chain(&self.continuous)
            .map(|r| r.end_inc)
            .fold(f64::NEG_INFINITY, f64::max);
        let holds = |r: &GyroRange| {
            r.start_inc <= inc && (inc < r.end_inc || (inc == r.end_inc && inc == top))
        };
        if self.stationary.as_ref().is_some_and(holds) {
            return Some(GyroMode::Stationary);
        }
        self.continuous
            .iter()
            .position(holds)
            .map(GyroMode::Continuous)
    }

    /// The running speed of the continuous range on `axes`, m/h.
    pub fn speed(&self, axes: GyroAxes) -> Option<f64> {
        self.continuous
            .iter()
            .find(|r| r.axes == axes)
            .and_then(|r| r.speed)
    }
}

/// An initialisation of a continuous run (Fig. C1 boxes 6-9).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Init {
    /// The station it steps back to.
    pub(crate) station: usize,
    /// The inclination the held terms are evaluated at (C17), rad.
    pub(crate) inc: f64,
}

/// One station of a gyro run's plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PlanStation {
    pub(crate) mode: GyroMode,
    /// The initialisation a continuous station's held terms come from.
    pub(crate) init: Option<usize>,
    /// An initialisation happens here.
    pub(crate) fresh: bool,
}

/// The modes and initialisations of the stations of one run.
#[derive(Debug, Clone, Default)]
pub(crate) struct Plan {
    /// The first row of the run.
    pub(crate) start: usize,
    pub(crate) stations: Vec<PlanStation>,
    pub(crate) inits: Vec<Init>,
}

impl Plan {
    /// Row `k`'s plan.
    pub(crate) fn at(&self, k: usize) -> &PlanStation {
        &self.stations[k - self.start]
    }
}

/// The plan of the run over `rows` of `survey` (docs/model.md#gyro-survey-modes): each
/// station's mode by its inclination, and where each continuous stretch initialises. A
/// station outside every range is refused, naming it.
pub(crate) fn plan(
    model_id: &str,
    modes: &GyroModes,
    survey: &Survey<'_>,
    rows: std::ops::Range<usize>,
) -> Result<Plan, UncertaintyError> {
    let mut out = Plan {
        start: rows.start,
        stations: Vec::with_capacity(rows.len()),
        inits: Vec::new(),
    };
    // The current initialisation, its depth and the continuous range in use.
    let mut current: Option<(usize, f64)> = None;
    for k in rows.clone() {
        let inc = survey.inc[k];
        let mode = modes
            .mode(inc)
            .ok_or_else(|| UncertaintyError::GyroOutside {
                model: model_id.to_string(),
                row: k,
                md: survey.md[k],
                inc,
            })?;
        let station = match mode {
            GyroMode::Stationary => {
                current = None;
                PlanStation {
                    mode,
                    init: None,
                    fresh: false,
                }
            }
            GyroMode::Continuous(_) => {
                // C18: an initialisation is kept unless the tool is back at or below the
                // initialisation inclination at least `min_distance` below the last one.
                let renew = match (current, modes.init_inc) {
                    (None, _) => true,
                    (Some((_, md0)), Some(limit)) => {
                        inc <= limit && survey.md[k] >= md0 + modes.min_distance
                    }
                    (Some(_), None) => false,
                };
                if renew {
                    let init = step_back(modes, survey, rows.start, k);
                    out.inits.push(init);
                    current = Some((out.inits.len() - 1, survey.md[init.station]));
                }
                PlanStation {
                    mode,
                    init: current.map(|(i, _)| i),
                    fresh: renew,
                }
            }
        };
        out.stations.push(station);
    }
    Ok(out)
}

/// Fig. C1 boxes 6 and 7 (C16, C17): the station an initialisation at row `k` steps back
/// to, the last at or below `init_inc` (the held terms then at `init_inc` itself), else
/// the run's first station (at its own inclination).
fn step_back(modes: &GyroModes, survey: &Survey<'_>, first: usize, k: usize) -> Init {
    if let Some(limit) = modes.init_inc
        && let Some(j) = (first..=k).rev().find(|&j| survey.inc[j] <= limit)
    {
        return Init {
            station: j,
            inc: limit,
        };
    }
    Init {
        station: first,
        inc: survey.inc[first],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn modes(text: &str) -> Result<GyroModes, ModelError> {
        GyroModes::from_json(&serde_json::from_str(text).unwrap(), "m.json") // ok: test
    }

    const EX3: &str = r#"{"stationary": {"axes": "xy", "start_inc": 0, "end_inc": 17, "init_inc": 17},
        "continuous": [{"axes": "xy", "start_inc": {"value": 17, "unit": "deg"}, "end_inc": 150,
        "init_inc": 17, "gyro_speed": {"value": 2160, "unit": "m/hr"}}],
        "min_distance": {"value": 2500, "unit": "m"}, "init_factor": 0.5}"#;

    #[test]
    fn a_boundary_belongs_to_the_range_that_starts_there_and_the_top_holds_its_end() {
        let m = modes(EX3).unwrap(); // ok: test
        let d = f64::to_radians;
        assert_eq!(m.mode(d(16.9)), Some(GyroMode::Stationary));
        assert_eq!(m.mode(d(17.0)), Some(GyroMode::Continuous(0)));
        assert_eq!(m.mode(d(150.0)), Some(GyroMode::Continuous(0)));
        assert_eq!(m.mode(d(150.1)), None);
        assert_eq!(m.init_inc, Some(d(17.0)));
        assert_eq!(m.min_distance, 2500.0);
        assert_eq!(m.init_factor, 0.5);
        assert_eq!(m.speed(GyroAxes::Xy), Some(2160.0));
        assert_eq!(m.speed(GyroAxes::Z), None);
    }

    #[test]
    fn what_table_11_does_not_allow_is_refused() {
        let overlap = EX3.replace(r#""end_inc": 17,"#, r#""end_inc": 20,"#);
        let no_speed = EX3.replace(r#", "gyro_speed": {"value": 2160, "unit": "m/hr"}"#, "");
        let no_distance = EX3.replace(r#""min_distance": {"value": 2500, "unit": "m"}, "#, "");
        let backwards = EX3.replace(r#""end_inc": 150"#, r#""end_inc": 10"#);
        let twice = r#"{"continuous": [
            {"axes": "z", "start_inc": 0, "end_inc": 10, "init_inc": 3, "gyro_speed": 100},
            {"axes": "z", "start_inc": 10, "end_inc": 20, "init_inc": 3, "gyro_speed": 100}],
            "min_distance": 100}"#;
        let two_inits = twice
            .replacen(r#""axes": "z""#, r#""axes": "xy""#, 1)
            .replacen(r#""init_inc": 3"#, r#""init_inc": 4"#, 1);
        for (text, want) in [
            (overlap.as_str(), "overlap"),
            (no_speed.as_str(), "running speed"),
            (no_distance.as_str(), "minimum distance"),
            (backwards.as_str(), "forwards"),
            (twice, "two continuous ranges"),
            (two_inits.as_str(), "different inclinations"),
        ] {
            let e = modes(text).unwrap_err().to_string(); // ok: test
            assert!(e.contains(want) && e.contains("m.json"), "{want}: {e}");
        }
    }

    /// Fig. C1 as read (C16-C18, C20): example #3's structure on a well that builds,
    /// drops back to vertical and builds again.
    #[test]
    fn the_plan_steps_back_keeps_and_renews_its_initialisations() {
        let m = modes(EX3).unwrap(); // ok: test
        let d = f64::to_radians;
        let md: Vec<f64> = (0..12).map(|k| 500.0 * k as f64).collect();
        let inc: Vec<f64> = [
            0.0, 10.0, 15.8, 30.0, 40.0, 20.0, 10.0, 30.0, 0.0, 5.0, 30.0, 30.0,
        ]
        .map(d)
        .to_vec();
        let zeros = vec![0.0; md.len()];
        let survey = Survey::new(&md, &inc, &zeros, &zeros);
        let p = plan("t", &m, &survey, 0..md.len()).unwrap(); // ok: test
        let at = |k: usize| p.at(k);
        assert_eq!(at(2).mode, GyroMode::Stationary);
        // The first continuous station steps back to 15.8° and takes 17° itself (C17).
        assert!(at(3).fresh && at(3).init == Some(0));
        assert_eq!(
            p.inits[0],
            Init {
                station: 2,
                inc: d(17.0)
            }
        );
        assert!(!at(4).fresh && !at(5).fresh && at(5).init == Some(0));
        // Back to stationary, then continuous again: a new initialisation.
        assert_eq!(at(6).mode, GyroMode::Stationary);
        assert!(at(7).fresh);
        assert_eq!(p.inits[1].station, 6);
        // Stationary at 0° and 5°, continuous at 30°: stepped back to the 5° station.
        assert!(at(10).fresh && p.inits[2].station == 9 && !at(11).fresh);
    }

    /// A continuous run re-initialises only at or below `init_inc` and at least
    /// `min_distance` below the last initialisation (C18), and a negative `init_inc`
    /// initialises at the first station.
    #[test]
    fn re_initialisation_needs_the_minimum_distance() {
        let text = r#"{"continuous": [{"axes": "z", "start_inc": 0, "end_inc": 150,
            "init_inc": 3, "gyro_speed": 2160}], "min_distance": 2500}"#;
        let m = modes(text).unwrap(); // ok: test
        let md: Vec<f64> = (0..8).map(|k| 1000.0 * k as f64).collect();
        let inc: Vec<f64> = [0.0, 10.0, 0.0, 10.0, 0.0, 10.0, 0.0, 0.0]
            .map(f64::to_radians)
            .to_vec();
        let zeros = vec![0.0; md.len()];
        let survey = Survey::new(&md, &inc, &zeros, &zeros);
        let p = plan("t", &m, &survey, 0..md.len()).unwrap(); // ok: test
        let fresh: Vec<usize> = (0..md.len()).filter(|&k| p.at(k).fresh).collect();
        // At 0 m, then the first vertical station 2500 m or more below: 4000 m; then 7000 m.
        assert_eq!(fresh, [0, 4, 7]);
        let surface = modes(&text.replace(
            r#""init_inc": 3"#,
            r#""init_inc": {"value": -1, "unit": "-"}"#,
        ))
        .unwrap(); // ok: test
        assert_eq!(surface.init_inc, None);
        let p = plan("t", &surface, &survey, 0..md.len()).unwrap(); // ok: test
        let fresh: Vec<usize> = (0..md.len()).filter(|&k| p.at(k).fresh).collect();
        assert_eq!(fresh, [0]);
    }
}
