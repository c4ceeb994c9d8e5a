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

use boom_model::uncertain::{apply, StructureBox, StructurePoint, STIFFNESS};

/// The six-section box's damping scale and density indices.
const DAMPING: usize = boom_model::DOF + 1;
const DENSITY: usize = boom_model::DOF + 2;
use cosim::fmu_cache::FmuCache;
use cosim::settings::Setting;
use cosim::ssp::SystemSpec;
use orchestrator::structure::{searched_quantities, Objective, Regime, Subject};
use orchestrator::structure_box::search_options;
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

/// The tip's upper bound from rest.
const TIP_REST: Objective = Objective {
    regime: Regime::Rest,
    index: 14,
    upper: true,
};

/// The tip's upper bound in steady pumping.
const TIP_STEADY: Objective = Objective {
    regime: Regime::Steady,
    index: 6,
    upper: true,
};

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
    // the dampers are physical: off the nominal structure α is the nominal one (scaled),
    // also at a damping scale of exactly 1 (no jump in the objective there)
    let mut stiffer = typical().midpoint();
    (stiffer[STIFFNESS], stiffer[DAMPING]) = (1.05, 1.0);
    let nominal_alpha = boom_model::structure::Structure::new(
        &r.base,
        &boom_model::kinematics::Chain::new(&r.base.length, &r.base.pose),
    )
    .unwrap()
    .mass_damping_alpha;
    assert_eq!(
        apply(&r.base, 2400.0, &stiffer).unwrap().damping_model,
        boom_model::params::DampingModel::MassProportional(boom_model::params::Alpha::Given(
            nominal_alpha
        ))
    );
    let mut settings = ratio.clone();
    settings.extend(r.settings(&stiffer));
    let boom = orchestrator::worst_case::boom_params(&spec, &cache, &settings).unwrap();
    assert_eq!(boom, apply(&r.base, 2400.0, &stiffer).unwrap());
    // a structure's Boom is one structure: its ranges collapsed (the FMU checks that boom,
    // not a box around it)
    for (name, value) in [
        ("stiffness_scale_lower", "1"),
        ("damping_scale_upper", "1"),
        ("line_density_lower", "2437.5"),
    ] {
        assert!(
            s.settings(&p).contains(&Setting::new("boom", name, value)),
            "{name}"
        );
    }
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
        &bounds_columns(6),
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
    // and in steady pumping the study's own steady state (the budget's), to the bit
    let env = orchestrator::envelope::study_default_run(&spec, &cache, &overrides).unwrap();
    let study_steady = orchestrator::budget::steady_of(&env).unwrap().unwrap();
    assert_eq!(
        b.steady[6].0.abs().max(b.steady[6].1),
        study_steady.tip_bound
    );
    // physical: the default boom's first mode, tip bounds of the study's size
    assert!((b.first_mode.0 - 0.2475).abs() < 5e-4, "{:?}", b.first_mode);
    assert!(
        upper > 0.5 && upper < 1.5 && TIP_STEADY.of(&b) > 0.5 && TIP_STEADY.of(&b) < 3.0,
        "{b:?}"
    );
}
/// The dense grid: 41 stiffness × 21 damping scales at each end and the middle of the
/// density range, the structures that put a mode on a harmonic, and points near them.
fn grid(s: &Subject) -> Vec<StructurePoint> {
    let b = &s.structures;
    let candidates = s.candidates().to_vec();
    let mut points: Vec<StructurePoint> = candidates.clone();
    // near each mode-on-harmonic structure: its stiffness moved by 0.1 %, 0.25 % and 0.5 %
    // of the range either way (the resonance's half-power width is about 7 % of it), at
    // the damping's ends and middle and the density's
    let width = b.stiffness_scale.1 - b.stiffness_scale.0;
    for c in &candidates {
        for offset in [-0.005, -0.0025, -0.001, 0.001, 0.0025, 0.005] {
            for damping in [b.damping_scale.0, 1.0, b.damping_scale.1] {
                for density in [b.line_density.0, 2400.0, b.line_density.1] {
                    let mut p = c.clone();
                    p[STIFFNESS] = (c[STIFFNESS] + offset * width)
                        .clamp(b.stiffness_scale.0, b.stiffness_scale.1);
                    (p[DAMPING], p[DENSITY]) = (damping, density);
                    points.push(p);
                }
            }
        }
    }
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
    points
}

