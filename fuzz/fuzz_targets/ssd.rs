//! SystemStructure.ssd text, with any namespace prefixes or none: parsed or refused with an
//! error naming the file, never a panic. Components' sources resolve against the base.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let base = Path::new("/nonexistent-boomsim-fuzz");
    match cosim::ssp::parse_ssd(text, Path::new("fuzz.ssd"), base) {
        Ok(spec) => {
            for c in &spec.components {
                assert!(c.source.starts_with(base) || c.source.is_absolute());
            }
            let names: Vec<&str> = spec.components.iter().map(|c| c.name.as_str()).collect();
            for c in &spec.connections {
                assert!(names.contains(&c.from.0.as_str()) && names.contains(&c.to.0.as_str()));
            }
        }
        Err(e) => {
            let m = e.to_string();
            assert!(
                m.contains("fuzz.ssd") || m.contains(base.to_str().unwrap()),
                "{m}"
            );
        }
    }
});
