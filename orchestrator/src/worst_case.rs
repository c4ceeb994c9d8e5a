//! The study's attained worst case and its nonlinear check (boom-pumping systems).
//!
//! For the tip and for each rod 2..N+1 (N the boom's sections), at the communication point where its half-width is
//! largest, the admissible force history that reaches the upper bound is constructed from
//! the Boom's own discrete map ([`boom_model::worst_case`]), with the bounds run's
//! recorded inputs (radius and directions at every point), and written as a force table in
//! the PipelineForce format (`worst_case/<quantity>.csv`: `time,F2..F(N+1)`, N). It is then run
//! through the same Boom FMU — alone, its inputs replayed from the bounds run with
//! `F_sample` = the worst case ([`cosim::replay`]) — and the response at that point is held
//! against the bound, and the history's norm u*ᵀP⁻¹u* (computed independently from the
//! table) against 1.
//!
//! The nonlinear chain ([`boom_model::nonlinear`]: large rotations, gravity, preloaded
//! springs, forces that turn with the sections) is driven by the tip's worst case with the
//! directions at the pose; its difference from the FMU's (linear) response is reported, and
//! the part that is the nonlinearity alone (the same integrator on the linearised equations).

use crate::error::{Error, Result};
use crate::naming::{component_settings, Naming};
use crate::naming::{BOOM, BOUNDS_ENABLED, DIR_X, DIR_Z, F_MID, F_RAD, PF};
use crate::study::column;
use boom_model::nonlinear::{Dynamics, ForceHistory, NonlinearChain};
use boom_model::params::BoomParams;
use boom_model::worst_case::{process_norm, worst_case, HeldHistory, Quantity};
use cosim::fmu_cache::FmuCache;
use cosim::series::Series;
use cosim::settings::Setting;
use cosim::ssp::SystemSpec;
use model_params::for_sections;
use model_params::Named;

/// The largest Runge–Kutta sub-step of the nonlinear check (s).
const NONLINEAR_STEP: f64 = 1e-3;

/// The attained worst case of one quantity.
#[derive(Debug, Clone, PartialEq)]
pub struct Attained {
    /// Study quantity name (`tip`, `theta[3]`).
    pub quantity: String,
    /// File stem of its force table (`tip`, `theta_3`).
    pub file: String,
    /// Unit of the quantity (m or deg).
    pub unit: &'static str,
    /// Communication point index k and its time (s).
    pub step: usize,
    /// Time of k (s).
    pub time: f64,
    /// The bounds run's upper bound at k.
    pub upper: f64,
    /// The bounds run's half-width at k.
    pub half_width: f64,
    /// The half-width of the constructed history, sqrt(sᵀPs), in the quantity's unit.
    pub constructed_half_width: f64,
    /// The replayed FMU's response at k.
    pub response: f64,
    /// |response − upper| / half-width.
    pub relative_error: f64,
    /// u*ᵀ P⁻¹ u* of the table (must be ≤ 1; 1 up to rounding).
    pub norm: f64,
    /// The replayed response at every communication point (for the figures).
    pub trajectory: Vec<f64>,
    /// The replayed FMU under this worst case: the sample of every quantity (`tip`, then
    /// `theta[2..N+1]` in deg) at every communication point.
    pub replayed: Series,
    /// The worst-case forces F_mid + F_rad u* per communication point, one per bend (N).
    pub forces: Vec<Vec<f64>>,
    /// The force table text.
    pub table: String,
}

/// The nonlinear chain against the linear FMU under the tip's worst case.
#[derive(Debug, Clone, PartialEq)]
pub struct NonlinearCheck {
    /// Largest |tip_nonlinear − tip_FMU| over the run (m).
    pub tip_difference: f64,
    /// The tip's half-width at its worst point (m).
    pub tip_half_width: f64,
    /// The same for the nonlinearity alone: nonlinear against the linearised chain, same
    /// integrator (m).
    pub tip_nonlinearity: f64,
    /// Per rod 2..N+1: largest |θ_nonlinear − θ_FMU| over the run (deg).
    pub rod_difference: Vec<f64>,
    /// Per rod 2..N+1: the rod's largest half-width over the run (deg).
    pub rod_half_width: Vec<f64>,
    /// The nonlinear tip response at every communication point (m).
    pub tip_trajectory: Vec<f64>,
}

