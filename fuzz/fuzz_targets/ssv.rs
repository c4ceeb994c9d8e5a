//! A `.ssv` parameter set with an optional prefix (the first line of the input, when it
//! starts with `prefix=`): every kept parameter is a name that carried the prefix.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let (prefix, body) = match text.strip_prefix("prefix=") {
        Some(rest) => match rest.split_once('\n') {
            Some((p, body)) => (Some(p), body),
            None => (Some(rest), ""),
        },
        None => (None, text),
    };
    let path = Path::new("fuzz.ssv");
    let all = cosim::ssp::parse_ssv(body, None, path);
    match cosim::ssp::parse_ssv(body, prefix, path) {
        Ok(kept) => {
            let all = all.expect("parses with a prefix, so without one");
            let expected: Vec<_> = all
                .iter()
                .filter_map(|p| {
                    let name = match prefix {
                        Some(pre) => p.name.strip_prefix(pre)?.to_string(),
                        None => p.name.clone(),
                    };
                    Some((name, p.value.clone()))
                })
                .collect();
            let got: Vec<_> = kept.into_iter().map(|p| (p.name, p.value)).collect();
            assert_eq!(got, expected);
        }
        Err(e) => assert!(e.to_string().contains("fuzz.ssv"), "{e}"),
    }
});
