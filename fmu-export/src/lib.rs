//! The version-neutral core of the project's FMUs, under the FMI 2.0 layer (`fmi2-export`)
//! and the FMI 3.0 layer (`fmi3-export`), which only translate between their C API and it.
//!
//! A model implements [`Model`] (plain Rust: read parameters and inputs from a [`Store`],
//! write outputs to it, advance in time). This crate holds what an instance is in either
//! version: the model, its values and time with the rules for setting a value
//! ([`session`]), the environment's logger ([`logger`]) and the instance shell
//! ([`instance`]: the state guard, panic catching — no Rust panic crosses the C boundary; it
//! is logged and returned as the version's Fatal status — and FMU-state copies). What
//! differs per version (status codes, state machine, logger callback) is a [`Version`].

// `!(x > 0.0)` is deliberate throughout: it rejects NaN together with the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod instance;
pub mod logger;
pub mod packaged;
pub mod session;
#[cfg(test)]
mod toy;
pub mod variables;
pub mod version;

pub use variables::{Causality, Initial, Kind, Start, Store, Value, Variability, VariableInfo};
pub use version::Version;

/// The items of a [`Model`] impl that the generated tables give: `MODEL_IDENTIFIER`, `GUID`,
/// `variables()` from the crate's `variables` module (its six-section description) and
/// `other_descriptions()` from its `sections` module (the other section counts). Invoke
/// inside `impl Model for …` of an FMU crate with both modules (`crate` is that crate's, on
/// purpose).
#[allow(clippy::crate_in_macro_def)]
#[macro_export]
macro_rules! generated_descriptions {
    () => {
        const MODEL_IDENTIFIER: &'static str = crate::variables::MODEL_IDENTIFIER;
        const GUID: &'static str = crate::variables::GUID;

        fn variables() -> &'static [$crate::VariableInfo] {
            crate::variables::VARIABLES
        }

        fn other_descriptions() -> &'static [$crate::Description] {
            crate::sections::other_descriptions()
        }
    };
}

/// The guid and variable table of description `index` of `M` (0: the shipped one, i ≥ 1:
/// [`Model::other_descriptions`]`[i - 1]`), if it has one of that index.
pub fn description_of<M: Model>(index: usize) -> Option<Description> {
    match index {
        0 => Some(Description {
            guid: M::GUID,
            variables: M::variables(),
        }),
        i => M::other_descriptions().get(i - 1).copied(),
    }
}

/// What a model learns about its instance at instantiation.
#[derive(Debug, Clone)]
pub struct Context {
    /// The instance name given by the environment.
    pub instance_name: String,
    /// The resource folder as a `file:` URI (e.g. `file:///tmp/x/resources`), if given
    /// (FMI 2.0's `fmuResourceLocation`; FMI 3.0's `resourcePath`, encoded as one).
    pub resource_location: Option<String>,
    /// The start values of an FMU packaged for another truck, by variable name over the
    /// built-in ones (empty for the shipped FMU; [`packaged::starts_for`]).
    pub start_values: Vec<(String, String)>,
    /// Which of the binary's model descriptions the instance runs: 0 the shipped one
    /// ([`Model::GUID`], [`Model::variables`]), i ≥ 1 [`Model::other_descriptions`]`[i - 1]`.
    pub description: usize,
}

/// A model description a binary serves beside its shipped one (the Boom's for a boom of
/// another number of sections): its guid and the variable table generated from it.
#[derive(Debug, Clone, Copy)]
pub struct Description {
    /// The guid (FMI 3.0: instantiationToken).
    pub guid: &'static str,
    /// The variable table generated from it.
    pub variables: &'static [VariableInfo],
}

/// The experiment set up by fmi2SetupExperiment or fmi3EnterInitializationMode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    /// Start time (s).
    pub start_time: f64,
    /// Stop time (s), if the environment defined one.
    pub stop_time: Option<f64>,
}

/// A co-simulation model. All methods are plain Rust; errors are messages that name the
/// offending variable and value, and become the version's Error status (`fmi2Error`,
/// `fmi3Error`) with the message logged.
pub trait Model: Clone + Send + 'static {
    /// modelIdentifier (name of the shared library).
    const MODEL_IDENTIFIER: &'static str;
    /// The guid (FMI 3.0: instantiationToken) of the model description this binary was
    /// generated from.
    const GUID: &'static str;

    /// The variable table generated from the model description.
    fn variables() -> &'static [VariableInfo];

    /// The other model descriptions this binary serves (none by default); an instance runs
    /// the one its instantiation token names ([`Context::description`]).
    fn other_descriptions() -> &'static [Description] {
        &[]
    }

    /// A fresh model for an instance (at instantiation and reset).
    fn new(context: &Context) -> Result<Self, String>;

    /// Checks the parameters and inputs in `store`, prepares the simulation from the
    /// experiment's start time and writes the outputs at that time. Called when leaving
    /// initialisation mode, and when outputs are read during initialisation after a value
    /// changed.
    fn initialize(&mut self, store: &mut Store, experiment: &Experiment) -> Result<(), String>;

    /// Advances from `time` by `step` (s, > 0) with the inputs in `store` held over the
    /// step, and writes the outputs at `time + step`.
    fn do_step(&mut self, store: &mut Store, time: f64, step: f64) -> Result<(), String>;

    /// Warnings raised by the last `initialize` or `do_step` (taken, so each is reported
    /// once): the layer logs each through the environment's logger (category
    /// `logStatusWarning`) and the call returns the version's Warning status.
    fn take_warnings(&mut self) -> Vec<String> {
        Vec::new()
    }
}
