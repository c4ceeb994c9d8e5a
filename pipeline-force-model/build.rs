//! Generates the start values (the defaults) from modelDescription/PipelineForce.xml, the
//! single source of truth shared with the PipelineForce FMU.
fn main() {
    let xml = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../modelDescription/PipelineForce.xml");
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR").unwrap())
        .join("pipeline_force_starts.rs");
    fmu_codegen::generate_starts(&xml, &out);
}
