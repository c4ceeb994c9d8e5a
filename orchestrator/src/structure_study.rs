//! The study's bound over an uncertain boom: the Boom's structure ranges read from its
//! parameters, every quantity's bound searched over them ([`crate::structure::Subject`]),
//! the worst structures' upper bounds from rest attained through the FMU, Monte Carlo samples each with
//! its own structure and load, the bands of stroke rates to avoid; `structure.csv` and the
//! report's text.
//!
//! Where every range is a point (the structure known), nothing here is computed and the
//! study is what it is without it.

use crate::error::Result;
use crate::structure::{
    searched_quantities, tip_mid_rest, tip_mid_steady, tip_rest, tip_steady, Objective, Quantity,
    Regime, ResonanceBand, Subject,
};
use crate::structure_box::{describe_box, search_options};
use boom_model::uncertain::{self, SearchOptions, SearchOutcome, StructureBox};
use cosim::fmu_cache::FmuCache;
use cosim::master::RunOptions;
use cosim::settings::Setting;
use cosim::ssp::SystemSpec;

/// Monte Carlo samples with structures drawn from the box.
pub const SAMPLES: usize = 100;

/// One quantity's bound over the box.
#[derive(Debug, Clone)]
pub struct Row {
    /// The quantity.
    pub quantity: Quantity,
    /// The search of its smallest lower bound (values negated).
    pub lower: SearchOutcome,
    /// The search of its largest upper bound.
    pub upper: SearchOutcome,
    /// The first mode (Hz, damping ratio) of the lower's and the upper's worst structure.
    pub modes: [(f64, f64); 2],
}

impl Row {
    /// The bound over the box: (smallest lower, largest upper).
    pub fn bound(&self) -> (f64, f64) {
        (-self.lower.value, self.upper.value)
    }
}

/// The tip over part of the box: its midpoint over the whole box, or its bound over one
/// structure range alone (the others at the nominal structure).
#[derive(Debug, Clone)]
pub struct Alone {
    /// What the row is over, as the report says it (`stiffness_scale 0.9–1.1 alone`).
    pub name: String,
    /// From rest: (smallest lower, largest upper) bound (m).
    pub rest: (f64, f64),
    /// In steady pumping: (smallest lower, largest upper) bound (m); None with a force
    /// table.
    pub steady: Option<(f64, f64)>,
}

/// A worst structure's bound from rest reached through the FMU.
#[derive(Debug, Clone)]
pub struct Attained {
    /// The quantity (`tip`, `theta[2..N+1]`).
    pub quantity: String,
    /// The bound over the box it is to reach.
    pub bound: f64,
    /// The attainment through the Boom FMU of that structure.
    pub attained: crate::worst_case::Attained,
}

impl Attained {
    /// True if the FMU's response meets the bound to 1e-9 of the half-width and the bounds
    /// run of that structure gives the searched bound.
    pub fn passed(&self) -> bool {
        let a = &self.attained;
        a.relative_error <= 1e-9
            && (a.upper - self.bound).abs() <= 1e-12 * self.bound.abs().max(1.0)
            && a.norm <= 1.0 + 1e-9
    }
}

/// The Monte Carlo over the box: samples each with its own structure and load.
#[derive(Debug, Clone)]
pub struct Containment {
    /// Samples run.
    pub samples: usize,
    /// Quantity values (all communication points) outside the bound over the box.
    pub outside: usize,
    /// The largest sample value over the box's upper bound, as a fraction of that bound's
    /// half-range (upper − lower) / 2, over every quantity (≤ 1: inside).
    pub largest_reach: f64,
}

