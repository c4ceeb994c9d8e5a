//! The PipelineForce force table (`time,F2..F7[,run]` CSV with `# key = value` comments):
//! read or refused with a message naming the file; a table read gives finite intervals
//! with non-negative radii at any finite time.
#![no_main]
use libfuzzer_sys::fuzz_target;
use pipeline_force_model::table::ForceTable;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let _ = pipeline_force_model::table::table_parameters(text);
    for periodic in [false, true] {
        match ForceTable::parse(text, "fuzz.csv", 0.1, periodic) {
            Ok(table) => {
                assert!(table.runs() >= 1);
                for t in [-1e300, -1.0, 0.0, 0.37, 1.0, 1e3, 1e300] {
                    let (mid, rad) = table.interval(t);
                    for j in 0..mid.len() {
                        assert!(mid[j].is_finite() && rad[j].is_finite(), "t = {t}");
                        assert!(rad[j] >= 0.0, "t = {t}: radius {}", rad[j]);
                    }
                }
            }
            Err(e) => assert!(e.contains("fuzz.csv"), "{e}"),
        }
    }
});
