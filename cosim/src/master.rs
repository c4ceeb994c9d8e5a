//! The fixed-step co-simulation master: instantiation of a system, initialisation with
//! output-to-input propagation, Jacobi or Gauss–Seidel stepping, recording.
//!
//! - Jacobi (default): at each communication point every input receives the outputs of the
//!   same point, then every component steps.
//! - Gauss–Seidel: components step in the order of the connection graph (a topological
//!   order; in a cycle, file order decides where it is cut); each component's inputs are set
//!   just before it steps, from the outputs its upstream components already advanced.
//! - Initialisation: parameters are set in the instantiated state, then in initialisation
//!   mode the connected outputs are propagated to inputs repeatedly until no input changes
//!   (at most [`MAX_INIT_PASSES`] passes); an unresolved loop is an error naming the
//!   connections that still change.
//! - Early end: a component whose fmi2DoStep returns fmi2Discard and whose fmi2Terminated
//!   status is true ends the run at the last complete communication point ([`EarlyEnd`]);
//!   a discard without termination is an error (a fixed step cannot be retried smaller).

use crate::error::{Error, Result};
use crate::fmu::Fmu;
use crate::instance::{Instance, StepEnd};
use crate::model_description::{VarType, Variable};
use crate::ssp::SystemSpec;
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

/// Passes of output-to-input propagation allowed during initialisation.
pub const MAX_INIT_PASSES: usize = 50;

/// The stepping scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Algorithm {
    /// All components step from the same exchanged values.
    Jacobi,
    /// Components step in dependency order with the freshest values.
    GaussSeidel,
}

/// A typed value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Real.
    Real(f64),
    /// Integer.
    Integer(i32),
    /// Boolean.
    Boolean(bool),
    /// String.
    String(String),
}

impl Value {
    /// Parses `text` as a value of type `ty`; the error names `what`.
    pub fn parse(ty: VarType, text: &str, what: &str) -> Result<Value> {
        let bad = || Error::System(format!("{what}: {text:?} is not a valid {}", ty.name()));
        Ok(match ty {
            VarType::Real => Value::Real(text.trim().parse().map_err(|_| bad())?),
            VarType::Integer => Value::Integer(text.trim().parse().map_err(|_| bad())?),
            VarType::Boolean => match text.trim() {
                "true" | "1" => Value::Boolean(true),
                "false" | "0" => Value::Boolean(false),
                _ => return Err(bad()),
            },
            VarType::String => Value::String(text.to_string()),
        })
    }

    /// As a number for recording (booleans 0/1; strings NaN).
    pub fn as_f64(&self) -> f64 {
        match self {
            Value::Real(x) => *x,
            Value::Integer(x) => *x as f64,
            Value::Boolean(b) => *b as u8 as f64,
            Value::String(_) => f64::NAN,
        }
    }
}

/// A component of a running system.
#[derive(Debug)]
pub struct Component {
    /// Name in the system.
    pub name: String,
    /// The instance.
    pub instance: Instance,
}

/// A resolved connection.
#[derive(Debug, Clone)]
struct Link {
    from: usize,
    from_var: Variable,
    to: usize,
    to_var: Variable,
}

/// A (component, variable) reference to record.
#[derive(Debug, Clone)]
pub struct Probe {
    /// Component index.
    pub component: usize,
    /// The variable.
    pub variable: Variable,
    /// Column header `component.variable`.
    pub header: String,
}

/// How to read a list of probes ([`Simulation::sample_plan`]), computed once per run.
#[derive(Debug, Clone)]
pub struct SamplePlan {
    width: usize,
    /// One fmi2GetReal per component with Real probes.
    reals: Vec<RealRead>,
    /// (column, component, variable) of the others.
    others: Vec<(usize, usize, Variable)>,
}

/// The Real probes of one component: read in one call.
#[derive(Debug, Clone)]
struct RealRead {
    component: usize,
    vrs: Vec<u32>,
    /// The row columns of `vrs`, in order.
    columns: Vec<usize>,
    /// `Some(first)` when the columns are first, first + 1, …: read straight into the row.
    contiguous_from: Option<usize>,
}

