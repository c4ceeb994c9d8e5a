//! Variable descriptions (generated from modelDescription.xml by `fmu-codegen`) and the
//! value store that the FMI layers and a model share.

use std::sync::Arc;

/// Base type of a scalar variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Kind {
    /// fmi2Real, fmi3Float64 (f64).
    Real,
    /// fmi2Integer, fmi3Int32 (i32).
    Integer,
    /// fmi2Boolean.
    Boolean,
    /// fmi2String.
    String,
}

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the environment before initialisation (or later if tunable).
    Parameter,
    /// Computed from parameters.
    CalculatedParameter,
    /// Set by the environment during the simulation.
    Input,
    /// Computed by the model.
    Output,
    /// Internal.
    Local,
    /// The independent variable (time).
    Independent,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialisation.
    Fixed,
    /// May change at event instants (for CS: between steps).
    Tunable,
    /// Changes at discrete instants.
    Discrete,
    /// Changes continuously.
    Continuous,
}

/// FMI 2.0 `initial` attribute (after applying the standard's defaults).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// Start value is the initial value.
    Exact,
    /// Start value is a guess.
    Approx,
    /// Computed during initialisation.
    Calculated,
}

/// Start value as written in the model description.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// No start value.
    None,
    /// Real start.
    Real(f64),
    /// Integer start.
    Integer(i32),
    /// Boolean start.
    Boolean(bool),
    /// String start.
    String(&'static str),
}

/// One scalar variable of the model description.
#[derive(Debug, Clone, Copy)]
pub struct VariableInfo {
    /// Variable name, e.g. `F_mid[3]`.
    pub name: &'static str,
    /// Value reference.
    pub vr: u32,
    /// Base type.
    pub kind: Kind,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Initial attribute.
    pub initial: Initial,
    /// Start value.
    pub start: Start,
    /// Lower limit (inclusive), if declared.
    pub min: Option<f64>,
    /// Upper limit (inclusive), if declared.
    pub max: Option<f64>,
}

/// A current value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Real value.
    Real(f64),
    /// Integer value.
    Integer(i32),
    /// Boolean value.
    Boolean(bool),
    /// String value.
    String(String),
}

impl Value {
    fn from_start(v: &VariableInfo) -> Value {
        match (v.kind, v.start) {
            (_, Start::Real(x)) => Value::Real(x),
            (_, Start::Integer(x)) => Value::Integer(x),
            (_, Start::Boolean(x)) => Value::Boolean(x),
            (_, Start::String(x)) => Value::String(x.to_string()),
            (Kind::Real, Start::None) => Value::Real(0.0),
            (Kind::Integer, Start::None) => Value::Integer(0),
            (Kind::Boolean, Start::None) => Value::Boolean(false),
            (Kind::String, Start::None) => Value::String(String::new()),
        }
    }
}

impl Value {
    /// A String value for an FMI getter, as a C string kept in `buffer` (valid until the
    /// buffer is cleared: FMI allows the pointers to die with the next call); any other
    /// value gives the empty string.
    pub fn as_c_string(&self, buffer: &mut Vec<std::ffi::CString>) -> *const std::ffi::c_char {
        let s = match self {
            Value::String(s) => s.as_str(),
            _ => "",
        };
        buffer.push(crate::logger::to_cstring(s));
        buffer
            .last()
            .map(|s| s.as_ptr())
            .unwrap_or(std::ptr::null())
    }

    /// A String value from an FMI setter's C string; the error (`= NULL is not a string`,
    /// `is not valid UTF-8`) follows the variable's name in the message.
    ///
    /// # Safety
    /// `p` null or a NUL-terminated string.
    pub unsafe fn from_c_string(p: *const std::ffi::c_char) -> Result<Value, String> {
        if p.is_null() {
            return Err("= NULL is not a string".to_string());
        }
        // SAFETY: per the caller.
        unsafe { std::ffi::CStr::from_ptr(p) }
            .to_str()
            .map(|s| Value::String(s.to_string()))
            .map_err(|_| "is not valid UTF-8".to_string())
    }
}

/// The text of a C string argument (`None` for NULL or text that is not UTF-8).
///
/// # Safety
/// `p` null or a NUL-terminated string that outlives `'a`.
pub unsafe fn c_str<'a>(p: *const std::ffi::c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: per the caller.
        unsafe { std::ffi::CStr::from_ptr(p) }.to_str().ok()
    }
}

