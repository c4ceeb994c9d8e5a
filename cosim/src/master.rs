//! The fixed-step co-simulation master: instantiation of a system, initialisation with
//! output-to-input propagation, Jacobi or Gauss–Seidel stepping (what a run records:
//! [`crate::recording`]; the ports it connects: [`crate::port`]).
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
use crate::fmu_cache::FmuCache;
use crate::instance::{Instance, StepEnd};
use crate::port::{alias_member, can_drive, connectable, overlap, port, port_name, settable, Port};
use crate::settings::{check_times, Setting};
use crate::ssp::SystemSpec;
use crate::values::Values;
use fmi_description::{Dimension, VarType, Variable};
use std::collections::HashMap;

/// The status Warning (fmi2Warning and fmi3Warning are both 1).
const WARNING: u32 = 1;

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

/// A component of a running system.
#[derive(Debug)]
pub struct Component {
    /// Name in the system.
    pub name: String,
    /// The instance.
    pub instance: Instance,
    /// The settings of its structural parameters (value reference, value).
    structural: Vec<(u32, u64)>,
}

impl Component {
    /// The port `name` of this component; the error names both.
    pub fn port(&self, name: &str) -> Result<Port> {
        let s = &self.structural;
        port(&self.instance.fmu().md, name, |vr| {
            s.iter().find(|(r, _)| *r == vr).map(|(_, n)| *n)
        })
        .map_err(|e| Error::Variable(format!("component {}: {e}", self.name)))
    }
}

/// A resolved connection.
#[derive(Debug, Clone)]
struct Link {
    from: usize,
    from_port: Port,
    to: usize,
    to_port: Port,
}

/// A system ready to run: instances, connections, parameter settings.
#[derive(Debug)]
pub struct Simulation {
    /// Components in system order.
    pub components: Vec<Component>,
    links: Vec<Link>,
    /// Whole-variable settings: structural parameters (set in configuration mode) first.
    parameters: Vec<(usize, Variable, Values)>,
    order: Vec<usize>,
    /// Float64 links of whole variables grouped by (source, destination): one get and one
    /// set per group.
    real_groups: Vec<RealGroup>,
    /// The other links (other types, single elements), transferred one by one.
    other_links: Vec<Link>,
    /// The last values set on arrays whose elements are set one by one, by (component,
    /// value reference): the other elements are set again as they were.
    array_inputs: HashMap<(usize, u32), Values>,
}

/// Float64 connections of whole variables from one component to another, transferred in
/// one call each way (the values of both sides line up: the shapes are equal).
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
        let whole = l.from_port.element.is_none() && l.to_port.element.is_none();
        if l.from_port.variable.var_type != VarType::Float64 || !whole {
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
        g.from_vrs.push(l.from_port.variable.vr);
        g.to_vrs.push(l.to_port.variable.vr);
        g.buffer
            .extend(std::iter::repeat_n(0.0, l.from_port.count()));
    }
    (groups, others)
}

impl Simulation {
    /// Instantiates every component of `spec` and resolves connections and parameters
    /// (`overrides` are `component.variable=value` settings applied after the SSP's).
    pub fn new(
        spec: &SystemSpec,
        cache: &mut FmuCache,
        overrides: &[Setting],
    ) -> Result<Simulation> {
        cache.preload(spec)?;
        Simulation::from_loaded(spec, cache, overrides)
    }

