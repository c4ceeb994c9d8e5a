//! Reading any FMI 2.0 `modelDescription.xml`: lenient where tools are (unknown attributes
//! and elements, vendor annotations are ignored), strict where the standard is (the
//! causality/variability combinations of FMI 2.0 Table 2.2.7, unique names, start values
//! where they are required).

use crate::xmltext::{attribute, children, number, parse_tree, required};
use std::collections::HashMap;

/// Base type of a variable (Enumeration is transferred as fmi2Integer).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    /// fmi2Real.
    Real,
    /// fmi2Integer (and Enumeration).
    Integer,
    /// fmi2Boolean.
    Boolean,
    /// fmi2String.
    String,
}

impl VarType {
    /// The type name as in the XML.
    pub fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

/// The parts of the XML that are read, before the checks.
#[derive(Debug)]
struct RawMd {
    fmi_version: String,
    model_name: String,
    guid: String,
    description: Option<String>,
    co_simulation: Option<RawCs>,
    default_experiment: Option<RawExperiment>,
    variables: Vec<RawVariable>,
}

#[derive(Debug)]
struct RawCs {
    model_identifier: String,
    can_get_and_set_fmu_state: Option<String>,
    variable_step: Option<String>,
    only_once: Option<String>,
}

#[derive(Debug)]
struct RawExperiment {
    start_time: Option<f64>,
    stop_time: Option<f64>,
    step_size: Option<f64>,
}

#[derive(Debug)]
struct RawType {
    start: Option<String>,
    unit: Option<String>,
}

#[derive(Debug)]
struct RawVariable {
    name: String,
    value_reference: u32,
    description: Option<String>,
    causality: Option<String>,
    variability: Option<String>,
    initial: Option<String>,
    /// The type elements (Real, Integer, Boolean, String, Enumeration as Integer).
    types: Vec<(VarType, RawType)>,
}

/// An optional attribute of `node`.
fn optional(node: roxmltree::Node, name: &str) -> Option<String> {
    attribute(node, name).map(str::to_string)
}

/// The first child element called `name`, read by `read`.
fn first<T>(
    node: roxmltree::Node,
    name: &str,
    read: impl Fn(roxmltree::Node) -> Result<T, String>,
) -> Result<Option<T>, String> {
    children(node, name).next().map(read).transpose()
}

impl RawVariable {
    fn read(v: roxmltree::Node) -> Result<RawVariable, String> {
        let name = required(v, "name")?;
        let value_reference = number(v, "valueReference", "an unsigned 32-bit integer")?
            .ok_or_else(|| {
                format!("variable {name}: <ScalarVariable> has no valueReference attribute")
            })?;
        let types = v
            .children()
            .filter(|c| c.is_element())
            .filter_map(|c| {
                let ty = match c.tag_name().name() {
                    "Real" => VarType::Real,
                    "Integer" | "Enumeration" => VarType::Integer,
                    "Boolean" => VarType::Boolean,
                    "String" => VarType::String,
                    _ => return None,
                };
                Some((
                    ty,
                    RawType {
                        start: optional(c, "start"),
                        unit: optional(c, "unit"),
                    },
                ))
            })
            .collect();
        Ok(RawVariable {
            value_reference,
            description: optional(v, "description"),
            causality: optional(v, "causality"),
            variability: optional(v, "variability"),
            initial: optional(v, "initial"),
            types,
            name,
        })
    }
}

/// One scalar variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name.
    pub name: String,
    /// Value reference.
    pub vr: u32,
    /// Base type.
    pub var_type: VarType,
    /// Causality (FMI 2.0 default "local").
    pub causality: String,
    /// Variability (default "continuous").
    pub variability: String,
    /// Start value as written.
    pub start: Option<String>,
    /// Unit, if given.
    pub unit: Option<String>,
    /// Description.
    pub description: String,
}

/// What the orchestrator needs from a model description.
#[derive(Debug, Clone)]
pub struct ModelDescription {
    /// modelName.
    pub model_name: String,
    /// guid (instantiation token).
    pub guid: String,
    /// description.
    pub description: String,
    /// CoSimulation modelIdentifier.
    pub model_identifier: String,
    /// canGetAndSetFMUstate.
    pub can_get_and_set_state: bool,
    /// canHandleVariableCommunicationStepSize.
    pub variable_step: bool,
    /// canBeInstantiatedOnlyOncePerProcess.
    pub only_once_per_process: bool,
    /// DefaultExperiment (start, stop, step), each optional.
    pub default_experiment: (Option<f64>, Option<f64>, Option<f64>),
    /// Variables in file order.
    pub variables: Vec<Variable>,
    by_name: HashMap<String, usize>,
}

fn flag(s: &Option<String>) -> bool {
    matches!(s.as_deref(), Some("true") | Some("1"))
}

