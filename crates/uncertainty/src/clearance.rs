//! Clearance between two wells (docs/model.md#clearance): for each reference station the point of
//! 3D closest approach on the offset's minimum-curvature arcs, the two wells' pedal-curve
//! radii along the centre-to-centre line, and the ISCWSA separation factor (SPE 187073).
//!
//! The closest approach is searched over the offset's arcs, not its stations: the closest
//! point between two offset stations is the usual case. The arcs are held in a tree of
//! bounding balls (an arc lies within half its length of its middle), built over runs of
//! consecutive arcs, and searched branch and bound: a query visits O(log n) nodes when the
//! wells are apart, so a reference of n stations against an offset of m costs about
//! n log m, not n m.

use crate::Covariance;

/// A well as the clearance needs it: stations (MD, and inclination and azimuth in radians,
/// in the frame of north and east), positions, and the covariance at each station, in
/// one length unit (positions) and its square (covariances).
#[derive(Debug, Clone, Copy)]
pub struct Well<'a> {
    /// MDs.
    pub md: &'a [f64],
    /// Inclinations, rad.
    pub inc: &'a [f64],
    /// Azimuths, rad.
    pub azi: &'a [f64],
    /// North coordinates.
    pub north: &'a [f64],
    /// East coordinates.
    pub east: &'a [f64],
    /// TVDs.
    pub tvd: &'a [f64],
    /// The covariance at each station (NEV).
    pub covariance: &'a [Covariance],
}

impl Well<'_> {
    fn point(&self, k: usize) -> [f64; 3] {
        [self.north[k], self.east[k], self.tvd[k]]
    }

    fn tangent(&self, k: usize) -> [f64; 3] {
        let (si, ci) = self.inc[k].sin_cos();
        let (sa, ca) = self.azi[k].sin_cos();
        [si * ca, si * sa, ci]
    }
}

/// The separation factor's constants (docs/model.md#clearance), in the wells' length unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeparationRule {
    /// k, the scaling factor (3.5).
    pub k: f64,
    /// σ_pa, the project-ahead uncertainty (0.5 m).
    pub sigma_pa: f64,
    /// S_m, the surface margin (0.3 m).
    pub surface_margin: f64,
    /// R_r + R_o, the two hole radii.
    pub hole_radii: f64,
}

impl SeparationRule {
    /// SF = (D − R_r − R_o − S_m) / (k √(σ_r² + σ_o² + σ_pa²)).
    pub fn separation_factor(&self, distance: f64, ref_pcr: f64, offset_pcr: f64) -> f64 {
        let spread =
            (ref_pcr * ref_pcr + offset_pcr * offset_pcr + self.sigma_pa * self.sigma_pa).sqrt();
        (distance - self.hole_radii - self.surface_margin) / (self.k * spread)
    }

    /// The centre-to-centre distance at which the separation factor would be 1 with these
    /// two radii: R_r + R_o + S_m + k √(σ_r² + σ_o² + σ_pa²), the wells' combined
    /// uncertainty as a ladder plot draws it (docs/model.md#clearance-plots).
    pub fn distance_at_unit_sf(&self, ref_pcr: f64, offset_pcr: f64) -> f64 {
        let spread =
            (ref_pcr * ref_pcr + offset_pcr * offset_pcr + self.sigma_pa * self.sigma_pa).sqrt();
        self.hole_radii + self.surface_margin + self.k * spread
    }
}

/// The closest approach of the offset to one reference station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Approach {
    /// Row of the reference well.
    pub ref_row: usize,
    /// The offset's interval (stations `interval` and `interval + 1`) the point lies on.
    pub interval: usize,
    /// The offset's MD at the point.
    pub offset_md: f64,
    /// The point on the offset: north, east, TVD.
    pub offset_point: [f64; 3],
    /// Horizontal bearing from the reference station to the offset point, rad, [0, 2π).
    pub bearing: f64,
    /// Centre-to-centre distance.
    pub distance: f64,
    /// 1σ of each well along the centre-to-centre line.
    pub ref_pcr: f64,
    /// The offset's.
    pub offset_pcr: f64,
    /// The ISCWSA separation factor.
    pub sf: f64,
    /// The centre-to-centre distance at which the SF would be 1 here
    /// ([`SeparationRule::distance_at_unit_sf`]).
    pub sf_one_distance: f64,
    /// The offset point's direction seen along the reference, rad in [0, 2π): clockwise
    /// from the reference's high side in the plane normal to it, the travelling cylinder's
    /// angle ([`highside_angle`]).
    pub highside: f64,
}