    /// As [`Simulation::new`] with every FMU already loaded: callable from many threads on
    /// one shared cache (one import, many instances).
    pub fn from_loaded(
        spec: &SystemSpec,
        cache: &FmuCache,
        overrides: &[Setting],
    ) -> Result<Simulation> {
        // every setting, (component, variable, value), in the order it applies
        let mut settings: Vec<(usize, &str, &str)> = Vec::new();
        for (ci, c) in spec.components.iter().enumerate() {
            settings.extend(
                c.parameters
                    .iter()
                    .map(|p| (ci, p.name.as_str(), p.value.as_str())),
            );
        }
        for s in overrides {
            let (comp, name) = (&s.component, &s.variable);
            let ci = spec
                .components
                .iter()
                .position(|c| &c.name == comp)
                .ok_or_else(|| {
                    Error::Setting(format!("--param {comp}.{name}: unknown component {comp:?}"))
                })?;
            settings.push((ci, name, &s.value));
        }
        let mut components = Vec::new();
        for (ci, c) in spec.components.iter().enumerate() {
            let fmu = cache.loaded(&c.source)?;
            // the settings of the structural parameters that size arrays (their values are
            // sizes; the other settings are parsed by their own type below)
            let sizes: Vec<u32> = fmu
                .md
                .variables
                .iter()
                .flat_map(|v| &v.dimensions)
                .filter_map(|d| match d {
                    Dimension::Variable(vr) => Some(*vr),
                    Dimension::Fixed(_) => None,
                })
                .collect();
            let mut structural = Vec::new();
            for &(_, name, text) in settings.iter().filter(|s| s.0 == ci) {
                if let Some(v) = fmu.md.variable(name).filter(|v| {
                    v.causality == "structuralParameter" && !v.is_array() && sizes.contains(&v.vr)
                }) {
                    let n = text.trim().parse::<u64>().map_err(|_| {
                        Error::Setting(format!(
                            "{}.{name}: {text:?} is not a valid size (a structural parameter, a whole number)",
                            c.name
                        ))
                    })?;
                    structural.retain(|(vr, _)| *vr != v.vr);
                    structural.push((v.vr, n));
                }
            }
            components.push(Component {
                name: c.name.clone(),
                instance: crate::instance::Instance::new(&fmu, &c.name)?,
                structural,
            });
        }
        let index = |name: &str| components.iter().position(|c| c.name == name);
        let mut links: Vec<Link> = Vec::new();
        for c in &spec.connections {
            let what = format!(
                "connection {}.{} -> {}.{}",
                c.from.0, c.from.1, c.to.0, c.to.1
            );
            let from = index(&c.from.0).ok_or_else(|| {
                Error::Connection(format!("connection names unknown component {:?}", c.from.0))
            })?;
            let to = index(&c.to.0).ok_or_else(|| {
                Error::Connection(format!("connection names unknown component {:?}", c.to.0))
            })?;
            let in_what = |e: Error| Error::Connection(format!("{what}: {e}"));
            // an FMI 2.0 alias name stands for its set: the member that can drive or receive
            let fp = components[from].port(&c.from.1).map_err(in_what)?;
            let fp = alias_member(&components[from].instance.fmu().md, fp, can_drive);
            let tp = components[to].port(&c.to.1).map_err(in_what)?;
            let tp = alias_member(&components[to].instance.fmu().md, tp, |v| {
                v.causality == "input"
            });
            connectable(&fp, &tp).map_err(|e| Error::Connection(format!("{what}: {e}")))?;
            if links.iter().any(|l| l.to == to && overlap(&l.to_port, &tp)) {
                return Err(Error::Connection(format!(
                    "{what}: the input already has a connection"
                )));
            }
            links.push(Link {
                from,
                from_port: fp,
                to,
                to_port: tp,
            });
        }
        let parameters = Self::parameter_values(&components, &settings)?;
        let order = dependency_order(components.len(), &links);
        let (real_groups, other_links) = group_links(&links);
        Ok(Simulation {
            components,
            links,
            parameters,
            order,
            real_groups,
            other_links,
            array_inputs: HashMap::new(),
        })
    }

