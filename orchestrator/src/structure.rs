//! The bound over an uncertain boom: the study's bounds, from rest and in steady pumping,
//! over a box of structures ([`boom_model::uncertain::StructureBox`]: the joint stiffnesses'
//! scales, the damping's scale, the filled line's concrete density) together with the
//! load's interval process (`../shared/design/structure.md`).
//!
//! A structure is a set of settings on top of the study's ([`Subject::settings`]: the joint
//! stiffnesses `k[j]`, the dampers `c[j]` or `damping_alpha`, the line's `line_mass`), so
//! that for one structure the load bound is exact and computed as the study computes its
//! own: the bounds co-simulation from rest through the FMUs, and the periodic steady state
//! at the study's pose ([`crate::envelope::evaluate`], the budget's path). Where the line's
//! density is a dimension of the box it moves the load and the mass together: the
//! structure's density is the PipelineForce's density too (its range collapsed to that
//! value), so every pair (structure, load) is one physical boom and one concrete. Over the box the bound of each quantity is the largest
//! found by [`boom_model::uncertain::search`] (every vertex, the structures that put a mode
//! on a stroke harmonic, Latin-hypercube points, local refinement): an inner bound that a
//! named structure attains, not a proof. One evaluation gives every quantity; the searches
//! of all quantities share them.

use crate::envelope::evaluate::prepare;
use crate::error::{Error, Result};
use crate::structure_box::structure_settings;
use crate::study::{column, deterministic_run, quantities, run_once};
use boom_model::params::BoomParams;
use boom_model::uncertain::{self, SearchOptions, SearchOutcome, StructureBox, StructurePoint};
use cosim::fmu_cache::FmuCache;
use cosim::master::RunOptions;
use cosim::settings::Setting;
use cosim::ssp::SystemSpec;
use std::collections::HashMap;
use std::sync::Mutex;

/// The number of quantities from rest of a boom of `sections` sections, in
/// [`crate::study::quantities`]' order: theta[1..N+1] (deg), offset[1..N+1] (m), tip (m).
pub fn rest_quantities(sections: usize) -> usize {
    2 * (sections + 1) + 1
}

/// The index in [`StructureBounds::rest`] of the tip's bound from rest (m).
pub fn tip_rest(sections: usize) -> usize {
    rest_quantities(sections) - 1
}

/// The index in [`StructureBounds::steady`] of the tip's bound in steady pumping (m).
pub fn tip_steady(sections: usize) -> usize {
    sections
}

/// The index in [`StructureBounds::rest`] of the tip's midpoint from rest (m): the response
/// to the load's midpoint alone.
pub fn tip_mid_rest(sections: usize) -> usize {
    rest_quantities(sections)
}

/// The index in [`StructureBounds::steady`] of the tip's midpoint in steady pumping (m).
pub fn tip_mid_steady(sections: usize) -> usize {
    sections + 1
}

/// The bounds of one structure of a boom of N sections.
#[derive(Debug, Clone, PartialEq)]
pub struct StructureBounds {
    /// From rest over the horizon, per quantity of [`crate::study::quantities`]: the
    /// smallest lower and the largest upper bound (deg or m).
    /// Then, at [`tip_mid_rest`], the tip midpoint's smallest and largest value.
    pub rest: Vec<(f64, f64)>,
    /// In steady pumping, rods 2..N+1 (deg) and the tip (m): the smallest lower and the
    /// largest upper bound over the stroke.
    /// Then, at [`tip_mid_steady`], the tip midpoint's smallest and largest value.
    pub steady: Vec<(f64, f64)>,
    /// The first mode: damped frequency (Hz) and damping ratio.
    pub first_mode: (f64, f64),
}

/// Where a quantity's bound is taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Regime {
    /// From rest over the run's horizon.
    Rest,
    /// In steady pumping, over the stroke.
    Steady,
}