/// A slice from a C array of `n` elements (`None` for NULL with `n > 0`).
///
/// # Safety
/// `p` null or holding `n` elements that outlive `'a`.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    match n {
        0 => Some(&[]),
        _ if p.is_null() => None,
        // SAFETY: per the caller.
        _ => Some(unsafe { std::slice::from_raw_parts(p, n) }),
    }
}

/// Largest value reference served by the direct tables of [`Index`] (larger ones are
/// looked up by binary search).
const DENSE_VR_LIMIT: u32 = 1 << 16;

/// Lookup from (kind, value reference), and from name, to position in the variable table.
/// Value references up to `DENSE_VR_LIMIT` are found in a direct table per kind (one load:
/// the recording of every output reads 126 values per step), the others by binary search.
#[derive(Debug)]
struct Index {
    sorted: Vec<(Kind, u32, usize)>,
    /// dense[kind][vr] = position + 1, or 0 where the kind has no such reference.
    dense: [Vec<u32>; 4],
    by_name: std::collections::HashMap<&'static str, usize>,
}

fn kind_index(kind: Kind) -> usize {
    match kind {
        Kind::Real => 0,
        Kind::Integer => 1,
        Kind::Boolean => 2,
        Kind::String => 3,
    }
}

impl Index {
    fn new(vars: &'static [VariableInfo]) -> Index {
        let mut sorted: Vec<(Kind, u32, usize)> = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.kind, v.vr, i))
            .collect();
        sorted.sort();
        let mut dense: [Vec<u32>; 4] = Default::default();
        for &(kind, vr, pos) in sorted.iter().filter(|(_, vr, _)| *vr < DENSE_VR_LIMIT) {
            let table = &mut dense[kind_index(kind)];
            if table.len() <= vr as usize {
                table.resize(vr as usize + 1, 0);
            }
            table[vr as usize] = pos as u32 + 1;
        }
        let by_name = vars.iter().enumerate().map(|(i, v)| (v.name, i)).collect();
        Index {
            sorted,
            dense,
            by_name,
        }
    }

    fn find(&self, kind: Kind, vr: u32) -> Option<usize> {
        if vr < DENSE_VR_LIMIT {
            return match self.dense[kind_index(kind)].get(vr as usize) {
                Some(&p) if p > 0 => Some(p as usize - 1),
                _ => None,
            };
        }
        self.sorted
            .binary_search_by(|(k, r, _)| (*k, *r).cmp(&(kind, vr)))
            .ok()
            .map(|p| self.sorted[p].2)
    }
}

/// The current values of all variables of one instance, initialised from the start values.
///
/// The FMI layer writes parameters and inputs into it (after checking the standard's rules);
/// the model reads them and writes its outputs. Accessors by value reference panic on a
/// reference that the model description does not declare: that is a bug in the model code,
/// and the instance shell turns the panic into the version's Fatal status.
#[derive(Debug, Clone)]
pub struct Store {
    vars: &'static [VariableInfo],
    index: Arc<Index>,
    values: Vec<Value>,
    changed: bool,
}

impl Store {
    /// A store holding every variable's start value.
    pub fn new(vars: &'static [VariableInfo]) -> Store {
        Store {
            vars,
            index: Arc::new(Index::new(vars)),
            values: vars.iter().map(Value::from_start).collect(),
            changed: true,
        }
    }

