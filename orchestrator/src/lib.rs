//! boomsim's library: the concrete pump boom's swing study on the [`cosim`] co-simulation
//! engine and the two model libraries. The `boomsim` binary (`main.rs`) holds only the
//! command line.
//!
//! Modules: [`study`] (the bounds run, the Monte Carlo and their checks), [`study_cmd`]
//! (`boomsim study`: the study's findings and its results directory), [`budget`] (what the
//! bound rests on: each source alone), [`box_check`] (the box's own fixed-parameter loads
//! against the bound), [`per_stroke`] (the exact bound when every stroke has its own
//! changeover), [`structure`] (the bounds over a box of uncertain structures),
//! [`worst_case`] (the attained worst case and the nonlinear check),
//! [`report`] (the report text and tables), [`html`] (the report as one HTML document;
//! [`pdf`] printed by Chromium; [`provenance`] the line saying when and by what;
//! [`report_cmd`] `boomsim report`),
//! [`plot`] (the figures; [`png`] their pictures),
//! [`sweep`] (one-parameter sweeps), [`envelope`] (`boomsim envelope`: steady pumping over
//! the working range), [`shard`] (indexed runs split over processes), [`nonlinear_cmd`] (`boomsim nonlinear`),
//! [`dem_cmd`] (`boomsim dem`: the LIGGGHTS excitation of the `dem-excitation` crate),
//! [`shipped`] (where the shipped system is), [`run_cmd`] (`boomsim run`, `info`, `check`),
//! [`terminal`] (progress bars, Ctrl-C), [`error`] (the cases the commands report).

// `!(x > 0.0)` is deliberate: it rejects NaN together with the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod at_pose;
pub mod boom_file;
pub mod box_check;
pub mod budget;
pub mod dem_cmd;
pub mod envelope;
pub mod error;
pub mod html;
pub mod naming;
pub mod nonlinear_cmd;
pub mod package_cmd;
pub mod pdf;
pub mod per_stroke;
pub mod plot;
pub mod png;
pub mod provenance;
pub mod report;
pub mod report_cmd;
pub mod run_cmd;
pub mod shard;
pub mod shipped;
pub mod structure;
pub mod structure_box;
pub mod structure_study;
pub mod study;
pub mod study_cmd;
pub mod sweep;
pub mod terminal;
pub mod worst_case;
