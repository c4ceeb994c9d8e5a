//! Build-time reader of the project's own `modelDescription/*.xml` files.
//!
//! The XML is the single source of truth for variable names, value references, causality,
//! variability and start values. A model crate's `build.rs` calls [`generate`], which parses
//! the file strictly (unknown causality, duplicate names or value references, a missing start
//! value where FMI 2.0 requires one are build errors) and writes a Rust file with
//! `MODEL_IDENTIFIER`, `GUID`, the `VARIABLES` table (for `fmi2-export`) and a `vr` module of
//! named value-reference constants. Array-like names `x[i]` become one `[u32; n]` constant
//! `X` in index order (indices must be contiguous); scalars become `u32` constants.
//! [`generate_starts`] writes the start values and the indexed runs for the model crates;
//! [`fmi3::generate_fmi3`] the FMI 3.0 table (for `fmi3-export`), checked against the 2.0 file.

pub mod fmi3;

use serde::Deserialize;
use std::collections::{BTreeMap, HashSet};
use std::fmt::Write as _;
use std::path::Path;

/// The subset of `fmiModelDescription` this project writes.
#[derive(Debug, Deserialize)]
pub struct ModelDescription {
    /// FMI version, must be "2.0".
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    /// Model name.
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// Instantiation token checked by `fmi2Instantiate`.
    #[serde(rename = "@guid")]
    pub guid: String,
    /// Co-simulation capabilities (required: the project exports CS only).
    #[serde(rename = "CoSimulation")]
    pub co_simulation: CoSimulation,
    /// The variables.
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
}

/// `<CoSimulation>` element.
#[derive(Debug, Deserialize)]
pub struct CoSimulation {
    /// Name of the shared library and prefix of nothing (FMI 2.0 CS symbols are unprefixed).
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
}

