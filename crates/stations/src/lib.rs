//! Samples to raw stations (docs/model.md#stations): the step between reading a log and
//! solving it.
//! Stations from a continuous log: windows in which the tool stood still,
//! trimmed at both ends and averaged robustly; or, for logs recorded while the tool
//! moves, one station per depth bin.
//!
//! ```
//! use boresight_stations::{StationConfig, StationFinder, StillDetector};
//! use boresight_types::Sample;
//!
//! // Ten seconds standing still at 50 Hz at 300 m, then the winch moves on.
//! let mut finder = StationFinder::Stills(StillDetector::new(StationConfig::default()));
//! let mut found = Vec::new();
//! for k in 0..700 {
//!     let md = if k < 500 { 300.0 } else { 300.0 + (k - 500) as f64 * 0.03 };
//!     let s = Sample { t_ns: k * 20_000_000, accel: [0.0, 0.0, 1.0], mag: [20_000.0, 0.0, 45_000.0], md: Some(md), temp: None };
//!     finder.push(s, &mut |st| found.push(st));
//! }
//! finder.finish(false, &mut |st| found.push(st));
//! assert_eq!(found.len(), 1);
//! assert_eq!(found[0].md, Some(300.0));
//! // The still lasts while the depth stays within 0.05 m (samples 0 to 501: the first
//! // step of 0.03 m is within it), less 0.5 s (25 samples) trimmed at each end.
//! assert_eq!(found[0].samples, 502 - 2 * 25);
//! ```

#![warn(missing_docs)]

use nalgebra::Vector3;

use boresight_types::Sample;

/// How stills are found. Units: ns, m, g, nT.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StationConfig {
    /// Shortest still kept, after trimming.
    pub min_duration_ns: i64,
    /// Time dropped at the start (the tool settles) and the end (the winch starts).
    pub trim_ns: i64,
    /// Largest depth change within a still, from its first sample.
    pub depth_tolerance: f64,
    /// Largest departure of an accelerometer component from the still's first samples.
    pub accel_tolerance: f64,
    /// Largest departure of a fluxgate component.
    pub mag_tolerance: f64,
    /// Scatter (per-axis standard deviation, the largest axis) above which a station is NOISY.
    pub noisy_accel: f64,
    /// Fluxgate scatter above which a station is NOISY, nT.
    pub noisy_mag: f64,
}

impl StationConfig {
    /// Default shortest still kept, s (after trimming).
    pub const DEFAULT_MIN_STILL_S: f64 = 3.0;
    /// Default trim at each end of a still, s.
    pub const DEFAULT_TRIM_S: f64 = 0.5;
    /// Default largest depth change within a still, m.
    pub const DEFAULT_DEPTH_TOLERANCE_M: f64 = 0.05;
    /// Default largest accelerometer change within a still, g.
    pub const DEFAULT_ACCEL_TOLERANCE_G: f64 = 0.02;
    /// Default largest fluxgate change within a still, nT.
    pub const DEFAULT_MAG_TOLERANCE_NT: f64 = 300.0;
    /// Default accelerometer scatter above which a station is `NOISY`, g (1σ, worst axis).
    pub const DEFAULT_NOISY_ACCEL_G: f64 = 0.003;
    /// Default fluxgate scatter above which a station is `NOISY`, nT.
    pub const DEFAULT_NOISY_MAG_NT: f64 = 60.0;

    /// The configuration with durations in seconds (as people give them) and the other
    /// limits in their units; a negative trim is none.
    pub fn with_seconds(
        min_still_s: f64,
        trim_s: f64,
        depth_tolerance: f64,
        accel_tolerance: f64,
        mag_tolerance: f64,
        noisy_accel: f64,
        noisy_mag: f64,
    ) -> Self {
        Self {
            min_duration_ns: (min_still_s * 1e9) as i64,
            trim_ns: (trim_s.max(0.0) * 1e9) as i64,
            depth_tolerance,
            accel_tolerance,
            mag_tolerance,
            noisy_accel,
            noisy_mag,
        }
    }
}

