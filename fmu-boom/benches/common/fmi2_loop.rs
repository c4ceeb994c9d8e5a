//! What the Boom FMU's benchmarks share: the FMI 2.0 stepping loop and the arguments
//! (included by `#[path]`; in a subfolder, so not a bench target of its own).

use fmu_boom::fmi2_entry_points as f2;
use std::time::Instant;

/// The communication step (s).
pub const H: f64 = 0.01;

/// The benchmark's `STEPS REPEATS` arguments (default 3000 and 7).
pub fn steps_and_repeats() -> (usize, usize) {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    (
        args.first().copied().unwrap_or(3000),
        args.get(1).copied().unwrap_or(7),
    )
}

/// Runs `steps` steps of a fresh FMI 2.0 instance of description `guid`: the inputs `ins`
/// set to `values` at initialisation (and before every step if `transfer`), a 10 ms
/// fmi2DoStep, the Real `outputs` read after it (if `transfer`); seconds of the stepping
/// loop.
#[inline(never)]
pub fn run_fmi2(
    guid: &str,
    ins: &[u32],
    values: &[f64],
    outputs: &[u32],
    steps: usize,
    transfer: bool,
) -> f64 {
    use fmi_sys::fmi2::*;
    let mut out = vec![0.0; outputs.len()];
    let guid = std::ffi::CString::new(guid).unwrap();
    unsafe {
        let c = f2::fmi2Instantiate(
            c"bench".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(!c.is_null(), "instantiating {guid:?}");
        assert_eq!(f2::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(f2::fmi2EnterInitializationMode(c), 0);
        assert_eq!(
            f2::fmi2SetReal(c, ins.as_ptr(), ins.len(), values.as_ptr()),
            0
        );
        assert_eq!(f2::fmi2ExitInitializationMode(c), 0);
        let t0 = Instant::now();
        for k in 0..steps {
            if transfer {
                f2::fmi2SetReal(c, ins.as_ptr(), ins.len(), values.as_ptr());
            }
            assert!(f2::fmi2DoStep(c, k as f64 * H, H, 1) <= 1);
            if transfer {
                f2::fmi2GetReal(c, outputs.as_ptr(), outputs.len(), out.as_mut_ptr());
            }
        }
        let s = t0.elapsed().as_secs_f64();
        std::hint::black_box(&out);
        f2::fmi2FreeInstance(c);
        s
    }
}