/// FMI 2.0 combinations of causality and variability (Table in section 2.2.7).
fn combination_allowed(causality: &str, variability: &str) -> bool {
    match causality {
        "parameter" | "calculatedParameter" => matches!(variability, "fixed" | "tunable"),
        "input" => matches!(variability, "discrete" | "continuous"),
        "output" => matches!(variability, "constant" | "discrete" | "continuous"),
        "local" => matches!(
            variability,
            "constant" | "fixed" | "tunable" | "discrete" | "continuous"
        ),
        "independent" => variability == "continuous",
        _ => false,
    }
}

impl ModelDescription {
    /// Every structural problem of the text, one line each (empty when sound).
    pub fn problems_in(text: &str) -> Vec<String> {
        match Self::raw(text) {
            Ok(raw) => Self::problems(&raw),
            Err(e) => vec![e],
        }
    }

    /// The parts read from the XML: unknown elements and attributes (vendor annotations,
    /// the model structure, units) are skipped; names are matched by their local part.
    fn raw(text: &str) -> Result<RawMd, String> {
        let doc = parse_tree(text).map_err(|e| format!("malformed XML: {e}"))?;
        let root = doc.root_element();
        let read = || -> Result<RawMd, String> {
            let variables = match children(root, "ModelVariables").next() {
                Some(m) => children(m, "ScalarVariable")
                    .map(RawVariable::read)
                    .collect::<Result<_, _>>()?,
                None => vec![],
            };
            Ok(RawMd {
                fmi_version: required(root, "fmiVersion")?,
                model_name: required(root, "modelName")?,
                guid: required(root, "guid")?,
                description: optional(root, "description"),
                co_simulation: first(root, "CoSimulation", |cs| {
                    Ok(RawCs {
                        model_identifier: required(cs, "modelIdentifier")?,
                        can_get_and_set_fmu_state: optional(cs, "canGetAndSetFMUstate"),
                        variable_step: optional(cs, "canHandleVariableCommunicationStepSize"),
                        only_once: optional(cs, "canBeInstantiatedOnlyOncePerProcess"),
                    })
                })?,
                default_experiment: first(root, "DefaultExperiment", |d| {
                    Ok(RawExperiment {
                        start_time: number(d, "startTime", "a number")?,
                        stop_time: number(d, "stopTime", "a number")?,
                        step_size: number(d, "stepSize", "a number")?,
                    })
                })?,
                variables,
            })
        };
        read().map_err(|e| format!("unexpected structure: {e}"))
    }

    /// Parses and checks a model description; all problems are reported in one message.
    ///
    /// ```
    /// use cosim::model_description::ModelDescription;
    /// let md = ModelDescription::parse(r#"<?xml version="1.0"?>
    /// <fmiModelDescription fmiVersion="2.0" modelName="Gain" guid="{1}">
    ///   <CoSimulation modelIdentifier="gain"/>
    ///   <ModelVariables>
    ///     <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    ///     <ScalarVariable name="y" valueReference="2" causality="output" variability="continuous"><Real/></ScalarVariable>
    ///   </ModelVariables>
    ///   <ModelStructure><Outputs><Unknown index="2"/></Outputs></ModelStructure>
    /// </fmiModelDescription>"#).unwrap();
    /// assert_eq!(md.model_identifier, "gain");
    /// assert_eq!(md.variable("y").unwrap().vr, 2);
    /// // a variable that breaks FMI 2.0's causality/variability table is refused by name
    /// let bad = ModelDescription::parse(r#"<fmiModelDescription fmiVersion="2.0" modelName="x" guid="g">
    ///   <CoSimulation modelIdentifier="x"/><ModelVariables>
    ///   <ScalarVariable name="p" valueReference="1" causality="parameter" variability="continuous"><Real start="1"/></ScalarVariable>
    ///   </ModelVariables><ModelStructure/></fmiModelDescription>"#);
    /// assert!(bad.unwrap_err().contains("p"));
    /// ```
    pub fn parse(text: &str) -> Result<ModelDescription, String> {
        let raw = Self::raw(text)?;
        let problems = Self::problems(&raw);
        if !problems.is_empty() {
            return Err(problems.join("; "));
        }
        let cs = raw.co_simulation.expect("checked");
        let mut variables = Vec::new();
        for v in raw.variables {
            let (var_type, t) = Self::type_of(&v).expect("checked");
            variables.push(Variable {
                start: t.start.clone(),
                unit: t.unit.clone(),
                name: v.name,
                vr: v.value_reference,
                var_type,
                causality: v.causality.unwrap_or_else(|| "local".into()),
                variability: v.variability.unwrap_or_else(|| "continuous".into()),
                description: v.description.unwrap_or_default(),
            });
        }
        let by_name = variables
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        let de = raw.default_experiment;
        Ok(ModelDescription {
            model_name: raw.model_name,
            guid: raw.guid,
            description: raw.description.unwrap_or_default(),
            model_identifier: cs.model_identifier.clone(),
            can_get_and_set_state: flag(&cs.can_get_and_set_fmu_state),
            variable_step: flag(&cs.variable_step),
            only_once_per_process: flag(&cs.only_once),
            default_experiment: de
                .map(|d| (d.start_time, d.stop_time, d.step_size))
                .unwrap_or((None, None, None)),
            variables,
            by_name,
        })
    }

