//! The PipelineForce FMU's parameters, read from the value store, checked and converted to
//! SI units (the model description states pressures in MPa, flows in m³/h).

use crate::bends::Pipe;
use crate::changeover::PumpBox;
use crate::interval::{Interval, ParameterBox};
use model_params::{Parameters, Starts};

/// What load the FMU applies at joints 2..7.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ForceModel {
    /// The net load on each section: the plug inertia of the concrete in its pipe along
    /// the section's axis, at the pin of the joint at its base ([`crate::section`]).
    Section,
    /// The thrust on one elbow, 2 sin(φ/2)(pA + ρAv²) along its bisector: the load a clamp
    /// or bracket at the bend takes, not the net load on a section ([`crate::bends`]).
    Elbow,
}

/// Every parameter, in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct PipelineParams {
    /// Pipe layout.
    pub pipe: Pipe,
    /// Pump timing and pulsation, with the uncertain changeover.
    pub pump: PumpBox,
    /// Box of uncertain concrete parameters (the changeover's are in `pump`).
    pub uncertain: ParameterBox,
    /// Correlation time ℓ (s).
    pub corr_time: f64,
    /// Uniform correlation between the bends.
    pub corr_cross: f64,
    /// Sample seed.
    pub sample_seed: u64,
    /// Produce a sample.
    pub sample_enabled: bool,
    /// KL modes per channel.
    pub sample_modes: usize,
    /// Sample horizon (s); 0 = from the experiment.
    pub sample_horizon: f64,
    /// Force table path as given (empty: physics model).
    pub force_table: String,
    /// Relative radius of a single-run table.
    pub table_rel_radius: f64,
    /// Repeat the table periodically.
    pub table_periodic: bool,
    /// The load model.
    pub force_model: ForceModel,
    /// Smallest force radius (N): the allowance for what the model leaves out.
    pub radius_floor: f64,
}

/// Every uncertain quantity of the model, by the base name of its `_lower`/`_upper`
/// parameter pair, with its unit in the model description.
pub const RANGES: [(&str, &str); 6] = [
    ("density", "kg/m3"),
    ("flow", "m3/h"),
    ("changeover_time", "s"),
    ("flow_stall", "1"),
    ("p_outlet", "MPa"),
    ("friction", "MPa/m"),
];

/// The allowance: the smallest force radius, a parameter of its own (N).
pub const ALLOWANCE: &str = "radius_floor";

fn positive(name: &str, x: f64, unit: &str) -> Result<f64, String> {
    if x > 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(format!("{name} = {x} {unit} must be positive"))
    }
}

fn non_negative(name: &str, x: f64, unit: &str) -> Result<f64, String> {
    if x >= 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(format!("{name} = {x} {unit} must not be negative"))
    }
}

impl PipelineParams {
    /// The base names of the ranges of [`RANGES`] that enter the chosen load model: density,
    /// mean flow, changeover time and flow stall for the section balance (outlet pressure
    /// and friction load no section); density, outlet pressure, mean flow and friction for
    /// the elbow thrust (whose changeover is known). A force table replaces them all.
    pub fn entering_ranges(&self) -> &'static [&'static str] {
        if !self.force_table.is_empty() {
            return &[];
        }
        match self.force_model {
            ForceModel::Section => &["density", "flow", "changeover_time", "flow_stall"],
            ForceModel::Elbow => &["density", "flow", "p_outlet", "friction"],
        }
    }

    /// The defaults: the start values of the model description.
    pub fn defaults() -> PipelineParams {
        PipelineParams::from_parameters(&Starts(crate::starts::STARTS))
            .expect("start values are valid")
    }

    /// Reads the parameters by name and checks them; errors name the variable and value.
    /// In turn: the pipe, the stroke and the pressure drop, the uncertain box, the pump's
    /// changeover and stall, the force process, the force model, the rest.
    pub fn from_parameters(store: &impl Parameters) -> Result<PipelineParams, String> {
        let r = |v: &str| store.real(v);
        let pipe = read_pipe(store)?;
        let stroke = positive("stroke_period", r("stroke_period")?, "s")?;
        let pressure_drop = read_pressure_drop(store)?;
        let uncertain = read_uncertain(store)?;
        let pump = read_pump(store, stroke, pressure_drop)?;
        let process = read_process(store, pipe.length.len())?;
        let force_model = read_force_model(store, &pump)?;
        Ok(PipelineParams {
            pipe,
            pump,
            uncertain,
            corr_time: process.corr_time,
            corr_cross: process.corr_cross,
            sample_seed: process.sample_seed,
            sample_enabled: store.boolean("sample_enabled")?,
            sample_modes: process.sample_modes,
            sample_horizon: non_negative("sample_horizon", r("sample_horizon")?, "s")?,
            force_table: store.string("force_table")?,
            table_rel_radius: non_negative("table_rel_radius", r("table_rel_radius")?, "")?,
            table_periodic: store.boolean("table_periodic")?,
            force_model,
            radius_floor: non_negative("radius_floor", r("radius_floor")?, "N")?,
        })
    }
}

