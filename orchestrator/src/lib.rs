//! boomsim's library: importing any FMI 2.0 co-simulation FMU, SSP systems, a fixed-step
//! master and result output. The `boomsim` binary (`main.rs`) holds only the command line.
//!
//! Modules: [`archive`] (extraction, the cache of unpacked archives), [`fmu`] (loading,
//! symbol checks), [`model_description`] (lenient reading, strict checks), [`instance`] (safe calls, logging), [`ssp`] (SSD/SSV reading),
//! [`system`] (what a run is given), [`master`] (initialisation and stepping), [`output`]
//! (atomic CSV), [`binary_check`] (ELF/PE bounds before loading), [`xmltext`] (namespace-agnostic XML), [`error`]; [`dem`] the LIGGGHTS
//! excitation (`boomsim dem`).

// `!(x > 0.0)` is deliberate: it rejects NaN together with the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod archive;
pub mod binary_check;
pub mod box_check;
pub mod budget;
pub mod csvtext;
pub mod dem;
pub mod envelope;
pub mod error;
pub mod fmu;
pub mod instance;
pub mod master;
pub mod model_description;
pub mod nonlinear_cmd;
pub mod outdir;
pub mod output;
pub mod plot;
pub mod replay;
pub mod report;
pub mod shard;
pub mod ssp;
pub mod study;
pub mod study_cmd;
pub mod sweep;
pub mod system;
pub mod worst_case;
pub mod xmltext;