/// Records probes into a result CSV while a run goes (what a command-line run writes): one
/// sampling plan, one row buffer, a streaming [`crate::output::CsvWriter`].
pub struct CsvRecorder {
    plan: SamplePlan,
    row: Vec<f64>,
    csv: crate::output::CsvWriter,
}

impl CsvRecorder {
    /// Starts the CSV at `path` with the probes' headers.
    pub fn create(sim: &Simulation, probes: &[Probe], path: &std::path::Path) -> Result<Self> {
        let headers: Vec<String> = probes.iter().map(|p| p.header.clone()).collect();
        Ok(CsvRecorder {
            plan: sim.sample_plan(probes),
            row: Vec::with_capacity(probes.len()),
            csv: crate::output::CsvWriter::create(path, &headers)?,
        })
    }

    /// Appends the probes' values at time `t`.
    pub fn record(&mut self, t: f64, sim: &mut Simulation) -> Result<()> {
        self.row.clear();
        sim.sample_with(&self.plan, &mut self.row)?;
        self.csv.row(t, &self.row)
    }

    /// Completes the file (renamed into place).
    pub fn finish(self) -> Result<()> {
        self.csv.finish()
    }
}

/// A system ready to run: instances, connections, parameter settings.
#[derive(Debug)]
pub struct Simulation {
    /// Components in system order.
    pub components: Vec<Component>,
    links: Vec<Link>,
    parameters: Vec<(usize, Variable, Value)>,
    order: Vec<usize>,
    /// Real links grouped by (source, destination): one get and one set per group.
    real_groups: Vec<RealGroup>,
    /// Links of other types, transferred one by one.
    other_links: Vec<Link>,
}

/// Real connections from one component to another, transferred in one call each way.
#[derive(Debug, Clone)]
struct RealGroup {
    from: usize,
    to: usize,
    from_vrs: Vec<u32>,
    to_vrs: Vec<u32>,
    buffer: Vec<f64>,
}

fn group_links(links: &[Link]) -> (Vec<RealGroup>, Vec<Link>) {
    let mut groups: Vec<RealGroup> = Vec::new();
    let mut others = Vec::new();
    for l in links {
        if l.from_var.var_type != VarType::Real {
            others.push(l.clone());
            continue;
        }
        let g = match groups
            .iter_mut()
            .position(|g| g.from == l.from && g.to == l.to)
        {
            Some(i) => &mut groups[i],
            None => {
                groups.push(RealGroup {
                    from: l.from,
                    to: l.to,
                    from_vrs: vec![],
                    to_vrs: vec![],
                    buffer: vec![],
                });
                groups.last_mut().expect("just pushed")
            }
        };
        g.from_vrs.push(l.from_var.vr);
        g.to_vrs.push(l.to_var.vr);
        g.buffer.push(0.0);
    }
    (groups, others)
}

/// Cache of opened FMUs: one import per file, many instances.
#[derive(Debug, Default)]
pub struct FmuCache {
    fmus: HashMap<PathBuf, Arc<Fmu>>,
}

impl FmuCache {
    /// Opens every FMU of `spec` (so that instances can later be made from `&self`).
    pub fn preload(&mut self, spec: &SystemSpec) -> Result<()> {
        for c in &spec.components {
            self.get(&c.source)?;
        }
        Ok(())
    }

    /// An FMU opened before (see [`FmuCache::preload`]).
    pub fn loaded(&self, path: &std::path::Path) -> Result<Arc<Fmu>> {
        self.fmus
            .get(path)
            .cloned()
            .ok_or_else(|| Error::System(format!("{}: FMU was not loaded", path.display())))
    }

    /// The FMU at `path`, opened once.
    pub fn get(&mut self, path: &std::path::Path) -> Result<Arc<Fmu>> {
        if let Some(f) = self.fmus.get(path) {
            return Ok(f.clone());
        }
        let f = Fmu::open(path)?;
        self.fmus.insert(path.to_path_buf(), f.clone());
        Ok(f)
    }
}