#[test]
fn over_the_typical_box_the_search_reaches_the_dense_grids_maximum() {
    // every quantity the study bounds over the box, both sides, with the study's search
    let (spec, cache, overrides) = system();
    let s = typical_subject(&spec, &cache, &overrides);
    let nominal = s.bounds(&StructureBox::known(2400.0).midpoint()).unwrap();
    let options = search_options();
    let quantities = searched_quantities(6);
    let objectives: Vec<Objective> = quantities
        .iter()
        .flat_map(|q| [q.objective(false), q.objective(true)])
        .collect();
    let outcomes = s.search_many(&options, &objectives, 2).unwrap();
    // one after the other: the same outcomes as side by side on two threads
    for (f, outcome) in [TIP_REST, TIP_STEADY].iter().map(|f| {
        let i = objectives.iter().position(|o| o == f).unwrap();
        (f, &outcomes[i])
    }) {
        assert_eq!(&s.search(&options, f).unwrap(), outcome);
    }
    let searched = s.evaluations();
    let points = grid(&s);
    use rayon::prelude::*;
    let bounds: Vec<_> = points.par_iter().map(|p| s.bounds(p).unwrap()).collect();
    for (f, outcome) in objectives.iter().zip(&outcomes) {
        let q = quantities
            .iter()
            .find(|q| q.regime == f.regime && q.index == f.index)
            .unwrap();
        let what = format!(
            "{} {:?} {}",
            q.name,
            f.regime,
            if f.upper { "upper" } else { "lower" }
        );
        let grid = bounds
            .iter()
            .map(|b| f.of(b))
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(
            outcome.value >= grid - 1e-3 * grid.abs(),
            "{what}: the search's {} is below the grid's {grid} by more than 0.1 %",
            outcome.value
        );
        assert!(
            outcome.evaluations() < points.len(),
            "{what}: {} evaluations",
            outcome.evaluations()
        );
        // the box's bound is at least the nominal structure's, and attained by its structure
        assert!(outcome.value >= f.of(&nominal), "{what}");
        assert_eq!(s.value(&outcome.best, f).unwrap(), outcome.value);
        eprintln!(
            "{what}: {:.4} {} over the box (the grid's {grid:.4}, the nominal structure's {:.4}) at {:?}; {} evaluations against the grid's {}",
            if f.upper { outcome.value } else { -outcome.value },
            q.unit,
            if f.upper { f.of(&nominal) } else { -f.of(&nominal) },
            [outcome.best[STIFFNESS], outcome.best[DAMPING], outcome.best[DENSITY]],
            outcome.evaluations(),
            points.len()
        );
    }
    eprintln!(
        "the searches computed {searched:?} structures (bounds runs from rest, steady states)"
    );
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
    let objectives: Vec<Objective> = picks
        .iter()
        .map(|&index| Objective {
            regime: Regime::Rest,
            index,
            upper: true,
        })
        .collect();
    let outcomes = s.search_many(&search_options(), &objectives, 2).unwrap();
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

/// The shipped system with the stroke on the nominal first mode (its stroke period 1/f₁),
/// and that mode (Hz, damping ratio).
fn resonant_system() -> (SystemSpec, FmuCache, Vec<Setting>, (f64, f64)) {
    let (spec, cache, mut overrides) = system();
    let known = StructureBox::known(2400.0);
    let mode = Subject::new(
        &spec,
        &cache,
        &overrides,
        default_run(&spec, None, None),
        known.clone(),
    )
    .unwrap()
    .first_mode(&known.midpoint())
    .unwrap();
    overrides.push(Setting::new(
        "pf",
        "stroke_period",
        (1.0 / mode.0).to_string(),
    ));
    (spec, cache, overrides, mode)
}

#[test]
fn at_the_resonant_stroke_rate_the_damping_range_alone_gives_its_lower_ends_bound() {
    // in steady pumping with the first mode on the stroke, less damping a larger response:
    // over the damping range alone the bound is that of the range's lower end
    let (spec, cache, overrides, nominal) = resonant_system();
    let run = default_run(&spec, None, None);
    let known = StructureBox::known(2400.0);
    let damping = StructureBox {
        damping_scale: (0.5, 2.0),
        ..known
    };
    let s = Subject::new(&spec, &cache, &overrides, run, damping.clone()).unwrap();
    let outcome = s.search(&search_options(), &TIP_STEADY).unwrap();
    let mut lower_end = damping.midpoint();
    lower_end[DAMPING] = 0.5;
    assert_eq!(outcome.best, lower_end, "{outcome:?}");
    assert_eq!(outcome.value, s.value(&lower_end, &TIP_STEADY).unwrap());
    // and the response falls as the damping grows, along the range
    let along: Vec<f64> = [0.5, 0.75, 1.0, 1.5, 2.0]
        .iter()
        .map(|&c| {
            let mut p = lower_end.clone();
            p[DAMPING] = c;
            s.value(&p, &TIP_STEADY).unwrap()
        })
        .collect();
    assert!(along.windows(2).all(|w| w[0] > w[1]), "{along:?}");
    // physical: at resonance the steady amplitude goes as 1/ζ, roughly (the half-width
    // holds a part that is not resonant)
    assert!(
        along[0] / along[2] > 1.4 && along[0] / along[2] < 2.0,
        "{along:?}"
    );
    eprintln!(
        "at {:.3} strokes/min (the first mode on the stroke): the tip's steady bound over damping ×0.5–2 is {:.4} m at ×0.5; along the range {along:?}",
        60.0 * nominal.0,
        outcome.value
    );
}

/// Settings that make every structure range of the Boom one value: the nominal structure.
fn collapsed(overrides: &[Setting]) -> Vec<Setting> {
    let mut o = overrides.to_vec();
    for (name, value) in [
        ("stiffness_scale", "1"),
        ("damping_scale", "1"),
        ("line_density", "2400"),
    ] {
        for end in ["lower", "upper"] {
            o.push(Setting::new("boom", format!("{name}_{end}"), value));
        }
    }
    o
}

#[test]
fn a_known_structure_adds_nothing_and_bad_ranges_are_refused_by_name() {
    use orchestrator::structure_box::structure_box;
    use orchestrator::structure_study::compute;
    let (spec, cache, overrides) = system();
    let run = default_run(&spec, None, None);
    // the shipped box is the typical one, the PipelineForce's density range in the line
    assert_eq!(structure_box(&spec, &cache, &overrides).unwrap(), typical());
    let known = collapsed(&overrides);
    let known_box = structure_box(&spec, &cache, &known).unwrap();
    assert!(compute(&spec, &cache, &known, &run, (known_box, 1))
        .unwrap()
        .is_none());
    // a line density range apart from the load's: one concrete, refused naming both
    let mut apart = overrides.clone();
    apart.push(Setting::new("boom", "line_density_upper", "2500"));
    let e = structure_box(&spec, &cache, &apart)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("boom.line_density_lower/upper = 2350..2500")
            && e.contains("pf.density_lower/upper = 2350..2450"),
        "{e}"
    );
    // a reversed range: the study and the FMU itself refuse it, naming the parameters
    let mut reversed = overrides.clone();
    reversed.push(Setting::new("boom", "stiffness_scale_lower", "1.2"));
    let said = "stiffness_scale_lower = 1.2 is above stiffness_scale_upper = 1.1";
    let e = structure_box(&spec, &cache, &reversed)
        .unwrap_err()
        .to_string();
    assert!(e.contains(said), "{e}");
    let e = run_once(
        &spec,
        &cache,
        &deterministic_run(&reversed, true),
        &run,
        &bounds_columns(6),
    )
    .unwrap_err();
    assert!(format!("{e:#}").contains(said), "{e:#}");
    // a damping scale that leaves a mode undamped, refused by the FMU naming it
    let mut undamped = overrides.clone();
    undamped.push(Setting::new("boom", "damping_scale_lower", "1e-12"));
    let e = run_once(
        &spec,
        &cache,
        &deterministic_run(&undamped, true),
        &run,
        &bounds_columns(6),
    )
    .unwrap_err();
    assert!(
        format!("{e:#}").contains("damping_scale_lower = 0.000000000001 leaves mode"),
        "{e:#}"
    );
}

