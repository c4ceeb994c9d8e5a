//! The study's written results: CSV tables, the Table 8 comparison and the report text.

use crate::naming::BOOM;
use crate::study::{column, quantities, Checks, StudyRuns, Validity};
use crate::sweep::{SweepPoint, SweepSpec};
use crate::worst_case::WorstCases;
use boom_model::structure::Mode;
use cosim::output::csv;
use cosim::series::Series;
use cosim::settings::Setting;

/// The value of `component`'s parameter `name` among a study's parameters.
pub fn parameter_value<'a>(
    parameters: &'a [ParameterRow],
    component: &str,
    name: &str,
) -> Option<&'a str> {
    parameters
        .iter()
        .find(|r| r.setting.component == component && r.setting.variable == name)
        .map(|r| r.setting.value.as_str())
}

/// One parameter of a study: the value a component runs with and where it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterRow {
    /// The component, the parameter's study name and its value.
    pub setting: Setting,
    /// Where the value came from (the command line, a parameter set, the FMU's default …)
    /// and the parameter's description.
    pub source: String,
}

/// The paper's Table 8: (angular offset ±deg, boom end offset ±m) for rods 1..7.
pub const PAPER_TABLE8: [(f64, f64); 7] = [
    (0.0, 0.0),
    (0.07, 0.002),
    (2.07, 0.33),
    (1.72, 0.27),
    (1.62, 0.32),
    (1.01, 0.13),
    (0.12, 0.001),
];
/// The paper's total end displacement (±m), the sum of the rows' offsets.
pub const PAPER_TOTAL: f64 = 1.05;

/// `mc_envelope.csv`: per time, the min and max over the samples of every quantity.
pub fn envelope_csv(runs: &StudyRuns) -> String {
    let mut headers = Vec::new();
    for (q, _) in quantities(runs.sections) {
        headers.push(format!("{q}_min"));
        headers.push(format!("{q}_max"));
    }
    let first = &runs.samples[0];
    let cols: Vec<usize> = quantities(runs.sections)
        .iter()
        .map(|(q, _)| {
            first
                .headers
                .iter()
                .position(|h| h == &column(q, "sample"))
                .expect("sample columns")
        })
        .collect();
    let rows: Vec<(f64, Vec<f64>)> = first
        .times
        .iter()
        .enumerate()
        .map(|(k, t)| {
            let mut row = Vec::with_capacity(2 * cols.len());
            for &c in &cols {
                let (lo, hi) = runs
                    .samples
                    .iter()
                    .map(|s| s.rows[k][c])
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                        (a.min(x), b.max(x))
                    });
                row.push(lo);
                row.push(hi);
            }
            (*t, row)
        })
        .collect();
    csv(&headers, &rows)
}

/// One row of the Table 8 comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct Table8Row {
    /// Rod 1..7.
    pub rod: usize,
    /// Our angular offset envelope over the run (deg).
    pub angle: (f64, f64),
    /// Our largest angular half-width (deg).
    pub angle_half: f64,
    /// Our boom end offset envelope (m).
    pub offset: (f64, f64),
    /// Our largest offset half-width (m).
    pub offset_half: f64,
}

impl Table8Row {
    /// Our half-widths over the paper's (angle, offset); NaN where the paper gives 0.
    pub fn ratios(&self) -> (f64, f64) {
        let (pa, po) = PAPER_TABLE8[self.rod - 1];
        let ratio = |ours: f64, paper: f64| if paper > 0.0 { ours / paper } else { f64::NAN };
        (ratio(self.angle_half, pa), ratio(self.offset_half, po))
    }
}

/// Our Table 8 from the bounds run (with the checks' envelopes): one row per rod 1..N+1 of
/// the boom (the paper's boom: rods 1..7).
pub fn table8(checks: &Checks, bounds: &Series) -> Vec<Table8Row> {
    // the checks hold theta[1..N+1], offset[1..N+1], then the tip
    let rods = (checks.quantities.len() - 1) / 2;
    let half = |q: &str| -> f64 {
        let (lo, hi) = (
            bounds.col(&column(q, "lower")),
            bounds.col(&column(q, "upper")),
        );
        match (lo, hi) {
            (Ok(lo), Ok(hi)) => bounds
                .rows
                .iter()
                .map(|r| 0.5 * (r[hi] - r[lo]))
                .fold(0.0, f64::max),
            _ => f64::NAN,
        }
    };
    (1..=rods)
        .map(|rod| {
            let a = &checks.quantities[rod - 1];
            let o = &checks.quantities[rods + rod - 1];
            Table8Row {
                rod,
                angle: a.bound_range,
                angle_half: half(&a.name),
                offset: o.bound_range,
                offset_half: half(&o.name),
            }
        })
        .collect()
}

/// `table8.csv` (`beside_paper`: the paper's boom, with the paper's columns) or `rods.csv`
/// (another boom: the same rows without them).
pub fn table8_csv(rows: &[Table8Row], checks: &Checks, beside_paper: bool) -> String {
    let tip = checks.quantities.last().expect("tip");
    let sum: f64 = rows.iter().map(|r| r.offset_half).sum();
    if !beside_paper {
        let mut s = String::from(
            "rod,angle_lower_deg,angle_upper_deg,angle_half_width_deg,offset_lower_m,offset_upper_m,offset_half_width_m\n",
        );
        for r in rows {
            s.push_str(&format!(
                "{},{:?},{:?},{:?},{:?},{:?},{:?}\n",
                r.rod, r.angle.0, r.angle.1, r.angle_half, r.offset.0, r.offset.1, r.offset_half,
            ));
        }
        s.push_str(&format!("total_sum_of_offsets,,,,,,{sum:?}\n"));
        s.push_str(&format!(
            "tip_exact,,,,{:?},{:?},\n",
            tip.bound_range.0, tip.bound_range.1
        ));
        return s;
    }
    let mut s = String::from(
        "rod,angle_lower_deg,angle_upper_deg,angle_half_width_deg,paper_angle_half_width_deg,angle_ratio,offset_lower_m,offset_upper_m,offset_half_width_m,paper_offset_half_width_m,offset_ratio\n",
    );
    for r in rows {
        let (pa, po) = PAPER_TABLE8[r.rod - 1];
        let (ra, ro) = r.ratios();
        s.push_str(&format!(
            "{},{:?},{:?},{:?},{pa:?},{ra:?},{:?},{:?},{:?},{po:?},{ro:?}\n",
            r.rod, r.angle.0, r.angle.1, r.angle_half, r.offset.0, r.offset.1, r.offset_half,
        ));
    }
    s.push_str(&format!(
        "total_sum_of_offsets,,,,,,,,{sum:?},{PAPER_TOTAL:?},{:?}\n",
        sum / PAPER_TOTAL
    ));
    s.push_str(&format!(
        "tip_exact,,,,,,{:?},{:?},,,\n",
        tip.bound_range.0, tip.bound_range.1
    ));
    s
}

