//! Synthetic probe logs (for fixtures, tests and demos): the forward model of §1-4 driven
//! along a well path, with a winch that stops at survey points, sensor noise and a toolface
//! that turns while the tool moves. Deterministic for a given seed.

use std::f64::consts::TAU;

use nalgebra::Vector3;

use boresight_solver::ProbeModel;
use boresight_solver::forward::{Attitude, EarthField, ideal_body_vectors};
use boresight_types::Sample;

/// A small, fast, seedable generator (xoshiro256**, seeded by SplitMix64).
#[derive(Debug, Clone)]
pub struct Rng([u64; 4]);

impl Rng {
    /// A generator seeded with `seed` (the same seed, the same run).
    pub fn new(seed: u64) -> Self {
        let mut x = seed;
        let mut next = || {
            x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = x;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        };
        Rng([next(), next(), next(), next()])
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.0;
        let result = s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Standard normal (Box-Muller).
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos()
    }

    fn noise3(&mut self, sigma: f64) -> Vector3<f64> {
        Vector3::new(self.normal(), self.normal(), self.normal()) * sigma
    }
}

/// The shape of a logging run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunShape {
    /// Where the run starts and ends (m MD).
    pub start_md: f64,
    /// Where the run ends (m MD).
    pub end_md: f64,
    /// Where the winch stops (m MD, increasing, within the run).
    pub stops: Vec<f64>,
    /// Seconds the winch stands at each stop.
    pub stop_seconds: f64,
    /// Winch speed (m/s).
    pub speed: f64,
    /// Sensor sample rate, Hz.
    pub rate_hz: f64,
    /// 1σ sensor noise, g and nT.
    pub noise_accel: f64,
    /// 1σ fluxgate noise, nT.
    pub noise_mag: f64,
    /// Extra accelerometer scatter while moving (vibration), 1σ in g.
    pub vibration: f64,
    /// Extra fluxgate scatter while moving, 1σ in nT.
    pub noise_mag_moving: f64,
    /// Toolface turn rate while moving, rad/s.
    pub toolface_rate: f64,
    /// Temperature at surface and gradient (°C, °C per m of MD).
    pub surface_temp: f64,
    /// Temperature gradient, °C per m of MD.
    pub temp_gradient: f64,
    /// Log clock at the start, ns.
    pub t0_ns: i64,
    /// A field that moves with the tool (a magnetised drill string), body frame x, y, z
    /// (z along the axis), nT: added to the Earth's before the fluxgates see it.
    pub interference: Vector3<f64>,
}

impl Default for RunShape {
    fn default() -> Self {
        Self {
            start_md: 0.0,
            end_md: 1000.0,
            stops: Vec::new(),
            stop_seconds: 12.0,
            speed: 1.0,
            rate_hz: 50.0,
            noise_accel: 2e-4,
            noise_mag: 5.0,
            vibration: 2e-3,
            noise_mag_moving: 0.0,
            toolface_rate: 0.2,
            surface_temp: 20.0,
            temp_gradient: 0.03,
            t0_ns: 1_765_000_000_000_000_000,
            interference: Vector3::zeros(),
        }
    }
}

/// The truth of one stop: what the log should solve to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TruthStation {
    /// The stop's MD, m.
    pub md: f64,
    /// Radians; azimuth from true north, and from magnetic north.
    pub inclination: f64,
    /// Azimuth from true north, radians.
    pub azimuth: f64,
    /// Azimuth from magnetic north, radians.
    pub azimuth_mag: f64,
    /// Toolface during the stop, radians.
    pub toolface: f64,
    /// When the stop starts, ns on the log's clock.
    pub t_start_ns: i64,
    /// When it ends, ns.
    pub t_end_ns: i64,
    /// Probe temperature, °C.
    pub temp: f64,
}

/// Drives the probe along the path. `direction_at(md)` gives (inclination, true azimuth)
/// in radians; `declination` (radians, east positive) turns it into a magnetic azimuth.
pub fn simulate_run(
    shape: &RunShape,
    probe: &ProbeModel,
    field: &EarthField,
    declination: f64,
    direction_at: &dyn Fn(f64) -> (f64, f64),
    seed: u64,
    emit: &mut dyn FnMut(Sample),
) -> Vec<TruthStation> {
    let mut rng = Rng::new(seed);
    let dt = 1.0 / shape.rate_hz;
    let mut t = 0.0_f64;
    let mut md = shape.start_md;
    let mut toolface = rng.uniform() * TAU;
    let mut truths = Vec::new();
    let mut stops = shape.stops.iter().copied().peekable();
    let temp_at = |md: f64| shape.surface_temp + shape.temp_gradient * md;
    let mut sample = |t: f64, md: f64, toolface: f64, moving: bool, rng: &mut Rng| {
        let (inc, azi) = direction_at(md);
        let att = Attitude {
            inclination: inc,
            azimuth: azi - declination,
            toolface,
        };
        let (g, m) = ideal_body_vectors(&att, field);
        let (mut rg, mut rm) = probe.raw_from_true(&g, &(m + shape.interference));
        rg += rng.noise3(shape.noise_accel);
        rm += rng.noise3(shape.noise_mag);
        if moving {
            rg += rng.noise3(shape.vibration);
            rm += rng.noise3(shape.noise_mag_moving);
        }
        emit(Sample {
            t_ns: shape.t0_ns + (t * 1e9).round() as i64,
            accel: rg.into(),
            mag: rm.into(),
            md: Some(md),
            temp: Some(temp_at(md)),
        });
    };
    loop {
        let target = stops.peek().copied().unwrap_or(shape.end_md);
        // Move to the target at the winch speed.
        while md < target {
            sample(t, md, toolface, true, &mut rng);
            t += dt;
            md = (md + shape.speed * dt).min(target);
            toolface = (toolface + shape.toolface_rate * dt).rem_euclid(TAU);
        }
        if stops.next().is_none() {
            sample(t, md, toolface, false, &mut rng);
            break;
        }
        // Stand still.
        let start = t;
        let steps = (shape.stop_seconds * shape.rate_hz).round() as usize;
        for _ in 0..steps {
            sample(t, md, toolface, false, &mut rng);
            t += dt;
        }
        let (inc, azi) = direction_at(md);
        truths.push(TruthStation {
            md,
            inclination: inc,
            azimuth: azi.rem_euclid(TAU),
            azimuth_mag: (azi - declination).rem_euclid(TAU),
            toolface,
            t_start_ns: shape.t0_ns + (start * 1e9).round() as i64,
            t_end_ns: shape.t0_ns + ((t - dt) * 1e9).round() as i64,
            temp: temp_at(md),
        });
    }
    truths
}

