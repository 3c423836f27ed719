//! Readings of separate channels (accelerometer, fluxgates, depth, temperature), each at
//! its own rate, to samples at the accelerometer's timestamps: the other channels are
//! interpolated linearly between their readings around each sample (docs/reference/formats.md: "depth is
//! interpolated to the sensor timestamps"). Memory holds only the accelerometer readings
//! that wait for the slower channels to pass them.

use std::collections::VecDeque;

use boresight_types::Sample;

/// One reading of one channel, in the tool's units (g, nT, m, °C).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reading {
    /// An accelerometer reading.
    Accel {
        /// Time, ns on the log's clock.
        t_ns: i64,
        /// Acceleration, g (gravity convention).
        g: [f64; 3],
    },
    /// A fluxgate reading.
    Mag {
        /// Time, ns.
        t_ns: i64,
        /// Field, nT.
        nt: [f64; 3],
    },
    /// A depth reading.
    Depth {
        /// Time, ns.
        t_ns: i64,
        /// Measured depth, m.
        md: f64,
    },
    /// A temperature reading.
    Temp {
        /// Time, ns.
        t_ns: i64,
        /// Temperature, °C.
        celsius: f64,
    },
}

impl Reading {
    /// The reading's time, ns.
    pub fn t_ns(&self) -> i64 {
        match *self {
            Reading::Accel { t_ns, .. }
            | Reading::Mag { t_ns, .. }
            | Reading::Depth { t_ns, .. }
            | Reading::Temp { t_ns, .. } => t_ns,
        }
    }
}

/// A channel's recent readings: enough to interpolate at the time of every accelerometer
/// reading still waiting (older ones are let go as the waiting ones are emitted).
#[derive(Debug, Clone, Default)]
struct Track<T: Copy> {
    readings: VecDeque<(i64, T)>,
}

trait Lerp: Copy {
    fn lerp(a: Self, b: Self, w: f64) -> Self;
}

impl Lerp for f64 {
    fn lerp(a: f64, b: f64, w: f64) -> f64 {
        a + (b - a) * w
    }
}

impl Lerp for [f64; 3] {
    fn lerp(a: Self, b: Self, w: f64) -> Self {
        std::array::from_fn(|k| a[k] + (b[k] - a[k]) * w)
    }
}

impl<T: Lerp> Track<T> {
    fn push(&mut self, t: i64, v: T) {
        self.readings.push_back((t, v));
    }

    fn is_empty(&self) -> bool {
        self.readings.is_empty()
    }

    /// Whether a value at `t` is known without waiting: the channel has passed `t`.
    fn covers(&self, t: i64) -> bool {
        self.readings.back().is_some_and(|(lt, _)| *lt >= t)
    }

    /// The value at `t`: interpolated between the two readings around it, else the
    /// nearest reading held (before the first, after the last).
    fn at(&self, t: i64) -> Option<T> {
        let r = &self.readings;
        let i = r.partition_point(|(rt, _)| *rt <= t);
        match (i.checked_sub(1).and_then(|k| r.get(k)), r.get(i)) {
            (Some(&(t0, v0)), Some(&(t1, v1))) if t1 > t0 => {
                Some(T::lerp(v0, v1, (t - t0) as f64 / (t1 - t0) as f64))
            }
            (Some(&(_, v0)), _) => Some(v0),
            (None, Some(&(_, v1))) => Some(v1),
            (None, None) => None,
        }
    }

    /// Lets go of readings no sample at or after `t` needs: keeps the last one at or
    /// before `t`.
    fn forget_before(&mut self, t: i64) {
        while self.readings.len() > 1 && self.readings[1].0 <= t {
            self.readings.pop_front();
        }
    }
}

/// Turns time-ordered readings into samples.
#[derive(Debug)]
pub struct Assembler {
    pending: VecDeque<(i64, [f64; 3])>,
    mag: Track<[f64; 3]>,
    depth: Track<f64>,
    temp: Track<f64>,
    /// How long an accelerometer reading waits for the other channels to pass its time
    /// before the last values are held (a log whose depth stops, or a stand run).
    max_wait_ns: i64,
    /// The first reading's time: channels silent for max_wait after it are taken as absent.
    first_ns: Option<i64>,
    /// Accelerometer readings before the first fluxgate reading have no field: dropped.
    pub dropped_without_mag: u64,
}

impl Assembler {
    /// An assembler that waits at most `max_wait_ns` for a slow channel before it emits a sample without it.
    pub fn new(max_wait_ns: i64) -> Self {
        Self {
            pending: VecDeque::new(),
            mag: Track::default(),
            depth: Track::default(),
            temp: Track::default(),
            max_wait_ns,
            first_ns: None,
            dropped_without_mag: 0,
        }
    }

