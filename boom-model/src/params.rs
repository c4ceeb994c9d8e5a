//! The Boom FMU's parameters, read from the FMI value store, and their checks.
//!
//! Defaults are the start values of `modelDescription/Boom.xml` (the paper's Tables 1–4
//! read as `../shared/design/paper-data.md` says); [`BoomParams::defaults`] returns them
//! without an FMU instance, for tests and the orchestrator. Values are read by variable
//! name from any [`Parameters`] source: the FMU's value store, the start values, or a
//! study's settings on top of them.

use model_params::{Parameters, Starts};

/// Which inertia model builds M.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MassModel {
    /// The paper's diagonal inertia: I_j = ⅓ m_j l_j² (rod about its end).
    PaperDiagonal,
    /// The consistent mass matrix of the planar chain about the working pose.
    Consistent,
}

/// Which damping builds C.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DampingModel {
    /// Joint dampers c_2..c_7 (N·m·s/rad) on the joint rotations: the chain of Table 3.
    Joints,
    /// Mass-proportional damping C = α M (paper section 2).
    MassProportional(Alpha),
}

/// Where α of C = α M comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Alpha {
    /// α itself (1/s).
    Given(f64),
    /// The first mode's damping ratio ζ₁: α = 2 ζ₁ ω₁, ω₁ the first undamped natural
    /// frequency (rad/s) at the pose.
    FirstModeRatio(f64),
}

/// How the six force channels share one ellipsoid.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coupling {
    /// One ellipsoid over all channels with the cross-correlation R_c (the paper).
    Joint,
    /// One ellipsoid per channel; the half-widths add.
    Independent,
}

/// Every parameter of the Boom FMU, in SI units except where stated.
#[derive(Debug, Clone, PartialEq)]
pub struct BoomParams {
    /// Rod masses m_1..m_7 (kg).
    pub mass: [f64; 7],
    /// Rod lengths l_1..l_7 (m).
    pub length: [f64; 7],
    /// Joint stiffnesses k_1..k_7 (N·m/rad); k_1 unused (joint 1 disregarded).
    pub stiffness: [f64; 7],
    /// Joint damping c_1..c_7 (N·m·s/rad); c_1 unused; used with [`DampingModel::Joints`].
    pub damping: [f64; 7],
    /// Which damping builds C.
    pub damping_model: DampingModel,
    /// Turntable radius d_1 (m), for I_1 = ½ m_1 d_1² only.
    pub turntable_radius: f64,
    /// Working pose: D-H joint angles (rad), index 0 = slew (unused in plane).
    pub pose: [f64; 7],
    /// Admissible range of each joint angle (rad, lower and upper end; `pose_lower[1..7]`,
    /// `pose_upper[1..7]`): the working pose must lie within it.
    pub pose_range: [(f64, f64); 7],
    /// Inertia model.
    pub mass_model: MassModel,
    /// Newmark β.
    pub beta: f64,
    /// Newmark γ.
    pub gamma: f64,
    /// Accept conditionally stable Newmark parameters.
    pub allow_conditional_stability: bool,
    /// Largest internal step (s).
    pub h_internal: f64,
    /// Correlation time ℓ of the force process (s).
    pub corr_time: f64,
    /// Uniform correlation between the force channels.
    pub corr_cross: f64,
    /// Ellipsoid coupling of the channels.
    pub coupling: Coupling,
    /// Compute bounds (false: midpoint and sample only).
    pub bounds_enabled: bool,
    /// Mass of the concrete in the delivery line per metre of sections 2..7 (kg/m).
    pub line_mass: f64,
    /// Include the geometric stiffness of gravity about the pose.
    pub gravity_stiffness: bool,
    /// Largest rotation bound for which the linear model is taken as valid (rad).
    pub validity_limit: f64,
}

/// The array parameter `name[1..7]`.
fn array(p: &impl Parameters, name: &str) -> Result<[f64; 7], String> {
    let mut out = [0.0; 7];
    for (i, x) in out.iter_mut().enumerate() {
        *x = p.real(&format!("{name}[{}]", i + 1))?;
    }
    Ok(out)
}

