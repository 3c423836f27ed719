//! The field scan (docs/model.md#field-scans): a reference well against every well of a
//! field that can come within a scan radius of it. The field's R-tree
//! ([`FieldIndex`](crate::FieldIndex)) picks the candidates from their geometry alone; only
//! they get a covariance, each computed once; their clearance is `clearance`'s, the minima
//! between reference stations included. The alarm report is one row per well: its least
//! separation factor, where, and the status the operator's rule gives it.

use boresight_survey::Trajectory;
use boresight_uncertainty::clearance::SeparationRule;

use crate::clearance::clearance_of;
use crate::well_model::WellModel;
use crate::{
    ClearanceRow, FieldIndex, OffsetClearance, OffsetWell, PipelineError, UncertaintySettings,
};

/// What a scan found.
#[derive(Debug, Clone)]
pub struct FieldScan {
    /// The clearance of every well that comes within the radius (centre to centre, at a
    /// reference station or at a minimum between stations), in the field's order.
    pub wells: Vec<OffsetClearance>,
    /// Wells in the field.
    pub field: usize,
    /// Wells the index found near (their clearance computed); those of them farther than
    /// the radius are not in [`FieldScan::wells`].
    pub candidates: usize,
    /// Boxes in the field's index.
    pub boxes: usize,
}

/// The reference against the wells of `field` within `radius` (the wells' length unit):
/// candidates by the field's index, their clearance computed in parallel.
pub fn scan(
    reference: &Trajectory,
    field: &[OffsetWell],
    uncertainty: &UncertaintySettings,
    rule: &SeparationRule,
    radius: f64,
) -> Result<FieldScan, PipelineError> {
    let model = WellModel::One(uncertainty.clone());
    let reference = OffsetWell {
        model: Some(model.clone()),
        ..OffsetWell::survey(String::new(), reference.clone())
    };
    scan_with(&reference, field, &model, rule, radius)
}

/// [`scan`] of wells each with its own model where it has one (a well file's program):
/// the reference (an [`OffsetWell`] for its model and lineage) under its model, a field
/// well without a model of its own under `run_model`; a field well whose lineage shares the
/// reference's path compared from where they part.
pub fn scan_with(
    reference_well: &OffsetWell,
    field: &[OffsetWell],
    run_model: &WellModel,
    rule: &SeparationRule,
    radius: f64,
) -> Result<FieldScan, PipelineError> {
    let reference = &reference_well.trajectory;
    let reference_model = reference_well.model.as_ref().unwrap_or(run_model);
    let trajectories: Vec<&Trajectory> = field.iter().map(|w| &w.trajectory).collect();
    let index = FieldIndex::new(&trajectories);
    let candidates: Vec<&OffsetWell> = index
        .near(reference, radius)
        .into_iter()
        .map(|k| &field[k])
        .collect();
    let all = clearance_of(
        reference,
        (reference_model, &reference_well.lineage),
        &candidates,
        run_model,
        rule,
    )?;
    let wells = all.into_iter().filter(|o| within(o, radius)).collect();
    Ok(FieldScan {
        wells,
        field: field.len(),
        candidates: candidates.len(),
        boxes: index.boxes(),
    })
}

/// Whether an offset's clearance rows (at stations or between them) come within `radius`
/// centre to centre.
pub(crate) fn within(o: &OffsetClearance, radius: f64) -> bool {
    o.rows
        .iter()
        .any(|r| r.approach.distance.is_finite() && r.approach.distance <= radius)
}

/// A well's status under the operator's rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// At or above the review limit.
    Ok,
    /// Below the review limit: an engineer looks at it.
    Review,
    /// Below the stop limit (or no finite separation factor): drilling stops.
    Stop,
}

impl Status {
    /// The name in the alarm report.
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::Review => "review",
            Status::Stop => "stop",
        }
    }
}

/// The alarm rule: SF below `stop` stops drilling, below `review` is reviewed
/// (docs/model.md#field-scans).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AlarmRule {
    /// The stop limit.
    pub stop: f64,
    /// The review limit (at least the stop limit).
    pub review: f64,
}

impl Default for AlarmRule {
    /// SF < 1.0 stop, < 1.5 review: the ISCWSA separation rule's usual levels.
    fn default() -> Self {
        Self {
            stop: 1.0,
            review: 1.5,
        }
    }
}

impl AlarmRule {
    /// The status of a separation factor; one that is not a number is a stop (nothing
    /// says the wells are apart).
    pub fn status(&self, sf: f64) -> Status {
        if sf.is_nan() || sf < self.stop {
            Status::Stop
        } else if sf < self.review {
            Status::Review
        } else {
            Status::Ok
        }
    }
}

/// One row of the alarm report.
#[derive(Debug, Clone)]
pub struct WellAlarm {
    /// The well.
    pub name: String,
    /// Its row of least separation factor (`None`: no reference station to compare).
    pub minimum: Option<ClearanceRow>,
    /// The rule's status at it.
    pub status: Status,
}

/// The alarm report of a scan, one row per well in the field's order.
pub fn alarms(wells: &[OffsetClearance], rule: &AlarmRule) -> Vec<WellAlarm> {
    wells
        .iter()
        .map(|o| {
            let minimum = o.minimum().copied();
            WellAlarm {
                name: o.name.clone(),
                status: rule.status(minimum.map_or(f64::NAN, |r| r.approach.sf)),
                minimum,
            }
        })
        .collect()
}

/// The default scan radius, m.
pub const DEFAULT_RADIUS_M: f64 = 1000.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rule_orders_stop_review_ok() {
        let r = AlarmRule::default();
        assert_eq!(r.status(0.99), Status::Stop);
        assert_eq!(r.status(1.0), Status::Review);
        assert_eq!(r.status(1.49), Status::Review);
        assert_eq!(r.status(1.5), Status::Ok);
        assert_eq!(r.status(f64::NAN), Status::Stop);
        assert_eq!(r.status(f64::INFINITY), Status::Ok);
        assert!(Status::Stop > Status::Review && Status::Review > Status::Ok);
    }
}
