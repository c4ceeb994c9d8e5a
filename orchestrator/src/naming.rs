//! The study's names for the system at hand.
//!
//! Every command that knows the boom speaks the FMI 2.0 names of the two FMUs: `pf.F_mid[2]`
//! … `pf.F_mid[7]` (the joint number), `boom.theta_upper[3]` (the rod), `boom.k[2]`. A system
//! of the FMI 3.0 FMUs (`target/systems/boom-pumping-fmi3.ssp`) holds the same values in
//! arrays counted from 1: `pf.F_mid[1]` … `[6]`, `boom.theta_upper[3]`, `boom.k[2]`. This
//! module is the one place that spells a study name for the system ([`Naming::variable`])
//! and reads the system's settings back in study names ([`component_settings`]). Where each
//! 2.0 run of indices starts comes from the model crates' `ARRAYS` tables, generated from
//! `modelDescription/*.xml` like the FMUs' own tables, so the two cannot disagree.
//!
//! Components of FMI 2.0 FMUs, and FMUs other than Boom and PipelineForce, keep their names.

use crate::error::{Error, Result};
use cosim::fmu_cache::FmuCache;
use cosim::settings::Setting;
use cosim::ssp::SystemSpec;
use fmi_description::FmiVersion;
use std::collections::HashMap;

/// The Boom's component name in the boom-pumping system (its FMI 2.0 and 3.0 systems alike).
pub const BOOM: &str = "boom";

/// The PipelineForce's component name in the boom-pumping system.
pub const PF: &str = "pf";

/// The Boom's switch of its bound outputs (off: a plain response).
pub const BOUNDS_ENABLED: &str = "bounds_enabled";

/// The PipelineForce's switch of its sampled load (off: the midpoint load).
pub const SAMPLE_ENABLED: &str = "sample_enabled";

/// The PipelineForce's seed of the sampled load.
pub const SAMPLE_SEED: &str = "sample_seed";

/// The PipelineForce's force table (a file; empty: the load model).
pub const FORCE_TABLE: &str = "force_table";

/// The force process's correlation time (s), a parameter of both components.
pub const CORR_TIME: &str = "corr_time";

/// The force process's correlation across the bends' loads, a parameter of both components.
pub const CORR_CROSS: &str = "corr_cross";

/// The load midpoints per bend (an array: the PipelineForce's outputs, the Boom's inputs).
pub const F_MID: &str = "F_mid";

/// The load radii per bend (an array: the PipelineForce's outputs, the Boom's inputs).
pub const F_RAD: &str = "F_rad";

/// The horizontal components of the load directions per bend (an array of both components).
pub const DIR_X: &str = "dir_x";

/// The vertical components of the load directions per bend (an array of both components).
pub const DIR_Z: &str = "dir_z";

/// `(base, first 2.0 index, count)` of every indexed run of an FMU's 2.0 description.
type Arrays = &'static [(&'static str, u32, usize)];

/// The 2.0 runs of an FMU of this project, by modelIdentifier.
fn arrays_of(model_identifier: &str) -> Option<Arrays> {
    match model_identifier {
        "Boom" => Some(boom_model::starts::ARRAYS),
        "PipelineForce" => Some(pipeline_force_model::starts::ARRAYS),
        _ => None,
    }
}

/// How the components of one system spell the study's names.
#[derive(Debug, Clone, Default)]
pub struct Naming {
    /// The components whose FMU is one of this project's, as FMI 3.0, and its arrays.
    fmi3: HashMap<String, Arrays>,
}

impl Naming {
    /// The naming of `spec`'s components (their FMUs loaded in `cache`).
    pub fn of(spec: &SystemSpec, cache: &FmuCache) -> Result<Naming> {
        let mut fmi3 = HashMap::new();
        for c in &spec.components {
            let md = &cache.loaded(&c.source)?.md;
            if md.fmi_version == FmiVersion::V3 {
                if let Some(arrays) = arrays_of(&md.model_identifier) {
                    fmi3.insert(c.name.clone(), arrays);
                }
            }
        }
        Ok(Naming { fmi3 })
    }

    /// `name` (a study name, `F_mid[2]`) as `component`'s FMU spells it (`F_mid[1]` in FMI
    /// 3.0). An index outside its run is an error naming it.
    pub fn variable(&self, component: &str, name: &str) -> Result<String> {
        let Some(arrays) = self.fmi3.get(component) else {
            return Ok(name.to_string());
        };
        let Some((base, index)) = split(name) else {
            return Ok(name.to_string());
        };
        match arrays.iter().find(|(b, _, _)| *b == base) {
            Some(&(_, k0, n)) if index >= k0 && ((index - k0) as usize) < n => {
                Ok(format!("{base}[{}]", index - k0 + 1))
            }
            Some(&(_, k0, n)) => Err(Error::Input(format!(
                "{component}.{name}: {base} runs from {base}[{k0}] to {base}[{}]",
                k0 as usize + n - 1
            ))),
            None => Ok(name.to_string()),
        }
    }

    /// `component.name` columns as the system spells them.
    pub fn columns(&self, names: &[String]) -> Result<Vec<String>> {
        names
            .iter()
            .map(|q| match q.split_once('.') {
                Some((c, n)) => Ok(format!("{c}.{}", self.variable(c, n)?)),
                None => Ok(q.clone()),
            })
            .collect()
    }

    /// `(component, variable, value)` settings as the system spells them.
    pub fn settings(&self, settings: &[Setting]) -> Result<Vec<Setting>> {
        settings
            .iter()
            .map(|s| {
                Ok(Setting::new(
                    s.component.clone(),
                    self.variable(&s.component, &s.variable)?,
                    s.value.clone(),
                ))
            })
            .collect()
    }

