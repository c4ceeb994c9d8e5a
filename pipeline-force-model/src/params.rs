//! The PipelineForce FMU's parameters, read from the value store, checked and converted to
//! SI units (the model description states pressures in MPa, flows in m³/h).

use crate::bends::{Pipe, BENDS};
use crate::interval::{Interval, ParameterBox};
use crate::pump::Pump;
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
    /// Pump timing and pulsation.
    pub pump: Pump,
    /// Box of uncertain concrete parameters.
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
    /// The defaults: the start values of the model description.
    pub fn defaults() -> PipelineParams {
        PipelineParams::from_parameters(&Starts(crate::starts::STARTS))
            .expect("start values are valid")
    }

    /// Reads the parameters by name and checks them; errors name the variable and value.
    pub fn from_parameters(store: &impl Parameters) -> Result<PipelineParams, String> {
        let r = |v: &str| store.real(v);
        let mut length = [0.0; BENDS];
        for (b, l) in length.iter_mut().enumerate() {
            *l = positive(&format!("l[{}]", b + 2), r(&format!("l[{}]", b + 2))?, "m")?;
        }
        let pipe = Pipe {
            length,
            diameter: positive("pipe_diameter", r("pipe_diameter")?, "m")?,
            inlet_length: non_negative("inlet_length", r("inlet_length")?, "m")?,
            inlet_rise: r("inlet_rise")?,
            bend_equivalent_length: non_negative(
                "bend_equivalent_length",
                r("bend_equivalent_length")?,
                "m",
            )?,
        };
        let stroke = positive("stroke_period", r("stroke_period")?, "s")?;
        let changeover = non_negative("changeover_time", r("changeover_time")?, "s")?;
        if !(changeover < stroke) {
            return Err(format!(
                "changeover_time = {changeover} s must be shorter than stroke_period = {stroke} s"
            ));
        }
        let pump = Pump {
            stroke_period: stroke,
            changeover,
            pressure_drop: r("pressure_drop")?,
            flow_stall: r("flow_stall")?,
        };
        let interval = |name: &str, unit: &str, lo: &str, hi: &str, scale: f64| {
            Interval::new(name, unit, r(lo)?, r(hi)?).map(|i| Interval {
                lower: i.lower * scale,
                upper: i.upper * scale,
            })
        };
        let density = interval("density", "kg/m3", "density_lower", "density_upper", 1.0)?;
        positive("density_lower", density.lower, "kg/m3")?;
        let outlet_pressure = interval("p_outlet", "MPa", "p_outlet_lower", "p_outlet_upper", 1e6)?;
        non_negative("p_outlet_lower", outlet_pressure.lower / 1e6, "MPa")?;
        let flow = interval("flow", "m3/h", "flow_lower", "flow_upper", 1.0 / 3600.0)?;
        non_negative("flow_lower", flow.lower * 3600.0, "m3/h")?;
        let friction = interval("friction", "MPa/m", "friction_lower", "friction_upper", 1e6)?;
        non_negative("friction_lower", friction.lower / 1e6, "MPa/m")?;
        let corr_time = positive("corr_time", r("corr_time")?, "s")?;
        let corr_cross = r("corr_cross")?;
        let lowest = -1.0 / (BENDS as f64 - 1.0);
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
        Ok(PipelineParams {
            pipe,
            pump,
            uncertain: ParameterBox {
                density,
                outlet_pressure,
                flow,
                friction,
            },
            corr_time,
            corr_cross,
            sample_seed: seed as u32 as u64,
            sample_enabled: store.boolean("sample_enabled")?,
            sample_modes: modes as usize,
            sample_horizon: non_negative("sample_horizon", r("sample_horizon")?, "s")?,
            force_table: store.string("force_table")?,
            table_rel_radius: non_negative("table_rel_radius", r("table_rel_radius")?, "")?,
            table_periodic: store.boolean("table_periodic")?,
            force_model: match store.integer("force_model")? {
                0 => ForceModel::Section,
                1 => ForceModel::Elbow,
                x => {
                    return Err(format!(
                        "force_model = {x} must be 0 (section momentum balance) or 1 (elbow thrust)"
                    ))
                }
            },
            radius_floor: non_negative("radius_floor", r("radius_floor")?, "N")?,
        })
    }
}