/// The shape of a stand run for calibration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StandShape {
    /// Still orientations, spread over the sphere.
    pub count: usize,
    /// Seconds the probe stands in each orientation.
    pub still_seconds: f64,
    /// Time to turn from one orientation to the next.
    pub turn_seconds: f64,
    /// Sensor sample rate, Hz.
    pub rate_hz: f64,
    /// 1σ noise, g and nT.
    pub noise_accel: f64,
    /// 1σ fluxgate noise, nT.
    pub noise_mag: f64,
}

/// A stand run: the orientations of `shape` (a deterministic spiral in inclination and
/// azimuth, random toolface), still in turn with sweeps between them; no depth.
pub fn stand_run(
    shape: &StandShape,
    probe: &ProbeModel,
    field: &EarthField,
    seed: u64,
    emit: &mut dyn FnMut(Sample),
) -> Vec<Attitude> {
    let StandShape {
        count,
        still_seconds,
        turn_seconds,
        rate_hz,
        noise_accel,
        noise_mag,
    } = *shape;
    let noise = (noise_accel, noise_mag);
    let mut rng = Rng::new(seed);
    let dt = 1.0 / rate_hz;
    let mut t = 0.0;
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let attitudes: Vec<Attitude> = (0..count)
        .map(|k| {
            let z = 1.0 - 2.0 * (k as f64 + 0.5) / count as f64;
            Attitude {
                inclination: z.clamp(-1.0, 1.0).acos(),
                azimuth: (golden * k as f64).rem_euclid(TAU),
                toolface: rng.uniform() * TAU,
            }
        })
        .collect();
    let mut push = |att: &Attitude, t: f64, rng: &mut Rng| {
        let (g, m) = ideal_body_vectors(att, field);
        let (rg, rm) = probe.raw_from_true(&g, &m);
        emit(Sample {
            t_ns: (t * 1e9).round() as i64,
            accel: (rg + rng.noise3(noise.0)).into(),
            mag: (rm + rng.noise3(noise.1)).into(),
            md: None,
            temp: Some(25.0),
        });
    };
    for (k, att) in attitudes.iter().enumerate() {
        if k > 0 {
            // Turning: the readings sweep between the two orientations.
            let prev = attitudes[k - 1];
            let steps = (turn_seconds * rate_hz).round() as usize;
            for j in 0..steps {
                let w = (j as f64 + 0.5) / steps as f64;
                let mid = Attitude {
                    inclination: prev.inclination + w * (att.inclination - prev.inclination),
                    azimuth: prev.azimuth + w * (att.azimuth - prev.azimuth),
                    toolface: prev.toolface + w * (att.toolface - prev.toolface),
                };
                push(&mid, t, &mut rng);
                t += dt;
            }
        }
        for _ in 0..(still_seconds * rate_hz).round() as usize {
            push(att, t, &mut rng);
            t += dt;
        }
    }
    attitudes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_generator_is_deterministic_and_normal() {
        let mut a = Rng::new(42);
        let mut b = Rng::new(42);
        assert_eq!(a.next_u64(), b.next_u64());
        let n = 100_000;
        let v: Vec<f64> = (0..n).map(|_| a.normal()).collect();
        let mean = v.iter().sum::<f64>() / n as f64;
        let var = v.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n as f64;
        assert!(
            mean.abs() < 0.01 && (var - 1.0).abs() < 0.02,
            "{mean} {var}"
        );
    }

    #[test]
    fn a_run_stops_where_told() {
        let shape = RunShape {
            start_md: 0.0,
            end_md: 100.0,
            stops: vec![30.0, 60.0, 90.0],
            speed: 2.0,
            ..RunShape::default()
        };
        let field = EarthField {
            gravity: 1.0,
            b_total: 50_000.0,
            dip: 1.1,
        };
        let mut n = 0;
        let truths = simulate_run(
            &shape,
            &ProbeModel::ideal(),
            &field,
            0.0,
            &|_| (0.5, 1.0),
            7,
            &mut |_| n += 1,
        );
        assert_eq!(truths.len(), 3);
        assert_eq!(truths[1].md, 60.0);
        // 50 m/s travel... 100 m at 2 m/s = 50 s, plus 3 stops of 12 s, at 50 Hz.
        assert!((n as f64 - (50.0 + 36.0) * 50.0).abs() < 5.0, "{n}");
    }
}