/// `table8.md` (`beside_paper`: the paper's boom, with the paper's columns and ratios) or
/// `rods.md` (another boom: our columns alone).
pub fn table8_md(rows: &[Table8Row], checks: &Checks, beside_paper: bool) -> String {
    let mut s = String::from(if beside_paper {
        "| rod | our angular offset (deg) | ± (deg) | paper ± (deg) | ratio ours / paper | our end offset (m) | ± (m) | paper ± (m) | ratio ours / paper |\n|---|---|---|---|---|---|---|---|---|\n"
    } else {
        "| rod | angular offset (deg) | ± (deg) | end offset (m) | ± (m) |\n|---|---|---|---|---|\n"
    });
    let shown = |x: f64| {
        if x.is_finite() {
            format!("{x:.2}")
        } else {
            "—".to_string()
        }
    };
    for r in rows {
        let angle = format!("[{:.4}, {:.4}] | {:.4}", r.angle.0, r.angle.1, r.angle_half);
        let offset = format!(
            "[{:.4}, {:.4}] | {:.4}",
            r.offset.0, r.offset.1, r.offset_half
        );
        if beside_paper {
            let (pa, po) = PAPER_TABLE8[r.rod - 1];
            let (ra, ro) = r.ratios();
            s.push_str(&format!(
                "| {} | {angle} | {pa} | {} | {offset} | {po} | {} |\n",
                r.rod,
                shown(ra),
                shown(ro)
            ));
        } else {
            s.push_str(&format!("| {} | {angle} | {offset} |\n", r.rod));
        }
    }
    let sum: f64 = rows.iter().map(|r| r.offset_half).sum();
    let tip = checks.quantities.last().expect("tip");
    let paper = if beside_paper {
        format!("the paper's way; paper ±{PAPER_TOTAL} m")
    } else {
        "the paper's way".to_string()
    };
    s.push_str(&format!(
        "\nTotal end displacement: sum of the rows' offset half-widths ±{sum:.4} m ({paper}); exact bound of the tip's vertical displacement over the run [{:.4}, {:.4}] m.\n",
        tip.bound_range.0, tip.bound_range.1
    ));
    s
}

/// Why the boom of `params` is not the paper's, or None when it is: the first of its rod
/// masses m[2..7], lengths l[2..7] and working pose pose[1..7] that differs from the
/// paper's (Tables 1–2, the shipped Boom's start values). The paper's Table 8 is that boom's
/// in that pose, and is compared with no other (stiffness and damping may differ: the
/// paper's literal reading, a structure study).
pub fn not_the_papers_boom(params: &boom_model::params::BoomParams) -> Option<String> {
    let paper = boom_model::params::BoomParams::from_parameters(&model_params::Starts(
        boom_model::starts::STARTS,
    ))
    .expect("the shipped start values are a boom");
    if params.sections() != paper.sections() {
        return Some(format!(
            "it has {} sections, the paper's {}",
            params.sections(),
            paper.sections()
        ));
    }
    // a value as the FMU's parameter says it: in its unit, the pose in degrees
    let shown = |name: &str, x: f64| match name {
        "m" => format!("{x} kg"),
        "l" => format!("{x} m"),
        _ => format!("{:.4} deg", x.to_degrees()),
    };
    let fields = [
        ("m", &params.mass, &paper.mass),
        ("l", &params.length, &paper.length),
        ("pose", &params.pose, &paper.pose),
    ];
    for (name, ours, theirs) in fields {
        // m[1] and l[1] are the turret's, not compared; pose[1] is the slew
        let first = if name == "pose" { 0 } else { 1 };
        for k in first..ours.len() {
            if ours[k].to_bits() != theirs[k].to_bits() {
                return Some(format!(
                    "its {name}[{}] = {}, the paper's {}",
                    k + 1,
                    shown(name, ours[k]),
                    shown(name, theirs[k])
                ));
            }
        }
    }
    None
}

/// The checks as a Markdown table, with pass/fail.
pub fn checks_md(c: &Checks) -> String {
    let mut s = format!(
        "Containment tolerance: {:e} of the largest half-width of each quantity. Largest sample norm uᵀP⁻¹u: {:.6} ({}).\n\n",
        c.tolerance,
        c.max_sample_norm,
        if c.max_sample_norm <= 1.0 + 1e-9 { "pass: ≤ 1" } else { "FAIL: > 1" }
    );
    s.push_str("| quantity | points outside | worst excess | coverage | lower ≤ mid ≤ upper | result |\n|---|---|---|---|---|---|\n");
    for q in &c.quantities {
        let ok = q.outside == 0 && q.disordered == 0;
        s.push_str(&format!(
            "| {} ({}) | {} | {:.3e} | {:.3} | {} | {} |\n",
            q.name,
            q.unit,
            q.outside,
            q.worst_excess,
            q.coverage,
            if q.disordered == 0 {
                "yes".to_string()
            } else {
                format!("{} points fail", q.disordered)
            },
            if ok { "pass" } else { "FAIL" }
        ));
    }
    s
}

/// Everything `boomsim study` was asked to do: the command line (clap) merged over a
/// `study.toml` (serde) with the same keys.
#[derive(Debug, Clone, Default, serde::Deserialize, clap::Args)]
#[serde(deny_unknown_fields)]
pub struct StudyConfig {
    /// The system (default: the shipped boom-pumping.ssp beside the executable).
    pub system: Option<std::path::PathBuf>,
    /// A boom file (docs/boom-file.md): the study of that truck's packaged system instead
    /// of SYSTEM.
    #[arg(long)]
    pub boom: Option<std::path::PathBuf>,
    /// Monte Carlo samples (default 200).
    #[arg(long)]
    pub samples: Option<usize>,
    /// Seed of sample 0 (sample s uses seed + s; default 1; 0 is the zero realisation).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Stop time (s; default 30).
    #[arg(long)]
    pub stop_time: Option<f64>,
    /// Communication step (s; default the system's, else 0.01).
    #[arg(long)]
    pub step: Option<f64>,
    /// Monte Carlo threads (default: all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Parameter setting component.variable=value (repeatable).
    #[arg(long = "param")]
    #[serde(default)]
    pub params: Vec<String>,
    /// A parameter set: the name of one the system ships (e.g. paper-literal) or a .ssv
    /// file with component.variable names (repeatable, applied in order; --param wins).
    #[arg(long = "param-set")]
    #[serde(default)]
    pub param_sets: Vec<String>,
    /// Scale interval component.variable=lo..hi (repeatable; arrays scale every element).
    #[arg(long = "param-interval")]
    #[serde(default)]
    pub param_intervals: Vec<String>,
    /// Latin-hypercube points beside the box vertices (default 4).
    #[arg(long)]
    pub lhs: Option<usize>,
    /// Keep every sample's CSV in DIR/samples/.
    #[arg(long)]
    #[serde(default)]
    pub keep_samples: bool,
    /// Also write report.pdf (report.html printed by headless Chromium; without it the
    /// rest is written and the study fails saying what to install).
    #[arg(long)]
    #[serde(default)]
    pub pdf: bool,
    /// Share the warm-up up to this time (s) between the samples (FMU states).
    #[arg(long)]
    pub branch_at: Option<f64>,
    /// A one-parameter sweep of bounds runs component.variable=A..B:N, e.g.
    /// pf.stroke_period=1.5..8:40 (the stroke-rate resonance chart): sweep.csv and a figure
    /// (given twice, the last one counts).
    #[arg(long, overrides_with = "sweep")]
    pub sweep: Option<String>,
    /// A force table (`boomsim dem pipe`'s force_table.csv) for the PipelineForce FMU: binds
    /// pf.force_table and the `# key = value` parameters of its comment lines (corr_time
    /// for both components, table_periodic); explicit --param settings win.
    #[arg(long)]
    pub force_table: Option<std::path::PathBuf>,
    /// The PipelineForce ranges that vary from stroke to stroke for the per-stroke bound,
    /// comma-separated: changeover_time,flow_stall (the default) and optionally density; the
    /// others are fixed for the run anywhere in their ranges; `none` for no per-stroke bound.
    #[arg(long, value_name = "NAMES")]
    pub per_stroke: Option<String>,
}

