//! Arbitrary sequences of `fmi3*` calls on one FMU, through its C entry points, with
//! arbitrary value references, value counts, values (NaN, ±inf, huge, Boolean bytes other
//! than 0 and 1), times, step sizes and orders.
//!
//! Every status is checked against the independent state machine of [`crate::oracle3`]
//! and against the FMI 3.0 model description (read with boomsim's own parser):
//!
//! - a call the standard forbids in every state the instance may be in (or that needs a
//!   capability the FMU does not declare) returns fmi3Error, and is logged when logging is
//!   on; every status is one of the five;
//! - a get or set of an unknown value reference, with an nValues that is not the sum of the
//!   variables' sizes, with null arrays, or a set of a variable the standard does not let
//!   the importer set in that state, never succeeds; a get writes nothing past nValues,
//!   Boolean values are the bytes 0 and 1, strings are valid UTF-8;
//! - fmi3DoStep always writes its four out-arguments; after a success eventHandlingNeeded,
//!   terminateSimulation and earlyReturn are false, lastSuccessfulTime is
//!   currentCommunicationPoint + communicationStepSize, the step had a finite start, a
//!   positive finite size and ended at or before the stop time; a get of the independent
//!   variable gives that time (and the start time in Initialization Mode);
//! - a value a set stored is what a later get returns (until a reset, a new instance or an
//!   FMU state restored from before);
//! - a wrong instantiation token, eventModeUsed without hasEventMode, or an empty, blank or
//!   null instance name gives no instance; the Model Exchange and Scheduled Execution
//!   instantiations give none either;
//! - the logger is never called while logging is off (loggingOn = false and no
//!   fmi3SetDebugLogging turned it on), always with the instanceEnvironment given, a status
//!   of 0..=4 and non-null strings; a failed instantiation with logging on says why;
//! - fmi3FreeFMUState clears the pointer and ignores a null state.
//!
//! A crash or a panic (libfuzzer-sys aborts on any panic, also one the FMU would catch) is a
//! finding as well.
//!
//! The input is a plain byte format (one tag byte per call, then its arguments: see
//! [`Op3::read`]), so that `scripts/fuzz_seeds.sh` can write seed runs by hand. What the
//! harness keeps out, as the standard puts it on the caller: pointers that are not the
//! FMU's own (an FMU state is passed only as the FMU returned it), Boolean arguments passed
//! by value other than 0 and 1 (the C ABI's own rule), and work without end (steps of more
//! than [`driver::MAX_SUBSTEPS`] internal steps; strings naming device files).

use crate::driver::{self, success, Core, Described, Harness as _, Int, Real, StateFns};
use crate::oracle3::{Call, Capabilities, Possible, State};
use fmi_description::{VarType, Variable};
use fmi_sys::fmi3 as ffi;
use std::cell::RefCell;
use std::collections::HashMap;
use std::ffi::{c_char, c_void, CStr, CString};

/// How many of [`driver::SPECIAL_REALS`] the inputs pick from: all.
const REALS: usize = driver::SPECIAL_REALS.len();
/// How many of [`driver::SPECIAL_INTS`] the inputs pick from: all.
const INTS: usize = driver::SPECIAL_INTS.len();

type I = ffi::fmi3Instance;
type Vr = ffi::fmi3ValueReference;
type St = ffi::fmi3Status;
type Env = ffi::fmi3InstanceEnvironment;
type S = ffi::fmi3String;

/// A get or set of a type the FMUs have no variable of: (instance, vrs, nvr, a buffer of
/// at least nValues 8-byte slots, nValues).
pub type OtherFn = unsafe fn(I, *const Vr, usize, *mut u64, usize) -> St;

/// The get and set of one of the other variable types.
pub struct OtherType {
    /// The type's name.
    pub name: &'static str,
    /// The group of its functions in the state table.
    pub call_get: Call,
    /// As `call_get`, for the set.
    pub call_set: Call,
    /// fmi3Get{Type}.
    pub get: OtherFn,
    /// fmi3Set{Type}.
    pub set: OtherFn,
}

/// A function of a capability the FMU does not have, called with the arrays of a
/// [`Scratch`] (`v` its one value reference).
pub struct Unsupported {
    /// Its name.
    pub name: &'static str,
    /// Its group in the state table.
    pub call: Call,
    /// The call.
    pub f: unsafe fn(I, &mut Scratch) -> St,
}

/// Small valid arguments of the unsupported functions.
#[allow(missing_docs)]
pub struct Scratch {
    pub v: [Vr; 1],
    pub x: [f64; 8],
    pub x2: [f64; 8],
    pub n: usize,
    pub b: [bool; 8],
    pub q: [ffi::fmi3IntervalQualifier; 8],
    pub u: [u64; 8],
    pub u2: [u64; 8],
    pub k: [ffi::fmi3DependencyKind; 8],
    pub st: ffi::fmi3FMUState,
    pub i32s: [i32; 8],
    pub z: [usize; 8],
    pub z2: [usize; 8],
    pub r: [Vr; 8],
    pub bytes: [u8; 8],
}

impl Scratch {
    fn new(vr: Vr) -> Scratch {
        Scratch {
            v: [vr],
            x: [0.0; 8],
            x2: [1.0; 8],
            n: 0,
            b: [false; 8],
            q: [0; 8],
            u: [1; 8],
            u2: [1; 8],
            k: [0; 8],
            st: std::ptr::null_mut(),
            i32s: [1; 8],
            z: [0; 8],
            z2: [0; 8],
            r: [0; 8],
            bytes: [0; 8],
        }
    }
}

/// The entry points of one FMU (see [`crate::fmi3_api`]).
#[allow(missing_docs)]
pub struct Api3 {
    pub get_version: unsafe extern "C" fn() -> *const c_char,
    #[allow(clippy::type_complexity)]
    pub instantiate: unsafe extern "C" fn(
        S,
        S,
        S,
        bool,
        bool,
        bool,
        bool,
        *const Vr,
        usize,
        Env,
        ffi::fmi3LogMessageCallback,
        ffi::fmi3IntermediateUpdateCallback,
    ) -> I,
    pub instantiate_me:
        unsafe extern "C" fn(S, S, S, bool, bool, Env, ffi::fmi3LogMessageCallback) -> I,
    #[allow(clippy::type_complexity)]
    pub instantiate_se: unsafe extern "C" fn(
        S,
        S,
        S,
        bool,
        bool,
        Env,
        ffi::fmi3LogMessageCallback,
        ffi::fmi3ClockUpdateCallback,
        ffi::fmi3LockPreemptionCallback,
        ffi::fmi3UnlockPreemptionCallback,
    ) -> I,
    pub set_debug_logging: unsafe extern "C" fn(I, bool, usize, *const S) -> St,
    pub enter_initialization_mode: unsafe extern "C" fn(I, bool, f64, f64, bool, f64) -> St,
    pub exit_initialization_mode: unsafe extern "C" fn(I) -> St,
    pub terminate: unsafe extern "C" fn(I) -> St,
    pub reset: unsafe extern "C" fn(I) -> St,
    pub get_float64: unsafe extern "C" fn(I, *const Vr, usize, *mut f64, usize) -> St,
    pub get_int32: unsafe extern "C" fn(I, *const Vr, usize, *mut i32, usize) -> St,
    pub get_boolean: unsafe extern "C" fn(I, *const Vr, usize, *mut bool, usize) -> St,
    pub get_string: unsafe extern "C" fn(I, *const Vr, usize, *mut S, usize) -> St,
    pub set_float64: unsafe extern "C" fn(I, *const Vr, usize, *const f64, usize) -> St,
    pub set_int32: unsafe extern "C" fn(I, *const Vr, usize, *const i32, usize) -> St,
    pub set_boolean: unsafe extern "C" fn(I, *const Vr, usize, *const bool, usize) -> St,
    pub set_string: unsafe extern "C" fn(I, *const Vr, usize, *const S, usize) -> St,
    #[allow(clippy::type_complexity)]
    pub do_step:
        unsafe extern "C" fn(I, f64, f64, bool, *mut bool, *mut bool, *mut bool, *mut f64) -> St,
    /// fmi3GetFMUState, fmi3SetFMUState, fmi3FreeFMUState, fmi3FreeInstance.
    pub states: StateFns,
    pub other: Vec<OtherType>,
    pub unsupported: Vec<Unsupported>,
}