/// What one search maximises: a quantity's largest upper bound, or its smallest lower bound
/// (negated, so that it too is a maximum).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Objective {
    /// From rest or in steady pumping.
    pub regime: Regime,
    /// The quantity's index in [`StructureBounds::rest`] or [`StructureBounds::steady`].
    pub index: usize,
    /// The upper bound (true) or the lower bound (false).
    pub upper: bool,
}

impl Objective {
    /// The objective's value for a structure's bounds: the upper bound, or minus the lower.
    pub fn of(&self, b: &StructureBounds) -> f64 {
        self.side(match self.regime {
            Regime::Rest => b.rest[self.index],
            Regime::Steady => b.steady[self.index],
        })
    }

    /// The objective's side of a quantity's (smallest lower, largest upper) bound: the upper,
    /// or minus the lower.
    fn side(&self, (lo, hi): (f64, f64)) -> f64 {
        if self.upper {
            hi
        } else {
            -lo
        }
    }
}

/// A quantity the study bounds over the box: its name, its unit and where it is taken.
#[derive(Debug, Clone, PartialEq)]
pub struct Quantity {
    /// `tip`, `theta[3]`, `offset[5]`, as the study names them.
    pub name: String,
    /// `deg` or `m`.
    pub unit: &'static str,
    /// From rest or in steady pumping.
    pub regime: Regime,
    /// Its index in [`StructureBounds::rest`] or [`StructureBounds::steady`].
    pub index: usize,
}

impl Quantity {
    /// The search for its upper (true) or lower bound.
    pub fn objective(&self, upper: bool) -> Objective {
        Objective {
            regime: self.regime,
            index: self.index,
            upper,
        }
    }
}

/// The quantities the study bounds over the box of a boom of `sections` sections: from rest
/// θ and the offset of rods 2..N+1 and the tip ([`crate::study::quantities`] without joint
/// 1's, which does not move), then in steady pumping rods 2..N+1 and the tip.
pub fn searched_quantities(sections: usize) -> Vec<Quantity> {
    let mut out: Vec<Quantity> = quantities(sections)
        .into_iter()
        .enumerate()
        .filter(|(_, (q, _))| !q.ends_with("[1]"))
        .map(|(index, (name, unit))| Quantity {
            name,
            unit,
            regime: Regime::Rest,
            index,
        })
        .collect();
    for index in 0..=sections {
        let (name, unit) = if index < sections {
            (format!("theta[{}]", index + 2), "deg")
        } else {
            ("tip".to_string(), "m")
        };
        out.push(Quantity {
            name,
            unit,
            regime: Regime::Steady,
            index,
        });
    }
    out
}

/// The stroke rates at which a harmonic of the stroke meets one mode somewhere in the box.
#[derive(Debug, Clone, PartialEq)]
pub struct ResonanceBand {
    /// The mode (1 = the first).
    pub mode: usize,
    /// The harmonic of the stroke (1 = the stroke rate itself).
    pub harmonic: usize,
    /// The band (strokes per minute): 60 f / k over the mode's frequency range f over the
    /// box (exact over the stiffness scales, at the vertices; an estimate where the density
    /// varies).
    pub strokes_per_minute: (f64, f64),
    /// The nominal structure's rate (strokes per minute).
    pub nominal: f64,
}

/// The study's system and settings, and the nominal structure the box's scales act on.
pub struct Subject<'a> {
    spec: &'a SystemSpec,
    cache: &'a FmuCache,
    overrides: &'a [Setting],
    run: RunOptions,
    /// The box of structures.
    pub structures: StructureBox,
    /// The Boom as the study's settings give it: the nominal structure (every scale 1, the
    /// line at [`Subject::base_density`]).
    pub base: BoomParams,
    /// The concrete density (kg/m³) the Boom's `line_mass` holds: the midpoint of the box's
    /// line density range.
    pub base_density: f64,
    /// The stroke period (s).
    pub stroke_period: f64,
    /// True if the load is the PipelineForce's periodic one (not a force table): only then
    /// is there a steady state.
    pub periodic: bool,
    /// The structures that put a mode on a stroke harmonic ([`Subject::candidates`]).
    candidates: Vec<StructurePoint>,
    rest_memo: Memo<Vec<(f64, f64)>>,
    steady_memo: Memo<Steady>,
}

