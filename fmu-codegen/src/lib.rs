//! Build-time code generator from the project's own `modelDescription/*.xml` files.
//!
//! The XML is the single source of truth for variable names, value references, causality,
//! variability and start values. A model crate's `build.rs` calls [`generate`], which reads
//! the file with the project's one reader (`fmi-description`: what FMI 2.0 requires) and
//! checks the project's own rules (no aliases, the causality and variability pairs the
//! export layer implements; a violation is a build error naming the variable), then writes
//! a Rust file with `MODEL_IDENTIFIER`, `GUID`, the `VARIABLES` table (`fmu-export`'s
//! variable table, which both FMI layers serve) and a `vr` module of named value-reference
//! constants. Array-like names `x[i]` become one `[u32; n]` constant
//! `X` in index order (indices must be contiguous); scalars become `u32` constants.
//! [`generate_starts`] writes the start values and the indexed runs for the model crates;
//! [`fmi3::generate_fmi3`] the FMI 3.0 table (the array views `fmi3-export` serves), checked
//! against the 2.0 file.

pub mod fmi3;

pub use fmi_description::ModelDescription;
use fmi_description::{FmiVersion, Variable};
use std::collections::{BTreeMap, HashSet};
use std::fmt::Write as _;
use std::path::Path;

/// Reads a model description with the project's one reader (`fmi-description`, which
/// checks what FMI 2.0 requires) and checks the project's own rules; the error names the
/// offending variable.
pub fn parse(xml: &str) -> Result<ModelDescription, String> {
    let md = ModelDescription::parse(xml)?;
    check(&md)?;
    Ok(md)
}

/// The 2.0 type element of `v`: Real, Integer, Boolean or String (the types the export
/// layer stores).
fn type_of(v: &Variable) -> Result<&'static str, String> {
    match v.type_name {
        t @ ("Real" | "Integer" | "Boolean" | "String") => Ok(t),
        _ => Err(format!(
            "variable {}: exactly one of Real, Integer, Boolean, String is required",
            v.name
        )),
    }
}