/// What the study found over the structure box.
#[derive(Debug, Clone)]
pub struct StructureFindings {
    /// The box.
    pub structures: StructureBox,
    /// Per quantity of [`searched_quantities`], its bound over the box.
    pub rows: Vec<Row>,
    /// The tip over the structure ranges alone (the load at its midpoint: the midpoint's
    /// range over the box), then its bound over each free range alone, the others at the
    /// nominal structure.
    pub alone: Vec<Alone>,
    /// The tip's and every rod's worst structure from rest, attained through the FMU.
    pub attained: Vec<Attained>,
    /// The samples with their own structures.
    pub containment: Containment,
    /// The stroke rates at which the first three modes meet the first four harmonics
    /// somewhere in the box.
    pub bands: Vec<ResonanceBand>,
    /// Structures computed: bounds runs from rest, steady states.
    pub evaluations: (usize, usize),
    /// The search's options.
    pub options: SearchOptions,
    /// Wall time (s).
    pub seconds: f64,
    /// The Boom's validity limit (deg).
    pub validity_limit: f64,
}

impl StructureFindings {
    /// True if every worst structure's upper bound from rest was attained, every sample lies
    /// inside and every rotation bound from rest over the box is within the validity limit
    /// (as the nominal study's validity check; in steady pumping it is reported).
    pub fn passed(&self) -> bool {
        self.attained.iter().all(Attained::passed)
            && self.containment.outside == 0
            && self.rest_rotation() <= self.validity_limit
    }

    /// The largest |rotation bound| of rods 2..N+1 over the box in `regime` (deg) and its rod
    /// (None where the regime was not computed: steady pumping with a force table).
    pub fn largest_rotation(&self, regime: Regime) -> Option<(f64, &str)> {
        self.rows
            .iter()
            .filter(|r| r.quantity.regime == regime && r.quantity.name.starts_with("theta"))
            .map(|r| {
                let (lo, hi) = r.bound();
                (lo.abs().max(hi.abs()), r.quantity.name.as_str())
            })
            .reduce(|a, b| if b.0 > a.0 { b } else { a })
    }

    /// The largest |rotation bound| from rest over the box (deg); the rods are always
    /// searched from rest.
    pub fn rest_rotation(&self) -> f64 {
        self.largest_rotation(Regime::Rest)
            .expect("the rods are searched from rest")
            .0
    }

    /// The row of `name` in `regime`.
    pub fn row(&self, name: &str, regime: Regime) -> Option<&Row> {
        row_of(&self.rows, name, regime)
    }
}

/// The study's bound over `structures`, the box of its Boom ([`crate::structure_box::structure_box`]; None where
/// the box is one structure): every quantity searched on `jobs` threads, the worst
/// structures from rest attained, the samples with their own structures, the resonance
/// bands.
pub fn compute(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    run: &RunOptions,
    (structures, jobs): (StructureBox, usize),
) -> Result<Option<StructureFindings>> {
    if structures.free().is_empty() {
        return Ok(None);
    }
    let started = std::time::Instant::now();
    let subject = Subject::new(spec, cache, overrides, run.clone(), structures.clone())?;
    let options = search_options();
    // in steady pumping only for the periodic load (not a force table)
    let quantities: Vec<Quantity> = searched_quantities(structures.sections())
        .into_iter()
        .filter(|q| subject.periodic || q.regime == Regime::Rest)
        .collect();
    let objectives: Vec<_> = quantities
        .iter()
        .flat_map(|q| [q.objective(false), q.objective(true)])
        .collect();
    let outcomes = subject.search_many(&options, &objectives, jobs)?;
    let mut rows = Vec::new();
    for (q, pair) in quantities.into_iter().zip(outcomes.chunks(2)) {
        let (lower, upper) = (pair[0].clone(), pair[1].clone());
        let modes = [
            subject.first_mode(&lower.best)?,
            subject.first_mode(&upper.best)?,
        ];
        rows.push(Row {
            quantity: q,
            lower,
            upper,
            modes,
        });
    }
    let attained = attain(&subject, &rows)?;
    let containment = containment(&subject, &rows, jobs)?;
    let mut alone = vec![midpoint_alone(&subject, jobs)?];
    alone.extend(each_alone(
        (spec, cache, overrides, run),
        &structures,
        subject.base_density,
        jobs,
    )?);
    Ok(Some(StructureFindings {
        alone,
        bands: subject.resonance_bands(3, 4)?,
        evaluations: subject.evaluations(),
        structures,
        rows,
        attained,
        containment,
        options,
        validity_limit: subject.base.validity_limit.to_degrees(),
        seconds: started.elapsed().as_secs_f64(),
    }))
}

