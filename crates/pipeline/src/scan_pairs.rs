//! Every pair of a field's wells within a scan radius (`scan --all`,
//! docs/model.md#field-scans): the field's R-tree built once, each well's candidates from
//! it, and each pair compared once. The reference of a pair is the well that starts
//! shallower (a sidetrack's parent, so that its kick-off is found), the earlier in the
//! field's order at a tie; each reference's covariance is computed once for all of its
//! pairs.

use boresight_uncertainty::clearance::SeparationRule;
use rayon::prelude::*;

use crate::clearance::clearance_of;
use crate::scan::within;
use crate::well_model::WellModel;
use crate::{FieldIndex, OffsetClearance, OffsetWell, PipelineError, UncertaintySettings};

/// What a scan of every pair found.
#[derive(Debug, Clone)]
pub struct FieldPairs {
    /// The reference of each pair (its name), beside [`FieldPairs::clearances`].
    pub references: Vec<String>,
    /// Each pair's clearance (the offset's name in it), of the pairs whose wells come
    /// within the radius, by reference then offset in the field's order.
    pub clearances: Vec<OffsetClearance>,
    /// Wells in the field.
    pub field: usize,
    /// Pairs the index found near (their clearance computed).
    pub candidates: usize,
    /// Boxes in the field's index.
    pub boxes: usize,
}

/// The first MD of a well (+∞ for one without stations).
fn first_md(w: &OffsetWell) -> f64 {
    w.trajectory
        .stations()
        .md()
        .first()
        .copied()
        .unwrap_or(f64::INFINITY)
}

/// Every pair of `field`'s wells that comes within `radius` (centre to centre), each once.
pub fn scan_pairs(
    field: &[OffsetWell],
    uncertainty: &UncertaintySettings,
    rule: &SeparationRule,
    radius: f64,
) -> Result<FieldPairs, PipelineError> {
    let trajectories: Vec<_> = field.iter().map(|w| &w.trajectory).collect();
    let index = FieldIndex::new(&trajectories);
    // Whether `i` is the reference of its pair with `j`.
    let leads = |i: usize, j: usize| {
        let (a, b) = (first_md(&field[i]), first_md(&field[j]));
        a < b || (a == b && i < j)
    };
    // Each pair at its reference: asked from both ends (one end's boxes may find the other
    // when the other's do not), kept once.
    let near: Vec<Vec<usize>> = (0..field.len())
        .into_par_iter()
        .map(|i| index.near(&field[i].trajectory, radius))
        .collect();
    let mut offsets: Vec<Vec<usize>> = vec![Vec::new(); field.len()];
    for (i, list) in near.iter().enumerate() {
        for &j in list.iter().filter(|&&j| j != i) {
            let (r, o) = if leads(i, j) { (i, j) } else { (j, i) };
            offsets[r].push(o);
        }
    }
    for list in &mut offsets {
        list.sort_unstable();
        list.dedup();
    }
    let candidates = offsets.iter().map(Vec::len).sum();
    let run_model = WellModel::One(uncertainty.clone());
    let per_reference: Vec<Result<Vec<OffsetClearance>, PipelineError>> = offsets
        .par_iter()
        .enumerate()
        .map(|(i, near)| {
            if near.is_empty() {
                return Ok(Vec::new());
            }
            let wells: Vec<&OffsetWell> = near.iter().map(|&j| &field[j]).collect();
            let model = field[i].model.as_ref().unwrap_or(&run_model);
            let all = clearance_of(
                &field[i].trajectory,
                (model, &field[i].lineage),
                &wells,
                &run_model,
                rule,
            )?;
            Ok(all.into_iter().filter(|o| within(o, radius)).collect())
        })
        .collect();
    let (mut references, mut clearances) = (Vec::new(), Vec::new());
    for (i, found) in per_reference.into_iter().enumerate() {
        for o in found? {
            references.push(field[i].name.clone());
            clearances.push(o);
        }
    }
    Ok(FieldPairs {
        references,
        clearances,
        field: field.len(),
        candidates,
        boxes: index.boxes(),
    })
}
