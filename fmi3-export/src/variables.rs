//! The FMI 3.0 variables of an FMU, as views of the FMI 2.0 variable table.
//!
//! The 3.0 model description (`modelDescription/fmi3/*.xml`, generated from the 2.0 one)
//! turns each run of indexed 2.0 scalars `x[k]` … into one array variable `x` whose value
//! reference is the first element's; every other variable keeps its name and reference, and
//! `time` (value reference 0) is added. `fmu-codegen` writes the table of
//! [`Variable3`] from that file, and checks it against the 2.0 table, at build time. The
//! values themselves stay in the one [`Store`] the model reads, so a 3.0 instance runs the
//! very model code a 2.0 instance does.

use fmu_export::{Kind, Store};
use std::collections::HashMap;

/// One FMI 3.0 variable.
#[derive(Debug, Clone, Copy)]
pub struct Variable3 {
    /// Name, e.g. `F_mid`.
    pub name: &'static str,
    /// FMI 3.0 value reference.
    pub vr: u32,
    /// Base type (Float64 ↔ Real, Int32 ↔ Integer, Boolean, String).
    pub kind: Kind,
    /// The 2.0 value references of its values in order: one for a scalar, the elements of
    /// an array; empty for the independent variable `time`.
    pub elements: &'static [u32],
}

/// What a 3.0 value reference stands for in an instance.
#[derive(Debug, Clone)]
pub enum Target {
    /// The independent variable: the instance's time.
    Time,
    /// Positions in the value store, in the order of the values.
    Values(Vec<usize>),
}

/// A 3.0 variable resolved against the store.
#[derive(Debug, Clone)]
pub struct Entry {
    /// The variable.
    pub variable: Variable3,
    /// Where its values are.
    pub target: Target,
}

impl Entry {
    /// How many values a get or set of this variable transfers.
    pub fn count(&self) -> usize {
        match &self.target {
            Target::Time => 1,
            Target::Values(p) => p.len(),
        }
    }
}

/// Largest value reference served by the direct table of [`Index`] (larger ones are looked
/// up in a hash map).
const DENSE_VR_LIMIT: u32 = 1 << 16;

/// Lookup from a 3.0 value reference to its entry: a direct table for references up to
/// `DENSE_VR_LIMIT` (one load per variable; the recording of every output reads 13 arrays
/// per step), a hash map beyond.
#[derive(Debug)]
pub struct Index {
    entries: Vec<Entry>,
    /// dense[vr] = position in `entries` + 1, or 0.
    dense: Vec<u32>,
    sparse: HashMap<u32, usize>,
}

impl Index {
    /// Resolves every variable of `table` against `store`. A 2.0 reference the store does
    /// not hold is a bug in the generated table: an error naming it.
    pub fn new(table: &'static [Variable3], store: &Store) -> Result<Index, String> {
        let mut index = Index {
            entries: Vec::with_capacity(table.len()),
            dense: Vec::new(),
            sparse: HashMap::new(),
        };
        for v in table {
            let target = if v.elements.is_empty() {
                Target::Time
            } else {
                let positions = v
                    .elements
                    .iter()
                    .map(|&r| {
                        store.position(v.kind, r).ok_or_else(|| {
                            format!(
                                "FMI 3.0 variable {} refers to undeclared {:?} value reference {r}",
                                v.name, v.kind
                            )
                        })
                    })
                    .collect::<Result<Vec<usize>, String>>()?;
                Target::Values(positions)
            };
            if index.lookup(v.vr).is_some() {
                return Err(format!("FMI 3.0 value reference {} is used twice", v.vr));
            }
            let at = index.entries.len();
            if v.vr < DENSE_VR_LIMIT {
                let slot = v.vr as usize;
                if index.dense.len() <= slot {
                    index.dense.resize(slot + 1, 0);
                }
                index.dense[slot] = at as u32 + 1;
            } else {
                index.sparse.insert(v.vr, at);
            }
            index.entries.push(Entry {
                variable: *v,
                target,
            });
        }
        Ok(index)
    }

    fn lookup(&self, vr: u32) -> Option<&Entry> {
        let at = if vr < DENSE_VR_LIMIT {
            match self.dense.get(vr as usize) {
                Some(&p) if p > 0 => p as usize - 1,
                _ => return None,
            }
        } else {
            *self.sparse.get(&vr)?
        };
        Some(&self.entries[at])
    }

    /// The entry of a value reference of type `kind`, or an error naming the reference.
    pub fn find(&self, kind: Kind, type_name: &str, vr: u32) -> Result<&Entry, String> {
        match self.lookup(vr) {
            Some(e) if e.variable.kind == kind => Ok(e),
            Some(e) => Err(format!(
                "value reference {vr} is {}, not a variable of type {type_name}",
                e.variable.name
            )),
            None => Err(format!("unknown {type_name} value reference {vr}")),
        }
    }

    /// The entries of `vrs`, checked to be variables of type `kind` holding `n_values`
    /// values in all (FMI 3.0's nValues); the message names the variables and their sizes.
    /// Nothing is allocated on success (this runs for every get and set).
    pub fn resolve<'a>(
        &'a self,
        kind: Kind,
        type_name: &str,
        vrs: &'a [u32],
        n_values: usize,
    ) -> Result<impl Iterator<Item = &'a Entry> + Clone + 'a, String> {
        let mut total = 0;
        for &r in vrs {
            total += self.find(kind, type_name, r)?.count();
        }
        let entries = vrs
            .iter()
            .map(move |&r| self.lookup(r).expect("checked above"));
        if total != n_values {
            let sizes: Vec<String> = entries
                .map(|e| format!("{} has {}", e.variable.name, e.count()))
                .collect();
            return Err(format!(
                "nValues = {n_values}, but the {} variable(s) hold {total} value(s) ({})",
                vrs.len(),
                sizes.join(", ")
            ));
        }
        Ok(entries)
    }
}