impl Default for StationConfig {
    /// 3 s stills trimmed by 0.5 s, 0.05 m, 0.02 g and 300 nT of change; `NOISY` above
    /// 0.003 g and 60 nT.
    fn default() -> Self {
        Self::with_seconds(
            Self::DEFAULT_MIN_STILL_S,
            Self::DEFAULT_TRIM_S,
            Self::DEFAULT_DEPTH_TOLERANCE_M,
            Self::DEFAULT_ACCEL_TOLERANCE_G,
            Self::DEFAULT_MAG_TOLERANCE_NT,
            Self::DEFAULT_NOISY_ACCEL_G,
            Self::DEFAULT_NOISY_MAG_NT,
        )
    }
}

/// A station's averaged raw readings (the sensor model is not applied yet).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RawStation {
    /// MD, m (a stand run has none).
    pub md: Option<f64>,
    /// Start of the samples averaged, ns.
    pub t_start_ns: i64,
    /// End of the samples averaged, ns.
    pub t_end_ns: i64,
    /// Samples averaged (after trimming).
    pub samples: u32,
    /// Mean accelerometer readings, g.
    pub accel: Vector3<f64>,
    /// Mean fluxgate readings, nT.
    pub mag: Vector3<f64>,
    /// Per-axis standard deviations of the samples averaged.
    pub accel_std: Vector3<f64>,
    /// Per-axis standard deviations of the fluxgate samples, nT.
    pub mag_std: Vector3<f64>,
    /// Standard deviation of the depth within the station.
    pub md_std: Option<f64>,
    /// Mean temperature, °C.
    pub temp: Option<f64>,
    /// The scatter was above the configured limits.
    pub noisy: bool,
    /// The log was cut inside this station.
    pub truncated: bool,
    /// Samples of the window left out (accelerations, spikes) by a toolface-free estimate.
    pub rejected: u32,
    /// A moving window that lost too many samples to accelerations (`MOVING`).
    pub moving: bool,
    /// The noise floor of the estimate, when it was made sample by sample (docs/model.md#stations-while-moving).
    pub floor: Option<NoiseFloor>,
}

/// The 1σ uncertainty of a window's estimate from its own scatter (σ/√n), radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NoiseFloor {
    /// Inclination floor.
    pub inclination: f64,
    /// Azimuth floor.
    pub azimuth: f64,
    /// Dip floor.
    pub dip: f64,
}

/// Turns the samples of a window (a still, or a depth bin) into a station. The plain
/// robust mean ([`PlainMean`]) is this crate's; an estimator that does not depend on
/// toolface needs the sensor model and lives with it (the pipeline's).
pub trait WindowEstimator: Send + Sync + std::fmt::Debug {
    /// `moving`: the window is a depth bin of a moving tool, not a still.
    fn estimate(
        &self,
        samples: &[Sample],
        config: &StationConfig,
        truncated: bool,
        moving: bool,
    ) -> Option<RawStation>;
}

/// The robust mean of each raw component ([`average`]).
#[derive(Debug, Clone, Copy, Default)]
pub struct PlainMean;

impl WindowEstimator for PlainMean {
    fn estimate(
        &self,
        samples: &[Sample],
        config: &StationConfig,
        truncated: bool,
        _moving: bool,
    ) -> Option<RawStation> {
        average(samples, config, truncated)
    }
}

/// Mean of the values within 3 scaled MADs of the median, and their standard deviation:
/// a robust mean that shrugs off a few jolts. Summed as deviations from the median, so
/// that a constant reading averages to itself exactly. When more than half the values
/// equal the median (MAD = 0) the scale falls back to the mean absolute deviation.
pub fn robust_mean(values: &mut [f64]) -> (f64, f64) {
    let n = values.len();
    if n == 0 {
        return (f64::NAN, f64::NAN);
    }
    values.sort_by(f64::total_cmp);
    let median = if n % 2 == 1 {
        values[n / 2]
    } else {
        0.5 * (values[n / 2 - 1] + values[n / 2])
    };
    let mut dev: Vec<f64> = values.iter().map(|v| (v - median).abs()).collect();
    let mean_abs = dev.iter().sum::<f64>() / n as f64;
    dev.sort_by(f64::total_cmp);
    let mut scale = 1.4826 * dev[n / 2];
    if scale == 0.0 {
        scale = 1.2533 * mean_abs;
    }
    let keep = |v: &f64| scale == 0.0 || (v - median).abs() <= 3.0 * scale;
    let (mut sum, mut count) = (0.0, 0usize);
    for v in values.iter().filter(|v| keep(v)) {
        sum += v - median;
        count += 1;
    }
    let mean = median + sum / count as f64;
    let var = values
        .iter()
        .filter(|v| keep(v))
        .map(|v| (v - mean) * (v - mean))
        .sum::<f64>()
        / (count.max(2) - 1) as f64;
    (mean, var.sqrt())
}

