//! Runs any system (`.ssp`, `.ssd` beside its FMUs) or single FMU with cosim's master and
//! prints the recorded outputs as CSV on stdout: the engine's whole API in one page.
//!
//! Usage: `cargo run -p cosim --example run -- SYSTEM [STOP [STEP]] [component.variable ...]`
//! (default: the system's stop time and step, every output). For example, after
//! `bash scripts/package.sh`:
//!
//! `cargo run --release -p cosim --example run -- target/systems/boom-pumping.ssp 10 0.01 boom.tip_mid boom.tip_upper`

use cosim::fmu_cache::FmuCache;
use cosim::master::{self, Algorithm, RunOptions, Simulation};
use cosim::series::Series;
use cosim::system::open_system;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        return Err("usage: run SYSTEM [STOP [STEP]] [component.variable ...]".into());
    };
    let numbers: Vec<f64> = args[1..].iter().map_while(|a| a.parse().ok()).collect();
    let names: Vec<String> = args[1 + numbers.len()..].to_vec();
    // open the system and load each FMU once (checked: binary, symbols, model description)
    let opened = open_system(std::path::Path::new(path))?;
    let spec = &opened.spec;
    let mut cache = FmuCache::default();
    cache.preload(spec)?;
    // instantiate every component with its parameter bindings (no settings on top here)
    let mut sim = Simulation::from_loaded(spec, &cache, &[])?;
    let run = RunOptions {
        start: spec.start_time.unwrap_or(0.0),
        stop: numbers
            .first()
            .copied()
            .or(spec.stop_time)
            .ok_or("no stop time")?,
        step: numbers
            .get(1)
            .copied()
            .or(spec.step)
            .ok_or("no communication step")?,
        algorithm: Algorithm::Jacobi,
    };
    let names = if names.is_empty() {
        sim.all_outputs().iter().map(|p| p.header.clone()).collect()
    } else {
        names
    };
    let plan = sim.plan_for(&names)?;
    let mut series = Series::new(names);
    let end = master::run(
        &mut sim,
        &run,
        |t, sim| series.record(t, sim, &plan),
        |_, _| {},
    )?;
    if let Some(end) = end {
        eprintln!("note: {}", end.note());
    }
    print!("{}", series.to_csv());
    Ok(())
}
