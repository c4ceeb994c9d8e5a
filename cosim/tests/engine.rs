//! The engine on an FMU it did not write: `stair` (tests/fixtures/stair, C in the manner of
//! the Modelica Reference FMU Stair, compiled here with the system's cc): the run on the
//! grid t_k = t₀ + k·h, its values, and a component's request to terminate ending the run
//! with the results up to its last complete step.

use cosim::master;
use cosim::series::Series;
use cosim::system::open_system;
use std::path::Path;

#[path = "fixtures/run_system.rs"]
mod run_system;
#[path = "fixtures/stair/stair_fmu.rs"]
mod stair;
use run_system::run_system;
use stair::stair_fmu;

/// The run of `settings` over [0, stop] at `step`: its series of stair.y and how it ended.
fn run(fmu: &Path, settings: &[&str], stop: f64, step: f64) -> (Series, Option<master::EarlyEnd>) {
    let opened = open_system(fmu).unwrap();
    run_system(&opened.spec, settings, &["stair.y"], stop, step).unwrap()
}

#[cfg(unix)]
#[test]
fn a_run_is_on_the_grid_and_ends_where_the_fmu_asks() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = stair_fmu(dir.path());
    // y = floor(t) while t < 9 s; the run to 7 s at 0.01 s stays on the grid k·h
    let (series, end) = run(&fmu, &["stair.terminate_at=100"], 7.0, 0.01);
    assert!(end.is_none());
    assert_eq!(series.times.len(), 701);
    for (k, (t, row)) in series.times.iter().zip(&series.rows).enumerate() {
        assert_eq!(*t, k as f64 * 0.01, "t_k = k h, not a sum of steps");
        // the FMU's own clock is t_k + h: floor(t) from it, to within the step's rounding
        assert_eq!(row[0], (t + 1e-9).floor(), "t = {t}");
    }
    // asked to terminate at 9 s: the results up to the last complete step, 8.8 s
    let (series, end) = run(&fmu, &[], 20.0, 0.4);
    let end = end.expect("stair asks to terminate");
    assert_eq!(end.component, "stair");
    assert!(
        (end.time - 8.8).abs() < 1e-9 && end.last_successful_time == Some(9.0),
        "{end:?}"
    );
    assert_eq!(series.times.len(), 23);
    assert!((series.times[22] - 8.8).abs() < 1e-12);
}

/// `fmu` packed again as `out` with its model description passed through `edit`.
#[cfg(unix)]
fn repacked(fmu: &Path, out: &Path, edit: impl Fn(String) -> String) {
    use std::io::{Read, Write};
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut w = zip::ZipWriter::new(std::fs::File::create(out).unwrap());
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).unwrap();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).unwrap();
        if entry.name() == "modelDescription.xml" {
            bytes = edit(String::from_utf8(bytes).unwrap()).into_bytes();
        }
        w.start_file(entry.name(), zip::write::SimpleFileOptions::default())
            .unwrap();
        w.write_all(&bytes).unwrap();
    }
    w.finish().unwrap();
}

#[cfg(unix)]
#[test]
fn a_refused_instantiation_leaves_a_once_per_process_fmu_its_one_instance() {
    use cosim::fmu::Fmu;
    use cosim::instance::Instance;
    let dir = tempfile::tempdir().unwrap();
    let once = dir.path().join("Once.fmu");
    repacked(&stair_fmu(dir.path()), &once, |md| {
        md.replace(
            r#"canBeInstantiatedOnlyOncePerProcess="false""#,
            r#"canBeInstantiatedOnlyOncePerProcess="true""#,
        )
    });
    let fmu = Fmu::open(&once).unwrap();
    assert!(fmu.md.only_once_per_process);
    let e = Instance::new(&fmu, "a\0b").err().unwrap().to_string();
    assert!(e.contains("contains NUL"), "{e}");
    let first = Instance::new(&fmu, "first").unwrap();
    let e = Instance::new(&fmu, "second").err().unwrap().to_string();
    assert!(e.contains("already has an instance"), "{e}");
    drop(first);
    Instance::new(&fmu, "third").unwrap();
}
