//! Reading any FMI 2.0 or FMI 3.0 `modelDescription.xml`: lenient where tools are (unknown
//! attributes, vendor annotations and, in 2.0, unknown child elements of a variable are
//! ignored), strict where the standards are (the causality/variability combinations of FMI
//! 2.0 section 2.2.7 and FMI 3.0 section 2.4.7.4, unique names, start values where they are
//! required, FMI 3.0's unique value references and array dimensions).
//!
//! Both versions read into one [`ModelDescription`]: a variable's [`VarType`] is the type
//! its values cross the FMI boundary as (FMI 2.0 `Real` is [`VarType::Float64`], `Integer`
//! and `Enumeration` are [`VarType::Int32`]; FMI 3.0 `Enumeration` is [`VarType::Int64`]),
//! and [`Variable::type_name`] keeps the element name as written. What this master does not
//! support is refused by name: FMI 3.0 clocks (and the event mode they need).
//!
//! The project's one reader of model descriptions: the co-simulation engine imports FMUs
//! through it and the build-time code generator reads the project's own files through it.
//! [`xml`] holds the XML helpers it shares with the engine's SSP reader (`roxmltree`).

pub mod xml;

use crate::xml::{attribute, children, number, parse_tree, required};
use std::collections::HashMap;

/// The FMI version of a model description.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FmiVersion {
    /// FMI 2.0.
    V2,
    /// FMI 3.0 (fmiVersion "3.0" or a 3.0.x patch release).
    V3,
}

impl FmiVersion {
    /// "2.0" or "3.0".
    pub fn name(self) -> &'static str {
        match self {
            FmiVersion::V2 => "2.0",
            FmiVersion::V3 => "3.0",
        }
    }
}

/// The type a variable's values cross the FMI boundary as (the `fmi2Get*`/`fmi3Get*`
/// function that reads it).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    /// fmi2Real, fmi3Float64.
    Float64,
    /// fmi3Float32.
    Float32,
    /// fmi3Int8.
    Int8,
    /// fmi3UInt8.
    UInt8,
    /// fmi3Int16.
    Int16,
    /// fmi3UInt16.
    UInt16,
    /// fmi2Integer (and 2.0 Enumeration), fmi3Int32.
    Int32,
    /// fmi3UInt32.
    UInt32,
    /// fmi3Int64 (and 3.0 Enumeration).
    Int64,
    /// fmi3UInt64.
    UInt64,
    /// fmi2Boolean, fmi3Boolean.
    Boolean,
    /// fmi2String, fmi3String.
    String,
    /// fmi3Binary.
    Binary,
}

impl VarType {
    /// The FMI 3.0 type name (`Float64`, `Int32`, …).
    pub fn name(self) -> &'static str {
        match self {
            VarType::Float64 => "Float64",
            VarType::Float32 => "Float32",
            VarType::Int8 => "Int8",
            VarType::UInt8 => "UInt8",
            VarType::Int16 => "Int16",
            VarType::UInt16 => "UInt16",
            VarType::Int32 => "Int32",
            VarType::UInt32 => "UInt32",
            VarType::Int64 => "Int64",
            VarType::UInt64 => "UInt64",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Binary => "Binary",
        }
    }

    /// Floating-point (may be continuous).
    pub fn is_float(self) -> bool {
        matches!(self, VarType::Float64 | VarType::Float32)
    }

    /// An integer type (may size an array).
    pub fn is_integer(self) -> bool {
        matches!(
            self,
            VarType::Int8
                | VarType::UInt8
                | VarType::Int16
                | VarType::UInt16
                | VarType::Int32
                | VarType::UInt32
                | VarType::Int64
                | VarType::UInt64
        )
    }
}

/// The type of an FMI 2.0 type element (`Real`, `Integer`, `Enumeration`, `Boolean`,
/// `String`), with its name as written.
fn type_2(tag: &str) -> Option<(VarType, &'static str)> {
    Some(match tag {
        "Real" => (VarType::Float64, "Real"),
        "Integer" => (VarType::Int32, "Integer"),
        "Enumeration" => (VarType::Int32, "Enumeration"),
        "Boolean" => (VarType::Boolean, "Boolean"),
        "String" => (VarType::String, "String"),
        _ => return None,
    })
}

/// The type of an FMI 3.0 variable element, with its name as written (None for `Clock`,
/// which is refused by name, and for unknown elements).
fn type_3(tag: &str) -> Option<(VarType, &'static str)> {
    let t = match tag {
        "Float64" => VarType::Float64,
        "Float32" => VarType::Float32,
        "Int8" => VarType::Int8,
        "UInt8" => VarType::UInt8,
        "Int16" => VarType::Int16,
        "UInt16" => VarType::UInt16,
        "Int32" => VarType::Int32,
        "UInt32" => VarType::UInt32,
        "Int64" => VarType::Int64,
        "UInt64" => VarType::UInt64,
        "Boolean" => VarType::Boolean,
        "String" => VarType::String,
        "Binary" => VarType::Binary,
        "Enumeration" => return Some((VarType::Int64, "Enumeration")),
        _ => return None,
    };
    Some((t, t.name()))
}

