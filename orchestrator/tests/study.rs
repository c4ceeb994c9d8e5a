//! The study core on the shipped system: every admissible sample inside the bounds, and
//! the Monte Carlo identical for 1 and 2 jobs.

use orchestrator::master::FmuCache;
use orchestrator::study::{check, default_run, run_study, StudyOptions};
use orchestrator::system::open_system;
use std::path::Path;

#[test]
fn short_study_contains_every_sample_and_is_deterministic() {
    let ssp = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/systems/boom-pumping.ssp");
    assert!(
        ssp.exists(),
        "{} is missing: run scripts/package.sh first",
        ssp.display()
    );
    let opened = open_system(&ssp).unwrap();
    let mut cache = FmuCache::default();
    let mut opts = StudyOptions {
        samples: 12,
        seed: 1,
        run: default_run(&opened.spec, Some(3.0), Some(0.01)),
        jobs: 1,
        overrides: vec![],
    };
    let one = run_study(&opened.spec, &mut cache, &opts, |_| {}).unwrap();
    opts.jobs = 2;
    let two = run_study(&opened.spec, &mut cache, &opts, |_| {}).unwrap();
    assert_eq!(
        one.samples, two.samples,
        "bitwise identical for any number of jobs"
    );
    assert_eq!(one.bounds, two.bounds);
    let c = check(&one).unwrap();
    assert!(c.passed(), "{c:#?}");
    assert!(c.max_sample_norm <= 1.0 + 1e-9 && c.max_sample_norm > 0.0);
    for q in &c.quantities[1..7] {
        assert!(q.coverage > 0.0, "{} coverage {}", q.name, q.coverage);
    }
    // samples differ from each other
    assert_ne!(one.samples[0].rows, one.samples[1].rows);
}
