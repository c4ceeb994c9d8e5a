//! The per-stroke bound in the study's results: `per_stroke.csv` and the report's section.

use super::attained::Replayed;
use super::setup::{Setup, TAIL};
use super::PerStroke;

/// The tolerance of the attained check: |FMU response − bound| / half-width.
pub const ATTAINED_TOLERANCE: f64 = 1e-9;

/// `per_stroke.csv`: one row per quantity — `tip` (m), `theta[j]` (deg), `offset[j]` (m,
/// l_j sin θ of the rotation bound) — its bound from rest and in steady pumping.
pub fn csv(b: &PerStroke) -> String {
    let mut s = String::from("quantity,unit,rest_lower,rest_upper,steady_lower,steady_upper\n");
    let row = |s: &mut String, name: &str, unit: &str, v: [f64; 4]| {
        s.push_str(&format!(
            "{name},{unit},{:?},{:?},{:?},{:?}\n",
            v[0], v[1], v[2], v[3]
        ));
    };
    for q in &b.quantities {
        let v = [
            q.rest[0].value,
            q.rest[1].value,
            q.steady[0].value,
            q.steady[1].value,
        ];
        row(&mut s, &q.name, q.unit, v);
    }
    for q in b.quantities.iter().filter(|q| q.unit == "deg") {
        let j: usize = q
            .name
            .strip_prefix("theta[")
            .and_then(|r| r.strip_suffix(']'))
            .and_then(|j| j.parse().ok())
            .expect("theta[j]");
        let l = b.lengths[j - 2];
        let v = [
            q.rest[0].value,
            q.rest[1].value,
            q.steady[0].value,
            q.steady[1].value,
        ];
        row(
            &mut s,
            &format!("offset[{j}]"),
            "m",
            v.map(|x| l * x.to_radians().sin()),
        );
    }
    s
}

/// True when every replay meets its bound to [`ATTAINED_TOLERANCE`].
pub fn attained(replays: &[Replayed]) -> bool {
    !replays.is_empty()
        && replays
            .iter()
            .all(|r| r.relative_error <= ATTAINED_TOLERANCE)
}

/// What the per-stroke bound is over, in one sentence.
pub fn set_of_histories(setup: &Setup) -> String {
    let pf = &setup.pf;
    let u = &pf.uncertain;
    let ranges = format!(
        "changeover time [{}, {}] s, flow stall [{}, {}]{}",
        pf.pump.changeover.lower,
        pf.pump.changeover.upper,
        pf.pump.flow_stall.lower,
        pf.pump.flow_stall.upper,
        if setup.varying.density {
            format!(", density [{}, {}] kg/m3", u.density.lower, u.density.upper)
        } else {
            String::new()
        }
    );
    let fixed = if setup.varying.density {
        format!(
            "the mean flow [{}, {}] m3/h",
            u.flow.lower * 3600.0,
            u.flow.upper * 3600.0
        )
    } else {
        format!(
            "the density [{}, {}] kg/m3 and the mean flow [{}, {}] m3/h",
            u.density.lower,
            u.density.upper,
            u.flow.lower * 3600.0,
            u.flow.upper * 3600.0
        )
    };
    format!(
        "every pump history in which each stroke's {ranges} lie anywhere in their ranges, independently of the other strokes, with {fixed} fixed for the run anywhere in {}",
        if setup.varying.density { "its range" } else { "their ranges" }
    )
}

/// The largest relative change of the flow's level between changeovers, q̄/(1 − s t_c/(2T)),
/// over the box: what a change of stroke parameters changes it by.
fn level_change(setup: &Setup) -> f64 {
    let p = &setup.pf.pump;
    let level = |s: f64, t: f64| 1.0 / (1.0 - s * t / (2.0 * p.stroke_period));
    let (lo, hi) = (
        level(p.flow_stall.lower, p.changeover.lower),
        level(p.flow_stall.upper, p.changeover.upper),
    );
    (hi - lo) / (0.5 * (hi + lo))
}

/// The ellipsoid's tip bounds beside the per-stroke bound, with the allowance and without
/// it: from rest (lower, upper) and in steady pumping the largest |bound| (m; None without
/// a periodic load).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ellipsoid {
    /// The study's bound (with the allowance).
    pub with_allowance: ((f64, f64), Option<f64>),
    /// The physical ranges alone (no allowance).
    pub physical: ((f64, f64), Option<f64>),
}