    /// Replaces the start values of the parameters and inputs named in `starts` (text, read
    /// as each variable's type): a packaged FMU's ([`crate::packaged`]). An unknown name, a
    /// variable of another causality, text that is not a value of its type or a value
    /// beyond the variable's limits is refused by name.
    pub fn apply_starts(&mut self, starts: &[(String, String)]) -> Result<(), String> {
        for (name, text) in starts {
            let file = model_params::packaged::FILE;
            let (pos, v) = self
                .vars
                .iter()
                .enumerate()
                .find(|(_, v)| v.name == name)
                .ok_or_else(|| format!("{file}: {name}: the model has no such variable"))?;
            if !matches!(v.causality, Causality::Parameter | Causality::Input) {
                return Err(format!(
                    "{file}: {name} is not a parameter or an input (it has no start value to give)"
                ));
            }
            let bad = || format!("{file}: {name} = {text:?} is not a {:?} value", v.kind);
            let in_limits = |x: f64| {
                let (lo, hi) = (
                    v.min.unwrap_or(f64::NEG_INFINITY),
                    v.max.unwrap_or(f64::INFINITY),
                );
                if (lo..=hi).contains(&x) {
                    Ok(())
                } else {
                    Err(format!(
                        "{file}: {name} = {x} is outside its limits [{lo}, {hi}]"
                    ))
                }
            };
            self.values[pos] = match v.kind {
                Kind::Real => {
                    let x = text
                        .parse()
                        .ok()
                        .filter(|x: &f64| x.is_finite())
                        .ok_or_else(bad)?;
                    in_limits(x)?;
                    Value::Real(x)
                }
                Kind::Integer => {
                    let x: i32 = text.parse().map_err(|_| bad())?;
                    in_limits(x as f64)?;
                    Value::Integer(x)
                }
                Kind::Boolean => match text.as_str() {
                    "true" | "1" => Value::Boolean(true),
                    "false" | "0" => Value::Boolean(false),
                    _ => return Err(bad()),
                },
                Kind::String => Value::String(text.clone()),
            };
        }
        Ok(())
    }

    /// The variable table.
    pub fn variables(&self) -> &'static [VariableInfo] {
        self.vars
    }

    /// Position of the variable with this kind and value reference.
    pub fn position(&self, kind: Kind, vr: u32) -> Option<usize> {
        self.index.find(kind, vr)
    }

    /// Value at a position.
    pub fn value_at(&self, pos: usize) -> &Value {
        &self.values[pos]
    }

    /// Replaces the value at a position (no checks: the FMI layer checks before calling).
    pub fn put_at(&mut self, pos: usize, value: Value) {
        self.values[pos] = value;
        self.changed = true;
    }

    /// True if a value was written since the last [`Store::clear_changed`].
    pub fn changed(&self) -> bool {
        self.changed
    }

    /// Marks the current values as seen by the model.
    pub fn clear_changed(&mut self) {
        self.changed = false;
    }

    fn pos(&self, kind: Kind, vr: u32) -> usize {
        self.index
            .find(kind, vr)
            .unwrap_or_else(|| panic!("model code uses undeclared {kind:?} value reference {vr}"))
    }

    /// Name of the variable with this real value reference (for messages).
    pub fn name_of(&self, kind: Kind, vr: u32) -> &'static str {
        self.vars[self.pos(kind, vr)].name
    }

    /// Real value by value reference.
    pub fn real(&self, vr: u32) -> f64 {
        match self.values[self.pos(Kind::Real, vr)] {
            Value::Real(x) => x,
            _ => unreachable!("index maps Real references to Real values"),
        }
    }

    /// Integer value by value reference.
    pub fn integer(&self, vr: u32) -> i32 {
        match self.values[self.pos(Kind::Integer, vr)] {
            Value::Integer(x) => x,
            _ => unreachable!("index maps Integer references to Integer values"),
        }
    }

    /// Boolean value by value reference.
    pub fn boolean(&self, vr: u32) -> bool {
        match self.values[self.pos(Kind::Boolean, vr)] {
            Value::Boolean(x) => x,
            _ => unreachable!("index maps Boolean references to Boolean values"),
        }
    }

    /// String value by value reference.
    pub fn string(&self, vr: u32) -> &str {
        match &self.values[self.pos(Kind::String, vr)] {
            Value::String(x) => x,
            _ => unreachable!("index maps String references to String values"),
        }
    }

    /// Writes a real output (does not mark the store changed: outputs are the model's own).
    pub fn set_real(&mut self, vr: u32, x: f64) {
        let p = self.pos(Kind::Real, vr);
        self.values[p] = Value::Real(x);
    }

    /// Real value at a position from [`Store::position`] (a model resolves the positions of
    /// what it reads every step once, instead of looking each reference up again).
    pub fn real_at(&self, pos: usize) -> f64 {
        match self.values[pos] {
            Value::Real(x) => x,
            _ => panic!("model code reads position {pos} as Real: it is not"),
        }
    }

    /// Writes a real output at a position from [`Store::position`] (does not mark the store
    /// changed).
    pub fn set_real_at(&mut self, pos: usize, x: f64) {
        match &mut self.values[pos] {
            Value::Real(v) => *v = x,
            _ => panic!("model code writes position {pos} as Real: it is not"),
        }
    }

    /// Writes a boolean output (does not mark the store changed).
    pub fn set_boolean(&mut self, vr: u32, x: bool) {
        let p = self.pos(Kind::Boolean, vr);
        self.values[p] = Value::Boolean(x);
    }
}