/// One FMU under test.
pub type Target3 = driver::Target<Api3>;

// ---------------------------------------------------------------------------------------
// The input format

/// Reads the input; past its end every read gives zeros.
pub struct Reader<'a> {
    data: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    /// A reader of `data`.
    pub fn new(data: &'a [u8]) -> Reader<'a> {
        Reader { data, at: 0 }
    }

    /// Nothing left.
    pub fn is_empty(&self) -> bool {
        self.at >= self.data.len()
    }

    fn u8(&mut self) -> u8 {
        let b = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b
    }

    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }

    fn u64(&mut self) -> u64 {
        (self.u32() as u64) | ((self.u32() as u64) << 32)
    }

    /// A real: below 0xF0 the selector of a special value, else any 8 bytes.
    fn real(&mut self) -> Real {
        match self.u8() {
            b if b < 0xF0 => Real::Special(b),
            _ => Real::Raw(f64::from_bits(self.u64())),
        }
    }

    /// An integer: below 0xF0 the selector of a special value, else any 4 bytes.
    fn int(&mut self) -> Int {
        match self.u8() {
            b if b < 0xF0 => Int::Special(b),
            _ => Int::Raw(self.u32() as i32),
        }
    }

    fn pick(&mut self) -> VrPick {
        match self.u8() {
            b if b < 0xE0 => VrPick::Known(b),
            0xFF => VrPick::Raw(self.u32()),
            b => VrPick::Special(b - 0xE0),
        }
    }

    fn picks(&mut self) -> Vec<VrPick> {
        let n = self.u8() % 17;
        (0..n).map(|_| self.pick()).collect()
    }

    fn n_values(&mut self) -> NValues {
        NValues(self.u8())
    }

    fn list<T>(&mut self, f: impl Fn(&mut Self) -> T) -> Vec<T> {
        let m = self.u8() % 8 + 1;
        (0..m).map(|_| f(self)).collect()
    }

    fn string(&mut self) -> StrPick {
        match self.u8() {
            b if b < 0xF0 => StrPick::Listed(b),
            _ => {
                let n = self.u8() % 32;
                StrPick::Bytes((0..n).map(|_| self.u8()).collect())
            }
        }
    }
}

/// A value reference: a declared variable of the type, one of [`SPECIAL_VRS`], or any.
#[derive(Debug, Clone, Copy)]
pub enum VrPick {
    /// The n-th declared variable of the type, in file order (modulo their number).
    Known(u8),
    /// [`SPECIAL_VRS`]`[i % len]`.
    Special(u8),
    /// Any number.
    Raw(u32),
}

/// Value references near the declared ones: array elements' FMI 2.0 references (not FMI
/// 3.0 variables), gaps, the extremes.
pub const SPECIAL_VRS: [Vr; 16] = [
    0,
    1,
    2,
    7,
    12,
    42,
    70,
    100,
    103,
    202,
    203,
    300,
    301,
    9999,
    u32::MAX,
    0x8000_0000,
];

/// nValues: 0 the right one; 1..=15 that many more; 16..=31 (b - 15) fewer; 32..=95 the
/// number b - 32; else the right one.
#[derive(Debug, Clone, Copy)]
pub struct NValues(pub u8);

impl NValues {
    fn apply(self, right: usize) -> usize {
        match self.0 {
            b @ 1..=15 => right + b as usize,
            b @ 16..=31 => right.saturating_sub(b as usize - 15),
            b @ 32..=95 => b as usize - 32,
            _ => right,
        }
    }
}

/// A string value.
#[derive(Debug, Clone)]
pub enum StrPick {
    /// One of [`LISTED_STRINGS`] (index 2: a null pointer).
    Listed(u8),
    /// Any bytes (NULs dropped, device paths replaced).
    Bytes(Vec<u8>),
}

/// The strings a set takes most often (index 2 is the null pointer, 3 invalid UTF-8).
pub const LISTED_STRINGS: [&[u8]; 8] = [
    b"table.csv",
    b"",
    b"<null>",
    b"\xff\xfe not UTF-8",
    b"missing.csv",
    b"../table.csv",
    b"force table \xc3\xa4.csv",
    b"x",
];

/// How fmi3InstantiateCoSimulation is called.
#[derive(Debug, Clone, Copy)]
pub struct Instantiate {
    /// bit 0: the right token; 1: eventModeUsed; 2: loggingOn; 3: a logger; 4: visible;
    /// 5: earlyReturnAllowed; 6: one required intermediate variable.
    pub flags: u8,
    /// 0 a name, 1 empty, 2 null, 3 blanks, 4 non-ASCII, else another name.
    pub name: u8,
    /// With a wrong token: 0 null, 1 zeros, else the right one with a character changed.
    pub token: u8,
    /// 0 the resource folder with a trailing slash, 1 without, 2 null, 3 as a file URI,
    /// 4 a missing folder, else empty.
    pub resource: u8,
}

/// One call. The input is a sequence of these, each a tag byte (modulo 24, the order
/// below) and its arguments.
#[derive(Debug, Clone)]
pub enum Op3 {
    /// 0: frees the instance (and its states) and instantiates anew.
    Instantiate(Instantiate),
    /// 1: fmi3FreeInstance: even byte with a null instance (ignored); odd of the instance,
    /// which ends the run.
    FreeInstance(u8),
    /// 2: fmi3SetDebugLogging: flags (bit 0 loggingOn, bit 1 a null category array), the
    /// categories (selector 0 logStatusError, 1 logStatusWarning, 2 logCalls, 3 unknown,
    /// 4 empty; count byte modulo 5).
    SetDebugLogging(u8, Vec<u8>),
    /// 3: fmi3EnterInitializationMode: flags (bit 0 toleranceDefined, bit 1
    /// stopTimeDefined), tolerance, startTime, stopTime.
    EnterInitializationMode(u8, Real, Real, Real),
    /// 4: fmi3ExitInitializationMode.
    ExitInitializationMode,
    /// 5: fmi3Terminate.
    Terminate,
    /// 6: fmi3Reset.
    Reset,
    /// 7: fmi3GetFloat64 (picks: count byte modulo 17, then the picks; nValues).
    GetFloat64(Vec<VrPick>, NValues),
    /// 8: fmi3GetInt32.
    GetInt32(Vec<VrPick>, NValues),
    /// 9: fmi3GetBoolean.
    GetBoolean(Vec<VrPick>, NValues),
    /// 10: fmi3GetString.
    GetString(Vec<VrPick>, NValues),
    /// 11: fmi3SetFloat64: the values cycle through a list (count byte modulo 8, plus 1).
    SetFloat64(Vec<VrPick>, NValues, Vec<Real>),
    /// 12: fmi3SetInt32.
    SetInt32(Vec<VrPick>, NValues, Vec<Int>),
    /// 13: fmi3SetBoolean: any bytes, passed as fmi3Boolean values.
    SetBoolean(Vec<VrPick>, NValues, Vec<u8>),
    /// 14: fmi3SetString.
    SetString(Vec<VrPick>, NValues, Vec<StrPick>),
    /// 15: a get of another type (Float32, Int8, …, Binary, Clock: the byte modulo 10).
    GetOther(u8, Vec<VrPick>, NValues),
    /// 16: a set of another type, every byte of the values `fill`.
    SetOther(u8, Vec<VrPick>, NValues, u8),
    /// 17: a get or set with a null array: which (modulo 16: type, get or set, which
    /// array), how many values (modulo 8, plus 1).
    NullArrays(u8, u8),
    /// 18: fmi3DoStep: start (selector 0: the time reached, else a real), step, flags
    /// (bit 0 noSetFMUStatePriorToCurrentPoint).
    DoStep(Option<Real>, Real, u8),
    /// 19: fmi3GetFMUState into slot n (updating the state there, if any).
    GetFmuState(u8),
    /// 20: fmi3SetFMUState from slot n (null if empty).
    SetFmuState(u8),
    /// 21: fmi3FreeFMUState of slot n (of a null state if empty).
    FreeFmuState(u8),
    /// 22: a function the FMU does not support (modulo the list's length, plus the Model
    /// Exchange and Scheduled Execution instantiations), with one value reference.
    Unsupported(u8, VrPick),
    /// 23: fmi3GetVersion.
    GetVersion,
}