impl StudyConfig {
    /// Reads a `study.toml`; unknown keys are errors naming them.
    pub fn load(path: &std::path::Path) -> crate::error::Result<StudyConfig> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| crate::error::file_error(path, format!("cannot read: {e}")))?;
        StudyConfig::parse(&text, path)
    }

    /// Parses `study.toml` text; errors name `path`.
    pub fn parse(text: &str, path: &std::path::Path) -> crate::error::Result<StudyConfig> {
        toml::from_str(text)
            .map_err(|e| crate::error::file_error(path, e.to_string().replace('\n', " ")))
    }

    /// Fills unset fields from `other` (the file), keeping this one's (the command line).
    pub fn over(self, other: StudyConfig) -> StudyConfig {
        StudyConfig {
            // a system or a boom on the command line replaces either of the file's
            system: if self.boom.is_some() {
                self.system.clone()
            } else {
                self.system.clone().or(other.system)
            },
            boom: if self.system.is_some() {
                self.boom
            } else {
                self.boom.or(other.boom)
            },
            samples: self.samples.or(other.samples),
            seed: self.seed.or(other.seed),
            stop_time: self.stop_time.or(other.stop_time),
            step: self.step.or(other.step),
            jobs: self.jobs.or(other.jobs),
            params: if self.params.is_empty() {
                other.params
            } else {
                self.params
            },
            param_sets: if self.param_sets.is_empty() {
                other.param_sets
            } else {
                self.param_sets
            },
            param_intervals: if self.param_intervals.is_empty() {
                other.param_intervals
            } else {
                self.param_intervals
            },
            lhs: self.lhs.or(other.lhs),
            keep_samples: self.keep_samples || other.keep_samples,
            pdf: self.pdf || other.pdf,
            branch_at: self.branch_at.or(other.branch_at),
            force_table: self.force_table.or(other.force_table),
            sweep: self.sweep.or(other.sweep),
            per_stroke: self.per_stroke.or(other.per_stroke),
        }
    }
}

/// The ellipsoid's tip bounds beside the per-stroke bound: the study's and its physical
/// ranges alone (the budget's rows).
fn ellipsoid(findings: &Findings) -> crate::per_stroke::report::Ellipsoid {
    let of = |row: Option<&crate::budget::Row>| {
        row.map_or(((f64::NAN, f64::NAN), None), |r| {
            (r.from_rest.tip, r.steady.as_ref().map(|st| st.tip_bound))
        })
    };
    crate::per_stroke::report::Ellipsoid {
        with_allowance: of(findings.budget.rows.first()),
        physical: of(findings.budget.row("physical")),
    }
}

/// The two bounds of the tip compared (from rest and in steady pumping).
fn per_stroke_comparison(findings: &Findings, p: &PerStrokeFindings) -> String {
    let e = ellipsoid(findings);
    let tip = &p.bound.quantities[0];
    let extent = |lo: f64, hi: f64| lo.abs().max(hi.abs());
    crate::per_stroke::report::comparison(
        (
            extent(tip.rest[0].value, tip.rest[1].value),
            extent(tip.steady[0].value, tip.steady[1].value),
        ),
        (extent(e.physical.0 .0, e.physical.0 .1), e.physical.1),
        (
            extent(e.with_allowance.0 .0, e.with_allowance.0 .1),
            e.with_allowance.1,
        ),
    )
}

/// The Result section's lines on the per-stroke bound: what each bound is over.
fn per_stroke_result_md(findings: &Findings) -> String {
    match &findings.per_stroke {
        Ok(p) => {
            let tip = &p.bound.quantities[0];
            format!(
                "- Per-stroke bound attained: **{}** — over {} (no allowance): tip in [{:.4}, {:.4}] m from rest, [{:.4}, {:.4}] m in steady pumping; the pump histories that reach its upper bounds, run through the FMUs, meet them to {:.1e} of the half-width (the section below).\n- What each bound is over: the bound above is over the paper's interval process (every force history F_mid + F_rad·u, u in the ellipsoid of the correlation time and `corr_cross`, the radius at least the allowance); the per-stroke bound over the pump's own histories with every stroke's parameters anywhere in their ranges. Neither set contains the other; the larger bound covers both: {}\n",
                p.verdict(),
                crate::per_stroke::report::set_of_histories(&p.setup),
                tip.rest[0].value,
                tip.rest[1].value,
                tip.steady[0].value,
                tip.steady[1].value,
                p.largest_error(),
                union_md(findings, p),
            )
        }
        Err(why) => format!("- Per-stroke bound: none ({why}).\n"),
    }
}

/// The larger of the two bounds of the tip, from rest and in steady pumping: the bound over
/// the union of their sets.
fn union_md(findings: &Findings, p: &PerStrokeFindings) -> String {
    let e = ellipsoid(findings);
    let tip = &p.bound.quantities[0];
    let extent = |lo: f64, hi: f64| lo.abs().max(hi.abs());
    let rest = extent(tip.rest[0].value, tip.rest[1].value)
        .max(extent(e.with_allowance.0 .0, e.with_allowance.0 .1));
    match e.with_allowance.1 {
        Some(steady) => format!(
            "|tip| ≤ {:.4} m from rest, ≤ {:.4} m in steady pumping.",
            rest,
            steady.max(extent(tip.steady[0].value, tip.steady[1].value))
        ),
        None => format!("|tip| ≤ {rest:.4} m from rest."),
    }
}

/// Largest accepted |response − bound| / half-width of an attained worst case.
pub const ATTAINED_TOLERANCE: f64 = 1e-6;

