//! The FMI 3.0 variable table, from `modelDescription/fmi3/*.xml` (generated from the 2.0
//! file by `scripts/fmi3_description.py`) and checked against the 2.0 description at build
//! time: the token is the 2.0 guid, `time` is value reference 0, every 3.0 scalar is the 2.0
//! variable of its name and reference, every array `x` of N values is a run of 2.0 scalars
//! `x[k]` … `x[k+N-1]` of its type and causality whose first reference is the array's, and
//! every 2.0 variable appears exactly once. A mismatch is a build error naming the variable.

use crate::{split_index, type_of, ModelDescription};
use fmi_description::xml::{attribute, children, parse_tree};
use std::collections::HashSet;
use std::fmt::Write as _;
use std::path::Path;

/// One variable element of an FMI 3.0 `<ModelVariables>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable3 {
    /// Element name: `Float64`, `Int32`, `Boolean`, `String` ….
    pub type_name: String,
    /// Variable name.
    pub name: String,
    /// Value reference.
    pub vr: u32,
    /// Causality (3.0 default "local").
    pub causality: String,
    /// Fixed sizes of its `<Dimension start="…"/>` children (empty: a scalar).
    pub dims: Vec<usize>,
}

/// The parts of an FMI 3.0 model description that the table needs.
#[derive(Debug, Clone, PartialEq)]
pub struct Description3 {
    /// `instantiationToken`.
    pub token: String,
    /// `CoSimulation/@modelIdentifier`.
    pub model_identifier: String,
    /// The variables in file order.
    pub variables: Vec<Variable3>,
}

/// Reads an FMI 3.0 model description (the tree through `fmi-description`'s XML reader,
/// only the attributes the table needs: the full check of the file is the engine's and
/// fmpy's; here what matters is that it agrees with the 2.0 file); a missing attribute or a
/// dimension that is not a fixed size is an error naming the variable.
pub fn parse3(xml_text: &str) -> Result<Description3, String> {
    let doc = parse_tree(xml_text).map_err(|e| format!("malformed model description: {e}"))?;
    let root = doc.root_element();
    if root.tag_name().name() != "fmiModelDescription" {
        return Err(format!(
            "the root element is <{}>, not <fmiModelDescription>",
            root.tag_name().name()
        ));
    }
    let version = attribute(root, "fmiVersion").unwrap_or_default();
    if version != "3.0" {
        return Err(format!("fmiVersion {version:?} is not 3.0"));
    }
    let token = attribute(root, "instantiationToken").ok_or("no instantiationToken")?;
    let model_identifier = children(root, "CoSimulation")
        .next()
        .and_then(|cs| attribute(cs, "modelIdentifier"))
        .ok_or("CoSimulation has no modelIdentifier")?;
    let mut variables = Vec::new();
    for list in children(root, "ModelVariables") {
        for v in list.children().filter(|c| c.is_element()) {
            let tag = v.tag_name().name();
            let name =
                attribute(v, "name").ok_or_else(|| format!("a {tag} variable has no name"))?;
            let vr = attribute(v, "valueReference")
                .and_then(|r| r.parse().ok())
                .ok_or_else(|| format!("variable {name}: no valid valueReference"))?;
            let dims = children(v, "Dimension")
                .map(|d| {
                    attribute(d, "start").and_then(|s| s.parse().ok()).ok_or_else(|| {
                        format!("variable {name}: only fixed dimensions (start=\"N\") are supported")
                    })
                })
                .collect::<Result<_, String>>()?;
            variables.push(Variable3 {
                type_name: tag.to_string(),
                causality: attribute(v, "causality").unwrap_or("local").to_string(),
                name: name.to_string(),
                vr,
                dims,
            });
        }
    }
    Ok(Description3 {
        token: token.to_string(),
        model_identifier: model_identifier.to_string(),
        variables,
    })
}

/// The store kind of a 3.0 type, as the 2.0 type it stands for.
fn kind_of(type_name: &str) -> Option<&'static str> {
    match type_name {
        "Float64" => Some("Real"),
        "Int32" => Some("Integer"),
        "Boolean" => Some("Boolean"),
        "String" => Some("String"),
        _ => None,
    }
}