impl Op3 {
    /// The next call of the input.
    pub fn read(r: &mut Reader) -> Op3 {
        match r.u8() % 24 {
            0 => Op3::Instantiate(Instantiate {
                flags: r.u8(),
                name: r.u8(),
                token: r.u8(),
                resource: r.u8(),
            }),
            1 => Op3::FreeInstance(r.u8()),
            2 => {
                let flags = r.u8();
                let n = r.u8() % 5;
                Op3::SetDebugLogging(flags, (0..n).map(|_| r.u8()).collect())
            }
            3 => Op3::EnterInitializationMode(r.u8(), r.real(), r.real(), r.real()),
            4 => Op3::ExitInitializationMode,
            5 => Op3::Terminate,
            6 => Op3::Reset,
            7 => Op3::GetFloat64(r.picks(), r.n_values()),
            8 => Op3::GetInt32(r.picks(), r.n_values()),
            9 => Op3::GetBoolean(r.picks(), r.n_values()),
            10 => Op3::GetString(r.picks(), r.n_values()),
            11 => Op3::SetFloat64(r.picks(), r.n_values(), r.list(Reader::real)),
            12 => Op3::SetInt32(r.picks(), r.n_values(), r.list(Reader::int)),
            13 => Op3::SetBoolean(r.picks(), r.n_values(), r.list(Reader::u8)),
            14 => Op3::SetString(r.picks(), r.n_values(), r.list(Reader::string)),
            15 => Op3::GetOther(r.u8(), r.picks(), r.n_values()),
            16 => Op3::SetOther(r.u8(), r.picks(), r.n_values(), r.u8()),
            17 => Op3::NullArrays(r.u8(), r.u8()),
            18 => {
                let start = match r.u8() {
                    0 => None,
                    _ => Some(r.real()),
                };
                Op3::DoStep(start, r.real(), r.u8())
            }
            19 => Op3::GetFmuState(r.u8()),
            20 => Op3::SetFmuState(r.u8()),
            21 => Op3::FreeFmuState(r.u8()),
            22 => Op3::Unsupported(r.u8(), r.pick()),
            _ => Op3::GetVersion,
        }
    }
}

// ---------------------------------------------------------------------------------------
// The model description

/// The four types the FMUs have variables of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Main {
    Float64,
    Int32,
    Boolean,
    String,
}

impl Main {
    fn var_type(self) -> VarType {
        match self {
            Main::Float64 => VarType::Float64,
            Main::Int32 => VarType::Int32,
            Main::Boolean => VarType::Boolean,
            Main::String => VarType::String,
        }
    }
}

/// The variables of the model description, by type, and its capabilities.
struct Model3 {
    described: Described,
    caps: Capabilities,
    has_event_mode: bool,
    categories: Vec<String>,
    independent: Option<Vr>,
}

impl Model3 {
    fn new(target: &Target3) -> Model3 {
        let xml = target.model_description;
        let (described, _) = Described::new(target, |md, v| {
            let shape = md.shape(v, |_| None).expect("a fixed shape");
            shape.iter().product()
        });
        let vars = &described.vars;
        let declares = |attr: &str| driver::declares(xml, attr);
        let caps = Capabilities {
            event_mode_used: false,
            structural_parameters: xml.contains("causality=\"structuralParameter\""),
            tunable_structural_parameters: vars
                .iter()
                .any(|v| v.v.causality == "structuralParameter" && v.v.variability == "tunable"),
            get_set_state: declares("canGetAndSetFMUState"),
            serialize_state: declares("canSerializeFMUState"),
            directional_derivatives: declares("providesDirectionalDerivatives"),
            adjoint_derivatives: declares("providesAdjointDerivatives"),
            output_derivatives: xml.contains("maxOutputDerivativeOrder")
                && !xml.contains("maxOutputDerivativeOrder=\"0\""),
            per_element_dependencies: declares("providesPerElementDependencies"),
            evaluate_discrete_states: declares("providesEvaluateDiscreteStates"),
            clocks: xml.contains("<Clock"),
        };
        let categories = xml
            .split("<Category name=\"")
            .skip(1)
            .filter_map(|s| s.split('"').next())
            .map(str::to_string)
            .collect();
        let independent = vars
            .iter()
            .find(|v| v.v.causality == "independent")
            .map(|v| v.v.vr);
        Model3 {
            has_event_mode: declares("hasEventMode"),
            described,
            caps,
            categories,
            independent,
        }
    }

    fn vr(&self, t: VarType, pick: VrPick) -> Vr {
        match pick {
            VrPick::Known(i) => self.described.known(t, i as usize),
            VrPick::Special(i) => SPECIAL_VRS[i as usize % SPECIAL_VRS.len()],
            VrPick::Raw(r) => r,
        }
    }

    fn find(&self, t: VarType, vr: Vr) -> Option<&driver::Var> {
        self.described.find(t, vr)
    }

    /// The right nValues of `vrs` (an unknown reference counted as one value).
    fn right_n(&self, t: VarType, vrs: &[Vr]) -> usize {
        vrs.iter()
            .map(|&vr| self.find(t, vr).map_or(1, |v| v.count))
            .sum()
    }

    /// May the importer set `v` in `state` (FMI 3.0 section 2.3, the allowed function
    /// calls of each state; 4.2 for Step Mode)? Initial values are read from the start
    /// attribute: a variable without one (initial = "calculated") is never set.
    fn settable(v: &Variable, state: State) -> bool {
        let c = v.causality.as_str();
        let initial_set = v.variability != "constant"
            && c != "independent"
            && c != "calculatedParameter"
            && (v.start.is_some() || c == "input");
        match state {
            State::Instantiated | State::InitializationMode => initial_set,
            State::EventMode | State::StepMode => {
                c == "input" || (c == "parameter" && v.variability == "tunable")
            }
            State::ConfigurationMode => c == "structuralParameter",
            State::ReconfigurationMode => c == "structuralParameter" && v.variability == "tunable",
            _ => false,
        }
    }
}

// ---------------------------------------------------------------------------------------
// The logger

/// What the logger callback saw (one harness per thread).
#[derive(Default)]
struct LogState {
    /// Messages so far.
    count: usize,
    /// Of them, with a status other than fmi3OK.
    non_ok: usize,
    /// The last few, for a finding's report.
    last: Vec<(u32, String, String)>,
    /// Breaches seen inside the callback (reported by the harness, outside it).
    anomalies: Vec<String>,
}

thread_local! {
    static LOG: RefCell<LogState> = RefCell::new(LogState::default());
}

/// The instanceEnvironment the harness passes: the address of this byte.
static ENVIRONMENT: u8 = 0;