/// The pipe: the section lengths, the diameter, the inlet and the bends' equivalent length.
fn read_pipe(store: &impl Parameters) -> Result<Pipe, String> {
    let r = |v: &str| store.real(v);
    // one bend per section: l[2], l[3], … as many as the model has
    let bends = (2..)
        .take_while(|j| store.value(&format!("l[{j}]")).is_some())
        .count();
    if !(3..=7).contains(&bends) {
        return Err(format!(
            "l[2..{}]: a boom has 3 to 7 sections, each with its pipe length",
            bends + 1
        ));
    }
    let length = (2..bends + 2)
        .map(|j| positive(&format!("l[{j}]"), r(&format!("l[{j}]"))?, "m"))
        .collect::<Result<Vec<f64>, String>>()?;
    Ok(Pipe {
        length,
        diameter: positive("pipe_diameter", r("pipe_diameter")?, "m")?,
        inlet_length: non_negative("inlet_length", r("inlet_length")?, "m")?,
        inlet_rise: r("inlet_rise")?,
        bend_equivalent_length: non_negative(
            "bend_equivalent_length",
            r("bend_equivalent_length")?,
            "m",
        )?,
    })
}

/// The pressure drop, a fraction of the outlet pressure in [0, 1].
fn read_pressure_drop(store: &impl Parameters) -> Result<f64, String> {
    let r = |v: &str| store.real(v);
    let pressure_drop = r("pressure_drop")?;
    if !(0.0..=1.0).contains(&pressure_drop) {
        return Err(format!(
            "pressure_drop = {pressure_drop} must lie in [0, 1] (a fraction of the outlet pressure)"
        ));
    }
    Ok(pressure_drop)
}

/// The interval of the quantity `name` (`unit`) between the parameters `lo` and `hi`, its ends
/// times `scale` (to SI).
fn interval(
    store: &impl Parameters,
    name: &str,
    unit: &str,
    lo: &str,
    hi: &str,
    scale: f64,
) -> Result<Interval, String> {
    Interval::new(name, unit, store.real(lo)?, store.real(hi)?).map(|i| Interval {
        lower: i.lower * scale,
        upper: i.upper * scale,
    })
}

/// The uncertain box: density, outlet pressure, flow and friction (SI).
fn read_uncertain(store: &impl Parameters) -> Result<ParameterBox, String> {
    let density = interval(
        store,
        "density",
        "kg/m3",
        "density_lower",
        "density_upper",
        1.0,
    )?;
    positive("density_lower", density.lower, "kg/m3")?;
    let outlet_pressure = interval(
        store,
        "p_outlet",
        "MPa",
        "p_outlet_lower",
        "p_outlet_upper",
        1e6,
    )?;
    non_negative("p_outlet_lower", outlet_pressure.lower / 1e6, "MPa")?;
    let flow = interval(
        store,
        "flow",
        "m3/h",
        "flow_lower",
        "flow_upper",
        1.0 / 3600.0,
    )?;
    non_negative("flow_lower", flow.lower * 3600.0, "m3/h")?;
    let friction = interval(
        store,
        "friction",
        "MPa/m",
        "friction_lower",
        "friction_upper",
        1e6,
    )?;
    non_negative("friction_lower", friction.lower / 1e6, "MPa/m")?;
    Ok(ParameterBox {
        density,
        outlet_pressure,
        flow,
        friction,
    })
}