/// Everything the worst-case part of a study produced.
#[derive(Debug, Clone, PartialEq)]
pub struct WorstCases {
    /// One per quantity: the tip, then rods 2..N+1.
    pub attained: Vec<Attained>,
    /// The nonlinear check, or why it does not apply.
    pub nonlinear: std::result::Result<NonlinearCheck, String>,
}

impl WorstCases {
    /// Largest relative error of the attainment over the quantities.
    pub fn worst_error(&self) -> f64 {
        self.attained
            .iter()
            .map(|a| a.relative_error)
            .fold(0.0, f64::max)
    }

    /// Largest norm over the quantities.
    pub fn largest_norm(&self) -> f64 {
        self.attained.iter().map(|a| a.norm).fold(0.0, f64::max)
    }
}

/// The Boom parameters a system run gives the `boom` component.
pub fn boom_params(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
) -> Result<BoomParams> {
    let settings = component_settings(spec, cache, BOOM, overrides)?;
    BoomParams::from_parameters(&Named(settings)).map_err(|e| Error::parameters(BOOM, e))
}

/// The PipelineForce parameters a system run gives the `pf` component.
pub fn pf_params(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
) -> Result<pipeline_force_model::params::PipelineParams> {
    let settings = component_settings(spec, cache, PF, overrides)?;
    pipeline_force_model::params::PipelineParams::from_parameters(&Named(settings))
        .map_err(|e| Error::parameters(PF, e))
}

/// A bounds-run column by name.
fn values<'a>(s: &'a Series, name: &str) -> Result<impl Iterator<Item = f64> + 'a> {
    let c = s.col(name)?;
    Ok(s.rows.iter().map(move |r| r[c]))
}

/// The per-bend columns `pf.{base}[2..N+1]` of a boom of `sections` sections as rows.
fn joint_rows(s: &Series, base: &str, sections: usize) -> Result<Vec<Vec<f64>>> {
    let cols: Vec<usize> = (2..=sections + 1)
        .map(|j| s.col(&format!("pf.{base}[{j}]")))
        .collect::<cosim::error::Result<_>>()?;
    Ok(s.rows
        .iter()
        .map(|r| cols.iter().map(|&c| r[c]).collect())
        .collect())
}

/// The bounds run's inputs the Boom saw, one per bend 2..N+1: the held history of radii
/// and directions, and the midpoint forces (N).
struct RunInputs {
    times: Vec<f64>,
    radius: Vec<Vec<f64>>,
    directions: Vec<Vec<[f64; 2]>>,
    mid: Vec<Vec<f64>>,
}

impl RunInputs {
    /// The inputs of the bounds run `bounds` of a boom of `sections` sections (which records
    /// pf.F_mid, pf.F_rad, pf.dir_x and pf.dir_z).
    fn of(bounds: &Series, sections: usize) -> Result<RunInputs> {
        let dx = joint_rows(bounds, DIR_X, sections)?;
        let dz = joint_rows(bounds, DIR_Z, sections)?;
        Ok(RunInputs {
            times: bounds.times.clone(),
            radius: joint_rows(bounds, F_RAD, sections)?,
            directions: dx
                .iter()
                .zip(&dz)
                .map(|(x, z)| x.iter().zip(z).map(|(x, z)| [*x, *z]).collect())
                .collect(),
            mid: joint_rows(bounds, F_MID, sections)?,
        })
    }

    /// The held history of `N` bends the Boom model takes (the same numbers).
    fn history<const N: usize>(&self) -> HeldHistory<N> {
        HeldHistory {
            times: self.times.clone(),
            radius: self
                .radius
                .iter()
                .map(|r| std::array::from_fn(|b| r[b]))
                .collect(),
            directions: (self.directions.iter())
                .map(|d| std::array::from_fn(|b| d[b]))
                .collect(),
        }
    }
}

/// The study quantities that have an attained worst case on a boom of `sections` sections:
/// (name, force-table file stem, unit, the Boom output), the tip first, then rods 2..N+1.
fn attainable(sections: usize) -> Vec<(String, String, &'static str, Quantity)> {
    let mut quantities = vec![("tip".to_string(), "tip".to_string(), "m", Quantity::Tip)];
    for i in 0..sections {
        quantities.push((
            format!("theta[{}]", i + 2),
            format!("theta_{}", i + 2),
            "deg",
            Quantity::Rotation(i),
        ));
    }
    quantities
}

