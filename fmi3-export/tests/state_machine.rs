//! The FMI 3.0 layer through its C entry points, with a toy model: the calling sequence,
//! arrays and their value counts, the setter rules, logging (and its absence with
//! `loggingOn = false`), FMU state copies (and their lifetime), the stop time, the
//! out-arguments of fmi3DoStep and panic catching.

use fmi3_export::ffi::*;
use fmi3_export::{export_fmu3, Variable3};
use fmu_export::{
    Causality, Context, Experiment, Initial, Kind, Model, Start, Store, Variability, VariableInfo,
};
use std::cell::Cell;
use std::ffi::{c_char, c_void, CStr};
use std::sync::Mutex;

const VR_P: u32 = 1;
const VR_A1: u32 = 2;
const VR_A2: u32 = 3;
const VR_Y: u32 = 4;
const VR_ON: u32 = 5;
const VR_TOKEN: &CStr = c"{toy3}";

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
        name: "a[1]",
        vr: VR_A1,
        kind: Kind::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: Initial::Exact,
        start: Start::Real(0.0),
        min: None,
        max: None,
    },
    VariableInfo {
        name: "a[2]",
        vr: VR_A2,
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
    VariableInfo {
        name: "on",
        vr: VR_ON,
        kind: Kind::Boolean,
        causality: Causality::Parameter,
        variability: Variability::Tunable,
        initial: Initial::Exact,
        start: Start::Boolean(true),
        min: None,
        max: None,
    },
];

/// The 3.0 view: `a` is the array of `a[1]`, `a[2]`.
static VARS3: &[Variable3] = &[
    Variable3 {
        name: "time",
        vr: 0,
        kind: Kind::Real,
        elements: &[],
    },
    Variable3 {
        name: "p",
        vr: VR_P,
        kind: Kind::Real,
        elements: &[VR_P],
    },
    Variable3 {
        name: "a",
        vr: VR_A1,
        kind: Kind::Real,
        elements: &[VR_A1, VR_A2],
    },
    Variable3 {
        name: "y",
        vr: VR_Y,
        kind: Kind::Real,
        elements: &[VR_Y],
    },
    Variable3 {
        name: "on",
        vr: VR_ON,
        kind: Kind::Boolean,
        elements: &[VR_ON],
    },
];

/// y(t+h) = y(t) + p (a1 + 2 a2) h while `on`; panics when a1 = 13, fails when a1 = 7,
/// warns when y > 100. Every toy alive is counted in [`ALIVE`].
struct Toy {
    y: f64,
    warn: bool,
}

thread_local! {
    /// Toys alive on this thread (a test's instances live on its thread): every instance
    /// and every FMU state holds one.
    static ALIVE: Cell<isize> = const { Cell::new(0) };
}

impl Clone for Toy {
    fn clone(&self) -> Self {
        ALIVE.set(ALIVE.get() + 1);
        Toy { ..*self }
    }
}

impl Drop for Toy {
    fn drop(&mut self) {
        ALIVE.set(ALIVE.get() - 1);
    }
}

impl Model for Toy {
    const MODEL_IDENTIFIER: &'static str = "Toy3";
    const GUID: &'static str = "{toy3}";
    fn variables() -> &'static [VariableInfo] {
        VARS
    }
    fn new(_: &Context) -> Result<Self, String> {
        ALIVE.set(ALIVE.get() + 1);
        Ok(Toy {
            y: 0.0,
            warn: false,
        })
    }
    fn initialize(&mut self, store: &mut Store, _e: &Experiment) -> Result<(), String> {
        self.y = store.real(VR_P);
        store.set_real(VR_Y, self.y);
        Ok(())
    }
    fn do_step(&mut self, store: &mut Store, _t: f64, h: f64) -> Result<(), String> {
        let (a1, a2) = (store.real(VR_A1), store.real(VR_A2));
        if a1 == 13.0 {
            panic!("toy panics on a1 = 13");
        }
        if a1 == 7.0 {
            return Err(format!("a[1] = {a1} is refused by the toy"));
        }
        if store.boolean(VR_ON) {
            self.y += store.real(VR_P) * (a1 + 2.0 * a2) * h;
        }
        self.warn = self.y > 100.0;
        store.set_real(VR_Y, self.y);
        Ok(())
    }
    fn take_warnings(&mut self) -> Vec<String> {
        if std::mem::take(&mut self.warn) {
            vec!["y above 100".into()]
        } else {
            Vec::new()
        }
    }
}