/// Target of the nonlinear check: the nonlinear chain within this fraction of the tip's
/// half-width of the linear response.
pub const NONLINEAR_TARGET: f64 = 0.05;

/// What the study found beyond containment: the boom at the pose, the validity, the
/// attained worst cases, the nonlinear check and the optional sweep.
#[derive(Debug, Clone)]
pub struct Findings {
    /// The damped modes at the pose (the Boom FMU's calculated parameters), one per
    /// section.
    pub modes: Vec<Mode>,
    /// Smallest eigenvalue of K + K_g (N·m/rad).
    pub stiffness_min: f64,
    /// Self-weight (section rotations, joint rotations in rad; moments about the joints in
    /// N·m), one per section each, for information.
    pub self_weight: [Vec<f64>; 3],
    /// The linear model's validity over the bounds run.
    pub validity: Validity,
    /// The attained worst cases and the nonlinear check.
    pub worst: WorstCases,
    /// Wall time of the worst cases and the nonlinear check (s).
    pub worst_seconds: f64,
    /// The sweep, its points and its wall time (s).
    pub sweep: Option<(SweepSpec, Vec<SweepPoint>, f64)>,
    /// Steady pumping at the pose (the envelope's periodic steady state), if the load is
    /// periodic (not with a force table).
    pub steady: Option<crate::envelope::evaluate::PointResult>,
    /// What the bound rests on: each source alone, and the damping halved and doubled.
    pub budget: crate::budget::Budget,
    /// The box's own fixed-parameter loads against the bound (None with a force table).
    pub box_check: Option<crate::box_check::BoxCheck>,
    /// The per-stroke bound with its setup and its attained replays, or why there is none.
    pub per_stroke: std::result::Result<PerStrokeFindings, String>,
    /// The bound over the structure box (None: the structure known, every range a point).
    pub structure: Option<crate::structure_study::StructureFindings>,
}

/// The per-stroke bound of a study.
#[derive(Debug, Clone)]
pub struct PerStrokeFindings {
    /// What it was computed for.
    pub setup: crate::per_stroke::Setup,
    /// The bound.
    pub bound: crate::per_stroke::PerStroke,
    /// Its attained histories through the FMUs.
    pub replays: Vec<crate::per_stroke::attained::Replayed>,
    /// The from-rest force tables (file stem, text) and the steady strokes (stem, text).
    pub files: Vec<(String, String)>,
    /// Wall time of the replays (s).
    pub replay_seconds: f64,
}

impl PerStrokeFindings {
    /// The largest |FMU response − bound| / half-width of the replays.
    pub fn largest_error(&self) -> f64 {
        self.replays
            .iter()
            .map(|r| r.relative_error)
            .fold(0.0, f64::max)
    }

    /// PASS or FAIL: every replay meets its bound.
    pub fn verdict(&self) -> &'static str {
        if crate::per_stroke::report::attained(&self.replays) {
            "PASS"
        } else {
            "FAIL"
        }
    }
}

impl Findings {
    /// Every attained worst case meets its bound to [`ATTAINED_TOLERANCE`] with norm ≤ 1.
    pub fn attained(&self) -> bool {
        self.worst.worst_error() <= ATTAINED_TOLERANCE && self.worst.largest_norm() <= 1.0 + 1e-9
    }

    /// The per-stroke bound's replays meet it (true when there is no per-stroke bound).
    pub fn per_stroke_attained(&self) -> bool {
        self.per_stroke
            .as_ref()
            .map_or(true, |p| crate::per_stroke::report::attained(&p.replays))
    }
}

/// The boom at the pose: modes, the stiffness eigenvalue, the self-weight.
pub fn boom_md(f: &Findings) -> String {
    let mut s = String::from("| mode | frequency (Hz) | damping ratio |\n|---|---|---|\n");
    for (i, m) in f.modes.iter().enumerate() {
        s.push_str(&format!(
            "| {} | {:.4} | {:.4} ({:.2} %) |\n",
            i + 1,
            m.frequency,
            m.damping,
            100.0 * m.damping
        ));
    }
    let [theta, joint, moment] = &f.self_weight;
    s.push_str(&format!(
        "\nSmallest eigenvalue of K + K_g: {:.4e} N·m/rad ({}). Self-weight, for information (the loaded pose absorbs it: the cylinders hold the static load, the FMU computes the vibration about it): gravity moment about joints 2–{} {} kN·m; joint rotation M/k {} deg; section rotations {} deg.\n",
        f.stiffness_min,
        if f.stiffness_min > 0.0 { "positive: the boom holds the pose" } else { "NOT positive: the boom cannot hold the pose" },
        moment.len() + 1,
        moment.iter().map(|m| format!("{:.1}", m / 1e3)).collect::<Vec<_>>().join(", "),
        joint.iter().map(|x| format!("{:.3}", x.to_degrees())).collect::<Vec<_>>().join(", "),
        theta.iter().map(|x| format!("{:.3}", x.to_degrees())).collect::<Vec<_>>().join(", "),
    ));
    s
}

/// The attained worst cases as Markdown.
pub fn worst_case_md(f: &Findings) -> String {
    let w = &f.worst;
    let mut s = format!(
        "For each quantity, at the communication point where its half-width is largest, the admissible force history u* = P s / sqrt(sᵀ P s) (s: the sensitivity of the quantity to the unit process, from the Boom's own discrete map and the bounds run's inputs) is written as a PipelineForce force table `worst_case/<quantity>.csv` (F = F_mid + F_rad u*), run through the same Boom FMU (alone, its inputs replayed from the bounds run, the table as `F_sample`) and held against the bound. Bound attained: **{}** (largest |response − bound| / half-width {:.2e}, tolerance {ATTAINED_TOLERANCE:e}; largest norm u*ᵀP⁻¹u* {:.12}).\n\n| quantity | at t (s) | upper bound | FMU response | half-width | constructed half-width | relative error | norm | table |\n|---|---|---|---|---|---|---|---|---|\n",
        if f.attained() { "PASS" } else { "FAIL" },
        w.worst_error(),
        w.largest_norm()
    );
    for a in &w.attained {
        s.push_str(&format!(
            "| {} ({}) | {:.2} | {:.6} | {:.6} | {:.6} | {:.6} | {:.2e} | {:.12} | `worst_case/{}.csv` |\n",
            a.quantity, a.unit, a.time, a.upper, a.response, a.half_width, a.constructed_half_width, a.relative_error, a.norm, a.file
        ));
    }
    s
}