/// Every parameter value of `component` as text, in the order they apply (later ones
/// win): the model description's start values, the system's parameter bindings, then the
/// `component.variable=value` overrides for it. This is what the component's instance
/// receives in a co-simulation, for code that calls a model's library directly.
pub fn component_settings(
    spec: &SystemSpec,
    cache: &FmuCache,
    component: &str,
    overrides: &[(String, String, String)],
) -> Result<Vec<(String, String)>> {
    let c = spec.component(component)?;
    let fmu = cache.loaded(&c.source)?;
    let mut out: Vec<(String, String)> = fmu
        .md
        .variables
        .iter()
        .filter_map(|v| Some((v.name.clone(), v.start.clone()?)))
        .collect();
    out.extend(
        c.parameters
            .iter()
            .map(|p| (p.name.clone(), p.value.clone())),
    );
    out.extend(
        overrides
            .iter()
            .filter(|(cc, _, _)| cc == component)
            .map(|(_, n, v)| (n.clone(), v.clone())),
    );
    Ok(out)
}

fn connectable(from: &Variable, to: &Variable) -> std::result::Result<(), String> {
    if !matches!(
        from.causality.as_str(),
        "output" | "parameter" | "calculatedParameter"
    ) {
        return Err(format!(
            "{} has causality {} and cannot drive a connection",
            from.name, from.causality
        ));
    }
    if to.causality != "input" {
        return Err(format!(
            "{} has causality {} and cannot receive a connection (inputs only)",
            to.name, to.causality
        ));
    }
    if from.var_type != to.var_type {
        return Err(format!(
            "types differ: {} is {}, {} is {}",
            from.name,
            from.var_type.name(),
            to.name,
            to.var_type.name()
        ));
    }
    Ok(())
}

impl Simulation {
    /// Instantiates every component of `spec` and resolves connections and parameters
    /// (`overrides` are `component.variable=value` settings applied after the SSP's).
    pub fn new(
        spec: &SystemSpec,
        cache: &mut FmuCache,
        overrides: &[(String, String, String)],
    ) -> Result<Simulation> {
        cache.preload(spec)?;
        Simulation::from_loaded(spec, cache, overrides)
    }

    /// As [`Simulation::new`] with every FMU already loaded: callable from many threads on
    /// one shared cache (one import, many instances).
    pub fn from_loaded(
        spec: &SystemSpec,
        cache: &FmuCache,
        overrides: &[(String, String, String)],
    ) -> Result<Simulation> {
        let mut components = Vec::new();
        for c in &spec.components {
            let fmu = cache.loaded(&c.source)?;
            components.push(Component {
                name: c.name.clone(),
                instance: crate::instance::Instance::new(&fmu, &c.name)?,
            });
        }
        let index = |name: &str| components.iter().position(|c| c.name == name);
        let var = |ci: usize, name: &str| -> Result<Variable> {
            let c = &components[ci];
            c.instance.fmu().md.variable(name).cloned().ok_or_else(|| {
                Error::System(format!("component {}: no variable named {name:?}", c.name))
            })
        };
        let mut links = Vec::new();
        for c in &spec.connections {
            let from = index(&c.from.0).ok_or_else(|| {
                Error::System(format!("connection names unknown component {:?}", c.from.0))
            })?;
            let to = index(&c.to.0).ok_or_else(|| {
                Error::System(format!("connection names unknown component {:?}", c.to.0))
            })?;
            let (fv, tv) = (var(from, &c.from.1)?, var(to, &c.to.1)?);
            connectable(&fv, &tv).map_err(|e| {
                Error::System(format!(
                    "connection {}.{} -> {}.{}: {e}",
                    c.from.0, c.from.1, c.to.0, c.to.1
                ))
            })?;
            if links.iter().any(|l: &Link| {
                l.to == to && l.to_var.vr == tv.vr && l.to_var.var_type == tv.var_type
            }) {
                return Err(Error::System(format!(
                    "connection {}.{} -> {}.{}: the input already has a connection",
                    c.from.0, c.from.1, c.to.0, c.to.1
                )));
            }
            links.push(Link {
                from,
                from_var: fv,
                to,
                to_var: tv,
            });
        }
        let mut parameters = Vec::new();
        let mut add = |ci: usize, name: &str, text: &str| -> Result<()> {
            let v = var(ci, name)?;
            let what = format!("{}.{}", components[ci].name, name);
            let settable = matches!(v.causality.as_str(), "parameter" | "input")
                || (v.causality == "local" && v.variability != "constant" && v.start.is_some());
            if !settable || v.variability == "constant" {
                return Err(Error::System(format!(
                    "{what} is not settable (causality {}, variability {})",
                    v.causality, v.variability
                )));
            }
            parameters.push((ci, v.clone(), Value::parse(v.var_type, text, &what)?));
            Ok(())
        };
        for (ci, c) in spec.components.iter().enumerate() {
            for p in &c.parameters {
                add(ci, &p.name, &p.value)?;
            }
        }
        for (comp, name, value) in overrides {
            let ci = index(comp).ok_or_else(|| {
                Error::System(format!("--param {comp}.{name}: unknown component {comp:?}"))
            })?;
            add(ci, name, value)?;
        }
        let order = dependency_order(components.len(), &links);
        let (real_groups, other_links) = group_links(&links);
        Ok(Simulation {
            components,
            links,
            parameters,
            order,
            real_groups,
            other_links,
        })
    }

