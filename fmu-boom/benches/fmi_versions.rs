//! Cost of one communication step of the Boom FMU through FMI 3.0 against FMI 2.0: the same
//! library, the same model and inputs, called through its C entry points as an importer
//! would (the rlib's `fmi2_entry_points` and `fmi3_entry_points`), release build.
//!
//! A step is what a master does per communication point: set the 30 bend inputs (2.0: one
//! fmi2SetReal of 30 references; 3.0: one fmi3SetFloat64 of the five arrays), fmi2DoStep /
//! fmi3DoStep of 10 ms with the bounds on, and read every Float64 output (2.0: one
//! fmi2GetReal of 67 references; 3.0: one fmi3GetFloat64 of the 13 output variables).
//! Also the doStep alone. The two versions alternate, best of several repetitions.
//!
//! Run: `cargo bench -p fmu-boom --bench fmi_versions [-- STEPS REPEATS]`. Prints µs per step
//! and the ratio 3.0 / 2.0. A figure to record, not a test: nothing fails on wall time.

use fmu_boom::variables::{vr, GUID};
use fmu_boom::variables3::VARIABLES3;
#[path = "common/fmi2_loop.rs"]
mod fmi2_loop;

use fmi2_loop::H;
use fmu_boom::fmi3_entry_points as f3;
use std::time::Instant;

/// Value references of the 2.0 bend inputs (F_mid, F_rad, dir_x, dir_z, F_sample by bend).
fn inputs2() -> Vec<u32> {
    [vr::F_MID, vr::F_RAD, vr::DIR_X, vr::DIR_Z, vr::F_SAMPLE].concat()
}

/// The values set every step: 1–6 kN midpoints, 10 % radii, straight down, the midpoint as
/// the sample.
fn input_values() -> Vec<f64> {
    let mid: Vec<f64> = (0..6).map(|b| 1000.0 * (6 - b) as f64).collect();
    let rad: Vec<f64> = mid.iter().map(|m| 0.1 * m).collect();
    [mid.clone(), rad, vec![0.0; 6], vec![-1.0; 6], mid].concat()
}

/// The 3.0 variables of a causality, as (value references, value count).
fn refs3(names: &[&str]) -> (Vec<u32>, usize) {
    let vars: Vec<_> = names
        .iter()
        .map(|n| {
            VARIABLES3
                .iter()
                .find(|v| v.name == *n)
                .expect("a 3.0 variable")
        })
        .collect();
    (
        vars.iter().map(|v| v.vr).collect(),
        vars.iter().map(|v| v.elements.len()).sum(),
    )
}

const OUTPUTS3: [&str; 13] = [
    "theta_mid",
    "theta_lower",
    "theta_upper",
    "theta_sample",
    "offset_mid",
    "offset_lower",
    "offset_upper",
    "offset_sample",
    "tip_mid",
    "tip_lower",
    "tip_upper",
    "tip_sample",
    "section_angle",
];

/// Runs `steps` steps of a fresh FMI 2.0 instance; seconds of the stepping loop.
fn run2(steps: usize, transfer: bool) -> f64 {
    let outputs: Vec<u32> = [
        &vr::THETA_MID[..],
        &vr::THETA_LOWER,
        &vr::THETA_UPPER,
        &vr::THETA_SAMPLE,
        &vr::OFFSET_MID,
        &vr::OFFSET_LOWER,
        &vr::OFFSET_UPPER,
        &vr::OFFSET_SAMPLE,
        &[vr::TIP_MID, vr::TIP_LOWER, vr::TIP_UPPER, vr::TIP_SAMPLE],
        &vr::SECTION_ANGLE,
    ]
    .concat();
    let (ins, values) = (inputs2(), input_values());
    fmi2_loop::run_fmi2(GUID, &ins, &values, &outputs, steps, transfer)
}

/// As [`run2`], through FMI 3.0.
#[inline(never)]
fn run3(steps: usize, transfer: bool) -> f64 {
    let (ins, n_in) = refs3(&["F_mid", "F_rad", "dir_x", "dir_z", "F_sample"]);
    let (outs, n_out) = refs3(&OUTPUTS3);
    let values = input_values();
    assert_eq!(values.len(), n_in);
    let mut out = vec![0.0; n_out];
    let token = std::ffi::CString::new(GUID).unwrap();
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    unsafe {
        let c = f3::fmi3InstantiateCoSimulation(
            c"bench".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        assert_eq!(
            f3::fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            0
        );
        assert_eq!(
            f3::fmi3SetFloat64(c, ins.as_ptr(), ins.len(), values.as_ptr(), n_in),
            0
        );
        assert_eq!(f3::fmi3ExitInitializationMode(c), 0);
        let t0 = Instant::now();
        for k in 0..steps {
            if transfer {
                f3::fmi3SetFloat64(c, ins.as_ptr(), ins.len(), values.as_ptr(), n_in);
            }
            let s = f3::fmi3DoStep(
                c,
                k as f64 * H,
                H,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            );
            assert!(s <= 1);
            if transfer {
                f3::fmi3GetFloat64(c, outs.as_ptr(), outs.len(), out.as_mut_ptr(), n_out);
            }
        }
        let s = t0.elapsed().as_secs_f64();
        std::hint::black_box(&out);
        f3::fmi3FreeInstance(c);
        s
    }
}

fn main() {
    let (steps, repeats) = fmi2_loop::steps_and_repeats();
    for transfer in [true, false] {
        let (mut best2, mut best3) = (f64::INFINITY, f64::INFINITY);
        for _ in 0..repeats {
            best2 = best2.min(run2(steps, transfer));
            best3 = best3.min(run3(steps, transfer));
        }
        let per = |s: f64| s * 1e6 / steps as f64;
        println!(
            "{}: FMI 2.0 {:.3} µs/step, FMI 3.0 {:.3} µs/step, 3.0 / 2.0 = {:.4} ({steps} steps of 10 ms, bounds on, best of {repeats})",
            if transfer { "set inputs + doStep + get outputs" } else { "doStep alone" },
            per(best2),
            per(best3),
            best3 / best2
        );
    }
}