    /// A setting read from `component`'s FMU or system, in study names: a whole 3.0 array
    /// `k = "a b …"` becomes `k[1] = a`, `k[2] = b` … (from its 2.0 first index), an element
    /// `F_mid[1]` becomes `F_mid[2]`.
    pub fn study_settings(
        &self,
        component: &str,
        name: &str,
        value: &str,
    ) -> Vec<(String, String)> {
        let Some(arrays) = self.fmi3.get(component) else {
            return vec![(name.to_string(), value.to_string())];
        };
        let (base, element) = match split(name) {
            Some((b, i)) => (b, Some(i)),
            None => (name, None),
        };
        let Some(&(_, k0, _)) = arrays.iter().find(|(b, _, _)| *b == base) else {
            return vec![(name.to_string(), value.to_string())];
        };
        match element {
            Some(i) => vec![(format!("{base}[{}]", i + k0 - 1), value.to_string())],
            None => value
                .split_whitespace()
                .enumerate()
                .map(|(i, x)| (format!("{base}[{}]", k0 + i as u32), x.to_string()))
                .collect(),
        }
    }
}

/// `F_mid[2]` → (`F_mid`, 2); None for a name without one index.
fn split(name: &str) -> Option<(&str, u32)> {
    let (base, rest) = name.split_once('[')?;
    Some((base, rest.strip_suffix(']')?.parse().ok()?))
}

/// [`cosim::fmu_cache::component_settings`] in study names: `overrides` are given in study
/// names, and every setting comes back in them (see [`Naming::study_settings`]).
pub fn component_settings(
    spec: &SystemSpec,
    cache: &FmuCache,
    component: &str,
    overrides: &[Setting],
) -> Result<Vec<(String, String)>> {
    let naming = Naming::of(spec, cache)?;
    let system = naming.settings(overrides)?;
    Ok(
        cosim::fmu_cache::component_settings(spec, cache, component, &system)?
            .into_iter()
            .flat_map(|(n, v)| naming.study_settings(component, &n, &v))
            .collect(),
    )
}

/// A section count as a word in running text ("six"), the digits beyond nine.
pub fn count_word(n: usize) -> String {
    const WORDS: [&str; 10] = [
        "zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine",
    ];
    WORDS
        .get(n)
        .map_or_else(|| n.to_string(), |w| w.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fmi3() -> Naming {
        let mut n = Naming::default();
        n.fmi3
            .insert("pf".into(), pipeline_force_model::starts::ARRAYS);
        n.fmi3.insert("boom".into(), boom_model::starts::ARRAYS);
        n
    }

    #[test]
    fn the_variable_names_are_the_models() {
        let known = |starts: &[(&str, &str)], arrays: Arrays, name: &str| {
            starts.iter().any(|(n, _)| *n == name) || arrays.iter().any(|(b, _, _)| *b == name)
        };
        let boom = |n| known(boom_model::starts::STARTS, boom_model::starts::ARRAYS, n);
        let pf = |n| {
            known(
                pipeline_force_model::starts::STARTS,
                pipeline_force_model::starts::ARRAYS,
                n,
            )
        };
        assert!(boom(BOUNDS_ENABLED));
        for n in [SAMPLE_ENABLED, SAMPLE_SEED, FORCE_TABLE] {
            assert!(pf(n), "{n}");
        }
        for n in [CORR_TIME, CORR_CROSS, F_MID, F_RAD, DIR_X, DIR_Z] {
            assert!(boom(n) && pf(n), "{n}");
        }
    }

    #[test]
    fn study_names_map_to_array_elements_counted_from_one() {
        let n = fmi3();
        assert_eq!(n.variable("pf", "F_mid[2]").unwrap(), "F_mid[1]");
        assert_eq!(n.variable("pf", "F_mid[7]").unwrap(), "F_mid[6]");
        assert_eq!(
            n.variable("boom", "theta_upper[3]").unwrap(),
            "theta_upper[3]"
        );
        assert_eq!(n.variable("pf", "l[2]").unwrap(), "l[1]");
        assert_eq!(n.variable("boom", "l[2]").unwrap(), "l[2]");
        assert_eq!(n.variable("pf", "sample_seed").unwrap(), "sample_seed");
        assert_eq!(n.variable("other", "F_mid[2]").unwrap(), "F_mid[2]");
        let e = n.variable("pf", "F_mid[1]").unwrap_err().to_string();
        assert!(
            e.contains("pf.F_mid[1]: F_mid runs from F_mid[2] to F_mid[7]"),
            "{e}"
        );
        assert_eq!(
            Naming::default().variable("pf", "F_mid[2]").unwrap(),
            "F_mid[2]"
        );
    }

    #[test]
    fn settings_come_back_in_study_names() {
        let n = fmi3();
        assert_eq!(
            n.study_settings("pf", "l", "5 6 7"),
            [("l[2]", "5"), ("l[3]", "6"), ("l[4]", "7")]
                .map(|(a, b)| (a.to_string(), b.to_string()))
        );
        assert_eq!(
            n.study_settings("pf", "F_mid[1]", "3"),
            [("F_mid[2]".to_string(), "3".to_string())]
        );
        assert_eq!(
            n.study_settings("pf", "corr_time", "2"),
            [("corr_time".to_string(), "2".to_string())]
        );
        // a round trip through the system's spelling
        for name in ["F_mid[2]", "F_rad[7]", "l[4]", "section_angle[1]"] {
            let system = n.variable("pf", name).unwrap();
            assert_eq!(n.study_settings("pf", &system, "1")[0].0, name);
        }
    }
}