    /// Every output of every component, as probes.
    pub fn all_outputs(&self) -> Vec<Probe> {
        let mut out = Vec::new();
        for (ci, c) in self.components.iter().enumerate() {
            for v in c.instance.fmu().md.outputs() {
                out.push(Probe {
                    component: ci,
                    variable: v.clone(),
                    header: format!("{}.{}", c.name, v.name),
                });
            }
        }
        out
    }

    /// Probes for `component.variable` names; the error names an unknown one.
    pub fn probes(&self, names: &[String]) -> Result<Vec<Probe>> {
        names
            .iter()
            .map(|n| {
                let (comp, var) = n.split_once('.').ok_or_else(|| {
                    Error::System(format!("--output {n:?}: expected component.variable"))
                })?;
                let ci = self
                    .components
                    .iter()
                    .position(|c| c.name == comp)
                    .ok_or_else(|| {
                        Error::System(format!("--output {n}: unknown component {comp:?}"))
                    })?;
                let v = self.components[ci]
                    .instance
                    .fmu()
                    .md
                    .variable(var)
                    .cloned()
                    .ok_or_else(|| {
                        Error::System(format!(
                            "--output {n}: component {comp} has no variable {var:?}"
                        ))
                    })?;
                Ok(Probe {
                    component: ci,
                    variable: v,
                    header: n.clone(),
                })
            })
            .collect()
    }

    /// Reads one value.
    pub fn get(&mut self, ci: usize, v: &Variable) -> Result<Value> {
        let inst = &mut self.components[ci].instance;
        Ok(match v.var_type {
            VarType::Real => {
                let mut x = [0.0];
                inst.get_real(&[v.vr], &mut x)?;
                Value::Real(x[0])
            }
            VarType::Integer => {
                let mut x = [0];
                inst.get_integer(&[v.vr], &mut x)?;
                Value::Integer(x[0])
            }
            VarType::Boolean => {
                let mut x = [false];
                inst.get_boolean(&[v.vr], &mut x)?;
                Value::Boolean(x[0])
            }
            VarType::String => Value::String(inst.get_string(&[v.vr])?.remove(0)),
        })
    }

    /// Writes one value.
    pub fn set(&mut self, ci: usize, v: &Variable, value: &Value) -> Result<()> {
        let inst = &mut self.components[ci].instance;
        match value {
            Value::Real(x) => inst.set_real(&[v.vr], &[*x]),
            Value::Integer(x) => inst.set_integer(&[v.vr], &[*x]),
            Value::Boolean(x) => inst.set_boolean(&[v.vr], &[*x]),
            Value::String(x) => inst.set_string(&[v.vr], std::slice::from_ref(x)),
        }
    }