    /// Feeds one reading; emits every sample that is now complete.
    pub fn push(&mut self, r: Reading, emit: &mut dyn FnMut(Sample)) {
        self.first_ns.get_or_insert(r.t_ns());
        match r {
            Reading::Accel { t_ns, g } => self.pending.push_back((t_ns, g)),
            Reading::Mag { t_ns, nt } => self.mag.push(t_ns, nt),
            Reading::Depth { t_ns, md } => self.depth.push(t_ns, md),
            Reading::Temp { t_ns, celsius } => self.temp.push(t_ns, celsius),
        }
        self.drain(r.t_ns(), false, emit);
    }

    /// Emits what is left at the end of the log, holding the last values.
    pub fn finish(&mut self, emit: &mut dyn FnMut(Sample)) {
        self.drain(i64::MAX, true, emit);
    }

    fn drain(&mut self, now: i64, end: bool, emit: &mut dyn FnMut(Sample)) {
        while let Some(&(t, g)) = self.pending.front() {
            // A channel that has not passed t yet may still be coming: wait for it, but
            // not longer than max_wait (a log without depth, or whose depth stopped).
            let waited_enough = end || now.saturating_sub(t) > self.max_wait_ns;
            // A channel never heard from is waited for only max_wait from the start.
            let ready = self.mag.covers(t)
                && (self.depth.covers(t) || (self.depth.is_empty() && self.quiet(t, now)))
                && (self.temp.covers(t) || (self.temp.is_empty() && self.quiet(t, now)));
            if !(ready || waited_enough) {
                break;
            }
            self.pending.pop_front();
            match self.mag.at(t) {
                Some(mag) => emit(Sample {
                    t_ns: t,
                    accel: g,
                    mag,
                    md: self.depth.at(t),
                    temp: self.temp.at(t),
                }),
                None => self.dropped_without_mag += 1,
            }
            self.mag.forget_before(t);
            self.depth.forget_before(t);
            self.temp.forget_before(t);
        }
    }

    /// Whether the log has run for max_wait without a word from a channel: then it has none.
    fn quiet(&mut self, t: i64, now: i64) -> bool {
        let first = *self.first_ns.get_or_insert(t);
        now.saturating_sub(first) > self.max_wait_ns
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64) -> [f64; 3] {
        [x, 0.0, 0.0]
    }

    #[test]
    fn interpolates_slow_channels_at_accelerometer_times() {
        let mut a = Assembler::new(1_000);
        let mut out = Vec::new();
        let mut emit = |s: Sample| out.push(s);
        a.push(Reading::Depth { t_ns: 0, md: 100.0 }, &mut emit);
        a.push(
            Reading::Mag {
                t_ns: 0,
                nt: v(10.0),
            },
            &mut emit,
        );
        a.push(Reading::Accel { t_ns: 0, g: v(1.0) }, &mut emit);
        a.push(Reading::Accel { t_ns: 5, g: v(1.0) }, &mut emit);
        a.push(
            Reading::Mag {
                t_ns: 10,
                nt: v(20.0),
            },
            &mut emit,
        );
        a.push(
            Reading::Depth {
                t_ns: 10,
                md: 101.0,
            },
            &mut emit,
        );
        a.push(
            Reading::Accel {
                t_ns: 12,
                g: v(1.0),
            },
            &mut emit,
        );
        a.finish(&mut emit);
        assert_eq!(out.len(), 3);
        assert_eq!(out[1].mag, v(15.0));
        assert_eq!(out[1].md, Some(100.5));
        assert_eq!(out[2].md, Some(101.0)); // held after the last reading
        assert_eq!(out[0].temp, None);
    }

    /// A slow channel keeps its history while faster ones wait: interpolation stays right
    /// for samples that waited (here for a depth channel at a tenth of the rate).
    #[test]
    fn waiting_samples_keep_their_own_values() {
        let mut a = Assembler::new(1_000_000);
        let mut out = Vec::new();
        for k in 0..100i64 {
            let t = k * 10;
            a.push(
                Reading::Accel {
                    t_ns: t,
                    g: v(k as f64),
                },
                &mut |s| out.push(s),
            );
            a.push(
                Reading::Mag {
                    t_ns: t,
                    nt: v(k as f64),
                },
                &mut |s| out.push(s),
            );
            if k % 10 == 0 {
                a.push(
                    Reading::Depth {
                        t_ns: t,
                        md: k as f64,
                    },
                    &mut |s| out.push(s),
                );
            }
        }
        a.finish(&mut |s| out.push(s));
        assert_eq!(out.len(), 100);
        for s in &out[..91] {
            assert_eq!(s.mag[0], s.accel[0]);
            assert_eq!(s.md, Some(s.accel[0]), "{s:?}");
        }
    }

    #[test]
    fn accelerometer_before_any_field_is_dropped() {
        let mut a = Assembler::new(10);
        let mut n = 0;
        a.push(Reading::Accel { t_ns: 0, g: v(1.0) }, &mut |_| n += 1);
        a.finish(&mut |_| n += 1);
        assert_eq!(n, 0);
        assert_eq!(a.dropped_without_mag, 1);
    }
}