/// Averages a window of samples into a station.
pub fn average(samples: &[Sample], config: &StationConfig, truncated: bool) -> Option<RawStation> {
    let first = samples.first()?;
    let last = samples.last()?;
    let column = |f: &dyn Fn(&Sample) -> f64| {
        let mut v: Vec<f64> = samples.iter().map(f).collect();
        robust_mean(&mut v)
    };
    let (ax, sx) = column(&|s| s.accel[0]);
    let (ay, sy) = column(&|s| s.accel[1]);
    let (az, sz) = column(&|s| s.accel[2]);
    let (mx, tx) = column(&|s| s.mag[0]);
    let (my, ty) = column(&|s| s.mag[1]);
    let (mz, tz) = column(&|s| s.mag[2]);
    let optional = |f: &dyn Fn(&Sample) -> Option<f64>| {
        let mut v: Vec<f64> = samples.iter().filter_map(f).collect();
        (!v.is_empty()).then(|| robust_mean(&mut v))
    };
    let md = optional(&|s| s.md);
    let temp = optional(&|s| s.temp);
    let accel_std = Vector3::new(sx, sy, sz);
    let mag_std = Vector3::new(tx, ty, tz);
    Some(RawStation {
        md: md.map(|m| m.0),
        t_start_ns: first.t_ns,
        t_end_ns: last.t_ns,
        samples: u32::try_from(samples.len()).unwrap_or(u32::MAX),
        accel: Vector3::new(ax, ay, az),
        mag: Vector3::new(mx, my, mz),
        accel_std,
        mag_std,
        md_std: md.map(|m| m.1),
        temp: temp.map(|t| t.0),
        noisy: accel_std.max() > config.noisy_accel || mag_std.max() > config.noisy_mag,
        truncated,
        rejected: 0,
        moving: false,
        floor: None,
    })
}

/// Finds stills in a stream of samples.
#[derive(Debug)]
pub struct StillDetector {
    config: StationConfig,
    estimator: std::sync::Arc<dyn WindowEstimator>,
    run: Vec<Sample>,
    /// The reference the run is compared with: the mean of its first samples.
    reference: Option<(Vector3<f64>, Vector3<f64>, Option<f64>)>,
    /// Samples that did not fit, while fewer than [`MISFITS_TO_END`] in a row: a noise
    /// spike stays in the still (the robust mean sets it aside), a move ends it.
    misfits: Vec<Sample>,
}

/// Consecutive samples that must leave the still's tolerances before it ends.
pub const MISFITS_TO_END: usize = 3;

impl StillDetector {
    /// A detector of stills with the plain robust mean.
    pub fn new(config: StationConfig) -> Self {
        Self::with_estimator(config, std::sync::Arc::new(PlainMean))
    }

    /// A detector of stills whose stations come from `estimator`.
    pub fn with_estimator(
        config: StationConfig,
        estimator: std::sync::Arc<dyn WindowEstimator>,
    ) -> Self {
        Self {
            config,
            estimator,
            run: Vec::new(),
            reference: None,
            misfits: Vec::new(),
        }
    }

    fn fits(&self, s: &Sample) -> bool {
        let Some((a, m, md)) = self.reference else {
            return true;
        };
        let c = &self.config;
        let depth_ok = match (md, s.md) {
            (Some(r), Some(d)) => (d - r).abs() <= c.depth_tolerance,
            (None, None) => true,
            _ => false,
        };
        depth_ok
            && (Vector3::from(s.accel) - a).amax() <= c.accel_tolerance
            && (Vector3::from(s.mag) - m).amax() <= c.mag_tolerance
    }

