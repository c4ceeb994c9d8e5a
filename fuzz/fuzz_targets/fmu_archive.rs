//! The FMU archive reader: any bytes are a zip extracted inside the target directory or an
//! error naming the archive; no entry is written outside it.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let root = tempfile::tempdir().expect("temporary directory");
    let dir = root.path().join("unpacked");
    std::fs::create_dir(&dir).expect("unpack directory");
    let origin = Path::new("fuzz.fmu");
    match cosim::archive::extract_from(std::io::Cursor::new(data), origin, &dir) {
        Ok(()) => {
            if let Ok(text) = std::fs::read_to_string(dir.join("modelDescription.xml")) {
                let _ = fmi_description::ModelDescription::parse(&text);
            }
        }
        Err(e) => assert!(e.to_string().starts_with("fuzz.fmu: "), "{e}"),
    }
    let outside: Vec<_> = std::fs::read_dir(root.path())
        .expect("listing")
        .flatten()
        .map(|e| e.file_name())
        .filter(|n| n != "unpacked")
        .collect();
    assert!(
        outside.is_empty(),
        "written outside the target: {outside:?}"
    );
});
