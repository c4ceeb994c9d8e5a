//! modelDescription.xml: the lenient reader with its strict checks. A text either parses
//! or has problems; never both, never a panic.
#![no_main]
use cosim::model_description::ModelDescription;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let problems = ModelDescription::problems_in(text);
    match ModelDescription::parse(text) {
        Ok(md) => {
            assert!(problems.is_empty(), "parsed, yet problems: {problems:?}");
            for v in &md.variables {
                assert_eq!(md.variable(&v.name).map(|w| w.vr), Some(v.vr));
            }
            assert!(md.outputs().all(|v| v.causality == "output"));
        }
        Err(e) => assert!(!e.is_empty(), "an error without a message"),
    }
});