/// The store's current values by variable name: how the model crates read their
/// parameters in an FMU instance.
impl model_params::Parameters for Store {
    fn value(&self, name: &str) -> Option<model_params::Value> {
        let pos = *self.index.by_name.get(name)?;
        Some(match &self.values[pos] {
            Value::Real(x) => model_params::Value::Real(*x),
            Value::Integer(x) => model_params::Value::Integer(*x),
            Value::Boolean(x) => model_params::Value::Boolean(*x),
            Value::String(x) => model_params::Value::Text(x.clone()),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn var(name: &'static str, kind: Kind, vr: u32) -> VariableInfo {
        VariableInfo {
            name,
            vr,
            kind,
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Initial::Calculated,
            start: Start::None,
            min: None,
            max: None,
        }
    }

    /// A packaged FMU's start values replace the parameters' and refuse an unknown name, an
    /// output, text of the wrong type and a value beyond a limit.
    #[test]
    fn packaged_start_values_are_checked_by_name() {
        let parameter = |name, kind, vr, max| VariableInfo {
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Initial::Exact,
            start: Start::Real(1.0),
            max,
            ..var(name, kind, vr)
        };
        let vars: &'static [VariableInfo] = Box::leak(Box::new([
            parameter("m[2]", Kind::Real, 2, None),
            parameter("n", Kind::Integer, 3, Some(10.0)),
            var("y", Kind::Real, 9),
        ]));
        let starts = |pairs: &[(&str, &str)]| -> Vec<(String, String)> {
            pairs
                .iter()
                .map(|(n, v)| (n.to_string(), v.to_string()))
                .collect()
        };
        let mut store = Store::new(vars);
        store
            .apply_starts(&starts(&[("m[2]", "5000.5"), ("n", "4")]))
            .unwrap();
        assert_eq!((store.real(2), store.integer(3)), (5000.5, 4));
        for (pairs, want) in [
            (vec![("m[9]", "1")], "start-values.txt: m[9]: the model has no such variable"),
            (
                vec![("y", "1")],
                "start-values.txt: y is not a parameter or an input (it has no start value to give)",
            ),
            (vec![("m[2]", "heavy")], "start-values.txt: m[2] = \"heavy\" is not a Real value"),
            (vec![("m[2]", "inf")], "start-values.txt: m[2] = \"inf\" is not a Real value"),
            (vec![("n", "11")], "start-values.txt: n = 11 is outside its limits [-inf, 10]"),
        ] {
            assert_eq!(Store::new(vars).apply_starts(&starts(&pairs)).unwrap_err(), want);
        }
    }

    /// The direct tables and the binary search find the same positions: per kind (a Real
    /// and an Integer may share a reference), beyond the direct tables' limit, and nothing
    /// for an undeclared reference.
    #[test]
    fn lookup_by_kind_and_reference() {
        let vars: &'static [VariableInfo] = Box::leak(Box::new([
            var("a", Kind::Real, 7),
            var("b", Kind::Integer, 7),
            var("c", Kind::Real, 0),
            var("d", Kind::Boolean, DENSE_VR_LIMIT + 5),
            var("e", Kind::String, 3),
        ]));
        let index = Index::new(vars);
        assert_eq!(index.find(Kind::Real, 7), Some(0));
        assert_eq!(index.find(Kind::Integer, 7), Some(1));
        assert_eq!(index.find(Kind::Real, 0), Some(2));
        assert_eq!(index.find(Kind::Boolean, DENSE_VR_LIMIT + 5), Some(3));
        assert_eq!(index.find(Kind::String, 3), Some(4));
        for (kind, vr) in [
            (Kind::Real, 3),
            (Kind::Real, 8),
            (Kind::Boolean, 7),
            (Kind::Integer, u32::MAX),
            (Kind::String, 0),
        ] {
            assert_eq!(index.find(kind, vr), None, "{kind:?} {vr}");
        }
    }
}