    /// The sampling plan of the variables `names` (`component.variable`).
    pub fn plan_for(&self, names: &[String]) -> Result<SamplePlan> {
        Ok(self.sample_plan(&self.probes(names)?))
    }

    /// The calls that read `probes`: one fmi2GetReal per component, other types one by one.
    pub fn sample_plan(&self, probes: &[Probe]) -> SamplePlan {
        let mut reals = Vec::new();
        for ci in 0..self.components.len() {
            let (vrs, columns): (Vec<u32>, Vec<usize>) = probes
                .iter()
                .enumerate()
                .filter(|(_, p)| p.component == ci && p.variable.var_type == VarType::Real)
                .map(|(k, p)| (p.variable.vr, k))
                .unzip();
            if let Some(&first) = columns.first() {
                let contiguous = columns.iter().enumerate().all(|(i, &c)| c == first + i);
                reals.push(RealRead {
                    component: ci,
                    vrs,
                    columns,
                    contiguous_from: contiguous.then_some(first),
                });
            }
        }
        let others = probes
            .iter()
            .enumerate()
            .filter(|(_, p)| p.variable.var_type != VarType::Real)
            .map(|(k, p)| (k, p.component, p.variable.clone()))
            .collect();
        SamplePlan {
            width: probes.len(),
            reals,
            others,
        }
    }

    /// Appends the planned probes' current values to `row`.
    pub fn sample_with(&mut self, plan: &SamplePlan, row: &mut Vec<f64>) -> Result<()> {
        let start = row.len();
        row.resize(start + plan.width, f64::NAN);
        for read in &plan.reals {
            let values = &mut row[start..];
            let instance = &mut self.components[read.component].instance;
            match read.contiguous_from {
                Some(first) => {
                    instance.get_real(&read.vrs, &mut values[first..first + read.vrs.len()])?
                }
                None => {
                    let mut buf = vec![0.0; read.vrs.len()];
                    instance.get_real(&read.vrs, &mut buf)?;
                    for (&c, v) in read.columns.iter().zip(buf) {
                        values[c] = v;
                    }
                }
            }
        }
        for (k, ci, v) in &plan.others {
            row[start + k] = self.get(*ci, v)?.as_f64();
        }
        Ok(())
    }

    /// The initialisation exchange: every connected value propagated (every source read
    /// before any input is set, so a direct feed-through cannot leak into the same pass);
    /// with `count_changes`, returns how many inputs changed.
    fn exchange(&mut self, count_changes: bool) -> Result<usize> {
        let links = self.links.clone();
        let mut values = Vec::with_capacity(links.len());
        for l in &links {
            values.push(self.get(l.from, &l.from_var)?);
        }
        let mut changed = 0;
        if count_changes {
            for (l, v) in links.iter().zip(&values) {
                if self.get(l.to, &l.to_var)? != *v {
                    changed += 1;
                }
            }
        }
        for (l, v) in links.iter().zip(&values) {
            self.set(l.to, &l.to_var, v)?;
        }
        Ok(changed)
    }

    /// The stepping exchange into `targets` (all when None): batched Real transfers, every
    /// source read before any input is set.
    fn transfer(&mut self, targets: Option<usize>) -> Result<()> {
        let comps = &mut self.components;
        for g in self
            .real_groups
            .iter_mut()
            .filter(|g| targets.is_none_or(|t| t == g.to))
        {
            comps[g.from]
                .instance
                .get_real(&g.from_vrs, &mut g.buffer)?;
        }
        // links of other types are rare: nothing is allocated per step without them
        let mut others = Vec::new();
        if !self.other_links.is_empty() {
            for l in self
                .other_links
                .iter()
                .filter(|l| targets.is_none_or(|t| t == l.to))
            {
                others.push((l.clone(), Value::Real(0.0)));
            }
            for (l, v) in &mut others {
                *v = self.get(l.from, &l.from_var)?;
            }
        }
        let comps = &mut self.components;
        for g in self
            .real_groups
            .iter()
            .filter(|g| targets.is_none_or(|t| t == g.to))
        {
            comps[g.to].instance.set_real(&g.to_vrs, &g.buffer)?;
        }
        for (l, v) in &others {
            self.set(l.to, &l.to_var, v)?;
        }
        Ok(())
    }