    /// The settings as whole-variable values, structural parameters first: an element's
    /// setting changes that element of the array's start values (or of an earlier setting).
    fn parameter_values(
        components: &[Component],
        settings: &[(usize, &str, &str)],
    ) -> Result<Vec<(usize, Variable, Values)>> {
        let mut out: Vec<(usize, Variable, Values)> = Vec::new();
        for &(ci, name, text) in settings {
            let c = &components[ci];
            // an FMI 2.0 alias name sets its set's settable member
            let md = &c.instance.fmu().md;
            let named = c.port(name)?;
            // an FMI 3.0 alias (or an element of one) names its variable
            let by_alias = named.variable.aliases.iter().any(|a| {
                name.strip_prefix(a.name.as_str())
                    .is_some_and(|rest| rest.is_empty() || rest.starts_with('['))
            });
            let p = alias_member(md, named, settable);
            let v = &p.variable;
            // an alias is named with the variable it is one of
            let of = if by_alias {
                Some(v.name.as_str())
            } else {
                md.alias_of(v).map(|w| w.name.as_str())
            };
            let what = match of {
                Some(of) => format!("{}.{name} (an alias of {of})", c.name),
                None => format!("{}.{name}", c.name),
            };
            if !settable(v) {
                return Err(Error::Setting(format!(
                    "{what} is not settable (causality {}, variability {})",
                    v.causality, v.variability
                )));
            }
            let value = Values::parse_for(v, text, p.width(), &what)?;
            let slot = out
                .iter()
                .position(|(cj, w, _)| *cj == ci && w.vr == v.vr && w.var_type == v.var_type);
            match p.element {
                None => {
                    if let Some(i) = slot {
                        out.remove(i);
                    }
                    out.push((ci, v.clone(), value));
                }
                Some(e) => {
                    let mut whole = match slot {
                        Some(i) => out.remove(i).2,
                        None => {
                            let start = v.start.as_deref().ok_or_else(|| {
                                Error::Setting(format!(
                                    "{what}: {} has no start values{} to keep in the elements not set; set the whole array",
                                    v.name,
                                    if matches!(v.var_type, VarType::String | VarType::Binary) {
                                        " this master reads (a String or Binary array's <Start> values are not read)"
                                    } else {
                                        ""
                                    }
                                ))
                            })?;
                            Values::parse(
                                v.var_type,
                                start,
                                p.count(),
                                &format!("{}.{} (its start values)", c.name, v.name),
                            )?
                        }
                    };
                    whole
                        .copy_from(e, &value, 0, 1)
                        .expect("one value of the array's type");
                    out.push((ci, v.clone(), whole));
                }
            }
        }
        out.sort_by_key(|(_, v, _)| v.causality != "structuralParameter");
        Ok(out)
    }

    /// Reads the values of `port` (an element: the whole variable read, the element kept).
    pub fn get(&mut self, ci: usize, port: &Port) -> Result<Values> {
        read_port(&mut self.components, ci, port)
    }

    /// Writes `values` to `port`; an element is written as its whole array, the other
    /// elements as they were last set or read ([`Simulation::cache_array_inputs`]; read from
    /// the FMU when not known, which happens only before stepping).
    pub fn set(&mut self, ci: usize, port: &Port, values: &Values) -> Result<()> {
        write_port(
            &mut self.components,
            &mut self.array_inputs,
            ci,
            port,
            values,
        )
    }

    /// The initialisation exchange: every connected value propagated (every source read
    /// before any input is set, so a direct feed-through cannot leak into the same pass);
    /// with `count_changes`, returns how many inputs changed.
    fn exchange(&mut self, count_changes: bool) -> Result<usize> {
        let links = self.links.clone();
        let mut values = Vec::with_capacity(links.len());
        for l in &links {
            values.push(self.get(l.from, &l.from_port)?);
        }
        let mut changed = 0;
        if count_changes {
            for (l, v) in links.iter().zip(&values) {
                if self.get(l.to, &l.to_port)? != *v {
                    changed += 1;
                }
            }
        }
        for (l, v) in links.iter().zip(&values) {
            self.set(l.to, &l.to_port, v)?;
        }
        Ok(changed)
    }

    /// The stepping exchange into `targets` (all when None): batched Float64 transfers,
    /// every source read before any input is set.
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
        // the other links are rare: nothing is allocated per step without them
        let mut others = Vec::new();
        for (i, l) in self.other_links.iter().enumerate() {
            if targets.is_none_or(|t| t == l.to) {
                others.push((i, read_port(&mut self.components, l.from, &l.from_port)?));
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
        for (i, v) in &others {
            let l = &self.other_links[*i];
            write_port(
                &mut self.components,
                &mut self.array_inputs,
                l.to,
                &l.to_port,
                v,
            )?;
        }
        Ok(())
    }

    /// Sets up, applies structural parameters (in configuration mode, FMI 3.0) and the
    /// other parameters, initialises with propagation until inputs settle.
    pub fn initialize(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        for c in &mut self.components {
            c.instance.setup_experiment(start, stop)?;
        }
        let params = self.parameters.clone();
        for ci in 0..self.components.len() {
            let structural: Vec<_> = params
                .iter()
                .filter(|(cj, v, _)| *cj == ci && v.causality == "structuralParameter")
                .collect();
            if structural.is_empty() {
                continue;
            }
            let inst = &mut self.components[ci].instance;
            inst.enter_configuration_mode()?;
            for (_, v, value) in structural {
                inst.set_values(&[v.vr], value)?;
            }
            inst.exit_configuration_mode()?;
        }
        for (ci, v, value) in params
            .iter()
            .filter(|(_, v, _)| v.causality != "structuralParameter")
        {
            self.components[*ci].instance.set_values(&[v.vr], value)?;
            if v.is_array() {
                self.array_inputs.insert((*ci, v.vr), value.clone());
            }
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
                let v = self.get(l.from, &l.from_port)?;
                if self.get(l.to, &l.to_port)? != v {
                    still.push(format!(
                        "{}.{} -> {}.{}",
                        self.components[l.from].name,
                        port_name(&l.from_port),
                        self.components[l.to].name,
                        port_name(&l.to_port)
                    ));
                }
            }
            return Err(Error::NotSettled {
                passes: MAX_INIT_PASSES,
                still: still.join(", "),
            });
        }
        self.cache_array_inputs()?;
        for c in &mut self.components {
            c.instance.exit_initialization_mode()?;
        }
        Ok(())
    }

