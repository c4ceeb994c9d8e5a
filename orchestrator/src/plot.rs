//! The study's figures (plotters, SVG; the same picture as PNG, [`crate::png`]): the paper's
//! Figure 5 (bend forces, midpoint and interval band) and Figure 6 (per joint: Monte Carlo
//! curves grey, upper bound red, lower bound blue).
//!
//! Every curve is decimated to the pixel columns of its panel before it is drawn
//! ([`decimate`], then [`drop_hidden_points`]), so a figure's size does not grow with the
//! number of time steps while every excursion stays visible.

use crate::error::{Error, Result};
pub use crate::png::svg_to_png;
use crate::study::{column, StudyRuns};
use cosim::series::Series;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

fn plot_error<E: std::fmt::Debug>(e: E) -> Error {
    Error::Output(format!("cannot draw the figure: {e:?}"))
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

/// The points of a curve (x ascending, e.g. time) that matter when it is drawn `columns`
/// pixel columns wide over `x_range` (x in column `floor((x - x0) / (x1 - x0) * columns)`,
/// clamped to the range): of each column the point with the least y and the one with the
/// greatest y, in their original order, and the curve's first and last point. The line
/// through them covers, in every column, the same y range as the full curve, so no
/// excursion is lost at that resolution. At most 2 points per column plus the 2 endpoints.
///
/// Points with a non-finite coordinate cannot be drawn and are left out; an empty or
/// reversed `x_range` or zero `columns` leaves the finite points as they are.
pub fn decimate(points: &[(f64, f64)], x_range: (f64, f64), columns: usize) -> Vec<(f64, f64)> {
    let finite: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect();
    let (x0, x1) = x_range;
    let width = x1 - x0;
    if columns == 0 || !(width > 0.0) || !width.is_finite() || finite.len() <= 2 {
        return finite;
    }
    let last = (columns - 1) as f64;
    let column = |x: f64| ((x - x0) / width * columns as f64).floor().clamp(0.0, last);
    let mut kept: Vec<usize> = Vec::with_capacity(2 * columns.min(finite.len()) + 2);
    kept.push(0);
    let mut keep = |k: usize| {
        if kept.last() != Some(&k) {
            kept.push(k);
        }
    };
    // the open column: its index and the positions of its least and greatest y
    let (mut open, mut lo, mut hi) = (column(finite[0].0), 0, 0);
    for (k, &(x, y)) in finite.iter().enumerate().skip(1) {
        let c = column(x);
        if c == open {
            if y < finite[lo].1 {
                lo = k;
            }
            if y > finite[hi].1 {
                hi = k;
            }
        } else {
            keep(lo.min(hi));
            keep(lo.max(hi));
            (open, lo, hi) = (c, k, k);
        }
    }
    keep(lo.min(hi));
    keep(lo.max(hi));
    keep(finite.len() - 1);
    kept.into_iter().map(|k| finite[k]).collect()
}

/// How far (px) [`drop_hidden_points`] lets a drawn curve move: half a pixel, the rounding the
/// chart applies to every point anyway.
pub const PIXEL_TOLERANCE: f64 = 0.5;

/// The most points (count) one kept segment may stand for; bounds the work per curve.
const LONGEST_RUN: usize = 48;

/// Distance (px) of `p` from the segment `a`–`b`.
fn distance_to_segment(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let length2 = dx * dx + dy * dy;
    let s = if length2 > 0.0 {
        (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / length2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p.0 - a.0 - s * dx).hypot(p.1 - a.1 - s * dy)
}

/// Leaves out the points of a curve that its drawing does not need: `pixel` maps a point to
/// where the chart draws it (px, unrounded), and a point is left out when the segment
/// between the points kept around it passes within `tolerance` (px) of it (a point on its
/// neighbour, or on the straight line through its neighbours, first of all). The first and
/// the last point are kept, and one point in every 48 of a straight run. With
/// [`PIXEL_TOLERANCE`] the line drawn moves by at most half a pixel: a turn (a column's
/// minimum or maximum) further out than that stays.
pub fn drop_hidden_points(
    points: &[(f64, f64)],
    pixel: impl Fn(&(f64, f64)) -> (f64, f64),
    tolerance: f64,
) -> Vec<(f64, f64)> {
    let n = points.len();
    if n <= 2 {
        return points.to_vec();
    }
    let px: Vec<(f64, f64)> = points.iter().map(pixel).collect();
    let mut kept = vec![points[0]];
    let mut anchor = 0;
    for k in 2..n {
        // can one segment from the anchor to k stand for every point between them?
        let covered = k - anchor <= LONGEST_RUN
            && (anchor + 1..k).all(|m| distance_to_segment(px[m], px[anchor], px[k]) <= tolerance);
        if !covered {
            kept.push(points[k - 1]);
            anchor = k - 1;
        }
    }
    kept.push(points[n - 1]);
    kept
}

/// The width (CSS px, 96 per inch) a figure is printed at in `report.html` and
/// `report.pdf`: the text width of an A4 page with 15 mm margins (180 mm).
pub const PRINT_WIDTH_PX: f64 = 180.0 / 25.4 * 96.0;

/// The smallest text size (pt) of a figure printed at [`PRINT_WIDTH_PX`]: the tick labels.
pub const SMALLEST_PRINTED_PT: f64 = 7.0;

/// Font size (px, as plotters takes it: the SVG's size is 0.806 of it) of tick labels, axis
/// descriptions, legends and the notes inside a chart; with figures at most 900 px wide the
/// smallest text prints at 7.3 pt ([`SMALLEST_PRINTED_PT`]).
const TEXT: u32 = 16;

/// Font size of a panel's caption.
const PANEL_TITLE: u32 = 18;

/// Font size of a figure's title.
const TITLE: u32 = 22;

/// What keeps a figure's SVG from printing well, one line each: a text that leaves the view
/// box (cut at its edge) and text smaller than [`SMALLEST_PRINTED_PT`] when the figure is
/// printed [`PRINT_WIDTH_PX`] wide. Empty: every text inside and legible.
pub fn layout_problems(svg: &str) -> Result<Vec<String>> {
    let ((width, height), texts) = crate::png::text_boxes(svg)?;
    let printed_pt = |px: f32| f64::from(px) * PRINT_WIDTH_PX / f64::from(width) * 0.75;
    let mut problems = Vec::new();
    for t in texts.iter().filter(|t| !t.text.trim().is_empty()) {
        let [x0, y0, x1, y1] = t.extent;
        if x0 < 0.0 || y0 < 0.0 || x1 > width || y1 > height {
            problems.push(format!(
                "{:?} at [{x0:.1}, {y0:.1}, {x1:.1}, {y1:.1}] leaves the view box {width} x {height}",
                t.text.trim()
            ));
        }
        if printed_pt(t.font_size) < SMALLEST_PRINTED_PT {
            problems.push(format!(
                "{:?} prints at {:.1} pt (font {} px in {width} px), below {SMALLEST_PRINTED_PT} pt",
                t.text.trim(),
                printed_pt(t.font_size),
                t.font_size
            ));
        }
    }
    Ok(problems)
}

/// One panel: several (points, colour) curves.
struct Panel {
    title: String,
    y_label: String,
    curves: Vec<(Vec<(f64, f64)>, RGBColor)>,
}

/// The (rows, columns) of a figure of `panels` panels in two columns.
fn two_columns(panels: usize) -> (usize, usize) {
    (panels.div_ceil(2), 2)
}

/// Panels of `size` (px) in `rows` × `cols` under the figure's `title`.
fn draw(
    panels: &[Panel],
    (rows, cols): (usize, usize),
    size: (u32, u32),
    title: &str,
) -> Result<String> {
    let mut svg = String::new();
    {
        let root =
            SVGBackend::with_string(&mut svg, (size.0 * cols as u32, size.1 * rows as u32 + 40))
                .into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let root = root
            .titled(title, ("sans-serif", TITLE))
            .map_err(plot_error)?;
        for (area, p) in root.split_evenly((rows, cols)).iter().zip(panels) {
            let t = range(p.curves.iter().flat_map(|(c, _)| c.iter().map(|x| x.0)));
            let y = range(p.curves.iter().flat_map(|(c, _)| c.iter().map(|x| x.1)));
            let mut chart = ChartBuilder::on(area)
                .caption(&p.title, ("sans-serif", PANEL_TITLE))
                .margin(8)
                .x_label_area_size(40)
                .y_label_area_size(72)
                .build_cartesian_2d(t.0..t.1, y.0..y.1)
                .map_err(plot_error)?;
            chart
                .configure_mesh()
                .label_style(("sans-serif", TEXT))
                .axis_desc_style(("sans-serif", TEXT))
                .x_desc("t (s)")
                .y_desc(p.y_label.as_str())
                .draw()
                .map_err(plot_error)?;
            // where plotters draws a point, unrounded: it maps the ranges onto the plotting
            // area's first to last pixel, y upwards
            let (xs, ys) = chart.plotting_area().get_pixel_range();
            let steps = (
                f64::from(xs.end - xs.start - 1),
                f64::from(ys.end - ys.start - 1),
            );
            let pixel = |p: &(f64, f64)| {
                (
                    f64::from(xs.start) + (p.0 - t.0) / (t.1 - t.0) * steps.0,
                    f64::from(ys.end - 1) - (p.1 - y.0) / (y.1 - y.0) * steps.1,
                )
            };
            let columns = (xs.end - xs.start - 1).max(1) as usize;
            for (points, colour) in &p.curves {
                let kept =
                    drop_hidden_points(&decimate(points, t, columns), pixel, PIXEL_TOLERANCE);
                chart
                    .draw_series(LineSeries::new(kept, colour))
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

/// A figure in both formats: the SVG text and the same picture as PNG.
#[derive(Debug, Clone)]
pub struct Figure {
    /// The figure as SVG text (drawn by plotters).
    pub svg: String,
    /// The same figure as PNG bytes ([`svg_to_png`]: the SVG's pixel size, white background).
    pub png: Vec<u8>,
}

impl Figure {
    /// Writes the figure into `dir` as `stem.svg` and the same picture as `stem.png`.
    pub fn write_to(&self, dir: &cosim::outdir::ResultDir, stem: &str) -> Result<()> {
        dir.write(&format!("{stem}.svg"), &self.svg)?;
        Ok(dir.write_bytes(&format!("{stem}.png"), &self.png)?)
    }

    /// The figure of this SVG text, its PNG rendered by [`svg_to_png`].
    pub fn from_svg(svg: String) -> Result<Figure> {
        let png = svg_to_png(&svg)?;
        Ok(Figure { svg, png })
    }
}

/// Figure 5: the forces on the bends of joints 2..N+1 (kN) of a boom of `sections`
/// sections, one panel each, midpoint near-black (#141414), interval band blue (#5A78C8).
pub fn figure5(bounds: &Series, sections: usize) -> Result<Figure> {
    let mut panels = Vec::new();
    for j in 2..=sections + 1 {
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
    Figure::from_svg(draw(
        &panels,
        two_columns(panels.len()),
        (450, 300),
        "Figure 5: pipe-bend forces, midpoint and interval",
    )?)
}

/// Figure 6: per joint 2–N+1 and for the tip, the Monte Carlo curves (grey #A0A0A0), the
/// upper bound (red), the lower bound (blue) and the attained worst case (green #009600:
/// the admissible history that reaches the upper bound at the marked time).
pub fn figure6(runs: &StudyRuns, worst: &crate::worst_case::WorstCases) -> Result<Figure> {
    let mut panels = Vec::new();
    let panel = |quantity: &str, title: String, y_label: &str| -> Result<Panel> {
        let mut curves = Vec::new();
        for s in &runs.samples {
            curves.push((
                series_of(s, &column(quantity, "sample"))?,
                RGBColor(160, 160, 160),
            ));
        }
        curves.push((series_of(&runs.bounds, &column(quantity, "upper"))?, RED));
        curves.push((series_of(&runs.bounds, &column(quantity, "lower"))?, BLUE));
        if let Some(a) = worst.attained.iter().find(|a| a.quantity == quantity) {
            let t = &runs.bounds.times;
            curves.push((
                t.iter()
                    .copied()
                    .zip(a.trajectory.iter().copied())
                    .collect(),
                RGBColor(0, 150, 0),
            ));
        }
        Ok(Panel {
            title,
            y_label: y_label.into(),
            curves,
        })
    };
    for i in 2..=runs.sections + 1 {
        panels.push(panel(
            &format!("theta[{i}]"),
            format!("joint {i}"),
            "angular offset (deg)",
        )?);
    }
    panels.push(panel("tip", "tip (vertical)".into(), "displacement (m)")?);
    Figure::from_svg(draw(
        &panels,
        two_columns(panels.len()),
        (450, 260),
        "Figure 6: Monte Carlo samples inside the bounds; the worst case (green) reaches them",
    )?)
}

/// One curve of the resonance chart: its label, colour and value per swept point.
type SweepCurve = (&'static str, RGBColor, fn(&crate::sweep::SweepPoint) -> f64);

/// The chart the resonance chart draws on.
type SweepChart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A swept point's abscissa: strokes per minute for the pump's stroke period, else the
/// swept value.
fn sweep_x(sweep: &crate::sweep::SweepSpec, p: &crate::sweep::SweepPoint) -> f64 {
    if sweep.is_stroke_period() {
        60.0 / p.value
    } else {
        p.value
    }
}

/// The largest |tip| of a swept point's per-stroke bound (not finite without one).
fn per_stroke_tip(p: &crate::sweep::SweepPoint) -> f64 {
    p.per_stroke_tip[0].abs().max(p.per_stroke_tip[1].abs())
}

/// The resonance chart of a sweep: the tip's largest half-width (red), its midpoint's
/// largest excursion (black) and its largest |bound| (blue) against the swept value —
/// strokes per minute for the pump's stroke period — with the boom's first mode `f1` (Hz)
/// marked where the stroke rate matches it (and where the stroke's second harmonic meets it, grey).
///
/// The axes, the curves, the per-stroke bound's curve, the first mode's marks, the legend.
pub fn sweep_figure(
    sweep: &crate::sweep::SweepSpec,
    points: &[crate::sweep::SweepPoint],
    f1: f64,
) -> Result<Figure> {
    let mut pts: Vec<&crate::sweep::SweepPoint> = points.iter().collect();
    pts.sort_by(|a, b| sweep_x(sweep, a).total_cmp(&sweep_x(sweep, b)));
    let xr = range(pts.iter().map(|p| sweep_x(sweep, p)));
    let with_per_stroke = pts.iter().any(|p| per_stroke_tip(p).is_finite());
    let with_box = pts.iter().any(|p| p.box_tip_bound.is_finite());
    // the upper 40 % left free for the legend (upper left): it covers no curve
    let yr = (
        0.0,
        1.6 * range(
            pts.iter().map(|p| p.tip_bound).chain(
                pts.iter()
                    .map(|p| per_stroke_tip(p))
                    .chain(pts.iter().map(|p| p.box_tip_bound))
                    .filter(|y| y.is_finite()),
            ),
        )
        .1,
    );
    let x_label = if sweep.is_stroke_period() {
        "strokes per minute (60 / pf.stroke_period)".to_string()
    } else {
        format!("{}.{}", sweep.component, sweep.variable)
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "Resonance chart: the tip's swing against the swept parameter",
                ("sans-serif", TITLE),
            )
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(72)
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
            .map_err(plot_error)?;
        chart
            .configure_mesh()
            .label_style(("sans-serif", TEXT))
            .axis_desc_style(("sans-serif", TEXT))
            .x_desc(x_label.as_str())
            .y_desc("tip (m)")
            .draw()
            .map_err(plot_error)?;
        draw_sweep_curves(&mut chart, sweep, &pts)?;
        if with_per_stroke {
            // another set of histories: every stroke's changeover anywhere in its range
            draw_finite_curve(
                &mut chart,
                (sweep, &pts),
                per_stroke_tip,
                RGBColor(160, 0, 160),
                "largest |tip|, per stroke (each stroke's changeover in its range)",
            )?;
        }
        if with_box {
            draw_finite_curve(
                &mut chart,
                (sweep, &pts),
                |p| p.box_tip_bound,
                RGBColor(140, 60, 20),
                "largest |bound| over the structure box (largest found by search)",
            )?;
        }
        if sweep.is_stroke_period() {
            mark_first_mode(&mut chart, f1, xr, yr)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .label_font(("sans-serif", TEXT))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(plot_error)?;
        root.present().map_err(plot_error)?;
    }
    Figure::from_svg(svg)
}

/// The resonance chart's curves: the largest |bound| and half-width, with every source and
/// with the physical sources alone, and the midpoint's amplitude.
fn draw_sweep_curves(
    chart: &mut SweepChart,
    sweep: &crate::sweep::SweepSpec,
    pts: &[&crate::sweep::SweepPoint],
) -> Result<()> {
    let curves: [SweepCurve; 5] = [
        ("largest |bound|", BLUE, |p| p.tip_bound),
        ("largest half-width", RED, |p| p.tip_half_width),
        (
            "largest |bound|, physical sources alone (no radius_floor)",
            RGBColor(0, 170, 220),
            |p| p.physical_tip_bound,
        ),
        (
            "largest half-width, physical sources alone",
            RGBColor(230, 140, 0),
            |p| p.physical_tip_half_width,
        ),
        ("midpoint amplitude", BLACK, |p| p.tip_mid_amplitude),
    ];
    for (label, colour, f) in curves {
        chart
            .draw_series(LineSeries::new(
                pts.iter().map(|p| (sweep_x(sweep, p), f(p))),
                colour,
            ))
            .map_err(plot_error)?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
    }
    Ok(())
}

/// One curve of `value` over the points where it is finite, 2 px wide, with its legend.
fn draw_finite_curve(
    chart: &mut SweepChart,
    (sweep, pts): (&crate::sweep::SweepSpec, &[&crate::sweep::SweepPoint]),
    value: fn(&crate::sweep::SweepPoint) -> f64,
    colour: RGBColor,
    label: &str,
) -> Result<()> {
    chart
        .draw_series(LineSeries::new(
            pts.iter()
                .filter(|p| value(p).is_finite())
                .map(|p| (sweep_x(sweep, p), value(p))),
            colour.stroke_width(2),
        ))
        .map_err(plot_error)?
        .label(label)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
    Ok(())
}

/// The first mode `f1` (Hz) marked as a stroke rate, and where the stroke's second harmonic
/// meets it, when they lie on the chart's `xr` (its height `yr`).
fn mark_first_mode(chart: &mut SweepChart, f1: f64, xr: (f64, f64), yr: (f64, f64)) -> Result<()> {
    for (spm, colour, label) in [
        (
            60.0 * f1,
            RGBColor(0, 150, 0),
            format!("first mode {f1:.3} Hz"),
        ),
        (
            30.0 * f1,
            RGBColor(150, 150, 150),
            "the stroke's 2nd harmonic meets it".to_string(),
        ),
    ] {
        if spm >= xr.0 && spm <= xr.1 {
            chart
                .draw_series(LineSeries::new([(spm, yr.0), (spm, yr.1)], colour))
                .map_err(plot_error)?
                .label(label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
        }
    }
    Ok(())
}

/// A colour on the scale from low (blue) through cyan and yellow to high (red), x in [0, 1].
fn heat(x: f64) -> RGBColor {
    let x = x.clamp(0.0, 1.0);
    let stops = [
        (0.0, (40, 70, 180)),
        (0.33, (60, 190, 200)),
        (0.66, (250, 220, 60)),
        (1.0, (200, 30, 30)),
    ];
    let k = stops
        .iter()
        .rposition(|s| s.0 <= x)
        .unwrap_or(0)
        .min(stops.len() - 2);
    let (a, b) = (stops[k], stops[k + 1]);
    let t = (x - a.0) / (b.0 - a.0);
    let mix = |p: u8, q: u8| (f64::from(p) + t * (f64::from(q) - f64::from(p))).round() as u8;
    RGBColor(
        mix(a.1 .0, b.1 .0),
        mix(a.1 .1, b.1 .1),
        mix(a.1 .2, b.1 .2),
    )
}

/// Width (px) of the reach diagram's plot; its colour scale is to the right of it.
pub const REACH_PLOT_WIDTH: u32 = 770;

/// The vibration reach diagram of an envelope: the tip positions of the computed poses over
/// reach (from the slewing axis) and height (above the ground plane of the turret base),
/// each cell coloured by the worst tip half-width found there (scale on the right), the
/// truck drawn at the origin, the default pose's boom drawn and its tip marked.
pub fn reach_diagram(
    points: &[crate::envelope::results::Parsed],
    base_height: f64,
    default_pose: &[f64],
    section_lengths: &[f64],
    default: Option<&crate::envelope::results::Parsed>,
) -> Result<Figure> {
    let ok: Vec<&crate::envelope::results::Parsed> = points
        .iter()
        .filter(|p| p.status == "ok" && p.get("tip_half_width_m").is_finite())
        .collect();
    let boom = boom_line(base_height, default_pose, section_lengths);
    let xs = ok
        .iter()
        .map(|p| p.get("reach_m"))
        .chain(boom.iter().map(|b| b.0))
        .chain([-10.0, 2.0]);
    let ys = ok
        .iter()
        .map(|p| p.get("height_m"))
        .chain(boom.iter().map(|b| b.1))
        .chain([-2.0, base_height]);
    let (xr, yr) = (range(xs), range(ys));
    let cell = ((xr.1 - xr.0).max(yr.1 - yr.0) / 60.0).max(0.25);
    let cells = worst_cells(&ok, cell);
    let (lo, hi) = cells
        .values()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(*v), b.max(*v))
        });
    let scale = |v: f64| if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 700)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let (main, bar) = root.split_horizontally(REACH_PLOT_WIDTH);
        let mut chart = ChartBuilder::on(&main)
            .caption(
                "Vibration reach diagram: worst steady-pumping tip half-width",
                ("sans-serif", TITLE),
            )
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(64)
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
            .map_err(plot_error)?;
        chart
            .configure_mesh()
            .label_style(("sans-serif", TEXT))
            .axis_desc_style(("sans-serif", TEXT))
            .x_desc("reach from the slewing axis (m)")
            .y_desc("height above the turret base (m)")
            .draw()
            .map_err(plot_error)?;
        chart
            .draw_series(cells.iter().map(|((i, j), v)| {
                let (x0, y0) = (*i as f64 * cell, *j as f64 * cell);
                Rectangle::new([(x0, y0), (x0 + cell, y0 + cell)], heat(scale(*v)).filled())
            }))
            .map_err(plot_error)?;
        draw_truck_and_boom(&mut chart, base_height, xr, &boom, default)?;
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .label_font(("sans-serif", TEXT))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(plot_error)?;
        colour_scale(&bar, lo, hi)?;
        root.present().map_err(plot_error)?;
    }
    Figure::from_svg(svg)
}

/// The reach diagram's truck (chassis, wheels, turret up to joint 2), the ground plane, the
/// default pose's `boom` with its tip marked and, with `default`, that point's half-width
/// beside the tip on the side towards the plot's middle.
fn draw_truck_and_boom<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    base_height: f64,
    xr: (f64, f64),
    boom: &[(f64, f64)],
    default: Option<&crate::envelope::results::Parsed>,
) -> Result<()> {
    // the truck: chassis, wheels, turret up to joint 2, the ground plane
    let grey = RGBColor(110, 110, 110);
    chart
        .draw_series([
            Rectangle::new([(-9.0, -1.4), (2.0, 0.0)], grey.filled()),
            Rectangle::new([(-0.6, 0.0), (0.6, base_height)], grey.filled()),
        ])
        .map_err(plot_error)?;
    chart
        .draw_series([-7.5, -5.5, -1.0].map(|x| Circle::new((x, -1.4), 6, BLACK.filled())))
        .map_err(plot_error)?;
    chart
        .draw_series(LineSeries::new(
            [(xr.0, 0.0), (xr.1, 0.0)],
            RGBColor(60, 60, 60),
        ))
        .map_err(plot_error)?;
    chart
        .draw_series(LineSeries::new(boom.iter().copied(), BLACK.stroke_width(3)))
        .map_err(plot_error)?
        .label("default pose")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(3)));
    if let Some(tip) = boom.last() {
        chart
            .draw_series([Cross::new(*tip, 8, BLACK.stroke_width(3))])
            .map_err(plot_error)?;
        if let Some(d) = default {
            // beside the tip, on the side towards the middle: inside the plot
            let towards_left = tip.0 > 0.5 * (xr.0 + xr.1);
            let style = TextStyle::from(("sans-serif", TEXT).into_font()).pos(Pos::new(
                if towards_left {
                    HPos::Right
                } else {
                    HPos::Left
                },
                VPos::Bottom,
            ));
            chart
                .draw_series([Text::new(
                    match d.status.as_str() {
                        "ok" => format!("default pose: ±{:.2} m", d.get("tip_half_width_m")),
                        status => format!("default pose: {}", status.replace('_', " ")),
                    },
                    (tip.0 + if towards_left { -0.5 } else { 0.5 }, tip.1 + 0.5),
                    style,
                )])
                .map_err(plot_error)?;
        }
    }
    Ok(())
}

/// The default pose's boom (m; the run's section lengths), pin by pin from joint 2 at
/// (0, `base_height`), `default_pose` in degrees.
fn boom_line(base_height: f64, default_pose: &[f64], section_lengths: &[f64]) -> Vec<(f64, f64)> {
    let mut elevation = vec![0.0; default_pose.len()];
    let mut phi = 0.0_f64;
    for (e, q) in elevation.iter_mut().zip(default_pose) {
        phi += q.to_radians();
        *e = phi;
    }
    crate::envelope::poses::points(section_lengths, &elevation)
        .iter()
        .map(|p| (p[0], base_height + p[1]))
        .collect()
}

/// The worst tip half-width (m) of the computed poses in each `cell` × `cell` square of
/// reach and height, keyed by the square's indices.
fn worst_cells(
    points: &[&crate::envelope::results::Parsed],
    cell: f64,
) -> std::collections::BTreeMap<(i64, i64), f64> {
    let mut cells = std::collections::BTreeMap::new();
    for p in points {
        let key = (
            (p.get("reach_m") / cell).floor() as i64,
            (p.get("height_m") / cell).floor() as i64,
        );
        let hw = p.get("tip_half_width_m");
        let e = cells.entry(key).or_insert(hw);
        *e = f64::max(*e, hw);
    }
    cells
}

/// The reach diagram's colour scale from `lo` to `hi` (m) in `bar`: the bar, its labels on
/// its right inside the figure.
fn colour_scale<DB: DrawingBackend>(
    bar: &DrawingArea<DB, plotters::coord::Shift>,
    lo: f64,
    hi: f64,
) -> Result<()> {
    let mut scale_chart = ChartBuilder::on(bar)
        .margin_top(16)
        .margin_bottom(60)
        .margin_left(8)
        .margin_right(8)
        .set_label_area_size(LabelAreaPosition::Right, 56)
        .caption("half-width (m)", ("sans-serif", TEXT))
        .build_cartesian_2d(0.0..1.0, lo.min(hi)..hi.max(lo + 1e-9))
        .map_err(plot_error)?;
    scale_chart
        .configure_mesh()
        .disable_x_mesh()
        .disable_x_axis()
        .y_labels(8)
        .y_label_formatter(&|v| format!("{v:.2}"))
        .y_label_style(("sans-serif", TEXT))
        .draw()
        .map_err(plot_error)?;
    let n = 64;
    scale_chart
        .draw_series((0..n).map(|k| {
            let (a, b) = (k as f64 / n as f64, (k + 1) as f64 / n as f64);
            let (ya, yb) = (lo + a * (hi - lo), lo + b * (hi - lo));
            Rectangle::new([(0.0, ya), (1.0, yb)], heat(a).filled())
        }))
        .map_err(plot_error)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (column, least y, greatest y) of every column a curve touches.
    fn column_ranges(points: &[(f64, f64)], columns: usize) -> Vec<(usize, f64, f64)> {
        let mut out: Vec<(usize, f64, f64)> = Vec::new();
        for &(x, y) in points {
            let c = ((x * columns as f64).floor() as usize).min(columns - 1);
            match out.last_mut() {
                Some(last) if last.0 == c => {
                    last.1 = last.1.min(y);
                    last.2 = last.2.max(y);
                }
                _ => out.push((c, y, y)),
            }
        }
        out
    }

    /// `n` points on x in [0, 1].
    fn curve(n: usize, f: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
        (0..n)
            .map(|k| {
                let x = k as f64 / (n - 1) as f64;
                (x, f(x))
            })
            .collect()
    }

    #[test]
    fn a_spike_inside_a_column_is_kept() {
        let mut points = curve(1001, |_| 0.0);
        points[503] = (points[503].0, 7.0);
        points[507] = (points[507].0, -3.0);
        let d = decimate(&points, (0.0, 1.0), 10);
        assert!(
            d.contains(&points[503]) && d.contains(&points[507]),
            "{d:?}"
        );
        assert!(d.len() <= 2 * 10 + 2, "{} points", d.len());
    }

    #[test]
    fn a_monotone_curve_keeps_its_endpoints() {
        let points = curve(3001, |x| x * x);
        let d = decimate(&points, (0.0, 1.0), 50);
        assert_eq!(d.first(), points.first());
        assert_eq!(d.last(), points.last());
        assert!(d.len() <= 2 * 50 + 2, "{} points", d.len());
        assert!(d.windows(2).all(|w| w[0].0 < w[1].0), "time order");
    }

    #[test]
    fn every_column_keeps_its_y_range_in_time_order() {
        // deterministic noise on a slow wave
        let points = curve(3001, |x| {
            (9.0 * x).sin() + 0.3 * ((x * 7919.0).sin() * 104_729.0).fract()
        });
        for columns in [1, 7, 340, 5000] {
            let d = decimate(&points, (0.0, 1.0), columns);
            assert!(d.len() <= 2 * columns + 2, "{columns}: {} points", d.len());
            assert!(d.windows(2).all(|w| w[0].0 < w[1].0), "time order");
            assert_eq!(
                column_ranges(&d, columns),
                column_ranges(&points, columns),
                "{columns} columns"
            );
        }
    }

    #[test]
    fn decimation_leaves_out_what_cannot_be_drawn() {
        let points = vec![
            (0.0, 1.0),
            (0.5, f64::NAN),
            (f64::INFINITY, 2.0),
            (1.0, 3.0),
        ];
        assert_eq!(
            decimate(&points, (0.0, 1.0), 4),
            vec![(0.0, 1.0), (1.0, 3.0)]
        );
        assert_eq!(decimate(&[], (0.0, 1.0), 4), vec![]);
        // no usable range or no columns: the finite points as they are
        let line = curve(5, |x| x);
        assert_eq!(decimate(&line, (1.0, 1.0), 4), line);
        assert_eq!(decimate(&line, (0.0, f64::NAN), 4), line);
        assert_eq!(decimate(&line, (0.0, 1.0), 0), line);
        // points outside the range fall into the first or last column
        let d = decimate(&curve(11, |x| 4.0 * x - 2.0), (0.25, 0.75), 2);
        assert!(d.len() <= 2 * 2 + 2, "{d:?}");
    }

    /// Pixels of points already in pixels.
    fn round(p: &(f64, f64)) -> (f64, f64) {
        (p.0.round(), p.1.round())
    }

    #[test]
    fn points_on_one_pixel_or_one_straight_line_are_left_out() {
        let flat: Vec<(f64, f64)> = (0..40).map(|k| (k as f64 * 0.1, 5.0)).collect();
        assert_eq!(
            drop_hidden_points(&flat, round, PIXEL_TOLERANCE),
            vec![flat[0], flat[39]]
        );
        // a longer run keeps a point every LONGEST_RUN points
        let long: Vec<(f64, f64)> = (0..1000).map(|k| (k as f64, 5.0)).collect();
        let kept = drop_hidden_points(&long, round, PIXEL_TOLERANCE);
        assert_eq!(kept.len(), 1000 / LONGEST_RUN + 2, "{kept:?}");
        let diagonal: Vec<(f64, f64)> = (0..40).map(|k| (k as f64, 2.0 * k as f64)).collect();
        assert_eq!(
            drop_hidden_points(&diagonal, round, PIXEL_TOLERANCE),
            vec![(0.0, 0.0), (39.0, 78.0)]
        );
    }

    #[test]
    fn a_turn_further_out_than_the_tolerance_is_kept() {
        // up and straight back down the same column: the top is not between its neighbours
        let spike = vec![(0.0, 0.0), (1.0, 0.0), (1.0, 9.0), (1.0, 0.0), (2.0, 0.0)];
        assert_eq!(drop_hidden_points(&spike, round, PIXEL_TOLERANCE), spike);
        let bump = vec![(0.0, 0.0), (5.0, 1.0), (10.0, 0.0)];
        assert_eq!(drop_hidden_points(&bump, round, PIXEL_TOLERANCE), bump);
        assert_eq!(
            drop_hidden_points(&bump, round, 1.0),
            vec![(0.0, 0.0), (10.0, 0.0)]
        );
        // a tolerance that nothing meets keeps every point
        let wave = curve(50, |x| (20.0 * x).sin());
        assert_eq!(drop_hidden_points(&wave, round, f64::NAN), wave);
    }

    #[test]
    fn every_left_out_point_is_within_the_tolerance_of_the_line_drawn() {
        let points: Vec<(f64, f64)> = curve(3001, |x| 100.0 * (25.0 * x).sin())
            .into_iter()
            .map(|(x, y)| (340.0 * x, y))
            .collect();
        let kept = drop_hidden_points(&points, round, PIXEL_TOLERANCE);
        assert!(kept.len() < points.len() / 4, "{} points", kept.len());
        let px = round;
        for p in &points {
            let d = kept
                .windows(2)
                .map(|w| distance_to_segment(px(p), px(&w[0]), px(&w[1])))
                .fold(f64::INFINITY, f64::min);
            assert!(d <= PIXEL_TOLERANCE, "{p:?} is {d} px from the line");
        }
    }
}
