//! The command line's settings and times as the engine takes them: `component.variable=value`
//! settings, lists of names, the run's start, stop and step.

use crate::error::{Error, Result};

/// A start value a run is given: the component, its variable and the value as text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Setting {
    /// The component's name in the system.
    pub component: String,
    /// The variable's name (`k[2]` for one element of an array).
    pub variable: String,
    /// The value as written (parsed by the variable's type when it is set).
    pub value: String,
}

impl Setting {
    /// The setting of `component.variable` to `value`.
    pub fn new(
        component: impl Into<String>,
        variable: impl Into<String>,
        value: impl Into<String>,
    ) -> Self {
        Self {
            component: component.into(),
            variable: variable.into(),
            value: value.into(),
        }
    }
}

/// Parses a `component.variable=value` setting (`--param`); the error quotes it.
///
/// ```
/// let s = cosim::settings::parse_setting("spring.k[2]=1.5e7").unwrap();
/// assert_eq!(s, cosim::settings::Setting::new("spring", "k[2]", "1.5e7"));
/// assert!(cosim::settings::parse_setting("no-component=1").is_err());
/// ```
pub fn parse_setting(s: &str) -> Result<Setting> {
    let bad = || Error::Setting(format!("--param {s:?}: expected component.variable=value"));
    let (lhs, value) = s.split_once('=').ok_or_else(bad)?;
    let (comp, var) = lhs.split_once('.').ok_or_else(bad)?;
    Ok(Setting::new(comp, var, value))
}

/// The names of a comma-separated list (`--output`), split at the commas outside brackets
/// (`a.y_mat[1,2]` is one name); blanks trimmed, empty names dropped.
///
/// ```
/// assert_eq!(cosim::settings::split_names("a.x, a.m[1,2],b.y[3]"), ["a.x", "a.m[1,2]", "b.y[3]"]);
/// ```
pub fn split_names(list: &str) -> Vec<String> {
    let mut out = Vec::new();
    let (mut depth, mut current) = (0usize, String::new());
    for ch in list.chars() {
        match ch {
            '[' => depth += 1,
            ']' => depth = depth.saturating_sub(1),
            ',' if depth == 0 => {
                out.push(std::mem::take(&mut current));
                continue;
            }
            _ => {}
        }
        current.push(ch);
    }
    out.push(current);
    out.into_iter()
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .collect()
}

/// Checks step and times; the error names the offending option.
pub fn check_times(start: f64, stop: f64, step: f64) -> Result<()> {
    if !(step > 0.0) || !step.is_finite() {
        return Err(Error::Setting(format!(
            "--step {step}: the communication step must be positive"
        )));
    }
    if !(stop > start) || !stop.is_finite() {
        return Err(Error::Setting(format!(
            "--stop-time {stop}: the stop time must be after the start time {start}"
        )));
    }
    Ok(())
}
