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
    /// Rod masses m_1..m_{N+1} (kg): the turret and the boom's N sections (every joint
    /// array has N + 1 entries, index 0 the turret; [`BoomParams::sections`]).
    pub mass: Vec<f64>,
    /// Rod lengths l_1..l_{N+1} (m).
    pub length: Vec<f64>,
    /// Joint stiffnesses k_1..k_{N+1} (N·m/rad); k_1 unused (joint 1 disregarded).
    pub stiffness: Vec<f64>,
    /// Joint damping c_1..c_{N+1} (N·m·s/rad); c_1 unused; used with [`DampingModel::Joints`].
    pub damping: Vec<f64>,
    /// Which damping builds C.
    pub damping_model: DampingModel,
    /// Turntable radius d_1 (m), for I_1 = ½ m_1 d_1² only.
    pub turntable_radius: f64,
    /// Working pose: D-H joint angles (rad), index 0 = slew (unused in plane).
    pub pose: Vec<f64>,
    /// Admissible range of each joint angle (rad, lower and upper end; `pose_lower[1..]`,
    /// `pose_upper[1..]`): the working pose must lie within it.
    pub pose_range: Vec<(f64, f64)>,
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

/// The most sections a boom has (and the fewest): joint arrays have one entry more.
pub use model_params::SECTION_COUNTS as SECTIONS;

/// The number of joints of the boom in `p`: how many rod masses `m[1]`, `m[2]`, … it has
/// (the turret and the sections).
fn joints(p: &impl Parameters) -> Result<usize, String> {
    let n = (1..)
        .take_while(|i| p.value(&format!("m[{i}]")).is_some())
        .count();
    if !SECTIONS.contains(&n.saturating_sub(1)) {
        return Err(format!(
            "m[1..{n}]: a boom has {} to {} sections, so 4 to 8 rods (the turret and its sections)",
            SECTIONS.start(),
            SECTIONS.end()
        ));
    }
    Ok(n)
}

/// The array parameter `name[1..joints]`.
fn array(p: &impl Parameters, name: &str, joints: usize) -> Result<Vec<f64>, String> {
    (1..=joints)
        .map(|i| p.real(&format!("{name}[{i}]")))
        .collect()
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
        let n = joints(store)?;
        let p = BoomParams {
            mass: array(store, "m", n)?,
            length: array(store, "l", n)?,
            stiffness: array(store, "k", n)?,
            damping: array(store, "c", n)?,
            damping_model,
            turntable_radius: store.real("d1")?,
            pose: array(store, "pose", n)?
                .into_iter()
                .map(f64::to_radians)
                .collect(),
            pose_range: {
                let lower = array(store, "pose_lower", n)?;
                let upper = array(store, "pose_upper", n)?;
                lower
                    .iter()
                    .zip(&upper)
                    .map(|(lo, hi)| (lo.to_radians(), hi.to_radians()))
                    .collect()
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

    /// The boom's number of sections N (its joint arrays have N + 1 entries).
    pub fn sections(&self) -> usize {
        self.mass.len() - 1
    }

    /// Mass of sections 2..N+1 with the concrete in the line (kg): m_i + line_mass · l_i.
    /// `N` must be the boom's number of sections.
    pub fn section_masses<const N: usize>(&self) -> [f64; N] {
        assert_eq!(
            N,
            self.sections(),
            "section masses of a {}-section boom",
            self.sections()
        );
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
        let joints = self.mass.len();
        for (name, len) in [
            ("l", self.length.len()),
            ("k", self.stiffness.len()),
            ("c", self.damping.len()),
            ("pose", self.pose.len()),
            ("pose_lower", self.pose_range.len()),
        ] {
            if len != joints {
                return Err(format!(
                    "{name}[1..{len}] and m[1..{joints}]: every joint array has one entry per rod"
                ));
            }
        }
        if !SECTIONS.contains(&self.sections()) {
            return Err(format!(
                "m[1..{joints}]: a boom of {} sections; the model takes {} to {}",
                self.sections(),
                SECTIONS.start(),
                SECTIONS.end()
            ));
        }
        let positive = |name: &str, values: &[f64], unit: &str| {
            for (i, x) in values.iter().enumerate() {
                if !(*x > 0.0) || !x.is_finite() {
                    return Err(format!("{name}[{}] = {x} {unit} must be positive", i + 1));
                }
            }
            Ok(())
        };
        let non_negative = |name: &str, values: &[f64], unit: &str| {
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
                    "k[{}] = {k} N.m/rad must be positive: every joint 2..{} is held by its cylinder",
                    i + 1,
                    joints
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
        let channels = self.sections();
        let lower = -1.0 / (channels as f64 - 1.0);
        if !(self.corr_cross >= lower && self.corr_cross <= 1.0) {
            return Err(format!(
                "corr_cross = {} must lie in [{lower}, 1] (a uniform correlation matrix of {channels} channels is positive semi-definite only there)",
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