    /// Feeds a sample; emits a station when a still long enough ends.
    pub fn push(&mut self, s: Sample, emit: &mut dyn FnMut(RawStation)) {
        if self.fits(&s) {
            self.run.append(&mut self.misfits);
            self.run.push(s);
        } else {
            self.misfits.push(s);
            if self.misfits.len() < MISFITS_TO_END {
                return;
            }
            // The tool moved: the still ends before the misfits, a new run starts at
            // the last of them.
            let last = self.misfits.pop();
            self.misfits.clear();
            self.close(false, emit);
            self.run.extend(last);
        }
        // The reference settles on the mean of the run's first 10 samples.
        if self.run.len() <= 10 {
            let n = self.run.len() as f64;
            let a = self
                .run
                .iter()
                .map(|x| Vector3::from(x.accel))
                .sum::<Vector3<f64>>()
                / n;
            let m = self
                .run
                .iter()
                .map(|x| Vector3::from(x.mag))
                .sum::<Vector3<f64>>()
                / n;
            let md = match self.run.iter().map(|x| x.md).collect::<Option<Vec<f64>>>() {
                Some(v) => Some(v.iter().sum::<f64>() / n),
                None => self.run[0].md,
            };
            self.reference = Some((a, m, md));
        }
    }

    /// The end of the log: a still still open is a station (flagged TRUNCATED when the
    /// log was cut short inside it).
    pub fn finish(&mut self, truncated: bool, emit: &mut dyn FnMut(RawStation)) {
        self.close(truncated, emit);
    }

    fn close(&mut self, truncated: bool, emit: &mut dyn FnMut(RawStation)) {
        let run = std::mem::take(&mut self.run);
        self.misfits.clear();
        self.reference = None;
        let (Some(first), Some(last)) = (run.first(), run.last()) else {
            return;
        };
        let c = &self.config;
        let from = first.t_ns.saturating_add(c.trim_ns);
        // A still cut by the end of the log has no winch start to trim.
        let to = if truncated {
            last.t_ns
        } else {
            last.t_ns.saturating_sub(c.trim_ns)
        };
        if to.saturating_sub(from) < c.min_duration_ns {
            return;
        }
        let lo = run.partition_point(|s| s.t_ns < from);
        let hi = run.partition_point(|s| s.t_ns <= to);
        if let Some(station) = self.estimator.estimate(&run[lo..hi], c, truncated, false) {
            emit(station);
        }
    }
}

/// Continuous logging: one station per `bin` of depth, samples averaged robustly.
#[derive(Debug)]
pub struct DepthBinner {
    bin: f64,
    config: StationConfig,
    estimator: std::sync::Arc<dyn WindowEstimator>,
    current: Option<i64>,
    samples: Vec<Sample>,
}

impl DepthBinner {
    /// Bins of `bin` m of depth.
    pub fn new(bin: f64, config: StationConfig) -> Self {
        Self::with_estimator(bin, config, std::sync::Arc::new(PlainMean))
    }

    /// Bins of `bin` m whose stations come from `estimator`.
    pub fn with_estimator(
        bin: f64,
        config: StationConfig,
        estimator: std::sync::Arc<dyn WindowEstimator>,
    ) -> Self {
        Self {
            bin,
            config,
            estimator,
            current: None,
            samples: Vec::new(),
        }
    }

    /// Takes the next sample; a finished bin goes to `emit`.
    pub fn push(&mut self, s: Sample, emit: &mut dyn FnMut(RawStation)) {
        let Some(md) = s.md else {
            return; // no depth, no bin
        };
        let k = (md / self.bin).floor() as i64;
        if self.current.is_some_and(|c| c != k) {
            self.close(false, emit);
        }
        self.current = Some(k);
        self.samples.push(s);
    }

    /// Ends the log: the last bin goes to `emit` (flagged truncated when the log was cut).
    pub fn finish(&mut self, truncated: bool, emit: &mut dyn FnMut(RawStation)) {
        self.close(truncated, emit);
    }

    fn close(&mut self, truncated: bool, emit: &mut dyn FnMut(RawStation)) {
        let samples = std::mem::take(&mut self.samples);
        self.current = None;
        if samples.len() >= 3
            && let Some(station) = self
                .estimator
                .estimate(&samples, &self.config, truncated, true)
        {
            emit(station);
        }
    }
}

/// Either way of finding stations, behind one push/finish.
#[derive(Debug)]
pub enum StationFinder {
    /// Stills: where the tool stood still.
    Stills(StillDetector),
    /// Depth bins of a moving log.
    DepthBins(DepthBinner),
}

impl StationFinder {
    /// Takes the next sample; a finished station goes to `emit`.
    pub fn push(&mut self, s: Sample, emit: &mut dyn FnMut(RawStation)) {
        match self {
            StationFinder::Stills(d) => d.push(s, emit),
            StationFinder::DepthBins(d) => d.push(s, emit),
        }
    }

