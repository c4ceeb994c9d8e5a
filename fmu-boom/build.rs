//! Generates the value-reference table from modelDescription/Boom.xml (the single source of truth).
fn main() {
    let xml = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/Boom.xml");
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR").unwrap()).join("boom_variables.rs");
    fmi2_codegen::generate(&xml, &out);
}
