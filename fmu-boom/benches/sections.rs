//! Cost of one communication step of the Boom FMU against the boom's number of sections:
//! the same library instantiated with each section count's description (its guid), called
//! through its FMI 2.0 C entry points as an importer would, release build.
//!
//! A step sets the 5 N bend inputs (one fmi2SetReal), does a 10 ms fmi2DoStep with the
//! bounds on and reads the 9 (N + 1) + 4 Real outputs (one fmi2GetReal); also the doStep
//! alone. The counts alternate, best of several repetitions.
//!
//! Run: `cargo bench -p fmu-boom --bench sections [-- STEPS REPEATS]`. Prints µs per step
//! for N = 3 … 7. A figure to record, not a test: nothing fails on wall time.

#[path = "common/fmi2_loop.rs"]
mod fmi2_loop;

use fmu_boom::variables::vr;

/// The guid of the description for `n` sections.
fn guid(n: usize) -> &'static str {
    match n {
        3 => fmu_boom::sections::s3::GUID,
        4 => fmu_boom::sections::s4::GUID,
        5 => fmu_boom::sections::s5::GUID,
        6 => fmu_boom::variables::GUID,
        7 => fmu_boom::sections::s7::GUID,
        _ => unreachable!("3 to 7 sections"),
    }
}

/// The value references `first`, `first + 1`, … of `count` elements.
fn run_of(first: u32, count: usize) -> Vec<u32> {
    (first..first + count as u32).collect()
}

/// Runs `steps` steps of a fresh instance of `n` sections; seconds of the stepping loop.
fn run(n: usize, steps: usize, transfer: bool) -> f64 {
    let ins: Vec<u32> = [vr::F_MID, vr::F_RAD, vr::DIR_X, vr::DIR_Z, vr::F_SAMPLE]
        .iter()
        .flat_map(|a| run_of(a[0], n))
        .collect();
    // 1–N kN midpoints, 10 % radii, straight down, the midpoint as the sample
    let mid: Vec<f64> = (0..n).map(|b| 1000.0 * (n - b) as f64).collect();
    let rad: Vec<f64> = mid.iter().map(|m| 0.1 * m).collect();
    let values = [mid.clone(), rad, vec![0.0; n], vec![-1.0; n], mid].concat();
    let mut outputs: Vec<u32> = [
        vr::THETA_MID,
        vr::THETA_LOWER,
        vr::THETA_UPPER,
        vr::THETA_SAMPLE,
        vr::OFFSET_MID,
        vr::OFFSET_LOWER,
        vr::OFFSET_UPPER,
        vr::OFFSET_SAMPLE,
        vr::SECTION_ANGLE,
    ]
    .iter()
    .flat_map(|a| run_of(a[0], n + 1))
    .collect();
    outputs.extend([vr::TIP_MID, vr::TIP_LOWER, vr::TIP_UPPER, vr::TIP_SAMPLE]);
    fmi2_loop::run_fmi2(guid(n), &ins, &values, &outputs, steps, transfer)
}

fn main() {
    let (steps, repeats) = fmi2_loop::steps_and_repeats();
    for transfer in [true, false] {
        let mut best = [f64::INFINITY; 5];
        for _ in 0..repeats {
            for (b, n) in best.iter_mut().zip(3..=7) {
                *b = b.min(run(n, steps, transfer));
            }
        }
        let cells: Vec<String> = best
            .iter()
            .zip(3..=7)
            .map(|(s, n)| format!("N = {n}: {:.3}", s * 1e6 / steps as f64))
            .collect();
        println!(
            "{} (µs/step, {steps} steps of 10 ms, bounds on, best of {repeats}): {}",
            if transfer {
                "set inputs + doStep + get outputs"
            } else {
                "doStep alone"
            },
            cells.join(", ")
        );
    }
}
