//! Arbitrary sequences of `fmi2*` calls on one FMU, through its C entry points, with
//! arbitrary value references, values (NaN, ±inf, huge), step sizes and orders.
//!
//! Every status is checked against the independent state machine of [`crate::oracle`]
//! and against the model description (read with boomsim's own parser): a call the standard
//! forbids in every state the instance may be in, a set of a variable the standard does not
//! let the environment set in that state, an unknown value reference or an unsupported
//! capability must never return success; a wrong GUID or FMU type must give no instance;
//! fmi2FreeFMUstate must clear the pointer; the last successful time must be the time the
//! harness advanced to. A crash or a panic (libfuzzer-sys aborts on any panic, also one the
//! FMU would catch) is a finding as well.
//!
//! What the harness keeps out, as the standard puts it on the caller: pointers that are not
//! the FMU's own (an FMU state is passed only as the FMU returned it) and work without end:
//! a step that needs more than [`driver::MAX_SUBSTEPS`] internal steps of the FMU's largest
//! internal step is not made (longer ones, refused by the FMU beyond 10⁹, are), and strings
//! naming device files are replaced (a force table on `/dev/zero` would read forever).
//!
//! The instance, its saved FMU states and the loop over the calls are [`crate::driver`]'s.

use crate::driver::{self, success, Core, Described, Harness as _, Int, Real, StateFns};
use crate::oracle::{Call, Possible, State};
use arbitrary::Arbitrary;
use cosim::instance::LogBuffer;
use fmi_description::{VarType, Variable};
use fmi_sys::fmi2 as ffi;
use std::ffi::{c_char, CStr, CString};

type C = ffi::fmi2Component;
type Vr = ffi::fmi2ValueReference;
type St = ffi::fmi2Status;

/// How many of [`driver::SPECIAL_REALS`] the inputs pick from.
const REALS: usize = 22;
/// How many of [`driver::SPECIAL_INTS`] the inputs pick from.
const INTS: usize = 8;

/// The entry points of one FMU (see [`crate::fmi2_api`]).
#[allow(missing_docs)]
pub struct Api {
    pub instantiate: unsafe extern "C" fn(
        ffi::fmi2String,
        ffi::fmi2Type,
        ffi::fmi2String,
        ffi::fmi2String,
        *const ffi::fmi2CallbackFunctions,
        ffi::fmi2Boolean,
        ffi::fmi2Boolean,
    ) -> C,
    pub set_debug_logging:
        unsafe extern "C" fn(C, ffi::fmi2Boolean, usize, *const ffi::fmi2String) -> St,
    pub setup_experiment:
        unsafe extern "C" fn(C, ffi::fmi2Boolean, f64, f64, ffi::fmi2Boolean, f64) -> St,
    pub enter_initialization_mode: unsafe extern "C" fn(C) -> St,
    pub exit_initialization_mode: unsafe extern "C" fn(C) -> St,
    pub terminate: unsafe extern "C" fn(C) -> St,
    pub reset: unsafe extern "C" fn(C) -> St,
    pub get_real: unsafe extern "C" fn(C, *const Vr, usize, *mut f64) -> St,
    pub get_integer: unsafe extern "C" fn(C, *const Vr, usize, *mut ffi::fmi2Integer) -> St,
    pub get_boolean: unsafe extern "C" fn(C, *const Vr, usize, *mut ffi::fmi2Boolean) -> St,
    pub get_string: unsafe extern "C" fn(C, *const Vr, usize, *mut ffi::fmi2String) -> St,
    pub set_real: unsafe extern "C" fn(C, *const Vr, usize, *const f64) -> St,
    pub set_integer: unsafe extern "C" fn(C, *const Vr, usize, *const ffi::fmi2Integer) -> St,
    pub set_boolean: unsafe extern "C" fn(C, *const Vr, usize, *const ffi::fmi2Boolean) -> St,
    pub set_string: unsafe extern "C" fn(C, *const Vr, usize, *const ffi::fmi2String) -> St,
    /// fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate, fmi2FreeInstance.
    pub states: StateFns,
    pub serialized_size: unsafe extern "C" fn(C, ffi::fmi2FMUstate, *mut usize) -> St,
    pub directional_derivative:
        unsafe extern "C" fn(C, *const Vr, usize, *const Vr, usize, *const f64, *mut f64) -> St,
    pub set_input_derivatives:
        unsafe extern "C" fn(C, *const Vr, usize, *const ffi::fmi2Integer, *const f64) -> St,
    pub get_output_derivatives:
        unsafe extern "C" fn(C, *const Vr, usize, *const ffi::fmi2Integer, *mut f64) -> St,
    pub do_step: unsafe extern "C" fn(C, f64, f64, ffi::fmi2Boolean) -> St,
    pub cancel_step: unsafe extern "C" fn(C) -> St,
    pub get_status: unsafe extern "C" fn(C, ffi::fmi2StatusKind, *mut St) -> St,
    pub get_real_status: unsafe extern "C" fn(C, ffi::fmi2StatusKind, *mut f64) -> St,
    pub get_integer_status:
        unsafe extern "C" fn(C, ffi::fmi2StatusKind, *mut ffi::fmi2Integer) -> St,
    pub get_boolean_status:
        unsafe extern "C" fn(C, ffi::fmi2StatusKind, *mut ffi::fmi2Boolean) -> St,
    pub get_string_status: unsafe extern "C" fn(C, ffi::fmi2StatusKind, *mut ffi::fmi2String) -> St,
}