/// Per structure (its coordinates' bits), a part of its bounds computed once.
type Memo<T> = Mutex<HashMap<Vec<u64>, T>>;

/// The steady-pumping part of a structure's bounds: per rod 2..N+1 and the tip, then the
/// tip's midpoint.
type Steady = Vec<(f64, f64)>;

/// How many structures `memo` holds.
fn count<T>(memo: &Memo<T>) -> usize {
    memo.lock().unwrap_or_else(|e| e.into_inner()).len()
}

/// The value memoized in `memo` for `p`, or `compute`d and kept.
fn memoized<T: Clone>(
    memo: &Memo<T>,
    p: &StructurePoint,
    compute: impl FnOnce() -> Result<T>,
) -> Result<T> {
    let key: Vec<u64> = p.iter().map(|x| x.to_bits()).collect();
    if let Some(v) = memo.lock().unwrap_or_else(|e| e.into_inner()).get(&key) {
        return Ok(v.clone());
    }
    let v = compute()?;
    memo.lock()
        .unwrap_or_else(|e| e.into_inner())
        .insert(key, v.clone());
    Ok(v)
}

impl<'a> Subject<'a> {
    /// The subject of the study of `spec` with `overrides`, run from rest with `run`, its
    /// structures in `structures` (checked against the boom: [`uncertain::check`]).
    pub fn new(
        spec: &'a SystemSpec,
        cache: &'a FmuCache,
        overrides: &'a [Setting],
        run: RunOptions,
        structures: StructureBox,
    ) -> Result<Subject<'a>> {
        let base = crate::worst_case::boom_params(spec, cache, overrides)?;
        let pf = crate::worst_case::pf_params(spec, cache, overrides)?;
        // `line_mass` holds the line range's midpoint
        let base_density = 0.5 * (structures.line_density.0 + structures.line_density.1);
        uncertain::check(&base, base_density, &structures).map_err(Error::Model)?;
        let candidates = uncertain::resonant_points(
            &base,
            base_density,
            &structures,
            pf.pump.stroke_period,
            3,
            4,
        )
        .map_err(Error::Model)?;
        Ok(Subject {
            candidates,
            spec,
            cache,
            overrides,
            run,
            stroke_period: pf.pump.stroke_period,
            periodic: pf.force_table.is_empty(),
            base,
            base_density,
            structures,
            rest_memo: Mutex::new(HashMap::new()),
            steady_memo: Mutex::new(HashMap::new()),
        })
    }

    /// The settings that make the structure `p` of the nominal Boom, on top of the study's
    /// ([`structure_settings`]).
    pub fn settings(&self, p: &StructurePoint) -> Vec<Setting> {
        structure_settings(&self.base, self.base_density, &self.structures, p)
    }

    /// The study's settings with the structure `p`'s on top.
    fn study_settings(&self, p: &StructurePoint) -> Vec<Setting> {
        let mut s = self.overrides.to_vec();
        s.extend(self.settings(p));
        s
    }

    /// The bounds of the structure `p`, each part computed once per structure.
    pub fn bounds(&self, p: &StructurePoint) -> Result<StructureBounds> {
        Ok(StructureBounds {
            rest: self.rest(p)?,
            steady: self.steady(p)?,
            first_mode: self.first_mode(p)?,
        })
    }

    /// The value of `objective` for the structure `p` (only the part it needs computed).
    pub fn value(&self, p: &StructurePoint, objective: &Objective) -> Result<f64> {
        Ok(objective.side(match objective.regime {
            Regime::Rest => self.rest(p)?[objective.index],
            Regime::Steady => self.steady(p)?[objective.index],
        }))
    }

    /// How many structures were computed: bounds runs from rest, steady states.
    pub fn evaluations(&self) -> (usize, usize) {
        (count(&self.rest_memo), count(&self.steady_memo))
    }

    /// The bounds from rest of the structure `p`: the bounds co-simulation through the
    /// FMUs, as the study's own.
    fn rest(&self, p: &StructurePoint) -> Result<Vec<(f64, f64)>> {
        let sections = self.base.sections();
        memoized(&self.rest_memo, p, || {
            let mut names: Vec<String> = quantities(sections)
                .iter()
                .flat_map(|(q, _)| [column(q, "lower"), column(q, "upper")])
                .collect();
            names.push(column("tip", "mid"));
            let series = run_once(
                self.spec,
                self.cache,
                &deterministic_run(&self.study_settings(p), true),
                &self.run,
                &names,
            )
            .map_err(|e| self.at(p, e))?;
            // the bounds' columns in pairs, then the tip's midpoint
            let columns = |i: usize| {
                if i == tip_mid_rest(sections) {
                    (2 * i, 2 * i)
                } else {
                    (2 * i, 2 * i + 1)
                }
            };
            Ok((0..=tip_mid_rest(sections))
                .map(|i| {
                    let (a, b) = columns(i);
                    series
                        .rows
                        .iter()
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), r| {
                            (lo.min(r[a]), hi.max(r[b]))
                        })
                })
                .collect())
        })
    }

    /// The bounds in steady pumping of the structure `p` (the periodic steady state at the
    /// study's pose; rods in deg).
    fn steady(&self, p: &StructurePoint) -> Result<Steady> {
        memoized(&self.steady_memo, p, || {
            let settings = self.study_settings(p);
            let steady = crate::envelope::study_default_run(self.spec, self.cache, &settings)
                .and_then(|env| prepare(env.case(), &env.default_point()))
                .and_then(|prepared| prepared.steady_state())
                .map_err(|e| self.at(p, e))?;
            let sections = self.base.sections();
            let mut over_stroke = vec![(f64::INFINITY, f64::NEG_INFINITY); sections + 2];
            for phase in &steady.phases {
                for (s, (mid, hw)) in over_stroke.iter_mut().zip(phase) {
                    *s = (s.0.min(mid - hw), s.1.max(mid + hw));
                }
                let (mid, _) = phase[tip_steady(sections)];
                let m = &mut over_stroke[tip_mid_steady(sections)];
                *m = (m.0.min(mid), m.1.max(mid));
            }
            // the steady state's rods in rad, as the study reports them in deg
            for s in over_stroke.iter_mut().take(sections) {
                *s = (s.0.to_degrees(), s.1.to_degrees());
            }
            Ok(over_stroke)
        })
    }

    /// The first mode of the structure `p`: its damped frequency (Hz) and damping ratio.
    pub fn first_mode(&self, p: &StructurePoint) -> Result<(f64, f64)> {
        let q = uncertain::apply(&self.base, self.base_density, p).map_err(|e| self.at(p, e))?;
        let mode = crate::at_pose::modes(&q, true).map_err(|e| self.at(p, e))?[0];
        Ok((mode.frequency, mode.damping))
    }

    /// The error `e` of the structure `p`, naming it.
    fn at(&self, p: &StructurePoint, e: impl std::fmt::Display) -> Error {
        Error::run(
            format!("the structure {}", uncertain::describe(&self.structures, p)),
            e,
        )
    }

    /// One Monte Carlo sample of the structure `p` from rest: the PipelineForce's sample of
    /// `seed` through the Boom of `p`, every quantity of [`crate::study::sample_columns`].
    pub fn sample(&self, p: &StructurePoint, seed: u64) -> Result<cosim::series::Series> {
        run_once(
            self.spec,
            self.cache,
            &crate::study::sample_run(&self.study_settings(p), seed),
            &self.run,
            &crate::study::sample_columns(self.base.sections()),
        )
    }

    /// The structures that put one of the first three modes on one of the first four
    /// stroke harmonics (the interior peaks a vertex misses).
    pub fn candidates(&self) -> &[StructurePoint] {
        &self.candidates
    }

    /// The largest value of `objective` over the box, by [`uncertain::search`] with
    /// `options`, and the structure that attains it.
    pub fn search(&self, options: &SearchOptions, objective: &Objective) -> Result<SearchOutcome> {
        let candidates = self.candidates();
        // the first evaluation error, kept whole (the search itself carries its text)
        let failed: Mutex<Option<Error>> = Mutex::new(None);
        uncertain::search(&self.structures, candidates, options, |p| {
            self.value(p, objective).map_err(|e| {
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

    /// The searches of every objective of `objectives` (each as [`Subject::search`]), on
    /// `jobs` threads: first the structures every search starts from (the vertices, the
    /// candidates and the Latin-hypercube points) computed in parallel, then the searches
    /// side by side, their structures shared. The same outcomes as one search after the
    /// other: a search's path depends only on the values, not on which thread computed them.
    pub fn search_many(
        &self,
        options: &SearchOptions,
        objectives: &[Objective],
        jobs: usize,
    ) -> Result<Vec<SearchOutcome>> {
        use rayon::prelude::*;
        let pool = crate::error::thread_pool(jobs)?;
        let mut shared = self.structures.vertices();
        shared.extend(self.candidates().iter().map(|c| self.structures.clamp(c)));
        shared.extend(uncertain::latin_hypercube(
            &self.structures,
            options.lhs,
            options.seed,
        ));
        pool.install(|| {
            // only the parts some objective needs
            let rest = objectives.iter().any(|o| o.regime == Regime::Rest);
            let steady = objectives.iter().any(|o| o.regime == Regime::Steady);
            shared.par_iter().try_for_each(|p| -> Result<()> {
                if rest {
                    self.rest(p)?;
                }
                if steady {
                    self.steady(p)?;
                }
                Ok(())
            })?;
            objectives
                .par_iter()
                .map(|f| self.search(options, f))
                .collect()
        })
    }

    /// The worst case of the study quantity `quantity` (`tip`, `theta[2..N+1]`) from rest for
    /// the structure `p`: its bounds run through the FMUs, and the admissible load history
    /// that reaches the largest upper bound of the run, built and run through the Boom FMU
    /// of that structure ([`crate::worst_case::attained_at`]).
    pub fn attained(
        &self,
        p: &StructurePoint,
        quantity: &str,
    ) -> Result<crate::worst_case::Attained> {
        let settings = self.study_settings(p);
        let bounds = run_once(
            self.spec,
            self.cache,
            &deterministic_run(&settings, true),
            &self.run,
            &crate::study::bounds_columns(self.base.sections()),
        )?;
        let upper = bounds.col(&column(quantity, "upper"))?;
        let k = (1..bounds.rows.len())
            .max_by(|&a, &b| bounds.rows[a][upper].total_cmp(&bounds.rows[b][upper]))
            .unwrap_or(1);
        crate::worst_case::attained_at(self.spec, self.cache, &settings, &bounds, quantity, k)
    }

    /// The bands of stroke rates to avoid over the whole box: for each of the first
    /// `modes` modes and `harmonics` harmonics, the rates whose harmonic meets the mode's
    /// undamped frequency somewhere in the box ([`uncertain::frequency_ranges`]), in the
    /// order of the bands' lower ends.
    pub fn resonance_bands(&self, modes: usize, harmonics: usize) -> Result<Vec<ResonanceBand>> {
        let ranges = uncertain::frequency_ranges(&self.base, self.base_density, &self.structures)
            .map_err(Error::Model)?;
        let nominal = uncertain::natural_frequencies(&self.base).map_err(Error::Model)?;
        let mut bands = Vec::new();
        for (n, (lo, hi)) in ranges.iter().enumerate().take(modes) {
            for k in 1..=harmonics {
                let rate = |f: f64| 60.0 * f / k as f64;
                bands.push(ResonanceBand {
                    mode: n + 1,
                    harmonic: k,
                    strokes_per_minute: (rate(*lo), rate(*hi)),
                    nominal: rate(nominal[n]),
                });
            }
        }
        bands.sort_by(|a, b| a.strokes_per_minute.0.total_cmp(&b.strokes_per_minute.0));
        Ok(bands)
    }
}
