//! The study's structure box: read from the Boom's parameters and checked against the
//! PipelineForce's density range, the settings that make one of its structures, the search
//! the study runs over it, and the box as a report says it. What every command that bounds
//! over the box shares (`structure`, `structure_study`, `envelope --structure`).

use crate::error::{Error, Result};
use crate::naming::{BOOM, PF};
use boom_model::params::{Alpha, BoomParams, DampingModel};
use boom_model::uncertain::{self, SearchOptions, StructureBox};
use cosim::fmu_cache::FmuCache;
use cosim::settings::Setting;
use cosim::ssp::SystemSpec;
use model_params::{Named, Parameters};

/// The search the study runs (the dense-grid test holds it against a grid).
pub fn search_options() -> SearchOptions {
    SearchOptions::default()
}

/// The structure box of the study's Boom (its `*_lower`/`*_upper` parameters), or an error
/// naming the parameter. The line's density range must be a point (the line's mass known,
/// the density's uncertainty in the load alone) or equal the PipelineForce's density range
/// (one concrete in line and load); where the PipelineForce's density is one value, the
/// line's mass is as given (its range collapsed to its midpoint, which `line_mass` holds).
pub fn structure_box(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
) -> Result<StructureBox> {
    structure_box_of(
        &crate::naming::component_settings(spec, cache, BOOM, overrides)?,
        &crate::naming::component_settings(spec, cache, PF, overrides)?,
    )
}

/// [`structure_box`] of the Boom's and the PipelineForce's settings.
pub fn structure_box_of(
    boom: &[(String, String)],
    pf: &[(String, String)],
) -> Result<StructureBox> {
    let boom = Named(boom.to_vec());
    let sections = BoomParams::from_parameters(&boom)
        .map_err(|e| Error::parameters(BOOM, e))?
        .sections();
    let b = StructureBox::from_parameters_of(&boom, sections)
        .map_err(|e| Error::parameters(BOOM, e))?;
    let pf = Named(pf.to_vec());
    let density = (
        pf.real("density_lower")
            .map_err(|e| Error::parameters(PF, e))?,
        pf.real("density_upper")
            .map_err(|e| Error::parameters(PF, e))?,
    );
    let (lo, hi) = b.line_density;
    let mut b = b;
    if lo < hi && density.0 == density.1 {
        // the load's density one value (as in the budget's rows): the line's mass as given,
        // at its range's midpoint
        let mid = 0.5 * (lo + hi);
        b.line_density = (mid, mid);
    } else if lo < hi && (lo, hi) != density {
        return Err(Error::Input(format!(
            "boom.line_density_lower/upper = {lo}..{hi} kg/m3 but pf.density_lower/upper = {}..{} kg/m3: one concrete fills the line and loads it; set the line's range equal to the load's, or to one value (the line's mass known)",
            density.0, density.1
        )));
    }
    Ok(b)
}

/// The settings that make the structure `p` of the box `structures` of the Boom `base`
/// (its line at `base_density`, kg/m³): `k[j]` scaled by the common and the joint's scale,
/// the dampers `c[j]` (or α of C = α M, as `damping_alpha`) by the damping scale,
/// `line_mass` by the density over `base_density`, and, where the box varies the density,
/// the PipelineForce's density range collapsed to it, and the Boom's structure ranges
/// collapsed to the structure. Only what differs from `base` is set (nothing for a known
/// box); the Boom they give is [`uncertain::apply`]'s.
pub fn structure_settings(
    base: &BoomParams,
    base_density: f64,
    structures: &StructureBox,
    p: &[f64],
) -> Vec<Setting> {
    let q = uncertain::apply(base, base_density, p)
        .expect("the nominal structure's modes are computed before its box is searched");
    let mut out = Vec::new();
    let mut set = |component: &str, name: String, value: f64| {
        out.push(Setting::new(component, name, value.to_string()));
    };
    let joints = base.sections() + 1;
    for j in 1..joints {
        if q.stiffness[j] != base.stiffness[j] {
            set(BOOM, format!("k[{}]", j + 1), q.stiffness[j]);
        }
    }
    match q.damping_model {
        DampingModel::Joints => {
            for j in 1..joints {
                if q.damping[j] != base.damping[j] {
                    set(BOOM, format!("c[{}]", j + 1), q.damping[j]);
                }
            }
        }
        // apply froze α (a first-mode ratio's, scaled): the FMU must not resolve the ratio
        // again at this structure
        DampingModel::MassProportional(Alpha::Given(alpha))
            if q.damping_model != base.damping_model =>
        {
            set(BOOM, "damping_ratio_target".into(), 0.0);
            set(BOOM, "damping_alpha".into(), alpha);
        }
        DampingModel::MassProportional(_) => {}
    }
    if q.line_mass != base.line_mass {
        set(BOOM, "line_mass".into(), q.line_mass);
    }
    let density = structures.density_index();
    if structures.free().contains(&density) {
        set(PF, "density_lower".into(), p[density]);
        set(PF, "density_upper".into(), p[density]);
    }
    if !structures.free().is_empty() {
        // the Boom of this structure is one structure: its ranges points (its own check at
        // initialisation then checks this boom, not the box around a scaled one)
        for i in 0..structures.dimensions() {
            let value = if i == density { p[density] } else { 1.0 };
            for end in ["lower", "upper"] {
                set(BOOM, structures.parameter(i, end), value);
            }
        }
    }
    out
}

/// True if `b` is the shipped box (the Boom's start values: the typical ranges) for its
/// boom's count: the shipped six-section box's common ranges, and every joint scale the
/// shipped one (the start values give every joint the same).
pub fn is_shipped(b: &StructureBox) -> bool {
    let Ok(six) = StructureBox::from_parameters(&model_params::Starts(boom_model::starts::STARTS))
    else {
        return false;
    };
    let joint = six.k_scale[0];
    six.k_scale.iter().all(|k| *k == joint)
        && *b
            == StructureBox {
                k_scale: vec![joint; b.sections()],
                ..six
            }
}

/// The box's free ranges, as the report says them (`stiffness_scale 0.9–1.1, …`).
pub fn describe_box(b: &StructureBox) -> String {
    let (names, ranges) = (b.names(), b.ranges());
    b.free()
        .iter()
        .map(|&i| {
            let unit = if i == b.density_index() {
                " kg/m³"
            } else {
                ""
            };
            format!("{} {}–{}{unit}", names[i], ranges[i].0, ranges[i].1)
        })
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shipped typical ranges are the shipped box for every count of sections (one
    /// joint scale per joint); a changed range is not.
    #[test]
    fn the_typical_ranges_are_the_shipped_box_of_any_count() {
        let six = StructureBox::from_parameters(&model_params::Starts(boom_model::starts::STARTS))
            .unwrap();
        assert!(is_shipped(&six));
        for n in [3, 4, 5, 7] {
            let b = StructureBox {
                k_scale: vec![six.k_scale[0]; n],
                ..six.clone()
            };
            assert!(is_shipped(&b), "{n} sections");
            let mut changed = b.clone();
            changed.k_scale[1] = (0.95, 1.05);
            assert!(!is_shipped(&changed), "{n} sections, k_scale[3] changed");
        }
        let mut narrower = six.clone();
        narrower.stiffness_scale = (0.95, 1.05);
        assert!(!is_shipped(&narrower));
    }
}