/// The row of `name` in `regime` among `rows`.
fn row_of<'r>(rows: &'r [Row], name: &str, regime: Regime) -> Option<&'r Row> {
    rows.iter()
        .find(|r| r.quantity.name == name && r.quantity.regime == regime)
}

/// A smallest lower and a largest upper bound.
type Bound = (f64, f64);

/// The searches of the tip's lower and upper `indices` (from rest, in steady pumping) over
/// `subject`'s box, the steady ones only where there is a steady state: (smallest lower,
/// largest upper) from rest, and in steady pumping.
fn tip_over(subject: &Subject, indices: [usize; 2], jobs: usize) -> Result<(Bound, Option<Bound>)> {
    let regimes: &[(Regime, usize)] = if subject.periodic {
        &[(Regime::Rest, indices[0]), (Regime::Steady, indices[1])]
    } else {
        &[(Regime::Rest, indices[0])]
    };
    let objectives: Vec<Objective> = regimes
        .iter()
        .flat_map(|&(regime, index)| {
            [false, true].map(|upper| Objective {
                regime,
                index,
                upper,
            })
        })
        .collect();
    let o = subject.search_many(&search_options(), &objectives, jobs)?;
    let pair = |k: usize| (-o[k].value, o[k + 1].value);
    Ok((pair(0), (o.len() > 2).then(|| pair(2))))
}

/// The tip's midpoint (the response to the load's midpoint alone) over the whole box of
/// `subject`: what the structure ranges alone move it, from rest and in steady pumping.
fn midpoint_alone(subject: &Subject, jobs: usize) -> Result<Alone> {
    let n = subject.structures.sections();
    let (rest, steady) = tip_over(subject, [tip_mid_rest(n), tip_mid_steady(n)], jobs)?;
    Ok(Alone {
        name: "the structure ranges alone (the load at its midpoint, no interval)".into(),
        rest,
        steady,
    })
}

/// The tip's bound over each free range of `structures` alone, every other dimension at
/// the nominal structure (scale 1, the line at `density`, the load's density range whole),
/// searched as the box is.
fn each_alone(
    (spec, cache, overrides, run): (&SystemSpec, &FmuCache, &[Setting], &RunOptions),
    structures: &StructureBox,
    density: f64,
    jobs: usize,
) -> Result<Vec<Alone>> {
    let (names, ranges) = (structures.names(), structures.ranges());
    let n = structures.sections();
    let mut out = Vec::new();
    for i in structures.free() {
        let one = StructureBox::known_of(n, density).with_range(i, ranges[i]);
        let subject = Subject::new(spec, cache, overrides, run.clone(), one)?;
        let (rest, steady) = tip_over(&subject, [tip_rest(n), tip_steady(n)], jobs)?;
        let unit = if i == structures.density_index() {
            " kg/m³"
        } else {
            ""
        };
        out.push(Alone {
            name: format!("{} {}–{}{unit} alone", names[i], ranges[i].0, ranges[i].1),
            rest,
            steady,
        });
    }
    Ok(out)
}

/// The tip's and every rod's upper bound from rest reached through the FMU at its worst
/// structure.
fn attain(subject: &Subject, rows: &[Row]) -> Result<Vec<Attained>> {
    let last = subject.structures.sections() + 1;
    let names = std::iter::once("tip".to_string()).chain((2..=last).map(|j| format!("theta[{j}]")));
    names
        .map(|name| {
            let row = row_of(rows, &name, Regime::Rest)
                .expect("every rod and the tip are searched from rest");
            Ok(Attained {
                attained: subject.attained(&row.upper.best, &name)?,
                quantity: name,
                bound: row.upper.value,
            })
        })
        .collect()
}