/// `<ModelVariables>` element.
#[derive(Debug, Deserialize)]
pub struct ModelVariables {
    /// The scalar variables in file order (their 1-based position is the ModelStructure index).
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

/// One `<ScalarVariable>`.
#[derive(Debug, Deserialize)]
pub struct ScalarVariable {
    /// Variable name.
    #[serde(rename = "@name")]
    pub name: String,
    /// Value reference.
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// Causality (FMI 2.0 default "local").
    #[serde(rename = "@causality", default)]
    pub causality: Option<String>,
    /// Variability (FMI 2.0 default "continuous").
    #[serde(rename = "@variability", default)]
    pub variability: Option<String>,
    /// Initial attribute, if given.
    #[serde(rename = "@initial", default)]
    pub initial: Option<String>,
    /// Real type element.
    #[serde(rename = "Real", default)]
    pub real: Option<TypeAttributes>,
    /// Integer type element.
    #[serde(rename = "Integer", default)]
    pub integer: Option<TypeAttributes>,
    /// Boolean type element.
    #[serde(rename = "Boolean", default)]
    pub boolean: Option<TypeAttributes>,
    /// String type element.
    #[serde(rename = "String", default)]
    pub string: Option<TypeAttributes>,
}

/// Attributes of the type element that the code uses.
#[derive(Debug, Deserialize)]
pub struct TypeAttributes {
    /// Start value as written.
    #[serde(rename = "@start", default)]
    pub start: Option<String>,
    /// Lower limit (Real, Integer).
    #[serde(rename = "@min", default)]
    pub min: Option<String>,
    /// Upper limit (Real, Integer).
    #[serde(rename = "@max", default)]
    pub max: Option<String>,
}

/// Parses and checks a model description; the error names the offending variable.
pub fn parse(xml: &str) -> Result<ModelDescription, String> {
    let md: ModelDescription =
        serde_xml_rs::from_str(xml).map_err(|e| format!("malformed modelDescription: {e}"))?;
    check(&md)?;
    Ok(md)
}

fn type_of(v: &ScalarVariable) -> Result<(&'static str, &TypeAttributes), String> {
    let found: Vec<(&'static str, &TypeAttributes)> = [
        ("Real", v.real.as_ref()),
        ("Integer", v.integer.as_ref()),
        ("Boolean", v.boolean.as_ref()),
        ("String", v.string.as_ref()),
    ]
    .into_iter()
    .filter_map(|(n, t)| t.map(|t| (n, t)))
    .collect();
    match found.as_slice() {
        [one] => Ok(*one),
        _ => Err(format!(
            "variable {}: exactly one of Real, Integer, Boolean, String is required",
            v.name
        )),
    }
}

fn check(md: &ModelDescription) -> Result<(), String> {
    if md.fmi_version != "2.0" {
        return Err(format!("fmiVersion {} is not 2.0", md.fmi_version));
    }
    let mut names = HashSet::new();
    let mut vrs = HashSet::new();
    for v in &md.model_variables.variables {
        if !names.insert(v.name.as_str()) {
            return Err(format!("duplicate variable name {}", v.name));
        }
        if !vrs.insert(v.value_reference) {
            return Err(format!(
                "variable {}: duplicate valueReference {}",
                v.name, v.value_reference
            ));
        }
        let (ty, attrs) = type_of(v)?;
        let causality = v.causality.as_deref().unwrap_or("local");
        let variability = v.variability.as_deref().unwrap_or("continuous");
        match (causality, variability) {
            ("parameter" | "calculatedParameter", "fixed" | "tunable")
            | ("input", "continuous" | "discrete")
            | ("output", "continuous" | "discrete")
            | ("local", _) => {}
            _ => {
                return Err(format!(
                    "variable {}: causality {causality} with variability {variability} is not supported",
                    v.name
                ))
            }
        }
        if ty != "Real" && variability == "continuous" {
            return Err(format!("variable {}: {ty} cannot be continuous", v.name));
        }
        let needs_start = matches!(causality, "parameter" | "input");
        if needs_start && attrs.start.is_none() {
            return Err(format!(
                "variable {}: a {causality} needs a start value",
                v.name
            ));
        }
        if v.initial.as_deref() == Some("calculated") && attrs.start.is_some() {
            return Err(format!(
                "variable {}: initial=calculated must not have a start value",
                v.name
            ));
        }
    }
    Ok(())
}

fn rust_literal(ty: &str, start: Option<&str>, name: &str) -> Result<String, String> {
    let Some(s) = start else {
        return Ok("Start::None".into());
    };
    Ok(match ty {
        "Real" => {
            let x: f64 = s
                .parse()
                .map_err(|_| format!("variable {name}: start {s} is not a real"))?;
            format!("Start::Real({x:?})")
        }
        "Integer" => {
            let x: i32 = s
                .parse()
                .map_err(|_| format!("variable {name}: start {s} is not an integer"))?;
            format!("Start::Integer({x})")
        }
        "Boolean" => match s {
            "true" | "1" => "Start::Boolean(true)".into(),
            "false" | "0" => "Start::Boolean(false)".into(),
            _ => return Err(format!("variable {name}: start {s} is not a boolean")),
        },
        _ => format!("Start::String({s:?})"),
    })
}

fn limit(s: &Option<String>, name: &str) -> Result<String, String> {
    match s {
        None => Ok("None".into()),
        Some(s) => {
            let x: f64 = s
                .parse()
                .map_err(|_| format!("variable {name}: limit {s} is not a number"))?;
            Ok(format!("Some({x:?})"))
        }
    }
}

fn pascal(s: &str) -> String {
    let mut out = String::new();
    for part in s.split('_') {
        let mut c = part.chars();
        if let Some(f) = c.next() {
            out.extend(f.to_uppercase());
            out.push_str(c.as_str());
        }
    }
    out
}

/// Splits `x[3]` into (`x`, Some(3)); a plain name into (name, None).
fn split_index(name: &str) -> Result<(&str, Option<u32>), String> {
    match name.find('[') {
        None => Ok((name, None)),
        Some(p) => {
            let idx = name[p + 1..]
                .strip_suffix(']')
                .and_then(|i| i.parse().ok())
                .ok_or_else(|| format!("variable {name}: malformed array index"))?;
            Ok((&name[..p], Some(idx)))
        }
    }
}

/// Generates the Rust source for a parsed model description.
pub fn rust_source(md: &ModelDescription) -> Result<String, String> {
    let mut src = String::new();
    let w = &mut src;
    writeln!(
        w,
        "// Generated by fmu-codegen from the model description. Do not edit."
    )
    .unwrap();
    writeln!(
        w,
        "use fmu_export::{{Causality, Initial, Kind, Start, VariableInfo, Variability}};"
    )
    .unwrap();
    writeln!(w, "/// modelIdentifier of the FMU.").unwrap();
    writeln!(
        w,
        "pub const MODEL_IDENTIFIER: &str = {:?};",
        md.co_simulation.model_identifier
    )
    .unwrap();
    writeln!(w, "/// Model name.").unwrap();
    writeln!(w, "pub const MODEL_NAME: &str = {:?};", md.model_name).unwrap();
    writeln!(
        w,
        "/// Instantiation token (guid) that fmi2Instantiate must receive."
    )
    .unwrap();
    writeln!(w, "pub const GUID: &str = {:?};", md.guid).unwrap();
    writeln!(
        w,
        "/// Every variable of the model description, in file order."
    )
    .unwrap();
    writeln!(w, "pub static VARIABLES: &[VariableInfo] = &[").unwrap();
    let mut groups: BTreeMap<String, Vec<(u32, u32)>> = BTreeMap::new();
    for v in &md.model_variables.variables {
        let (ty, attrs) = type_of(v)?;
        let causality = pascal(v.causality.as_deref().unwrap_or("local"));
        let variability = pascal(v.variability.as_deref().unwrap_or("continuous"));
        let initial = match v.initial.as_deref() {
            Some(i) => pascal(i),
            None if attrs.start.is_some() => "Exact".into(),
            None => "Calculated".into(),
        };
        writeln!(
            w,
            "    VariableInfo {{ name: {:?}, vr: {}, kind: Kind::{ty}, causality: Causality::{causality}, variability: Variability::{variability}, initial: Initial::{initial}, start: {}, min: {}, max: {} }},",
            v.name,
            v.value_reference,
            rust_literal(ty, attrs.start.as_deref(), &v.name)?,
            limit(&attrs.min, &v.name)?,
            limit(&attrs.max, &v.name)?,
        )
        .unwrap();
        let (base, idx) = split_index(&v.name)?;
        groups
            .entry(base.to_string())
            .or_default()
            .push((idx.unwrap_or(0), v.value_reference));
        if idx.is_none() && groups[base].len() > 1 {
            return Err(format!(
                "variable {}: scalar name clashes with an array",
                v.name
            ));
        }
    }
    writeln!(w, "];").unwrap();
    writeln!(
        w,
        "/// Value references by variable name (arrays in index order)."
    )
    .unwrap();
    writeln!(w, "pub mod vr {{").unwrap();
    for (base, mut entries) in groups {
        let ident = base.to_uppercase();
        entries.sort();
        let is_array = md
            .model_variables
            .variables
            .iter()
            .any(|v| v.name.starts_with(&format!("{base}[")));
        if is_array {
            let first = entries[0].0;
            for (n, (idx, _)) in entries.iter().enumerate() {
                if *idx != first + n as u32 {
                    return Err(format!("array {base}: indices are not contiguous"));
                }
            }
            let list: Vec<String> = entries.iter().map(|(_, r)| r.to_string()).collect();
            writeln!(
                w,
                "    /// `{base}[{first}]` .. `{base}[{}]`.",
                first + entries.len() as u32 - 1
            )
            .unwrap();
            writeln!(
                w,
                "    pub const {ident}: [u32; {}] = [{}];",
                entries.len(),
                list.join(", ")
            )
            .unwrap();
        } else {
            writeln!(w, "    /// `{base}`.").unwrap();
            writeln!(w, "    pub const {ident}: u32 = {};", entries[0].1).unwrap();
        }
    }
    writeln!(w, "}}").unwrap();
    Ok(src)
}

/// The start values as written, `(name, start)` for every variable that has one: the
/// defaults a model crate reads without an FMU instance (`model_params::Starts`).
pub fn starts_source(md: &ModelDescription) -> Result<String, String> {
    let mut src = String::from(
        "// Generated by fmu-codegen from the model description. Do not edit.\n/// `(name, start value as written)` of every variable with a start value, in file order.\npub static STARTS: &[(&str, &str)] = &[\n",
    );
    for v in &md.model_variables.variables {
        let (_, attrs) = type_of(v)?;
        if let Some(s) = &attrs.start {
            writeln!(src, "    ({:?}, {:?}),", v.name, s).unwrap();
        }
    }
    src.push_str("];\n");
    src.push_str("/// `(base, first index, count)` of every indexed run `base[k]` … of the description, in\n/// file order: the FMI 3.0 description holds the same values as the array `base`, counted\n/// from 1.\npub static ARRAYS: &[(&str, u32, usize)] = &[\n");
    let mut runs: Vec<(String, u32, usize)> = Vec::new();
    for v in &md.model_variables.variables {
        if let (base, Some(k)) = split_index(&v.name)? {
            match runs.last_mut() {
                Some((b, k0, n)) if b == base && *k0 + *n as u32 == k => *n += 1,
                _ => runs.push((base.to_string(), k, 1)),
            }
        }
    }
    for (base, k0, n) in runs {
        writeln!(src, "    ({base:?}, {k0}, {n}),").unwrap();
    }
    src.push_str("];\n");
    Ok(src)
}

/// The text of `path`, or a build error naming it.
pub(crate) fn read_text(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

/// The checked 2.0 description at `path`, or a build error naming the file.
pub(crate) fn read_description(path: &Path) -> ModelDescription {
    parse(&read_text(path)).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Writes the generated `source` (or the build error naming `input`) to `out_path`, and
/// tells cargo to rerun when any of `inputs` changes.
pub(crate) fn write_generated(
    out_path: &Path,
    source: Result<String, String>,
    input: &Path,
    inputs: &[&Path],
) {
    let src = source.unwrap_or_else(|e| panic!("{}: {e}", input.display()));
    std::fs::write(out_path, src)
        .unwrap_or_else(|e| panic!("cannot write {}: {e}", out_path.display()));
    for p in inputs {
        println!("cargo:rerun-if-changed={}", p.display());
    }
}

/// Reads `xml_path`, checks it and writes its start values ([`starts_source`]) to
/// `out_path`. Call from a model crate's `build.rs`; panics there (a build error).
pub fn generate_starts(xml_path: &Path, out_path: &Path) {
    let md = read_description(xml_path);
    write_generated(out_path, starts_source(&md), xml_path, &[xml_path]);
}

/// Reads `xml_path`, checks it and writes the generated Rust file to `out_path`.
/// Call from `build.rs`; panics there (a build error) with the reason.
pub fn generate(xml_path: &Path, out_path: &Path) {
    let md = read_description(xml_path);
    write_generated(out_path, rust_source(&md), xml_path, &[xml_path]);
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="T" guid="{g}">
  <CoSimulation modelIdentifier="T"/>
  <ModelVariables>
    <ScalarVariable name="a[1]" valueReference="1" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="a[2]" valueReference="2" causality="parameter" variability="fixed"><Real start="2"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="3" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn generates_arrays_and_scalars() {
        let md = parse(GOOD).unwrap();
        let src = rust_source(&md).unwrap();
        assert!(src.contains("pub const A: [u32; 2] = [1, 2];"), "{src}");
        assert!(src.contains("pub const Y: u32 = 3;"), "{src}");
        assert!(src.contains("Start::Real(2.0)"));
        let starts = starts_source(&md).unwrap();
        assert!(starts.contains(r#"("a[2]", "2"),"#), "{starts}");
        assert!(starts.contains(r#"("a", 1, 2),"#), "{starts}");
        assert!(
            !starts.contains(r#""y""#),
            "outputs have no start: {starts}"
        );
    }

    #[test]
    fn rejects_duplicate_value_reference() {
        let bad = GOOD.replace(r#"valueReference="3""#, r#"valueReference="2""#);
        assert!(parse(&bad)
            .unwrap_err()
            .contains("duplicate valueReference 2"));
    }

    #[test]
    fn rejects_parameter_without_start() {
        let bad = GOOD.replace(r#"<Real start="1"/>"#, "<Real/>");
        assert!(parse(&bad)
            .unwrap_err()
            .contains("a[1]: a parameter needs a start"));
    }

    #[test]
    fn rejects_gap_in_array() {
        let bad = GOOD.replace("a[2]", "a[3]");
        let md = parse(&bad).unwrap();
        assert!(rust_source(&md).unwrap_err().contains("not contiguous"));
    }
}