/// One arc of the offset: from station `k` to `k + 1`.
#[derive(Debug, Clone, Copy)]
struct Arc {
    start: [f64; 3],
    /// Unit tangent at the start.
    t: [f64; 3],
    /// Unit normal towards the turn (zero for a straight interval).
    n: [f64; 3],
    /// Dogleg (rad) and length.
    dogleg: f64,
    length: f64,
    end: [f64; 3],
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// A dogleg below this is a straight line (the sagitta of a 100 m interval is 1e-10 m).
const STRAIGHT: f64 = 1e-11;

impl Arc {
    fn new(w: &Well<'_>, k: usize) -> Arc {
        let t0 = w.tangent(k);
        let t1 = w.tangent(k + 1);
        // The dogleg from the half-angle chord, accurate for small angles.
        let chord = norm(sub(t1, t0));
        let dogleg = 2.0 * (0.5 * chord).min(1.0).asin();
        let c = dot(t0, t1);
        let n = if dogleg > STRAIGHT && dogleg < std::f64::consts::PI - 1e-9 {
            let v = [t1[0] - c * t0[0], t1[1] - c * t0[1], t1[2] - c * t0[2]];
            let l = norm(v);
            [v[0] / l, v[1] / l, v[2] / l]
        } else {
            [0.0; 3]
        };
        Arc {
            start: w.point(k),
            t: t0,
            n,
            dogleg: if n == [0.0; 3] { 0.0 } else { dogleg },
            length: w.md[k + 1] - w.md[k],
            end: w.point(k + 1),
        }
    }

    /// The point at arc length `s` from the start.
    fn at(&self, s: f64) -> [f64; 3] {
        if self.dogleg == 0.0 || self.length == 0.0 {
            return std::array::from_fn(|i| self.start[i] + s * self.t[i]);
        }
        let r = self.length / self.dogleg;
        let phi = s / r;
        let along = r * phi.sin();
        let across = 2.0 * r * (0.5 * phi).sin().powi(2);
        std::array::from_fn(|i| self.start[i] + along * self.t[i] + across * self.n[i])
    }

    /// The unit tangent at arc length `s`.
    fn tangent_at(&self, s: f64) -> [f64; 3] {
        if self.dogleg == 0.0 || self.length == 0.0 {
            return self.t;
        }
        let phi = self.dogleg * (s / self.length);
        let (sp, cp) = phi.sin_cos();
        std::array::from_fn(|i| cp * self.t[i] + sp * self.n[i])
    }

    /// The arc length of the point closest to `p`, and that point.
    fn closest(&self, p: [f64; 3]) -> (f64, [f64; 3]) {
        let q = sub(p, self.start);
        let (qt, qn) = (dot(q, self.t), dot(q, self.n));
        let s = if self.dogleg == 0.0 || self.length == 0.0 {
            qt.clamp(0.0, self.length)
        } else {
            // On the circle the distance is least at φ = atan2(q·t, R − q·n); on the arc,
            // there or at an end.
            let r = self.length / self.dogleg;
            let phi = qt.atan2(r - qn);
            if (0.0..=self.dogleg).contains(&phi) {
                r * phi
            } else {
                let (d0, d1) = (norm(sub(p, self.start)), norm(sub(p, self.end)));
                if d0 <= d1 { 0.0 } else { self.length }
            }
        };
        let x = if s == self.length {
            self.end
        } else {
            self.at(s)
        };
        (s, x)
    }