/// The pump's box: the stroke (`stroke`, s), the pressure drop, the changeover time and the
/// flow stall, checked against each other.
fn read_pump(store: &impl Parameters, stroke: f64, pressure_drop: f64) -> Result<PumpBox, String> {
    let changeover = interval(
        store,
        "changeover_time",
        "s",
        "changeover_time_lower",
        "changeover_time_upper",
        1.0,
    )?;
    non_negative("changeover_time_lower", changeover.lower, "s")?;
    if changeover.lower == 0.0 && changeover.upper > 0.0 {
        return Err(format!(
            "changeover_time_lower = 0 s with changeover_time_upper = {} s: an instantaneous changeover stops the flow at once, an unbounded plug force; give a positive lower end (or 0 for both: no changeover)",
            changeover.upper
        ));
    }
    if !(changeover.upper < stroke) {
        return Err(format!(
            "changeover_time_upper = {} s must be shorter than stroke_period = {stroke} s",
            changeover.upper
        ));
    }
    let flow_stall = interval(
        store,
        "flow_stall",
        "",
        "flow_stall_lower",
        "flow_stall_upper",
        1.0,
    )?;
    if !(flow_stall.lower >= 0.0 && flow_stall.upper <= 1.0) {
        return Err(format!(
            "flow_stall_lower = {}, flow_stall_upper = {}: the flow stall is a fraction of the flow and must lie in [0, 1]",
            flow_stall.lower, flow_stall.upper
        ));
    }
    Ok(PumpBox {
        stroke_period: stroke,
        pressure_drop,
        changeover,
        flow_stall,
    })
}

/// The force process's parameters.
struct Process {
    corr_time: f64,
    corr_cross: f64,
    sample_seed: u64,
    sample_modes: usize,
}

/// The force process of `bends` loads: correlation time and across the loads, the
/// sample's seed and modes.
fn read_process(store: &impl Parameters, bends: usize) -> Result<Process, String> {
    let r = |v: &str| store.real(v);
    let corr_time = positive("corr_time", r("corr_time")?, "s")?;
    let corr_cross = r("corr_cross")?;
    let lowest = -1.0 / (bends as f64 - 1.0);
    if !(corr_cross > lowest && corr_cross <= 1.0) {
        return Err(format!(
            "corr_cross = {corr_cross} must lie in ({lowest}, 1]"
        ));
    }
    let seed = store.integer("sample_seed")?;
    let modes = store.integer("sample_modes")?;
    if !(1..=200).contains(&modes) {
        return Err(format!("sample_modes = {modes} must lie in 1..200"));
    }
    Ok(Process {
        corr_time,
        corr_cross,
        sample_seed: seed as u32 as u64,
        sample_modes: modes as usize,
    })
}

/// The force model; the elbow thrust takes a known changeover (`pump` a point).
fn read_force_model(store: &impl Parameters, pump: &PumpBox) -> Result<ForceModel, String> {
    let force_model = match store.integer("force_model")? {
        0 => ForceModel::Section,
        1 => ForceModel::Elbow,
        x => {
            return Err(format!(
                "force_model = {x} must be 0 (section momentum balance) or 1 (elbow thrust)"
            ))
        }
    };
    if force_model == ForceModel::Elbow && !pump.is_point() {
        return Err(format!(
            "force_model = 1 (elbow thrust) takes the changeover as known: set changeover_time_lower = changeover_time_upper and flow_stall_lower = flow_stall_upper (now [{}, {}] s and [{}, {}]); the exact range over an uncertain changeover is derived for the section balance (force_model = 0) only",
            pump.changeover.lower, pump.changeover.upper, pump.flow_stall.lower, pump.flow_stall.upper
        ));
    }
    Ok(force_model)
}

