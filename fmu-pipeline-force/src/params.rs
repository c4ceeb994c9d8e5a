//! The PipelineForce FMU's parameters, read from the value store, checked and converted to
//! SI units (the model description states pressures in MPa, flows in m³/h).

use crate::bends::{Pipe, BENDS};
use crate::interval::{Interval, ParameterBox};
use crate::pump::Pump;
use crate::variables::vr;
use fmi2_export::Store;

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
    /// Reads and checks the parameters; errors name the variable and value.
    pub fn from_store(store: &Store) -> Result<PipelineParams, String> {
        let r = |v: u32| store.real(v);
        let mut length = [0.0; BENDS];
        for (b, l) in length.iter_mut().enumerate() {
            *l = positive(&format!("l[{}]", b + 2), r(vr::L[b]), "m")?;
        }
        let pipe = Pipe {
            length,
            diameter: positive("pipe_diameter", r(vr::PIPE_DIAMETER), "m")?,
            inlet_length: non_negative("inlet_length", r(vr::INLET_LENGTH), "m")?,
            inlet_rise: r(vr::INLET_RISE),
            bend_equivalent_length: non_negative(
                "bend_equivalent_length",
                r(vr::BEND_EQUIVALENT_LENGTH),
                "m",
            )?,
        };
        let stroke = positive("stroke_period", r(vr::STROKE_PERIOD), "s")?;
        let changeover = non_negative("changeover_time", r(vr::CHANGEOVER_TIME), "s")?;
        if !(changeover < stroke) {
            return Err(format!(
                "changeover_time = {changeover} s must be shorter than stroke_period = {stroke} s"
            ));
        }
        let pump = Pump {
            stroke_period: stroke,
            changeover,
            pressure_drop: r(vr::PRESSURE_DROP),
            flow_stall: r(vr::FLOW_STALL),
        };
        let interval = |name: &str, unit: &str, lo: u32, hi: u32, scale: f64| {
            Interval::new(name, unit, r(lo), r(hi)).map(|i| Interval {
                lower: i.lower * scale,
                upper: i.upper * scale,
            })
        };
        let density = interval(
            "density",
            "kg/m3",
            vr::DENSITY_LOWER,
            vr::DENSITY_UPPER,
            1.0,
        )?;
        positive("density_lower", density.lower, "kg/m3")?;
        let outlet_pressure = interval(
            "p_outlet",
            "MPa",
            vr::P_OUTLET_LOWER,
            vr::P_OUTLET_UPPER,
            1e6,
        )?;
        non_negative("p_outlet_lower", outlet_pressure.lower / 1e6, "MPa")?;
        let flow = interval("flow", "m3/h", vr::FLOW_LOWER, vr::FLOW_UPPER, 1.0 / 3600.0)?;
        non_negative("flow_lower", flow.lower * 3600.0, "m3/h")?;
        let friction = interval(
            "friction",
            "MPa/m",
            vr::FRICTION_LOWER,
            vr::FRICTION_UPPER,
            1e6,
        )?;
        non_negative("friction_lower", friction.lower / 1e6, "MPa/m")?;
        let corr_time = positive("corr_time", r(vr::CORR_TIME), "s")?;
        let corr_cross = r(vr::CORR_CROSS);
        let lowest = -1.0 / (BENDS as f64 - 1.0);
        if !(corr_cross > lowest && corr_cross <= 1.0) {
            return Err(format!(
                "corr_cross = {corr_cross} must lie in ({lowest}, 1]"
            ));
        }
        let seed = store.integer(vr::SAMPLE_SEED);
        let modes = store.integer(vr::SAMPLE_MODES);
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
            sample_enabled: store.boolean(vr::SAMPLE_ENABLED),
            sample_modes: modes as usize,
            sample_horizon: non_negative("sample_horizon", r(vr::SAMPLE_HORIZON), "s")?,
            force_table: store.string(vr::FORCE_TABLE).to_string(),
            table_rel_radius: non_negative("table_rel_radius", r(vr::TABLE_REL_RADIUS), "")?,
            table_periodic: store.boolean(vr::TABLE_PERIODIC),
        })
    }
}
