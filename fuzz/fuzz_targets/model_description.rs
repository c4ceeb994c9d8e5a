//! modelDescription.xml: the lenient reader with its strict checks. A text either parses
//! or has problems; never both, never a panic. FMI 2.0 alias sets (one value reference and
//! type) name their first variable; FMI 3.0 `<Alias>` names resolve to their variable.
#![no_main]
use fmi_description::ModelDescription;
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
                let set: Vec<_> = md.alias_set(v).collect();
                assert!(
                    std::ptr::eq(set[0], v),
                    "an alias set starts with its variable"
                );
                assert!(set.iter().all(|w| (w.vr, w.var_type) == (v.vr, v.var_type)));
                if let Some(of) = md.alias_of(v) {
                    assert!(of.name != v.name && (of.vr, of.var_type) == (v.vr, v.var_type));
                    assert!(md.alias_of(of).is_none(), "an alias of an alias");
                }
                for a in &v.aliases {
                    assert_eq!(md.variable(&a.name).map(|w| &w.name), Some(&v.name));
                }
            }
            assert!(md.outputs().all(|v| v.causality == "output"));
        }
        Err(e) => assert!(!e.is_empty(), "an error without a message"),
    }
});
