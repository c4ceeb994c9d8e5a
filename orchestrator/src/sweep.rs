//! A one-parameter sweep (`--sweep comp.var=A..B:N`): its values, and per value the tip's
//! largest half-width (with and without the allowance `radius_floor`), the midpoint's
//! largest excursion and the largest rotation half-width in steady pumping at the default
//! pose — for the pump's stroke period, the stroke-rate
//! resonance chart: where an operator should not pump. The points are computed by the
//! envelope (`crate::envelope`, the periodic steady state with the models' libraries),
//! the same points `boomsim envelope --sweep` shards over processes.

use crate::error::{Error, Result};
use crate::naming::PF;

/// `component.variable` swept over `count` equally spaced values from `from` to `to`.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSpec {
    /// Component.
    pub component: String,
    /// Variable (a Real parameter).
    pub variable: String,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of values (≥ 2).
    pub count: usize,
}

impl SweepSpec {
    /// Parses `comp.var=A..B:N`; the error quotes the option.
    pub fn parse(text: &str) -> Result<SweepSpec> {
        let bad = |why: &str| {
            Error::Input(format!(
                "--sweep {text:?}: {why} (expected component.variable=A..B:N, e.g. pf.stroke_period=1.5..8:40)"
            ))
        };
        let (lhs, rhs) = text.split_once('=').ok_or_else(|| bad("no '='"))?;
        let (component, variable) = lhs.split_once('.').ok_or_else(|| bad("no component"))?;
        let (range, count) = rhs.split_once(':').ok_or_else(|| bad("no ':N'"))?;
        let (a, b) = range.split_once("..").ok_or_else(|| bad("no 'A..B'"))?;
        let num = |s: &str| {
            s.trim()
                .parse::<f64>()
                .map_err(|_| bad(&format!("{s:?} is not a number")))
        };
        let (from, to) = (num(a)?, num(b)?);
        let count: usize = count
            .trim()
            .parse()
            .map_err(|_| bad("N is not a whole number"))?;
        if !(2..=10_000).contains(&count) {
            return Err(bad("N must lie in 2..10000"));
        }
        if !(from.is_finite() && to.is_finite()) || from == to {
            return Err(bad("A and B must be finite and differ"));
        }
        Ok(SweepSpec {
            component: component.into(),
            variable: variable.into(),
            from,
            to,
            count,
        })
    }

    /// Swept value i (0 ≤ i < count), from `from` to `to` in equal steps.
    pub fn value(&self, i: usize) -> f64 {
        self.from + (self.to - self.from) * i as f64 / (self.count - 1) as f64
    }

    /// The swept values.
    pub fn values(&self) -> Vec<f64> {
        (0..self.count).map(|i| self.value(i)).collect()
    }

    /// True for the pump's stroke period (the chart is then drawn over strokes per minute).
    pub fn is_stroke_period(&self) -> bool {
        self.component == PF && self.variable == "stroke_period"
    }
}

/// The result for one swept value.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// The parameter value.
    pub value: f64,
    /// The tip's largest half-width over a stroke (m).
    pub tip_half_width: f64,
    /// The tip midpoint's largest |excursion| over a stroke (m).
    pub tip_mid_amplitude: f64,
    /// The largest |bound| of the tip over a stroke, max(|lower|, |upper|) (m).
    pub tip_bound: f64,
    /// The tip's largest half-width from the physical sources alone, without the
    /// allowance `radius_floor` (m).
    pub physical_tip_half_width: f64,
    /// The tip's largest |bound| from the physical sources alone (m).
    pub physical_tip_bound: f64,
    /// The largest rotation half-width of rods 2..N+1 over a stroke (deg).
    pub rod_half_width: f64,
    /// Whether every rotation bound is within the Boom's validity_limit.
    pub valid: bool,
    /// The tip's per-stroke bound in steady pumping (lower, upper; m), NaN where not
    /// computed.
    pub per_stroke_tip: [f64; 2],
    /// The tip's largest |bound| over the structure box (m; the largest found by search),
    /// NaN where not computed.
    pub box_tip_bound: f64,
    /// The largest |rotation bound| of rods 2..N+1 over the structure box (deg), NaN where
    /// not computed.
    pub box_max_rotation: f64,
    /// 0 for a value of the sweep's own grid; k for a value added near the stroke period
    /// at which the stroke's k-th harmonic meets the first mode ([`resonance_refinements`]).
    pub near_harmonic: u8,
}

