//! An envelope's rows and what is written from them: `envelope.csv` (one row per point, in
//! index order), `worst.md`, `reach_diagram.svg`/`.png` and `report.md`. Everything but the
//! report's timings is a function of the rows alone, so a merge of shards writes the same
//! bytes as one process.

use super::evaluate::{PointResult, Status};
use crate::error::{Error, Result};
use crate::shard::Rows;

/// The CSV header of a boom of `sections` sections: the point's label columns (e.g. a
/// swept parameter) between the index and the pose q2..q(N+1).
pub fn header(labels: &[String], sections: usize) -> String {
    let mut h = vec!["index".to_string(), "status".to_string()];
    h.extend(labels.iter().cloned());
    h.extend((2..=sections + 1).map(|j| format!("q{j}_deg")));
    h.extend(["reach_m", "height_m", "f1_Hz", "zeta1"].map(String::from));
    h.extend((2..=sections + 1).map(|j| format!("half_width_theta{j}_deg")));
    h.extend(
        [
            "tip_half_width_m",
            "tip_mid_amplitude_m",
            "tip_bound_m",
            "max_rotation_deg",
            "valid",
            "startup_tip_bound_m",
            "physical_tip_half_width_m",
            "physical_tip_bound_m",
            "per_stroke_tip_lower_m",
            "per_stroke_tip_upper_m",
            "box_tip_bound_m",
            "box_max_rotation_deg",
            "box_evaluations",
        ]
        .map(String::from),
    );
    h.join(",")
}

/// One row: shortest round-trip numbers, `ok` / `below_ground` / `refused` and an empty
/// start-up cell where it was not computed (empty rod cells where no bounds are).
pub fn row(index: usize, labels: &[f64], pose: &[f64], r: &PointResult) -> String {
    let status = match &r.status {
        Status::Ok => "ok",
        Status::BelowGround => "below_ground",
        Status::Refused(_) => "refused",
    };
    let mut cells = vec![index.to_string(), status.to_string()];
    let num = |x: f64| format!("{x:?}");
    cells.extend(labels.iter().map(|x| num(*x)));
    cells.extend(pose.iter().map(|x| num(*x)));
    cells.extend([r.tip[0], r.tip[1], r.first_mode.0, r.first_mode.1].map(num));
    if r.rod_half_width.is_empty() {
        // no bounds: as many NaN rod cells as the pose has joints
        cells.extend(pose.iter().map(|_| num(f64::NAN)));
    } else {
        cells.extend(r.rod_half_width.iter().map(|x| num(*x)));
    }
    cells.extend(
        [
            r.tip_half_width,
            r.tip_mid_amplitude,
            r.tip_bound,
            r.max_rotation,
        ]
        .map(num),
    );
    cells.push(r.valid.to_string());
    cells.push(r.startup_tip_bound.map(num).unwrap_or_default());
    cells.extend([r.physical_tip_half_width, r.physical_tip_bound].map(num));
    match r.per_stroke_tip {
        Some(b) => cells.extend(b.map(num)),
        None => cells.extend([String::new(), String::new()]),
    }
    match &r.over_box {
        Some(o) => cells.extend([
            num(o.tip_bound),
            num(o.max_rotation),
            o.evaluations.to_string(),
        ]),
        None => cells.extend([String::new(), String::new(), String::new()]),
    }
    cells.join(",")
}

/// A row read back.
#[derive(Debug, Clone, PartialEq)]
pub struct Parsed {
    /// The point's index.
    pub index: usize,
    /// `ok`, `below_ground` or `refused`.
    pub status: String,
    /// Label values.
    pub labels: Vec<f64>,
    /// The pose q2..q(N+1) (deg).
    pub pose: Vec<f64>,
    /// The numbers after the pose, by header name.
    pub values: Vec<(String, f64)>,
    /// The validity flag.
    pub valid: bool,
}

impl Parsed {
    /// A value by its column name (NaN if absent or empty).
    pub fn get(&self, name: &str) -> f64 {
        self.values
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| *v)
            .unwrap_or(f64::NAN)
    }
}

