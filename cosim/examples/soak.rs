//! Soak test: STEPS communication steps of a system (default: the shipped
//! target/systems/boom-pumping.ssp) at its base step, every component's FMU state saved and
//! restored every EVERY steps (the saved states kept until the next save drops them), and
//! the process's resident memory printed at each checkpoint: `step K: rss X MB, peak Y MB`
//! (VmRSS and VmHWM of /proc/self/status).
//!
//! With `--max-growth MB`, exits 1 if the resident memory grows by more than MB between the
//! first and the last checkpoint (memory must stay flat: a leak of one FMU state per save
//! would grow it by the state's size times the saves in between).
//!
//! Usage: soak [--system SSP] [--steps 1000000] [--every 100] [--at 100000,1000000]
//!             [--max-growth MB]        (see scripts/soak.sh)

use cosim::fmu_cache::FmuCache;
use cosim::master::{self, Algorithm, RunOptions, Simulation};
use std::time::Instant;

/// (VmRSS, VmHWM) in MB.
fn memory() -> (f64, f64) {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let field = |name: &str| {
        status
            .lines()
            .find_map(|l| l.strip_prefix(name))
            .and_then(|v| v.split_whitespace().next()?.parse::<f64>().ok())
            .map_or(f64::NAN, |kb| kb / 1024.0)
    };
    (field("VmRSS:"), field("VmHWM:"))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut system = std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../target/systems/boom-pumping.ssp"
    ));
    let (mut steps, mut every) = (1_000_000usize, 100usize);
    let mut at: Vec<usize> = vec![100_000, 1_000_000];
    let mut max_growth: Option<f64> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            "--system" => system = value()?.into(),
            "--steps" => steps = value()?.parse()?,
            "--every" => every = value()?.parse()?,
            "--at" => {
                at = value()?
                    .split(',')
                    .map(str::parse)
                    .collect::<Result<_, _>>()?
            }
            "--max-growth" => max_growth = Some(value()?.parse()?),
            other => return Err(format!("unknown argument {other}").into()),
        }
    }
    if every == 0 || at.is_empty() || at.iter().any(|&k| k == 0 || k > steps) {
        return Err("--every must be positive and every --at step within 1..=--steps".into());
    }
    let opened = cosim::system::open_system(&system)?;
    let spec = &opened.spec;
    let mut cache = FmuCache::default();
    let mut sim = Simulation::new(spec, &mut cache, &[])?;
    let step = spec.step.unwrap_or(0.01);
    let opts = RunOptions {
        start: 0.0,
        stop: steps as f64 * step,
        step,
        algorithm: Algorithm::Jacobi,
    };
    sim.initialize(opts.start, Some(opts.stop))?;
    let started = Instant::now();
    let mut saved = None;
    let mut checkpoints = Vec::new();
    for k in 0..steps {
        let t = k as f64 * step;
        if k % every == 0 {
            let states = sim.save_states()?;
            sim.restore_states(&states, t)?;
            saved = Some(states); // the previous states are dropped (freed) here
        }
        if let Some(end) = master::advance(&mut sim, &opts, k..k + 1, |_, _| Ok(()), |_, _| {})? {
            return Err(end.note().into());
        }
        if at.contains(&(k + 1)) {
            let (rss, peak) = memory();
            println!(
                "step {}: rss {rss:.1} MB, peak {peak:.1} MB ({:.1} s, {:.2} us per step)",
                k + 1,
                started.elapsed().as_secs_f64(),
                started.elapsed().as_secs_f64() * 1e6 / (k + 1) as f64
            );
            checkpoints.push(rss);
        }
    }
    drop(saved);
    sim.terminate()?;
    if let (Some(limit), Some(first), Some(last)) =
        (max_growth, checkpoints.first(), checkpoints.last())
    {
        let growth = last - first;
        if growth > limit {
            eprintln!("soak: resident memory grew by {growth:.1} MB (more than {limit} MB) between the first and the last checkpoint");
            std::process::exit(1);
        }
        println!("soak: resident memory grew by {growth:.1} MB between the checkpoints (limit {limit} MB)");
    }
    Ok(())
}
