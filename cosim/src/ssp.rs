//! Reading SSP system structure descriptions (SSP 1.0; of SSP 2.0 its FMI 3.0 components,
//! typed parameter values and array connectors `name[i]`): a `.ssp` archive (zip with
//! `SystemStructure.ssd` and `resources/`) or a bare `.ssd` beside its FMUs.
//!
//! Supported: components (`source`, `name`), connections between component connectors,
//! parameter bindings on components — inline `ParameterValues/ParameterSet` or an external
//! `.ssv` file (`source`), with the optional `prefix` — and the `DefaultExperiment`. The
//! reader is namespace-agnostic (any prefix or none). Not supported (an error says so):
//! system-level connectors, nested systems, parameter mappings.

use crate::error::{file_error, Error, Result};
use fmi_description::xml::{attribute, children, number, parse_tree, required};
use roxmltree::{Document, Node};
use std::path::{Path, PathBuf};

/// A parameter value as written (converted to the variable's type when applied).
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterValue {
    /// Variable name in the component.
    pub name: String,
    /// Value text.
    pub value: String,
}

/// One component of the system.
#[derive(Debug, Clone, PartialEq)]
pub struct ComponentSpec {
    /// Component (instance) name.
    pub name: String,
    /// Path of its FMU.
    pub source: PathBuf,
    /// Parameter values from its bindings, in order (later ones win).
    pub parameters: Vec<ParameterValue>,
}

/// A connection from an output to an input.
#[derive(Debug, Clone, PartialEq)]
pub struct ConnectionSpec {
    /// (component, variable) of the source.
    pub from: (String, String),
    /// (component, variable) of the destination.
    pub to: (String, String),
}

/// A parsed system.
#[derive(Debug, Clone, PartialEq)]
pub struct SystemSpec {
    /// System name.
    pub name: String,
    /// Components in file order.
    pub components: Vec<ComponentSpec>,
    /// Connections in file order.
    pub connections: Vec<ConnectionSpec>,
    /// DefaultExperiment start time.
    pub start_time: Option<f64>,
    /// DefaultExperiment stop time.
    pub stop_time: Option<f64>,
    /// Communication step from the OSP annotation of the DefaultExperiment
    /// (`osp:FixedStepAlgorithm baseStepSize`, as libcosim reads it).
    pub step: Option<f64>,
    /// File stems of the `.ssv` files the components bind (`process` for
    /// `resources/process.ssv`).
    pub bound_sets: Vec<String>,
}

impl SystemSpec {
    /// The component named `name`.
    pub fn component(&self, name: &str) -> Result<&ComponentSpec> {
        self.components
            .iter()
            .find(|c| c.name == name)
            .ok_or_else(|| Error::NoComponent(name.to_string()))
    }
}

/// The XML tree of `text`; errors name `path`.
fn tree<'a>(text: &'a str, path: &Path) -> Result<Document<'a>> {
    parse_tree(text).map_err(|e| file_error(path, format!("malformed XML: {e}")))
}

/// An error in the structure of the document at `path`.
fn structure(path: &Path, message: String) -> Error {
    file_error(path, format!("unexpected structure: {message}"))
}

/// The values of an `ssv:ParameterSet` element, those named with `prefix` only (without it).
fn parameters_of(set: Node, prefix: Option<&str>, path: &Path) -> Result<Vec<ParameterValue>> {
    let mut out = Vec::new();
    for p in children(set, "Parameters").flat_map(|p| children(p, "Parameter")) {
        let name = required(p, "name").map_err(|e| structure(path, e))?;
        // SSP 1.0's types, and SSP 2.0's for FMI 3.0 variables (a value attribute each)
        let typed = [
            "Real",
            "Integer",
            "Boolean",
            "String",
            "Enumeration",
            "Float64",
            "Float32",
            "Int8",
            "UInt8",
            "Int16",
            "UInt16",
            "Int32",
            "UInt32",
            "Int64",
            "UInt64",
            "Binary",
        ]
        .into_iter()
        .find_map(|t| children(p, t).next())
        .ok_or_else(|| file_error(path, format!("parameter {name}: no typed value")))?;
        let value = required(typed, "value").map_err(|e| structure(path, e))?;
        let name = match prefix {
            Some(pre) => match name.strip_prefix(pre) {
                Some(rest) => rest.to_string(),
                None => continue,
            },
            None => name,
        };
        out.push(ParameterValue { name, value });
    }
    Ok(out)
}

