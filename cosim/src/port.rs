//! How the master addresses a variable of a component — a whole variable (a scalar or an
//! FMI 3.0 array) or one element of an array — and the rules a connection between two such
//! ports must keep (causality, type, shape).

use fmi_description::{ModelDescription, Variable};

/// A variable of a component as the master addresses it: the whole variable (a scalar or
/// an FMI 3.0 array) or one element of an array (`name[i]`, `name[i,j]`: 1-based, row-major).
#[derive(Debug, Clone, PartialEq)]
pub struct Port {
    /// The variable.
    pub variable: Variable,
    /// Its shape (empty for a scalar), structural parameters resolved.
    pub shape: Vec<usize>,
    /// The element picked (its row-major index), or None for the whole variable.
    pub element: Option<usize>,
}

impl Port {
    /// The values of the whole variable.
    pub fn count(&self) -> usize {
        self.shape.iter().product()
    }

    /// The values the port carries (1 for an element).
    pub fn width(&self) -> usize {
        if self.element.is_some() {
            1
        } else {
            self.count()
        }
    }

    /// The column names of its values: `prefix`, or for a whole array `prefix[i]` /
    /// `prefix[i,j]` (1-based, row-major).
    pub fn headers(&self, prefix: &str) -> Vec<String> {
        if self.element.is_some() || self.shape.is_empty() {
            return vec![prefix.to_string()];
        }
        (0..self.count())
            .map(|flat| {
                let mut rest = flat;
                let mut idx = vec![0; self.shape.len()];
                for (d, &n) in self.shape.iter().enumerate().rev() {
                    idx[d] = rest % n + 1;
                    rest /= n;
                }
                let idx: Vec<String> = idx.iter().map(usize::to_string).collect();
                format!("{prefix}[{}]", idx.join(","))
            })
            .collect()
    }

    /// The ports of each element of a whole array (the port itself otherwise).
    pub(crate) fn elements(&self) -> Vec<Port> {
        if self.element.is_some() || self.shape.is_empty() {
            return vec![self.clone()];
        }
        (0..self.count())
            .map(|i| Port {
                element: Some(i),
                ..self.clone()
            })
            .collect()
    }
}

/// The port `name` of a variable of `md`: a variable of that name, or an element
/// `base[i]`/`base[i,j]` of an array variable `base`; `structural(vr)` gives the structural
/// parameters' settings (their start values otherwise).
pub fn port(
    md: &ModelDescription,
    name: &str,
    structural: impl Fn(u32) -> Option<u64> + Copy,
) -> std::result::Result<Port, String> {
    if let Some(v) = md.variable(name) {
        return Ok(Port {
            shape: md.shape(v, structural)?,
            variable: v.clone(),
            element: None,
        });
    }
    let no = || format!("no variable named {name:?}");
    let (base, rest) = name.rsplit_once('[').ok_or_else(no)?;
    let inside = rest.strip_suffix(']').ok_or_else(no)?;
    let v = md.variable(base).ok_or_else(no)?;
    if !v.is_array() {
        return Err(format!("{base} is not an array, so {name} names nothing"));
    }
    let shape = md.shape(v, structural)?;
    let idx: Vec<usize> = inside
        .split(',')
        .map(|i| i.trim().parse::<usize>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| format!("{name}: the indices must be whole numbers from 1"))?;
    if idx.len() != shape.len() || idx.iter().zip(&shape).any(|(&i, &n)| i == 0 || i > n) {
        let dims: Vec<String> = shape.iter().map(usize::to_string).collect();
        return Err(format!(
            "{name}: no such element of {base}, an array of shape [{}] (indices from 1)",
            dims.join(",")
        ));
    }
    let flat = idx
        .iter()
        .zip(&shape)
        .fold(0, |acc, (&i, &n)| acc * n + (i - 1));
    Ok(Port {
        shape,
        variable: v.clone(),
        element: Some(flat),
    })
}