#[cfg(test)]
mod tests {
    use super::*;
    use model_params::Named;

    /// The parameters from the start values with `settings` on top.
    fn with(settings: &[(&str, &str)]) -> Result<PipelineParams, String> {
        let mut all: Vec<(String, String)> = crate::starts::STARTS
            .iter()
            .map(|(n, v)| (n.to_string(), v.to_string()))
            .collect();
        all.extend(settings.iter().map(|(n, v)| (n.to_string(), v.to_string())));
        PipelineParams::from_parameters(&Named(all))
    }

    #[test]
    fn the_defaults_make_the_changeover_uncertain() {
        let p = PipelineParams::defaults();
        assert_eq!(
            (p.pump.changeover.lower, p.pump.changeover.upper),
            (0.2, 0.3)
        );
        assert_eq!(
            (p.pump.flow_stall.lower, p.pump.flow_stall.upper),
            (0.8, 1.0)
        );
        assert_eq!(p.pump.nominal().changeover, 0.25);
        assert!((p.pump.nominal().flow_stall - 0.9).abs() < 1e-15);
    }

    /// Bad ranges are refused with a message naming the parameter.
    #[test]
    fn bad_ranges_name_the_parameter() {
        let cases: &[(&[(&str, &str)], &str)] = &[
            (
                &[("changeover_time_lower", "0.35")],
                "changeover_time_lower = 0.35 s must not exceed changeover_time_upper = 0.3 s",
            ),
            (
                &[("flow_stall_lower", "1"), ("flow_stall_upper", "0.9")],
                "flow_stall_lower = 1 must not exceed flow_stall_upper = 0.9",
            ),
            (
                &[("density_lower", "2500")],
                "density_lower = 2500 kg/m3 must not exceed density_upper = 2450 kg/m3",
            ),
            (
                &[("changeover_time_lower", "-0.1")],
                "changeover_time_lower = -0.1 s must not be negative",
            ),
            (
                &[("flow_stall_lower", "-0.2")],
                "flow_stall_lower = -0.2, flow_stall_upper = 1: the flow stall is a fraction of the flow and must lie in [0, 1]",
            ),
            (
                &[("flow_stall_upper", "1.5")],
                "flow_stall_upper = 1.5: the flow stall",
            ),
            (&[("density_lower", "-5")], "density_lower = -5 kg/m3 must be positive"),
            (&[("flow_lower", "-5")], "flow_lower = -5 m3/h must not be negative"),
            (
                &[("changeover_time_upper", "2.5")],
                "changeover_time_upper = 2.5 s must be shorter than stroke_period = 2.2 s",
            ),
            (
                &[("changeover_time_lower", "0")],
                "changeover_time_lower = 0 s with changeover_time_upper = 0.3 s",
            ),
            (
                &[("force_model", "1")],
                "force_model = 1 (elbow thrust) takes the changeover as known",
            ),
            (&[("pressure_drop", "1.5")], "pressure_drop = 1.5 must lie in [0, 1]"),
        ];
        for (settings, want) in cases {
            let e = with(settings).unwrap_err();
            assert!(e.contains(want), "{settings:?}: {e}");
        }
        // the elbow thrust with a known changeover, and no changeover at all, are accepted
        let known = [
            ("force_model", "1"),
            ("changeover_time_lower", "0.25"),
            ("changeover_time_upper", "0.25"),
            ("flow_stall_lower", "0.9"),
            ("flow_stall_upper", "0.9"),
        ];
        assert!(with(&known).is_ok());
        let none = [
            ("changeover_time_lower", "0"),
            ("changeover_time_upper", "0"),
        ];
        let no_changeover = with(&none).unwrap();
        assert_eq!(
            no_changeover.pump.rate_range(2.1).map(|e| e.rate),
            [0.0, 0.0]
        );
    }
}