    /// The ball that holds the arc: its middle, and half its length.
    fn ball(&self) -> Ball {
        Ball {
            centre: self.at(0.5 * self.length),
            radius: 0.5 * self.length * (1.0 + 1e-12) + 1e-12,
        }
    }
}

#[derive(Debug, Clone, Copy)]
struct Ball {
    centre: [f64; 3],
    radius: f64,
}

impl Ball {
    /// The smallest ball holding both.
    fn union(a: Ball, b: Ball) -> Ball {
        let d = norm(sub(b.centre, a.centre));
        if d + b.radius <= a.radius {
            return a;
        }
        if d + a.radius <= b.radius {
            return b;
        }
        let radius = 0.5 * (d + a.radius + b.radius);
        let f = (radius - a.radius) / d;
        Ball {
            centre: std::array::from_fn(|i| a.centre[i] + f * (b.centre[i] - a.centre[i])),
            radius: radius * (1.0 + 1e-12),
        }
    }

    fn lower_bound(&self, p: [f64; 3]) -> f64 {
        (norm(sub(p, self.centre)) - self.radius).max(0.0)
    }
}

/// Arcs per leaf of the tree.
const LEAF: usize = 8;

#[derive(Debug, Clone, Copy)]
struct Node {
    ball: Ball,
    /// Arcs `lo..hi`; children `left`, `right` (indices into the node list) unless a leaf.
    lo: usize,
    hi: usize,
    children: Option<(usize, usize)>,
}

/// An offset well prepared for closest-approach queries.
#[derive(Debug, Clone)]
pub struct OffsetIndex {
    arcs: Vec<Arc>,
    nodes: Vec<Node>,
}

impl OffsetIndex {
    /// The tree of the offset's arcs.
    pub fn new(offset: &Well<'_>) -> Self {
        let arcs: Vec<Arc> = (0..offset.md.len().saturating_sub(1))
            .map(|k| Arc::new(offset, k))
            .collect();
        let mut index = OffsetIndex {
            arcs,
            nodes: Vec::new(),
        };
        if !index.arcs.is_empty() {
            index.build(0, index.arcs.len());
        }
        index
    }

    /// Builds the node for arcs `lo..hi`, returning its index.
    fn build(&mut self, lo: usize, hi: usize) -> usize {
        if hi - lo <= LEAF {
            let ball = self.arcs[lo..hi]
                .iter()
                .map(Arc::ball)
                .reduce(Ball::union)
                .unwrap_or(Ball {
                    centre: [0.0; 3],
                    radius: 0.0,
                });
            self.nodes.push(Node {
                ball,
                lo,
                hi,
                children: None,
            });
            return self.nodes.len() - 1;
        }
        let mid = lo + (hi - lo) / 2;
        let left = self.build(lo, mid);
        let right = self.build(mid, hi);
        let ball = Ball::union(self.nodes[left].ball, self.nodes[right].ball);
        self.nodes.push(Node {
            ball,
            lo,
            hi,
            children: Some((left, right)),
        });
        self.nodes.len() - 1
    }

    /// The offset's point closest to `p`: (interval, arc length along it, point,
    /// distance). `None` for an offset of fewer than two stations.
    pub fn closest(&self, p: [f64; 3]) -> Option<(usize, f64, [f64; 3], f64)> {
        let root = self.nodes.len().checked_sub(1)?;
        let mut best: Option<(usize, f64, [f64; 3], f64)> = None;
        let mut stack = vec![root];
        while let Some(i) = stack.pop() {
            let node = &self.nodes[i];
            if best.is_some_and(|b| node.ball.lower_bound(p) > b.3) {
                continue;
            }
            match node.children {
                None => {
                    for k in node.lo..node.hi {
                        let (s, x) = self.arcs[k].closest(p);
                        let d = norm(sub(p, x));
                        // The first interval wins a tie: a station shared by two arcs
                        // belongs to the one it starts.
                        if best.is_none_or(|b| d < b.3 || (d == b.3 && k < b.0)) {
                            best = Some((k, s, x, d));
                        }
                    }
                }
                Some((l, r)) => {
                    // The nearer child last, so that it is searched first.
                    let (dl, dr) = (
                        self.nodes[l].ball.lower_bound(p),
                        self.nodes[r].ball.lower_bound(p),
                    );
                    if dl <= dr {
                        stack.push(r);
                        stack.push(l);
                    } else {
                        stack.push(l);
                        stack.push(r);
                    }
                }
            }
        }
        best
    }
}

/// `uᵀ C u`.
fn along(c: &Covariance, u: [f64; 3]) -> f64 {
    let m = &c.nev;
    let mut v = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            v += u[i] * m[(i, j)] * u[j];
        }
    }
    v
}

