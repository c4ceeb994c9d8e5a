//! The master's per-step cost of an FMI 3.0 FMU against the same model as FMI 2.0 (issue
//! 19): the test FMU `Gain` (cosim/tests/fixtures/fmi3/gain.rs, one library exporting both
//! interfaces; 8 inputs, 8 outputs, a state each) in a chain of two instances, y1..y8 of the
//! first into u1..u8 of the second, run for STEPS communication steps (default 10^5) without
//! recording; best of REPEATS runs (default 5) each, the versions alternating. Prints ns per
//! step of each and the ratio. Builds the FMUs with rustc into a temporary folder.
//! Usage: cargo run --release -p cosim --example fmi3_step_cost -- [STEPS] [REPEATS]

use cosim::fmu_cache::FmuCache;
use cosim::master::{self, Algorithm, RunOptions, Simulation};
use cosim::settings::Setting;
use cosim::ssp::{ComponentSpec, ConnectionSpec, SystemSpec};
use std::path::Path;
use std::time::Instant;

// (the Everything builders of the module are the tests')
#[allow(dead_code)]
#[path = "../tests/fixtures/fmi3/fmi3_fmus.rs"]
mod fmi3_fmus;

/// The chain of two instances of `fmu`.
fn chain(fmu: &Path) -> SystemSpec {
    let component = |name: &str| ComponentSpec {
        name: name.into(),
        source: fmu.to_path_buf(),
        parameters: vec![],
    };
    SystemSpec {
        name: "chain".into(),
        components: vec![component("a"), component("b")],
        connections: (1..=8)
            .map(|i| ConnectionSpec {
                from: ("a".into(), format!("y{i}")),
                to: ("b".into(), format!("u{i}")),
            })
            .collect(),
        start_time: None,
        stop_time: None,
        step: None,
        bound_sets: vec![],
    }
}

/// Seconds of one run of `steps` steps of the chain of `fmu`.
fn run_once(fmu: &Path, steps: usize) -> f64 {
    let mut cache = FmuCache::default();
    let settings: Vec<_> = (1..=8)
        .map(|i| Setting::new("a", format!("u{i}"), format!("{}", i as f64 * 0.1)))
        .chain([Setting::new("a", "k", "0.5"), Setting::new("b", "k", "0.5")])
        .collect();
    let mut sim = Simulation::new(&chain(fmu), &mut cache, &settings).expect("the chain");
    let h = 1e-3;
    let opts = RunOptions {
        start: 0.0,
        stop: steps as f64 * h,
        step: h,
        algorithm: Algorithm::Jacobi,
    };
    let t0 = Instant::now();
    let end = master::run(&mut sim, &opts, |_, _| Ok(()), |_, _| {}).expect("the run");
    assert!(end.is_none());
    t0.elapsed().as_secs_f64()
}

fn main() {
    let mut args = std::env::args().skip(1);
    let steps: usize = args.next().map_or(100_000, |s| s.parse().expect("STEPS"));
    let repeats: usize = args.next().map_or(5, |s| s.parse().expect("REPEATS"));
    let dir = tempfile::tempdir().expect("a temporary folder");
    let fmu2 = fmi3_fmus::gain_fmu(dir.path(), 2);
    let fmu3 = fmi3_fmus::gain_fmu(dir.path(), 3);
    let (mut best2, mut best3) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..repeats {
        best2 = best2.min(run_once(&fmu2, steps));
        best3 = best3.min(run_once(&fmu3, steps));
    }
    let ns = |s: f64| s / steps as f64 * 1e9;
    println!(
        "{steps} steps of the 2-instance Gain chain, best of {repeats}: FMI 2.0 {:.0} ns/step, FMI 3.0 {:.0} ns/step, ratio 3.0/2.0 {:.3}",
        ns(best2),
        ns(best3),
        best3 / best2
    );
}
