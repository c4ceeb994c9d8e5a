//! The bound over an uncertain boom (`orchestrator::structure`) on the shipped system at its
//! default pose: a known structure gives the envelope's own bounds; over the typical box
//! (stiffness ×0.9–1.1, damping ×0.5–2, the line's concrete 2350–2450 kg/m³) the search
//! reaches the maximum of a dense grid (41 stiffness × 21 damping scales at each density
//! end, plus the structures that put a mode on a stroke harmonic) from rest and in steady
//! pumping, with fewer evaluations than the grid.

use boom_model::uncertain::{
    SearchOptions, StructureBox, StructurePoint, DAMPING, DENSITY, STIFFNESS,
};
use orchestrator::envelope::evaluate::evaluate;
use orchestrator::envelope::{build, RunArgs};
use orchestrator::structure::{StructureBounds, Subject};

mod common;

/// The study's run from rest (s).
const HORIZON: f64 = 30.0;

fn subject(structures: StructureBox) -> (Subject, orchestrator::envelope::Run) {
    let run = build(&RunArgs {
        system: Some(common::ssp()),
        ..RunArgs::defaults()
    })
    .unwrap();
    let s = Subject::new(run.case().clone(), run.default_point(), structures, HORIZON).unwrap();
    (s, run)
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
fn a_known_structure_gives_the_envelopes_own_bounds() {
    let (s, run) = subject(StructureBox::known(2400.0));
    assert_eq!(s.base_density, 2400.0);
    let b = s.bounds(&StructureBox::known(2400.0).midpoint()).unwrap();
    let case = orchestrator::envelope::evaluate::Case {
        startup: HORIZON,
        per_stroke: None,
        ..run.case().clone()
    };
    let point = evaluate(&case, &run.default_point(), true).unwrap();
    let steady = b.steady[6].0.abs().max(b.steady[6].1);
    assert!(
        (steady - point.tip_bound).abs() <= 1e-12 * point.tip_bound,
        "{steady} {}",
        point.tip_bound
    );
    let rest = b.rest[14].0.abs().max(b.rest[14].1);
    assert_eq!(rest, point.startup_tip_bound.unwrap());
    assert_eq!(b.first_mode, point.first_mode);
    // physical: the default boom's first mode and a tip bound of centimetres to metres
    assert!((b.first_mode.0 - 0.2475).abs() < 5e-4, "{:?}", b.first_mode);
    assert!(
        rest > 0.1 && rest < 5.0 && steady > 0.1 && steady < 5.0,
        "{rest} {steady}"
    );
}

/// The grid's largest value of `f`: 41 stiffness × 21 damping scales at each end and the
/// middle of the density range, and the structures that put a mode on a harmonic.
fn grid_max(s: &Subject, f: &dyn Fn(&StructureBounds) -> f64) -> (f64, usize) {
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
    let best = points
        .iter()
        .map(|p| f(&s.bounds(p).unwrap()))
        .fold(f64::NEG_INFINITY, f64::max);
    (best, points.len())
}

#[test]
fn over_the_typical_box_the_search_reaches_the_dense_grids_maximum() {
    let (s, _) = subject(typical());
    let nominal = s.bounds(&StructureBox::known(2400.0).midpoint()).unwrap();
    let options = SearchOptions::default();
    for (what, f) in [
        ("tip from rest", tip_rest as fn(&StructureBounds) -> f64),
        ("tip in steady pumping", tip_steady),
    ] {
        let outcome = s.search(&options, f).unwrap();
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
            "{what}: {:.4} m over the box (nominal {:.4} m) at stiffness {:.4}, damping {:.4}, density {:.1}; {} evaluations against the grid's {points} ({grid:.4} m); {} structures computed before the grid",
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
