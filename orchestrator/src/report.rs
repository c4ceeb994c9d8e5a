//! The study's written results: CSV tables, the Table 8 comparison and the report text.

use crate::output::csv;
use crate::study::{column, quantities, Checks, Series, StudyRuns};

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
    for (q, _) in quantities() {
        headers.push(format!("{q}_min"));
        headers.push(format!("{q}_max"));
    }
    let first = &runs.samples[0];
    let cols: Vec<usize> = quantities()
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

/// Our Table 8 from the bounds run (with the checks' envelopes).
pub fn table8(checks: &Checks, bounds: &Series) -> Vec<Table8Row> {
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
    (1..=7)
        .map(|rod| {
            let a = &checks.quantities[rod - 1];
            let o = &checks.quantities[7 + rod - 1];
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

/// `table8.csv`.
pub fn table8_csv(rows: &[Table8Row], checks: &Checks) -> String {
    let mut s = String::from(
        "rod,angle_lower_deg,angle_upper_deg,angle_half_width_deg,paper_angle_half_width_deg,offset_lower_m,offset_upper_m,offset_half_width_m,paper_offset_half_width_m\n",
    );
    for r in rows {
        let (pa, po) = PAPER_TABLE8[r.rod - 1];
        s.push_str(&format!(
            "{},{:?},{:?},{:?},{pa:?},{:?},{:?},{:?},{po:?}\n",
            r.rod, r.angle.0, r.angle.1, r.angle_half, r.offset.0, r.offset.1, r.offset_half
        ));
    }
    let tip = checks.quantities.last().expect("tip");
    let sum: f64 = rows.iter().map(|r| r.offset_half).sum();
    s.push_str(&format!(
        "total_sum_of_offsets,,,,,,,{sum:?},{PAPER_TOTAL:?}\n"
    ));
    s.push_str(&format!(
        "tip_exact,,,,,{:?},{:?},,\n",
        tip.bound_range.0, tip.bound_range.1
    ));
    s
}

/// `table8.md`.
pub fn table8_md(rows: &[Table8Row], checks: &Checks) -> String {
    let mut s = String::from(
        "| rod | our angular offset (deg) | ± (deg) | paper ± (deg) | our end offset (m) | ± (m) | paper ± (m) |\n|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let (pa, po) = PAPER_TABLE8[r.rod - 1];
        s.push_str(&format!(
            "| {} | [{:.4}, {:.4}] | {:.4} | {pa} | [{:.4}, {:.4}] | {:.4} | {po} |\n",
            r.rod, r.angle.0, r.angle.1, r.angle_half, r.offset.0, r.offset.1, r.offset_half
        ));
    }
    let sum: f64 = rows.iter().map(|r| r.offset_half).sum();
    let tip = checks.quantities.last().expect("tip");
    s.push_str(&format!(
        "\nTotal end displacement: sum of the rows' offset half-widths ±{sum:.4} m (the paper's way; paper ±{PAPER_TOTAL} m); exact bound of the tip's vertical displacement over the run [{:.4}, {:.4}] m.\n",
        tip.bound_range.0, tip.bound_range.1
    ));
    s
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
    /// Share the warm-up up to this time (s) between the samples (FMU states).
    #[arg(long)]
    pub branch_at: Option<f64>,
    /// A force table (`boomsim dem pipe`'s force_table.csv) for the PipelineForce FMU: binds
    /// pf.force_table and the `# key = value` parameters of its comment lines (corr_time
    /// for both components, table_periodic); explicit --param settings win.
    #[arg(long)]
    pub force_table: Option<std::path::PathBuf>,
}

impl StudyConfig {
    /// Reads a `study.toml`; unknown keys are errors naming them.
    pub fn load(path: &std::path::Path) -> crate::error::Result<StudyConfig> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| crate::error::file_error(path, format!("cannot read: {e}")))?;
        toml::from_str(&text)
            .map_err(|e| crate::error::file_error(path, e.to_string().replace('\n', " ")))
    }

    /// Fills unset fields from `other` (the file), keeping this one's (the command line).
    pub fn over(self, other: StudyConfig) -> StudyConfig {
        StudyConfig {
            system: self.system.or(other.system),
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
            param_intervals: if self.param_intervals.is_empty() {
                other.param_intervals
            } else {
                self.param_intervals
            },
            lhs: self.lhs.or(other.lhs),
            keep_samples: self.keep_samples || other.keep_samples,
            branch_at: self.branch_at.or(other.branch_at),
            force_table: self.force_table.or(other.force_table),
        }
    }
}

/// The report text.
#[allow(clippy::too_many_arguments)]
pub fn report_md(
    command: &str,
    config: &StudyConfig,
    parameters: &[(String, String, String, String)],
    runs: &StudyRuns,
    checks: &Checks,
    table: &[Table8Row],
    one_run_seconds: f64,
    intervals: Option<&str>,
    default_case: bool,
) -> String {
    let mut s = String::new();
    s.push_str("# Boom swing bounds — study report\n\n");
    s.push_str(&format!("Reproduce: `{command}`\n\n"));
    s.push_str("## Result\n\n");
    s.push_str(&format!(
        "Containment: **{}** — {} Monte Carlo samples, every joint angle, end offset and the tip at every communication point inside the bounds ({}).\n\n",
        if checks.passed() { "PASS" } else { "FAIL" },
        runs.samples.len(),
        if checks.passed() { "0 points outside".to_string() } else { format!("{} points outside", checks.quantities.iter().map(|q| q.outside).sum::<usize>()) }
    ));
    s.push_str("## Table 8 beside the paper\n\n");
    s.push_str(&table8_md(table, checks));
    let ratio = table
        .get(2)
        .map(|r| r.angle_half / PAPER_TABLE8[2].0)
        .unwrap_or(f64::NAN);
    s.push_str(&format!(
        "\nHonest account of the differences. The paper's excitation comes from an unpublished EDEM run (its Figure 5 exists only as a caption), so its force magnitudes are unknown. Here the forces come from {}. Our rod-3 angular half-width is {ratio:.3} times the paper's. The bounds are the exact bounds of the linear model for the force process it receives (see the checks); the model linearises about the working pose, so angles beyond a few degrees are outside its validity (offsets are l sin θ with θ clamped to ±90°).{}\n\n",
        match &config.force_table {
            Some(t) => format!("the DEM force table {} (LIGGGHTS runs of `boomsim dem pipe`, envelope over the runs)", t.display()),
            None => "the PipelineForce FMU's pump and pipe model (pressure × pipe area at each bend)".to_string(),
        },
        if default_case {
            " For this default case (the paper's stiffness read as N·m/rad: first mode 0.036 Hz; kN-scale pumping forces) the deflections are hundreds of degrees: Table 8's magnitude corresponds to force radii of about 10 N per bend with this stiffness, or to a stiffness about 1000 times larger (k in kN·m/rad), which gives half-widths of 2.6–5.3° for rods 2–7."
        } else {
            ""
        }
    ));
    s.push_str("## Checks\n\n");
    s.push_str(&checks_md(checks));
    if let Some(iv) = intervals {
        s.push_str("\n## Parameter intervals\n\n");
        s.push_str(iv);
    }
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
    s.push_str("Every parameter (component, name, value, source):\n\n| component | parameter | value | source |\n|---|---|---|---|\n");
    for (c, n, v, src) in parameters {
        s.push_str(&format!("| {c} | `{n}` | {v} | {src} |\n"));
    }
    s
}
