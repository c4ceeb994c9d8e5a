//! FMI 3.0 modelDescription.xml: the reader with its strict checks, then what the master
//! derives from a description it accepts — each variable's shape (structural sizes from
//! their start values), its ports (the whole variable and its first and last element), the
//! column headers and the start values parsed as typed values; each `<Alias>` name resolves
//! to its variable and names the same port. Never a panic; a text parses or has problems,
//! never both.
#![no_main]
use cosim::port::port;
use cosim::values::Values;
use fmi_description::{FmiVersion, ModelDescription};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let problems = ModelDescription::problems_in(text);
    let md = match ModelDescription::parse(text) {
        Ok(md) => md,
        Err(e) => {
            assert!(!e.is_empty(), "an error without a message");
            return;
        }
    };
    assert!(problems.is_empty(), "parsed, yet problems: {problems:?}");
    for v in &md.variables {
        assert_eq!(md.variable(&v.name).map(|w| w.vr), Some(v.vr));
        assert!(md.fmi_version == FmiVersion::V3 || !v.is_array());
        let Ok(p) = port(&md, &v.name, |_| None) else {
            continue;
        };
        let n = p.count();
        // an alias is its variable under another name: the same variable, the same values
        for a in &v.aliases {
            assert_ne!(a.name, v.name);
            assert_eq!(md.variable(&a.name).map(|w| &w.name), Some(&v.name));
            let q = port(&md, &a.name, |_| None).expect("an alias's port");
            assert_eq!((q.count(), &q.shape, q.variable.vr), (n, &p.shape, v.vr));
        }
        assert_eq!(p.headers("c").len(), n);
        if v.is_array() && n > 0 && n <= 1 << 12 {
            let last: Vec<String> = p.shape.iter().map(usize::to_string).collect();
            for name in [
                format!("{}[{}]", v.name, vec!["1"; p.shape.len()].join(",")),
                format!("{}[{}]", v.name, last.join(",")),
            ] {
                let e = port(&md, &name, |_| None).expect("an element inside the shape");
                assert!(e.element.is_some_and(|i| i < n), "{name}");
            }
        }
        if let Some(start) = &v.start {
            if n <= 1 << 12 {
                // a start value either parses as the variable's values or is refused
                if let Ok(values) = Values::parse_for(v, start, n.max(1), &v.name) {
                    assert_eq!(values.len(), n.max(1));
                }
            }
        }
    }
});