/// Linear validity and the nonlinear check as Markdown.
pub fn validity_md(f: &Findings) -> String {
    let v = &f.validity;
    let mut s = format!(
        "Linear validity: **{}** — the largest rotation bound of rods 2–{} over the run is {:.4}° (rod {}), validity_limit ±{}°{}.\n\n",
        if v.passed() { "PASS" } else { "FAIL" },
        f.modes.len() + 1,
        v.largest.0,
        v.largest.1,
        v.limit,
        match v.first_exceeded {
            Some((t, rod, x)) => format!("; first left at t = {t} s by rod {rod} ({x:.4}°): the results past that time are those of the linear model, not of the boom"),
            None => String::new(),
        }
    );
    match &f.worst.nonlinear {
        Ok(n) => {
            let ratio = n.tip_difference / n.tip_half_width;
            s.push_str(&format!(
                "Nonlinear check: the nonlinear chain (large rotations, gravity, joint springs preloaded to hold the pose, forces turning with the sections; Runge–Kutta 4) driven by the tip's worst-case history differs from the Boom FMU's linear response by at most {:.4} m at the tip over the run, {:.2} % of the tip's half-width {:.4} m ({}; target < {:.0} %). The nonlinearity alone (the same integrator on the linearised equations) is {:.4} m; the rest is the difference of the two integrators (Newmark-β with held inputs against Runge–Kutta).\n\n| rod | largest \\|θ_nonlinear − θ_FMU\\| (deg) | rod half-width (deg) | ratio |\n|---|---|---|---|\n",
                n.tip_difference,
                100.0 * ratio,
                n.tip_half_width,
                if ratio < NONLINEAR_TARGET { "within the target: the linear model is valid at these amplitudes" } else { "ABOVE the target: the linearisation is not accurate at these amplitudes" },
                100.0 * NONLINEAR_TARGET,
                n.tip_nonlinearity
            ));
            for i in 0..n.rod_difference.len() {
                s.push_str(&format!(
                    "| {} | {:.5} | {:.5} | {:.3} |\n",
                    i + 2,
                    n.rod_difference[i],
                    n.rod_half_width[i],
                    n.rod_difference[i] / n.rod_half_width[i]
                ));
            }
        }
        Err(why) => s.push_str(&format!("Nonlinear check: not applicable — {why}.\n")),
    }
    s
}

/// The sweep as Markdown (a summary; the points are in `sweep.csv`).
pub fn sweep_md(f: &Findings) -> String {
    let Some((sweep, points, seconds)) = &f.sweep else {
        return String::new();
    };
    let Some(first) = points.first() else {
        return format!(
            "{}.{} swept over {} values: none of them has a steady state at the default pose (each refused: the envelope's `sweep.csv` rows say why).\n",
            sweep.component, sweep.variable, sweep.count
        );
    };
    let peak = points
        .iter()
        .fold(first, |a, p| if p.tip_bound > a.tip_bound { p } else { a });
    let f1 = f.modes[0].frequency;
    let mut s = format!(
        "{}.{} swept over {} values from {} to {}{} in steady pumping at the default pose (the periodic steady state of each value, computed as `boomsim envelope --sweep` does; {:.2} s in all, {:.4} s per value). Largest tip bound {:.4} m at {}.{} = {:.4} ({}); tip half-width there {:.4} m (the physical sources alone, without radius_floor: {:.4} m, tip bound {:.4} m), midpoint amplitude {:.4} m. The chart draws the physical-only bound beside the total.{} `sweep.csv`, `sweep.svg`, `sweep.png`.\n",
        sweep.component,
        sweep.variable,
        sweep.count,
        sweep.from,
        sweep.to,
        match points.len() - sweep.count {
            0 => String::new(),
            extra => format!(" and {extra} values near the resonances"),
        },
        seconds,
        seconds / points.len() as f64,
        peak.tip_bound,
        sweep.component,
        sweep.variable,
        peak.value,
        if sweep.is_stroke_period() { format!("{:.1} strokes per minute", 60.0 / peak.value) } else { "—".to_string() },
        peak.tip_half_width,
        peak.physical_tip_half_width,
        peak.physical_tip_bound,
        peak.tip_mid_amplitude,
        crate::sweep::spacing_note(sweep, f.modes[0].frequency, f.modes[0].damping)
    );
    if let Some(worst) = points
        .iter()
        .filter(|p| p.box_tip_bound.is_finite())
        .max_by(|a, b| a.box_tip_bound.total_cmp(&b.box_tip_bound))
    {
        s.push_str(&format!(
            "\nOver the structure box (the brown curve: at each value the largest found by the study's search over the box, not a proof; the box in its section above) the largest tip bound is {:.4} m, at {}.{} = {:.4}{}. {}\n",
            worst.box_tip_bound,
            sweep.component,
            sweep.variable,
            worst.value,
            if sweep.is_stroke_period() { format!(" ({:.1} strokes per minute)", 60.0 / worst.value) } else { String::new() },
            match points.iter().filter(|p| p.box_max_rotation > f.validity.limit).count() {
                0 => "Every rotation bound over the box stays within the validity limit.".to_string(),
                n => format!("At {n} of the values a rotation bound over the box leaves the validity limit (±{}°): there the linear model is outside its range for some boom of the box, and the brown curve is not that boom's.", f.validity.limit),
            }
        ));
    }
    let invalid: Vec<&crate::sweep::SweepPoint> = points.iter().filter(|p| !p.valid).collect();
    if let (Some(first), Some(last)) = (
        invalid.iter().map(|p| p.value).reduce(f64::min),
        invalid.iter().map(|p| p.value).reduce(f64::max),
    ) {
        s.push_str(&format!(
            "\nAt {} of the values the rotation bound leaves the validity limit ({}.{} from {first:.4} to {last:.4}): the linear model is outside its range there, and its figures are not the boom's.\n",
            invalid.len(),
            sweep.component,
            sweep.variable,
        ));
    }
    if sweep.is_stroke_period() {
        s.push_str(&format!(
            "\nThe boom's first mode, {f1:.4} Hz, is excited when the stroke rate matches it: {:.1} strokes per minute (stroke period {:.2} s), and at {:.1} strokes per minute, where the stroke's second harmonic meets it. {}\n",
            60.0 * f1,
            1.0 / f1,
            30.0 * f1,
            match &f.structure {
                Some(st) => format!(
                    "{} An operator should not pump in these bands at this pose.",
                    crate::structure_study::bands_md(st)
                ),
                None => "An operator should not pump near these rates at this pose.".into(),
            }
        ));
    }
    s
}

/// Why the paper's Table 8 rows 2 and 7 cannot be matched (physics.md §4): the report's
/// paragraph, kept as text in `orchestrator/text/`.
pub const TABLE8_ROWS_2_AND_7: &str =
    include_str!("../text/table8_rows_2_and_7.md").trim_ascii_end();

/// ", text", or nothing for an empty text.
pub fn with_comma(text: String) -> String {
    if text.is_empty() {
        text
    } else {
        format!(", {text}")
    }
}

/// The checks of a study that failed, in the order the Result section gives them (empty:
/// all passed); a failed one fails the study. The box check, a sampled check, is not one
/// of them.
pub fn failed_checks(checks: &Checks, findings: &Findings) -> Vec<&'static str> {
    let mut failed = Vec::new();
    if !checks.passed() {
        failed.push("containment");
    }
    if !findings.attained() {
        failed.push("bound attained");
    }
    if !findings.validity.passed() {
        failed.push("linear validity");
    }
    if !findings.per_stroke_attained() {
        failed.push("per-stroke bound attained");
    }
    if findings.structure.as_ref().is_some_and(|s| !s.passed()) {
        failed.push("structure box");
    }
    failed
}