/// The report's section on the per-stroke bound: what it bounds with its table, the
/// validity, the ellipsoid beside it, the replays through the FMUs, the search and what it
/// leaves out.
pub fn md(
    b: &PerStroke,
    setup: &Setup,
    replays: &[Replayed],
    ellipsoid: &Ellipsoid,
    stop: f64,
) -> String {
    let mut s = bounds_md(b, setup, stop);
    s.push_str(&validity_md(b, setup));
    s.push_str(&ellipsoid_md(b, ellipsoid));
    if !replays.is_empty() {
        s.push_str(&replays_md(b, replays));
    }
    s.push_str(&search_md(b));
    s.push_str(&left_out_md(setup));
    s
}

/// What the bound bounds, and its table: every quantity from rest over `stop` s and in
/// steady pumping.
fn bounds_md(b: &PerStroke, setup: &Setup, stop: f64) -> String {
    let mut s = format!(
        "What it bounds: {} (`--per-stroke`: the changeover time and the flow stall{} vary per stroke). Each stroke's load is the PipelineForce's section load with that stroke's own parameters; no allowance (`radius_floor` widens the ellipsoid's radius, it is no stroke parameter) and no correlation time enter. The Boom is the linear model about the pose with the forces along the pose's section axes (as in steady pumping). Exact for that set: the Boom is linear and a stroke's load depends on its own parameters only, so the largest response over all sequences is the sum over the strokes of each stroke's largest contribution, and the sequence of the strokes' maximisers attains it. The box's fixed-parameter loads (the box check) are histories of this set, every stroke alike: its bound contains them.\n\n| quantity | from rest, {stop} s | steady pumping |\n|---|---|---|\n",
        set_of_histories(setup),
        if setup.varying.density { " and the density" } else { "" },
    );
    for q in &b.quantities {
        s.push_str(&format!(
            "| {} ({}) | [{:.4}, {:.4}] | [{:.4}, {:.4}] |\n",
            q.name, q.unit, q.rest[0].value, q.rest[1].value, q.steady[0].value, q.steady[1].value
        ));
    }
    s
}

/// The largest rotation bound against the linear model's validity limit.
fn validity_md(b: &PerStroke, setup: &Setup) -> String {
    let largest_rotation = b
        .quantities
        .iter()
        .filter(|q| q.unit == "deg")
        .flat_map(|q| q.rest.iter().chain(&q.steady).map(|e| e.value.abs()))
        .fold(0.0, f64::max);
    let limit = setup.boom.validity_limit.to_degrees();
    format!(
        "\nThe largest rotation bound is {largest_rotation:.3}°, {} the validity limit ±{limit}° of the linear model.\n",
        if largest_rotation <= limit { "within" } else { "OUTSIDE" }
    )
}

/// The ellipsoid's tip bounds beside the per-stroke bound, and which is larger and why.
fn ellipsoid_md(b: &PerStroke, ellipsoid: &Ellipsoid) -> String {
    let tip = &b.quantities[0];
    let extent = |lo: f64, hi: f64| lo.abs().max(hi.abs());
    let steady_of = |x: Option<f64>| x.map_or("—".to_string(), |v| format!("±{v:.4} m"));
    let ((rest_all, steady_all), (rest_phys, steady_phys)) =
        (ellipsoid.with_allowance, ellipsoid.physical);
    format!(
        "\nBeside the ellipsoid's bound (the paper's interval process): the tip from rest [{:.4}, {:.4}] m with the allowance, [{:.4}, {:.4}] m from the physical ranges alone; in steady pumping {} and {}. {}\n\n",
        rest_all.0, rest_all.1, rest_phys.0, rest_phys.1,
        steady_of(steady_all), steady_of(steady_phys),
        comparison(
            (extent(tip.rest[0].value, tip.rest[1].value), extent(tip.steady[0].value, tip.steady[1].value)),
            (extent(rest_phys.0, rest_phys.1), steady_phys),
            (extent(rest_all.0, rest_all.1), steady_all),
        ),
    )
}

