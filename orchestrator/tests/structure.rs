//! The bound over an uncertain boom (`orchestrator::structure`) on the shipped system: a
//! structure's settings make the Boom `uncertain::apply` makes; the known structure gives
//! the study's own bounds run and steady state, to the bit; over the typical box
//! (stiffness ×0.9–1.1, damping ×0.5–2, the line's concrete 2350–2450 kg/m³) the search
//! reaches the maximum of a dense grid (41 stiffness × 21 damping scales at the density's
//! ends and middle, plus the structures that put a mode on a stroke harmonic) from rest and in steady
//! pumping, with fewer evaluations than the grid; and the worst structure's bound from rest
//! is attained through the FMU, for the tip and every rod.
//!
//! The box's nominal structure (every scale 1, the line and the load at 2400 kg/m³) is not
//! the study's nominal case: there the load's interval covers the whole density range while
//! the line holds 2400 kg/m³; in the box one density moves both.

use boom_model::uncertain::{
    apply, SearchOptions, StructureBox, StructurePoint, DAMPING, DENSITY, STIFFNESS,
};
use cosim::fmu_cache::FmuCache;
use cosim::settings::Setting;
use cosim::ssp::SystemSpec;
use orchestrator::structure::{StructureBounds, Subject};
use orchestrator::study::{bounds_columns, column, default_run, deterministic_run, run_once};

mod common;

/// The shipped system, its FMUs loaded, and its settings.
fn system() -> (SystemSpec, FmuCache, Vec<Setting>) {
    let opened = cosim::system::open_system(&common::ssp()).unwrap();
    let overrides = cosim::system::overrides(&opened, &[], &[]).unwrap();
    let mut cache = FmuCache::default();
    cache.preload(&opened.spec).unwrap();
    (opened.spec, cache, overrides)
}

/// The subject of the shipped system's study over the typical box.
fn typical_subject<'a>(
    spec: &'a SystemSpec,
    cache: &'a FmuCache,
    overrides: &'a [Setting],
) -> Subject<'a> {
    Subject::new(
        spec,
        cache,
        overrides,
        default_run(spec, None, None),
        typical(),
    )
    .unwrap()
}

fn typical() -> StructureBox {
    StructureBox {
        stiffness_scale: (0.9, 1.1),
        damping_scale: (0.5, 2.0),
        line_density: (2350.0, 2450.0),
        ..StructureBox::known(2400.0)
    }
}

fn tip_rest(b: &StructureBounds) -> f64 {
    b.rest[14].1
}

fn tip_steady(b: &StructureBounds) -> f64 {
    b.steady[6].1
}

