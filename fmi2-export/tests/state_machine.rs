//! The FMI layer through its C entry points, with a toy model: calling sequence, setter
//! rules, logging, FMU state copies and panic catching.

use fmi2_export::export_fmu;
use fmi2_export::ffi::*;
use fmu_export::*;
use std::ffi::{c_char, c_void, CStr};
use std::sync::Mutex;

const VR_P: u32 = 1;
const VR_U: u32 = 2;
const VR_Y: u32 = 3;

static VARS: &[VariableInfo] = &[
    VariableInfo {
        name: "p",
        vr: VR_P,
        kind: Kind::Real,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Initial::Exact,
        start: Start::Real(2.0),
        min: Some(0.0),
        max: None,
    },
    VariableInfo {
        name: "u",
        vr: VR_U,
        kind: Kind::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: Initial::Exact,
        start: Start::Real(0.0),
        min: None,
        max: None,
    },
    VariableInfo {
        name: "y",
        vr: VR_Y,
        kind: Kind::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: Initial::Calculated,
        start: Start::None,
        min: None,
        max: None,
    },
];

/// y(t+h) = y(t) + p u h; panics when u = 13, fails when u = 7. Counted in [`ALIVE`].
struct Toy {
    y: f64,
}

thread_local! {
    /// Toys alive on this thread (a test's instances live on its thread).
    static ALIVE: std::cell::Cell<isize> = const { std::cell::Cell::new(0) };
}

impl Clone for Toy {
    fn clone(&self) -> Self {
        ALIVE.set(ALIVE.get() + 1);
        Toy { y: self.y }
    }
}

impl Drop for Toy {
    fn drop(&mut self) {
        ALIVE.set(ALIVE.get() - 1);
    }
}

impl Model for Toy {
    const MODEL_IDENTIFIER: &'static str = "Toy";
    const GUID: &'static str = "{toy}";
    fn variables() -> &'static [VariableInfo] {
        VARS
    }
    fn new(_: &Context) -> Result<Self, String> {
        ALIVE.set(ALIVE.get() + 1);
        Ok(Toy { y: 0.0 })
    }
    fn initialize(&mut self, store: &mut Store, _e: &Experiment) -> Result<(), String> {
        if store.real(VR_P) > 100.0 {
            return Err(format!("p = {} is refused by the toy", store.real(VR_P)));
        }
        self.y = store.real(VR_P);
        store.set_real(VR_Y, self.y);
        Ok(())
    }
    fn do_step(&mut self, store: &mut Store, _t: f64, h: f64) -> Result<(), String> {
        let u = store.real(VR_U);
        if u == 13.0 {
            panic!("toy panics on u = 13");
        }
        if u == 7.0 {
            return Err(format!("u = {u} is refused by the toy"));
        }
        self.y += store.real(VR_P) * u * h;
        store.set_real(VR_Y, self.y);
        Ok(())
    }
}

export_fmu!(Toy);
use fmi2_entry_points::*;

static LOG: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// Receives the logger's fixed arguments (the layer passes no varargs, so a non-variadic
/// function is ABI-compatible on the platforms we build for).
extern "C" fn capture(
    _env: *mut c_void,
    _name: *const c_char,
    status: fmi2Status,
    _cat: *const c_char,
    msg: *const c_char,
) {
    let msg = unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .replace("%%", "%");
    LOG.lock().unwrap().push(format!("[{status}] {msg}"));
}