export_fmu3!(Toy, VARS3);
use fmi3_entry_points::*;

/// The messages of one instance: its environment pointer points to one of these.
type Log = Mutex<Vec<String>>;

unsafe extern "C" fn capture(
    env: *mut c_void,
    status: fmi3Status,
    _cat: *const c_char,
    msg: *const c_char,
) {
    let log = unsafe { &*(env as *const Log) };
    let msg = unsafe { CStr::from_ptr(msg) }.to_string_lossy();
    log.lock().unwrap().push(format!("[{status}] {msg}"));
}

fn instantiate(token: &CStr, logging: bool, log: &Log) -> fmi3Instance {
    unsafe {
        fmi3InstantiateCoSimulation(
            c"toy".as_ptr(),
            token.as_ptr(),
            c"/tmp/res dir/".as_ptr(),
            false,
            logging,
            false,
            false,
            std::ptr::null(),
            0,
            log as *const Log as *mut c_void,
            Some(capture),
            None,
        )
    }
}

fn new_instance(log: &Log) -> fmi3Instance {
    let c = instantiate(VR_TOKEN, true, log);
    assert!(!c.is_null(), "{:?}", log.lock().unwrap());
    c
}

fn initialise(c: fmi3Instance) {
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, 10.0),
            fmi3Status_fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode(c), fmi3Status_fmi3OK);
    }
}

fn set(c: fmi3Instance, vr: u32, x: &[f64]) -> fmi3Status {
    unsafe { fmi3SetFloat64(c, &vr, 1, x.as_ptr(), x.len()) }
}

fn get(c: fmi3Instance, vr: u32, n: usize) -> Vec<f64> {
    let mut x = vec![f64::NAN; n];
    assert_eq!(
        unsafe { fmi3GetFloat64(c, &vr, 1, x.as_mut_ptr(), n) },
        fmi3Status_fmi3OK
    );
    x
}

/// One step with the out-arguments pre-filled with values no FMU would write.
fn step(c: fmi3Instance, t: f64, h: f64) -> (fmi3Status, [u8; 3], f64) {
    let mut flags = [0xAAu8; 3];
    let mut last = f64::NAN;
    let p = flags.as_mut_ptr() as *mut bool;
    let s = unsafe { fmi3DoStep(c, t, h, false, p, p.add(1), p.add(2), &mut last) };
    (s, flags, last)
}

fn last(log: &Log) -> String {
    log.lock().unwrap().last().cloned().unwrap_or_default()
}

#[test]
fn a_run_sets_and_reads_arrays_whole_and_reports_every_step() {
    let log = Log::default();
    let c = new_instance(&log);
    unsafe {
        assert_eq!(set(c, VR_P, &[3.0]), fmi3Status_fmi3OK);
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 1.0, true, 10.0),
            fmi3Status_fmi3OK
        );
        // outputs read in initialisation mode are computed from the values set so far
        assert_eq!(get(c, VR_Y, 1), [3.0]);
        assert_eq!(fmi3ExitInitializationMode(c), fmi3Status_fmi3OK);
        assert_eq!(set(c, VR_A1, &[1.0, 2.0]), fmi3Status_fmi3OK);
        assert_eq!(get(c, VR_A1, 2), [1.0, 2.0]);
        let (s, flags, reached) = step(c, 1.0, 0.5);
        assert_eq!(s, fmi3Status_fmi3OK);
        assert_eq!(
            flags,
            [0, 0, 0],
            "eventHandlingNeeded, terminateSimulation, earlyReturn"
        );
        assert_eq!(reached, 1.5);
        assert_eq!(get(c, VR_Y, 1), [3.0 + 3.0 * 5.0 * 0.5]);
        // time is value reference 0; several variables in one call, values in order
        let vrs = [0, VR_A1, VR_Y];
        let mut out = [0.0; 4];
        assert_eq!(
            fmi3GetFloat64(c, vrs.as_ptr(), 3, out.as_mut_ptr(), 4),
            fmi3Status_fmi3OK
        );
        assert_eq!(out, [1.5, 1.0, 2.0, 10.5]);
        assert_eq!(fmi3Terminate(c), fmi3Status_fmi3OK);
        fmi3FreeInstance(c);
    }
    assert!(log.lock().unwrap().is_empty(), "{:?}", log.lock().unwrap());
}