fn environment() -> Env {
    &ENVIRONMENT as *const u8 as *mut c_void
}

/// The harness's fmi3LogMessageCallback.
///
/// # Safety
/// Called by the FMU; strings are read only when not null.
unsafe extern "C" fn log_message(env: Env, status: St, category: S, message: S) {
    let text = |p: S| {
        if p.is_null() {
            None
        } else {
            // SAFETY: the standard's NUL-terminated string
            Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
        }
    };
    let (category, message) = (text(category), text(message));
    LOG.with(|l| {
        let mut l = l.borrow_mut();
        if env != environment() {
            l.anomalies.push(format!(
                "logMessage with instanceEnvironment {env:?}, not the one given"
            ));
        }
        if status > ffi::fmi3Status_fmi3Fatal {
            l.anomalies
                .push(format!("logMessage with the undefined status {status}"));
        }
        if category.is_none() || message.is_none() {
            l.anomalies.push(format!(
                "logMessage with a null string ({category:?}, {message:?})"
            ));
        }
        l.count += 1;
        if status != ffi::fmi3Status_fmi3OK {
            l.non_ok += 1;
        }
        if l.last.len() >= 8 {
            l.last.remove(0);
        }
        let entry = (
            status,
            category.unwrap_or_default(),
            message.unwrap_or_default(),
        );
        l.last.push(entry);
    });
}

/// Messages logged by one call.
#[derive(Debug, Clone, Copy, Default)]
struct Logged {
    all: usize,
    non_ok: usize,
}

fn log_counts() -> (usize, usize) {
    LOG.with(|l| {
        let l = l.borrow();
        (l.count, l.non_ok)
    })
}

/// Runs `f` and counts what the FMU logged meanwhile.
fn logged<R>(f: impl FnOnce() -> R) -> (R, Logged) {
    let (a, b) = log_counts();
    let r = f();
    let (c, d) = log_counts();
    (
        r,
        Logged {
            all: c - a,
            non_ok: d - b,
        },
    )
}

fn log_text() -> String {
    LOG.with(|l| {
        l.borrow()
            .last
            .iter()
            .map(|(s, c, t)| format!("[{s} {c}] {t}"))
            .collect::<Vec<_>>()
            .join(" | ")
    })
}

// ---------------------------------------------------------------------------------------
// The harness

/// A value a successful set stored.
#[derive(Debug, Clone, PartialEq)]
enum Stored {
    Real(f64),
    Int(i32),
    Bool(bool),
    Str(Vec<u8>),
}

/// What the harness knows of the instance beside its state machine (saved with a state).
#[derive(Debug, Clone, Default)]
struct Known {
    /// The time reached (None: unknown).
    time: Option<f64>,
    /// The stop time of fmi3EnterInitializationMode.
    stop: Option<f64>,
    /// The FMU's largest internal step.
    internal_step: Option<f64>,
    /// Values set: (value reference, element) -> value.
    stored: HashMap<(Vr, usize), Stored>,
}

/// The running harness: the instance, the oracle's view of it, the saved states.
struct Harness<'a> {
    api: &'a Api3,
    model: &'a Model3,
    core: Core<Possible, Known>,
    caps: Capabilities,
    /// The logger may be called (loggingOn, or fmi3SetDebugLogging turned it on).
    may_log: bool,
    /// Error messages are expected (loggingOn with a logger, not changed since).
    errors_logged: bool,
    resources: &'a str,
}

/// Does a string value name a device file (anywhere in it)?
fn names_device(text: &str) -> bool {
    ["dev", "proc", "sys"].iter().any(|p| text.contains(p))
}

/// A C string of arbitrary bytes: NULs dropped, at most 200 bytes, device paths replaced.
fn c_string(bytes: &[u8]) -> CString {
    driver::c_string(bytes, names_device)
}

/// Equal as the FMU stores values: reals within rounding (angles are converted at the
/// boundary), NaN equal to NaN.
fn same_real(a: f64, b: f64) -> bool {
    (a.is_nan() && b.is_nan()) || a == b || (a - b).abs() <= 1e-12 * a.abs().max(b.abs()) + 1e-300
}

const SENTINEL_REAL: u64 = 0x7FF8_0000_DEAD_BEEF;
const SENTINEL_INT: i32 = 0x5A5A_5A5A;
const SENTINEL_BYTE: u8 = 0xAA;
/// The number of slots past nValues a get must leave untouched.
const GUARD: usize = 8;
/// Most values of one get or set.
const MAX_VALUES: usize = 512;

static SENTINEL_STRING: u8 = 0;

impl driver::Harness for Harness<'_> {
    type Possible = Possible;
    type Known = Known;
    type Logged = Logged;
    type Op = Op3;

    fn core(&mut self) -> &mut Core<Possible, Known> {
        &mut self.core
    }

    fn state_fns(&self) -> &StateFns {
        &self.api.states
    }

    fn logged<R>(&self, f: impl FnOnce() -> R) -> (R, Logged) {
        logged(f)
    }

    /// Checks the logger's conduct during one call.
    fn check_log(&self, call: &str, logged: Logged) {
        let anomalies = LOG.with(|l| std::mem::take(&mut l.borrow_mut().anomalies));
        if !anomalies.is_empty() {
            self.fail(&format!("{call}: {anomalies:?}"));
        }
        if !self.may_log && logged.all > 0 {
            self.fail(&format!(
                "{call}: {} message(s) logged with logging off",
                logged.all
            ));
        }
    }

    fn check_state_call(&mut self, name: &str, s: St, l: Logged, restored: Option<Possible>) {
        self.check(Call::FmuState, name, s, l, restored);
    }

    fn fail(&self, what: &str) -> ! {
        panic!(
            "{what}; state(s) {:?}; log: {:?}",
            self.core.possible.states().collect::<Vec<_>>(),
            log_text()
        )
    }

    fn refuse(&self, call: &str, s: St, why: &str) {
        if success(s) || s == ffi::fmi3Status_fmi3Discard {
            self.fail(&format!("{call} returned {s} although {why}"));
        }
    }

    fn state_set_failed(&mut self, s: St) {
        if s != ffi::fmi3Status_fmi3Discard {
            // an error part-way: the values may be either's
            self.core.known.stored.clear();
            self.core.known.time = None;
        }
    }

    fn null_state_freed(&mut self, s: St) {
        if !self.core.instance.is_null()
            && self.core.possible.all_admit(Call::FmuState, &self.caps)
            && !success(s)
        {
            self.fail(&format!(
                "fmi3FreeFMUState of a null state returned {s}, not ignored"
            ));
        }
    }

    fn apply(&mut self, op: &Op3) -> bool {
        self.apply_op(op)
    }

    fn trace(&self) -> String {
        format!(
            "{:?}, time {:?}, log {:?}",
            self.core.possible.states().collect::<Vec<_>>(),
            self.core.known.time,
            log_text()
        )
    }
}

