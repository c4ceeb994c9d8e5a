//! Arbitrary FMI 2.0 call sequences on the Boom FMU through its C entry points, checked
//! against an independent model of the standard's state machine (boomsim_fuzz::oracle).
#![no_main]
boomsim_fuzz::fmi_target!(
    fmu_boom::fmi2_entry_points,
    include_str!("../../modelDescription/Boom.xml"),
    Some("h_internal")
);