/// One FMU under test.
pub type Target = driver::Target<Api>;

/// A value reference: one the model description declares for the type, or any.
#[derive(Debug, Clone, Copy, Arbitrary)]
pub enum VrPick {
    /// The n-th declared one of the type (modulo their number).
    Known(u16),
    /// Any number.
    Raw(u32),
}

/// The time a step starts at.
#[derive(Debug, Clone, Copy, Arbitrary)]
pub enum StepStart {
    /// The time the harness advanced the FMU to.
    Current,
    /// Any value.
    Other(Real),
}

/// A status kind for the fmi2Get*Status functions.
#[derive(Debug, Clone, Copy, Arbitrary)]
pub enum Kind {
    /// fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated.
    Listed(u8),
    /// Any number.
    Raw(u32),
}

impl Kind {
    fn value(self) -> ffi::fmi2StatusKind {
        match self {
            Kind::Listed(k) => (k % 4) as ffi::fmi2StatusKind,
            Kind::Raw(k) => k as ffi::fmi2StatusKind,
        }
    }
}

/// One call.
#[derive(Debug, Clone, Arbitrary)]
pub enum Op {
    /// Frees the instance (and its states) and instantiates anew.
    Reinstantiate {
        /// Pass the model's GUID (else a wrong one).
        right_guid: bool,
        /// Ask for co-simulation (else model exchange).
        co_simulation: bool,
        /// Pass an empty instance name.
        empty_name: bool,
        /// Pass a logger.
        logger: bool,
        /// loggingOn.
        logging_on: bool,
    },
    /// fmi2SetDebugLogging.
    SetDebugLogging(bool, Vec<Vec<u8>>),
    /// fmi2SetupExperiment.
    SetupExperiment(Real, Option<Real>),
    /// fmi2EnterInitializationMode.
    EnterInitializationMode,
    /// fmi2ExitInitializationMode.
    ExitInitializationMode,
    /// fmi2Terminate.
    Terminate,
    /// fmi2Reset.
    Reset,
    /// fmi2GetReal.
    GetReal(Vec<VrPick>),
    /// fmi2GetInteger.
    GetInteger(Vec<VrPick>),
    /// fmi2GetBoolean.
    GetBoolean(Vec<VrPick>),
    /// fmi2GetString.
    GetString(Vec<VrPick>),
    /// fmi2SetReal.
    SetReal(Vec<(VrPick, Real)>),
    /// fmi2SetInteger.
    SetInteger(Vec<(VrPick, Int)>),
    /// fmi2SetBoolean (any fmi2Boolean, not only 0 and 1).
    SetBoolean(Vec<(VrPick, Int)>),
    /// fmi2SetString.
    SetString(Vec<(VrPick, Vec<u8>)>),
    /// A get or set with null arrays and n > 0 (which kind: the byte modulo 8).
    NullArrays(u8, u8),
    /// fmi2DoStep.
    DoStep(StepStart, Real, bool),
    /// fmi2GetFMUstate into slot n (updating the state there, if any).
    GetFmuState(u8),
    /// fmi2SetFMUstate from slot n (null if empty).
    SetFmuState(u8),
    /// fmi2FreeFMUstate of slot n.
    FreeFmuState(u8),
    /// The functions of capabilities the FMU does not declare (which: the byte).
    Unsupported(u8),
    /// fmi2CancelStep.
    CancelStep,
    /// fmi2Get*Status (which function: the byte modulo 5).
    GetStatus(u8, Kind),
}