#[test]
fn a_structures_settings_make_the_boom_of_that_structure_and_the_known_one_is_the_studys() {
    let (spec, cache, overrides) = system();
    let run = default_run(&spec, None, None);
    let s = Subject::new(&spec, &cache, &overrides, run.clone(), typical()).unwrap();
    assert_eq!(s.base_density, 2400.0);
    let mut p = typical().midpoint();
    (p[STIFFNESS], p[3], p[DAMPING], p[DENSITY]) = (1.07, 0.95, 0.62, 2437.5);
    let mut settings = overrides.clone();
    settings.extend(s.settings(&p));
    let boom = orchestrator::worst_case::boom_params(&spec, &cache, &settings).unwrap();
    assert_eq!(boom, apply(&s.base, 2400.0, &p).unwrap());
    assert!(s
        .settings(&p)
        .contains(&Setting::new("pf", "density_upper", "2437.5")));
    // mass-proportional damping set by a first-mode ratio: the scaled α of that ratio
    let mut ratio = overrides.clone();
    ratio.push(Setting::new("boom", "damping_model", "1"));
    ratio.push(Setting::new("boom", "damping_ratio_target", "0.02"));
    let r = Subject::new(&spec, &cache, &ratio, run.clone(), typical()).unwrap();
    let mut settings = ratio.clone();
    settings.extend(r.settings(&p));
    let boom = orchestrator::worst_case::boom_params(&spec, &cache, &settings).unwrap();
    assert_eq!(boom, apply(&r.base, 2400.0, &p).unwrap());
    // the nominal structure sets nothing, and its bounds are the study's bounds run's
    let known = Subject::new(
        &spec,
        &cache,
        &overrides,
        run.clone(),
        StructureBox::known(2400.0),
    )
    .unwrap();
    let nominal = StructureBox::known(2400.0).midpoint();
    assert!(known.settings(&nominal).is_empty());
    let b = known.bounds(&nominal).unwrap();
    let study = run_once(
        &spec,
        &cache,
        &deterministic_run(&overrides, true),
        &run,
        &bounds_columns(),
    )
    .unwrap();
    let (lo, hi) = (
        study.col(&column("tip", "lower")).unwrap(),
        study.col(&column("tip", "upper")).unwrap(),
    );
    let lower = study
        .rows
        .iter()
        .map(|r| r[lo])
        .fold(f64::INFINITY, f64::min);
    let upper = study
        .rows
        .iter()
        .map(|r| r[hi])
        .fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(b.rest[14], (lower, upper));
    // physical: the default boom's first mode, tip bounds of the study's size
    assert!((b.first_mode.0 - 0.2475).abs() < 5e-4, "{:?}", b.first_mode);
    assert!(
        upper > 0.5 && upper < 1.5 && tip_steady(&b) > 0.5 && tip_steady(&b) < 3.0,
        "{b:?}"
    );
}
/// The grid's largest value of `f`: 41 stiffness × 21 damping scales at each end and the
/// middle of the density range, and the structures that put a mode on a harmonic; computed on every
/// core.
fn grid_max(s: &Subject, f: &(dyn Fn(&StructureBounds) -> f64 + Sync)) -> (f64, usize) {
    let b = &s.structures;
    let mut points: Vec<StructurePoint> = s.candidates().unwrap();
    for density in [
        b.line_density.0,
        0.5 * (b.line_density.0 + b.line_density.1),
        b.line_density.1,
    ] {
        for i in 0..41 {
            for j in 0..21 {
                let mut p = b.midpoint();
                p[STIFFNESS] = b.stiffness_scale.0
                    + (b.stiffness_scale.1 - b.stiffness_scale.0) * i as f64 / 40.0;
                p[DAMPING] =
                    b.damping_scale.0 + (b.damping_scale.1 - b.damping_scale.0) * j as f64 / 20.0;
                p[DENSITY] = density;
                points.push(p);
            }
        }
    }
    use rayon::prelude::*;
    let best = points
        .par_iter()
        .map(|p| f(&s.bounds(p).unwrap()))
        .reduce(|| f64::NEG_INFINITY, f64::max);
    (best, points.len())
}

#[test]
fn over_the_typical_box_the_search_reaches_the_dense_grids_maximum() {
    let (spec, cache, overrides) = system();
    let s = typical_subject(&spec, &cache, &overrides);
    let nominal = s.bounds(&StructureBox::known(2400.0).midpoint()).unwrap();
    let options = SearchOptions::default();
    // side by side on two threads first: the same outcomes as one search after the other
    let fs = [tip_rest as fn(&StructureBounds) -> f64, tip_steady];
    let parallel = s.search_many(&options, &fs, 2).unwrap();
    for (what, f) in [
        ("tip from rest", tip_rest as fn(&StructureBounds) -> f64),
        ("tip in steady pumping", tip_steady),
    ] {
        let outcome = s.search(&options, f).unwrap();
        assert!(
            parallel.contains(&outcome),
            "{what}: {outcome:?} against {parallel:?}"
        );
        let before = s.evaluations();
        let (grid, points) = grid_max(&s, &f);
        assert!(
            outcome.value >= grid * (1.0 - 1e-3),
            "{what}: the search's {} m is below the grid's {grid} m by more than 0.1 %",
            outcome.value
        );
        assert!(
            outcome.evaluations() < points,
            "{what}: {} evaluations",
            outcome.evaluations()
        );
        // the box's bound is at least the nominal structure's, and attained by its structure
        assert!(outcome.value >= f(&nominal), "{what}");
        assert_eq!(f(&s.bounds(&outcome.best).unwrap()), outcome.value);
        eprintln!(
            "{what}: {:.4} m over the box (the nominal structure, every scale 1 and 2400 kg/m³ in line and load: {:.4} m) at stiffness {:.4}, damping {:.4}, density {:.1}; {} evaluations against the grid's {points} ({grid:.4} m); {} structures computed before the grid",
            outcome.value,
            f(&nominal),
            outcome.best[STIFFNESS],
            outcome.best[DAMPING],
            outcome.best[DENSITY],
            outcome.evaluations(),
            before
        );
    }
}

