//! Generates the value-reference table from modelDescription/PipelineForce.xml (the single source of truth).
fn main() {
    let xml = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../modelDescription/PipelineForce.xml");
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR").unwrap())
        .join("pipeline_force_variables.rs");
    fmi2_codegen::generate(&xml, &out);
}
