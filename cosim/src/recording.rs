//! What a run records: the probes (a column each), the plan that reads them with as few
//! calls as the FMI allows, and a CSV recorder streaming them while a run goes.

use crate::error::{Error, Result};
use crate::master::Simulation;
use crate::port::Port;
use fmi_description::VarType;

/// A (component, port) to record: one column.
#[derive(Debug, Clone)]
pub struct Probe {
    /// Component index.
    pub component: usize,
    /// The variable, or the element of an array, recorded.
    pub port: Port,
    /// Column header `component.variable` (`component.variable[i]` for an element).
    pub header: String,
}

/// How to read a list of probes ([`Simulation::sample_plan`]), computed once per run.
#[derive(Debug, Clone)]
pub struct SamplePlan {
    width: usize,
    /// One Float64 read per component with Float64 probes.
    reals: Vec<RealRead>,
    /// The probes of other types, one read per variable.
    others: Vec<OtherRead>,
}

/// The probes of one variable of a type other than Float64: read whole once per sample.
#[derive(Debug, Clone)]
struct OtherRead {
    component: usize,
    /// The whole variable.
    port: Port,
    /// (element, column) of each probe.
    picks: Vec<(usize, usize)>,
}

/// The Float64 probes of one component: their variables read whole in one call.
#[derive(Debug, Clone)]
struct RealRead {
    component: usize,
    vrs: Vec<u32>,
    /// The values the read returns.
    count: usize,
    /// (offset in the read's values, column) of each probe.
    picks: Vec<(usize, usize)>,
    /// `Some(first)` when the read's values are the columns first, first + 1, …: read
    /// straight into the row.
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

impl Simulation {
    /// Every output of every component, as probes (an array's elements one each), each
    /// component's outputs in file order and then their FMI 3.0 aliases: what fmpy's
    /// `simulate_fmu` records by default.
    pub fn all_outputs(&self) -> Vec<Probe> {
        let mut out = Vec::new();
        for (ci, c) in self.components.iter().enumerate() {
            let md = &c.instance.fmu().md;
            // the outputs in file order, then their FMI 3.0 aliases (fmpy's order)
            let names = md
                .outputs()
                .map(|v| &v.name)
                .chain(md.outputs().flat_map(|v| v.aliases.iter().map(|a| &a.name)));
            for name in names {
                if let Ok(p) = c.port(name) {
                    out.extend(Self::element_probes(ci, &format!("{}.{name}", c.name), p));
                }
            }
        }
        out
    }

    /// The probes of `port` (its elements, for a whole array), headed `prefix[...]`.
    fn element_probes(ci: usize, prefix: &str, port: Port) -> Vec<Probe> {
        let headers = port.headers(prefix);
        port.elements()
            .into_iter()
            .zip(headers)
            .map(|(port, header)| Probe {
                component: ci,
                port,
                header,
            })
            .collect()
    }

    /// Probes for `component.variable` names (a whole array gives a column per element,
    /// `component.variable[i]`); the error names an unknown one.
    pub fn probes(&self, names: &[String]) -> Result<Vec<Probe>> {
        let mut out = Vec::new();
        for n in names {
            let (comp, var) = n.split_once('.').ok_or_else(|| {
                Error::Setting(format!("--output {n:?}: expected component.variable"))
            })?;
            let ci = self
                .components
                .iter()
                .position(|c| c.name == comp)
                .ok_or_else(|| {
                    Error::Setting(format!("--output {n}: unknown component {comp:?}"))
                })?;
            let p = self.components[ci]
                .port(var)
                .map_err(|e| Error::Setting(format!("--output {n}: {e}")))?;
            if p.element.is_some() {
                out.push(Probe {
                    component: ci,
                    port: p,
                    header: n.clone(),
                });
            } else {
                out.extend(Self::element_probes(ci, n, p));
            }
        }
        Ok(out)
    }

    /// The sampling plan of the variables `names` (`component.variable`).
    pub fn plan_for(&self, names: &[String]) -> Result<SamplePlan> {
        Ok(self.sample_plan(&self.probes(names)?))
    }

    /// The calls that read `probes`: one Float64 read per component (a scalar once per
    /// probe, so that the values land in the row in order; an array once, whole), the other
    /// types one read per variable.
    pub fn sample_plan(&self, probes: &[Probe]) -> SamplePlan {
        let mut reals = Vec::new();
        for ci in 0..self.components.len() {
            let mut vrs: Vec<u32> = Vec::new();
            // (vr, offset) of the arrays read so far
            let mut arrays: Vec<(u32, usize)> = Vec::new();
            let mut count = 0;
            let mut picks = Vec::new();
            for (k, p) in probes.iter().enumerate() {
                if p.component != ci || p.port.variable.var_type != VarType::Float64 {
                    continue;
                }
                let vr = p.port.variable.vr;
                let at = match arrays.iter().find(|(r, _)| *r == vr) {
                    Some(&(_, at)) => at,
                    None => {
                        vrs.push(vr);
                        if p.port.variable.is_array() {
                            arrays.push((vr, count));
                        }
                        count += p.port.count();
                        count - p.port.count()
                    }
                };
                picks.push((at + p.port.element.unwrap_or(0), k));
            }
            if let Some(&(_, first)) = picks.first() {
                let contiguous = picks.len() == count
                    && picks
                        .iter()
                        .enumerate()
                        .all(|(i, &(o, c))| o == i && c == first + i);
                reals.push(RealRead {
                    component: ci,
                    vrs,
                    count,
                    picks,
                    contiguous_from: contiguous.then_some(first),
                });
            }
        }
        let mut others: Vec<OtherRead> = Vec::new();
        for (k, p) in probes.iter().enumerate() {
            if p.port.variable.var_type == VarType::Float64 {
                continue;
            }
            let (ci, vr) = (p.component, p.port.variable.vr);
            let element = p.port.element.unwrap_or(0);
            match others
                .iter_mut()
                .find(|o| o.component == ci && o.port.variable.vr == vr)
            {
                Some(o) => o.picks.push((element, k)),
                None => others.push(OtherRead {
                    component: ci,
                    port: Port {
                        element: None,
                        ..p.port.clone()
                    },
                    picks: vec![(element, k)],
                }),
            }
        }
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
                    instance.get_real(&read.vrs, &mut values[first..first + read.count])?
                }
                None => {
                    let mut buf = vec![0.0; read.count];
                    instance.get_real(&read.vrs, &mut buf)?;
                    for &(o, c) in &read.picks {
                        values[c] = buf[o];
                    }
                }
            }
        }
        for o in &plan.others {
            let values = self.get(o.component, &o.port)?;
            for &(e, k) in &o.picks {
                row[start + k] = values.number(e);
            }
        }
        Ok(())
    }
}