/// The extra sweeps that resolve the resonances of a stroke-period sweep: for the stroke's
/// first and second harmonic, the stroke period T_k = k/f₁ at which it meets the first mode
/// (f₁ in Hz, damping ratio ζ₁), if the sweep covers it, 17 values over T_k ± 4 w_k with
/// w_k = 2 ζ₁ k / f₁ the resonance's half-power width in stroke period. A lightly damped
/// boom's peak (w₁ = 0.03 s at ζ₁ = 0.37 %) is far narrower than a chart's grid: without
/// these the chart would miss its height. None for other sweeps.
pub fn resonance_refinements(sweep: &SweepSpec, f1: f64, zeta1: f64) -> Vec<(u8, SweepSpec)> {
    if !(sweep.is_stroke_period() && f1 > 0.0 && zeta1 > 0.0) {
        return vec![];
    }
    let (lo, hi) = (sweep.from.min(sweep.to), sweep.from.max(sweep.to));
    (1..=2u8)
        .filter_map(|k| {
            let period = f64::from(k) / f1;
            let width = 2.0 * zeta1 * f64::from(k) / f1;
            (period >= lo && period <= hi).then(|| {
                (
                    k,
                    SweepSpec {
                        from: (period - 4.0 * width).max(lo),
                        to: (period + 4.0 * width).min(hi),
                        count: 17,
                        ..sweep.clone()
                    },
                )
            })
        })
        .collect()
}

/// The sweep's spacing against the narrowest resonance it covers: a note for the report
/// when the grid alone would be coarser than the resonance's half-power width.
pub fn spacing_note(sweep: &SweepSpec, f1: f64, zeta1: f64) -> String {
    let spacing = (sweep.to - sweep.from).abs() / (sweep.count - 1) as f64;
    let width = 2.0 * zeta1 / f1;
    if sweep.is_stroke_period() && spacing > width {
        format!(
            " The grid's spacing ({spacing:.3} s) is wider than the first resonance's half-power width (2 ζ₁ / f₁ = {width:.3} s): near the stroke periods where the stroke's first and second harmonic meet the first mode, 17 values over ±4 half-power widths are added (sweep.csv marks them in `near_harmonic`), so that the chart's peak is the resonance's."
        )
    } else {
        String::new()
    }
}

/// `sweep.csv`: one row per value, in order of the value (strokes per minute added for the
/// stroke period).
pub fn sweep_csv(sweep: &SweepSpec, points: &[SweepPoint]) -> String {
    let mut s = format!("{}.{}", sweep.component, sweep.variable);
    if sweep.is_stroke_period() {
        s.push_str(",strokes_per_minute");
    }
    s.push_str(",tip_half_width_m,tip_mid_amplitude_m,tip_bound_m,rod_half_width_deg,valid,physical_tip_half_width_m,physical_tip_bound_m,per_stroke_tip_lower_m,per_stroke_tip_upper_m,near_harmonic");
    // the structure box's column only where it was computed
    let with_box = points.iter().any(|p| p.box_tip_bound.is_finite());
    s.push_str(if with_box {
        ",box_tip_bound_m,box_max_rotation_deg\n"
    } else {
        "\n"
    });
    let mut sorted: Vec<&SweepPoint> = points.iter().collect();
    sorted.sort_by(|a, b| a.value.total_cmp(&b.value));
    for p in sorted {
        s.push_str(&format!("{:?}", p.value));
        if sweep.is_stroke_period() {
            s.push_str(&format!(",{:?}", 60.0 / p.value));
        }
        let cell = |x: f64| {
            if x.is_nan() {
                String::new()
            } else {
                format!("{x:?}")
            }
        };
        s.push_str(&format!(
            ",{:?},{:?},{:?},{:?},{},{:?},{:?},{},{},{}",
            p.tip_half_width,
            p.tip_mid_amplitude,
            p.tip_bound,
            p.rod_half_width,
            p.valid,
            p.physical_tip_half_width,
            p.physical_tip_bound,
            cell(p.per_stroke_tip[0]),
            cell(p.per_stroke_tip[1]),
            p.near_harmonic
        ));
        if with_box {
            s.push_str(&format!(
                ",{},{}",
                cell(p.box_tip_bound),
                cell(p.box_max_rotation)
            ));
        }
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_sweep_and_refuses_bad_ones_by_name() {
        let s = SweepSpec::parse("pf.stroke_period=1.5..8:14").unwrap();
        assert_eq!(
            (s.component.as_str(), s.variable.as_str()),
            ("pf", "stroke_period")
        );
        let v = s.values();
        assert_eq!(v.len(), 14);
        assert_eq!((v[0], v[13]), (1.5, 8.0));
        assert!(s.is_stroke_period());
        for bad in [
            "pf.stroke_period=1..2",
            "stroke_period=1..2:3",
            "pf.x=1..1:3",
            "pf.x=a..2:3",
            "pf.x=1..2:1",
        ] {
            let e = SweepSpec::parse(bad).unwrap_err().to_string();
            assert!(e.contains(&format!("--sweep {bad:?}")), "{e}");
        }
    }
}
