//! Reading SSP 1.0 system structure descriptions: a `.ssp` archive (zip with
//! `SystemStructure.ssd` and `resources/`) or a bare `.ssd` beside its FMUs.
//!
//! Supported: components (`source`, `name`), connections between component connectors,
//! parameter bindings on components — inline `ParameterValues/ParameterSet` or an external
//! `.ssv` file (`source`), with the optional `prefix` — and the `DefaultExperiment`. The
//! reader is namespace-agnostic (any prefix or none). Not supported (an error says so):
//! system-level connectors, nested systems, parameter mappings.

use crate::error::{file_error, Error, Result};
use crate::xmltext::strip_prefixes;
use serde::Deserialize;
use std::path::{Path, PathBuf};

#[derive(Debug, Deserialize)]
struct RawSsd {
    #[serde(rename = "@name", default)]
    name: Option<String>,
    #[serde(rename = "System")]
    system: RawSystem,
    #[serde(rename = "DefaultExperiment", default)]
    default_experiment: Option<RawExperiment>,
}

#[derive(Debug, Deserialize)]
struct RawExperiment {
    #[serde(rename = "@startTime", default)]
    start_time: Option<f64>,
    #[serde(rename = "@stopTime", default)]
    stop_time: Option<f64>,
    #[serde(rename = "Annotations", default)]
    annotations: Option<RawAnnotations>,
}

/// `DefaultExperiment/Annotations/Annotation` (the OSP one carries the base step).
#[derive(Debug, Deserialize)]
struct RawAnnotations {
    #[serde(rename = "Annotation", default)]
    annotations: Vec<RawAnnotation>,
}

#[derive(Debug, Deserialize)]
struct RawAnnotation {
    #[serde(rename = "@type", default)]
    kind: Option<String>,
    #[serde(rename = "Algorithm", default)]
    algorithm: Option<RawAlgorithm>,
}

#[derive(Debug, Deserialize)]
struct RawAlgorithm {
    #[serde(rename = "FixedStepAlgorithm", default)]
    fixed_step: Option<RawFixedStep>,
}

#[derive(Debug, Deserialize)]
struct RawFixedStep {
    #[serde(rename = "@baseStepSize", default)]
    base_step: Option<f64>,
}

#[derive(Debug, Deserialize)]
struct RawSystem {
    #[serde(rename = "@name", default)]
    name: Option<String>,
    #[serde(rename = "Elements", default)]
    elements: Option<RawElements>,
    #[serde(rename = "Connections", default)]
    connections: Option<RawConnections>,
}

#[derive(Debug, Deserialize)]
struct RawElements {
    #[serde(rename = "Component", default)]
    components: Vec<RawComponent>,
    #[serde(rename = "System", default)]
    systems: Vec<serde::de::IgnoredAny>,
}

#[derive(Debug, Deserialize)]
struct RawComponent {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@source")]
    source: String,
    #[serde(rename = "ParameterBindings", default)]
    bindings: Option<RawBindings>,
}

#[derive(Debug, Deserialize)]
struct RawBindings {
    #[serde(rename = "ParameterBinding", default)]
    bindings: Vec<RawBinding>,
}

#[derive(Debug, Deserialize)]
struct RawBinding {
    #[serde(rename = "@source", default)]
    source: Option<String>,
    #[serde(rename = "@prefix", default)]
    prefix: Option<String>,
    #[serde(rename = "ParameterValues", default)]
    values: Option<RawValues>,
}

#[derive(Debug, Deserialize)]
struct RawValues {
    #[serde(rename = "ParameterSet")]
    set: RawParameterSet,
}

#[derive(Debug, Deserialize)]
struct RawParameterSet {
    #[serde(rename = "Parameters", default)]
    parameters: Option<RawParameters>,
}

#[derive(Debug, Deserialize)]
struct RawParameters {
    #[serde(rename = "Parameter", default)]
    parameters: Vec<RawParameter>,
}

#[derive(Debug, Deserialize)]
struct RawTyped {
    #[serde(rename = "@value")]
    value: String,
}

#[derive(Debug, Deserialize)]
struct RawParameter {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "Real", default)]
    real: Option<RawTyped>,
    #[serde(rename = "Integer", default)]
    integer: Option<RawTyped>,
    #[serde(rename = "Boolean", default)]
    boolean: Option<RawTyped>,
    #[serde(rename = "String", default)]
    string: Option<RawTyped>,
    #[serde(rename = "Enumeration", default)]
    enumeration: Option<RawTyped>,
}

