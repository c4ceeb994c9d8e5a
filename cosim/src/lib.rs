//! `cosim`: a co-simulation engine for FMI 2.0 and FMI 3.0 co-simulation FMUs, as a library.
//!
//! It imports any FMU — checked before anything of it runs — and runs systems of FMUs
//! described by SSP (1.0, and of 2.0 its FMI 3.0 components, typed values and arrays) with
//! a fixed-step master, recording any outputs as CSV. A system may mix FMI 2.0 and 3.0
//! components. It knows nothing of the models it runs.
//!
//! # The pieces, in the order a run uses them
//!
//! - [`archive`]: a `.fmu` or `.ssp` archive unpacked once per content into a cache (only
//!   what the host needs: the model description, the host platform's binary, resources),
//!   with checked entry names.
//! - [`binary_check`]: the shared library's ELF or PE headers, segments and sections lie
//!   inside the file (a truncated library would crash the dynamic loader).
//! - `modelDescription.xml` is read by the `fmi-description` crate (lenient where tools
//!   are, strict where FMI 2.0 and 3.0 are), the one reader the code generator uses too.
//! - [`fmu`]: an unpacked, loaded FMU with every required `fmi2*` or `fmi3*` symbol resolved
//!   at load time; [`instance`]: one instance of it (either version behind one interface),
//!   every call checked, errors carrying the FMU's own log messages, FMU states saved and
//!   restored; [`values`]: typed value arrays of every FMI 3.0 type.
//! - [`ssp`]: SSD and SSV files (prefix-agnostic), [`system`]: what a run is given (a
//!   `.ssp`, a bare `.ssd` beside its FMUs, or a single `.fmu`) and the parameter sets a
//!   system ships.
//! - [`fmu_cache`]: one import per FMU file for many instances, a component's settings;
//!   [`port`]: a variable or an array's element as the master addresses it, and the rules a
//!   connection keeps; [`settings`]: `component.variable=value` settings, names and times.
//! - [`master`]: instantiation of a system, initialisation with output-to-input propagation,
//!   Jacobi or Gauss–Seidel stepping on the grid t_k = t₀ + k·h; [`recording`]: probes,
//!   the plan that reads them, a CSV recorder; [`series`]: recorded columns; [`replay`]: one
//!   component driven by recorded inputs.
//! - [`output`]: CSV written atomically (write, then rename), streamed while a run goes on;
//!   [`outdir`]: a results directory written atomically as a whole; [`csvtext`]: small CSV
//!   inputs a user writes.
//! - [`error`]: every error names the file, component, variable or call it is about;
//!   [`interrupt`]: a flag a Ctrl-C handler sets and long work checks.
//!
//! # A run
//!
//! ```no_run
//! use cosim::fmu_cache::FmuCache;
//! use cosim::master::{self, Algorithm, RunOptions, Simulation};
//! use cosim::series::Series;
//! use cosim::system::open_system;
//!
//! # fn main() -> cosim::error::Result<()> {
//! // a system (.ssp, .ssd) or a single FMU
//! let opened = open_system(std::path::Path::new("system.ssp"))?;
//! let mut cache = FmuCache::default();
//! cache.preload(&opened.spec)?;
//! // parameter settings on top of the system's: (component, variable, value)
//! let settings = [cosim::settings::parse_setting("spring.k=400")?];
//! let mut sim = Simulation::from_loaded(&opened.spec, &cache, &settings)?;
//! let names = vec!["mass.x".to_string()];
//! let plan = sim.plan_for(&names)?;
//! let mut series = Series::new(names);
//! let run = RunOptions { start: 0.0, stop: 10.0, step: 0.01, algorithm: Algorithm::Jacobi };
//! if let Some(end) = master::run(&mut sim, &run, |t, sim| series.record(t, sim, &plan), |_, _| {})? {
//!     // a component asked to terminate: the series holds the run up to its last step
//!     eprintln!("{}", end.into_error("the run"));
//! }
//! cosim::output::write_atomically(std::path::Path::new("out.csv"), series.to_csv().as_bytes())?;
//! # Ok(())
//! # }
//! ```
//!
//! `cargo run -p cosim --example run -- SYSTEM [STOP [STEP]] [component.variable ...]` runs
//! any system or FMU this way and prints the CSV (`cosim/examples/run.rs`).
//!
//! # Conventions
//!
//! Times in seconds; the master computes each communication point as t₀ + k·h (never by
//! repeated addition) and the last step ends exactly at the stop time. Values cross the
//! FMI boundary as the model description types them (FMI 2.0 Real is Float64, Integer is
//! Int32). An FMI 3.0 array is addressed whole (`name`) or by element (`name[i]`,
//! `name[i,j]`: 1-based, row-major); its recorded columns are its elements.

// `!(x > 0.0)` is deliberate: it rejects NaN together with the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod archive;
pub mod binary_check;
pub mod csvtext;
pub mod error;
pub mod fmu;
pub mod fmu_cache;
pub mod instance;
pub mod interrupt;
pub mod master;
pub mod outdir;
pub mod output;
pub mod port;
pub mod recording;
pub mod replay;
pub mod series;
pub mod settings;
pub mod ssp;
pub mod system;
pub mod values;
