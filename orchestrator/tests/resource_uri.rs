//! The resource location URI the engine gives an FMU is the folder the PipelineForce FMU
//! reads back from it: a Windows path with a drive and a space, and a Unix path.

use std::path::PathBuf;

#[test]
fn the_pipeline_force_reads_the_engines_resource_uri_back_as_the_same_folder() {
    let uri = cosim::fmu::file_uri("C:\\Users\\a b\\Temp\\resources", true);
    assert_eq!(
        pipeline_force_model::table::uri_to_path(&uri, true),
        Some(PathBuf::from("C:/Users/a b/Temp/resources"))
    );
    let uri = cosim::fmu::file_uri("/tmp/a b/resources", false);
    assert_eq!(
        pipeline_force_model::table::uri_to_path(&uri, false),
        Some(PathBuf::from("/tmp/a b/resources"))
    );
}
