//! Arbitrary FMI 2.0 call sequences on the PipelineForce FMU through its C entry points,
//! checked against an independent model of the standard's state machine
//! (boomsim_fuzz::oracle). Its steps cost the same at any size: no internal-step bound.
#![no_main]
boomsim_fuzz::fmi_target!(
    fmu_pipeline_force::fmi2_entry_points,
    include_str!("../../modelDescription/PipelineForce.xml"),
    None
);
