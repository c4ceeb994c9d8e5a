//! Arbitrary FMI 3.0 call sequences on the Boom FMU of a three-section boom (the library's
//! description for 3 sections) through its C entry points, checked against the
//! co-simulation state-machine oracle.
#![no_main]
boomsim_fuzz::fmi3_target!(
    fmu_boom::fmi3_entry_points,
    include_str!("../../modelDescription/sections/fmi3/Boom-3.xml"),
    Some("h_internal")
);