    /// Ends the log: a station still open goes to `emit`.
    pub fn finish(&mut self, truncated: bool, emit: &mut dyn FnMut(RawStation)) {
        match self {
            StationFinder::Stills(d) => d.finish(truncated, emit),
            StationFinder::DepthBins(d) => d.finish(truncated, emit),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(t_s: f64, md: f64, jitter: f64) -> Sample {
        Sample {
            t_ns: (t_s * 1e9) as i64,
            accel: [0.1 + jitter, 0.2, 0.97],
            mag: [20_000.0 + 1000.0 * jitter, 0.0, 44_000.0],
            md: Some(md),
            temp: Some(50.0),
        }
    }

    /// Moves at 1 m/s between stops of 10 s at 100, 130 and 160 m; 100 Hz.
    fn run() -> Vec<Sample> {
        let mut out = Vec::new();
        let mut t = 0.0;
        let mut md = 70.0;
        for stop in [100.0, 130.0, 160.0] {
            while md < stop {
                out.push(sample(t, md, 0.05 * (t * 7.0_f64).sin()));
                md += 0.01;
                t += 0.01;
            }
            md = stop;
            for _ in 0..1000 {
                out.push(sample(t, md, 0.0));
                t += 0.01;
            }
        }
        out
    }

    #[test]
    fn finds_each_stop_and_trims_it() {
        let mut d = StillDetector::new(StationConfig::default());
        let mut found = Vec::new();
        for s in run() {
            d.push(s, &mut |st| found.push(st));
        }
        d.finish(false, &mut |st| found.push(st));
        assert_eq!(found.len(), 3, "{found:?}");
        for (st, md) in found.iter().zip([100.0, 130.0, 160.0]) {
            assert!((st.md.expect("md") - md).abs() < 1e-9); // ok: test
            // 10 s still, 0.5 s trimmed at each end: 9 s of samples at 100 Hz.
            assert!((899..=902).contains(&st.samples), "{}", st.samples);
            assert!(!st.noisy && !st.truncated);
            assert_eq!(st.accel, Vector3::new(0.1, 0.2, 0.97));
        }
    }

    #[test]
    fn a_log_cut_inside_a_still_flags_it() {
        let samples = run();
        let cut = &samples[..samples.len() - 500];
        let mut d = StillDetector::new(StationConfig::default());
        let mut found = Vec::new();
        for s in cut {
            d.push(*s, &mut |st| found.push(st));
        }
        d.finish(true, &mut |st| found.push(st));
        assert_eq!(found.len(), 3);
        assert!(found[2].truncated && !found[1].truncated);
    }

    /// Gaussian noise that now and then strays past the tolerance does not split a still.
    #[test]
    fn single_outliers_do_not_split_a_still() {
        let mut samples = run();
        for (k, s) in samples.iter_mut().enumerate() {
            if k % 97 == 0 {
                s.accel[0] += 0.05; // beyond the 0.02 g tolerance, one sample at a time
            }
        }
        let mut d = StillDetector::new(StationConfig::default());
        let mut found = Vec::new();
        for s in samples {
            d.push(s, &mut |st| found.push(st));
        }
        d.finish(false, &mut |st| found.push(st));
        assert_eq!(found.len(), 3, "{found:?}");
        for st in &found {
            assert!(
                (st.accel.x - 0.1).abs() < 1e-12,
                "the spikes are set aside: {}",
                st.accel.x
            );
        }
    }

    #[test]
    fn robust_mean_ignores_a_jolt() {
        let mut v = vec![1.0; 99];
        v.push(50.0);
        let (m, s) = robust_mean(&mut v);
        assert_eq!(m, 1.0);
        assert_eq!(s, 0.0);
    }

    #[test]
    fn depth_bins() {
        let mut b = DepthBinner::new(10.0, StationConfig::default());
        let mut found = Vec::new();
        for i in 0..3000 {
            let md = 100.0 + i as f64 * 0.01;
            b.push(sample(i as f64 * 0.01, md, 0.0), &mut |st| found.push(st));
        }
        b.finish(false, &mut |st| found.push(st));
        assert_eq!(found.len(), 3);
        assert!((found[0].md.expect("md") - 104.995).abs() < 1e-6); // ok: test
    }
}