    /// Reads every array that can be set while stepping (inputs, tunable parameters) into
    /// [`Simulation::array_inputs`], in initialisation mode: setting one element then writes
    /// the array whole without reading it, as step mode requires (no fmi3Get after an
    /// fmi3Set before the next fmi3DoStep).
    fn cache_array_inputs(&mut self) -> Result<()> {
        for ci in 0..self.components.len() {
            let arrays: Vec<Port> = self.components[ci]
                .instance
                .fmu()
                .md
                .variables
                .iter()
                .filter(|v| {
                    v.is_array()
                        && (v.causality == "input"
                            || (v.causality == "parameter" && v.variability == "tunable"))
                })
                .map(|v| self.components[ci].port(&v.name))
                .collect::<Result<_>>()?;
            for p in arrays {
                let v = &p.variable;
                let values =
                    self.components[ci]
                        .instance
                        .get_values(v.var_type, &[v.vr], p.count())?;
                self.array_inputs.insert((ci, v.vr), values);
            }
        }
        Ok(())
    }

    /// One communication step from `t` by `h`; `Some` when a component asked to terminate
    /// during it: after a complete step (FMI 3.0, fmi3OK) every component completes the
    /// step; after an incomplete one (fmi2Discard, fmi3Discard) the components after it
    /// do not step.
    pub fn step(&mut self, t: f64, h: f64, algorithm: Algorithm) -> Result<Option<EarlyEnd>> {
        let mut end = None;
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
                completed,
                last_successful_time,
            } = c.instance.do_step(t, h)?
            {
                let e = EarlyEnd {
                    component: c.name.clone(),
                    time: if completed { t + h } else { t },
                    completed,
                    last_successful_time,
                };
                if !completed {
                    return Ok(Some(e));
                }
                end.get_or_insert(e);
            }
        }
        Ok(end)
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
        // the arrays set element by element are read again from the restored FMUs, before
        // anything is set on them
        let keys: Vec<(usize, u32)> = self.array_inputs.keys().copied().collect();
        for (ci, vr) in keys {
            let old = &self.array_inputs[&(ci, vr)];
            let (ty, n) = (old.var_type(), old.len());
            let values = self.components[ci].instance.get_values(ty, &[vr], n)?;
            self.array_inputs.insert((ci, vr), values);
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

    /// Sets `component.variable` (or an element `variable[i]`) to `text` now (e.g. a
    /// tunable parameter between steps).
    pub fn set_now(&mut self, component: &str, variable: &str, text: &str) -> Result<()> {
        let ci = self
            .components
            .iter()
            .position(|c| c.name == component)
            .ok_or_else(|| Error::Setting(format!("unknown component {component:?}")))?;
        let p = self.components[ci].port(variable)?;
        let value = Values::parse_for(
            &p.variable,
            text,
            p.width(),
            &format!("{component}.{variable}"),
        )?;
        self.set(ci, &p, &value)
    }

    /// The warnings the components logged so far (status Warning), as
    /// `component: message`, in order per component.
    pub fn warnings(&self) -> Vec<String> {
        self.components
            .iter()
            .flat_map(|c| {
                c.instance
                    .messages()
                    .into_iter()
                    .filter(|(status, _, _)| *status == WARNING)
                    .map(move |(_, _, m)| format!("{}: {m}", c.name))
            })
            .collect()
    }

    /// Terminates every component.
    pub fn terminate(&mut self) -> Result<()> {
        for c in &mut self.components {
            c.instance.terminate()?;
        }
        Ok(())
    }
}