#[test]
fn bad_input_is_an_error_naming_the_variable() {
    let log = Log::default();
    let c = new_instance(&log);
    unsafe {
        // a value count that is not the variables' (a holds 2)
        assert_eq!(set(c, VR_A1, &[1.0]), fmi3Status_fmi3Error);
        assert!(
            last(&log).contains("nValues = 1, but the 1 variable(s) hold 2 value(s) (a has 2)"),
            "{}",
            last(&log)
        );
        let mut x = [0.0; 3];
        assert_eq!(
            fmi3GetFloat64(c, &VR_A1, 1, x.as_mut_ptr(), 3),
            fmi3Status_fmi3Error
        );
        // outside its declared range, in initialisation
        assert_eq!(set(c, VR_P, &[-1.0]), fmi3Status_fmi3Error);
        assert!(
            last(&log).contains("p = -1 is outside its declared range [0, inf]"),
            "{}",
            last(&log)
        );
        initialise(c);
        // a fixed parameter in step mode
        assert_eq!(set(c, VR_P, &[4.0]), fmi3Status_fmi3Error);
        assert!(last(&log).contains("variable p (causality Parameter, variability Fixed) cannot be set in state StepMode"), "{}", last(&log));
        // NaN and infinities where a finite value is needed, named per element
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(set(c, VR_A1, &[0.0, bad]), fmi3Status_fmi3Error);
            assert!(
                last(&log).contains(&format!("a[2] = {bad} is not finite")),
                "{}",
                last(&log)
            );
        }
        // nothing of a refused call was written
        assert_eq!(get(c, VR_A1, 2), [0.0, 0.0]);
        // unknown references, another type's reference, time
        assert_eq!(set(c, 99, &[1.0]), fmi3Status_fmi3Error);
        assert!(
            last(&log).contains("unknown Float64 value reference 99"),
            "{}",
            last(&log)
        );
        let mut i = 0i32;
        assert_eq!(fmi3GetInt32(c, &VR_Y, 1, &mut i, 1), fmi3Status_fmi3Error);
        assert!(
            last(&log).contains("value reference 4 is y, not a variable of type Int32"),
            "{}",
            last(&log)
        );
        assert_eq!(set(c, 0, &[1.0]), fmi3Status_fmi3Error);
        assert!(
            last(&log).contains("time (causality independent) cannot be set"),
            "{}",
            last(&log)
        );
        let mut f = 0f32;
        assert_eq!(fmi3GetFloat32(c, &VR_Y, 1, &mut f, 1), fmi3Status_fmi3Error);
        assert!(
            last(&log).contains("this FMU has no Float32 variables"),
            "{}",
            last(&log)
        );
        // no references at all is a valid (empty) call
        assert_eq!(
            fmi3GetFloat32(c, std::ptr::null(), 0, &mut f, 0),
            fmi3Status_fmi3OK
        );
        // refused calls leave the instance usable
        assert_eq!(step(c, 0.0, 0.1).0, fmi3Status_fmi3OK);
        fmi3FreeInstance(c);
    }
}

#[test]
fn a_wrong_token_or_event_mode_gives_null_and_a_message() {
    let log = Log::default();
    assert!(instantiate(c"{other}", true, &log).is_null());
    assert!(
        last(&log).contains("instantiationToken \"{other}\" does not match this binary's {toy3}"),
        "{}",
        last(&log)
    );
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            c"toy".as_ptr(),
            VR_TOKEN.as_ptr(),
            std::ptr::null(),
            false,
            true,
            true,
            false,
            std::ptr::null(),
            0,
            &log as *const Log as *mut c_void,
            Some(capture),
            None,
        )
    };
    assert!(c.is_null());
    assert!(
        last(&log).contains("eventModeUsed = true: Toy3 has no event mode"),
        "{}",
        last(&log)
    );
    let me = unsafe {
        fmi3InstantiateModelExchange(
            c"toy".as_ptr(),
            VR_TOKEN.as_ptr(),
            std::ptr::null(),
            false,
            true,
            &log as *const Log as *mut c_void,
            Some(capture),
        )
    };
    assert!(me.is_null());
    assert!(
        last(&log).contains("fmi3InstantiateModelExchange: this FMU provides co-simulation only")
    );
}

