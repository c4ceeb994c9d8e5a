//! Arbitrary FMI 2.0 call sequences on the Boom FMU of a seven-section boom (the library's
//! description for 7 sections, whose eighth joint's elements the six-section one lacks)
//! through its C entry points, checked against the state-machine oracle.
#![no_main]
boomsim_fuzz::fmi_target!(
    fmu_boom::fmi2_entry_points,
    include_str!("../../modelDescription/sections/Boom-7.xml"),
    Some("h_internal")
);