/// The variables of the model description and its capabilities.
struct Model {
    described: Described,
    serialize: bool,
    derivatives: bool,
    input_derivatives: bool,
    output_derivatives: bool,
}

impl Model {
    fn new(target: &Target) -> Model {
        let xml = target.model_description;
        let (described, _) = Described::new(target, |_, _| 1);
        for t in described.vars.iter().map(|v| v.v.var_type) {
            // the FMI 2.0 FMUs this fuzzer drives have no other types
            assert!(
                matches!(
                    t,
                    VarType::Float64 | VarType::Int32 | VarType::Boolean | VarType::String
                ),
                "an FMI 2.0 model description has no {} variables",
                t.name()
            );
        }
        Model {
            described,
            serialize: driver::declares(xml, "canSerializeFMUstate"),
            derivatives: driver::declares(xml, "providesDirectionalDerivative"),
            input_derivatives: driver::declares(xml, "canInterpolateInputs"),
            output_derivatives: !xml.contains("maxOutputDerivativeOrder=\"0\""),
        }
    }

    fn vr(&self, t: VarType, pick: VrPick) -> Vr {
        match pick {
            VrPick::Known(i) => self.described.known(t, i as usize),
            VrPick::Raw(r) => r,
        }
    }

    /// May the environment set `v` in `state` (standard section 4.2.4, notes to the table)?
    fn settable(v: &Variable, state: State) -> bool {
        match state {
            State::Instantiated | State::InitializationMode => {
                v.variability != "constant"
                    && v.causality != "independent"
                    && (v.start.is_some() || v.causality == "input")
            }
            State::StepComplete => {
                v.causality == "input" || (v.causality == "parameter" && v.variability == "tunable")
            }
            _ => false,
        }
    }
}

/// What the harness knows of the instance beside its state (saved with a state).
#[derive(Debug, Clone)]
struct Known {
    /// The time reached (None: unknown).
    time: Option<f64>,
    /// The FMU's largest internal step.
    internal_step: Option<f64>,
}

/// The running harness: the instance, the oracle's view of it, the saved states.
struct Harness<'a> {
    api: &'a Api,
    model: &'a Model,
    core: Core<Possible, Known>,
    log: Box<LogBuffer>,
    callbacks: Box<ffi::fmi2CallbackFunctions>,
    resources: CString,
}

/// The callbacks of boomsim's instances (logging into `log`), without the logger if asked.
fn callbacks(log: &LogBuffer, with_logger: bool) -> ffi::fmi2CallbackFunctions {
    let mut c = LogBuffer::callbacks(log);
    if !with_logger {
        c.logger = None;
    }
    c
}

/// Does a string value name a device file (its start, after blanks)?
fn names_device(text: &str) -> bool {
    let t = text.trim_start();
    ["/dev", "/proc", "/sys"].iter().any(|p| t.starts_with(p))
}

/// A C string of arbitrary bytes: NULs dropped, at most 200 bytes, device paths replaced.
fn c_string(bytes: &[u8]) -> CString {
    driver::c_string(bytes, names_device)
}

/// The last messages the FMU logged, for a finding's report.
fn log_text(log: &LogBuffer) -> String {
    let m = log.messages();
    let from = m.len().saturating_sub(6);
    m[from..]
        .iter()
        .map(|(s, _, t)| format!("[{s}] {t}"))
        .collect::<Vec<_>>()
        .join(" | ")
}