/// The attained worst cases and the nonlinear check from the bounds run `bounds` (which
/// records pf.F_mid, pf.F_rad, pf.dir_x, pf.dir_z and the boom's bounds): each quantity's
/// at the communication point where its half-width is largest.
pub fn worst_cases(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    bounds: &Series,
) -> Result<WorstCases> {
    let params = boom_params(spec, cache, overrides)?;
    let inputs = RunInputs::of(bounds, params.sections())?;
    let mut attained = Vec::new();
    for (name, file, unit, quantity) in attainable(params.sections()) {
        let upper: Vec<f64> = values(bounds, &column(&name, "upper"))?.collect();
        let middle: Vec<f64> = values(bounds, &column(&name, "mid"))?.collect();
        let (k, _) = (1..upper.len())
            .map(|k| (k, upper[k] - middle[k]))
            .fold((1, f64::NEG_INFINITY), |a, b| if b.1 > a.1 { b } else { a });
        let at = Target {
            name,
            file,
            unit,
            quantity,
            k,
        };
        attained.push(attain(
            spec, cache, overrides, bounds, &params, &inputs, at,
        )?);
    }
    let nonlinear = for_sections!(params.sections(),
        N => nonlinear_check::<N>(&params, &inputs, &attained)?,
        n => return Err(crate::at_pose::no_such_boom(n)));
    Ok(WorstCases {
        attained,
        nonlinear,
    })
}

/// The worst case of the study quantity `quantity` (`tip`, `theta[3]`) at communication
/// point `k` of the bounds run `bounds` of the study's system with `overrides`: the
/// admissible history that reaches its upper bound there, run through the Boom FMU.
pub fn attained_at(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    bounds: &Series,
    quantity: &str,
    k: usize,
) -> Result<Attained> {
    let params = boom_params(spec, cache, overrides)?;
    let (name, file, unit, quantity) = attainable(params.sections())
        .into_iter()
        .find(|(name, ..)| name == quantity)
        .ok_or_else(|| {
            Error::Input(format!(
                "{quantity}: an attained worst case exists for the tip and theta[2..{}]",
                params.sections() + 1
            ))
        })?;
    if !(1..bounds.rows.len()).contains(&k) {
        return Err(Error::Input(format!(
            "communication point {k} is not one of the run's 1..{}",
            bounds.rows.len().saturating_sub(1)
        )));
    }
    let inputs = RunInputs::of(bounds, params.sections())?;
    let at = Target {
        name,
        file,
        unit,
        quantity,
        k,
    };
    attain(spec, cache, overrides, bounds, &params, &inputs, at)
}

/// A quantity and the communication point where its worst case is built.
struct Target {
    name: String,
    file: String,
    unit: &'static str,
    quantity: Quantity,
    k: usize,
}

/// The worst case of `at`: built from the Boom's discrete map, its norm, and its replay
/// through the Boom FMU held against the bound.
fn attain(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    bounds: &Series,
    params: &BoomParams,
    inputs: &RunInputs,
    at: Target,
) -> Result<Attained> {
    let Target {
        name,
        file,
        unit,
        quantity,
        k,
    } = at;
    let times = &inputs.times;
    let upper: Vec<f64> = values(bounds, &column(&name, "upper"))?.collect();
    let middle: Vec<f64> = values(bounds, &column(&name, "mid"))?.collect();
    let hw = upper[k] - middle[k];
    let (u, half_width, norm) = for_sections!(params.sections(),
        N => constructed::<N>(params, inputs, quantity, k)?,
        n => return Err(crate::at_pose::no_such_boom(n)));
    let scale = if unit == "deg" {
        1f64.to_degrees()
    } else {
        1.0
    };
    let forces: Vec<Vec<f64>> = (0..times.len())
        .map(|n| {
            (0..u[n].len())
                .map(|b| inputs.mid[n][b] + inputs.radius[n][b] * u[n][b])
                .collect()
        })
        .collect();
    let replayed = replay_worst_case(spec, cache, overrides, bounds, &forces)?;
    let trajectory: Vec<f64> = values(&replayed, &column(&name, "sample"))?.collect();
    let response = trajectory[k];
    Ok(Attained {
        table: force_table(&name, k, times[k], norm, times, &forces),
        replayed,
        forces,
        quantity: name,
        file,
        unit,
        step: k,
        time: times[k],
        upper: upper[k],
        half_width: hw,
        constructed_half_width: half_width * scale,
        response,
        relative_error: (response - upper[k]).abs() / hw.max(f64::MIN_POSITIVE),
        norm,
        trajectory,
    })
}