#[test]
fn the_envelopes_search_over_the_box_at_the_default_pose_meets_the_studys() {
    // `boomsim envelope --structure` at the study's pose: the tip's largest |bound| and the
    // largest rotation bound over the box, searched as such, against the study's searches
    // of each side of each quantity (both inner bounds of one maximum: within 0.1 %)
    let (spec, cache, overrides) = system();
    let args = orchestrator::envelope::RunArgs {
        structure: true,
        ..orchestrator::envelope::RunArgs::defaults()
    };
    let env =
        orchestrator::envelope::build_from(&spec, &cache, &overrides, &args, "shipped").unwrap();
    let r = orchestrator::envelope::over_box::evaluate(env.case(), &env.default_point(), false)
        .unwrap();
    let over_box = r.over_box.clone().expect("computed with --structure");
    let s = typical_subject(&spec, &cache, &overrides);
    let steady: Vec<Objective> = (0..7)
        .flat_map(|index| {
            [true, false].map(|upper| Objective {
                regime: Regime::Steady,
                index,
                upper,
            })
        })
        .collect();
    let found = s.search_many(&search_options(), &steady, 2).unwrap();
    let study_tip = found[12].value.max(found[13].value);
    let study_rotation = found[..12].iter().map(|o| o.value).fold(0.0, f64::max);
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-3 * a.abs().max(b.abs());
    assert!(
        close(over_box.tip_bound, study_tip),
        "{over_box:?} against {study_tip}"
    );
    assert!(
        close(over_box.max_rotation, study_rotation),
        "{over_box:?} against {study_rotation}"
    );
    // the box holds the nominal boom: at least its bound
    assert!(over_box.tip_bound >= r.tip_bound && over_box.max_rotation >= r.max_rotation);
    assert!(over_box.evaluations > 0 && over_box.evaluations < 2583);
    eprintln!(
        "default pose over the box: tip {:.4} m (study {study_tip:.4}, nominal {:.4}), rotation {:.3} deg (study {study_rotation:.3}, nominal {:.3}), {} structures",
        over_box.tip_bound, r.tip_bound, over_box.max_rotation, r.max_rotation, over_box.evaluations
    );
}

