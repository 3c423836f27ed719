//! What a log holds: the reader's report, the depth span, the longest gap, the stills.

use boresight_reader::{Log, ReadOptions, ReadReport};
use boresight_stations::{RawStation, StationConfig, StationFinder, StillDetector};

use crate::{PipelineError, find_stations};

/// What the samples showed.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SampleSpan {
    /// Smallest MD seen.
    pub md_min: Option<f64>,
    /// Largest MD seen.
    pub md_max: Option<f64>,
    /// The longest time between two samples, and where it starts (s on the log clock).
    pub longest_gap: Option<(f64, f64)>,
    /// The stills found, with the run's station detection.
    pub stills: Vec<RawStation>,
}

/// A log inspected.
#[derive(Debug)]
pub struct Inspection {
    /// What the read found: format, channels, counts, truncation.
    pub report: ReadReport,
    /// What the samples showed.
    pub span: SampleSpan,
}

/// Reads the whole log once: its channels, spans and gaps, and the stills found.
pub fn inspect_log(
    log: &Log,
    read: &ReadOptions,
    detect: StationConfig,
) -> Result<Inspection, PipelineError> {
    let mut span = SampleSpan::default();
    let finder = StationFinder::Stills(StillDetector::new(detect));
    let mut previous: Option<i64> = None;
    let (stills, report) = find_stations(log, read, finder, &mut |s| {
        if let Some(md) = s.md {
            span.md_min = Some(span.md_min.map_or(md, |m| m.min(md)));
            span.md_max = Some(span.md_max.map_or(md, |m| m.max(md)));
        }
        if let Some(p) = previous {
            let gap = (s.t_ns - p) as f64 * 1e-9;
            if span.longest_gap.is_none_or(|(g, _)| gap > g) {
                span.longest_gap = Some((gap, p as f64 * 1e-9));
            }
        }
        previous = Some(s.t_ns);
    })?;
    span.stills = stills;
    Ok(Inspection { report, span })
}