/// Where the offset comes closest to one reference station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Closest {
    /// Row of the reference well.
    pub ref_row: usize,
    /// The offset's interval (stations `interval` and `interval + 1`).
    pub interval: usize,
    /// Arc length into the interval, and its length.
    pub along: f64,
    /// The interval's arc length.
    pub length: f64,
    /// The offset's MD at the point.
    pub offset_md: f64,
    /// North, east, TVD of the offset point, and the offset's inclination and azimuth
    /// there (rad).
    pub point: [f64; 3],
    /// Inclination there, rad.
    pub inc: f64,
    /// Azimuth there, rad.
    pub azi: f64,
    /// Centre-to-centre distance.
    pub distance: f64,
}

impl Closest {
    /// Where the point lies: at a station of the offset (`Ok(row)`), or between two.
    pub fn station(&self) -> Option<usize> {
        if self.along <= 0.0 {
            Some(self.interval)
        } else if self.along >= self.length {
            Some(self.interval + 1)
        } else {
            None
        }
    }
}

/// The closest approach of the offset (prepared as `index`) to the reference's station
/// `row`: `None` when the offset has fewer than two stations.
pub fn closest(
    reference: &Well<'_>,
    row: usize,
    offset: &Well<'_>,
    index: &OffsetIndex,
) -> Option<Closest> {
    closest_to(reference.point(row), row, offset, index)
}

/// The closest approach of the offset to any point `p` (north, east, TVD) of the
/// reference, `ref_row` the reference row it is reported with (for a point between
/// stations, the station above it).
pub fn closest_to(
    p: [f64; 3],
    ref_row: usize,
    offset: &Well<'_>,
    index: &OffsetIndex,
) -> Option<Closest> {
    let (k, s, x, distance) = index.closest(p)?;
    let arc = &index.arcs[k];
    let length = offset.md[k + 1] - offset.md[k];
    let offset_md = if s >= length {
        offset.md[k + 1]
    } else {
        offset.md[k] + s
    };
    let t = arc.tangent_at(s);
    let mut azi = t[1].atan2(t[0]);
    if azi < 0.0 {
        azi += std::f64::consts::TAU;
    }
    Some(Closest {
        ref_row,
        interval: k,
        along: s,
        length,
        offset_md,
        point: x,
        inc: t[2].clamp(-1.0, 1.0).acos(),
        azi: if t[0] == 0.0 && t[1] == 0.0 {
            offset.azi[k]
        } else {
            azi
        },
        distance,
    })
}

/// The clearance at a closest approach, given the reference's covariance at its station
/// and the offset's at the point.
pub fn approach(
    reference: &Well<'_>,
    c: &Closest,
    offset_covariance: &Covariance,
    rule: &SeparationRule,
) -> Approach {
    approach_at(
        reference.point(c.ref_row),
        (reference.inc[c.ref_row], reference.azi[c.ref_row]),
        &reference.covariance[c.ref_row],
        c,
        offset_covariance,
        rule,
    )
}

/// The direction of `d` (north, east, TVD) seen along a well of inclination `inc` and
/// azimuth `azi` (rad): clockwise from the well's high side, in the plane normal to the
/// well, rad in [0, 2π) (docs/model.md#clearance-plots). At a vertical station the high
/// side is the station's azimuth (north where it is 0); straight ahead or behind is 0.
pub fn highside_angle(inc: f64, azi: f64, d: [f64; 3]) -> f64 {
    let (si, ci) = inc.sin_cos();
    let (sa, ca) = azi.sin_cos();
    // High side: up the hole's low side's opposite, in the normal plane; right: 90°
    // clockwise from it looking down the hole.
    let high = [ci * ca, ci * sa, -si];
    let right = [-sa, ca, 0.0];
    let (h, r) = (dot(d, high), dot(d, right));
    if h == 0.0 && r == 0.0 {
        return 0.0;
    }
    r.atan2(h).rem_euclid(std::f64::consts::TAU)
}