/// The damping model from `damping_model`, `damping_alpha` and `damping_ratio_target`;
/// errors name the parameter.
fn damping_model(store: &impl Parameters) -> Result<DampingModel, String> {
    let alpha = store.real("damping_alpha")?;
    let target = store.real("damping_ratio_target")?;
    if !(alpha >= 0.0) || !alpha.is_finite() {
        return Err(format!(
            "damping_alpha = {alpha} 1/s must not be negative (C = alpha M)"
        ));
    }
    if !(0.0..1.0).contains(&target) {
        return Err(format!(
            "damping_ratio_target = {target} must lie in [0, 1): a damping ratio of 1 or more is no vibration (0: use damping_alpha)"
        ));
    }
    match store.integer("damping_model")? {
        0 if alpha > 0.0 || target > 0.0 => Err(format!(
            "damping_alpha = {alpha} 1/s, damping_ratio_target = {target}: they set mass-proportional damping, which damping_model = 0 (joint dampers c) does not use; set damping_model = 1, or leave both 0"
        )),
        0 => Ok(DampingModel::Joints),
        1 if target > 0.0 && alpha > 0.0 => Err(format!(
            "damping_alpha = {alpha} 1/s and damping_ratio_target = {target} are both set: give one (damping_ratio_target = 0 uses damping_alpha)"
        )),
        1 if target > 0.0 => Ok(DampingModel::MassProportional(Alpha::FirstModeRatio(target))),
        1 if alpha > 0.0 => Ok(DampingModel::MassProportional(Alpha::Given(alpha))),
        1 => Err(
            "damping_model = 1 (C = alpha M) with damping_alpha = 0 and damping_ratio_target = 0 is an undamped boom: give damping_alpha > 0 (1/s) or damping_ratio_target in (0, 1)"
                .into(),
        ),
        x => Err(format!(
            "damping_model = {x} must be 0 (joint dampers c) or 1 (mass-proportional, C = alpha M)"
        )),
    }
}

impl BoomParams {
    /// Reads the parameters by name, checking each; the error names the variable.
    pub fn from_parameters(store: &impl Parameters) -> Result<BoomParams, String> {
        let mass_model = match store.integer("mass_model")? {
            0 => MassModel::PaperDiagonal,
            1 => MassModel::Consistent,
            x => {
                return Err(format!(
                    "mass_model = {x} must be 0 (paper) or 1 (consistent)"
                ))
            }
        };
        let coupling = match store.integer("coupling")? {
            0 => Coupling::Joint,
            1 => Coupling::Independent,
            x => {
                return Err(format!(
                    "coupling = {x} must be 0 (joint) or 1 (independent)"
                ))
            }
        };
        let damping_model = damping_model(store)?;
        let p = BoomParams {
            mass: array(store, "m")?,
            length: array(store, "l")?,
            stiffness: array(store, "k")?,
            damping: array(store, "c")?,
            damping_model,
            turntable_radius: store.real("d1")?,
            pose: array(store, "pose")?.map(f64::to_radians),
            pose_range: {
                let (lower, upper) = (array(store, "pose_lower")?, array(store, "pose_upper")?);
                std::array::from_fn(|i| (lower[i].to_radians(), upper[i].to_radians()))
            },
            mass_model,
            beta: store.real("beta")?,
            gamma: store.real("gamma")?,
            allow_conditional_stability: store.boolean("allow_conditional_stability")?,
            h_internal: store.real("h_internal")?,
            corr_time: store.real("corr_time")?,
            corr_cross: store.real("corr_cross")?,
            coupling,
            bounds_enabled: store.boolean("bounds_enabled")?,
            line_mass: store.real("line_mass")?,
            gravity_stiffness: store.boolean("gravity_stiffness")?,
            validity_limit: store.real("validity_limit")?.to_radians(),
        };
        p.check()?;
        Ok(p)
    }

    /// Mass of sections 2..7 with the concrete in the line (kg): m_i + line_mass · l_i.
    pub fn section_masses(&self) -> [f64; crate::DOF] {
        std::array::from_fn(|i| self.mass[i + 1] + self.line_mass * self.length[i + 1])
    }

    /// The defaults: the start values of the model description.
    pub fn defaults() -> BoomParams {
        BoomParams::from_parameters(&Starts(crate::starts::STARTS)).expect("start values are valid")
    }

    /// Checks every joint's range (`pose_lower[j]` ≤ `pose_upper[j]`, both finite) and that
    /// the working pose lies within it; the error names the joint, its angle and its range.
    pub fn check_pose(&self) -> Result<(), String> {
        // degrees as given (the radians' round trip rounded off), for the messages
        let deg = |x: f64| (x.to_degrees() * 1e9).round() / 1e9;
        for (i, (&rad, &(lower, upper))) in self.pose.iter().zip(&self.pose_range).enumerate() {
            let j = i + 1;
            let (q, lo, hi) = (deg(rad), deg(lower), deg(upper));
            if !lower.is_finite() || !upper.is_finite() || !(lower <= upper) {
                return Err(format!(
                    "joint {j}'s range pose_lower[{j}] = {lo} deg, pose_upper[{j}] = {hi} deg: the lower end must not be above the upper end (both finite)"
                ));
            }
            if !(rad >= lower && rad <= upper) {
                return Err(format!(
                    "pose[{j}] = {q} deg is outside joint {j}'s range [{lo}, {hi}] deg (pose_lower[{j}], pose_upper[{j}]): the boom does not work there"
                ));
            }
        }
        Ok(())
    }

