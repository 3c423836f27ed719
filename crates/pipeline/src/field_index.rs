//! A spatial index over a field's wells (docs/model.md#field-scans): each well's path cut
//! into stretches of a few arcs, each stretch's axis-aligned box holding its arcs, the boxes
//! in an R-tree. A query with the reference's own boxes grown by the scan radius finds every
//! well that can come within the radius, touching only the boxes near the reference: the
//! cost follows the neighbours, not the size of the field.
//!
//! The R-tree is the `rstar` crate's (well kept, the georust project's; bulk loading by
//! sort-tile-recursive packing, envelope queries, any dimension): a hand-written grid would
//! need a cell size to suit both a pad's 2 m slot spacing and a field's 10 km extent.

use boresight_survey::{Method, Trajectory};
use rayon::prelude::*;
use rstar::{AABB, RTree, RTreeObject};

/// Arcs per box: short enough that a box of a curving well is not mostly empty, long enough
/// that a field of 2,000 wells of 300 stations is a tree of 75,000 boxes, not 600,000.
const ARCS_PER_BOX: usize = 8;

/// One stretch of one well, as the tree holds it.
#[derive(Debug, Clone)]
struct Stretch {
    well: usize,
    envelope: AABB<[f64; 3]>,
}

impl RTreeObject for Stretch {
    type Envelope = AABB<[f64; 3]>;

    fn envelope(&self) -> Self::Envelope {
        self.envelope
    }
}

/// The R-tree of a field's wells, in the wells' frame (north, east, TVD) and length unit.
#[derive(Debug)]
pub struct FieldIndex {
    tree: RTree<Stretch>,
    wells: usize,
}

impl FieldIndex {
    /// The index of `wells` (their boxes computed in parallel; each tree entry knows its
    /// well's position in the slice).
    pub fn new(wells: &[&Trajectory]) -> Self {
        let stretches: Vec<Stretch> = wells
            .par_iter()
            .enumerate()
            .flat_map_iter(|(well, t)| {
                boxes(t)
                    .into_iter()
                    .map(move |envelope| Stretch { well, envelope })
            })
            .collect();
        FieldIndex {
            tree: RTree::bulk_load(stretches),
            wells: wells.len(),
        }
    }

    /// The wells of the index any of whose boxes come within `radius` of one of the
    /// reference's (in each axis: a superset of the wells within `radius` in space), in
    /// the order they were given.
    pub fn near(&self, reference: &Trajectory, radius: f64) -> Vec<usize> {
        let mut hit = vec![false; self.wells];
        for b in boxes(reference) {
            let (lo, hi) = (b.lower(), b.upper());
            let grown = AABB::from_corners(
                [lo[0] - radius, lo[1] - radius, lo[2] - radius],
                [hi[0] + radius, hi[1] + radius, hi[2] + radius],
            );
            for s in self.tree.locate_in_envelope_intersecting(&grown) {
                hit[s.well] = true;
            }
        }
        (0..self.wells).filter(|&w| hit[w]).collect()
    }

    /// Boxes in the tree.
    pub fn boxes(&self) -> usize {
        self.tree.size()
    }
}

/// The boxes of a well's path: per stretch of [`ARCS_PER_BOX`] arcs, the box of its
/// stations grown by the largest distance of an arc from its chord. A well of one station
/// is the box of its point. Non-finite positions (never from a computed trajectory) would
/// make no box.
fn boxes(t: &Trajectory) -> Vec<AABB<[f64; 3]>> {
    let (n, e, v) = (t.north(), t.east(), t.tvd());
    let s = t.stations();
    let (md, inc, azi) = (s.md(), s.inc_radians(), s.azi_radians());
    // The sagitta bounds a minimum-curvature arc; every other method's path between two
    // stations has the interval's length too, so lies within half of it of an end.
    let arcs = t.method() == Method::MinimumCurvature;
    let count = n.len();
    if count == 0 {
        return Vec::new();
    }
    let point = |k: usize| [n[k], e[k], v[k]];
    if count == 1 {
        return vec![AABB::from_point(point(0))];
    }
    (0..count - 1)
        .step_by(ARCS_PER_BOX)
        .map(|first| {
            let last = (first + ARCS_PER_BOX).min(count - 1);
            let mut lo = point(first);
            let mut hi = lo;
            let mut bulge: f64 = 0.0;
            for k in first + 1..=last {
                let p = point(k);
                for a in 0..3 {
                    lo[a] = lo[a].min(p[a]);
                    hi[a] = hi[a].max(p[a]);
                }
                let length = md[k] - md[k - 1];
                bulge = bulge.max(if arcs {
                    arc_bulge(length, inc[k - 1], azi[k - 1], inc[k], azi[k])
                } else {
                    0.5 * length.abs() + 1e-9
                });
            }
            AABB::from_corners(
                [lo[0] - bulge, lo[1] - bulge, lo[2] - bulge],
                [hi[0] + bulge, hi[1] + bulge, hi[2] + bulge],
            )
        })
        .collect()
}

