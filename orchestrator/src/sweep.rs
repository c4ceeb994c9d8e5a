//! A one-parameter sweep of bounds runs (`boomsim study --sweep comp.var=A..B:N`): one
//! bounds run of the study's case per value, and per value the tip's largest half-width,
//! the midpoint's largest excursion and the largest rotation half-width — for the pump's
//! stroke period, the stroke-rate resonance chart: where an operator should not pump.
//!
//! Every value is its own co-simulation on the study's pool (one import of each FMU),
//! collected by index, so the result does not depend on the number of jobs. The quantities
//! are maxima over the study's horizon from rest, not the periodic steady state (a lightly
//! damped boom near resonance is still growing at the end of a short run).

use crate::error::{Error, Result};
use crate::master::{FmuCache, RunOptions};
use crate::ssp::SystemSpec;
use crate::study::{column, run_once};
use rayon::prelude::*;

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
            Error::System(format!(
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

    /// The swept values.
    pub fn values(&self) -> Vec<f64> {
        (0..self.count)
            .map(|i| self.from + (self.to - self.from) * i as f64 / (self.count - 1) as f64)
            .collect()
    }

    /// True for the pump's stroke period (the chart is then drawn over strokes per minute).
    pub fn is_stroke_period(&self) -> bool {
        self.component == "pf" && self.variable == "stroke_period"
    }
}

/// The result for one swept value.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// The parameter value.
    pub value: f64,
    /// The tip's largest half-width over the run (m).
    pub tip_half_width: f64,
    /// The tip midpoint's largest |excursion| over the run (m).
    pub tip_mid_amplitude: f64,
    /// The largest |bound| of the tip over the run, max(|lower|, |upper|) (m).
    pub tip_bound: f64,
    /// The largest rotation half-width of rods 2..7 over the run (deg).
    pub rod_half_width: f64,
    /// Whether the Boom's `valid` output stayed true.
    pub valid: bool,
}

/// One bounds run per swept value of the study's case (`overrides`), on `pool`.
pub fn run_sweep(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[(String, String, String)],
    run: &RunOptions,
    sweep: &SweepSpec,
    pool: &rayon::ThreadPool,
) -> Result<Vec<SweepPoint>> {
    let mut names = vec![
        column("tip", "lower"),
        column("tip", "mid"),
        column("tip", "upper"),
        "boom.valid".to_string(),
    ];
    for i in 2..=7 {
        names.push(column(&format!("theta[{i}]"), "lower"));
        names.push(column(&format!("theta[{i}]"), "upper"));
    }
    let values = sweep.values();
    pool.install(|| {
        values
            .par_iter()
            .map(|&x| {
                crate::study::check_interrupt()?;
                let mut o = overrides.to_vec();
                o.push(("boom".into(), "bounds_enabled".into(), "true".into()));
                o.push(("pf".into(), "sample_enabled".into(), "false".into()));
                o.push((
                    sweep.component.clone(),
                    sweep.variable.clone(),
                    format!("{x:?}"),
                ));
                let s = run_once(spec, cache, &o, run, &names).map_err(|e| {
                    Error::System(format!(
                        "--sweep {}.{} = {x}: {e}",
                        sweep.component, sweep.variable
                    ))
                })?;
                let fold = |f: &dyn Fn(&Vec<f64>) -> f64| s.rows.iter().map(f).fold(0.0, f64::max);
                Ok(SweepPoint {
                    value: x,
                    tip_half_width: fold(&|r| 0.5 * (r[2] - r[0])),
                    tip_mid_amplitude: fold(&|r| r[1].abs()),
                    tip_bound: fold(&|r| r[0].abs().max(r[2].abs())),
                    rod_half_width: fold(&|r| {
                        (0..6)
                            .map(|i| 0.5 * (r[5 + 2 * i] - r[4 + 2 * i]))
                            .fold(0.0, f64::max)
                    }),
                    valid: s.rows.iter().all(|r| r[3] > 0.5),
                })
            })
            .collect()
    })
}

/// `sweep.csv`: one row per value (strokes per minute added for the stroke period).
pub fn sweep_csv(sweep: &SweepSpec, points: &[SweepPoint]) -> String {
    let mut s = format!("{}.{}", sweep.component, sweep.variable);
    if sweep.is_stroke_period() {
        s.push_str(",strokes_per_minute");
    }
    s.push_str(",tip_half_width_m,tip_mid_amplitude_m,tip_bound_m,rod_half_width_deg,valid\n");
    for p in points {
        s.push_str(&format!("{:?}", p.value));
        if sweep.is_stroke_period() {
            s.push_str(&format!(",{:?}", 60.0 / p.value));
        }
        s.push_str(&format!(
            ",{:?},{:?},{:?},{:?},{}\n",
            p.tip_half_width, p.tip_mid_amplitude, p.tip_bound, p.rod_half_width, p.valid
        ));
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