fn callbacks() -> fmi2CallbackFunctions {
    type Variadic = unsafe extern "C" fn(
        *mut c_void,
        *const c_char,
        fmi2Status,
        *const c_char,
        *const c_char,
        ...
    );
    fmi2CallbackFunctions {
        logger: Some(unsafe {
            std::mem::transmute::<
                extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char),
                Variadic,
            >(capture)
        }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

fn logged_since(n: usize) -> Vec<String> {
    LOG.lock().unwrap()[n..].to_vec()
}

fn log_len() -> usize {
    LOG.lock().unwrap().len()
}

fn new_instance(cb: &fmi2CallbackFunctions) -> fmi2Component {
    let c = unsafe {
        fmi2Instantiate(
            c"toy".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            c"{toy}".as_ptr(),
            std::ptr::null(),
            cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    c
}

fn set(c: fmi2Component, vr: u32, x: f64) -> fmi2Status {
    unsafe { fmi2SetReal(c, &vr, 1, &x) }
}

fn get(c: fmi2Component, vr: u32) -> f64 {
    let mut x = f64::NAN;
    assert_eq!(unsafe { fmi2GetReal(c, &vr, 1, &mut x) }, fmi2Status_fmi2OK);
    x
}

fn initialise(c: fmi2Component) {
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status_fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status_fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status_fmi2OK);
    }
}

#[test]
fn wrong_guid_or_type_gives_null_and_a_message() {
    let cb = callbacks();
    let n = log_len();
    let c = unsafe {
        fmi2Instantiate(
            c"toy".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            c"{other}".as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(c.is_null());
    let c = unsafe {
        fmi2Instantiate(
            c"toy".as_ptr(),
            fmi2Type_fmi2ModelExchange,
            c"{toy}".as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(c.is_null());
    let log = logged_since(n);
    assert!(
        log.iter()
            .any(|m| m.contains("fmuGUID") && m.contains("{other}")),
        "{log:?}"
    );
    assert!(
        log.iter().any(|m| m.contains("only co-simulation")),
        "{log:?}"
    );
}

#[test]
fn calling_sequence_is_enforced() {
    let cb = callbacks();
    let c = new_instance(&cb);
    let n = log_len();
    assert_eq!(unsafe { fmi2DoStep(c, 0.0, 0.1, 1) }, fmi2Status_fmi2Error);
    let log = logged_since(n);
    assert!(
        log.iter()
            .any(|m| m.contains("fmi2DoStep: not allowed in state Instantiated")),
        "{log:?}"
    );
    assert_eq!(
        unsafe { fmi2ExitInitializationMode(c) },
        fmi2Status_fmi2Error
    );
    initialise(c);
    assert_eq!(get(c, VR_Y), 2.0);
    assert_eq!(set(c, VR_U, 1.0), fmi2Status_fmi2OK);
    assert_eq!(unsafe { fmi2DoStep(c, 0.0, 0.5, 1) }, fmi2Status_fmi2OK);
    assert_eq!(get(c, VR_Y), 3.0);
    // a step from the wrong time is refused
    assert_eq!(unsafe { fmi2DoStep(c, 0.0, 0.5, 1) }, fmi2Status_fmi2Error);
    assert_eq!(unsafe { fmi2DoStep(c, 0.5, -0.1, 1) }, fmi2Status_fmi2Error);
    assert_eq!(unsafe { fmi2Terminate(c) }, fmi2Status_fmi2OK);
    assert_eq!(unsafe { fmi2DoStep(c, 0.5, 0.5, 1) }, fmi2Status_fmi2Error);
    assert_eq!(unsafe { fmi2Reset(c) }, fmi2Status_fmi2OK);
    initialise(c);
    assert_eq!(get(c, VR_Y), 2.0, "reset restores start values");
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn setter_rules_limits_and_unknown_references() {
    let cb = callbacks();
    let c = new_instance(&cb);
    let n = log_len();
    assert_eq!(
        set(c, VR_Y, 1.0),
        fmi2Status_fmi2Error,
        "output is not settable"
    );
    assert_eq!(set(c, 99, 1.0), fmi2Status_fmi2Error);
    assert_eq!(
        set(c, VR_P, -1.0),
        fmi2Status_fmi2Error,
        "below declared min"
    );
    assert_eq!(set(c, VR_U, f64::NAN), fmi2Status_fmi2Error);
    let log = logged_since(n);
    for want in [
        "variable y",
        "unknown Real value reference 99",
        "p = -1 is outside",
        "u = NaN is not finite",
    ] {
        assert!(
            log.iter().any(|m| m.contains(want)),
            "missing {want:?} in {log:?}"
        );
    }
    assert_eq!(set(c, VR_P, 4.0), fmi2Status_fmi2OK);
    initialise(c);
    assert_eq!(get(c, VR_Y), 4.0);
    assert_eq!(
        set(c, VR_P, 5.0),
        fmi2Status_fmi2Error,
        "fixed parameter after initialisation"
    );
    assert_eq!(
        set(c, VR_U, 5.0),
        fmi2Status_fmi2OK,
        "input after initialisation"
    );
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn fmu_state_round_trip() {
    let cb = callbacks();
    let c = new_instance(&cb);
    initialise(c);
    set(c, VR_U, 1.0);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(c, &mut s) }, fmi2Status_fmi2OK);
    unsafe { fmi2DoStep(c, 0.0, 1.0, 1) };
    assert_eq!(get(c, VR_Y), 4.0);
    assert_eq!(unsafe { fmi2SetFMUstate(c, s) }, fmi2Status_fmi2OK);
    assert_eq!(get(c, VR_Y), 2.0);
    assert_eq!(
        unsafe { fmi2DoStep(c, 0.0, 1.0, 1) },
        fmi2Status_fmi2OK,
        "time restored too"
    );
    assert_eq!(get(c, VR_Y), 4.0);
    assert_eq!(unsafe { fmi2FreeFMUstate(c, &mut s) }, fmi2Status_fmi2OK);
    assert!(s.is_null());
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn model_error_enters_error_state_and_reset_recovers() {
    let cb = callbacks();
    let c = new_instance(&cb);
    initialise(c);
    set(c, VR_U, 7.0);
    let n = log_len();
    assert_eq!(unsafe { fmi2DoStep(c, 0.0, 1.0, 1) }, fmi2Status_fmi2Error);
    assert!(logged_since(n)
        .iter()
        .any(|m| m.contains("u = 7 is refused")));
    assert_eq!(
        unsafe { fmi2DoStep(c, 0.0, 1.0, 1) },
        fmi2Status_fmi2Error,
        "error state"
    );
    assert_eq!(get(c, VR_Y), 2.0, "get allowed in error state");
    assert_eq!(unsafe { fmi2Reset(c) }, fmi2Status_fmi2OK);
    initialise(c);
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn panic_is_caught_and_reported_as_fatal() {
    let cb = callbacks();
    let c = new_instance(&cb);
    initialise(c);
    set(c, VR_U, 13.0);
    let n = log_len();
    assert_eq!(unsafe { fmi2DoStep(c, 0.0, 1.0, 1) }, fmi2Status_fmi2Fatal);
    let log = logged_since(n);
    assert!(
        log.iter()
            .any(|m| m.contains("panic") && m.contains("toy panics on u = 13")),
        "{log:?}"
    );
    let mut y = 0.0;
    assert_eq!(
        unsafe { fmi2GetReal(c, &VR_Y, 1, &mut y) },
        fmi2Status_fmi2Error,
        "only free after fatal"
    );
    assert_eq!(unsafe { fmi2Reset(c) }, fmi2Status_fmi2Error);
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn instances_are_independent_across_threads() {
    let handles: Vec<_> = (0..4)
        .map(|k| {
            std::thread::spawn(move || {
                let cb = callbacks();
                let c = new_instance(&cb);
                initialise(c);
                set(c, VR_U, k as f64);
                let mut t = 0.0;
                for _ in 0..1000 {
                    assert_eq!(unsafe { fmi2DoStep(c, t, 0.001, 1) }, fmi2Status_fmi2OK);
                    t += 0.001;
                }
                let y = get(c, VR_Y);
                unsafe { fmi2FreeInstance(c) };
                y
            })
        })
        .collect();
    for (k, h) in handles.into_iter().enumerate() {
        let y = h.join().unwrap();
        assert!(
            (y - (2.0 + 2.0 * k as f64)).abs() < 1e-9,
            "instance {k}: {y}"
        );
    }
}

#[test]
fn a_failed_read_during_initialisation_can_be_corrected() {
    let cb = callbacks();
    let c = new_instance(&cb);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status_fmi2OK);
    }
    assert_eq!(set(c, VR_P, 200.0), fmi2Status_fmi2OK);
    let mut y = 0.0;
    assert_eq!(
        unsafe { fmi2GetReal(c, &VR_Y, 1, &mut y) },
        fmi2Status_fmi2Error
    );
    assert_eq!(
        set(c, VR_P, 3.0),
        fmi2Status_fmi2OK,
        "still in initialisation mode"
    );
    assert_eq!(unsafe { fmi2ExitInitializationMode(c) }, fmi2Status_fmi2OK);
    assert_eq!(get(c, VR_Y), 3.0);
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn set_debug_logging_with_null_categories_is_refused() {
    let cb = callbacks();
    let c = new_instance(&cb);
    assert_eq!(
        unsafe { fmi2SetDebugLogging(c, 1, 2, std::ptr::null()) },
        fmi2Status_fmi2Error
    );
    assert_eq!(
        unsafe { fmi2SetDebugLogging(c, 1, 0, std::ptr::null()) },
        fmi2Status_fmi2OK
    );
    unsafe { fmi2FreeInstance(c) };
}

/// "If the environment tries to compute past stopTime, the FMU has to return fmi2Error"
/// (FMI 2.0, fmi2SetupExperiment): refused and nothing changed; a step that ends at the
/// stop time (within rounding) is taken.
#[test]
fn a_step_past_the_stop_time_is_refused() {
    let cb = callbacks();
    let c = new_instance(&cb);
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 0.3),
            fmi2Status_fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status_fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status_fmi2OK);
        let n = log_len();
        assert_eq!(fmi2DoStep(c, 0.0, 0.2, 1), fmi2Status_fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.2, 0.2, 1), fmi2Status_fmi2Error);
        assert!(logged_since(n)
            .iter()
            .any(|m| m.contains("ends past the stopTime 0.3 s")));
        // 0.2 + 0.1 is 0.30000000000000004: at the stop time within rounding
        assert_eq!(fmi2DoStep(c, 0.2, 0.1, 1), fmi2Status_fmi2OK);
        fmi2FreeInstance(c);
    }
}

/// fmi2FreeInstance frees the FMU states the importer did not, and a pointer that is no
/// live state of the instance is an fmi2Error, never read nor freed (the 3.0 layer's
/// fuzzing found both; the two layers share the code).
#[test]
fn free_instance_frees_its_states_and_stale_states_are_refused() {
    let cb = callbacks();
    let c = new_instance(&cb);
    let get_state = |c| {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(c, &mut s) }, fmi2Status_fmi2OK);
        s
    };
    let (mut s1, _s2) = (get_state(c), get_state(c));
    assert_eq!(ALIVE.get(), 3);
    let mut stale = s1;
    unsafe {
        assert_eq!(fmi2FreeFMUstate(c, &mut s1), fmi2Status_fmi2OK);
        assert!(s1.is_null());
        assert_eq!(fmi2SetFMUstate(c, stale), fmi2Status_fmi2Error);
        assert_eq!(fmi2FreeFMUstate(c, &mut stale), fmi2Status_fmi2Error);
        fmi2FreeInstance(c);
    }
    assert_eq!(ALIVE.get(), 0, "FMU states outlived their instance");
}