/// The rows of `rows`, parsed by its header.
pub fn parse(rows: &Rows) -> Result<Vec<Parsed>> {
    let names: Vec<&str> = rows.header.split(',').collect();
    let q2 = names
        .iter()
        .position(|n| *n == "q2_deg")
        .ok_or_else(|| Error::Input("envelope rows without q2_deg".into()))?;
    // the pose's columns q2_deg, q3_deg, … in a row
    let joints = names[q2..]
        .iter()
        .take_while(|n| n.starts_with('q') && n.ends_with("_deg"))
        .count();
    let bad = |i: usize, why: &str| Error::Input(format!("envelope row {i}: {why}"));
    rows.rows
        .iter()
        .map(|(&index, line)| {
            let cells: Vec<&str> = line.split(',').collect();
            if cells.len() != names.len() {
                return Err(bad(index, "wrong number of cells"));
            }
            let num = |c: &str| -> Result<f64> {
                if c.is_empty() {
                    Ok(f64::NAN)
                } else {
                    c.parse()
                        .map_err(|_| bad(index, &format!("{c:?} is not a number")))
                }
            };
            let mut values = Vec::new();
            let mut valid = false;
            for (n, c) in names.iter().zip(&cells).skip(q2 + joints) {
                if *n == "valid" {
                    valid = *c == "true";
                } else {
                    values.push((n.to_string(), num(c)?));
                }
            }
            Ok(Parsed {
                index,
                status: cells[1].to_string(),
                labels: cells[2..q2].iter().map(|c| num(c)).collect::<Result<_>>()?,
                pose: (0..joints)
                    .map(|d| num(cells[q2 + d]).unwrap_or(f64::NAN))
                    .collect(),
                values,
                valid,
            })
        })
        .collect()
}

/// The `envelope.csv` text.
pub fn csv(rows: &Rows) -> String {
    let mut s = rows.header.clone();
    s.push('\n');
    for line in rows.rows.values() {
        s.push_str(line);
        s.push('\n');
    }
    s
}

/// Counts of a run: (points, ok, below ground, refused, invalid among ok).
pub fn counts(parsed: &[Parsed]) -> (usize, usize, usize, usize, usize) {
    let of = |s: &str| parsed.iter().filter(|p| p.status == s).count();
    let invalid = parsed
        .iter()
        .filter(|p| p.status == "ok" && !p.valid)
        .count();
    (
        parsed.len(),
        of("ok"),
        of("below_ground"),
        of("refused"),
        invalid,
    )
}

/// `worst.md`: the `count` points with the largest tip bound and what dominates them.
pub fn worst_md(
    parsed: &[Parsed],
    labels: &[String],
    count: usize,
    stroke_frequency: f64,
) -> String {
    let mut ok: Vec<&Parsed> = parsed.iter().filter(|p| p.status == "ok").collect();
    ok.sort_by(|a, b| {
        b.get("tip_bound_m")
            .total_cmp(&a.get("tip_bound_m"))
            .then(a.index.cmp(&b.index))
    });
    let mut s = format!(
        "# The worst points of the envelope\n\nThe {} points with the largest steady-pumping tip bound (of {} computed). \"Of which physical\": the tip's half-width from the physical sources alone (the PipelineForce's ranges, without the allowance radius_floor). \"Dominated by\": the interval process (the force radius) when the tip's half-width exceeds its midpoint's excursion, else the periodic midpoint — then the ratio of the first mode to the stroke frequency ({stroke_frequency:.4} Hz) says how near the stroke or one of its harmonics is to resonance.\n\n| index |{} pose q2..q{} (deg) | reach (m) | height (m) | f1 (Hz) | f1 / stroke | tip bound (m) | half-width (m) | of which physical (m) | midpoint (m) | start-up bound (m) | largest rod | dominated by | valid |\n|---|{}---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
        count.min(ok.len()),
        ok.len(),
        labels.iter().map(|l| format!(" {l} |")).collect::<String>(),
        parsed.first().map_or(1, |p| p.pose.len() + 1),
        labels.iter().map(|_| "---|").collect::<String>(),
    );
    for p in ok.iter().take(count) {
        let rods: Vec<f64> = (2..=p.pose.len() + 1)
            .map(|j| p.get(&format!("half_width_theta{j}_deg")))
            .collect();
        let (rod, hw) = rods
            .iter()
            .enumerate()
            .fold(
                (0, f64::NEG_INFINITY),
                |a, (i, x)| if *x > a.1 { (i, *x) } else { a },
            );
        let f1 = p.get("f1_Hz");
        let (h, m) = (p.get("tip_half_width_m"), p.get("tip_mid_amplitude_m"));
        let startup = p.get("startup_tip_bound_m");
        s.push_str(&format!(
            "| {} |{} {} | {:.2} | {:.2} | {:.4} | {:.3} | {:.4} | {:.4} | {:.4} | {:.4} | {} | {} ({:.3}°) | {} | {} |\n",
            p.index,
            p.labels.iter().map(|l| format!(" {l} |")).collect::<String>(),
            p.pose.iter().map(|q| format!("{q:.1}")).collect::<Vec<_>>().join(", "),
            p.get("reach_m"),
            p.get("height_m"),
            f1,
            f1 / stroke_frequency,
            p.get("tip_bound_m"),
            h,
            p.get("physical_tip_half_width_m"),
            m,
            if startup.is_finite() { format!("{startup:.4}{}", if startup > p.get("tip_bound_m") { " (larger)" } else { "" }) } else { "—".to_string() },
            rod + 2,
            hw,
            if h >= m { "interval radius" } else { "periodic midpoint" },
            if p.valid { "yes" } else { "NO" }
        ));
    }
    s
}