/// The report's first line after its title and the written-by line: PASS and the checks
/// made, or FAIL and the checks that failed; the box check's FAIL beside it, said not to
/// decide the verdict.
fn verdict_md(failed: &[&str], findings: &Findings) -> String {
    let box_failed = findings.box_check.as_ref().is_some_and(|b| !b.passed());
    let box_note = if box_failed {
        " The box check, a sampled check that does not decide the verdict, fails too (its section below)."
    } else {
        ""
    };
    if failed.is_empty() {
        let mut made = vec!["containment", "bound attained", "linear validity"];
        if findings.per_stroke.is_ok() {
            made.push("per-stroke bound attained");
        }
        if findings.structure.is_some() {
            made.push("structure box");
        }
        format!(
            "Verdict: **PASS** — every check passed ({}).{box_note}\n\n",
            made.join(", ")
        )
    } else {
        format!(
            "Verdict: **FAIL** — failed: {}. Where a check fails, the numbers it checks are not to be relied on (the sections below).{box_note}\n\n",
            failed.join(", ")
        )
    }
}

/// The Boom's section lengths l[2], l[3], … (m) among a study's parameters.
fn section_lengths(parameters: &[ParameterRow]) -> Vec<f64> {
    (2..)
        .map_while(|j| {
            let name = format!("l[{j}]");
            parameter_value(parameters, BOOM, &name).and_then(|v| v.trim().parse::<f64>().ok())
        })
        .collect()
}

/// The run's length (s).
fn stop_time(runs: &StudyRuns) -> f64 {
    runs.bounds.times.last().copied().unwrap_or(0.0)
        - runs.bounds.times.first().copied().unwrap_or(0.0)
}

/// The force process's assumptions in the Result section: the tip's half-width with the
/// bends' loads one process (corr_cross = 1) and with the correlation time halved and doubled.
pub fn process_md(b: &crate::budget::Budget) -> String {
    let hw = |id: &str| {
        b.row(id).map(|r| {
            let steady = r
                .steady
                .as_ref()
                .map(|st| format!(", ±{:.4} m in steady pumping", st.tip_half_width))
                .unwrap_or_default();
            format!("±{:.4} m from rest{steady}", r.from_rest.tip_half_width)
        })
    };
    let (Some(cross), Some(short), Some(long)) =
        (hw("corr_cross=1"), hw("corr_time:0.5"), hw("corr_time:2"))
    else {
        return String::new();
    };
    let loads = crate::naming::count_word(
        b.rows
            .first()
            .map_or(0, |r| r.from_rest.rod_half_width.len()),
    );
    format!(
        "- The force process's correlations are assumptions, not derived: `corr_time` ℓ (how fast the force may change within its range) and `corr_cross` (between the {loads} loads). The tip's half-width with the {loads} loads one process (corr_cross = 1, as the section balance makes the physical loads: each is l_j ρ q̄ s_q'(t)) is {cross}; with ℓ halved {short}, doubled {long}.\n"
    )
}

/// The damping line of the Result section: the tip bound with the boom's damping halved
/// and doubled.
pub fn damping_md(b: &crate::budget::Budget) -> String {
    let case = |id: &str| b.row(id);
    let (Some(all), Some(half), Some(double)) =
        (case("everything"), case("damping:0.5"), case("damping:2"))
    else {
        return String::new();
    };
    let steady = |r: &crate::budget::Row| {
        r.steady
            .as_ref()
            .map(|st| format!("±{:.4} m in steady pumping, ", st.tip_bound))
            .unwrap_or_default()
    };
    let line = |r: &crate::budget::Row| {
        format!(
            "ζ₁ = {:.3} %: {}[{:.4}, {:.4}] m from rest",
            100.0 * r.zeta1,
            steady(r),
            r.from_rest.tip.0,
            r.from_rest.tip.1
        )
    };
    format!(
        "- Damping: the first mode's damping ratio {:.3} % follows from the Boom's damping (`damping_model`; by default Table 3's joint dampers as printed, not measured on a boom) and sets the bound near resonance. Tip bound with the boom's damping halved ({}) and doubled ({}).\n",
        100.0 * all.zeta1,
        line(half),
        line(double)
    )
}

/// The report text: its header, the result, the sections on the boom, the worst case, the
/// steady state and the further bounds and checks, the timings and the case.
#[allow(clippy::too_many_arguments)]
pub fn report_md(
    command: &str,
    config: &StudyConfig,
    parameters: &[ParameterRow],
    runs: &StudyRuns,
    checks: &Checks,
    table: (&[Table8Row], Option<&str>),
    findings: &Findings,
    one_run_seconds: f64,
    intervals: Option<&str>,
) -> String {
    [
        header_md(command, parameters, checks, findings),
        result_md(runs, checks, findings),
        boom_and_table8_md(config, runs, checks, table, findings),
        worst_case_section_md(runs, findings),
        steady_section_md(runs, findings),
        further_sections_md(runs, checks, findings, intervals),
        timings_md(runs, findings, one_run_seconds),
        case_md(config, parameters, runs),
    ]
    .concat()
}

/// The title, the written-by line, the verdict and the command that reproduces the study.
fn header_md(
    command: &str,
    parameters: &[ParameterRow],
    checks: &Checks,
    findings: &Findings,
) -> String {
    let mut s = String::new();
    s.push_str("# Boom swing bounds — study report\n\n");
    s.push_str(&crate::provenance::written_line(
        &crate::provenance::boom_subject(&section_lengths(parameters)),
    ));
    s.push_str("\n\n");
    s.push_str(&verdict_md(&failed_checks(checks, findings), findings));
    s.push_str(&format!("Reproduce: `{command}`\n\n"));
    s
}