impl Harness<'_> {
    /// Checks `status` of `call` and moves the oracle; `restored` for fmi3SetFMUState.
    fn check(
        &mut self,
        call: Call,
        name: &str,
        status: St,
        logged: Logged,
        restored: Option<Possible>,
    ) {
        self.check_log(name, logged);
        if self.core.instance.is_null() {
            self.refuse(name, status, "there is no instance");
            return;
        }
        let before = self.core.possible;
        let forbidden = !before.admits(call, &self.caps);
        match before.after(call, status, restored, &self.caps) {
            Ok(p) => self.core.possible = p,
            Err(why) => self.fail(&format!("{name}: {why}")),
        }
        if before.contains(State::Fatal) {
            return;
        }
        if forbidden && status != ffi::fmi3Status_fmi3Error {
            self.fail(&format!(
                "{name} is forbidden in every possible state, yet returned {status}, not fmi3Error"
            ));
        }
        if status == ffi::fmi3Status_fmi3Error && self.errors_logged && logged.non_ok == 0 {
            let what = if forbidden {
                "a forbidden call"
            } else {
                "an error"
            };
            self.fail(&format!(
                "{name} returned fmi3Error ({what}) without logging why"
            ));
        }
    }

    fn instantiate(&mut self, op: Instantiate) {
        self.release();
        let f = |bit: u8| op.flags & (1 << bit) != 0;
        let (right_token, event_mode, logging_on, logger) = (f(0), f(1), f(2), f(3));
        let names: [Option<&CStr>; 6] = [
            Some(c"fuzzed"),
            Some(c""),
            None,
            Some(c" \t "),
            Some(c"Ausleger \u{e4}\u{f6} 1"),
            Some(c"b"),
        ];
        let name = names[op.name as usize % names.len()];
        let changed = {
            let mut t = self.model.described.token.as_bytes().to_vec();
            if let Some(c) = t.get_mut(1) {
                *c = if *c == b'0' { b'1' } else { b'0' };
            }
            CString::new(t).expect("no NUL")
        };
        let token: Option<&CStr> = if right_token {
            Some(self.model.described.token.as_c_str())
        } else {
            match op.token % 3 {
                0 => None,
                1 => Some(c"{00000000-0000-0000-0000-000000000000}"),
                _ => Some(changed.as_c_str()),
            }
        };
        let dir = self.resources.trim_end_matches('/');
        let resources = [
            Some(format!("{dir}/")),
            Some(dir.to_string()),
            None,
            Some(format!("file://{dir}/")),
            Some(format!("{dir}/missing/")),
            Some(String::new()),
        ];
        let resource = resources[op.resource as usize % resources.len()]
            .as_deref()
            .map(|s| CString::new(s).expect("no NUL"));
        let ptr = |s: Option<&CStr>| s.map_or(std::ptr::null(), CStr::as_ptr);
        let required: [Vr; 1] = [self.model.vr(VarType::Float64, VrPick::Known(op.name))];
        let n_required = f(6) as usize;
        let callback: ffi::fmi3LogMessageCallback = if logger { Some(log_message) } else { None };
        // the logger may be called while logging is on; a failed instantiation with logging
        // off must stay silent as well ("the logMessage callback function is not called")
        self.may_log = logging_on && logger;
        // SAFETY: valid strings (or null), a one-element array, the harness's callback.
        let (instance, l) = logged(|| unsafe {
            (self.api.instantiate)(
                ptr(name),
                ptr(token),
                resource.as_deref().map_or(std::ptr::null(), CStr::as_ptr),
                f(4),
                logging_on,
                event_mode,
                f(5),
                required.as_ptr(),
                n_required,
                environment(),
                callback,
                None,
            )
        });
        self.core.instance = instance;
        self.check_log("fmi3InstantiateCoSimulation", l);
        let blank = name.is_none_or(|n| n.to_bytes().iter().all(u8::is_ascii_whitespace));
        let refused = !right_token || (event_mode && !self.model.has_event_mode) || blank;
        if refused && !instance.is_null() {
            self.fail(&format!(
                "fmi3InstantiateCoSimulation gave an instance (token right: {right_token}, eventModeUsed: {event_mode}, name {name:?})"
            ));
        }
        if !refused && op.resource % 6 < 2 && instance.is_null() {
            self.fail("fmi3InstantiateCoSimulation failed with valid arguments");
        }
        if instance.is_null() && logging_on && logger && l.non_ok == 0 {
            self.fail("fmi3InstantiateCoSimulation failed without logging why");
        }
        self.core.possible = Possible::only(State::Instantiated);
        self.caps = Capabilities {
            event_mode_used: event_mode && !instance.is_null(),
            ..self.model.caps
        };
        self.errors_logged = logging_on && logger;
        self.core.known = Known {
            internal_step: self.model.described.internal_step.map(|(_, h)| h),
            ..Known::default()
        };
    }

    fn get_values(&mut self, t: Main, picks: &[VrPick], nv: NValues) {
        let ty = t.var_type();
        let vrs: Vec<Vr> = picks.iter().map(|&p| self.model.vr(ty, p)).collect();
        let right = self.model.right_n(ty, &vrs);
        let n = nv.apply(right).min(MAX_VALUES);
        let len = n.max(right) + GUARD;
        let c = self.core.instance;
        let name = format!("fmi3Get{t:?}");
        // what each element of the answer should be, where the harness knows it
        let mut expected: Vec<Option<Stored>> = vec![None; right];
        let mut at = 0;
        for &vr in &vrs {
            let count = self.model.find(ty, vr).map_or(1, |v| v.count);
            for e in 0..count {
                expected[at + e] = if Some(vr) == self.model.independent && t == Main::Float64 {
                    self.core.known.time.map(Stored::Real)
                } else {
                    self.core.known.stored.get(&(vr, e)).cloned()
                };
            }
            at += count;
        }
        // SAFETY: arrays of nvr references and of len >= nValues values.
        let (s, l, answer): (St, Logged, Vec<Option<Stored>>) = unsafe {
            match t {
                Main::Float64 => {
                    // the bits of the reals, to compare with the sentinel's
                    let (s, l, buf) = self.get_guarded(&name, SENTINEL_REAL, len, n, |b| {
                        (self.api.get_float64)(c, vrs.as_ptr(), vrs.len(), b as *mut f64, n)
                    });
                    let reals = buf[..right.min(n)].iter().map(|&x| f64::from_bits(x));
                    (s, l, reals.map(|x| Some(Stored::Real(x))).collect())
                }
                Main::Int32 => {
                    let (s, l, buf) = self.get_guarded(&name, SENTINEL_INT, len, n, |b| {
                        (self.api.get_int32)(c, vrs.as_ptr(), vrs.len(), b, n)
                    });
                    let ints = buf[..right.min(n)].iter();
                    (s, l, ints.map(|&x| Some(Stored::Int(x))).collect())
                }
                Main::Boolean => {
                    // read back as bytes: the FMU must write 0 or 1
                    let (s, l, buf) = self.get_guarded(&name, SENTINEL_BYTE, len, n, |b| {
                        (self.api.get_boolean)(c, vrs.as_ptr(), vrs.len(), b as *mut bool, n)
                    });
                    if success(s) {
                        if let Some(b) = buf[..n].iter().find(|&&b| b > 1) {
                            self.fail(&format!("{name} returned the Boolean byte {b:#x}"));
                        }
                    }
                    (
                        s,
                        l,
                        buf[..right.min(n)]
                            .iter()
                            .map(|&x| Some(Stored::Bool(x != 0)))
                            .collect(),
                    )
                }
                Main::String => {
                    let sentinel = &SENTINEL_STRING as *const u8 as S;
                    let (s, l, buf) = self.get_guarded(&name, sentinel, len, n, |b| {
                        (self.api.get_string)(c, vrs.as_ptr(), vrs.len(), b, n)
                    });
                    let mut answer = Vec::new();
                    if success(s) {
                        for &p in &buf[..right.min(n)] {
                            if p.is_null() || p == sentinel {
                                self.fail(&format!("{name} succeeded without a string ({p:?})"));
                            }
                            let bytes = CStr::from_ptr(p).to_bytes().to_vec();
                            if std::str::from_utf8(&bytes).is_err() {
                                self.fail(&format!("{name} returned a string that is not UTF-8"));
                            }
                            answer.push(Some(Stored::Str(bytes)));
                        }
                    }
                    (s, l, answer)
                }
            }
        };
        if let Some(vr) = self.model.described.unknown(ty, &vrs) {
            self.refuse(
                &name,
                s,
                &format!("value reference {vr} is no {t:?} variable"),
            );
        }
        if n != right {
            self.refuse(
                &name,
                s,
                &format!("nValues is {n}, the variables have {right}"),
            );
        }
        if success(s) && n == right {
            for (i, (want, got)) in expected.iter().zip(&answer).enumerate() {
                let (Some(want), Some(got)) = (want, got) else {
                    continue;
                };
                let same = match (want, got) {
                    (Stored::Real(a), Stored::Real(b)) => same_real(*a, *b),
                    (a, b) => a == b,
                };
                if !same {
                    self.fail(&format!(
                        "{name} of {vrs:?}: value {i} is {got:?}, the harness set or reached {want:?}"
                    ));
                }
            }
        }
        self.check(Call::Get, &name, s, l, None);
    }

    /// Calls the get `name` into `len` values of `sentinel`; fails if it wrote past
    /// the first `n`.
    fn get_guarded<T: Copy + PartialEq>(
        &self,
        name: &str,
        sentinel: T,
        len: usize,
        n: usize,
        get: impl FnOnce(*mut T) -> St,
    ) -> (St, Logged, Vec<T>) {
        let mut buf = vec![sentinel; len];
        let (s, l) = logged(|| get(buf.as_mut_ptr()));
        if buf[n..].iter().any(|&x| x != sentinel) {
            self.fail(&format!("{name} wrote past nValues = {n}"));
        }
        (s, l, buf)
    }

    /// Checks a set's status against the variables' rules, records what it stored, then
    /// checks the state machine.
    fn after_set(&mut self, t: Main, vrs: &[Vr], n: usize, values: &[Stored], s: St, l: Logged) {
        let ty = t.var_type();
        let name = format!("fmi3Set{t:?}");
        let right = self.model.right_n(ty, vrs);
        if n != right {
            self.refuse(
                &name,
                s,
                &format!("nValues is {n}, the variables have {right}"),
            );
        }
        let possible = self.core.possible;
        for why in self
            .model
            .described
            .unsettable(ty, vrs, possible, Model3::settable)
        {
            self.refuse(&name, s, &why);
        }
        if n == right
            && values
                .iter()
                .take(n)
                .any(|v| *v == Stored::Str(b"<null>".to_vec()))
        {
            self.refuse(&name, s, "a value is a null string");
        }
        let stored = success(s) && n == right;
        let mut at = 0;
        for &vr in vrs {
            let count = self.model.find(ty, vr).map_or(1, |v| v.count);
            for e in 0..count {
                if stored {
                    self.core
                        .known
                        .stored
                        .insert((vr, e), values[at + e].clone());
                } else {
                    self.core.known.stored.remove(&(vr, e));
                }
            }
            if let (true, Some((h_vr, _)), Some(Stored::Real(h))) =
                (stored, self.model.described.internal_step, values.get(at))
            {
                if vr == h_vr && t == Main::Float64 {
                    self.core.known.internal_step = Some(*h);
                }
            }
            at += count;
        }
        self.check(Call::Set, &name, s, l, None);
    }

    fn set_values<T: Clone>(
        &mut self,
        t: Main,
        picks: &[VrPick],
        nv: NValues,
        pattern: &[T],
        conv: impl Fn(&T) -> Stored,
    ) {
        let ty = t.var_type();
        let vrs: Vec<Vr> = picks.iter().map(|&p| self.model.vr(ty, p)).collect();
        let right = self.model.right_n(ty, &vrs);
        let n = nv.apply(right).min(MAX_VALUES);
        let stored: Vec<Stored> = (0..n.max(right))
            .map(|i| conv(&pattern[i % pattern.len()]))
            .collect();
        let c = self.core.instance;
        // SAFETY: arrays of nvr references and of at least nValues values.
        let (s, l) = unsafe {
            match t {
                Main::Float64 => {
                    let v: Vec<f64> = stored
                        .iter()
                        .map(|x| match x {
                            Stored::Real(x) => *x,
                            _ => 0.0,
                        })
                        .collect();
                    logged(|| (self.api.set_float64)(c, vrs.as_ptr(), vrs.len(), v.as_ptr(), n))
                }
                Main::Int32 => {
                    let v: Vec<i32> = stored
                        .iter()
                        .map(|x| match x {
                            Stored::Int(x) => *x,
                            _ => 0,
                        })
                        .collect();
                    logged(|| (self.api.set_int32)(c, vrs.as_ptr(), vrs.len(), v.as_ptr(), n))
                }
                Main::Boolean => unreachable!("set_booleans"),
                Main::String => {
                    let strings: Vec<Option<CString>> = stored
                        .iter()
                        .map(|x| match x {
                            Stored::Str(b) if b == b"<null>" => None,
                            Stored::Str(b) => Some(CString::new(b.clone()).expect("no NUL")),
                            _ => None,
                        })
                        .collect();
                    let ptrs: Vec<S> = strings
                        .iter()
                        .map(|s| s.as_deref().map_or(std::ptr::null(), CStr::as_ptr))
                        .collect();
                    logged(|| (self.api.set_string)(c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr(), n))
                }
            }
        };
        self.after_set(t, &vrs, n, &stored, s, l);
    }

    /// fmi3SetBoolean with any bytes (a C bool holding another byte than 0 or 1).
    fn set_booleans(&mut self, picks: &[VrPick], nv: NValues, bytes: &[u8]) {
        let vrs: Vec<Vr> = picks
            .iter()
            .map(|&p| self.model.vr(VarType::Boolean, p))
            .collect();
        let right = self.model.right_n(VarType::Boolean, &vrs);
        let n = nv.apply(right).min(MAX_VALUES);
        let raw: Vec<u8> = (0..n.max(right)).map(|i| bytes[i % bytes.len()]).collect();
        let c = self.core.instance;
        // SAFETY: arrays of nvr references and of at least nValues bytes.
        let (s, l) = logged(|| unsafe {
            (self.api.set_boolean)(c, vrs.as_ptr(), vrs.len(), raw.as_ptr() as *const bool, n)
        });
        let stored: Vec<Stored> = raw.iter().map(|&b| Stored::Bool(b != 0)).collect();
        self.after_set(Main::Boolean, &vrs, n, &stored, s, l);
    }

    fn other_type(&mut self, get: bool, which: u8, picks: &[VrPick], nv: NValues, fill: u8) {
        let api = self.api;
        let ty = &api.other[which as usize % api.other.len()];
        // no FMU here has variables of these types: every reference is unknown
        let vrs: Vec<Vr> = picks
            .iter()
            .map(|&p| self.model.vr(VarType::Binary, p))
            .collect();
        let n = nv.apply(vrs.len()).min(MAX_VALUES);
        let mut buf = vec![u64::from_ne_bytes([fill; 8]); n.max(vrs.len()) + GUARD];
        let before = buf.clone();
        let f = if get { ty.get } else { ty.set };
        let c = self.core.instance;
        // SAFETY: a buffer of more than nValues 8-byte slots.
        let (s, l) = logged(|| unsafe { f(c, vrs.as_ptr(), vrs.len(), buf.as_mut_ptr(), n) });
        let name = format!("fmi3{}{}", if get { "Get" } else { "Set" }, ty.name);
        if buf[n..] != before[n..] {
            self.fail(&format!("{name} wrote past nValues = {n}"));
        }
        if !vrs.is_empty() {
            self.refuse(&name, s, "the FMU has no variable of the type");
        }
        if n != vrs.len() && ty.call_get == Call::Get {
            self.refuse(
                &name,
                s,
                &format!("nValues is {n} for {} references", vrs.len()),
            );
        }
        let call = if get { ty.call_get } else { ty.call_set };
        self.check(call, &name, s, l, None);
    }

    fn null_arrays(&mut self, which: u8, n: u8) {
        let count = n as usize % 8 + 1;
        let t = [Main::Float64, Main::Int32, Main::Boolean, Main::String][which as usize % 4];
        let get = which & 4 == 0;
        let null_vrs = which & 8 == 0;
        let ty = t.var_type();
        let vrs = vec![self.model.vr(ty, VrPick::Known(0)); count];
        let right = self.model.right_n(ty, &vrs);
        let vr_ptr = if null_vrs {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let real = vec![0.0f64; right];
        let int = vec![0i32; right];
        let boolean = vec![0u8; right];
        let strings = vec![c"table.csv".as_ptr(); right];
        let c = self.core.instance;
        let values_null = !null_vrs;
        let p = |v: *const u8| if values_null { std::ptr::null() } else { v };
        // SAFETY: null arrays are the case under test; the FMU must check them. The other
        // array is valid.
        let (s, l) = logged(|| unsafe {
            match (t, get) {
                (Main::Float64, true) => {
                    (self.api.get_float64)(c, vr_ptr, count, p(real.as_ptr() as _) as _, right)
                }
                (Main::Int32, true) => {
                    (self.api.get_int32)(c, vr_ptr, count, p(int.as_ptr() as _) as _, right)
                }
                (Main::Boolean, true) => {
                    (self.api.get_boolean)(c, vr_ptr, count, p(boolean.as_ptr()) as _, right)
                }
                (Main::String, true) => {
                    (self.api.get_string)(c, vr_ptr, count, p(strings.as_ptr() as _) as _, right)
                }
                (Main::Float64, false) => {
                    (self.api.set_float64)(c, vr_ptr, count, p(real.as_ptr() as _) as _, right)
                }
                (Main::Int32, false) => {
                    (self.api.set_int32)(c, vr_ptr, count, p(int.as_ptr() as _) as _, right)
                }
                (Main::Boolean, false) => {
                    (self.api.set_boolean)(c, vr_ptr, count, p(boolean.as_ptr()) as _, right)
                }
                (Main::String, false) => {
                    (self.api.set_string)(c, vr_ptr, count, p(strings.as_ptr() as _) as _, right)
                }
            }
        });
        let name = format!("fmi3{}{t:?}", if get { "Get" } else { "Set" });
        self.refuse(&name, s, "an array is null");
        if !get && !success(s) {
            for &vr in &vrs {
                self.core.known.stored.retain(|k, _| k.0 != vr);
            }
        }
        self.check(if get { Call::Get } else { Call::Set }, &name, s, l, None);
    }

    fn do_step(&mut self, start: Option<Real>, h: Real, flags: u8) {
        let h = h.among(REALS);
        if driver::too_long(h, self.core.known.internal_step) {
            return;
        }
        let t = match start {
            None => self.core.known.time.unwrap_or(0.0),
            Some(x) => x.among(REALS),
        };
        let mut news = [SENTINEL_BYTE; 3];
        let mut last = f64::from_bits(SENTINEL_REAL);
        let c = self.core.instance;
        let p = news.as_mut_ptr() as *mut bool;
        // SAFETY: four valid out-arguments, the Booleans read back as bytes.
        let (s, l) = logged(|| unsafe {
            (self.api.do_step)(c, t, h, flags & 1 != 0, p, p.add(1), p.add(2), &mut last)
        });
        let name = "fmi3DoStep";
        if news.iter().any(|&b| b > 1) || last.to_bits() == SENTINEL_REAL {
            self.fail(&format!(
                "{name} returned {s} and left out-arguments unwritten or not Boolean: {news:x?}, lastSuccessfulTime {last:?}"
            ));
        }
        if success(s) {
            if news != [0, 0, 0] {
                self.fail(&format!(
                    "{name} succeeded with eventHandlingNeeded, terminateSimulation, earlyReturn = {news:?}"
                ));
            }
            if !(t.is_finite() && h.is_finite() && h > 0.0) {
                self.fail(&format!("{name} succeeded from {t} with the step {h}"));
            }
            if last != t + h {
                self.fail(&format!(
                    "{name} from {t} by {h}: lastSuccessfulTime {last}, not {}",
                    t + h
                ));
            }
            if let Some(stop) = self.core.known.stop {
                if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                    self.fail(&format!(
                        "{name} computed to {} past the stop time {stop}",
                        t + h
                    ));
                }
            }
            self.core.known.time = Some(last);
        } else if s != ffi::fmi3Status_fmi3Discard {
            self.core.known.time = None;
        }
        self.check(Call::DoStep, name, s, l, None);
    }

    fn set_debug_logging(&mut self, flags: u8, cats: &[u8]) {
        let on = flags & 1 != 0;
        let null = flags & 2 != 0 && !cats.is_empty();
        let names: Vec<CString> = cats
            .iter()
            .map(|&b| match b % 6 {
                i @ 0..=2 => CString::new(
                    self.model
                        .categories
                        .get(i as usize)
                        .cloned()
                        .unwrap_or_default(),
                )
                .expect("no NUL"),
                3 => c"noSuchCategory".into(),
                4 => c"".into(),
                _ => c_string(&[b, b'x', b]),
            })
            .collect();
        let ptrs: Vec<S> = names.iter().map(|s| s.as_ptr()).collect();
        let p = if null {
            std::ptr::null()
        } else {
            ptrs.as_ptr()
        };
        if on {
            self.may_log = true;
        }
        let c = self.core.instance;
        // SAFETY: n valid C strings (or a null array, the case under test).
        let (s, l) = logged(|| unsafe { (self.api.set_debug_logging)(c, on, ptrs.len(), p) });
        if null {
            self.refuse("fmi3SetDebugLogging", s, "its category array is null");
        }
        let errors = self.model.categories.first().map(String::as_str);
        let keeps_errors = cats.is_empty()
            || names
                .iter()
                .any(|n| Some(n.to_str().unwrap_or("")) == errors);
        if !(on && success(s) && keeps_errors) {
            self.errors_logged = false;
        }
        self.check(Call::SetDebugLogging, "fmi3SetDebugLogging", s, l, None);
    }

    fn unsupported(&mut self, which: u8, pick: VrPick) {
        let api = self.api;
        let n = api.unsupported.len() + 2;
        let i = which as usize % n;
        let vr = self.model.vr(VarType::Float64, pick);
        if i >= api.unsupported.len() {
            // the instantiations of the interfaces the model description does not declare
            let logging_on = which & 0x80 != 0;
            let name = if i == n - 2 {
                "fmi3InstantiateModelExchange"
            } else {
                "fmi3InstantiateScheduledExecution"
            };
            let token = self.model.described.token.as_ptr();
            let res = CString::new(self.resources).expect("no NUL");
            let saved = self.may_log;
            self.may_log = logging_on;
            // SAFETY: valid strings, the harness's callback.
            let (inst, l) = logged(|| unsafe {
                if i == n - 2 {
                    (api.instantiate_me)(
                        c"me".as_ptr(),
                        token,
                        res.as_ptr(),
                        false,
                        logging_on,
                        environment(),
                        Some(log_message),
                    )
                } else {
                    (api.instantiate_se)(
                        c"se".as_ptr(),
                        token,
                        res.as_ptr(),
                        false,
                        logging_on,
                        environment(),
                        Some(log_message),
                        None,
                        None,
                        None,
                    )
                }
            });
            self.check_log(name, l);
            self.may_log = saved;
            if !inst.is_null() {
                self.fail(&format!(
                    "{name} gave an instance of an interface the FMU does not declare"
                ));
            }
            if logging_on && l.non_ok == 0 {
                self.fail(&format!("{name} failed without logging why"));
            }
            return;
        }
        let u = &api.unsupported[i];
        let declared = Capabilities {
            event_mode_used: self.model.has_event_mode,
            ..self.model.caps
        };
        let reachable = [
            State::Instantiated,
            State::InitializationMode,
            State::StepMode,
            State::Terminated,
        ];
        let event_mode = self.model.has_event_mode.then_some(State::EventMode);
        if reachable
            .into_iter()
            .chain(event_mode)
            .any(|st| Possible::only(st).admits(u.call, &declared))
        {
            panic!("harness: {} is in the list of unsupported functions, yet the model description declares it", u.name);
        }
        let c = self.core.instance;
        let mut scratch = Scratch::new(vr);
        // SAFETY: the wrapper passes small valid arrays.
        let (s, l) = logged(|| unsafe { (u.f)(c, &mut scratch) });
        self.check(u.call, u.name, s, l, None);
    }

    fn apply_op(&mut self, op: &Op3) -> bool {
        let c = self.core.instance;
        match op {
            Op3::Instantiate(i) => self.instantiate(*i),
            Op3::FreeInstance(mode) => {
                if mode & 1 == 0 {
                    // SAFETY: a null instance is ignored by the standard.
                    let ((), l) =
                        logged(|| unsafe { (self.api.states.free_instance)(std::ptr::null_mut()) });
                    self.check_log("fmi3FreeInstance(NULL)", l);
                } else {
                    // the instance frees its states itself ("frees all the allocated memory")
                    for slot in &mut self.core.slots {
                        *slot = None;
                    }
                    // SAFETY: the instance came from this API (or is null).
                    let ((), l) = logged(|| unsafe { (self.api.states.free_instance)(c) });
                    self.check_log("fmi3FreeInstance", l);
                    self.core.instance = std::ptr::null_mut();
                    return false;
                }
            }
            Op3::SetDebugLogging(flags, cats) => self.set_debug_logging(*flags, cats),
            Op3::EnterInitializationMode(flags, tol, start, stop) => {
                let (t0, t1) = (start.among(REALS), stop.among(REALS));
                let stop_defined = flags & 2 != 0;
                // SAFETY: an instance of this API (or null).
                let (s, l) = logged(|| unsafe {
                    (self.api.enter_initialization_mode)(
                        c,
                        flags & 1 != 0,
                        tol.among(REALS),
                        t0,
                        stop_defined,
                        t1,
                    )
                });
                if success(s) {
                    self.core.known.time = Some(t0);
                    self.core.known.stop = stop_defined.then_some(t1);
                } else if s != ffi::fmi3Status_fmi3Discard {
                    self.core.known.time = None;
                }
                self.check(
                    Call::EnterInitializationMode,
                    "fmi3EnterInitializationMode",
                    s,
                    l,
                    None,
                );
            }
            Op3::ExitInitializationMode => {
                // SAFETY: as above.
                let (s, l) = logged(|| unsafe { (self.api.exit_initialization_mode)(c) });
                self.check(
                    Call::ExitInitializationMode,
                    "fmi3ExitInitializationMode",
                    s,
                    l,
                    None,
                );
            }
            Op3::Terminate => {
                // SAFETY: as above.
                let (s, l) = logged(|| unsafe { (self.api.terminate)(c) });
                self.check(Call::Terminate, "fmi3Terminate", s, l, None);
            }
            Op3::Reset => {
                // SAFETY: as above.
                let (s, l) = logged(|| unsafe { (self.api.reset)(c) });
                if s != ffi::fmi3Status_fmi3Discard {
                    // the start values again, or (after an error) unknown
                    self.core.known = Known {
                        internal_step: self.model.described.internal_step.map(|(_, h)| h),
                        ..Known::default()
                    };
                }
                self.check(Call::Reset, "fmi3Reset", s, l, None);
            }
            Op3::GetFloat64(p, n) => self.get_values(Main::Float64, p, *n),
            Op3::GetInt32(p, n) => self.get_values(Main::Int32, p, *n),
            Op3::GetBoolean(p, n) => self.get_values(Main::Boolean, p, *n),
            Op3::GetString(p, n) => self.get_values(Main::String, p, *n),
            Op3::SetFloat64(p, n, v) => {
                self.set_values(Main::Float64, p, *n, v, |x| Stored::Real(x.among(REALS)))
            }
            Op3::SetInt32(p, n, v) => {
                self.set_values(Main::Int32, p, *n, v, |x| Stored::Int(x.among(INTS)))
            }
            Op3::SetBoolean(p, n, v) => self.set_booleans(p, *n, v),
            Op3::SetString(p, n, v) => self.set_values(Main::String, p, *n, v, |x| match x {
                StrPick::Listed(i) => {
                    let b = LISTED_STRINGS[*i as usize % LISTED_STRINGS.len()];
                    Stored::Str(if b == b"<null>" {
                        b.to_vec()
                    } else {
                        c_string(b).into_bytes()
                    })
                }
                StrPick::Bytes(b) => Stored::Str(c_string(b).into_bytes()),
            }),
            Op3::GetOther(w, p, n) => self.other_type(true, *w, p, *n, 0),
            Op3::SetOther(w, p, n, fill) => self.other_type(false, *w, p, *n, *fill),
            Op3::NullArrays(w, n) => self.null_arrays(*w, *n),
            Op3::DoStep(start, h, flags) => self.do_step(*start, *h, *flags),
            Op3::GetFmuState(i) => self.get_state(*i as usize % 4),
            Op3::SetFmuState(i) => self.set_state(*i as usize % 4),
            Op3::FreeFmuState(i) => self.free_slot(*i as usize % 4),
            Op3::Unsupported(w, p) => self.unsupported(*w, *p),
            Op3::GetVersion => {
                // SAFETY: the standard's static string.
                let v = unsafe { CStr::from_ptr((self.api.get_version)()) };
                if v.to_bytes() != b"3.0" {
                    self.fail(&format!("fmi3GetVersion returned {v:?}"));
                }
            }
        }
        true
    }
}