#[test]
fn with_logging_off_nothing_is_logged_even_an_error() {
    let log = Log::default();
    assert!(instantiate(c"{other}", false, &log).is_null());
    let c = instantiate(VR_TOKEN, false, &log);
    unsafe {
        assert_eq!(set(c, 99, &[1.0]), fmi3Status_fmi3Error);
        assert_eq!(
            fmi3DoStep(
                c,
                0.0,
                1.0,
                false,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            fmi3Status_fmi3Error
        );
        assert!(log.lock().unwrap().is_empty(), "{:?}", log.lock().unwrap());
        // switched on: errors are reported; call traces only when asked for
        assert_eq!(
            fmi3SetDebugLogging(c, true, 0, std::ptr::null()),
            fmi3Status_fmi3OK
        );
        assert_eq!(set(c, 99, &[1.0]), fmi3Status_fmi3Error);
        assert!(
            last(&log).contains("fmi3SetFloat64: unknown Float64 value reference 99"),
            "{:?}",
            log.lock().unwrap()
        );
        // each category on its own: the errors and the call traces off, warnings stay on
        let off = [c"logStatusError".as_ptr(), c"logCalls".as_ptr()];
        assert_eq!(
            fmi3SetDebugLogging(c, false, 2, off.as_ptr()),
            fmi3Status_fmi3OK
        );
        let cats = [c"logStatusError".as_ptr()];
        let n = log.lock().unwrap().len();
        assert_eq!(set(c, 99, &[1.0]), fmi3Status_fmi3Error);
        assert_eq!(log.lock().unwrap().len(), n);
        // an unknown category is refused (and, errors being off, not logged)
        let bad = [c"logNothing".as_ptr()];
        assert_eq!(
            fmi3SetDebugLogging(c, true, 1, bad.as_ptr()),
            fmi3Status_fmi3Error
        );
        assert_eq!(log.lock().unwrap().len(), n);
        assert_eq!(
            fmi3SetDebugLogging(c, true, 1, cats.as_ptr()),
            fmi3Status_fmi3OK
        );
        assert_eq!(
            fmi3SetDebugLogging(c, true, 1, bad.as_ptr()),
            fmi3Status_fmi3Error
        );
        assert!(
            last(&log).contains("unknown log category \"logNothing\""),
            "{}",
            last(&log)
        );
        fmi3FreeInstance(c);
    }
}

#[test]
fn the_state_machine_refuses_calls_out_of_order() {
    let log = Log::default();
    let c = new_instance(&log);
    unsafe {
        assert_eq!(step(c, 0.0, 0.1).0, fmi3Status_fmi3Error);
        assert!(
            last(&log).contains("fmi3DoStep: not allowed in state Instantiated"),
            "{}",
            last(&log)
        );
        let mut y = 0.0;
        assert_eq!(fmi3GetFloat64(c, &VR_Y, 1, &mut y, 1), fmi3Status_fmi3Error);
        assert_eq!(fmi3Terminate(c), fmi3Status_fmi3Error);
        assert_eq!(fmi3EnterConfigurationMode(c), fmi3Status_fmi3Error);
        assert!(
            last(&log).contains("no structural parameters"),
            "{}",
            last(&log)
        );
        initialise(c);
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            fmi3Status_fmi3Error
        );
        // the step must start at the FMU's time, with a positive step
        let (s, _, reached) = step(c, 0.5, 0.1);
        assert_eq!(s, fmi3Status_fmi3Error);
        assert_eq!(reached, 0.0, "lastSuccessfulTime: the time reached");
        assert_eq!(step(c, 0.0, 0.0).0, fmi3Status_fmi3Error);
        assert_eq!(step(c, 0.0, f64::NAN).0, fmi3Status_fmi3Error);
        for f in [
            fmi3EnterEventMode,
            fmi3EnterStepMode,
            fmi3EnterContinuousTimeMode,
        ] {
            assert_eq!(f(c), fmi3Status_fmi3Error);
        }
        let mut size = 0usize;
        assert_eq!(
            fmi3SerializedFMUStateSize(c, std::ptr::null_mut(), &mut size),
            fmi3Status_fmi3Error
        );
        assert!(
            last(&log).contains("canSerializeFMUState"),
            "{}",
            last(&log)
        );
        assert_eq!(fmi3Terminate(c), fmi3Status_fmi3OK);
        assert_eq!(step(c, 0.0, 0.1).0, fmi3Status_fmi3Error);
        // reset: back to Instantiated with the start values
        assert_eq!(fmi3Reset(c), fmi3Status_fmi3OK);
        initialise(c);
        assert_eq!(get(c, VR_Y, 1), [2.0]);
        fmi3FreeInstance(c);
    }
}