/// The farthest a minimum-curvature arc of `length` between two directions strays from its
/// chord: the sagitta R (1 − cos β/2), R = length / β, for a dogleg β up to π (the arc then
/// projects onto its chord, so every point lies within the sagitta of the chord, hence of
/// the endpoints' box); beyond π, or when rounding makes it larger, half the length (every
/// point of an arc is within half its length of one of its ends).
fn arc_bulge(length: f64, i1: f64, a1: f64, i2: f64, a2: f64) -> f64 {
    let half = 0.5 * length.abs();
    let h = ((0.5 * (i2 - i1)).sin().powi(2)
        + i1.sin() * i2.sin() * (0.5 * (a2 - a1)).sin().powi(2))
    .clamp(0.0, 1.0);
    let beta = 2.0 * h.sqrt().asin();
    if !beta.is_finite() || beta > std::f64::consts::PI - 1e-9 {
        return half;
    }
    if beta < 1e-9 {
        // A straight line (the sagitta of a 100 m interval is below 1e-7 m here); a
        // hair of margin for rounding in the positions.
        return 1e-9 * half.max(1.0);
    }
    let sagitta = length.abs() / beta * (1.0 - (0.5 * beta).cos());
    sagitta.min(half) * (1.0 + 1e-9) + 1e-9
}

#[cfg(test)]
mod tests {
    use super::*;
    use boresight_survey::{Stations, TieIn};
    use rstar::Envelope as _;

    fn well(north: f64, east: f64, azi: f64, build: f64) -> Trajectory {
        let md: Vec<f64> = (0..=40).map(|k| 30.0 * f64::from(k)).collect();
        let inc: Vec<f64> = md.iter().map(|m| (m * build).min(80.0)).collect();
        let azi = vec![azi; md.len()];
        let stations = Stations::from_degrees(md, inc, azi).expect("a well"); // ok: test
        let tie = TieIn {
            north,
            east,
            ..TieIn::default()
        };
        Trajectory::compute(stations, &tie, Method::MinimumCurvature).expect("a trajectory") // ok: test
    }

    #[test]
    fn the_sagitta_bounds_the_arc_and_half_its_length_bounds_the_rest() {
        // A quarter circle of radius 100 (length 50π): sagitta 100 (1 − cos 45°).
        let pi = std::f64::consts::PI;
        let b = arc_bulge(50.0 * pi, 0.0, 0.0, 0.5 * pi, 0.0);
        assert!((b - 100.0 * (1.0 - (0.25 * pi).cos())).abs() < 1e-6, "{b}");
        // A reversal (dogleg π): half the length.
        let b = arc_bulge(10.0, 0.5 * pi, 0.0, 0.5 * pi, pi);
        assert!((b - 5.0).abs() < 1e-9, "{b}");
        // Straight: no bulge to speak of.
        assert!(arc_bulge(30.0, 0.3, 1.0, 0.3, 1.0) < 1e-7);
    }

    #[test]
    fn every_point_of_a_well_lies_in_one_of_its_boxes() {
        let w = well(5.0, -3.0, 70.0, 0.3);
        let b = boxes(&w);
        for k in 0..1200 {
            let at = w.at_md(f64::from(k)).expect("on the well"); // ok: test
            let p = [at.north, at.east, at.tvd];
            assert!(
                b.iter().any(|bx| bx.contains_point(&p)),
                "MD {k}: {p:?} in no box"
            );
        }
    }

    #[test]
    fn the_index_finds_the_wells_within_the_radius_and_leaves_the_far_ones() {
        let wells: Vec<Trajectory> = (0..30)
            .map(|k| well(400.0 * f64::from(k), 0.0, 90.0, 0.1))
            .collect();
        let refs: Vec<&Trajectory> = wells.iter().collect();
        let index = FieldIndex::new(&refs);
        let reference = well(0.0, 10.0, 0.0, 0.0);
        let near = index.near(&reference, 1000.0);
        // The reference is vertical at (0, 10): wells up to 1,000 m north of it, and one
        // box's reach beyond (a superset), never one of those within.
        for (k, w) in wells.iter().enumerate() {
            let closest = (0..w.north().len())
                .map(|i| {
                    let (n, e) = (w.north()[i], w.east()[i] - 10.0);
                    (n * n + e * e).sqrt()
                })
                .fold(f64::INFINITY, f64::min);
            if closest <= 1000.0 {
                assert!(near.contains(&k), "well {k} at {closest:.1} m missed");
            }
        }
        assert!(near.len() < 6, "{near:?}");
        assert_eq!(index.boxes(), 30 * 5);
    }
}