#[test]
fn the_worst_structures_bound_from_rest_is_attained_through_the_fmu() {
    // for the tip and every rod: the structure the search finds, its bounds run through
    // the FMUs, and the load history that reaches the bound, run through the Boom FMU of
    // that structure, meets it
    let (spec, cache, overrides) = system();
    let s = typical_subject(&spec, &cache, &overrides);
    let names: Vec<String> = std::iter::once("tip".to_string())
        .chain((2..=7).map(|j| format!("theta[{j}]")))
        .collect();
    let picks: Vec<usize> = std::iter::once(14).chain(1..7).collect();
    let objectives: Vec<_> = picks
        .iter()
        .map(|&i| move |b: &StructureBounds| b.rest[i].1)
        .collect();
    let outcomes = s
        .search_many(&SearchOptions::default(), &objectives, 2)
        .unwrap();
    for (name, outcome) in names.iter().zip(&outcomes) {
        let a = s.attained(&outcome.best, name).unwrap();
        assert_eq!(
            a.upper, outcome.value,
            "{name}: the run's largest upper bound"
        );
        assert!(
            a.relative_error <= 1e-9,
            "{name}: {:.2e} of the half-width",
            a.relative_error
        );
        assert!(a.norm <= 1.0 + 1e-9, "{name}: u*ᵀP⁻¹u* = {}", a.norm);
        eprintln!(
            "{name}: {:.6} {} at stiffness {:.4}, damping {:.4}, density {:.1}, t = {} s; the FMU's response meets it to {:.1e} of the half-width",
            outcome.value, a.unit, outcome.best[STIFFNESS], outcome.best[DAMPING], outcome.best[DENSITY], a.time, a.relative_error
        );
    }
}

#[test]
fn widening_the_stiffness_range_widens_the_resonance_band() {
    let (spec, cache, overrides) = system();
    let run = default_run(&spec, None, None);
    let band = |stiffness: (f64, f64), line_density: (f64, f64)| {
        let b = StructureBox {
            stiffness_scale: stiffness,
            line_density,
            ..typical()
        };
        let s = Subject::new(&spec, &cache, &overrides, run.clone(), b).unwrap();
        let bands = s.resonance_bands(1, 1).unwrap();
        assert_eq!(bands.len(), 1);
        bands[0].clone()
    };
    let typical_density = typical().line_density;
    let (narrow, wide) = (
        band((0.95, 1.05), typical_density),
        band((0.9, 1.1), typical_density),
    );
    // the first mode on the stroke rate itself: the study's 14.8 strokes per minute nominal
    assert_eq!((narrow.mode, narrow.harmonic), (1, 1));
    assert!((narrow.nominal - 60.0 * 0.2475).abs() < 0.05, "{narrow:?}");
    assert_eq!(narrow.nominal, wide.nominal);
    let (n, w) = (narrow.strokes_per_minute, wide.strokes_per_minute);
    assert!(
        w.0 < n.0 && n.0 < narrow.nominal && narrow.nominal < n.1 && n.1 < w.1,
        "{n:?} {w:?}"
    );
    // ±10 % stiffness alone moves the first mode by about √1.1 − √0.9 of it (ω ∝ √s for
    // the springs alone); a little more here, as gravity's K_g, which is not scaled, softens
    // this raised boom (ω² ∝ s K + K_g with K_g negative); the line's density widens it more
    let alone = band((0.9, 1.1), (2400.0, 2400.0));
    let spread = |b: &orchestrator::structure::ResonanceBand| {
        (b.strokes_per_minute.1 - b.strokes_per_minute.0) / b.nominal
    };
    let root = 1.1f64.sqrt() - 0.9f64.sqrt();
    assert!(
        spread(&alone) > root && spread(&alone) < 1.15 * root,
        "{alone:?}: {} against √ scaling {root}",
        spread(&alone)
    );
    assert!(spread(&wide) > spread(&alone), "{wide:?} {alone:?}");
    eprintln!(
        "first mode on the stroke: {n:?} strokes/min over ±5 % stiffness, {w:?} over ±10 % (nominal {:.2}); ±10 % stiffness alone {:?}, {:.4} of the nominal against √ scaling's {root:.4}",
        wide.nominal,
        alone.strokes_per_minute,
        spread(&alone)
    );
}
