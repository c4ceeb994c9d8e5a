//! What recording costs: STEPS communication steps of the shipped system (default 10^4)
//! without recording, then recording every output (126 columns) into a result CSV as
//! `boomsim run` does (sampled with one fmi2GetReal per component, streamed through a
//! buffer, numbers by zmij). Best of REPEATS runs each; prints µs per step and the share of
//! the run recording takes. Usage: record_cost [STEPS] [REPEATS] (see scripts/bench_output.sh)

use cosim::fmu_cache::FmuCache;
use cosim::master::{self, Algorithm, RunOptions, Simulation};
use cosim::recording::CsvRecorder;
use std::time::Instant;

#[repr(C)]
struct Timeval {
    sec: i64,
    usec: i64,
}

#[repr(C)]
struct Rusage {
    user: Timeval,
    system: Timeval,
    rest: [i64; 14],
}

extern "C" {
    fn getrusage(who: i32, usage: *mut Rusage) -> i32;
}

/// CPU time (user + system, s) of this process so far, every thread included (also the
/// CSV writer's after it ended): getrusage(RUSAGE_SELF), which a busy machine does not
/// inflate as it does wall time.
fn cpu_seconds() -> f64 {
    let mut u = Rusage {
        user: Timeval { sec: 0, usec: 0 },
        system: Timeval { sec: 0, usec: 0 },
        rest: [0; 14],
    };
    // SAFETY: RUSAGE_SELF (0) and a struct rusage of Linux x86-64's layout.
    if unsafe { getrusage(0, &mut u) } != 0 {
        return f64::NAN;
    }
    let t = |v: &Timeval| v.sec as f64 + v.usec as f64 * 1e-6;
    t(&u.user) + t(&u.system)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let steps: usize = args.next().map_or(Ok(10_000), |s| s.parse())?;
    let repeats: usize = args.next().map_or(Ok(5), |s| s.parse())?;
    let system = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../target/systems/boom-pumping.ssp"
    );
    let opened = cosim::system::open_system(std::path::Path::new(system))?;
    let mut cache = FmuCache::default();
    cache.preload(&opened.spec)?;
    let step = opened.spec.step.unwrap_or(0.01);
    let opts = RunOptions {
        start: 0.0,
        stop: steps as f64 * step,
        step,
        algorithm: Algorithm::Jacobi,
    };
    let dir = tempfile::tempdir()?;
    let out = dir.path().join("all.csv");
    // 0: no recording, 1: recording into the CSV, 2: sampling only (no formatting)
    let mut best = [f64::INFINITY; 3];
    let mut best_cpu = [f64::INFINITY; 3];
    let mut columns = 0;
    for _ in 0..repeats {
        for (mode, best) in best.iter_mut().enumerate() {
            let mut sim = Simulation::from_loaded(&opened.spec, &cache, &[])?;
            let probes = sim.all_outputs();
            columns = probes.len();
            let started = Instant::now();
            let cpu = cpu_seconds();
            if mode == 0 {
                master::run(&mut sim, &opts, |_, _| Ok(()), |_, _| {})?;
            } else if mode == 2 {
                let plan = sim.sample_plan(&probes);
                let mut row = Vec::with_capacity(columns);
                let mut sum = 0.0;
                master::run(
                    &mut sim,
                    &opts,
                    |_, sim| {
                        row.clear();
                        sim.sample_with(&plan, &mut row)?;
                        sum += row[0];
                        Ok(())
                    },
                    |_, _| {},
                )?;
                std::hint::black_box(sum);
            } else {
                let mut csv = CsvRecorder::create(&sim, &probes, &out)?;
                master::run(&mut sim, &opts, |t, sim| csv.record(t, sim), |_, _| {})?;
                csv.finish()?;
            }
            *best = best.min(started.elapsed().as_secs_f64() * 1e6 / steps as f64);
            best_cpu[mode] = best_cpu[mode].min((cpu_seconds() - cpu) * 1e6 / steps as f64);
        }
    }
    let size = std::fs::metadata(&out)?.len() as f64 / 1e6;
    println!("{steps} steps of {system}, best of {repeats} (wall / CPU of all threads):");
    println!(
        "  without recording:            {:7.2} / {:7.2} us per step",
        best[0], best_cpu[0]
    );
    println!(
        "  recording all {columns} outputs:    {:7.2} / {:7.2} us per step ({size:.1} MB CSV)",
        best[1], best_cpu[1]
    );
    println!(
        "  of which reading the values:  {:7.2} / {:7.2} us per step",
        best[2] - best[0],
        best_cpu[2] - best_cpu[0]
    );
    println!(
        "  recording costs {:.1} % (wall) / {:.1} % (CPU) of the run without it",
        100.0 * (best[1] - best[0]) / best[0],
        100.0 * (best_cpu[1] - best_cpu[0]) / best_cpu[0]
    );
    Ok(())
}
