//! The study's figures as SVG (plotters): the paper's Figure 5 (bend forces, midpoint and
//! interval band) and Figure 6 (per joint: Monte Carlo curves grey, upper bound red, lower
//! bound blue).

use crate::error::{Error, Result};
use crate::study::{Series, StudyRuns};
use plotters::prelude::*;

fn plot_error<E: std::fmt::Debug>(e: E) -> Error {
    Error::System(format!("cannot draw the figure: {e:?}"))
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = 0.05 * (hi - lo).max(1e-12 * hi.abs().max(1.0));
    (lo - pad, hi + pad)
}

/// One panel: several (points, colour) curves.
struct Panel {
    title: String,
    y_label: String,
    curves: Vec<(Vec<(f64, f64)>, RGBColor)>,
}

fn draw(panels: &[Panel], rows: usize, cols: usize, title: &str) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (420 * cols as u32, 300 * rows as u32 + 40))
            .into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let root = root.titled(title, ("sans-serif", 22)).map_err(plot_error)?;
        for (area, p) in root.split_evenly((rows, cols)).iter().zip(panels) {
            let t = range(p.curves.iter().flat_map(|(c, _)| c.iter().map(|x| x.0)));
            let y = range(p.curves.iter().flat_map(|(c, _)| c.iter().map(|x| x.1)));
            let mut chart = ChartBuilder::on(area)
                .caption(&p.title, ("sans-serif", 16))
                .margin(8)
                .x_label_area_size(32)
                .y_label_area_size(64)
                .build_cartesian_2d(t.0..t.1, y.0..y.1)
                .map_err(plot_error)?;
            chart
                .configure_mesh()
                .x_desc("t (s)")
                .y_desc(p.y_label.as_str())
                .draw()
                .map_err(plot_error)?;
            for (points, colour) in &p.curves {
                chart
                    .draw_series(LineSeries::new(points.iter().copied(), colour))
                    .map_err(plot_error)?;
            }
        }
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

fn series_of(s: &Series, name: &str) -> Result<Vec<(f64, f64)>> {
    let c = s.col(name)?;
    Ok(s.times
        .iter()
        .zip(&s.rows)
        .map(|(t, r)| (*t, r[c]))
        .collect())
}

/// Figure 5: the six bend forces (kN), midpoint near-black (#141414), interval band blue
/// (#5A78C8).
pub fn figure5(bounds: &Series) -> Result<String> {
    let mut panels = Vec::new();
    for j in 2..=7 {
        let mid = series_of(bounds, &format!("pf.F_mid[{j}]"))?;
        let rad = series_of(bounds, &format!("pf.F_rad[{j}]"))?;
        let kn = |f: &dyn Fn(f64, f64) -> f64| -> Vec<(f64, f64)> {
            mid.iter()
                .zip(&rad)
                .map(|(m, r)| (m.0, f(m.1, r.1) / 1e3))
                .collect()
        };
        let band = RGBColor(90, 120, 200);
        panels.push(Panel {
            title: format!("bend of joint {j}"),
            y_label: "force (kN)".into(),
            curves: vec![
                (kn(&|m, r| m + r), band),
                (kn(&|m, r| m - r), band),
                (kn(&|m, _| m), RGBColor(20, 20, 20)),
            ],
        });
    }
    draw(
        &panels,
        2,
        3,
        "Figure 5: pipe-bend forces, midpoint and interval",
    )
}

/// Figure 6: per joint 2–7, the Monte Carlo angle curves (grey #A0A0A0), upper bound (red),
/// lower bound (blue).
pub fn figure6(runs: &StudyRuns) -> Result<String> {
    let mut panels = Vec::new();
    for i in 2..=7 {
        let mut curves = Vec::new();
        for s in &runs.samples {
            curves.push((
                series_of(s, &format!("boom.theta_sample[{i}]"))?,
                RGBColor(160, 160, 160),
            ));
        }
        curves.push((
            series_of(&runs.bounds, &format!("boom.theta_upper[{i}]"))?,
            RED,
        ));
        curves.push((
            series_of(&runs.bounds, &format!("boom.theta_lower[{i}]"))?,
            BLUE,
        ));
        panels.push(Panel {
            title: format!("joint {i}"),
            y_label: "angular offset (deg)".into(),
            curves,
        });
    }
    draw(
        &panels,
        2,
        3,
        "Figure 6: Monte Carlo samples inside the bounds",
    )
}
