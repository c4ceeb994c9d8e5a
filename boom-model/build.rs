//! Generates the start values (the defaults) from modelDescription/Boom.xml, the single source
//! of truth shared with the Boom FMU.
fn main() {
    let xml = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/Boom.xml");
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR").unwrap()).join("boom_starts.rs");
    fmu_codegen::generate_starts(&xml, &out);
}
