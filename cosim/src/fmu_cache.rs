//! The FMUs a process has opened, one import per file for many instances, and a
//! component's parameter settings as its instance receives them.

use crate::error::{Error, Result};
use crate::fmu::Fmu;
use crate::settings::Setting;
use crate::ssp::SystemSpec;
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

/// Cache of opened FMUs: one import per file, many instances.
#[derive(Debug, Default)]
pub struct FmuCache {
    fmus: HashMap<PathBuf, Arc<Fmu>>,
}

impl FmuCache {
    /// Opens every FMU of `spec` (so that instances can later be made from `&self`).
    pub fn preload(&mut self, spec: &SystemSpec) -> Result<()> {
        for c in &spec.components {
            self.get(&c.source)?;
        }
        Ok(())
    }

    /// An FMU opened before (see [`FmuCache::preload`]).
    pub fn loaded(&self, path: &std::path::Path) -> Result<Arc<Fmu>> {
        self.fmus
            .get(path)
            .cloned()
            .ok_or_else(|| Error::NotLoaded(path.display().to_string()))
    }

    /// The FMU at `path`, opened once.
    pub fn get(&mut self, path: &std::path::Path) -> Result<Arc<Fmu>> {
        if let Some(f) = self.fmus.get(path) {
            return Ok(f.clone());
        }
        let f = Fmu::open(path)?;
        self.fmus.insert(path.to_path_buf(), f.clone());
        Ok(f)
    }
}

/// Every parameter value of `component` as text, in the order they apply (later ones
/// win): the model description's start values, the system's parameter bindings, then the
/// `component.variable=value` overrides for it. This is what the component's instance
/// receives in a co-simulation, for code that calls a model's library directly.
pub fn component_settings(
    spec: &SystemSpec,
    cache: &FmuCache,
    component: &str,
    overrides: &[Setting],
) -> Result<Vec<(String, String)>> {
    let c = spec.component(component)?;
    let fmu = cache.loaded(&c.source)?;
    let mut out: Vec<(String, String)> = fmu
        .md
        .variables
        .iter()
        .filter_map(|v| Some((v.name.clone(), v.start.clone()?)))
        .collect();
    out.extend(
        c.parameters
            .iter()
            .map(|p| (p.name.clone(), p.value.clone())),
    );
    out.extend(
        overrides
            .iter()
            .filter(|s| s.component == component)
            .map(|s| (s.variable.clone(), s.value.clone())),
    );
    Ok(out)
}
