//! A station estimate that does not depend on toolface (docs/model.md#stations-while-moving): for a depth bin of a
//! moving, spinning tool, and for a still in which the tool turned.
//!
//! The plain mean of body-frame vectors that rotate about the tool axis shrinks their
//! cross-axial parts (inclination low, dip high). Here each sample goes through the sensor
//! model to body vectors, is rotated about the tool axis to a common toolface (taken from
//! the fluxgates: the cross-axial field stays well defined at vertical, where the gravity
//! toolface does not), and the rotated vectors are averaged robustly. Accelerations (|g|
//! away from 1 g beyond the bin's own scatter) and field spikes are left out and counted;
//! a bin that lost more than [`MOVING_FRACTION`] of its samples is flagged `MOVING`. The
//! station's raw readings are the sensor model's forward image of the averaged vectors, so
//! that the rest of the pipeline (solve, multi-station analysis, QC) is the same for every
//! kind of station.

use std::f64::consts::PI;

use boresight_solver::angle::wrap_pi;
use boresight_solver::{SolveModel, Solver, Vector3, angles_from_body};
use boresight_stations::{
    NoiseFloor, RawStation, StationConfig, WindowEstimator, average, robust_mean,
};
use boresight_types::Sample;

/// A moving bin that lost more than this share of its samples is flagged `MOVING`.
pub const MOVING_FRACTION: f64 = 0.3;

/// A still whose fluxgate toolface spans less than this (radians) did not turn: it keeps
/// the plain mean (and the stop-and-go goldens their last bits).
const STILL_TURN: f64 = 0.5 * PI / 180.0;

/// A sample's body vectors: gravity (g) and field (nT).
type Body = (Vector3<f64>, Vector3<f64>);

/// The toolface-free estimator of docs/model.md#stations-while-moving, around the run's sensor model.
#[derive(Debug, Clone)]
pub struct ToolfaceFree {
    solver: Solver,
}

impl ToolfaceFree {
    pub fn new(solver: Solver) -> Self {
        Self { solver }
    }
}

fn rotate_z(v: &Vector3<f64>, c: f64, s: f64) -> Vector3<f64> {
    Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z)
}

/// Which values lie within `k` standard deviations (at least `floor`) of `centre`. The
/// standard deviation is that of the sample-to-sample noise, from successive differences
/// (1.4826 × their median absolute value / √2): a winch jerk that lasts most of a bin shifts
/// many samples but changes only twice, so it neither widens the limit nor hides inside it,
/// as it would with the spread about a median.
fn within(values: &[f64], centre: f64, k: f64, floor: f64) -> Vec<bool> {
    let mut steps: Vec<f64> = values.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
    steps.sort_by(f64::total_cmp);
    let median = steps.get(steps.len() / 2).copied().unwrap_or(0.0);
    let sigma = 1.4826 * median / std::f64::consts::SQRT_2;
    let limit = k * sigma.max(floor);
    values.iter().map(|v| (v - centre).abs() <= limit).collect()
}