/// Reads the values of `port` of component `ci` (an element: the whole variable read, the
/// element kept).
fn read_port(components: &mut [Component], ci: usize, port: &Port) -> Result<Values> {
    let v = &port.variable;
    let all = components[ci]
        .instance
        .get_values(v.var_type, &[v.vr], port.count())?;
    Ok(match port.element {
        None => all,
        Some(e) => {
            let mut one = Values::zeros(v.var_type, 1);
            one.copy_from(0, &all, e, 1)
                .ok_or_else(|| Error::Variable(format!("{}: element {e} out of range", v.name)))?;
            one
        }
    })
}

/// Writes `values` to `port` of component `ci`; an element is written as its whole array,
/// the other elements as `arrays` holds them (read from the FMU when it does not).
fn write_port(
    components: &mut [Component],
    arrays: &mut HashMap<(usize, u32), Values>,
    ci: usize,
    port: &Port,
    values: &Values,
) -> Result<()> {
    let v = &port.variable;
    let instance = &mut components[ci].instance;
    let Some(e) = port.element else {
        return instance.set_values(&[v.vr], values);
    };
    let key = (ci, v.vr);
    let mut whole = match arrays.remove(&key) {
        Some(w) => w,
        None => instance.get_values(v.var_type, &[v.vr], port.count())?,
    };
    whole
        .copy_from(e, values, 0, 1)
        .ok_or_else(|| Error::Variable(format!("{}: a value of another type or shape", v.name)))?;
    let r = instance.set_values(&[v.vr], &whole);
    arrays.insert(key, whole);
    r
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

/// A run that a component ended before its stop time: FMI 2.0 fmi2Discard with
/// fmi2Terminated, FMI 3.0 terminateSimulation.
#[derive(Debug, Clone, PartialEq)]
pub struct EarlyEnd {
    /// The component that asked to terminate.
    pub component: String,
    /// The last complete communication point (s): the results end there.
    pub time: f64,
    /// The component completed the step in which it asked (FMI 3.0 with fmi3OK): the
    /// results include its end.
    pub completed: bool,
    /// The component's last successful time, if it reported one.
    pub last_successful_time: Option<f64>,
}

impl EarlyEnd {
    /// The note for the user: who ended the run, when, and what was kept.
    pub fn note(&self) -> String {
        let last = self
            .last_successful_time
            .map(|t| format!(", its last successful time {t} s"))
            .unwrap_or_default();
        let how = if self.completed {
            "at the end of the step to"
        } else {
            "in the step from"
        };
        format!(
            "{} asked to terminate {how} t = {} s ({}{last}): the run ends there; results up to t = {} s, the last complete communication point",
            self.component,
            self.time,
            if self.completed {
                "its step completed, terminateSimulation set"
            } else {
                "the step was discarded: fmi2Discard with fmi2Terminated, or fmi3Discard with terminateSimulation"
            },
            self.time
        )
    }

    /// The early end as an error, for a caller that needs the whole run (`what`).
    pub fn into_error(self, what: &str) -> Error {
        Error::Terminated {
            component: self.component,
            time: self.time,
            what: what.to_string(),
        }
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
/// stop time), recording at t_{k+1} after each; a component's request to terminate ends
/// them (after recording the step when it completed, before when it did not), and is
/// returned. The step passed to the FMUs is the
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
            if end.completed {
                record(time(k + 1), sim)?;
                progress(k + 1, n);
            }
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
        let p = Port {
            variable: Variable {
                name: "x".into(),
                vr: 0,
                var_type: VarType::Float64,
                type_name: "Real",
                causality: "output".into(),
                variability: "continuous".into(),
                start: None,
                unit: None,
                initial: None,
                min: None,
                max: None,
                description: String::new(),
                dimensions: vec![],
                aliases: vec![],
            },
            shape: vec![],
            element: None,
        };
        Link {
            from,
            from_port: p.clone(),
            to,
            to_port: p,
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
