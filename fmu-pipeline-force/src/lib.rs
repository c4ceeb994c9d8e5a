//! PipelineForce FMU: the uncertain force that pumped concrete exerts on boom sections 2–7
//! (paper section 3), as an interval process with one admissible sample, as an FMI 2.0 and FMI 3.0
//! co-simulation component (one library exports both). The physics is the plain library `pipeline-force-model`; this
//! crate is the thin adapter ([`model`]) between it and the shared FMI export (the core
//! `fmu-export`, the layers `fmi2-export` and `fmi3-export`).

// Per-bend quantities live in parallel arrays indexed by bend; indexed loops read as the formulas.
#![allow(clippy::needless_range_loop)]

pub mod model;

/// Names and value references generated from `modelDescription/PipelineForce.xml`.
pub mod variables {
    include!(concat!(env!("OUT_DIR"), "/pipeline_force_variables.rs"));
}

/// The FMI 3.0 variables (arrays as views of the 2.0 scalars), generated from
/// `modelDescription/fmi3/` and checked against the 2.0 description at build time.
pub mod variables3 {
    include!(concat!(env!("OUT_DIR"), "/pipeline_force_variables3.rs"));
}

/// The variable tables of the PipelineForce's descriptions for booms of 3, 4, 5 and 7
/// sections (`modelDescription/sections/`), which the same binary serves.
pub mod sections {
    include!(concat!(env!("OUT_DIR"), "/pipeline_force_sections.rs"));
}

fmi2_export::export_fmu!(model::PipelineForceModel);
fmi3_export::export_fmu3!(
    model::PipelineForceModel,
    crate::variables3::VARIABLES3,
    crate::sections::s3::fmi3::VARIABLES3,
    crate::sections::s4::fmi3::VARIABLES3,
    crate::sections::s5::fmi3::VARIABLES3,
    crate::sections::s7::fmi3::VARIABLES3,
);
