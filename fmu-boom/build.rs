//! Generates the value-reference tables from modelDescription/Boom.xml (the single source of
//! truth) and, checked against it, the FMI 3.0 table from modelDescription/fmi3/Boom.xml;
//! then the tables of the descriptions for other section counts (modelDescription/sections/).
fn main() {
    let md = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription");
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR").unwrap());
    fmu_codegen::generate(&md.join("Boom.xml"), &out.join("boom_variables.rs"));
    fmu_codegen::fmi3::generate_fmi3(
        &md.join("Boom.xml"),
        &md.join("fmi3/Boom.xml"),
        &out.join("boom_variables3.rs"),
    );
    fmu_codegen::generate_sections(&md, "Boom", &out.join("boom_sections.rs"));
}