/// The worst case u* of `quantity` at point `k` from the Boom's discrete map over the
/// inputs of a boom of `N` sections: u* per point and bend, the half-width it reaches (rad
/// or m) and its norm u*ᵀP⁻¹u* computed independently of the construction.
fn constructed<const N: usize>(
    params: &BoomParams,
    inputs: &RunInputs,
    quantity: Quantity,
    k: usize,
) -> Result<(Vec<Vec<f64>>, f64, f64)> {
    let history = inputs.history::<N>();
    let wc = worst_case(params, &history, quantity, k).map_err(Error::Model)?;
    let norm = process_norm(
        &history.times,
        &wc.u,
        params.corr_time,
        params.corr_cross,
        params.coupling,
    );
    Ok((
        wc.u.iter().map(|u| u.to_vec()).collect(),
        wc.half_width,
        norm,
    ))
}

/// The worst-case force table in the PipelineForce format (`time,F2..F(N+1)`).
fn force_table(
    quantity: &str,
    k: usize,
    time: f64,
    norm: f64,
    times: &[f64],
    forces: &[Vec<f64>],
) -> String {
    let bends = forces.first().map_or(0, Vec::len);
    let columns: String = (2..=bends + 1).map(|j| format!(",F{j}")).collect();
    let mut s = format!(
        "# worst case of {quantity}: the admissible force history (F = F_mid + F_rad u*) that reaches its upper bound at t = {time} s (communication point {k})\n# u*^T P^-1 u* = {norm:.12}\ntime{columns}\n"
    );
    for (t, f) in times.iter().zip(forces) {
        s.push_str(&format!("{t:?}"));
        for x in f {
            s.push_str(&format!(",{x:?}"));
        }
        s.push('\n');
    }
    s
}

/// The study quantities whose samples a replay records: the tip and rods 2..N+1.
fn replayed_quantities(sections: usize) -> Vec<String> {
    std::iter::once("tip".to_string())
        .chain((2..=sections + 1).map(|i| format!("theta[{i}]")))
        .collect()
}

/// The Boom FMU alone, its inputs those of the bounds run and `F_sample` the worst case;
/// returns the sample response of the tip and of every rod at every communication point
/// (columns named as the bounds run's, `boom.tip_sample`, `boom.theta_sample[3]`, ...).
fn replay_worst_case(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    bounds: &Series,
    forces: &[Vec<f64>],
) -> Result<Series> {
    let sections = forces.first().map_or(0, Vec::len);
    let mut headers = Vec::new();
    let mut sources = Vec::new();
    for base in [F_MID, F_RAD, DIR_X, DIR_Z] {
        for j in 2..=sections + 1 {
            headers.push(format!("{base}[{j}]"));
            sources.push(bounds.col(&format!("pf.{base}[{j}]"))?);
        }
    }
    for j in 2..=sections + 1 {
        headers.push(format!("F_sample[{j}]"));
    }
    let inputs = Series {
        headers,
        times: bounds.times.clone(),
        rows: bounds
            .rows
            .iter()
            .zip(forces)
            .map(|(r, f)| {
                sources
                    .iter()
                    .map(|&c| r[c])
                    .chain(f.iter().copied())
                    .collect()
            })
            .collect(),
    };
    let columns: Vec<String> = replayed_quantities(sections)
        .iter()
        .map(|q| column(q, "sample"))
        .collect();
    replay_boom(spec, cache, overrides, inputs, &columns)
}

/// The Boom FMU alone (bounds off) over the grid of `inputs`, whose columns are Boom inputs
/// in study names (`F_mid[2]`, `dir_x[3]`, …), recording `columns` (study columns,
/// `boom.tip_mid`, `boom.theta_sample[3]`, …); the columns keep their study names whatever
/// the system's FMI version.
pub fn replay_boom(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    inputs: Series,
    columns: &[String],
) -> Result<Series> {
    let mut o = overrides.to_vec();
    o.push(Setting::new(BOOM, BOUNDS_ENABLED, "false"));
    let (times, rows) = (inputs.times, inputs.rows);
    replay_alone(
        spec,
        cache,
        BOOM,
        &o,
        &inputs.headers,
        Grid::Times(&times),
        &mut |k, row| row.extend_from_slice(&rows[k]),
        columns,
        &|_| true,
    )
}

