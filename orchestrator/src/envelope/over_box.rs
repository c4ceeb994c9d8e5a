//! `boomsim envelope --structure`: at one point, the tip's steady bound and the largest
//! rotation bound over the Boom's structure box (`crate::structure_box::structure_box_of`),
//! each the largest found by the study's search (`boom_model::uncertain::search`), every
//! structure's steady state computed as the point's own with that structure's settings
//! ([`crate::structure_box::structure_settings`]).

use super::evaluate::{
    evaluate_prepared, prepare, Case, OverBox, Point, PointResult, Prepared, Status,
};
use crate::error::Result;
use boom_model::uncertain::{self, StructureBox, StructurePoint};
use std::cell::RefCell;
use std::collections::HashMap;

/// The steady pumping at `point` ([`super::evaluate::evaluate`]), and where the case has a
/// structure box, over it: a point where some structure of the box cannot be (a vertex
/// that does not hold the pose, a mode left undamped) is refused, naming it.
pub fn evaluate(case: &Case, point: &Point, with_startup: bool) -> Result<PointResult> {
    let prepared = prepare(case, point)?;
    let r = evaluate_prepared(case, &prepared, with_startup)?;
    let Some(structures) = &case.structure else {
        return Ok(r);
    };
    if r.status != Status::Ok {
        return Ok(r);
    }
    match search(case, point, &prepared, structures) {
        Ok(o) => Ok(PointResult {
            over_box: Some(o),
            ..r
        }),
        Err(e) => Ok(PointResult::empty(
            Status::Refused(format!("over the structure box: {e}")),
            r.tip,
            r.lowest,
        )),
    }
}

/// The steady state's tip bound (m) and largest rotation bound (deg) of the structure `p`.
type Values = (f64, f64);

/// The point `point` (prepared as `nominal`) over `structures`; an error names the
/// structure that cannot be (e.g. a vertex that does not hold the pose).
pub fn search(
    case: &Case,
    point: &Point,
    nominal: &Prepared,
    structures: &StructureBox,
) -> std::result::Result<OverBox, String> {
    // `line_mass` holds the line range's midpoint
    let base_density = 0.5 * (structures.line_density.0 + structures.line_density.1);
    let base = &nominal.boom;
    uncertain::check(base, base_density, structures)?;
    let memo: RefCell<HashMap<Vec<u64>, Values>> = RefCell::default();
    let values = |p: &StructurePoint| -> std::result::Result<Values, String> {
        let key: Vec<u64> = p.iter().map(|x| x.to_bits()).collect();
        if let Some(v) = memo.borrow().get(&key) {
            return Ok(*v);
        }
        let v = steady_of(case, point, base, base_density, structures, p)
            .map_err(|e| format!("{}: {e}", uncertain::describe(structures, p)))?;
        memo.borrow_mut().insert(key, v);
        Ok(v)
    };
    let candidates = uncertain::resonant_points(
        base,
        base_density,
        structures,
        nominal.pf.pump.stroke_period,
        3,
        4,
    )?;
    let options = crate::structure_box::search_options();
    let tip = uncertain::search(structures, &candidates, &options, |p| Ok(values(p)?.0))?;
    let rotation = uncertain::search(structures, &candidates, &options, |p| Ok(values(p)?.1))?;
    let evaluations = memo.borrow().len();
    Ok(OverBox {
        tip_bound: tip.value,
        max_rotation: rotation.value,
        evaluations,
    })
}

/// The steady state at `point` of the structure `p` of `structures` of `base`: its tip
/// bound (m) and largest rotation bound (deg).
fn steady_of(
    case: &Case,
    point: &Point,
    base: &boom_model::params::BoomParams,
    base_density: f64,
    structures: &StructureBox,
    p: &StructurePoint,
) -> Result<Values> {
    let mut settings = point.settings.clone();
    settings.extend(crate::structure_box::structure_settings(
        base,
        base_density,
        structures,
        p,
    ));
    let prepared = prepare(
        case,
        &Point {
            pose: point.pose.clone(),
            settings,
        },
    )?;
    let steady = prepared.steady_state()?;
    Ok((
        steady.bound[prepared.sections()],
        steady.max_rotation().to_degrees(),
    ))
}