/// [`approach`] from any point `p` of the reference, its direction there (`inc`, `azi`,
/// rad) and its covariance there (a point between stations: docs/model.md#clearance).
pub fn approach_at(
    p: [f64; 3],
    (inc, azi): (f64, f64),
    reference_covariance: &Covariance,
    c: &Closest,
    offset_covariance: &Covariance,
    rule: &SeparationRule,
) -> Approach {
    let d = sub(c.point, p);
    let u = if c.distance > 0.0 {
        [d[0] / c.distance, d[1] / c.distance, d[2] / c.distance]
    } else {
        [0.0; 3]
    };
    let mut bearing = d[1].atan2(d[0]);
    if bearing < 0.0 {
        bearing += std::f64::consts::TAU;
    }
    if d[0] == 0.0 && d[1] == 0.0 {
        bearing = 0.0;
    }
    let ref_pcr = along(reference_covariance, u).max(0.0).sqrt();
    let offset_pcr = along(offset_covariance, u).max(0.0).sqrt();
    Approach {
        ref_row: c.ref_row,
        interval: c.interval,
        offset_md: c.offset_md,
        offset_point: c.point,
        bearing,
        distance: c.distance,
        ref_pcr,
        offset_pcr,
        sf: rule.separation_factor(c.distance, ref_pcr, offset_pcr),
        sf_one_distance: rule.distance_at_unit_sf(ref_pcr, offset_pcr),
        highside: highside_angle(inc, azi, d),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A well along a circle in the north-vertical plane: a 90° build over 100·π/2 m.
    fn quarter_circle(stations: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<[f64; 3]>) {
        let r = 100.0;
        let mut md = Vec::new();
        let mut inc = Vec::new();
        let mut azi = Vec::new();
        let mut p = Vec::new();
        for k in 0..stations {
            let phi = std::f64::consts::FRAC_PI_2 * k as f64 / (stations - 1) as f64;
            md.push(r * phi);
            inc.push(phi);
            azi.push(0.0);
            p.push([r * (1.0 - phi.cos()), 0.0, r * phi.sin()]);
        }
        (md, inc, azi, p)
    }

    #[test]
    fn the_closest_point_is_on_the_arc_between_stations() {
        let (md, inc, azi, p) = quarter_circle(3);
        let north: Vec<f64> = p.iter().map(|x| x[0]).collect();
        let east = vec![0.0; 3];
        let tvd: Vec<f64> = p.iter().map(|x| x[2]).collect();
        let cov = vec![Covariance::default(); 3];
        let w = Well {
            md: &md,
            inc: &inc,
            azi: &azi,
            north: &north,
            east: &east,
            tvd: &tvd,
            covariance: &cov,
        };
        let index = OffsetIndex::new(&w);
        // From the circle's centre every point is 100 m away; from a point 10 m east of
        // the circle at 30°, the closest is the circle's point at 30°.
        let phi = 30f64.to_radians();
        let on = [100.0 * (1.0 - phi.cos()), 0.0, 100.0 * phi.sin()];
        let q = [on[0], 10.0, on[2]];
        let (k, s, x, d) = index.closest(q).unwrap(); // ok: test
        assert_eq!(k, 0);
        assert!((s - 100.0 * phi).abs() < 1e-9, "{s}");
        assert!((d - 10.0).abs() < 1e-9 && norm(sub(x, on)) < 1e-9);
        // Outward from the circle, in its plane, at 60°.
        let phi = 60f64.to_radians();
        let q = [100.0 - 150.0 * phi.cos(), 0.0, 150.0 * phi.sin()];
        let (k, s, _, d) = index.closest(q).unwrap(); // ok: test
        assert_eq!(k, 1);
        assert!((md[1] + s - 100.0 * phi).abs() < 1e-9 && (d - 50.0).abs() < 1e-9);
        // Beyond the end: the end station.
        let (k, s, _, _) = index.closest([200.0, 0.0, 200.0]).unwrap(); // ok: test
        assert_eq!((k, s), (1, md[2] - md[1]));
    }

    #[test]
    fn the_tree_finds_what_a_search_of_every_arc_finds() {
        let (md, inc, azi, p) = quarter_circle(2001);
        let north: Vec<f64> = p.iter().map(|x| x[0]).collect();
        let east: Vec<f64> = p.iter().map(|x| 3.0 * x[0].sin()).collect();
        let tvd: Vec<f64> = p.iter().map(|x| x[2]).collect();
        let cov = vec![Covariance::default(); md.len()];
        let w = Well {
            md: &md,
            inc: &inc,
            azi: &azi,
            north: &north,
            east: &east,
            tvd: &tvd,
            covariance: &cov,
        };
        let index = OffsetIndex::new(&w);
        for i in 0..200 {
            let t = i as f64;
            let q = [
                50.0 + 40.0 * (t * 0.37).sin(),
                20.0 * (t * 0.11).cos(),
                60.0 + 30.0 * (t * 0.23).sin(),
            ];
            let (_, _, _, d) = index.closest(q).unwrap(); // ok: test
            let brute = index
                .arcs
                .iter()
                .map(|a| norm(sub(q, a.closest(q).1)))
                .fold(f64::INFINITY, f64::min);
            assert!((d - brute).abs() < 1e-9, "{d} vs {brute}");
        }
    }

    #[test]
    fn separation_factor_of_the_standard_set() {
        // Offset 01 at MD 0: D 100 m, no uncertainty, 36 in and 24 in holes.
        let rule = SeparationRule {
            k: 3.5,
            sigma_pa: 0.5,
            surface_margin: 0.3,
            hole_radii: 30.0 * 0.0254,
        };
        let sf = rule.separation_factor(100.0, 0.0, 0.0);
        // The workbook's 56.5360212478774 used 3.281 ft per m for the holes.
        assert!((sf - 56.5360212478774).abs() < 3e-5, "{sf}");
    }

    #[test]
    fn the_travelling_cylinder_angle_is_clockwise_from_the_high_side() {
        let deg = |a: f64| a.to_degrees();
        let h = std::f64::consts::FRAC_PI_2;
        // Horizontal, heading north: up is the high side, east is 90° looking down the hole,
        // below is 180°, west 270°.
        for (d, want) in [
            ([0.0, 0.0, -5.0], 0.0),
            ([0.0, 5.0, 0.0], 90.0),
            ([0.0, 0.0, 5.0], 180.0),
            ([0.0, -5.0, 0.0], 270.0),
            // Ahead along the hole, with a part to the right: still 90°.
            ([20.0, 5.0, 0.0], 90.0),
        ] {
            let got = deg(highside_angle(h, 0.0, d));
            assert!((got - want).abs() < 1e-9, "{d:?}: {got} not {want}");
        }
        // Inclined 30° heading east: the high side points on east and up.
        let (s, c) = 30f64.to_radians().sin_cos();
        let high = [0.0, c, -s];
        assert!(deg(highside_angle(30f64.to_radians(), h, high)).abs() < 1e-9);
        // North of a well heading east is on its left: 270°.
        let got = deg(highside_angle(30f64.to_radians(), h, [4.0, 0.0, 0.0]));
        assert!((got - 270.0).abs() < 1e-9, "{got}");
        // Vertical: from the azimuth (here 0, so north), clockwise seen from above.
        let got = deg(highside_angle(0.0, 0.0, [0.0, 3.0, 0.0]));
        assert!((got - 90.0).abs() < 1e-9, "{got}");
        assert_eq!(highside_angle(0.0, 0.0, [0.0, 0.0, 7.0]), 0.0);
    }

    #[test]
    fn the_distance_at_unit_sf_has_unit_sf() {
        let rule = SeparationRule {
            k: 3.5,
            sigma_pa: 0.5,
            surface_margin: 0.3,
            hole_radii: 0.4,
        };
        let d = rule.distance_at_unit_sf(2.0, 3.0);
        assert!((rule.separation_factor(d, 2.0, 3.0) - 1.0).abs() < 1e-12);
    }
}
