//! The readers of LIGGGHTS output (orchestrator/src/dem/parse.rs): engine screen/log text
//! line by line, custom dumps and the pipe deck's force table. The first byte picks the
//! reader; errors carry a line number inside the text.
#![no_main]
use dem_excitation::parse::{parse_dump, EngineReader, EngineText, Table};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&which, rest)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(rest) else {
        return;
    };
    let lines = text.lines().count();
    match which % 3 {
        0 => {
            let whole = EngineText::parse(text);
            let mut streamed = EngineText::default();
            let mut reader = EngineReader::default();
            for line in text.lines() {
                reader.feed(&mut streamed, line);
            }
            assert_eq!(format!("{whole:?}"), format!("{streamed:?}"));
            let _ = whole.rayleigh_fraction();
            let _ = whole.max_of("Step");
        }
        1 => match parse_dump(text) {
            Ok(particles) => assert!(particles.iter().all(|p| p.radius.is_finite())),
            Err((line, _)) => assert!(line <= lines.max(1), "line {line} of {lines}"),
        },
        _ => match Table::parse(text) {
            Ok(t) => {
                assert!(t.rows.iter().all(|r| r.len() == t.columns.len()));
                if let Some(c) = t.columns.first() {
                    assert_eq!(t.column(c).unwrap().len(), t.rows.len());
                }
            }
            Err((line, _)) => assert!(line <= lines.max(1), "line {line} of {lines}"),
        },
    }
});