/// Checks `d3` against the 2.0 description and returns, per 3.0 variable, its store kind
/// and the 2.0 value references of its values (empty for `time`).
pub fn views(
    md: &ModelDescription,
    d3: &Description3,
) -> Result<Vec<(&'static str, Vec<u32>)>, String> {
    if d3.token != md.guid {
        return Err(format!(
            "instantiationToken {} is not the 2.0 guid {}",
            d3.token, md.guid
        ));
    }
    if d3.model_identifier != md.model_identifier {
        return Err(format!(
            "modelIdentifier {} is not the 2.0 one, {}",
            d3.model_identifier, md.model_identifier
        ));
    }
    let vars2 = &md.variables;
    let independent = d3
        .variables
        .iter()
        .filter(|v| v.causality == "independent")
        .count();
    if independent != 1 {
        return Err(format!(
            "{independent} independent variables: FMI 3.0 requires exactly one (time)"
        ));
    }
    let mut used = HashSet::new();
    let mut out = Vec::new();
    for v in &d3.variables {
        if v.causality == "independent" {
            if (v.name.as_str(), v.vr, v.type_name.as_str()) != ("time", 0, "Float64") {
                return Err(format!(
                    "variable {}: the independent variable must be Float64 time, value reference 0",
                    v.name
                ));
            }
            out.push(("Real", Vec::new()));
            continue;
        }
        let kind = kind_of(&v.type_name).ok_or_else(|| {
            format!(
                "variable {}: type {} has no FMI 2.0 twin",
                v.name, v.type_name
            )
        })?;
        let elements: Vec<usize> = match v.dims.as_slice() {
            [] => vec![vars2
                .iter()
                .position(|s| s.name == v.name)
                .ok_or_else(|| format!("variable {}: not in the 2.0 description", v.name))?],
            [0] => return Err(format!("array {}: a dimension of size 0", v.name)),
            [n] => {
                let first = vars2
                    .iter()
                    .position(|s| {
                        split_index(&s.name).ok().map(|(b, _)| b) == Some(v.name.as_str())
                    })
                    .ok_or_else(|| {
                        format!(
                            "array {}: no elements {}[k] in the 2.0 description",
                            v.name, v.name
                        )
                    })?;
                let (_, k0) = split_index(&vars2[first].name)?;
                let k0 = k0.expect("an element name has an index");
                (0..*n)
                    .map(|i| {
                        let want = format!("{}[{}]", v.name, k0 + i as u32);
                        match vars2.get(first + i) {
                            Some(s) if s.name == want => Ok(first + i),
                            _ => Err(format!(
                                "array {}: element {} is not the 2.0 variable {want}",
                                v.name,
                                i + 1
                            )),
                        }
                    })
                    .collect::<Result<_, String>>()?
            }
            _ => {
                return Err(format!(
                    "variable {}: only one dimension is supported",
                    v.name
                ))
            }
        };
        if vars2[elements[0]].vr != v.vr {
            return Err(format!(
                "variable {}: valueReference {} is not {}'s {}",
                v.name, v.vr, vars2[elements[0]].name, vars2[elements[0]].vr
            ));
        }
        for &e in &elements {
            let s = &vars2[e];
            let ty = type_of(s)?;
            let causality = s.causality.as_str();
            if ty != kind || causality != v.causality {
                return Err(format!(
                    "variable {}: {} {} in 3.0, but {} is {ty} {causality} in 2.0",
                    v.name, v.type_name, v.causality, s.name
                ));
            }
            if !used.insert(e) {
                return Err(format!("2.0 variable {} appears twice in 3.0", s.name));
            }
        }
        out.push((kind, elements.iter().map(|&e| vars2[e].vr).collect()));
    }
    if let Some(missing) = (0..vars2.len()).find(|i| !used.contains(i)) {
        return Err(format!(
            "2.0 variable {} is missing from the 3.0 description",
            vars2[missing].name
        ));
    }
    Ok(out)
}