#[test]
fn a_model_failure_is_an_error_state_a_panic_is_fatal() {
    let log = Log::default();
    let c = new_instance(&log);
    initialise(c);
    unsafe {
        assert_eq!(set(c, VR_A1, &[7.0, 0.0]), fmi3Status_fmi3OK);
        assert_eq!(step(c, 0.0, 0.1).0, fmi3Status_fmi3Error);
        assert!(last(&log).contains("a[1] = 7 is refused by the toy"));
        assert_eq!(step(c, 0.0, 0.1).0, fmi3Status_fmi3Error);
        assert!(
            last(&log).contains("not allowed in state Error"),
            "{}",
            last(&log)
        );
        assert_eq!(fmi3Reset(c), fmi3Status_fmi3OK);
        initialise(c);
        assert_eq!(set(c, VR_A1, &[13.0, 0.0]), fmi3Status_fmi3OK);
        let (s, flags, _) = step(c, 0.0, 0.1);
        assert_eq!(s, fmi3Status_fmi3Fatal);
        assert_eq!(flags, [0, 0, 0], "the out-arguments are written even then");
        assert!(
            last(&log).contains("fmi3DoStep: internal error (panic): toy panics on a1 = 13"),
            "{}",
            last(&log)
        );
        assert_eq!(fmi3Reset(c), fmi3Status_fmi3Error);
        fmi3FreeInstance(c);
    }
}

#[test]
fn warnings_are_logged_and_returned() {
    let log = Log::default();
    let c = new_instance(&log);
    initialise(c);
    assert_eq!(set(c, VR_A1, &[1000.0, 0.0]), fmi3Status_fmi3OK);
    assert_eq!(step(c, 0.0, 1.0).0, fmi3Status_fmi3Warning);
    assert_eq!(
        last(&log),
        format!("[{}] y above 100", fmi3Status_fmi3Warning)
    );
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn a_saved_state_replays_the_same_steps() {
    let log = Log::default();
    let c = new_instance(&log);
    initialise(c);
    unsafe {
        assert_eq!(set(c, VR_A1, &[1.0, 0.5]), fmi3Status_fmi3OK);
        assert_eq!(step(c, 0.0, 0.1).0, fmi3Status_fmi3OK);
        let mut state: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut state), fmi3Status_fmi3OK);
        let run = |c| {
            for k in 1..5 {
                assert_eq!(set(c, VR_A1, &[k as f64, 0.0]), fmi3Status_fmi3OK);
                assert_eq!(step(c, 0.1 * k as f64, 0.1).0, fmi3Status_fmi3OK);
            }
            get(c, VR_Y, 1)[0]
        };
        let first = run(c);
        assert_eq!(fmi3SetFMUState(c, state), fmi3Status_fmi3OK);
        assert_eq!(get(c, 0, 1), [0.1]);
        assert_eq!(run(c).to_bits(), first.to_bits());
        // a second get into the same state overwrites it
        let before = state;
        assert_eq!(fmi3GetFMUState(c, &mut state), fmi3Status_fmi3OK);
        assert_eq!(state, before);
        assert_eq!(fmi3FreeFMUState(c, &mut state), fmi3Status_fmi3OK);
        assert!(state.is_null());
        assert_eq!(fmi3FreeFMUState(c, &mut state), fmi3Status_fmi3OK);
        fmi3FreeInstance(c);
    }
}

#[test]
fn booleans_are_read_as_bytes() {
    let log = Log::default();
    let c = new_instance(&log);
    initialise(c);
    unsafe {
        // a byte that is no C bool is taken as true, not as undefined behaviour
        let b = 2u8;
        assert_eq!(
            fmi3SetBoolean(c, &VR_ON, 1, &b as *const u8 as *const bool, 1),
            fmi3Status_fmi3OK
        );
        let mut on = false;
        assert_eq!(fmi3GetBoolean(c, &VR_ON, 1, &mut on, 1), fmi3Status_fmi3OK);
        assert!(on);
        fmi3FreeInstance(c);
    }
}