    fn type_of(v: &RawVariable) -> Option<(VarType, &RawType)> {
        match v.types.as_slice() {
            [(ty, t)] => Some((*ty, t)),
            _ => None,
        }
    }

    /// Every structural problem, one line each (empty when the description is sound).
    fn problems(raw: &RawMd) -> Vec<String> {
        let mut p = Vec::new();
        if raw.fmi_version != "2.0" {
            p.push(format!("fmiVersion is {:?}, not 2.0", raw.fmi_version));
        }
        if raw.co_simulation.is_none() {
            p.push("no <CoSimulation> element: not a co-simulation FMU".into());
        }
        let vars = &raw.variables;
        let mut names = HashMap::new();
        let mut by_vr: HashMap<(VarType, u32), &str> = HashMap::new();
        for v in vars {
            if names.insert(v.name.as_str(), ()).is_some() {
                p.push(format!("variable {}: duplicate name", v.name));
            }
            let Some((ty, t)) = Self::type_of(v) else {
                p.push(format!(
                    "variable {}: needs exactly one type element",
                    v.name
                ));
                continue;
            };
            let causality = v.causality.as_deref().unwrap_or("local");
            let variability = v.variability.as_deref().unwrap_or("continuous");
            if !combination_allowed(causality, variability) {
                p.push(format!(
                    "variable {}: causality {causality:?} with variability {variability:?} is not allowed by FMI 2.0",
                    v.name
                ));
            }
            if variability == "continuous" && ty != VarType::Real {
                p.push(format!(
                    "variable {}: only Real variables can be continuous",
                    v.name
                ));
            }
            if matches!(causality, "parameter" | "input") && t.start.is_none() {
                p.push(format!(
                    "variable {}: a {causality} needs a start value",
                    v.name
                ));
            }
            if v.initial.as_deref() == Some("calculated") && t.start.is_some() {
                p.push(format!(
                    "variable {}: initial=\"calculated\" must not have a start value",
                    v.name
                ));
            }
            // FMI 2.0 allows aliases (same type and value reference); an alias must not be a
            // second input or parameter, which would make the value ambiguous to set
            if let Some(other) = by_vr.insert((ty, v.value_reference), v.name.as_str()) {
                if matches!(causality, "input" | "parameter") {
                    p.push(format!(
                        "variable {}: valueReference {} of type {} is already used by {other}",
                        v.name,
                        v.value_reference,
                        ty.name()
                    ));
                }
            }
        }
        p
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.by_name.get(name).map(|&i| &self.variables[i])
    }

    /// The outputs, in file order.
    pub fn outputs(&self) -> impl Iterator<Item = &Variable> {
        self.variables.iter().filter(|v| v.causality == "output")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MD: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}" vendorThing="x">
  <CoSimulation modelIdentifier="m" canGetAndSetFMUstate="true"/>
  <VendorAnnotations><Tool name="x"><Anything a="b"/></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="p" valueReference="1" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="y_alias" valueReference="2" causality="local"><Real/></ScalarVariable>
    <ScalarVariable name="e" valueReference="3" causality="input" variability="discrete"><Enumeration declaredType="E" start="1"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn lenient_with_vendor_content_and_aliases() {
        let md = ModelDescription::parse(MD).unwrap();
        assert_eq!(md.variables.len(), 4);
        assert!(md.can_get_and_set_state);
        assert_eq!(md.variable("e").unwrap().var_type, VarType::Integer);
        assert_eq!(md.outputs().count(), 1);
    }

    #[test]
    fn strict_where_the_standard_is() {
        let bad = MD.replace(r#"name="y_alias""#, r#"name="p""#).replace(
            r#"causality="input" variability="discrete""#,
            r#"causality="input" variability="fixed""#,
        );
        let e = ModelDescription::parse(&bad).unwrap_err();
        assert!(e.contains("variable p: duplicate name"), "{e}");
        assert!(
            e.contains("variable e: causality \"input\" with variability \"fixed\""),
            "{e}"
        );
        let e =
            ModelDescription::parse(&MD.replace("<CoSimulation", "<ModelExchange")).unwrap_err();
        assert!(e.contains("not a co-simulation FMU"), "{e}");
    }
}