impl WindowEstimator for ToolfaceFree {
    fn estimate(
        &self,
        samples: &[Sample],
        config: &StationConfig,
        truncated: bool,
        moving: bool,
    ) -> Option<RawStation> {
        // Eq. 10 has no exact forward image: it keeps the plain mean.
        if samples.len() < 3 || self.solver.model() != SolveModel::Exact {
            return average(samples, config, truncated);
        }
        let body: Vec<Body> = samples
            .iter()
            .map(|s| {
                self.solver
                    .body_vectors(&Vector3::from(s.accel), &Vector3::from(s.mag))
            })
            .collect();
        let psi: Vec<f64> = body.iter().map(|(_, m)| m.y.atan2(m.x)).collect();
        let (c, s) = psi
            .iter()
            .fold((0.0, 0.0), |(c, s), p| (c + p.cos(), s + p.sin()));
        let reference = s.atan2(c);
        let turned = psi
            .iter()
            .any(|p| wrap_pi(p - reference).abs() > STILL_TURN);
        if !moving && !turned {
            return average(samples, config, truncated);
        }
        // Accelerations: |g| off 1 g beyond 3.5 sigmas of the bin's sample noise (at least
        // 2 mg); spikes: |m| off its median beyond 3.5 sigmas (at least 20 nT).
        let g_norm: Vec<f64> = body.iter().map(|(g, _)| g.norm()).collect();
        let m_norm: Vec<f64> = body.iter().map(|(_, m)| m.norm()).collect();
        let mut sorted = m_norm.clone();
        let (m_centre, _) = robust_mean(&mut sorted);
        let g_ok = within(&g_norm, 1.0, 3.5, 0.002);
        let m_ok = within(&m_norm, m_centre, 3.5, 20.0);
        let kept: Vec<usize> = (0..samples.len()).filter(|&i| g_ok[i] && m_ok[i]).collect();
        let rejected = samples.len() - kept.len();
        if kept.len() < 3 {
            return None;
        }
        // Every kept sample turned to the common toolface.
        let turned: Vec<Body> = kept
            .iter()
            .map(|&i| {
                let d = reference - psi[i];
                let (c, s) = (d.cos(), d.sin());
                (rotate_z(&body[i].0, c, s), rotate_z(&body[i].1, c, s))
            })
            .collect();
        let mean_of = |f: &dyn Fn(&Body) -> f64| {
            let mut v: Vec<f64> = turned.iter().map(f).collect();
            robust_mean(&mut v)
        };
        let g = [
            mean_of(&|x| x.0.x),
            mean_of(&|x| x.0.y),
            mean_of(&|x| x.0.z),
        ];
        let m = [
            mean_of(&|x| x.1.x),
            mean_of(&|x| x.1.y),
            mean_of(&|x| x.1.z),
        ];
        let g_mean = Vector3::new(g[0].0, g[1].0, g[2].0);
        let m_mean = Vector3::new(m[0].0, m[1].0, m[2].0);
        // The noise floor: the scatter of the samples' own angles, over √n.
        let mean_angles = angles_from_body(&g_mean, &m_mean);
        let n = turned.len() as f64;
        // Each sample solved once; its three angles read from that.
        let angles: Vec<boresight_solver::BodyAngles> =
            turned.iter().map(|(g, m)| angles_from_body(g, m)).collect();
        let spread = |f: &dyn Fn(&boresight_solver::BodyAngles) -> f64| {
            let mut v: Vec<f64> = angles.iter().map(f).collect();
            robust_mean(&mut v).1 / n.sqrt()
        };
        let floor = NoiseFloor {
            inclination: spread(&|a| a.inclination),
            azimuth: spread(&|a| wrap_pi(a.azimuth_mag - mean_angles.azimuth_mag)),
            dip: spread(&|a| a.dip),
        };
        let probe = self.solver.probe();
        let accel = probe.accelerometer.raw_from_true(&g_mean);
        let mag = probe.magnetometer.raw_from_true(&m_mean);
        let used = |f: &dyn Fn(&Sample) -> Option<f64>| {
            let v: Vec<f64> = kept.iter().filter_map(|&i| f(&samples[i])).collect();
            (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
        };
        let md = used(&|s| s.md);
        let md_std = md.map(|mean| {
            let v: Vec<f64> = kept.iter().filter_map(|&i| samples[i].md).collect();
            (v.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / v.len().max(2) as f64).sqrt()
        });
        let (first, last) = (samples.first()?, samples.last()?);
        // A moving bin scatters by design: NOISY says its estimate is poor (floors of more
        // than 0.05° of inclination or dip, or 0.1° of azimuth above 5° of inclination); a
        // still keeps its limits.
        let accel_std = Vector3::new(g[0].1, g[1].1, g[2].1);
        let mag_std = Vector3::new(m[0].1, m[1].1, m[2].1);
        let noisy = if moving {
            floor.inclination.max(floor.dip) > 0.05f64.to_radians()
                || (floor.azimuth > 0.1f64.to_radians()
                    && mean_angles.inclination > 5f64.to_radians())
        } else {
            accel_std.max() > config.noisy_accel || mag_std.max() > config.noisy_mag
        };
        Some(RawStation {
            md,
            t_start_ns: first.t_ns,
            t_end_ns: last.t_ns,
            samples: u32::try_from(kept.len()).unwrap_or(u32::MAX),
            accel,
            mag,
            accel_std,
            mag_std,
            md_std,
            temp: used(&|s| s.temp),
            noisy,
            truncated,
            rejected: u32::try_from(rejected).unwrap_or(u32::MAX),
            moving: moving && rejected as f64 > MOVING_FRACTION * samples.len() as f64,
            floor: Some(floor),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use boresight_solver::forward::{Attitude, EarthField, ideal_body_vectors};
    use boresight_solver::{MountingAngles, NorthReference, ProbeModel, TriadModel};

    /// A probe with tilted, misaligned fluxgates, biases and scales.
    fn solver() -> Solver {
        let mounting = MountingAngles {
            beta1: 25f64.to_radians(),
            beta2: 25f64.to_radians(),
            delta_beta1: 0.3f64.to_radians(),
            ..Default::default()
        };
        let probe = ProbeModel {
            magnetometer: TriadModel::from_mounting(
                "magnetometer",
                mounting,
                Vector3::new(120.0, -80.0, 40.0),
                Vector3::new(1.002, 0.998, 1.001),
            )
            .expect("model"), // ok: test
            accelerometer: TriadModel::new(
                "accelerometer",
                boresight_solver::Matrix3::identity(),
                Vector3::new(0.001, -0.001, 0.0005),
                Vector3::new(1.001, 0.999, 1.0),
            )
            .expect("model"), // ok: test
        };
        Solver::new(probe, SolveModel::Exact, NorthReference::new(0.0, 0.0)).expect("solver") // ok: test
    }

    const FIELD: EarthField = EarthField {
        gravity: 1.0,
        b_total: 50_000.0,
        dip: 1.134_464_013_796_314, // 65°
    };

    /// Samples of a tool at `inc`, `azi` (degrees) turning `spin` degrees per sample, with
    /// `jerk(k)` g added along its axis.
    fn samples(
        s: &Solver,
        inc: f64,
        azi: f64,
        spin: f64,
        jerk: &dyn Fn(usize) -> f64,
    ) -> Vec<Sample> {
        (0..400)
            .map(|k| {
                let att = Attitude {
                    inclination: inc.to_radians(),
                    azimuth: azi.to_radians(),
                    toolface: (spin * k as f64).to_radians(),
                };
                let (mut g, m) = ideal_body_vectors(&att, &FIELD);
                g.z += jerk(k);
                let (rg, rm) = s.probe().raw_from_true(&g, &m);
                Sample {
                    t_ns: k as i64 * 20_000_000,
                    accel: rg.into(),
                    mag: rm.into(),
                    md: Some(100.0 + 0.01 * k as f64),
                    temp: None,
                }
            })
            .collect()
    }

    #[test]
    fn a_spinning_bin_gives_the_attitude_that_a_plain_mean_loses() {
        let s = solver();
        let bin = samples(&s, 30.0, 70.0, 1.3, &|_| 0.0);
        let config = StationConfig::default();
        let est = ToolfaceFree::new(s.clone());
        let station = est.estimate(&bin, &config, false, true).expect("station"); // ok: test
        let a = s.solve(&station.accel, &station.mag).angles;
        assert!((a.inclination.to_degrees() - 30.0).abs() < 1e-9, "{a:?}");
        assert!((a.azimuth_mag.to_degrees() - 70.0).abs() < 1e-9, "{a:?}");
        assert!((a.dip - FIELD.dip).abs() < 1e-9);
        assert_eq!((station.rejected, station.moving), (0, false));
        // The MD is the mean of the samples used.
        assert!((station.md.expect("md") - 101.995).abs() < 1e-9); // ok: test
        let plain = average(&bin, &config, false).expect("plain"); // ok: test
        let p = s.solve(&plain.accel, &plain.mag).angles;
        assert!((p.inclination.to_degrees() - 30.0).abs() > 5.0, "{p:?}");
    }

    #[test]
    fn a_jerk_is_left_out_and_a_bin_that_is_mostly_jerk_is_moving() {
        let s = solver();
        let est = ToolfaceFree::new(s.clone());
        let config = StationConfig::default();
        // 10% of the samples jerked by 0.05 g: left out, the attitude unchanged.
        let bin = samples(&s, 30.0, 70.0, 1.3, &|k| if k < 40 { 0.05 } else { 0.0 });
        let st = est.estimate(&bin, &config, false, true).expect("station"); // ok: test
        assert_eq!((st.rejected, st.moving, st.samples), (40, false, 360));
        let a = s.solve(&st.accel, &st.mag).angles;
        assert!((a.inclination.to_degrees() - 30.0).abs() < 1e-9, "{a:?}");
        // 40%: MOVING.
        let bin = samples(&s, 30.0, 70.0, 1.3, &|k| if k < 160 { 0.05 } else { 0.0 });
        let st = est.estimate(&bin, &config, false, true).expect("station"); // ok: test
        assert_eq!((st.rejected, st.moving), (160, true));
    }

    #[test]
    fn a_still_that_did_not_turn_keeps_the_plain_mean_and_one_that_turned_is_derotated() {
        let s = solver();
        let est = ToolfaceFree::new(s.clone());
        let config = StationConfig::default();
        let still = samples(&s, 12.0, 200.0, 0.0, &|_| 0.0);
        assert_eq!(
            est.estimate(&still, &config, false, false),
            average(&still, &config, false)
        );
        let turning = samples(&s, 12.0, 200.0, 0.2, &|_| 0.0);
        let st = est
            .estimate(&turning, &config, false, false)
            .expect("station"); // ok: test
        let a = s.solve(&st.accel, &st.mag).angles;
        assert!((a.azimuth_mag.to_degrees() - 200.0).abs() < 1e-9, "{a:?}");
        assert!(st.floor.is_some());
    }
}