/// "If the environment tries to compute past stopTime, the FMU has to return fmi3Error"
/// (fmi3EnterInitializationMode): refused, logged, nothing changed; a step that ends at the
/// stop time within rounding is taken; without a stop time any step is. Found by the fuzz
/// target fmi3_boom (stop 0.1, steps of 0.1 and 0.01 both returned fmi3OK).
#[test]
fn a_step_past_the_stop_time_is_refused_and_changes_nothing() {
    let log = Log::default();
    let c = new_instance(&log);
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, 0.3),
            fmi3Status_fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode(c), fmi3Status_fmi3OK);
        assert_eq!(set(c, VR_A1, &[1.0, 0.0]), fmi3Status_fmi3OK);
        // 0.1 + 0.2 = 0.30000000000000004: at the stop time, within rounding
        assert_eq!(step(c, 0.0, 0.1).0, fmi3Status_fmi3OK);
        assert_eq!(step(c, 0.1, 0.2).2, 0.1 + 0.2);
        let y = get(c, VR_Y, 1);
        // past it: refused, logged, the time reached is the time before
        let (s, _, reached) = step(c, 0.1 + 0.2, 0.01);
        assert_eq!((s, reached), (fmi3Status_fmi3Error, 0.1 + 0.2));
        assert!(
            last(&log).contains("ends past the stopTime 0.3 s"),
            "{}",
            last(&log)
        );
        assert_eq!(get(c, VR_Y, 1), y);
        assert_eq!(get(c, 0, 1), [0.1 + 0.2]);
        fmi3FreeInstance(c);
        let c = new_instance(&log);
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            fmi3Status_fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode(c), fmi3Status_fmi3OK);
        assert_eq!(step(c, 0.0, 1e6).0, fmi3Status_fmi3OK);
        fmi3FreeInstance(c);
    }
}

/// fmi3FreeInstance frees the FMU states the importer did not ("frees all the allocated
/// memory and other resources that have been allocated by the functions of the FMU
/// interface"), and a pointer that is no live state of the instance (freed, another
/// instance's) is an fmi3Error, never read nor freed. Found by the fuzz target fmi3_boom:
/// GetFMUState twice then FreeInstance, repeated, grew the process by 40 kB a run.
#[test]
fn free_instance_frees_its_states_and_foreign_states_are_refused() {
    let log = Log::default();
    let get_state = |c| {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(unsafe { fmi3GetFMUState(c, &mut s) }, fmi3Status_fmi3OK);
        assert!(!s.is_null());
        s
    };
    let alive = || ALIVE.get();
    let c = new_instance(&log);
    assert_eq!(alive(), 1);
    let (s1, _s2) = (get_state(c), get_state(c));
    let mut again = s1;
    assert_eq!(unsafe { fmi3GetFMUState(c, &mut again) }, fmi3Status_fmi3OK);
    assert_eq!(again, s1, "a state is updated in place");
    assert_eq!(alive(), 3);
    let (a, b) = (new_instance(&log), new_instance(&log));
    let mut stale = get_state(a);
    let mut freed = stale;
    unsafe {
        assert_eq!(fmi3FreeFMUState(a, &mut freed), fmi3Status_fmi3OK);
        assert!(freed.is_null());
        assert_eq!(
            fmi3FreeFMUState(a, &mut freed),
            fmi3Status_fmi3OK,
            "NULL: ignored"
        );
        assert_eq!(fmi3FreeFMUState(a, &mut stale), fmi3Status_fmi3Error);
        assert!(
            last(&log).contains("not a state of this instance"),
            "{}",
            last(&log)
        );
        assert_eq!(fmi3SetFMUState(a, stale), fmi3Status_fmi3Error);
        assert_eq!(fmi3GetFMUState(a, &mut stale), fmi3Status_fmi3Error);
        let mut of_b = get_state(b);
        assert_eq!(fmi3SetFMUState(a, of_b), fmi3Status_fmi3Error);
        assert_eq!(fmi3FreeFMUState(a, &mut of_b), fmi3Status_fmi3Error);
        assert!(!of_b.is_null(), "a refused free leaves the pointer");
        assert_eq!(fmi3SetFMUState(b, of_b), fmi3Status_fmi3OK);
        fmi3FreeInstance(a);
        fmi3FreeInstance(b);
    }
    // the states left to fmi3FreeInstance go with it: a thousand instances, two states
    // each, leave no toy behind
    let start = alive();
    for _ in 0..1000 {
        let c = new_instance(&log);
        let _ = (get_state(c), get_state(c));
        unsafe { fmi3FreeInstance(c) };
    }
    unsafe { fmi3FreeInstance(c) };
    assert!(
        alive() <= start,
        "{} toys outlived their instances",
        alive() - start
    );
}