/// The communication points of a replay: given, or start + k·step for k < count.
pub enum Grid<'a> {
    /// Every point's time (s).
    Times(&'a [f64]),
    /// (start, step, points).
    Even(f64, f64, usize),
}

/// `component`'s FMU alone over `grid`, its inputs `headers` (study names) filled by
/// `fill(k, row)` at point k, recording `columns` (study columns, `boom.tip_mid`,
/// `pf.F_mid[3]`) where `keep(k)`; settings and columns in study names whatever the
/// system's FMI version.
#[allow(clippy::too_many_arguments)]
pub fn replay_alone(
    spec: &SystemSpec,
    cache: &FmuCache,
    component: &str,
    overrides: &[Setting],
    headers: &[String],
    grid: Grid,
    fill: &mut dyn FnMut(usize, &mut Vec<f64>),
    columns: &[String],
    keep: &dyn Fn(usize) -> bool,
) -> Result<Series> {
    // the replay addresses the FMU in its own names (FMI 3.0: array elements from 1)
    let naming = Naming::of(spec, cache)?;
    let prefix = format!("{component}.");
    let outputs: Vec<String> = columns
        .iter()
        .map(|c| {
            let name = c.strip_prefix(&prefix).ok_or_else(|| {
                Error::Input(format!("replay of {component}: column {c} is not its own"))
            })?;
            naming.variable(component, name)
        })
        .collect::<Result<_>>()?;
    let headers: Vec<String> = headers
        .iter()
        .map(|h| naming.variable(component, h))
        .collect::<Result<_>>()?;
    let settings = naming.settings(overrides)?;
    let (given, even);
    let (times, points): (&dyn Fn(usize) -> f64, usize) = match grid {
        Grid::Times(t) => {
            given = move |k: usize| t[k];
            (&given, t.len())
        }
        Grid::Even(start, step, points) => {
            even = move |k: usize| start + k as f64 * step;
            (&even, points)
        }
    };
    let grid = cosim::replay::Grid {
        headers: &headers,
        times,
        points,
    };
    let mut out = cosim::replay::replay_streamed(
        spec, cache, component, &settings, &grid, fill, &outputs, keep,
    )?;
    out.headers = columns.to_vec();
    Ok(out)
}

/// The nonlinear chain under the tip's worst case (directions at the pose, turning with the
/// sections) against the FMU's response to the same history.
fn nonlinear_check<const N: usize>(
    params: &BoomParams,
    inputs: &RunInputs,
    attained: &[Attained],
) -> Result<std::result::Result<NonlinearCheck, String>> {
    let chain = match NonlinearChain::<N>::of_sections(params) {
        Ok(c) => c,
        Err(why) => return Ok(Err(why)),
    };
    let tip = &attained[0];
    let force = ForceHistory::<N> {
        times: inputs.times.clone(),
        magnitudes: (tip.forces.iter())
            .map(|f| std::array::from_fn(|b| f[b]))
            .collect(),
        directions: std::array::from_fn(|b| inputs.directions[0][b]),
    };
    let nl = chain
        .simulate(&force, Dynamics::Nonlinear, NONLINEAR_STEP)
        .map_err(Error::Model)?;
    let lin = chain
        .simulate(&force, Dynamics::Linearised, NONLINEAR_STEP)
        .map_err(Error::Model)?;
    let tip_nl: Vec<f64> = nl.iter().map(|t| chain.tip_vertical(t)).collect();
    let tip_lin: Vec<f64> = lin.iter().map(|t| chain.tip_vertical(t)).collect();
    let max_diff =
        |a: &mut dyn Iterator<Item = (f64, f64)>| a.map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    let mut rod_difference = vec![0.0; N];
    let mut rod_half_width = vec![0.0; N];
    for i in 0..N {
        let fmu = values(
            &tip.replayed,
            &column(&format!("theta[{}]", i + 2), "sample"),
        )?;
        rod_difference[i] = max_diff(&mut nl.iter().map(|t| t[i].to_degrees()).zip(fmu));
        rod_half_width[i] = attained[i + 1].half_width;
    }
    Ok(Ok(NonlinearCheck {
        tip_difference: max_diff(&mut tip_nl.iter().copied().zip(tip.trajectory.iter().copied())),
        tip_half_width: tip.half_width,
        tip_nonlinearity: max_diff(&mut tip_nl.iter().copied().zip(tip_lin)),
        rod_difference,
        rod_half_width,
        tip_trajectory: tip_nl,
    }))
}
