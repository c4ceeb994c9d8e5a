//! Boom FMU: the six-section concrete pump truck boom of the paper as an FMI 2.0
//! co-simulation component. The physics is the plain library `boom-model`; this crate is
//! the thin adapter ([`model`]) between it and the shared FMI layer (`fmi2-export`).
//!
//! The FMU's angle variables are in degrees and converted at the boundary; everything else
//! is SI.

pub mod model;

/// Names and value references generated from `modelDescription/Boom.xml`.
pub mod variables {
    include!(concat!(env!("OUT_DIR"), "/boom_variables.rs"));
}

fmi2_export::export_fmu!(model::BoomModel);