/// The Result section: the checks' verdicts, the bound and the uncertainty budget of the tip.
fn result_md(runs: &StudyRuns, checks: &Checks, findings: &Findings) -> String {
    let mut s = String::new();
    s.push_str("## Result\n\n");
    let pass = |ok: bool| if ok { "PASS" } else { "FAIL" };
    let tip = checks.quantities.last().expect("tip");
    s.push_str(&format!(
        "- Containment: **{}** — {} Monte Carlo samples, every joint angle, end offset and the tip at every communication point inside the bounds ({}).\n- Bound attained: **{}** — for the tip and every rod an admissible force history reaches the upper bound (largest relative error {:.1e}).\n- Linear validity: **{}** — largest rotation bound {:.3}° against ±{}°.\n- First mode {:.4} Hz, damping ratio {:.2} %; tip vertical displacement bounded in [{:.4}, {:.4}] m over {} s from rest (half-width ±{:.4} m{}){}.\n{}",
        pass(checks.passed()),
        runs.samples.len(),
        if checks.passed() { "0 points outside".to_string() } else { format!("{} points outside", checks.quantities.iter().map(|q| q.outside).sum::<usize>()) },
        pass(findings.attained()),
        findings.worst.worst_error(),
        pass(findings.validity.passed()),
        findings.validity.largest.0,
        findings.validity.limit,
        findings.modes[0].frequency,
        100.0 * findings.modes[0].damping,
        tip.bound_range.0,
        tip.bound_range.1,
        stop_time(runs),
        findings.budget.rows[0].from_rest.tip_half_width,
        with_comma(crate::budget::of_which(&findings.budget, false)),
        match &findings.steady {
            Some(st) => format!(
                "; in steady pumping ±{:.4} m (half-width ±{:.4} m{})",
                st.tip_bound,
                st.tip_half_width,
                with_comma(crate::budget::of_which(&findings.budget, true))
            ),
            None => String::new(),
        },
        damping_md(&findings.budget),
    ));
    s.push_str(&per_stroke_result_md(findings));
    if let Some(st) = &findings.structure {
        s.push_str(&crate::structure_study::result_md(
            st,
            tip.bound_range,
            findings.steady.as_ref().map(|p| p.tip_bound),
        ));
    }
    s.push_str(&process_md(&findings.budget));
    if let Some(b) = &findings.box_check {
        s.push_str(&format!(
            "- Box check: **{}** — {} of the PipelineForce's own {} fixed-parameter loads leave the bound from rest, {} in steady pumping; they reach at most {:.3} of the half-width from rest and {:.3} in steady pumping (the section below: the bound is exact for the interval process, not for these loads).\n",
            if b.passed() { "PASS" } else { "FAIL" },
            b.rest.outside,
            b.points.len(),
            b.steady.outside,
            b.rest.worst.coverage,
            b.steady.worst.coverage,
        ));
    }
    s.push_str("\n### What the bound rests on: the uncertainty budget\n\n");
    s.push_str(&crate::budget::tip_md(&findings.budget, stop_time(runs)));
    if let Some(st) = &findings.structure {
        s.push_str(&crate::structure_study::alone_md(st));
        s.push('\n');
    }
    if let Ok(p) = &findings.per_stroke {
        s.push_str(&format!(
            "Beside the rows, the per-stroke bound (the section below; the physical ranges of the changeover time and the flow stall per stroke, no allowance, no correlation): {}\n\n",
            per_stroke_comparison(findings, p)
        ));
    }
    s
}

/// The boom at the working pose, Table 8 beside the paper (`table`: the rows, and why the
/// boom is not the paper's if it is not: then the rows alone), where the forces come from
/// and Figure 5.
fn boom_and_table8_md(
    config: &StudyConfig,
    runs: &StudyRuns,
    checks: &Checks,
    (table, not_the_papers): (&[Table8Row], Option<&str>),
    findings: &Findings,
) -> String {
    let mut s = String::new();
    s.push_str("## The boom at the working pose\n\n");
    s.push_str(&boom_md(findings));
    match not_the_papers {
        None => {
            s.push_str("\n## Table 8 beside the paper\n\n");
            s.push_str(&table8_md(table, checks, true));
        }
        Some(why) => {
            s.push_str("\n## The bounds per rod\n\n");
            s.push_str(&format!(
                "The paper's Table 8 is its own boom's, so it is not compared here: this boom is another ({why}).\n\n"
            ));
            s.push_str(&table8_md(table, checks, false));
        }
    }
    let rows_2_and_7 = if not_the_papers.is_none() {
        format!("{TABLE8_ROWS_2_AND_7}\n\n")
    } else {
        String::new()
    };
    s.push_str(&format!(
        "\nWhere the forces come from: {}. The paper's own excitation is an unpublished EDEM run (its Figure 5 exists only as a caption), so its force magnitudes are unknown; the bounds here are the exact bounds of the linear model for the force process it receives (see the checks), valid while the rotations stay small (see the validity).\n\n{rows_2_and_7}",
        match &config.force_table {
            Some(t) => format!("the force table {} (midpoint and radius its envelope over the runs)", t.display()),
            None => "the PipelineForce FMU (see its force_model, its ranges and radius_floor in the parameter table: by default the section momentum balance — the plug inertia of the concrete in each section's pipe as the pump's flow pulses, zero mean over a stroke — with the exact range over density, mean flow, changeover time and flow stall as its radius, at least the allowance radius_floor; the uncertainty budget above says what each carries)".to_string(),
        },
    ));
    s.push_str(&format!(
        "![Figure 5: the forces on the {} pipe bends (kN) over the {} s run, the PipelineForce FMU's output: midpoint (black) and interval F_mid ± F_rad (blue).](figure5.svg)\n\n",
        crate::naming::count_word(runs.sections),
        stop_time(runs)
    ));
    s
}

/// The attained worst case with Figure 6, and the linear validity.
fn worst_case_section_md(runs: &StudyRuns, findings: &Findings) -> String {
    let mut s = String::new();
    s.push_str("## Attained worst case\n\n");
    s.push_str(&worst_case_md(findings));
    s.push_str(&format!(
        "\n![Figure 6: joints 2–{} (angular offset, deg) and the tip (vertical displacement, m) over {} s from rest: the {} Monte Carlo samples (grey) inside the bounds (upper red, lower blue); the attained worst case (green) reaches the upper bound.](figure6.svg)\n",
        runs.sections + 1,
        stop_time(runs),
        runs.samples.len()
    ));
    s.push_str("\n## Linear validity\n\n");
    s.push_str(&validity_md(findings));
    s
}

/// Steady pumping at the pose (nothing without a steady state).
fn steady_section_md(runs: &StudyRuns, findings: &Findings) -> String {
    let mut s = String::new();
    if let Some(st) = &findings.steady {
        s.push_str(&format!(
            "\n## Steady pumping at this pose\n\nThe run above starts from rest and covers {} s; the lightly damped boom is still building up at its end. Pumping goes on for minutes: the periodic steady state of the same model and load (the envelope's computation, `boomsim envelope`) gives at this pose a tip half-width of ±{:.4} m{}, a midpoint amplitude of {:.4} m and a tip bound of ±{:.4} m, rod half-widths {} deg, and a largest rotation bound of {:.3}° ({}).\n",
            stop_time(runs),
            st.tip_half_width,
            match crate::budget::of_which(&findings.budget, true) {
                w if w.is_empty() => w,
                w => format!(" ({w}; the budget above)"),
            },
            st.tip_mid_amplitude,
            st.tip_bound,
            st.rod_half_width.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>().join(", "),
            st.max_rotation,
            if st.valid { "within the validity limit" } else { "OUTSIDE the validity limit" }
        ));
        if st.lowest < 0.0 {
            s.push_str(&format!(
                "\nThis pose puts a pin or the tip {:.2} m below the ground plane of the turret base (joint 2 at the PipelineForce's inlet_rise above it): not a pose the truck can take. The steady state above is the model's at it; `boomsim envelope` skips such poses.\n",
                -st.lowest
            ));
        }
        if let Some(over_box) = &findings.structure {
            s.push('\n');
            s.push_str(&crate::structure_study::steady_md(over_box));
        }
    }
    s
}