    /// Checks signs and ranges (matrix definiteness is checked when M, C, K are built).
    pub fn check(&self) -> Result<(), String> {
        let positive = |name: &str, values: &[f64; 7], unit: &str| {
            for (i, x) in values.iter().enumerate() {
                if !(*x > 0.0) || !x.is_finite() {
                    return Err(format!("{name}[{}] = {x} {unit} must be positive", i + 1));
                }
            }
            Ok(())
        };
        let non_negative = |name: &str, values: &[f64; 7], unit: &str| {
            for (i, x) in values.iter().enumerate() {
                if !(*x >= 0.0) || !x.is_finite() {
                    return Err(format!(
                        "{name}[{}] = {x} {unit} must not be negative",
                        i + 1
                    ));
                }
            }
            Ok(())
        };
        positive("m", &self.mass, "kg")?;
        positive("l", &self.length, "m")?;
        non_negative("k", &self.stiffness, "N.m/rad")?;
        for (i, k) in self.stiffness.iter().enumerate().skip(1) {
            if !(*k > 0.0) {
                return Err(format!(
                    "k[{}] = {k} N.m/rad must be positive: every joint 2..7 is held by its cylinder",
                    i + 1
                ));
            }
        }
        non_negative("c", &self.damping, "N.m.s/rad")?;
        self.check_pose()?;
        if !(self.turntable_radius >= 0.0) {
            return Err(format!(
                "d1 = {} m must not be negative",
                self.turntable_radius
            ));
        }
        if !(self.line_mass >= 0.0) || !self.line_mass.is_finite() {
            return Err(format!(
                "line_mass = {} kg/m must not be negative (0 = empty line)",
                self.line_mass
            ));
        }
        if !(self.validity_limit > 0.0) || !self.validity_limit.is_finite() {
            return Err(format!(
                "validity_limit = {} deg must be positive",
                self.validity_limit.to_degrees()
            ));
        }
        crate::newmark::check_parameters(self.beta, self.gamma, self.allow_conditional_stability)?;
        if !(self.h_internal > 0.0) || !self.h_internal.is_finite() {
            return Err(format!(
                "h_internal = {} s must be positive",
                self.h_internal
            ));
        }
        if !(self.corr_time > 0.0) {
            return Err(format!("corr_time = {} s must be positive", self.corr_time));
        }
        let lower = -1.0 / (crate::BENDS as f64 - 1.0);
        if !(self.corr_cross >= lower && self.corr_cross <= 1.0) {
            return Err(format!(
                "corr_cross = {} must lie in [{lower}, 1] (a uniform correlation matrix of 6 channels is positive semi-definite only there)",
                self.corr_cross
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use model_params::Named;

    /// The defaults with `settings` over them.
    fn with(settings: &[(&str, &str)]) -> Result<BoomParams, String> {
        let mut named: Vec<(String, String)> = crate::starts::STARTS
            .iter()
            .map(|(n, v)| (n.to_string(), v.to_string()))
            .collect();
        named.extend(settings.iter().map(|(n, v)| (n.to_string(), v.to_string())));
        BoomParams::from_parameters(&Named(named))
    }

    #[test]
    fn a_pose_outside_its_joints_range_is_refused_by_name() {
        assert!(with(&[]).is_ok());
        assert_eq!(
            with(&[("pose[3]", "150")]).unwrap_err(),
            "pose[3] = 150 deg is outside joint 3's range [-90, 30] deg (pose_lower[3], pose_upper[3]): the boom does not work there"
        );
        // the ends themselves are inside
        assert!(with(&[("pose[2]", "85"), ("pose[3]", "-90")]).is_ok());
        assert!(with(&[("pose[2]", "85.0001")])
            .unwrap_err()
            .starts_with("pose[2] = 85.0001 deg"));
        assert!(with(&[("pose_upper[3]", "160"), ("pose[3]", "150")]).is_ok());
        assert!(with(&[("pose_lower[5]", "40")])
            .unwrap_err()
            .starts_with("joint 5's range pose_lower[5] = 40 deg, pose_upper[5] = 30 deg: the lower end must not be above"));
        assert!(with(&[("pose_upper[1]", "inf")])
            .unwrap_err()
            .starts_with("joint 1's range"));
    }
}