#[derive(Debug, Deserialize)]
struct RawConnections {
    #[serde(rename = "Connection", default)]
    connections: Vec<RawConnection>,
}

#[derive(Debug, Deserialize)]
struct RawConnection {
    #[serde(rename = "@startElement", default)]
    start_element: Option<String>,
    #[serde(rename = "@startConnector")]
    start_connector: String,
    #[serde(rename = "@endElement", default)]
    end_element: Option<String>,
    #[serde(rename = "@endConnector")]
    end_connector: String,
}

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
            .ok_or_else(|| Error::System(format!("the system has no component {name:?}")))
    }
}

fn parse_xml<T: for<'de> Deserialize<'de>>(text: &str, path: &Path) -> Result<T> {
    let plain =
        strip_prefixes(text).map_err(|e| file_error(path, format!("malformed XML: {e}")))?;
    serde_xml_rs::from_str(&plain)
        .map_err(|e| file_error(path, format!("unexpected structure: {e}")))
}

fn parameters_of(
    set: RawParameterSet,
    prefix: Option<&str>,
    path: &Path,
) -> Result<Vec<ParameterValue>> {
    let mut out = Vec::new();
    for p in set.parameters.map(|p| p.parameters).unwrap_or_default() {
        let value = [p.real, p.integer, p.boolean, p.string, p.enumeration]
            .into_iter()
            .flatten()
            .next()
            .ok_or_else(|| file_error(path, format!("parameter {}: no typed value", p.name)))?
            .value;
        let name = match prefix {
            Some(pre) => match p.name.strip_prefix(pre) {
                Some(rest) => rest.to_string(),
                None => continue,
            },
            None => p.name,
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
    let set: RawParameterSet = parse_xml(text, path)?;
    parameters_of(set, prefix, path)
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
    let raw: RawSsd = parse_xml(text, path)?;
    let elements = raw.system.elements.unwrap_or(RawElements {
        components: vec![],
        systems: vec![],
    });
    if !elements.systems.is_empty() {
        return Err(file_error(path, "nested systems are not supported"));
    }
    let mut components = Vec::new();
    let mut bound_sets = Vec::new();
    for c in elements.components {
        let mut parameters = Vec::new();
        for b in c.bindings.map(|b| b.bindings).unwrap_or_default() {
            let prefix = b.prefix.as_deref();
            match (b.source, b.values) {
                (Some(src), _) => {
                    if let Some(stem) = Path::new(&src).file_stem().and_then(|s| s.to_str()) {
                        bound_sets.push(stem.to_string());
                    }
                    parameters.extend(read_ssv(&base.join(src), prefix)?)
                }
                (None, Some(v)) => parameters.extend(parameters_of(v.set, prefix, path)?),
                (None, None) => {}
            }
        }
        components.push(ComponentSpec {
            source: base.join(&c.source),
            name: c.name,
            parameters,
        });
    }
    let mut connections = Vec::new();
    for c in raw
        .system
        .connections
        .map(|c| c.connections)
        .unwrap_or_default()
    {
        let (Some(s), Some(e)) = (c.start_element, c.end_element) else {
            return Err(file_error(
                path,
                format!(
                    "connection {} -> {}: system-level connectors are not supported",
                    c.start_connector, c.end_connector
                ),
            ));
        };
        connections.push(ConnectionSpec {
            from: (s, c.start_connector),
            to: (e, c.end_connector),
        });
    }
    let names: Vec<&str> = components.iter().map(|c| c.name.as_str()).collect();
    for c in &connections {
        for (comp, var) in [&c.from, &c.to] {
            if !names.contains(&comp.as_str()) {
                return Err(Error::System(format!(
                    "{}: connection names unknown component {comp:?} (connector {var:?})",
                    path.display()
                )));
            }
        }
    }
    let de = raw.default_experiment;
    let step = de
        .as_ref()
        .and_then(|d| d.annotations.as_ref())
        .and_then(|a| {
            a.annotations
                .iter()
                .filter(|x| x.kind.as_deref() == Some("com.opensimulationplatform"))
                .find_map(|x| x.algorithm.as_ref()?.fixed_step.as_ref()?.base_step)
        });
    Ok(SystemSpec {
        name: raw
            .system
            .name
            .or(raw.name)
            .unwrap_or_else(|| "system".into()),
        components,
        connections,
        start_time: de.as_ref().and_then(|d| d.start_time),
        stop_time: de.as_ref().and_then(|d| d.stop_time),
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