/// [`SAMPLES`] samples from rest, sample k with the k-th of as many Latin-hypercube
/// structures of the box and the PipelineForce's sample of seed k + 1, against the bounds
/// over the box of every quantity from rest.
fn containment(subject: &Subject, rows: &[Row], jobs: usize) -> Result<Containment> {
    use rayon::prelude::*;
    let structures = uncertain::latin_hypercube(&subject.structures, SAMPLES, 2);
    let columns = crate::study::sample_columns(subject.structures.sections());
    let pool = crate::error::thread_pool(jobs)?;
    let runs: Vec<cosim::series::Series> = pool.install(|| {
        structures
            .par_iter()
            .enumerate()
            .map(|(k, p)| subject.sample(p, k as u64 + 1))
            .collect::<Result<_>>()
    })?;
    let (mut outside, mut largest_reach) = (0, f64::NEG_INFINITY);
    for row in rows.iter().filter(|r| r.quantity.regime == Regime::Rest) {
        let column = crate::study::column(&row.quantity.name, "sample");
        let i = columns
            .iter()
            .position(|c| *c == column)
            .expect("every quantity from rest has a sample column");
        let (lo, hi) = row.bound();
        let (mid, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
        for r in runs.iter().flat_map(|s| &s.rows) {
            let x = r[i];
            if !(lo <= x && x <= hi) {
                outside += 1;
            }
            largest_reach = largest_reach.max((x - mid).abs() / half.max(f64::MIN_POSITIVE));
        }
    }
    Ok(Containment {
        samples: structures.len(),
        outside,
        largest_reach,
    })
}

/// The structure `p` as `structure.csv`'s columns: every dimension's value, then its first
/// mode.
fn structure_cells(p: &uncertain::StructurePoint, mode: (f64, f64)) -> String {
    let mut cells: Vec<String> = p.iter().map(|x| format!("{x}")).collect();
    cells.push(format!("{}", mode.0));
    cells.push(format!("{}", mode.1));
    cells.join(",")
}

/// `structure.csv`: per quantity and side, the bound over the box, the worst structure
/// (every dimension: scales dimensionless, the density kg/m³), its first mode (Hz, damping
/// ratio) and the search's evaluations.
pub fn csv(f: &StructureFindings) -> String {
    let names = f.structures.names();
    let mut s = format!(
        "# The bound over the structure box ({}) together with the load's interval process: the largest found by search ({}), not a proof\nquantity,regime,unit,side,bound,{},first_mode_hz,first_mode_damping_ratio,evaluations\n",
        describe_box(&f.structures),
        method(&f.options),
        names.join(","),
    );
    for r in &f.rows {
        let regime = match r.quantity.regime {
            Regime::Rest => "from_rest",
            Regime::Steady => "steady",
        };
        for (side, outcome, value, mode) in [
            ("lower", &r.lower, -r.lower.value, r.modes[0]),
            ("upper", &r.upper, r.upper.value, r.modes[1]),
        ] {
            s.push_str(&format!(
                "{},{regime},{},{side},{value},{},{}\n",
                r.quantity.name,
                r.quantity.unit,
                structure_cells(&outcome.best, mode),
                outcome.evaluations()
            ));
        }
    }
    s
}

/// The structure `p` by its free dimensions, rounded for reading (scales to 4 decimals, the
/// density to 0.1 kg/m³; `structure.csv` has them exactly).
fn structure_md(b: &StructureBox, p: &[f64]) -> String {
    let names = b.names();
    b.free()
        .iter()
        .map(|&i| {
            if i == b.density_index() {
                format!("{} {:.1} kg/m³", names[i], p[i])
            } else {
                format!("{} {:.4}", names[i], p[i])
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The search's method with its options, as the report and `structure.csv` say it.
fn method(o: &SearchOptions) -> String {
    format!(
        "every vertex of the box, the structures that put one of the first three modes on one of the first four stroke harmonics (interior peaks a vertex misses), {} Latin-hypercube points, then a pattern search from the {} best points with steps from {} % down to {} % of each range, a move counting if it raises the value by more than {} %",
        o.lhs, o.starts, 100.0 * o.first_step, 100.0 * o.resolution, 100.0 * o.tolerance
    )
}

/// Where the box's ranges come from, as the report says it: the shipped ranges are typical,
/// not measured; others are the study's own.
fn provenance(b: &StructureBox) -> &'static str {
    if crate::structure_box::is_shipped(b) {
        "the shipped ranges, typical, not measured for this boom: joint stiffness ±10 % (hydraulic cylinders' stiffness varies with oil and hose), damping ×0.5–2, the line's concrete the PipelineForce's density range"
    } else {
        "the ranges as set for this study (not the shipped typical ones)"
    }
}

/// The Result section's line: the tip's bound over the box beside the nominal structure's.
pub fn result_md(
    f: &StructureFindings,
    nominal_rest: (f64, f64),
    nominal_steady: Option<f64>,
) -> String {
    let tip = f.row("tip", Regime::Rest).expect("the tip from rest");
    let (lo, hi) = tip.bound();
    let steady = match (f.row("tip", Regime::Steady), nominal_steady) {
        (Some(r), Some(n)) => format!(
            "; in steady pumping [{:.4}, {:.4}] m (nominal structure ±{n:.4} m)",
            r.bound().0,
            r.bound().1
        ),
        _ => String::new(),
    };
    // the box's loads have one density each, the nominal one the whole range: the larger
    // bound covers both
    let cover_rest = [lo, hi, nominal_rest.0, nominal_rest.1]
        .iter()
        .fold(0.0f64, |a, x| a.max(x.abs()));
    let cover_steady = match (f.row("tip", Regime::Steady), nominal_steady) {
        (Some(r), Some(n)) => format!(
            ", ≤ {:.4} m in steady pumping",
            n.max(r.bound().0.abs()).max(r.bound().1.abs())
        ),
        _ => String::new(),
    };
    let rest_rotation = f.rest_rotation();
    format!(
        "- Over the structure box: **{}** — {}; tip in [{lo:.4}, {hi:.4}] m from rest (nominal structure [{:.4}, {:.4}] m){steady}. Over the load exact; over the structure the largest found by search, not a proof ({}; the section below). In the box one density moves the line and the load, in the nominal study the load keeps the whole density range: neither bound need exceed the other, and together |tip| ≤ {cover_rest:.4} m from rest{cover_steady}. The upper bound from rest of the tip and every rod at its worst structure attained through the FMU (largest relative error {:.1e}); {} samples from rest, each its own structure and load, {} points outside; largest rotation bound over the box {rest_rotation:.2}° from rest against ±{}°{}.\n",
        if f.passed() { "PASS" } else { "FAIL" },
        describe_box(&f.structures),
        nominal_rest.0,
        nominal_rest.1,
        provenance(&f.structures),
        f.attained
            .iter()
            .map(|a| a.attained.relative_error)
            .fold(0.0, f64::max),
        f.containment.samples,
        f.containment.outside,
        f.validity_limit,
        match f.largest_rotation(Regime::Steady) {
            Some((x, rod)) if x > f.validity_limit => format!(
                ", {x:.2}° in steady pumping ({rod}: OUTSIDE the validity limit for some boom of the box)"
            ),
            Some((x, _)) => format!(", {x:.2}° in steady pumping"),
            None => String::new(),
        },
    )
}

/// The nominal structure in the coordinates of `b`: every scale 1, the line at the box's
/// line density midpoint.
fn nominal_point(b: &StructureBox) -> uncertain::StructurePoint {
    let mut p = vec![1.0; b.dimensions()];
    p[b.density_index()] = 0.5 * (b.line_density.0 + b.line_density.1);
    p
}

/// The budget's table over the box: the tip's midpoint over the box, its bound over each
/// range alone and over the box.
pub fn alone_md(f: &StructureFindings) -> String {
    let mut s = String::from("\nOver the structure box (its section below; the largest found by search, not a proof): the tip's midpoint over the box (what the structure ranges alone move it), the bound over each range alone with the load's interval (the others at the nominal structure; with the line's density alone the load's density is the line's), and all together:\n\n| ranges | tip from rest (m) | tip in steady pumping (m) |\n|---|---|---|\n");
    let pair = |(lo, hi): (f64, f64)| format!("[{lo:.4}, {hi:.4}]");
    for a in &f.alone {
        s.push_str(&format!(
            "| {} | {} | {} |\n",
            a.name,
            pair(a.rest),
            a.steady.map_or("—".to_string(), pair)
        ));
    }
    let tip = |regime| {
        f.row("tip", regime)
            .map(|r| pair(r.bound()))
            .unwrap_or("—".to_string())
    };
    s.push_str(&format!(
        "| all together, with the load's interval process | {} | {} |\n",
        tip(Regime::Rest),
        tip(Regime::Steady)
    ));
    s
}

/// The largest rotation bound over the box against the validity limit, from rest and in
/// steady pumping.
fn validity_md(f: &StructureFindings) -> String {
    let said = |(x, name): (f64, &str), what: &str| {
        format!(
            "{what} {x:.3}° ({name}, {})",
            if x <= f.validity_limit {
                "within it"
            } else {
                "OUTSIDE it: there the linear model is outside its range and the figures are not the boom's"
            }
        )
    };
    let steady = f
        .largest_rotation(Regime::Steady)
        .map(|r| format!("; {}", said(r, "in steady pumping")))
        .unwrap_or_default();
    format!(
        "\nLinear validity over the box (limit ±{}°): the largest rotation bound {}{steady}.\n",
        f.validity_limit,
        said(
            f.largest_rotation(Regime::Rest)
                .expect("the rods are searched from rest"),
            "from rest"
        ),
    )
}

/// The steady-pumping section's sentence: the tip and the rods over the box.
pub fn steady_md(f: &StructureFindings) -> String {
    let rows: Vec<&Row> = f
        .rows
        .iter()
        .filter(|r| r.quantity.regime == Regime::Steady)
        .collect();
    let rods: Vec<String> = rows
        .iter()
        .filter(|r| r.quantity.name != "tip")
        .map(|r| format!("{:.3}", r.bound().0.abs().max(r.bound().1.abs())))
        .collect();
    let tip = f
        .row("tip", Regime::Steady)
        .expect("the tip in steady pumping")
        .bound();
    format!(
        "Over the structure box ({}; the section below): tip in [{:.4}, {:.4}] m, rods 2..{} at most {} deg — the largest found by search, not a proof.\n",
        describe_box(&f.structures),
        tip.0,
        tip.1,
        f.structures.sections() + 1,
        rods.join(", ")
    )
}

/// The summary line's part (with a leading space).
pub fn summary(f: &StructureFindings) -> String {
    let rest = f
        .row("tip", Regime::Rest)
        .expect("the tip from rest")
        .bound();
    let steady = f
        .row("tip", Regime::Steady)
        .map(|r| {
            format!(
                ", [{:.4}, {:.4}] m in steady pumping",
                r.bound().0,
                r.bound().1
            )
        })
        .unwrap_or_default();
    format!(
        " over the structure box ({}; {}; largest found by search, not a proof) tip in [{:.4}, {:.4}] m from rest{steady}, largest rotation bound {:.2}° from rest{}, structure check {} (upper bounds from rest attained through the FMU, {} samples with their own structures, {} outside);",
        describe_box(&f.structures),
        if crate::structure_box::is_shipped(&f.structures) { "typical, not measured" } else { "as set" },
        rest.0,
        rest.1,
        f.rest_rotation(),
        match f.largest_rotation(Regime::Steady) {
            Some((x, _)) => format!(" and {x:.2}° in steady pumping (of ±{}°)", f.validity_limit),
            None => String::new(),
        },
        if f.passed() { "PASS" } else { "FAIL" },
        f.containment.samples,
        f.containment.outside,
    )
}

/// The stroke rates to avoid over the box (the first mode on the first two harmonics), as
/// the resonance chart's advice says them.
pub fn bands_md(f: &StructureFindings) -> String {
    let first: Vec<&ResonanceBand> = f
        .bands
        .iter()
        .filter(|b| b.mode == 1 && b.harmonic <= 2)
        .collect();
    let said: Vec<String> = first
        .iter()
        .map(|b| {
            format!(
                "{:.1}–{:.1} strokes per minute (harmonic {}; nominal structure {:.1})",
                b.strokes_per_minute.0, b.strokes_per_minute.1, b.harmonic, b.nominal
            )
        })
        .collect();
    format!(
        "Over the structure box ({}) the first mode moves, and the rates to avoid at this pose are bands, not values: {}.",
        describe_box(&f.structures),
        said.join("; ")
    )
}

/// The report's section: the method, the table of every quantity, the attainment, the
/// samples, the bands of every mode and harmonic, the cost.
pub fn section_md(f: &StructureFindings) -> String {
    let mut s = format!(
        "The boom's own parameters are uncertain too (the paper's m^I, k^I, c^I beside its f^I): {}; {}. For each structure the bound over the load is exact, as above; over the box the bound of each quantity is the largest found by a search — {} — **the largest found by this search, not a proof**. Every value is reached by a named structure and its worst load: an inner bound of the true maximum. The line's density moves the line's mass and the load together (one concrete): at each structure the PipelineForce's density range is collapsed to that structure's density.\n\n",
        describe_box(&f.structures),
        provenance(&f.structures),
        method(&f.options),
    );
    if !f.structures.contains(&nominal_point(&f.structures)) {
        s.push_str("The nominal structure (every scale 1: the Boom's own stiffness and damping, on which the study's bound, modes and budget are computed) lies outside this box.\n\n");
    }
    s.push_str("| quantity | over the box: lower | upper | worst upper at | its first mode | evaluations (lower + upper) |\n|---|---|---|---|---|---|\n");
    for r in &f.rows {
        let regime = match r.quantity.regime {
            Regime::Rest => "from rest",
            Regime::Steady => "steady pumping",
        };
        let (lo, hi) = r.bound();
        s.push_str(&format!(
            "| {} {regime} ({}) | {lo:.4} | {hi:.4} | {} | {:.4} Hz, {:.2} % | {} + {} |\n",
            r.quantity.name,
            r.quantity.unit,
            structure_md(&f.structures, &r.upper.best),
            r.modes[1].0,
            100.0 * r.modes[1].1,
            r.lower.evaluations(),
            r.upper.evaluations()
        ));
    }
    s.push_str(&validity_md(f));
    s.push_str(&format!(
        "\nAttained: for the tip and every rod, the structure of the largest upper bound from rest, its bounds run through the FMUs and the admissible load history that reaches that upper bound, run through the Boom FMU of that structure (the lower bounds and steady pumping are not replayed): {}. Monte Carlo over the box: {} samples from rest, each its own structure (a Latin hypercube of the box) and its own load sample, {} points of every quantity outside the bounds over the box (largest reach {:.3} of the half-range).\n\n",
        f.attained
            .iter()
            .map(|a| format!(
                "{} {:.4} {} ({}, {:.1e})",
                a.quantity,
                a.bound,
                a.attained.unit,
                if a.passed() { "PASS" } else { "FAIL" },
                a.attained.relative_error
            ))
            .collect::<Vec<_>>()
            .join(", "),
        f.containment.samples,
        f.containment.outside,
        f.containment.largest_reach,
    ));
    s.push_str("Stroke rates at which a harmonic meets a mode somewhere in the box (each mode's frequency range over the box's vertices: exact over the stiffness scales, in which every natural frequency is monotone; where the line's density varies too, an estimate):\n\n| mode | harmonic | strokes per minute over the box | nominal structure |\n|---|---|---|---|\n");
    for b in &f.bands {
        s.push_str(&format!(
            "| {} | {} | {:.2}–{:.2} | {:.2} |\n",
            b.mode, b.harmonic, b.strokes_per_minute.0, b.strokes_per_minute.1, b.nominal
        ));
    }
    s.push_str(&format!(
        "\nCost: {} bounds runs from rest and {} steady states (wall time {:.2} s). `structure.csv` gives every quantity's worst structures.\n",
        f.evaluations.0, f.evaluations.1, f.seconds
    ));
    s
}
