//! The bound over an uncertain boom: the study's bounds, from rest and in steady pumping,
//! over a box of structures ([`boom_model::uncertain::StructureBox`]: the joint stiffnesses'
//! scales, the damping's scale, the filled line's concrete density) together with the
//! load's interval process (`../shared/design/structure.md`).
//!
//! For one structure the load bound is exact, as without the box: the Boom of that
//! structure marched from rest with the stroke repeated (the run the FMU does) and its
//! periodic steady state, both computed with the model libraries at the study's pose
//! ([`crate::envelope::evaluate`]). Where the line's density is a dimension of the box it
//! moves the load and the mass together: the structure's density is the PipelineForce's
//! density too (its range collapsed to that value), so every pair (structure, load) is one
//! physical boom and one concrete. Over the box the bound of each quantity is the largest
//! found by [`boom_model::uncertain::search`] (every vertex, the structures that put a mode
//! on a stroke harmonic, Latin-hypercube points, local refinement): an inner bound that a
//! named structure attains, not a proof. One evaluation gives every quantity; the searches
//! of all quantities share them.

use crate::envelope::evaluate::{march, prepare, Case, Point, Prepared};
use crate::error::{Error, Result};
use crate::naming::PF;
use boom_model::steady::steady_state;
use boom_model::structure::Structure;
use boom_model::uncertain::{
    self, SearchOptions, SearchOutcome, StructureBox, StructurePoint, DENSITY, DIMENSIONS,
};
use boom_model::DOF;
use cosim::settings::Setting;
use std::collections::HashMap;
use std::sync::Mutex;

/// The quantities from rest, in [`crate::study::quantities`]' order: theta[1..7] (deg),
/// offset[1..7] (m), tip (m).
pub const REST_QUANTITIES: usize = 15;

/// The bounds of one structure.
#[derive(Debug, Clone, PartialEq)]
pub struct StructureBounds {
    /// From rest over the horizon, per quantity of [`crate::study::quantities`]: the
    /// smallest lower and the largest upper bound (deg or m).
    pub rest: [(f64, f64); REST_QUANTITIES],
    /// In steady pumping, rods 2..7 (deg) and the tip (m): the smallest lower and the
    /// largest upper bound over the stroke.
    pub steady: [(f64, f64); DOF + 1],
    /// The first mode: damped frequency (Hz) and damping ratio.
    pub first_mode: (f64, f64),
}

/// The study's case at its pose, and the nominal structure the box's scales act on.
pub struct Subject {
    case: Case,
    point: Point,
    /// The box of structures.
    pub structures: StructureBox,
    /// The Boom as the case gives it: the nominal structure (every scale 1, the line at
    /// [`Subject::base_density`]).
    pub base: boom_model::params::BoomParams,
    /// The concrete density (kg/m³) the Boom's `line_mass` holds: the PipelineForce's
    /// density range's midpoint.
    pub base_density: f64,
    /// The stroke period (s).
    pub stroke_period: f64,
    /// The run from rest (s).
    pub horizon: f64,
    memo: Mutex<HashMap<[u64; DIMENSIONS], StructureBounds>>,
}

impl Subject {
    /// The subject of `case` at `point`, its structures in `structures` (checked against
    /// the boom: [`uncertain::check`]), from rest over `horizon` seconds.
    pub fn new(
        case: Case,
        point: Point,
        structures: StructureBox,
        horizon: f64,
    ) -> Result<Subject> {
        let nominal = prepare(&case, &point)?;
        let density = nominal.pf.uncertain.density;
        let base_density = 0.5 * (density.lower + density.upper);
        uncertain::check(&nominal.boom, base_density, &structures).map_err(Error::Model)?;
        if !(horizon > 0.0) {
            return Err(Error::Input(format!(
                "the run from rest of the structure search is {horizon} s: it must be positive"
            )));
        }
        Ok(Subject {
            stroke_period: nominal.pf.pump.stroke_period,
            base: nominal.boom,
            base_density,
            case,
            point,
            structures,
            horizon,
            memo: Mutex::new(HashMap::new()),
        })
    }

