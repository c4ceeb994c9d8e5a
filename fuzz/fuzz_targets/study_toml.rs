//! `study.toml` and the option texts it carries (`params`, `param_intervals`, `sweep`):
//! read or refused with a clear error, never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;
use orchestrator::report::StudyConfig;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(cfg) = StudyConfig::parse(text, Path::new("study.toml")) else {
        return;
    };
    let cfg = StudyConfig::default().over(cfg);
    for p in &cfg.params {
        if let Ok(cosim::settings::Setting {
            component: c,
            variable: v,
            ..
        }) = cosim::settings::parse_setting(p)
        {
            assert!(!c.contains('.') && !v.contains('='), "{p}");
        }
    }
    for p in &cfg.param_intervals {
        if let Ok(i) = orchestrator::study::ParamInterval::parse(p) {
            assert!(i.lower <= i.upper);
        }
    }
    if let Some(s) = &cfg.sweep {
        if let Ok(spec) = orchestrator::sweep::SweepSpec::parse(s) {
            let values = spec.values();
            assert_eq!(values.len(), spec.count);
            assert!(values.iter().all(|x| x.is_finite()), "{s}");
        }
    }
});
