//! PipelineForce FMU: the uncertain force that pumped concrete exerts on boom sections 2–7
//! (paper section 3), as an interval process with one admissible sample, as an FMI 2.0
//! co-simulation component. The physics is the plain library `pipeline-force-model`; this
//! crate is the thin adapter ([`model`]) between it and the shared FMI layer
//! (`fmi2-export`).

// Per-bend quantities live in parallel arrays indexed by bend; indexed loops read as the formulas.
#![allow(clippy::needless_range_loop)]

pub mod model;

/// Names and value references generated from `modelDescription/PipelineForce.xml`.
pub mod variables {
    include!(concat!(env!("OUT_DIR"), "/pipeline_force_variables.rs"));
}

fmi2_export::export_fmu!(model::PipelineForceModel);