    /// The point and its load for the structure `p`: the line's density, where the box
    /// varies it, set as the PipelineForce's density too.
    fn prepared(&self, p: &StructurePoint) -> Result<Prepared> {
        let mut point = self.point.clone();
        if self.structures.free().contains(&DENSITY) {
            for end in ["density_lower", "density_upper"] {
                point
                    .settings
                    .push(Setting::new(PF, end, p[DENSITY].to_string()));
            }
        }
        let mut prepared = prepare(&self.case, &point)?;
        prepared.boom = uncertain::apply(&self.base, self.base_density, p).map_err(Error::Model)?;
        Ok(prepared)
    }

    /// The bounds of the structure `p`, computed once per structure.
    pub fn bounds(&self, p: &StructurePoint) -> Result<StructureBounds> {
        let key = p.map(f64::to_bits);
        if let Some(b) = self
            .memo
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .get(&key)
        {
            return Ok(b.clone());
        }
        let b = self.compute(p)?;
        self.memo
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .insert(key, b.clone());
        Ok(b)
    }

    /// How many structures were computed.
    pub fn evaluations(&self) -> usize {
        self.memo.lock().unwrap_or_else(|e| e.into_inner()).len()
    }

    fn compute(&self, p: &StructurePoint) -> Result<StructureBounds> {
        let prepared = self.prepared(p)?;
        let structure = Structure::new(&prepared.boom, &prepared.chain).map_err(Error::Model)?;
        let mode = structure.try_modes().map_err(Error::Model)?[0];
        let mut rest = [(f64::INFINITY, f64::NEG_INFINITY); REST_QUANTITIES];
        for o in march(&prepared, self.horizon)? {
            let values = (0..7)
                .map(|i| (o.theta_lower[i], o.theta_upper[i]))
                .chain((0..7).map(|i| (o.offset_lower[i], o.offset_upper[i])))
                .chain([(o.tip_lower, o.tip_upper)]);
            for (r, (lo, hi)) in rest.iter_mut().zip(values) {
                *r = (r.0.min(lo), r.1.max(hi));
            }
        }
        let steady = steady_state(&prepared.boom, &prepared.stroke).map_err(Error::Model)?;
        let mut over_stroke = [(f64::INFINITY, f64::NEG_INFINITY); DOF + 1];
        for phase in &steady.phases {
            for (s, (mid, hw)) in over_stroke.iter_mut().zip(phase) {
                *s = (s.0.min(mid - hw), s.1.max(mid + hw));
            }
        }
        // the steady state's rods in rad, as the study reports them in deg
        for s in over_stroke.iter_mut().take(DOF) {
            *s = (s.0.to_degrees(), s.1.to_degrees());
        }
        Ok(StructureBounds {
            rest,
            steady: over_stroke,
            first_mode: (mode.frequency, mode.damping),
        })
    }

    /// The structures that put one of the first three modes on one of the first four
    /// stroke harmonics (the interior peaks a vertex misses).
    pub fn candidates(&self) -> Result<Vec<StructurePoint>> {
        uncertain::resonant_points(
            &self.base,
            self.base_density,
            &self.structures,
            self.stroke_period,
            3,
            4,
        )
        .map_err(Error::Model)
    }

    /// The largest value of `objective` over the box, by [`uncertain::search`] with
    /// `options`, and the structure that attains it.
    pub fn search(
        &self,
        options: &SearchOptions,
        objective: impl Fn(&StructureBounds) -> f64,
    ) -> Result<SearchOutcome> {
        let candidates = self.candidates()?;
        // the first evaluation error, kept whole (the search itself carries its text)
        let failed: Mutex<Option<Error>> = Mutex::new(None);
        uncertain::search(&self.structures, &candidates, options, |p| {
            self.bounds(p).map(|b| objective(&b)).map_err(|e| {
                let text = e.to_string();
                failed
                    .lock()
                    .unwrap_or_else(|e| e.into_inner())
                    .get_or_insert(e);
                text
            })
        })
        .map_err(|text| {
            failed
                .into_inner()
                .unwrap_or_else(|e| e.into_inner())
                .unwrap_or(Error::Model(text))
        })
    }
}