/// The replays of the bounds' pump histories through the FMUs: the verdict and the table.
fn replays_md(b: &PerStroke, replays: &[Replayed]) -> String {
    let mut s = format!(
        "Attained: **{}** — for each quantity its upper bound's pump history (the strokes' maximisers) run through the FMUs: from rest as a PipelineForce force table (`per_stroke/<quantity>_rest.csv`) read by the PipelineForce FMU, whose forces drive the Boom FMU; in steady pumping the {} summed strokes (`per_stroke/<quantity>_steady_strokes.csv`) driving the Boom FMU directly. Tolerance {ATTAINED_TOLERANCE:e} of the half-width.\n\n| quantity | run | at t (s) | bound | FMU response | relative error | PipelineForce − table (N) | steps |\n|---|---|---|---|---|---|---|---|\n",
        if attained(replays) { "PASS" } else { "FAIL" },
        b.strokes_summed,
    );
    for r in replays {
        s.push_str(&format!(
            "| {} ({}) | {} | {:.2} | {:.6} | {:.6} | {:.1e} | {} | {} |\n",
            r.quantity,
            r.unit,
            if r.rest {
                "from rest"
            } else {
                "steady pumping"
            },
            r.time,
            r.bound,
            r.response,
            r.relative_error,
            if r.table_difference.is_nan() {
                "—".to_string()
            } else {
                format!("{:.1e}", r.table_difference)
            },
            r.steps
        ));
    }
    s.push('\n');
    s
}

/// How the search finds each stroke's extremes, its resolution and its work.
fn search_md(b: &PerStroke) -> String {
    format!(
        "The search: each stroke's extremes over the flow stall are exact (at its ends: the load is the stall's factor s/(1 − s t_c/(2T)), positive and increasing in s, times a function of t_c alone); over the changeover time a search on {} cells of at most {} ms between the points where a communication point enters the changeover, refined on the load itself by Newton's method to 1e-13 s, every extreme evaluated with the PipelineForce's own rate. With cells half as wide the tip's four extremes move by {:.1e} of the bound's width. Steady pumping sums the last {} strokes ({} steps of {:.4} s each; the tail left out is at most {:.1e} of the bound, below {TAIL:e}, by the slowest mode's decay per stroke). Work: {} node evaluations, {} refinements, {} exact evaluations (its time: the timings below).\n\n",
        b.cells.0,
        b.cells.1 * 1e3,
        b.resolution,
        b.strokes_summed,
        b.period_steps.0,
        b.period_steps.1,
        b.tail,
        b.cost.node_evaluations,
        b.cost.refinements,
        b.cost.exact_evaluations,
    )
}

/// What the bound leaves out: the flow's level between strokes, a flow varying per stroke.
fn left_out_md(setup: &Setup) -> String {
    format!(
        "What it leaves out: each stroke delivers q̄ T, so the flow's level between changeovers is each stroke's own, q̄/(1 − s t_c/(2T)); between strokes of different parameters it changes by up to {:.1} % of q̄ (the box's extremes), a change the model takes up without a load of its own, as the PipelineForce's load is the plug inertia of the changeover alone. The mean flow does not vary per stroke: a flow that changes between strokes accelerates the whole line between them, a load of two neighbouring strokes that this separable bound does not cover (`--per-stroke flow` is refused).\n",
        100.0 * level_change(setup)
    )
}

/// Which of the two bounds is larger, from rest and in steady pumping, and why: the tip's
/// largest |bound| (m) per stroke, from the ellipsoid of the physical ranges alone and from
/// the study's ellipsoid (with the allowance); each (from rest, steady).
pub fn comparison(
    per_stroke: (f64, f64),
    physical: (f64, Option<f64>),
    everything: (f64, Option<f64>),
) -> String {
    let larger = |a: f64, b: f64| if a > b { "larger" } else { "smaller" };
    let mut parts = vec![format!(
        "From rest the per-stroke bound (|tip| ≤ {:.4} m) is {} than the ellipsoid's from the physical ranges alone ({:.4} m) and {} than the study's with the allowance ({:.4} m)",
        per_stroke.0,
        larger(per_stroke.0, physical.0),
        physical.0,
        larger(per_stroke.0, everything.0),
        everything.0,
    )];
    if let (Some(sp), Some(sa)) = (physical.1, everything.1) {
        parts.push(format!(
            "in steady pumping it ({:.4} m) is {} than the ellipsoid's without the allowance ({:.4} m, × {:.2}) and {} than the study's with the allowance ({:.4} m)",
            per_stroke.1,
            larger(per_stroke.1, sp),
            sp,
            per_stroke.1 / sp,
            larger(per_stroke.1, sa),
            sa,
        ));
    }
    format!(
        "{}. The two sets allow different things: the ellipsoid lets the force take any value of its range at every time, changing as fast as its correlation time allows, but its norm limits how long a deviation can last; the per-stroke set gives each stroke only a changeover of the pump's own shape, but every stroke its worst, for as long as the pump runs. Over a short run from rest the first tends to reach further, over minutes of pumping the second, as the lightly damped first mode builds up. Neither set contains the other: the larger of the two bounds is the bound over their union.",
        parts.join("; ")
    )
}
