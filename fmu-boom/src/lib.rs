//! Boom FMU: the concrete pump truck boom of the paper (six sections; one binary also serves
//! booms of 3, 4, 5 and 7 sections, by their own model descriptions) as an FMI 2.0 and FMI 3.0
//! co-simulation component (one library exports both). The physics is the plain library `boom-model`; this crate is
//! the thin adapter ([`model`]) between it and the shared FMI export (the core `fmu-export`, the
//! layers `fmi2-export` and `fmi3-export`).
//!
//! The FMU's angle variables are in degrees and converted at the boundary; everything else
//! is SI.

pub mod model;

/// Names and value references generated from `modelDescription/Boom.xml`.
pub mod variables {
    include!(concat!(env!("OUT_DIR"), "/boom_variables.rs"));
}

/// The FMI 3.0 variables (arrays as views of the 2.0 scalars), generated from
/// `modelDescription/fmi3/` and checked against the 2.0 description at build time.
pub mod variables3 {
    include!(concat!(env!("OUT_DIR"), "/boom_variables3.rs"));
}

/// The variable tables of the Boom's descriptions for booms of 3, 4, 5 and 7 sections
/// (`modelDescription/sections/`), which the same binary serves.
pub mod sections {
    include!(concat!(env!("OUT_DIR"), "/boom_sections.rs"));
}

fmi2_export::export_fmu!(model::BoomModel);
fmi3_export::export_fmu3!(
    model::BoomModel,
    crate::variables3::VARIABLES3,
    crate::sections::s3::fmi3::VARIABLES3,
    crate::sections::s4::fmi3::VARIABLES3,
    crate::sections::s5::fmi3::VARIABLES3,
    crate::sections::s7::fmi3::VARIABLES3,
);