    /// Sets up, applies parameters, initialises with propagation until inputs settle.
    pub fn initialize(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        for c in &mut self.components {
            c.instance.setup_experiment(start, stop)?;
        }
        let params = self.parameters.clone();
        for (ci, v, value) in &params {
            self.set(*ci, v, value)?;
        }
        for c in &mut self.components {
            c.instance.enter_initialization_mode()?;
        }
        let mut settled = self.links.is_empty();
        for _ in 0..MAX_INIT_PASSES {
            if settled {
                break;
            }
            settled = self.exchange(true)? == 0;
        }
        if !settled {
            let mut still = Vec::new();
            for l in self.links.clone() {
                let v = self.get(l.from, &l.from_var)?;
                if self.get(l.to, &l.to_var)? != v {
                    still.push(format!(
                        "{}.{} -> {}.{}",
                        self.components[l.from].name,
                        l.from_var.name,
                        self.components[l.to].name,
                        l.to_var.name
                    ));
                }
            }
            return Err(Error::System(format!(
                "initialisation: an algebraic loop did not settle in {MAX_INIT_PASSES} passes (still changing: {})",
                still.join(", ")
            )));
        }
        for c in &mut self.components {
            c.instance.exit_initialization_mode()?;
        }
        Ok(())
    }

    /// One communication step from `t` by `h`; `Some` when a component asked to terminate
    /// during it (the step is then incomplete and the components after it did not step).
    pub fn step(&mut self, t: f64, h: f64, algorithm: Algorithm) -> Result<Option<EarlyEnd>> {
        for k in 0..self.components.len() {
            let ci = match algorithm {
                Algorithm::Jacobi => {
                    if k == 0 {
                        self.transfer(None)?;
                    }
                    k
                }
                Algorithm::GaussSeidel => {
                    let ci = self.order[k];
                    self.transfer(Some(ci))?;
                    ci
                }
            };
            let c = &mut self.components[ci];
            if let StepEnd::Terminated {
                last_successful_time,
            } = c.instance.do_step(t, h)?
            {
                return Ok(Some(EarlyEnd {
                    component: c.name.clone(),
                    time: t,
                    last_successful_time,
                }));
            }
        }
        Ok(None)
    }

    /// Saves every component's FMU state.
    pub fn save_states(&mut self) -> Result<Vec<crate::instance::SavedState>> {
        self.components
            .iter_mut()
            .map(|c| c.instance.get_state())
            .collect()
    }

    /// Restores states saved by [`Simulation::save_states`] at `time`.
    pub fn restore_states(
        &mut self,
        states: &[crate::instance::SavedState],
        time: f64,
    ) -> Result<()> {
        for (c, s) in self.components.iter_mut().zip(states) {
            c.instance.set_state(s, time)?;
        }
        Ok(())
    }

    /// Frees saved states.
    pub fn free_states(&mut self, states: Vec<crate::instance::SavedState>) -> Result<()> {
        for (c, s) in self.components.iter_mut().zip(states) {
            c.instance.free_state(s)?;
        }
        Ok(())
    }

    /// Sets `component.variable` to `text` now (e.g. a tunable parameter between steps).
    pub fn set_now(&mut self, component: &str, variable: &str, text: &str) -> Result<()> {
        let ci = self
            .components
            .iter()
            .position(|c| c.name == component)
            .ok_or_else(|| Error::System(format!("unknown component {component:?}")))?;
        let v = self.components[ci]
            .instance
            .fmu()
            .md
            .variable(variable)
            .cloned()
            .ok_or_else(|| {
                Error::System(format!(
                    "component {component}: no variable named {variable:?}"
                ))
            })?;
        let value = Value::parse(v.var_type, text, &format!("{component}.{variable}"))?;
        self.set(ci, &v, &value)
    }