/// The per-stroke bound, the resonance chart, the box check, the rods' budget, the checks and the parameter intervals.
fn further_sections_md(
    runs: &StudyRuns,
    checks: &Checks,
    findings: &Findings,
    intervals: Option<&str>,
) -> String {
    let mut s = String::new();
    s.push_str("\n## The per-stroke bound: every stroke its own changeover\n\n");
    match &findings.per_stroke {
        Ok(p) => s.push_str(&crate::per_stroke::report::md(
            &p.bound,
            &p.setup,
            &p.replays,
            &ellipsoid(findings),
            stop_time(runs),
        )),
        Err(why) => s.push_str(&format!("None: {why}.\n")),
    }
    if let Some(st) = &findings.structure {
        s.push_str("\n## Over an uncertain structure: stiffness, damping and the line's mass as ranges\n\n");
        s.push_str(&crate::structure_study::section_md(st));
    }
    if findings.sweep.is_some() {
        s.push_str("\n## Resonance chart\n\n");
        s.push_str(&sweep_md(findings));
        s.push_str("\n![Resonance chart: the tip's steady-pumping swing against the swept parameter — largest bound and half-width, with and without the allowance, the midpoint's amplitude and the per-stroke bound — with the first mode marked.](sweep.svg)\n");
    }
    s.push_str("\n## Box check: the box's own fixed-parameter loads\n\n");
    s.push_str(&crate::box_check::md(findings.box_check.as_ref()));
    s.push_str("\n## Uncertainty budget of the rods\n\n");
    s.push_str(&crate::budget::rods_md(&findings.budget));
    s.push('\n');
    s.push_str("## Checks\n\n");
    s.push_str(&checks_md(checks));
    if let Some(iv) = intervals {
        s.push_str("\n## Parameter intervals\n\n");
        s.push_str(iv);
    }
    s
}

/// The Timings section: the runs' wall times.
fn timings_md(runs: &StudyRuns, findings: &Findings, one_run_seconds: f64) -> String {
    let mut s = String::new();
    s.push_str("\n## Timings (this machine)\n\n");
    let n = runs.samples.len().max(1) as f64;
    s.push_str(&format!(
        "| run | wall time (s) |\n|---|---|\n| bounds run | {:.3} |\n| one deterministic run (bounds off, no sample) | {:.3} |\n| Monte Carlo, {} samples, total | {:.3} |\n| Monte Carlo per sample (wall / samples) | {:.4} |\n| Monte Carlo total / bounds run | {:.2} |\n\n",
        runs.bounds_seconds,
        one_run_seconds,
        runs.samples.len(),
        runs.monte_carlo_seconds,
        runs.monte_carlo_seconds / n,
        runs.monte_carlo_seconds / runs.bounds_seconds.max(1e-12)
    ));
    s.push_str(&format!(
        "Bounds run in Monte Carlo samples (bounds run / one deterministic run): {:.2}. Worst cases ({} adjoint passes and replays) and the nonlinear check: {:.3} s. Uncertainty budget ({} cases beside the study, each a bounds run and a steady state): {:.3} s. Box check ({} fixed-parameter loads, each a co-simulation and a steady state): {:.3} s.{}{}\n\n",
        runs.bounds_seconds / one_run_seconds.max(1e-12),
        findings.worst.attained.len(),
        findings.worst_seconds,
        findings.budget.rows.len() - 1,
        findings.budget.seconds,
        findings.box_check.as_ref().map_or(0, |b| b.points.len()),
        findings.box_check.as_ref().map_or(0.0, |b| b.seconds),
        match &findings.per_stroke {
            Ok(p) => format!(" Per-stroke bound: {:.3} s (every quantity from rest and in steady pumping), its replays through the FMUs {:.3} s.", p.bound.seconds, p.replay_seconds),
            Err(_) => String::new(),
        },
        match &findings.sweep {
            Some((_, points, t)) => format!(" Sweep: {t:.3} s for {} values ({:.4} s per value).", points.len(), t / points.len().max(1) as f64),
            None => String::new(),
        }
    ));
    s
}

/// The case: the run's settings and every parameter with its source.
fn case_md(config: &StudyConfig, parameters: &[ParameterRow], runs: &StudyRuns) -> String {
    let mut s = String::new();
    s.push_str("## The case\n\n");
    s.push_str(&format!(
        "Samples {}, seed {}, stop time {} s, communication step {} s, Jacobi master, jobs {}{}.\n\n",
        runs.samples.len(),
        config.seed.unwrap_or(1),
        runs.bounds.times.last().copied().unwrap_or(0.0),
        runs.bounds.times.get(1).copied().unwrap_or(0.0)
            - runs.bounds.times.first().copied().unwrap_or(0.0),
        config.jobs.unwrap_or(0),
        match config.branch_at {
            Some(tb) => format!(", warm-up shared up to t = {tb} s (samples are the zero realisation before it and start from zero there)"),
            None => String::new(),
        }
    ));
    if let Some(boom) = &config.boom {
        s.push_str(&format!(
            "The boom: the boom file `{}`, packaged as its truck's FMUs (`boomsim package`): the FMU defaults below are that file's values.\n\n",
            boom.display()
        ));
    }
    s.push_str("Every parameter (component, name, value, source):\n\n| component | parameter | value | source |\n|---|---|---|---|\n");
    for ParameterRow { setting, source } in parameters {
        let Setting {
            component,
            variable,
            value,
        } = setting;
        s.push_str(&format!(
            "| {component} | `{variable}` | {value} | {source} |\n"
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use boom_model::params::BoomParams;

    fn paper() -> BoomParams {
        BoomParams::from_parameters(&model_params::Starts(boom_model::starts::STARTS)).unwrap()
    }

    #[test]
    fn only_the_papers_boom_in_its_pose_is_compared_with_its_table_8() {
        assert_eq!(not_the_papers_boom(&paper()), None);
        // its stiffness read another way is still the paper's boom
        let mut stiffer = paper();
        stiffer.stiffness[3] *= 1.5;
        assert_eq!(not_the_papers_boom(&stiffer), None);
        let mut folded = paper();
        folded.pose[3] = (-35f64).to_radians();
        assert_eq!(
            not_the_papers_boom(&folded).unwrap(),
            "its pose[4] = -35.0000 deg, the paper's -30.0000 deg"
        );
        let mut heavier = paper();
        heavier.mass[6] = 250.0;
        assert_eq!(
            not_the_papers_boom(&heavier).unwrap(),
            "its m[7] = 250 kg, the paper's 207.387 kg"
        );
    }
}