/// The name of a port for messages (`variable` or `variable[i]`).
pub(crate) fn port_name(p: &Port) -> String {
    match p.element {
        None => p.variable.name.clone(),
        Some(e) => {
            let whole = Port {
                element: None,
                ..p.clone()
            };
            whole.headers(&p.variable.name).swap_remove(e)
        }
    }
}

pub(crate) fn shape_text(p: &Port) -> String {
    if p.element.is_some() || p.shape.is_empty() {
        "a scalar".into()
    } else {
        let d: Vec<String> = p.shape.iter().map(usize::to_string).collect();
        format!("an array of shape [{}]", d.join(","))
    }
}

/// Whether `v` may drive a connection: an output or a parameter of some kind.
pub(crate) fn can_drive(v: &Variable) -> bool {
    matches!(
        v.causality.as_str(),
        "output" | "parameter" | "calculatedParameter" | "structuralParameter"
    )
}

/// Whether `v` may be set before initialisation: a parameter, an input, or a local with a
/// start value that is not a constant.
pub(crate) fn settable(v: &Variable) -> bool {
    (matches!(
        v.causality.as_str(),
        "parameter" | "input" | "structuralParameter"
    ) || (v.causality == "local" && v.start.is_some()))
        && v.variability != "constant"
}

/// `p`, or in FMI 2.0 the same port on the first variable of its alias set (the variables
/// of one value reference and type) that `can`: an alias name stands for its set.
pub(crate) fn alias_member(md: &ModelDescription, p: Port, can: fn(&Variable) -> bool) -> Port {
    let member = md.alias_set(&p.variable).find(|v| can(v)).cloned();
    match member {
        Some(variable) => Port { variable, ..p },
        None => p,
    }
}

pub(crate) fn connectable(from: &Port, to: &Port) -> std::result::Result<(), String> {
    let (fv, tv) = (&from.variable, &to.variable);
    if !can_drive(fv) {
        return Err(format!(
            "{} has causality {} and cannot drive a connection",
            fv.name, fv.causality
        ));
    }
    if tv.causality != "input" {
        return Err(format!(
            "{} has causality {} and cannot receive a connection (inputs only)",
            tv.name, tv.causality
        ));
    }
    if fv.var_type != tv.var_type {
        return Err(format!(
            "types differ: {} is {}, {} is {}",
            fv.name, fv.type_name, tv.name, tv.type_name
        ));
    }
    let scalar = |p: &Port| p.element.is_some() || p.shape.is_empty();
    if !(scalar(from) && scalar(to)) && (scalar(from) || scalar(to) || from.shape != to.shape) {
        return Err(format!(
            "shapes differ: {} is {}, {} is {} (an array connects whole to an array of the same shape, or element by element)",
            port_name(from),
            shape_text(from),
            port_name(to),
            shape_text(to)
        ));
    }
    Ok(())
}

/// Two ports of one variable that overlap (the same element, or a whole variable and any
/// part of it).
pub(crate) fn overlap(a: &Port, b: &Port) -> bool {
    a.variable.vr == b.variable.vr
        && a.variable.var_type == b.variable.var_type
        && (a.element.is_none() || b.element.is_none() || a.element == b.element)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_element_of_an_array_whose_name_holds_a_bracket() {
        // found by the fuzz target model_description_3: the index is after the last `[`
        let md = ModelDescription::parse(
            r#"<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="t">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <Int32 name="u[_ivec" valueReference="1" causality="input" start="5 6"><Dimension start="2"/></Int32>
  </ModelVariables>
</fmiModelDescription>"#,
        )
        .unwrap();
        let p = port(&md, "u[_ivec[2]", |_| None).unwrap();
        assert_eq!((p.variable.name.as_str(), p.element), ("u[_ivec", Some(1)));
        assert!(port(&md, "u[_ivec[3]", |_| None)
            .unwrap_err()
            .contains("no such element"));
        assert_eq!(p.headers("c")[0], "c");
        let whole = port(&md, "u[_ivec", |_| None).unwrap();
        assert_eq!(whole.headers("c.u[_ivec"), ["c.u[_ivec[1]", "c.u[_ivec[2]"]);
    }
}