impl driver::Harness for Harness<'_> {
    type Possible = Possible;
    type Known = Known;
    type Logged = ();
    type Op = Op;

    fn core(&mut self) -> &mut Core<Possible, Known> {
        &mut self.core
    }

    fn state_fns(&self) -> &StateFns {
        &self.api.states
    }

    fn logged<R>(&self, f: impl FnOnce() -> R) -> (R, ()) {
        (f(), ())
    }

    fn check_state_call(&mut self, _: &str, s: St, (): (), restored: Option<Possible>) {
        self.check(Call::FmuState, s, restored);
    }

    fn fail(&self, what: &str) -> ! {
        panic!("{what}; log: {:?}", log_text(&self.log))
    }

    fn refuse(&self, call: &str, status: St, why: &str) {
        assert!(
            !success(status),
            "{call} returned success although {why}; log: {:?}",
            log_text(&self.log)
        );
    }

    fn apply(&mut self, op: &Op) -> bool {
        self.apply_op(op);
        true
    }

    fn trace(&self) -> String {
        format!("{:?}, time {:?}", self.core.possible, self.core.known.time)
    }
}

impl Harness<'_> {
    /// Checks `status` of `call` and moves the oracle; `restored` for fmi2SetFMUstate.
    fn check(&mut self, call: Call, status: St, restored: Option<Possible>) {
        if self.core.instance.is_null() {
            assert!(!success(status), "{call:?} succeeded without an instance");
            return;
        }
        match self.core.possible.after(call, status, restored) {
            Ok(p) => self.core.possible = p,
            Err(why) => panic!("{why}; log: {:?}", log_text(&self.log)),
        }
    }

    fn instantiate(&mut self, right_guid: bool, co_sim: bool, empty: bool, logger: bool, on: bool) {
        self.release();
        let name = if empty { c"" } else { c"fuzzed" };
        let wrong = c"{00000000-0000-0000-0000-000000000000}";
        let guid = if right_guid {
            self.model.described.token.as_c_str()
        } else {
            wrong
        };
        *self.callbacks = callbacks(&self.log, logger);
        let ty = if co_sim {
            ffi::fmi2Type_fmi2CoSimulation
        } else {
            ffi::fmi2Type_fmi2ModelExchange
        };
        // SAFETY: valid strings and callbacks that outlive the instance.
        self.core.instance = unsafe {
            (self.api.instantiate)(
                name.as_ptr(),
                ty,
                guid.as_ptr(),
                self.resources.as_ptr(),
                &*self.callbacks,
                0,
                on as ffi::fmi2Boolean,
            )
        };
        if !(right_guid && co_sim && !empty) {
            assert!(
                self.core.instance.is_null(),
                "instantiated with a wrong GUID, type or name"
            );
        }
        self.core.possible = Possible::only(State::Instantiated);
        self.core.known = Known {
            time: Some(0.0),
            internal_step: self.model.described.internal_step.map(|(_, h)| h),
        };
    }

    fn get_values(&mut self, t: VarType, picks: &[VrPick]) {
        let vrs: Vec<Vr> = picks
            .iter()
            .take(64)
            .map(|&p| self.model.vr(t, p))
            .collect();
        let n = vrs.len();
        let c = self.core.instance;
        // SAFETY: arrays of n elements.
        let s = unsafe {
            match t {
                VarType::Float64 => {
                    (self.api.get_real)(c, vrs.as_ptr(), n, vec![0.0; n].as_mut_ptr())
                }
                VarType::Int32 => {
                    (self.api.get_integer)(c, vrs.as_ptr(), n, vec![0; n].as_mut_ptr())
                }
                VarType::Boolean => {
                    (self.api.get_boolean)(c, vrs.as_ptr(), n, vec![0; n].as_mut_ptr())
                }
                VarType::String => {
                    let mut out = vec![std::ptr::null(); n];
                    let s = (self.api.get_string)(c, vrs.as_ptr(), n, out.as_mut_ptr());
                    if success(s) {
                        for p in out {
                            assert!(!p.is_null(), "fmi2GetString returned a null string");
                            let _ = CStr::from_ptr(p).to_bytes().len();
                        }
                    }
                    s
                }
                other => unreachable!("an FMI 2.0 get of {} values", other.name()),
            }
        };
        if let Some(vr) = self.model.described.unknown(t, &vrs) {
            self.refuse(
                "fmi2Get",
                s,
                &format!("value reference {vr} is not a {t:?}"),
            );
        }
        self.check(Call::Get, s, None);
    }

    /// Checks a set's status against the variables' rules, then the state machine.
    fn after_set(&mut self, t: VarType, vrs: &[Vr], s: St) {
        let possible = self.core.possible;
        for why in self
            .model
            .described
            .unsettable(t, vrs, possible, Model::settable)
        {
            self.refuse("fmi2Set", s, &why);
        }
        self.check(Call::Set, s, None);
    }

    fn set_reals(&mut self, items: &[(VrPick, Real)]) {
        let vrs: Vec<Vr> = items
            .iter()
            .take(64)
            .map(|(p, _)| self.model.vr(VarType::Float64, *p))
            .collect();
        let values: Vec<f64> = items.iter().take(64).map(|(_, x)| x.among(REALS)).collect();
        // SAFETY: arrays of n elements.
        let s = unsafe {
            (self.api.set_real)(self.core.instance, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        if let (true, Some((h_vr, _))) = (success(s), self.model.described.internal_step) {
            if let Some(i) = vrs.iter().rposition(|&vr| vr == h_vr) {
                self.core.known.internal_step = Some(values[i]);
            }
        }
        self.after_set(VarType::Float64, &vrs, s);
    }

    fn set_ints(&mut self, t: VarType, items: &[(VrPick, Int)]) {
        let vrs: Vec<Vr> = items
            .iter()
            .take(64)
            .map(|(p, _)| self.model.vr(t, *p))
            .collect();
        let values: Vec<i32> = items.iter().take(64).map(|(_, x)| x.among(INTS)).collect();
        let (c, n) = (self.core.instance, vrs.len());
        // SAFETY: arrays of n elements.
        let s = unsafe {
            match t {
                VarType::Int32 => (self.api.set_integer)(c, vrs.as_ptr(), n, values.as_ptr()),
                _ => (self.api.set_boolean)(c, vrs.as_ptr(), n, values.as_ptr()),
            }
        };
        self.after_set(t, &vrs, s);
    }

    fn set_strings(&mut self, items: &[(VrPick, Vec<u8>)]) {
        let vrs: Vec<Vr> = items
            .iter()
            .take(16)
            .map(|(p, _)| self.model.vr(VarType::String, *p))
            .collect();
        let strings: Vec<CString> = items.iter().take(16).map(|(_, b)| c_string(b)).collect();
        let ptrs: Vec<*const c_char> = strings.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: arrays of n elements of valid C strings.
        let s = unsafe {
            (self.api.set_string)(self.core.instance, vrs.as_ptr(), vrs.len(), ptrs.as_ptr())
        };
        self.after_set(VarType::String, &vrs, s);
    }

    fn null_arrays(&mut self, which: u8, n: u8) {
        let n = n as usize % 8 + 1;
        let c = self.core.instance;
        let null_vr = std::ptr::null();
        // SAFETY: null arrays are the case under test; the FMU must check them.
        let s = unsafe {
            match which % 8 {
                0 => (self.api.get_real)(c, null_vr, n, std::ptr::null_mut()),
                1 => (self.api.get_integer)(c, null_vr, n, std::ptr::null_mut()),
                2 => (self.api.get_boolean)(c, null_vr, n, std::ptr::null_mut()),
                3 => (self.api.get_string)(c, null_vr, n, std::ptr::null_mut()),
                4 => (self.api.set_real)(c, null_vr, n, std::ptr::null()),
                5 => (self.api.set_integer)(c, null_vr, n, std::ptr::null()),
                6 => (self.api.set_boolean)(c, null_vr, n, std::ptr::null()),
                _ => (self.api.set_string)(c, null_vr, n, std::ptr::null()),
            }
        };
        self.refuse("fmi2Get/Set", s, "its arrays are null");
        let call = if which % 8 < 4 { Call::Get } else { Call::Set };
        self.check(call, s, None);
    }

    fn do_step(&mut self, start: StepStart, h: Real, no_prior: bool) {
        let h = h.among(REALS);
        if driver::too_long(h, self.core.known.internal_step) {
            return;
        }
        let t = match start {
            StepStart::Current => self.core.known.time.unwrap_or(0.0),
            StepStart::Other(x) => x.among(REALS),
        };
        // SAFETY: a component of this API (or null).
        let s =
            unsafe { (self.api.do_step)(self.core.instance, t, h, no_prior as ffi::fmi2Boolean) };
        if success(s) {
            self.core.known.time = Some(t + h);
        }
        self.check(Call::DoStep, s, None);
    }

    fn unsupported(&mut self, which: u8) {
        let c = self.core.instance;
        let vr: [Vr; 1] = [0];
        let order: [ffi::fmi2Integer; 1] = [1];
        let mut out = [0.0f64; 1];
        // SAFETY: one-element arrays; a null state for the serialisation size.
        let (call, s, declared) = unsafe {
            match which % 4 {
                0 => {
                    let mut n = 0usize;
                    let s = (self.api.serialized_size)(c, std::ptr::null_mut(), &mut n);
                    (Call::FmuState, s, self.model.serialize)
                }
                1 => {
                    let s = (self.api.directional_derivative)(
                        c,
                        vr.as_ptr(),
                        1,
                        vr.as_ptr(),
                        1,
                        out.as_ptr(),
                        out.as_mut_ptr(),
                    );
                    (Call::DirectionalDerivative, s, self.model.derivatives)
                }
                2 => {
                    let s = (self.api.set_input_derivatives)(
                        c,
                        vr.as_ptr(),
                        1,
                        order.as_ptr(),
                        out.as_ptr(),
                    );
                    (
                        Call::SetRealInputDerivatives,
                        s,
                        self.model.input_derivatives,
                    )
                }
                _ => {
                    let s = (self.api.get_output_derivatives)(
                        c,
                        vr.as_ptr(),
                        1,
                        order.as_ptr(),
                        out.as_mut_ptr(),
                    );
                    (
                        Call::GetRealOutputDerivatives,
                        s,
                        self.model.output_derivatives,
                    )
                }
            }
        };
        if !declared {
            self.refuse(
                &format!("{call:?}"),
                s,
                "the model description does not declare it",
            );
        }
        self.check(call, s, None);
    }

    fn get_status(&mut self, which: u8, kind: Kind) {
        let (c, k) = (self.core.instance, kind.value());
        let mut real = f64::NAN;
        let mut boolean: ffi::fmi2Boolean = -7;
        // SAFETY: one output value each.
        let s = unsafe {
            match which % 5 {
                0 => (self.api.get_status)(c, k, &mut 0),
                1 => (self.api.get_real_status)(c, k, &mut real),
                2 => (self.api.get_integer_status)(c, k, &mut 0),
                3 => (self.api.get_boolean_status)(c, k, &mut boolean),
                _ => (self.api.get_string_status)(c, k, &mut std::ptr::null()),
            }
        };
        if success(s) && which % 5 == 1 && k == ffi::fmi2StatusKind_fmi2LastSuccessfulTime {
            if let Some(t) = self.core.known.time {
                assert!(
                    (real - t).abs() <= 1e-9 * t.abs().max(1.0),
                    "last successful time {real}, advanced to {t}"
                );
            }
        }
        if success(s) && which % 5 == 3 {
            assert!(boolean == 0 || boolean == 1, "fmi2Terminated = {boolean}");
        }
        self.check(Call::GetStatus, s, None);
    }

    fn apply_op(&mut self, op: &Op) {
        let c = self.core.instance;
        match op {
            Op::Reinstantiate {
                right_guid,
                co_simulation,
                empty_name,
                logger,
                logging_on,
            } => self.instantiate(
                *right_guid,
                *co_simulation,
                *empty_name,
                *logger,
                *logging_on,
            ),
            Op::SetDebugLogging(on, cats) => {
                let cats: Vec<CString> = cats.iter().take(8).map(|b| c_string(b)).collect();
                let ptrs: Vec<*const c_char> = cats.iter().map(|s| s.as_ptr()).collect();
                // SAFETY: n valid C strings.
                let s = unsafe {
                    (self.api.set_debug_logging)(c, *on as i32, ptrs.len(), ptrs.as_ptr())
                };
                self.check(Call::SetDebugLogging, s, None);
            }
            Op::SetupExperiment(start, stop) => {
                let (t0, t1) = (start.among(REALS), stop.map(|x| x.among(REALS)));
                // SAFETY: a component of this API (or null).
                let s = unsafe {
                    (self.api.setup_experiment)(
                        c,
                        0,
                        0.0,
                        t0,
                        t1.is_some() as i32,
                        t1.unwrap_or(0.0),
                    )
                };
                if success(s) {
                    self.core.known.time = Some(t0);
                }
                self.check(Call::SetupExperiment, s, None);
            }
            Op::EnterInitializationMode => {
                // SAFETY: as above.
                let s = unsafe { (self.api.enter_initialization_mode)(c) };
                self.check(Call::EnterInitializationMode, s, None);
            }
            Op::ExitInitializationMode => {
                // SAFETY: as above.
                let s = unsafe { (self.api.exit_initialization_mode)(c) };
                self.check(Call::ExitInitializationMode, s, None);
            }
            Op::Terminate => {
                // SAFETY: as above.
                let s = unsafe { (self.api.terminate)(c) };
                self.check(Call::Terminate, s, None);
            }
            Op::Reset => {
                // SAFETY: as above.
                let s = unsafe { (self.api.reset)(c) };
                if success(s) {
                    self.core.known = Known {
                        time: Some(0.0),
                        internal_step: self.model.described.internal_step.map(|(_, h)| h),
                    };
                }
                self.check(Call::Reset, s, None);
            }
            Op::GetReal(p) => self.get_values(VarType::Float64, p),
            Op::GetInteger(p) => self.get_values(VarType::Int32, p),
            Op::GetBoolean(p) => self.get_values(VarType::Boolean, p),
            Op::GetString(p) => self.get_values(VarType::String, p),
            Op::SetReal(items) => self.set_reals(items),
            Op::SetInteger(items) => self.set_ints(VarType::Int32, items),
            Op::SetBoolean(items) => self.set_ints(VarType::Boolean, items),
            Op::SetString(items) => self.set_strings(items),
            Op::NullArrays(which, n) => self.null_arrays(*which, *n),
            Op::DoStep(start, h, no_prior) => self.do_step(*start, *h, *no_prior),
            Op::GetFmuState(i) => self.get_state(*i as usize % 4),
            Op::SetFmuState(i) => self.set_state(*i as usize % 4),
            Op::FreeFmuState(i) => self.free_slot(*i as usize % 4),
            Op::Unsupported(which) => self.unsupported(*which),
            Op::CancelStep => {
                // SAFETY: as above.
                let s = unsafe { (self.api.cancel_step)(c) };
                self.check(Call::CancelStep, s, None);
            }
            Op::GetStatus(which, kind) => self.get_status(*which, *kind),
        }
    }
}

/// Runs `ops` on a fresh instance of `target` (resources in a temporary folder holding a
/// small force table `table.csv`), then frees everything.
pub fn run(target: &Target, ops: &[Op]) {
    let model = driver::model(target.model_description, || Model::new(target));
    let resources =
        CString::new(format!("file://{}", crate::resources::dir().display())).expect("uri");
    let log = Box::<LogBuffer>::default();
    let mut h = Harness {
        api: &target.api,
        model,
        core: Core::new(
            Possible::only(State::Instantiated),
            Known {
                time: Some(0.0),
                internal_step: None,
            },
        ),
        callbacks: Box::new(callbacks(&log, true)),
        log,
        resources,
    };
    h.instantiate(true, true, false, true, false);
    assert!(
        !h.core.instance.is_null(),
        "fmi2Instantiate failed: {:?}",
        log_text(&h.log)
    );
    driver::drive(&mut h, ops.iter());
}