#[test]
fn at_the_resonant_stroke_rate_the_search_reaches_the_grid_near_the_mode_on_harmonic_structures() {
    // the stroke on the nominal first mode: inside the box a structure puts a mode on a
    // harmonic (the default stroke rate has none), the steady response peaks sharply there,
    // and the grid holds points near those structures
    let (spec, cache, overrides, (f1, _)) = resonant_system();
    let run = default_run(&spec, None, None);
    let s = Subject::new(&spec, &cache, &overrides, run, typical()).unwrap();
    assert!(!s.candidates().is_empty());
    let steady: Vec<Objective> = searched_quantities(6)
        .iter()
        .filter(|q| q.regime == Regime::Steady)
        .flat_map(|q| [q.objective(false), q.objective(true)])
        .collect();
    let outcomes = s.search_many(&search_options(), &steady, 2).unwrap();
    let points = grid(&s);
    assert!(points.len() > 2583, "{}", points.len());
    use rayon::prelude::*;
    for (f, outcome) in steady.iter().zip(&outcomes) {
        let grid = points
            .par_iter()
            .map(|p| s.value(p, f).unwrap())
            .reduce(|| f64::NEG_INFINITY, f64::max);
        assert!(
            outcome.value >= grid - 1e-3 * grid.abs(),
            "{f:?}: the search's {} against the grid's {grid}",
            outcome.value
        );
        assert!(outcome.evaluations() < points.len());
    }
    eprintln!(
        "at {:.3} strokes/min: tip in steady pumping over the box up to {:.4} m; {} grid points, {:?} structures for the searches",
        60.0 * f1,
        outcomes[13].value,
        points.len(),
        s.evaluations()
    );
}