    /// The warnings the components logged so far (status fmi2Warning), as
    /// `component: message`, in order per component.
    pub fn warnings(&self) -> Vec<String> {
        self.components
            .iter()
            .flat_map(|c| {
                c.instance
                    .messages()
                    .into_iter()
                    .filter(|(status, _, _)| *status == fmi_sys::fmi2::fmi2Status_fmi2Warning)
                    .map(move |(_, _, m)| format!("{}: {m}", c.name))
            })
            .collect()
    }

    /// fmi2Terminate on every component.
    pub fn terminate(&mut self) -> Result<()> {
        for c in &mut self.components {
            c.instance.terminate()?;
        }
        Ok(())
    }
}

/// A topological order of the components along connections (file order breaks cycles).
fn dependency_order(n: usize, links: &[Link]) -> Vec<usize> {
    let mut indegree = vec![0usize; n];
    for l in links.iter().filter(|l| l.from != l.to) {
        indegree[l.to] += 1;
    }
    let mut done = vec![false; n];
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        // the first ready component, or (in a cycle) the first one not yet placed
        let next = (0..n)
            .find(|&i| !done[i] && indegree[i] == 0)
            .or_else(|| (0..n).find(|&i| !done[i]))
            .expect("n > placed");
        done[next] = true;
        order.push(next);
        for l in links.iter().filter(|l| l.from == next && l.to != next) {
            indegree[l.to] = indegree[l.to].saturating_sub(1);
        }
    }
    order
}

/// A run that a component ended before its stop time (fmi2Discard with fmi2Terminated).
#[derive(Debug, Clone, PartialEq)]
pub struct EarlyEnd {
    /// The component that asked to terminate.
    pub component: String,
    /// The last complete communication point (s): the results end there.
    pub time: f64,
    /// The component's fmi2LastSuccessfulTime, if it reported one.
    pub last_successful_time: Option<f64>,
}

impl EarlyEnd {
    /// The note for the user: who ended the run, when, and what was kept.
    pub fn note(&self) -> String {
        let last = self
            .last_successful_time
            .map(|t| format!(", its last successful time {t} s"))
            .unwrap_or_default();
        format!(
            "{} asked to terminate in the step from t = {} s (fmi2DoStep returned fmi2Discard, fmi2Terminated is true{last}): the run ends there; results up to t = {} s, the last complete communication point",
            self.component, self.time, self.time
        )
    }

    /// The early end as an error, for a caller that needs the whole run (`what`).
    pub fn into_error(self, what: &str) -> Error {
        Error::System(format!(
            "{} asked to terminate at t = {} s (fmi2Discard with fmi2Terminated): {what} needs the whole run",
            self.component, self.time
        ))
    }
}

/// Options of one run.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Start time (s).
    pub start: f64,
    /// Stop time (s).
    pub stop: f64,
    /// Communication step (s).
    pub step: f64,
    /// Stepping scheme.
    pub algorithm: Algorithm,
}

/// Parses a `component.variable=value` setting (`--param`); the error quotes it.
///
/// ```
/// let (component, variable, value) = cosim::master::parse_setting("spring.k[2]=1.5e7").unwrap();
/// assert_eq!((component.as_str(), variable.as_str(), value.as_str()), ("spring", "k[2]", "1.5e7"));
/// assert!(cosim::master::parse_setting("no-component=1").is_err());
/// ```
pub fn parse_setting(s: &str) -> Result<(String, String, String)> {
    let bad = || Error::System(format!("--param {s:?}: expected component.variable=value"));
    let (lhs, value) = s.split_once('=').ok_or_else(bad)?;
    let (comp, var) = lhs.split_once('.').ok_or_else(bad)?;
    Ok((comp.into(), var.into(), value.into()))
}

/// Checks step and times; the error names the offending option.
pub fn check_times(start: f64, stop: f64, step: f64) -> Result<()> {
    if !(step > 0.0) || !step.is_finite() {
        return Err(Error::System(format!(
            "--step {step}: the communication step must be positive"
        )));
    }
    if !(stop > start) || !stop.is_finite() {
        return Err(Error::System(format!(
            "--stop-time {stop}: the stop time must be after the start time {start}"
        )));
    }
    Ok(())
}