/// The Rust source of the 3.0 table (`VARIABLES3`, `INSTANTIATION_TOKEN`).
pub fn fmi3_source(md: &ModelDescription, d3: &Description3) -> Result<String, String> {
    let views = views(md, d3)?;
    let mut src = String::from(
        "// Generated by fmu-codegen from the FMI 3.0 model description. Do not edit.\n",
    );
    writeln!(
        src,
        "/// instantiationToken of the FMI 3.0 model description (the 2.0 guid)."
    )
    .unwrap();
    writeln!(src, "pub const INSTANTIATION_TOKEN: &str = {:?};", d3.token).unwrap();
    writeln!(
        src,
        "/// Every FMI 3.0 variable, in file order, as a view of the 2.0 table."
    )
    .unwrap();
    writeln!(src, "pub static VARIABLES3: &[fmi3_export::Variable3] = &[").unwrap();
    for (v, (kind, refs)) in d3.variables.iter().zip(views) {
        let list: Vec<String> = refs.iter().map(u32::to_string).collect();
        writeln!(
            src,
            "    fmi3_export::Variable3 {{ name: {:?}, vr: {}, kind: fmu_export::Kind::{kind}, elements: &[{}] }},",
            v.name,
            v.vr,
            list.join(", ")
        )
        .unwrap();
    }
    writeln!(src, "];").unwrap();
    Ok(src)
}

/// Reads the 2.0 and 3.0 descriptions, checks one against the other and writes the 3.0
/// table to `out_path`. Call from `build.rs`; panics there (a build error) with the reason.
pub fn generate_fmi3(xml2_path: &Path, xml3_path: &Path, out_path: &Path) {
    let md = crate::read_description(xml2_path);
    let src = parse3(&crate::read_text(xml3_path)).and_then(|d3| fmi3_source(&md, &d3));
    crate::write_generated(out_path, src, xml3_path, &[xml2_path, xml3_path]);
}

#[cfg(test)]
mod tests {
    use super::*;

    const TWO: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="T" guid="{g}">
  <CoSimulation modelIdentifier="T"/>
  <ModelVariables>
    <ScalarVariable name="a[2]" valueReference="5" causality="input" variability="continuous"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="a[3]" valueReference="6" causality="input" variability="continuous"><Real start="2"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="3" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    const THREE: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="3.0" modelName="T" instantiationToken="{g}">
  <CoSimulation modelIdentifier="T"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="a" valueReference="5" causality="input" variability="continuous" start="1 2"><Dimension start="2"/></Float64>
    <Float64 name="y" valueReference="3" causality="output" variability="continuous"/>
  </ModelVariables>
</fmiModelDescription>"#;

    fn source(three: &str) -> Result<String, String> {
        fmi3_source(&crate::parse(TWO).unwrap(), &parse3(three)?)
    }

    #[test]
    fn arrays_are_views_of_the_indexed_scalars() {
        let src = source(THREE).unwrap();
        assert!(
            src.contains(r#"name: "a", vr: 5, kind: fmu_export::Kind::Real, elements: &[5, 6]"#),
            "{src}"
        );
        assert!(src.contains(r#"name: "time", vr: 0"#), "{src}");
        assert!(
            src.contains(r#"INSTANTIATION_TOKEN: &str = "{g}""#),
            "{src}"
        );
    }

    #[test]
    fn drift_from_the_2_0_description_is_a_build_error() {
        for (from, to, message) in [
            (
                r#"<Dimension start="2"/>"#,
                r#"<Dimension start="3"/>"#,
                "element 3 is not the 2.0 variable a[4]",
            ),
            (
                r#"name="a" valueReference="5""#,
                r#"name="a" valueReference="6""#,
                "valueReference 6 is not a[2]'s 5",
            ),
            (
                r#"instantiationToken="{g}""#,
                r#"instantiationToken="{h}""#,
                "is not the 2.0 guid",
            ),
            (
                r#"<Float64 name="y" valueReference="3" causality="output" variability="continuous"/>"#,
                "",
                "2.0 variable y is missing",
            ),
            (
                r#"<Float64 name="y""#,
                r#"<Int32 name="y""#,
                "Int32 output in 3.0, but y is Real output in 2.0",
            ),
            (
                r#"<Dimension start="2"/>"#,
                r#"<Dimension valueReference="9"/>"#,
                "only fixed dimensions",
            ),
        ] {
            let bad = THREE.replace(from, to);
            assert_ne!(bad, THREE, "{from}");
            let e = source(&bad).unwrap_err();
            assert!(e.contains(message), "{e}");
        }
    }
}