/// Reads a `.ssv` parameter set.
pub fn read_ssv(path: &Path, prefix: Option<&str>) -> Result<Vec<ParameterValue>> {
    let text =
        std::fs::read_to_string(path).map_err(|e| file_error(path, format!("cannot read: {e}")))?;
    parse_ssv(&text, prefix, path)
}

/// Parses `.ssv` text (errors name `path`); only parameters starting with `prefix` are
/// kept, without it.
pub fn parse_ssv(text: &str, prefix: Option<&str>, path: &Path) -> Result<Vec<ParameterValue>> {
    parameters_of(tree(text, path)?.root_element(), prefix, path)
}

/// Parses the SSD at `path`; component sources and `.ssv` files are resolved against `base`.
pub fn read_ssd(path: &Path, base: &Path) -> Result<SystemSpec> {
    let text =
        std::fs::read_to_string(path).map_err(|e| file_error(path, format!("cannot read: {e}")))?;
    parse_ssd(&text, path, base)
}

/// Parses SSD text (errors name `path`); component sources and `.ssv` files are resolved
/// against `base`.
pub fn parse_ssd(text: &str, path: &Path, base: &Path) -> Result<SystemSpec> {
    let doc = tree(text, path)?;
    let root = doc.root_element();
    let system = children(root, "System").next().ok_or_else(|| {
        structure(
            path,
            format!("<{}> has no <System>", root.tag_name().name()),
        )
    })?;
    let elements = children(system, "Elements").next();
    if elements.is_some_and(|e| children(e, "System").next().is_some()) {
        return Err(file_error(path, "nested systems are not supported"));
    }
    let mut components = Vec::new();
    let mut bound_sets = Vec::new();
    for c in elements.into_iter().flat_map(|e| children(e, "Component")) {
        let name = required(c, "name").map_err(|e| structure(path, e))?;
        let source = required(c, "source").map_err(|e| structure(path, e))?;
        let mut parameters = Vec::new();
        let bindings =
            children(c, "ParameterBindings").flat_map(|b| children(b, "ParameterBinding"));
        for b in bindings {
            let prefix = attribute(b, "prefix");
            match (
                attribute(b, "source"),
                children(b, "ParameterValues").next(),
            ) {
                (Some(src), _) => {
                    if let Some(stem) = Path::new(src).file_stem().and_then(|s| s.to_str()) {
                        bound_sets.push(stem.to_string());
                    }
                    parameters.extend(read_ssv(&base.join(src), prefix)?)
                }
                (None, Some(v)) => {
                    let set = children(v, "ParameterSet").next().ok_or_else(|| {
                        structure(path, "<ParameterValues> has no <ParameterSet>".into())
                    })?;
                    parameters.extend(parameters_of(set, prefix, path)?)
                }
                (None, None) => {}
            }
        }
        components.push(ComponentSpec {
            source: base.join(&source),
            name,
            parameters,
        });
    }
    let mut connections = Vec::new();
    for c in children(system, "Connections").flat_map(|c| children(c, "Connection")) {
        let connector = |name| required(c, name).map_err(|e| structure(path, e));
        let (start_connector, end_connector) =
            (connector("startConnector")?, connector("endConnector")?);
        let (Some(s), Some(e)) = (attribute(c, "startElement"), attribute(c, "endElement")) else {
            return Err(file_error(
                path,
                format!(
                    "connection {start_connector} -> {end_connector}: system-level connectors are not supported"
                ),
            ));
        };
        connections.push(ConnectionSpec {
            from: (s.to_string(), start_connector),
            to: (e.to_string(), end_connector),
        });
    }
    let names: Vec<&str> = components.iter().map(|c| c.name.as_str()).collect();
    for c in &connections {
        for (comp, var) in [&c.from, &c.to] {
            if !names.contains(&comp.as_str()) {
                return Err(Error::Connection(format!(
                    "{}: connection names unknown component {comp:?} (connector {var:?})",
                    path.display()
                )));
            }
        }
    }
    let de = children(root, "DefaultExperiment").next();
    let time = |name| -> Result<Option<f64>> {
        de.map(|d| number(d, name, "a number").map_err(|e| structure(path, e)))
            .transpose()
            .map(Option::flatten)
    };
    // the OSP annotation's base step, as libcosim reads it
    let step = de
        .into_iter()
        .flat_map(|d| children(d, "Annotations"))
        .flat_map(|a| children(a, "Annotation"))
        .filter(|a| attribute(*a, "type") == Some("com.opensimulationplatform"))
        .flat_map(|a| children(a, "Algorithm"))
        .flat_map(|a| children(a, "FixedStepAlgorithm"))
        .map(|f| number(f, "baseStepSize", "a number").map_err(|e| structure(path, e)))
        .find_map(Result::transpose)
        .transpose()?;
    Ok(SystemSpec {
        name: attribute(system, "name")
            .or(attribute(root, "name"))
            .unwrap_or("system")
            .to_string(),
        components,
        connections,
        start_time: time("startTime")?,
        stop_time: time("stopTime")?,
        step,
        bound_sets,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:osp="https://opensimulationplatform.com/SSP/OSPAnnotations" version="1.0" name="s">
  <ssd:System name="sys">
    <ssd:Elements>
      <ssd:Component name="a" source="resources/A.fmu">
        <ssd:ParameterBindings>
          <ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p">
            <ssv:Parameters><ssv:Parameter name="k"><ssv:Real value="2.5"/></ssv:Parameter></ssv:Parameters>
          </ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="b" source="resources/B.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="4"><ssd:Annotations><ssc:Annotation type="com.opensimulationplatform"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.05"/></osp:Algorithm></ssc:Annotation></ssd:Annotations></ssd:DefaultExperiment>
</ssd:SystemStructureDescription>"#;

    fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn reads_components_bindings_connections_with_and_without_prefixes() {
        let dir = tempfile::tempdir().unwrap();
        let plain = SSD
            .replace("ssd:", "")
            .replace("ssv:", "")
            .replace("xmlns:ssd=", "xmlns=")
            .replace("xmlns:ssv=", "xmlns:v=");
        for text in [
            SSD.to_string(),
            plain,
            SSD.replace("ssd:", "x:").replace("xmlns:ssd", "xmlns:x"),
        ] {
            let p = write(dir.path(), "s.ssd", &text);
            let s = read_ssd(&p, dir.path()).unwrap();
            assert_eq!(s.name, "sys");
            assert_eq!(s.components.len(), 2);
            assert_eq!(
                s.components[0].parameters,
                vec![ParameterValue {
                    name: "k".into(),
                    value: "2.5".into()
                }]
            );
            assert_eq!(s.components[1].source, dir.path().join("resources/B.fmu"));
            assert_eq!(s.connections[0].to, ("b".into(), "u".into()));
            assert_eq!(s.stop_time, Some(4.0));
            assert_eq!(s.step, Some(0.05));
        }
    }

    #[test]
    fn external_ssv_with_prefix() {
        let dir = tempfile::tempdir().unwrap();
        write(
            dir.path(),
            "p.ssv",
            r#"<ssv:ParameterSet xmlns:ssv="x" version="1.0" name="p"><ssv:Parameters>
            <ssv:Parameter name="a.k"><ssv:Real value="1"/></ssv:Parameter>
            <ssv:Parameter name="b.k"><ssv:Integer value="3"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>"#,
        );
        let v = read_ssv(&dir.path().join("p.ssv"), Some("b.")).unwrap();
        assert_eq!(
            v,
            vec![ParameterValue {
                name: "k".into(),
                value: "3".into()
            }]
        );
    }

    #[test]
    fn unknown_component_and_malformed_xml_are_reported() {
        let dir = tempfile::tempdir().unwrap();
        let p = write(
            dir.path(),
            "s.ssd",
            &SSD.replace(r#"endElement="b""#, r#"endElement="c""#),
        );
        let e = read_ssd(&p, dir.path()).unwrap_err().to_string();
        assert!(e.contains("unknown component \"c\""), "{e}");
        let p = write(dir.path(), "s.ssd", "<a>\n<b>\n</a>");
        let e = read_ssd(&p, dir.path()).unwrap_err().to_string();
        assert!(e.contains("malformed XML: line 3, column"), "{e}");
    }
}