/// Number of communication steps of a run (the last one ends at `stop` to 1e-9 of a step).
///
/// ```
/// use cosim::master::{step_count, Algorithm, RunOptions};
/// let run = RunOptions { start: 0.0, stop: 300.0, step: 0.01, algorithm: Algorithm::Jacobi };
/// assert_eq!(step_count(&run), 30_000);
/// // a stop time between grid points: the last step is shorter
/// assert_eq!(step_count(&RunOptions { stop: 1.005, ..run }), 101);
/// ```
pub fn step_count(opts: &RunOptions) -> usize {
    ((opts.stop - opts.start) / opts.step - 1e-9)
        .ceil()
        .max(1.0) as usize
}

/// Runs the simulation, calling `record(time, sim)` after initialisation and after every
/// complete step and `progress(k, n)` after step k of n; `Some` when a component ended the
/// run early (every component is terminated either way).
pub fn run(
    sim: &mut Simulation,
    opts: &RunOptions,
    mut record: impl FnMut(f64, &mut Simulation) -> Result<()>,
    progress: impl FnMut(usize, usize),
) -> Result<Option<EarlyEnd>> {
    check_times(opts.start, opts.stop, opts.step)?;
    sim.initialize(opts.start, Some(opts.stop))?;
    record(opts.start, sim)?;
    let end = advance(sim, opts, 0..step_count(opts), record, progress)?;
    sim.terminate()?;
    Ok(end)
}

/// Performs the communication steps `steps` (indices on the grid t_k = start + k·step,
/// computed from k, never by adding steps; the last step of the run ends exactly at the
/// stop time), recording at t_{k+1} after each; stops before recording a step in which a
/// component asked to terminate, and returns that. The step passed to the FMUs is the
/// constant `step` (the last one `stop − t`), as libcosim passes it.
pub fn advance(
    sim: &mut Simulation,
    opts: &RunOptions,
    steps: std::ops::Range<usize>,
    mut record: impl FnMut(f64, &mut Simulation) -> Result<()>,
    mut progress: impl FnMut(usize, usize),
) -> Result<Option<EarlyEnd>> {
    let n = step_count(opts);
    // t_k = t₀ + k·h on the grid, never a sum of steps; the last point is the stop time
    let time = |k: usize| {
        if k == n {
            opts.stop
        } else {
            opts.start + k as f64 * opts.step
        }
    };
    for k in steps {
        let t = time(k);
        let h = if k + 1 == n { opts.stop - t } else { opts.step };
        if let Some(end) = sim.step(t, h, opts.algorithm)? {
            return Ok(Some(end));
        }
        record(time(k + 1), sim)?;
        progress(k + 1, n);
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn link(from: usize, to: usize) -> Link {
        let v = Variable {
            name: "x".into(),
            vr: 0,
            var_type: VarType::Real,
            causality: "output".into(),
            variability: "continuous".into(),
            start: None,
            unit: None,
            description: String::new(),
        };
        Link {
            from,
            from_var: v.clone(),
            to,
            to_var: v,
        }
    }

    #[test]
    fn order_follows_connections_and_cuts_cycles_in_file_order() {
        assert_eq!(
            dependency_order(3, &[link(2, 1), link(1, 0)]),
            vec![2, 1, 0]
        );
        assert_eq!(dependency_order(2, &[link(0, 1), link(1, 0)]), vec![0, 1]);
        assert_eq!(dependency_order(3, &[]), vec![0, 1, 2]);
    }

    #[test]
    fn step_count_hits_the_stop_time() {
        let o = RunOptions {
            start: 0.0,
            stop: 1.0,
            step: 0.1,
            algorithm: Algorithm::Jacobi,
        };
        assert_eq!(step_count(&o), 10);
        let o = RunOptions { stop: 1.05, ..o };
        assert_eq!(step_count(&o), 11);
    }
}