/// The project's rules beyond the standard's (which [`ModelDescription::parse`] checks: the
/// causality/variability table, only Real continuous, a start for every parameter and
/// input, none for a calculated one): FMI 2.0, no aliases (every value reference once), the
/// types and the causality and variability pairs the export layer implements.
fn check(md: &ModelDescription) -> Result<(), String> {
    if md.fmi_version != FmiVersion::V2 {
        return Err(format!("fmiVersion {} is not 2.0", md.fmi_version.name()));
    }
    let mut vrs = HashSet::new();
    for v in &md.variables {
        if !vrs.insert(v.vr) {
            return Err(format!(
                "variable {}: duplicate valueReference {}",
                v.name, v.vr
            ));
        }
        type_of(v)?;
        let (causality, variability) = (v.causality.as_str(), v.variability.as_str());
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
        md.model_identifier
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
    for v in &md.variables {
        let ty = type_of(v)?;
        let causality = pascal(&v.causality);
        let variability = pascal(&v.variability);
        let initial = match v.initial.as_deref() {
            Some(i) => pascal(i),
            None if v.start.is_some() => "Exact".into(),
            None => "Calculated".into(),
        };
        writeln!(
            w,
            "    VariableInfo {{ name: {:?}, vr: {}, kind: Kind::{ty}, causality: Causality::{causality}, variability: Variability::{variability}, initial: Initial::{initial}, start: {}, min: {}, max: {} }},",
            v.name,
            v.vr,
            rust_literal(ty, v.start.as_deref(), &v.name)?,
            limit(&v.min, &v.name)?,
            limit(&v.max, &v.name)?,
        )
        .unwrap();
        let (base, idx) = split_index(&v.name)?;
        groups
            .entry(base.to_string())
            .or_default()
            .push((idx.unwrap_or(0), v.vr));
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
    for v in &md.variables {
        type_of(v)?;
        if let Some(s) = &v.start {
            writeln!(src, "    ({:?}, {:?}),", v.name, s).unwrap();
        }
    }
    src.push_str("];\n");
    src.push_str("/// `(base, first index, count)` of every indexed run `base[k]` … of the description, in\n/// file order: the FMI 3.0 description holds the same values as the array `base`, counted\n/// from 1.\npub static ARRAYS: &[(&str, u32, usize)] = &[\n");
    let mut runs: Vec<(String, u32, usize)> = Vec::new();
    for v in &md.variables {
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

/// The section counts beside the shipped six whose descriptions a model crate also serves:
/// `modelDescription/sections/NAME-N.xml` and `sections/fmi3/NAME-N.xml`, generated from
/// the six-section file by `scripts/section_descriptions.py`.
pub const OTHER_SECTIONS: [usize; 4] = [3, 4, 5, 7];

/// The Rust source of the tables of `name`'s descriptions for [`OTHER_SECTIONS`] (read from
/// `md_dir/sections/`): a module `sN` per count with the 2.0 table ([`rust_source`]) and,
/// in `sN::fmi3`, the 3.0 one, then `other_descriptions()` (their guids and 2.0 tables, in
/// the order of [`OTHER_SECTIONS`], for `fmu_export::Model::other_descriptions`) and
/// `OTHER_SECTIONS`.
pub fn sections_source(md_dir: &Path, name: &str) -> Result<String, String> {
    let mut src =
        String::from("// Generated by fmu-codegen from modelDescription/sections/. Do not edit.\n");
    let mut entries = Vec::new();
    for n in OTHER_SECTIONS {
        let (two, three) = section_paths(md_dir, name, n);
        let md = parse(&read_text(&two)).map_err(|e| format!("{}: {e}", two.display()))?;
        let d3 =
            fmi3::parse3(&read_text(&three)).map_err(|e| format!("{}: {e}", three.display()))?;
        let table3 =
            fmi3::fmi3_source(&md, &d3).map_err(|e| format!("{}: {e}", three.display()))?;
        writeln!(src, "/// The {name} for a boom of {n} sections (`modelDescription/sections/{name}-{n}.xml`).").unwrap();
        writeln!(
            src,
            "pub mod s{n} {{\n{}\n/// Its FMI 3.0 table.\npub mod fmi3 {{\n{table3}}}\n}}",
            rust_source(&md)?
        )
        .unwrap();
        entries.push(format!(
            "fmu_export::Description {{ guid: s{n}::GUID, variables: s{n}::VARIABLES }}"
        ));
    }
    writeln!(src, "/// The section counts of these descriptions, in order.\npub const OTHER_SECTIONS: [usize; {}] = {:?};", OTHER_SECTIONS.len(), OTHER_SECTIONS).unwrap();
    writeln!(
        src,
        "/// The guid and table of each, in the order of [`OTHER_SECTIONS`].\npub fn other_descriptions() -> &'static [fmu_export::Description] {{\n    static D: std::sync::OnceLock<[fmu_export::Description; {}]> = std::sync::OnceLock::new();\n    D.get_or_init(|| [{}])\n}}",
        entries.len(),
        entries.join(", ")
    )
    .unwrap();
    Ok(src)
}

/// The 2.0 and 3.0 description files of `name` for `n` sections under `md_dir`.
fn section_paths(md_dir: &Path, name: &str, n: usize) -> (std::path::PathBuf, std::path::PathBuf) {
    let dir = md_dir.join("sections");
    (
        dir.join(format!("{name}-{n}.xml")),
        dir.join("fmi3").join(format!("{name}-{n}.xml")),
    )
}

/// Writes [`sections_source`] to `out_path`. Call from `build.rs`; panics there (a build
/// error) with the reason.
pub fn generate_sections(md_dir: &Path, name: &str, out_path: &Path) {
    let inputs: Vec<std::path::PathBuf> = OTHER_SECTIONS
        .iter()
        .flat_map(|&n| {
            let (a, b) = section_paths(md_dir, name, n);
            [a, b]
        })
        .collect();
    let refs: Vec<&Path> = inputs.iter().map(|p| p.as_path()).collect();
    write_generated(
        out_path,
        sections_source(md_dir, name),
        &md_dir.join("sections"),
        &refs,
    );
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