/// Runs the calls of `data` on a fresh instance of `target` (loggingOn = false, a logger;
/// resources in a temporary folder holding a small force table `table.csv`), then frees
/// everything.
pub fn run(target: &Target3, data: &[u8]) {
    let model = driver::model(target.model_description, || Model3::new(target));
    let resources = format!("{}/", crate::resources::dir().display());
    LOG.with(|l| *l.borrow_mut() = LogState::default());
    let mut h = Harness {
        api: &target.api,
        model,
        core: Core::new(Possible::only(State::Instantiated), Known::default()),
        caps: model.caps,
        may_log: false,
        errors_logged: false,
        resources: &resources,
    };
    h.instantiate(Instantiate {
        flags: 0b1001,
        name: 0,
        token: 0,
        resource: 0,
    });
    if h.core.instance.is_null() {
        panic!("fmi3InstantiateCoSimulation failed: {:?}", log_text());
    }
    let mut r = Reader::new(data);
    let ops = std::iter::from_fn(|| (!r.is_empty()).then(|| Op3::read(&mut r)));
    driver::drive(&mut h, ops);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_byte_format_reads_as_documented() {
        let mut r = Reader::new(&[18, 0, 6, 0, 11, 1, 0xE1, 3, 0, 0xF0]);
        assert!(matches!(
            Op3::read(&mut r),
            Op3::DoStep(None, Real::Special(6), 0)
        ));
        match Op3::read(&mut r) {
            Op3::SetFloat64(p, NValues(3), v) => {
                assert!(matches!(p[..], [VrPick::Special(1)]));
                assert!(matches!(v[..], [Real::Raw(x)] if x == 0.0));
            }
            other => panic!("{other:?}"),
        }
        assert!(r.is_empty());
        assert_eq!(NValues(0).apply(7), 7);
        assert_eq!(NValues(2).apply(7), 9);
        assert_eq!(NValues(17).apply(7), 5);
        assert_eq!(NValues(40).apply(7), 8);
    }
}