/// The most values one array variable may hold (2^24): beyond it a model description's
/// array is refused, rather than allocated.
pub const MAX_ARRAY_VALUES: u64 = 1 << 24;

/// One dimension of an FMI 3.0 array variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dimension {
    /// `<Dimension start="n"/>`: a fixed size.
    Fixed(u64),
    /// `<Dimension valueReference="vr"/>`: the value of a structural parameter (or constant).
    Variable(u32),
}

/// The parts of the XML that are read, before the checks.
#[derive(Debug)]
struct RawMd {
    fmi_version: String,
    model_name: String,
    /// guid (2.0) or instantiationToken (3.0).
    token: Option<String>,
    description: Option<String>,
    co_simulation: Option<RawCs>,
    default_experiment: Option<RawExperiment>,
    variables: Vec<RawVariable>,
}

impl RawMd {
    fn version(&self) -> Option<FmiVersion> {
        match self.fmi_version.as_str() {
            "2.0" => Some(FmiVersion::V2),
            v if v == "3.0" || v.starts_with("3.0.") => Some(FmiVersion::V3),
            _ => None,
        }
    }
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
struct RawVariable {
    name: String,
    value_reference: u32,
    description: Option<String>,
    causality: Option<String>,
    variability: Option<String>,
    initial: Option<String>,
    /// The type (None: no or several type elements in 2.0; an unknown or unsupported
    /// element in 3.0, named by `unsupported`).
    var_type: Option<(VarType, &'static str)>,
    /// Why the variable's type is not read (3.0: the element name and the reason).
    unsupported: Option<String>,
    start: Option<String>,
    /// How many start values are given (a list in 3.0).
    start_count: usize,
    unit: Option<String>,
    /// `min` and `max` as written (2.0: of the type element).
    min: Option<String>,
    max: Option<String>,
    dimensions: Vec<Result<Dimension, String>>,
    /// FMI 3.0 `<Alias>` children.
    aliases: Vec<Alias>,
    /// FMI 2.0: the variable carries FMI 1.0's `alias="negatedAlias"`.
    negated: bool,
}

/// An FMI 3.0 `<Alias>` of a variable: another name for the same value.
#[derive(Debug, Clone, PartialEq)]
pub struct Alias {
    /// Its name.
    pub name: String,
    /// Its description (empty if none).
    pub description: String,
    /// Its display unit, if given (the value itself is the variable's, in its unit).
    pub display_unit: Option<String>,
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

/// The value reference of a variable element.
fn value_reference(v: roxmltree::Node, name: &str) -> Result<u32, String> {
    number(v, "valueReference", "an unsigned 32-bit integer")?.ok_or_else(|| {
        format!(
            "variable {name}: <{}> has no valueReference attribute",
            v.tag_name().name()
        )
    })
}

impl RawVariable {
    /// The attributes every variable element has (name, value reference, description,
    /// causality, variability, initial), no type yet.
    fn attributes(v: roxmltree::Node) -> Result<RawVariable, String> {
        let name = required(v, "name")?;
        Ok(RawVariable {
            value_reference: value_reference(v, &name)?,
            description: optional(v, "description"),
            causality: optional(v, "causality"),
            variability: optional(v, "variability"),
            initial: optional(v, "initial"),
            var_type: None,
            unsupported: None,
            start: None,
            start_count: 0,
            unit: None,
            min: None,
            max: None,
            dimensions: vec![],
            aliases: vec![],
            negated: false,
            name,
        })
    }

    /// An FMI 2.0 `<ScalarVariable>`: its one type element (Real, Integer, Boolean,
    /// String, Enumeration as Integer) among any others.
    fn read_2(v: roxmltree::Node) -> Result<RawVariable, String> {
        let base = RawVariable::attributes(v)?;
        let types: Vec<_> = v
            .children()
            .filter(|c| c.is_element())
            .filter_map(|c| type_2(c.tag_name().name()).map(|t| (t, c)))
            .collect();
        let (var_type, element) = match types.as_slice() {
            [(t, c)] => (Some(*t), Some(*c)),
            _ => (None, None),
        };
        let type_attribute = |name| element.and_then(|c| optional(c, name));
        let start = type_attribute("start");
        Ok(RawVariable {
            var_type,
            start_count: start.is_some() as usize,
            start,
            unit: type_attribute("unit"),
            min: type_attribute("min"),
            max: type_attribute("max"),
            negated: attribute(v, "alias") == Some("negatedAlias"),
            ..base
        })
    }

    /// An FMI 3.0 variable element (`<Float64>`, `<Int8>`, …, `<Binary>`): its start
    /// value(s) (an attribute list, or `<Start value>` children for String and Binary) and
    /// `<Dimension>`s.
    fn read_3(v: roxmltree::Node) -> Result<RawVariable, String> {
        let tag = v.tag_name().name();
        if tag == "Alias" {
            return Err(format!(
                "<Alias name=\"{}\"> directly under <ModelVariables> names no variable: an FMI 3.0 alias is a child of the variable element it names",
                attribute(v, "name").unwrap_or("")
            ));
        }
        let base = RawVariable::attributes(v)?;
        let name = &base.name;
        let var_type = type_3(tag);
        let unsupported = if tag == "Clock" || attribute(v, "clocks").is_some() {
            Some(format!(
                "variable {name}: {} need event mode, which this master does not use (FMI 3.0 clocks are not supported)",
                if tag == "Clock" { "Clock variables" } else { "clocked variables" }
            ))
        } else if var_type.is_none() {
            Some(format!(
                "variable {name}: unknown variable type element <{tag}> (FMI 3.0 has Float32, Float64, Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Boolean, String, Binary, Enumeration and Clock)"
            ))
        } else {
            None
        };
        let (start, start_count) = if matches!(tag, "String" | "Binary") {
            let starts: Vec<String> = children(v, "Start")
                .map(|s| required(s, "value"))
                .collect::<Result<_, _>>()?;
            let count = starts.len();
            (starts.into_iter().next().filter(|_| count == 1), count)
        } else {
            let start = optional(v, "start");
            let count = start.as_deref().map_or(0, |s| s.split_whitespace().count());
            (start, count)
        };
        let aliases = children(v, "Alias")
            .map(|a| {
                Ok(Alias {
                    name: required(a, "name").map_err(|e| format!("variable {name}: {e}"))?,
                    description: optional(a, "description").unwrap_or_default(),
                    display_unit: optional(a, "displayUnit"),
                })
            })
            .collect::<Result<_, String>>()?;
        let dimensions = children(v, "Dimension")
            .map(|d| {
                match (
                    number::<u64>(d, "start", "an unsigned 64-bit integer"),
                    number::<u32>(d, "valueReference", "an unsigned 32-bit integer"),
                ) {
                    (Ok(Some(n)), Ok(None)) => Ok(Dimension::Fixed(n)),
                    (Ok(None), Ok(Some(vr))) => Ok(Dimension::Variable(vr)),
                    (Err(e), _) | (_, Err(e)) => Err(e),
                    _ => Err("<Dimension> needs exactly one of start and valueReference".into()),
                }
            })
            .collect();
        Ok(RawVariable {
            var_type,
            unsupported,
            start,
            start_count,
            unit: optional(v, "unit"),
            min: optional(v, "min"),
            max: optional(v, "max"),
            dimensions,
            aliases,
            ..base
        })
    }
}

/// One variable (a scalar, or in FMI 3.0 an array of [`Variable::dimensions`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name.
    pub name: String,
    /// Value reference.
    pub vr: u32,
    /// The type its values are transferred as.
    pub var_type: VarType,
    /// The type element as written (`Real`, `Integer`, `Enumeration`, `Float64`, …).
    pub type_name: &'static str,
    /// Causality (default "local").
    pub causality: String,
    /// Variability (default "continuous" in FMI 2.0; in FMI 3.0 "continuous" for Float32
    /// and Float64, "discrete" for the others).
    pub variability: String,
    /// Start value as written (an array's: the blank-separated list; a String or Binary
    /// variable's: its one `<Start value>`).
    pub start: Option<String>,
    /// Unit, if given.
    pub unit: Option<String>,
    /// `initial` as written (None: not given; the default depends on causality and
    /// variability).
    pub initial: Option<String>,
    /// `min` as written, if given.
    pub min: Option<String>,
    /// `max` as written, if given.
    pub max: Option<String>,
    /// Description.
    pub description: String,
    /// Array dimensions, outermost first (empty for a scalar).
    pub dimensions: Vec<Dimension>,
    /// Its FMI 3.0 `<Alias>` names (FMI 2.0 aliases are variables of their own that share
    /// the value reference: [`ModelDescription::alias_of`]).
    pub aliases: Vec<Alias>,
}

impl Variable {
    /// An FMI 3.0 array variable.
    pub fn is_array(&self) -> bool {
        !self.dimensions.is_empty()
    }
}

/// What the orchestrator needs from a model description.
#[derive(Debug, Clone)]
pub struct ModelDescription {
    /// The FMI version.
    pub fmi_version: FmiVersion,
    /// modelName.
    pub model_name: String,
    /// guid (FMI 2.0) or instantiationToken (FMI 3.0), passed to the FMU's instantiation.
    pub guid: String,
    /// description.
    pub description: String,
    /// CoSimulation modelIdentifier.
    pub model_identifier: String,
    /// canGetAndSetFMUstate (2.0), canGetAndSetFMUState (3.0).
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

/// The combinations of causality and variability FMI 2.0 (section 2.2.7) and FMI 3.0
/// (section 2.4.7.4, which adds structuralParameter) allow.
fn combination_allowed(version: FmiVersion, causality: &str, variability: &str) -> bool {
    match causality {
        "parameter" | "calculatedParameter" => matches!(variability, "fixed" | "tunable"),
        "structuralParameter" => {
            version == FmiVersion::V3 && matches!(variability, "fixed" | "tunable")
        }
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

/// The default variability: "continuous" in FMI 2.0; in FMI 3.0 "continuous" for
/// floating-point types and "discrete" for the others.
fn default_variability(version: FmiVersion, ty: Option<VarType>) -> &'static str {
    match (version, ty) {
        (FmiVersion::V3, Some(t)) if !t.is_float() => "discrete",
        _ => "continuous",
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

    /// The parts read from the XML: unknown attributes and vendor annotations, the model
    /// structure and units are skipped; names are matched by their local part.
    fn raw(text: &str) -> Result<RawMd, String> {
        let doc = parse_tree(text).map_err(|e| format!("malformed XML: {e}"))?;
        let root = doc.root_element();
        let read = || -> Result<RawMd, String> {
            let fmi_version = required(root, "fmiVersion")?;
            let v3 = fmi_version.starts_with('3');
            let variables = match children(root, "ModelVariables").next() {
                Some(m) if v3 => m
                    .children()
                    .filter(|c| c.is_element())
                    .map(RawVariable::read_3)
                    .collect::<Result<_, _>>()?,
                Some(m) => children(m, "ScalarVariable")
                    .map(RawVariable::read_2)
                    .collect::<Result<_, _>>()?,
                None => vec![],
            };
            Ok(RawMd {
                token: optional(root, if v3 { "instantiationToken" } else { "guid" }),
                fmi_version,
                model_name: required(root, "modelName")?,
                description: optional(root, "description"),
                co_simulation: first(root, "CoSimulation", |cs| {
                    Ok(RawCs {
                        model_identifier: required(cs, "modelIdentifier")?,
                        can_get_and_set_fmu_state: optional(
                            cs,
                            if v3 {
                                "canGetAndSetFMUState"
                            } else {
                                "canGetAndSetFMUstate"
                            },
                        ),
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
    /// use fmi_description::{FmiVersion, ModelDescription, VarType};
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
    /// // the same in FMI 3.0, with an array output of three values
    /// let md3 = ModelDescription::parse(r#"<fmiModelDescription fmiVersion="3.0" modelName="Gain" instantiationToken="{1}">
    ///   <CoSimulation modelIdentifier="gain"/>
    ///   <ModelVariables>
    ///     <Float64 name="u" valueReference="1" causality="input" start="0"/>
    ///     <Float64 name="y" valueReference="2" causality="output"><Dimension start="3"/></Float64>
    ///   </ModelVariables>
    /// </fmiModelDescription>"#).unwrap();
    /// assert_eq!(md3.fmi_version, FmiVersion::V3);
    /// assert_eq!(md3.variable("y").unwrap().var_type, VarType::Float64);
    /// assert_eq!(md3.shape(md3.variable("y").unwrap(), |_| None).unwrap(), vec![3]);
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
        let version = raw.version().expect("checked");
        let cs = raw.co_simulation.expect("checked");
        let mut variables = Vec::new();
        for v in raw.variables {
            let (var_type, type_name) = v.var_type.expect("checked");
            variables.push(Variable {
                start: v.start,
                unit: v.unit,
                initial: v.initial,
                min: v.min,
                max: v.max,
                name: v.name,
                vr: v.value_reference,
                var_type,
                type_name,
                causality: v.causality.unwrap_or_else(|| "local".into()),
                variability: v
                    .variability
                    .unwrap_or_else(|| default_variability(version, Some(var_type)).into()),
                description: v.description.unwrap_or_default(),
                dimensions: v
                    .dimensions
                    .into_iter()
                    .map(|d| d.expect("checked"))
                    .collect(),
                aliases: v.aliases,
            });
        }
        // every name, a variable's or an alias's (unique: checked), to its variable
        let by_name = variables
            .iter()
            .enumerate()
            .flat_map(|(i, v)| {
                std::iter::once(v.name.clone())
                    .chain(v.aliases.iter().map(|a| a.name.clone()))
                    .map(move |n| (n, i))
            })
            .collect();
        let de = raw.default_experiment;
        Ok(ModelDescription {
            fmi_version: version,
            model_name: raw.model_name,
            guid: raw.token.expect("checked"),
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

    /// Every structural problem, one line each (empty when the description is sound).
    fn problems(raw: &RawMd) -> Vec<String> {
        let mut p = Vec::new();
        let Some(version) = raw.version() else {
            return vec![format!(
                "fmiVersion is {:?}, not 2.0 or 3.0",
                raw.fmi_version
            )];
        };
        if raw.token.is_none() {
            p.push(match version {
                FmiVersion::V2 => "<fmiModelDescription> has no guid attribute".to_string(),
                FmiVersion::V3 => {
                    "<fmiModelDescription> has no instantiationToken attribute".to_string()
                }
            });
        }
        if raw.co_simulation.is_none() {
            p.push("no <CoSimulation> element: not a co-simulation FMU".into());
        }
        let vars = &raw.variables;
        let by_vr: HashMap<u32, &RawVariable> =
            vars.iter().map(|v| (v.value_reference, v)).collect();
        let mut names = HashMap::new();
        let mut seen_vr: HashMap<(Option<VarType>, u32), &str> = HashMap::new();
        // the variables' names first, so that an alias that takes one is named as the clash
        for v in vars {
            if names.insert(v.name.as_str(), ()).is_some() {
                p.push(format!("variable {}: duplicate name", v.name));
            }
        }
        let mut alias_names: HashMap<&str, &str> = HashMap::new();
        for v in vars {
            for a in &v.aliases {
                if names.contains_key(a.name.as_str()) {
                    p.push(format!(
                        "variable {}: its alias {} takes the name of a variable",
                        v.name, a.name
                    ));
                } else if let Some(other) = alias_names.insert(a.name.as_str(), v.name.as_str()) {
                    p.push(format!(
                        "variable {}: its alias {} is already an alias of {other}",
                        v.name, a.name
                    ));
                }
            }
            if v.negated {
                p.push(format!(
                    "variable {}: alias=\"negatedAlias\" is FMI 1.0's; FMI 2.0 has no negated aliases (a variable that shares a value reference has the same value), so its value cannot be read with a sign",
                    v.name
                ));
            }
        }
        for v in vars {
            if let Some(why) = &v.unsupported {
                p.push(why.clone());
                continue;
            }
            let Some((ty, type_name)) = v.var_type else {
                p.push(format!(
                    "variable {}: needs exactly one type element",
                    v.name
                ));
                continue;
            };
            let causality = v.causality.as_deref().unwrap_or("local");
            let variability = v
                .variability
                .as_deref()
                .unwrap_or(default_variability(version, Some(ty)));
            if !combination_allowed(version, causality, variability) {
                p.push(format!(
                    "variable {}: causality {causality:?} with variability {variability:?} is not allowed by FMI {}",
                    v.name,
                    version.name()
                ));
            }
            if variability == "continuous" && !ty.is_float() {
                p.push(format!(
                    "variable {}: only {} variables can be continuous, not {type_name}",
                    v.name,
                    match version {
                        FmiVersion::V2 => "Real",
                        FmiVersion::V3 => "Float32 and Float64",
                    }
                ));
            }
            if matches!(causality, "parameter" | "input" | "structuralParameter")
                && v.start_count == 0
            {
                p.push(format!(
                    "variable {}: a {causality} needs a start value",
                    v.name
                ));
            }
            if v.initial.as_deref() == Some("calculated") && v.start_count > 0 {
                p.push(format!(
                    "variable {}: initial=\"calculated\" must not have a start value",
                    v.name
                ));
            }
            let key = match version {
                // FMI 2.0 allows aliases (same type and value reference); an alias must not
                // be a second input or parameter, which would make the value ambiguous to set
                FmiVersion::V2 => (Some(ty), v.value_reference),
                // FMI 3.0: value references are unique (aliases are <Alias> elements)
                FmiVersion::V3 => (None, v.value_reference),
            };
            if let Some(other) = seen_vr.insert(key, v.name.as_str()) {
                if version == FmiVersion::V3 || matches!(causality, "input" | "parameter") {
                    p.push(format!(
                        "variable {}: valueReference {} is already used by {other}",
                        v.name, v.value_reference
                    ));
                }
            }
            Self::dimension_problems(v, &by_vr, &mut p);
        }
        p
    }

    /// The problems of an FMI 3.0 variable's dimensions: each fixed or referring to a
    /// structural parameter (or constant) of an integer type with a start value; a fixed
    /// size within [`MAX_ARRAY_VALUES`]; an array's start values one or as many as its fixed
    /// size.
    fn dimension_problems(
        v: &RawVariable,
        by_vr: &HashMap<u32, &RawVariable>,
        p: &mut Vec<String>,
    ) {
        // the product of the fixed dimensions (None past the limit), and whether all are fixed
        let mut size: Option<u64> = Some(1);
        let mut all_fixed = true;
        for d in &v.dimensions {
            match d {
                Err(e) => p.push(format!("variable {}: {e}", v.name)),
                Ok(Dimension::Fixed(n)) => {
                    size = size
                        .and_then(|s| s.checked_mul(*n))
                        .filter(|&s| s <= MAX_ARRAY_VALUES)
                }
                Ok(Dimension::Variable(vr)) => {
                    all_fixed = false;
                    match by_vr.get(vr) {
                        None => p.push(format!(
                            "variable {}: <Dimension valueReference=\"{vr}\"> names no variable",
                            v.name
                        )),
                        Some(s) => {
                            let structural = s.causality.as_deref() == Some("structuralParameter")
                                || s.variability.as_deref() == Some("constant");
                            let integer = s.var_type.is_some_and(|(t, _)| t.is_integer());
                            if !structural
                                || !integer
                                || !s.dimensions.is_empty()
                                || s.start.is_none()
                            {
                                p.push(format!(
                                    "variable {}: the dimension's size {} must be a scalar structural parameter or constant of an integer type with a start value",
                                    v.name, s.name
                                ));
                            }
                        }
                    }
                }
            }
        }
        if v.dimensions.is_empty() {
            return;
        }
        match size {
            None => p.push(format!(
                "variable {}: an array of more values than this master takes ({MAX_ARRAY_VALUES})",
                v.name
            )),
            Some(n) if all_fixed && v.start_count > 1 && v.start_count as u64 != n => {
                p.push(format!(
                    "variable {}: {} start values for an array of {n}",
                    v.name, v.start_count
                ))
            }
            _ => {}
        }
    }

    /// The variable called `name`, or that an FMI 3.0 `<Alias>` called `name` names.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.by_name.get(name).map(|&i| &self.variables[i])
    }

    /// The variable whose value reference is `vr` (the first, for a 2.0 alias).
    pub fn by_vr(&self, vr: u32) -> Option<&Variable> {
        self.variables.iter().find(|v| v.vr == vr)
    }

    /// `v` and, in FMI 2.0, the other variables of its alias set (the same transfer type
    /// and value reference: one value), `v` first.
    pub fn alias_set<'a>(&'a self, v: &'a Variable) -> impl Iterator<Item = &'a Variable> + 'a {
        let v2 = self.fmi_version == FmiVersion::V2;
        std::iter::once(v).chain(
            self.variables.iter().filter(move |w| {
                v2 && w.vr == v.vr && w.var_type == v.var_type && w.name != v.name
            }),
        )
    }

    /// FMI 2.0: the variable that `v` is an alias of — the first variable of the same
    /// transfer type and value reference, if that is another one. None in FMI 3.0 (its
    /// aliases are [`Variable::aliases`]).
    pub fn alias_of(&self, v: &Variable) -> Option<&Variable> {
        if self.fmi_version != FmiVersion::V2 {
            return None;
        }
        self.variables
            .iter()
            .find(|w| w.vr == v.vr && w.var_type == v.var_type)
            .filter(|w| w.name != v.name)
    }

    /// The outputs, in file order.
    pub fn outputs(&self) -> impl Iterator<Item = &Variable> {
        self.variables.iter().filter(|v| v.causality == "output")
    }

    /// The shape of `v` (empty for a scalar): each dimension fixed, or the value of its
    /// structural parameter — `value(vr)` when it gives one (a setting), else its start.
    pub fn shape(
        &self,
        v: &Variable,
        value: impl Fn(u32) -> Option<u64>,
    ) -> Result<Vec<usize>, String> {
        let shape: Vec<usize> = v
            .dimensions
            .iter()
            .map(|d| {
                let n = match *d {
                    Dimension::Fixed(n) => n,
                    Dimension::Variable(vr) => match value(vr) {
                        Some(n) => n,
                        None => {
                            let s = self.by_vr(vr).ok_or_else(|| {
                                format!("{}: no variable with valueReference {vr}", v.name)
                            })?;
                            let start = s.start.as_deref().ok_or_else(|| {
                                format!("{}: its size {} has no start value", v.name, s.name)
                            })?;
                            start.trim().parse().map_err(|_| {
                                format!(
                                    "{}: its size {} has the start value {start:?}, not a valid size",
                                    v.name, s.name
                                )
                            })?
                        }
                    },
                };
                usize::try_from(n)
                    .ok()
                    .filter(|&n| n as u64 <= MAX_ARRAY_VALUES)
                    .ok_or_else(|| format!("{}: dimension {n} is too large", v.name))
            })
            .collect::<Result<_, _>>()?;
        // each dimension is at most 2^24, so the product of two fits; of more it is checked
        let total = shape
            .iter()
            .try_fold(1u64, |acc, &n| acc.checked_mul(n as u64));
        match total {
            Some(n) if n <= MAX_ARRAY_VALUES => Ok(shape),
            _ => Err(format!(
                "{}: an array of more values than this master takes ({MAX_ARRAY_VALUES})",
                v.name
            )),
        }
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

    /// An FMI 3.0 variable with two `<Alias>` children: each name resolves to it, with its
    /// description and display unit kept; FMI 2.0 variables that share a value reference and
    /// type are one alias set.
    #[test]
    fn aliases_name_their_variable() {
        let md = ModelDescription::parse(r#"<fmiModelDescription fmiVersion="3.0" modelName="b" instantiationToken="t">
  <CoSimulation modelIdentifier="b"/>
  <ModelVariables>
    <Float64 name="h" valueReference="1" causality="output" unit="m"><Alias name="h_ft" description="in feet" displayUnit="ft"/><Alias name="height"/></Float64>
    <Float64 name="v" valueReference="2" causality="output"/>
  </ModelVariables>
</fmiModelDescription>"#)
        .unwrap();
        for name in ["h", "h_ft", "height"] {
            assert_eq!(
                md.variable(name).map(|v| v.name.as_str()),
                Some("h"),
                "{name}"
            );
        }
        let h = md.variable("h").unwrap();
        assert_eq!(h.aliases.len(), 2);
        assert_eq!(h.aliases[0].display_unit.as_deref(), Some("ft"));
        assert_eq!(h.aliases[0].description, "in feet");
        assert!(md.variable("v_ft").is_none());
        assert!(md.alias_of(h).is_none());
        let md2 = ModelDescription::parse(MD).unwrap();
        let alias = md2.variable("y_alias").unwrap();
        assert_eq!(md2.alias_of(alias).map(|v| v.name.as_str()), Some("y"));
        let set: Vec<&str> = md2.alias_set(alias).map(|v| v.name.as_str()).collect();
        assert_eq!(set, ["y_alias", "y"]);
        assert!(md2.alias_of(md2.variable("y").unwrap()).is_none());
    }

    /// An alias that takes a variable's name or another alias's, and FMI 1.0's negated alias
    /// in an FMI 2.0 file: refused by name.
    #[test]
    fn alias_clashes_and_negated_aliases_are_refused() {
        let three = |body: &str| {
            ModelDescription::parse(&format!(
                r#"<fmiModelDescription fmiVersion="3.0" modelName="b" instantiationToken="t"><CoSimulation modelIdentifier="b"/><ModelVariables>{body}</ModelVariables></fmiModelDescription>"#
            ))
            .unwrap_err()
        };
        let e = three(
            r#"<Float64 name="h" valueReference="1" causality="output"><Alias name="v"/></Float64><Float64 name="v" valueReference="2" causality="output"/>"#,
        );
        assert!(
            e.contains("variable h: its alias v takes the name of a variable"),
            "{e}"
        );
        let e = three(
            r#"<Float64 name="h" valueReference="1" causality="output"><Alias name="a"/></Float64><Float64 name="v" valueReference="2" causality="output"><Alias name="a"/></Float64>"#,
        );
        assert!(
            e.contains("variable v: its alias a is already an alias of h"),
            "{e}"
        );
        let e = three(
            r#"<Float64 name="h" valueReference="1" causality="output"><Alias description="no name"/></Float64>"#,
        );
        assert!(
            e.contains("variable h: <Alias> has no name attribute"),
            "{e}"
        );
        let e = three(
            r#"<Float64 name="h" valueReference="1" causality="output"/><Alias name="h_ft"/>"#,
        );
        assert!(
            e.contains("<Alias name=\"h_ft\"> directly under <ModelVariables> names no variable"),
            "{e}"
        );
        let e = ModelDescription::parse(&MD.replace(
            r#"name="y_alias" valueReference="2" causality="local""#,
            r#"name="y_alias" valueReference="2" causality="local" alias="negatedAlias""#,
        ))
        .unwrap_err();
        assert!(
            e.contains("variable y_alias: alias=\"negatedAlias\" is FMI 1.0's"),
            "{e}"
        );
    }

    #[test]
    fn lenient_with_vendor_content_and_aliases() {
        let md = ModelDescription::parse(MD).unwrap();
        assert_eq!(md.variables.len(), 4);
        assert!(md.can_get_and_set_state);
        assert_eq!(md.variable("e").unwrap().var_type, VarType::Int32);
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

    const MD3: &str = r#"<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="{t}">
  <CoSimulation modelIdentifier="m" canGetAndSetFMUState="true"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent"/>
    <UInt64 name="n" valueReference="1" causality="structuralParameter" variability="fixed" start="4"/>
    <Float64 name="u" valueReference="2" causality="input" start="1 2 3"><Dimension start="3"/></Float64>
    <Float64 name="m" valueReference="3" causality="output"><Dimension start="2"/><Dimension start="3"/></Float64>
    <Float64 name="d" valueReference="4" causality="output"><Dimension valueReference="1"/></Float64>
    <Int8 name="i" valueReference="5" causality="input" start="-3"/>
    <String name="s" valueReference="6" causality="parameter" variability="fixed"><Start value="a b"/></String>
    <Enumeration name="e" valueReference="7" declaredType="E" causality="output"/>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn fmi3_types_arrays_and_defaults() {
        let md = ModelDescription::parse(MD3).unwrap();
        assert_eq!(md.fmi_version, FmiVersion::V3);
        assert_eq!(md.guid, "{t}");
        assert!(md.can_get_and_set_state);
        let shape = |n: &str| md.shape(md.variable(n).unwrap(), |_| None).unwrap();
        assert_eq!(shape("u"), vec![3]);
        assert_eq!(shape("m"), vec![2, 3]);
        assert_eq!(shape("d"), vec![4]);
        assert_eq!(shape("i"), Vec::<usize>::new());
        // a structural parameter's setting sizes the array
        let d = md.variable("d").unwrap();
        assert_eq!(md.shape(d, |vr| (vr == 1).then_some(7)).unwrap(), vec![7]);
        // 3.0 defaults: discrete unless floating-point
        assert_eq!(md.variable("i").unwrap().variability, "discrete");
        assert_eq!(md.variable("u").unwrap().variability, "continuous");
        assert_eq!(md.variable("s").unwrap().start.as_deref(), Some("a b"));
        let e = md.variable("e").unwrap();
        assert_eq!((e.var_type, e.type_name), (VarType::Int64, "Enumeration"));
    }

    #[test]
    fn fmi3_refusals_are_named() {
        let bad = |from: &str, to: &str| {
            assert!(MD3.contains(from), "{from}");
            ModelDescription::parse(&MD3.replace(from, to)).unwrap_err()
        };
        let e = bad(r#"<Int8 name="i""#, r#"<Float128 name="i""#);
        assert!(
            e.contains("variable i: unknown variable type element <Float128>"),
            "{e}"
        );
        let e = bad(
            r#"<Int8 name="i" valueReference="5" causality="input" start="-3"/>"#,
            r#"<Clock name="c" valueReference="5" causality="input"/>"#,
        );
        assert!(
            e.contains("variable c: Clock variables need event mode"),
            "{e}"
        );
        let e = bad(r#"start="1 2 3""#, r#"start="1 2""#);
        assert!(
            e.contains("variable u: 2 start values for an array of 3"),
            "{e}"
        );
        let e = bad(
            r#"<Dimension valueReference="1"/>"#,
            r#"<Dimension valueReference="2"/>"#,
        );
        assert!(
            e.contains("variable d: the dimension's size u must be"),
            "{e}"
        );
        let e = bad(r#"valueReference="7""#, r#"valueReference="6""#);
        assert!(
            e.contains("variable e: valueReference 6 is already used by s"),
            "{e}"
        );
        let e = bad(
            r#"<Dimension start="2"/><Dimension start="3"/>"#,
            r#"<Dimension start="16777216"/><Dimension start="16777216"/>"#,
        );
        assert!(
            e.contains("variable m: an array of more values than this master takes (16777216)"),
            "{e}"
        );
        let e = bad(r#" instantiationToken="{t}""#, "");
        assert!(e.contains("no instantiationToken"), "{e}");
        let e = bad(
            r#"causality="input" start="-3""#,
            r#"causality="input" variability="continuous" start="-3""#,
        );
        assert!(
            e.contains(
                "variable i: only Float32 and Float64 variables can be continuous, not Int8"
            ),
            "{e}"
        );
        let e = bad(
            r#"<CoSimulation modelIdentifier="m" canGetAndSetFMUState="true"/>"#,
            r#"<ModelExchange modelIdentifier="m"/>"#,
        );
        assert!(e.contains("not a co-simulation FMU"), "{e}");
    }
}
