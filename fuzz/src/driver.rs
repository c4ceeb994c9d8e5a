//! What the FMI 2.0 and FMI 3.0 call-sequence drivers ([`crate::sequence`],
//! [`crate::sequence3`]) share: the FMU under test, the values the inputs pick from, the
//! model description's variables, the bound on a step's work, the saved FMU states and
//! what the harness knew when it saved them, and the loop that applies an input's calls.
//!
//! Each version keeps its input format, its entry points, its oracle and its checks; it
//! plugs them in through [`Harness`].

use crate::states::{StateList, StateSet};
use arbitrary::Arbitrary;
use fmi_description::{ModelDescription, VarType, Variable};
use std::any::Any;
use std::cell::RefCell;
use std::collections::HashMap;
use std::ffi::{c_uint, c_void, CString};
use std::fmt::Debug;

/// An instance: `fmi2Component` and `fmi3Instance` alike.
pub type Instance = *mut c_void;
/// An FMU state: `fmi2FMUstate` and `fmi3FMUState` alike.
pub type FmuState = *mut c_void;
/// A status: `fmi2Status` and `fmi3Status` alike (OK 0, Warning 1, Discard 2, Error 3,
/// Fatal 4; FMI 2.0 adds Pending 5).
pub type Status = c_uint;
/// A value reference of either version.
pub type Vr = u32;

/// Most internal steps one step may cost (the FMU's `h_internal` sub-steps).
pub const MAX_SUBSTEPS: f64 = 20_000.0;

/// Most calls of one input.
pub const MAX_OPS: usize = 256;

/// fmi2OK or fmi2Warning; fmi3OK or fmi3Warning.
pub fn success(s: Status) -> bool {
    s == fmi_sys::fmi2::fmi2Status_fmi2OK || s == fmi_sys::fmi2::fmi2Status_fmi2Warning
}

const _: () = assert!(
    fmi_sys::fmi2::fmi2Status_fmi2OK == fmi_sys::fmi3::fmi3Status_fmi3OK
        && fmi_sys::fmi2::fmi2Status_fmi2Warning == fmi_sys::fmi3::fmi3Status_fmi3Warning
);

/// Is a step of size `h` more work than the harness lets one input do: more than
/// [`MAX_SUBSTEPS`] internal steps of `internal_step` (a step beyond 2·10⁹ of them, which
/// the FMU refuses, is made)?
pub fn too_long(h: f64, internal_step: Option<f64>) -> bool {
    internal_step.is_some_and(|hi| {
        let m = h / hi;
        m.is_finite() && m > MAX_SUBSTEPS && m <= 2e9
    })
}

/// A C string of arbitrary bytes: NULs dropped, at most 200 bytes, and replaced when
/// `names_device` says the text names a device file (a force table on `/dev/zero` would
/// read forever).
pub fn c_string(bytes: &[u8], names_device: fn(&str) -> bool) -> CString {
    let mut b: Vec<u8> = bytes
        .iter()
        .copied()
        .filter(|&c| c != 0)
        .take(200)
        .collect();
    if names_device(&String::from_utf8_lossy(&b)) {
        b = b"device-path-replaced".to_vec();
    }
    CString::new(b).expect("no NUL")
}

// ---------------------------------------------------------------------------------------
// The values

/// The values a real takes most often in trouble (the seeds pick them by index; the FMI
/// 2.0 inputs among the first 22).
pub const SPECIAL_REALS: [f64; 24] = [
    0.0,                // 0
    -0.0,               // 1
    1.0,                // 2
    -1.0,               // 3
    0.5,                // 4
    1e-3,               // 5
    0.01,               // 6
    0.1,                // 7
    2.2,                // 8
    60.0,               // 9
    1e-9,               // 10
    1e9,                // 11
    1e300,              // 12
    -1e300,             // 13
    f64::MAX,           // 14
    f64::MIN_POSITIVE,  // 15
    5e-324,             // 16
    f64::NAN,           // 17
    f64::INFINITY,      // 18
    f64::NEG_INFINITY,  // 19
    90.0,               // 20
    -30.0,              // 21
    1000.0,             // 22
    -f64::MIN_POSITIVE, // 23
];

/// The edges an integer takes most often (the FMI 2.0 inputs pick among the first 8).
pub const SPECIAL_INTS: [i32; 9] = [0, 1, -1, 2, 200, 201, i32::MIN, i32::MAX, 10];

/// A real value: any bit pattern, or one of [`SPECIAL_REALS`].
#[derive(Debug, Clone, Copy, Arbitrary)]
pub enum Real {
    /// Any f64.
    Raw(f64),
    /// [`SPECIAL_REALS`]`[i % n]`, `n` the version's number of them.
    Special(u8),
}

impl Real {
    /// The value, a special one picked among the first `n` of [`SPECIAL_REALS`].
    pub fn among(self, n: usize) -> f64 {
        match self {
            Real::Raw(x) => x,
            Real::Special(i) => SPECIAL_REALS[i as usize % n],
        }
    }
}

/// An integer: any, or one of [`SPECIAL_INTS`].
#[derive(Debug, Clone, Copy, Arbitrary)]
pub enum Int {
    /// Any i32.
    Raw(i32),
    /// [`SPECIAL_INTS`]`[i % n]`, `n` the version's number of them.
    Special(u8),
}

impl Int {
    /// The value, a special one picked among the first `n` of [`SPECIAL_INTS`].
    pub fn among(self, n: usize) -> i32 {
        match self {
            Int::Raw(x) => x,
            Int::Special(i) => SPECIAL_INTS[i as usize % n],
        }
    }
}

// ---------------------------------------------------------------------------------------
// The FMU and its model description

/// One FMU under test: `A` its entry points.
pub struct Target<A> {
    /// Its entry points.
    pub api: A,
    /// Its modelDescription.xml.
    pub model_description: &'static str,
    /// The parameter that bounds its internal step (with its start value), if any.
    pub internal_step: Option<&'static str>,
}

/// One variable and its number of values (1 but for an FMI 3.0 array).
pub struct Var {
    /// The variable.
    pub v: Variable,
    /// Its number of values.
    pub count: usize,
}

/// What both versions read of a model description.
pub struct Described {
    /// The GUID (FMI 2.0) or instantiation token (FMI 3.0).
    pub token: CString,
    /// The variables, in file order.
    pub vars: Vec<Var>,
    /// The internal-step parameter's reference and start value.
    pub internal_step: Option<(Vr, f64)>,
}

impl Described {
    /// The model description of `target` (parsed with boomsim's own reader), each
    /// variable's number of values from `count`, and the parsed description.
    pub fn new<A>(
        target: &Target<A>,
        count: impl Fn(&ModelDescription, &Variable) -> usize,
    ) -> (Described, ModelDescription) {
        let md = ModelDescription::parse(target.model_description)
            .expect("the shipped model description parses");
        let vars = md
            .variables
            .iter()
            .map(|v| Var {
                v: v.clone(),
                count: count(&md, v),
            })
            .collect();
        let internal_step = target.internal_step.map(|name| {
            let v = md.variable(name).expect("internal step parameter declared");
            let start = v
                .start
                .as_deref()
                .and_then(|s| s.parse().ok())
                .expect("start");
            (v.vr, start)
        });
        let described = Described {
            token: CString::new(md.guid.clone()).expect("token"),
            vars,
            internal_step,
        };
        (described, md)
    }

    /// The variables of type `t`, in file order.
    pub fn of_type(&self, t: VarType) -> impl Iterator<Item = &Var> {
        self.vars.iter().filter(move |v| v.v.var_type == t)
    }

    /// The reference of the `i`-th variable of type `t` (modulo their number), or `i`
    /// itself when there is none.
    pub fn known(&self, t: VarType, i: usize) -> Vr {
        let n = self.of_type(t).count();
        match self.of_type(t).nth(i % n.max(1)) {
            Some(v) => v.v.vr,
            None => i as Vr,
        }
    }

    /// The variable of type `t` with reference `vr`.
    pub fn find(&self, t: VarType, vr: Vr) -> Option<&Var> {
        self.of_type(t).find(|v| v.v.vr == vr)
    }

    /// The first of `vrs` that is no variable of type `t`.
    pub fn unknown(&self, t: VarType, vrs: &[Vr]) -> Option<Vr> {
        vrs.iter().copied().find(|&vr| self.find(t, vr).is_none())
    }

    /// Why a set of `vrs` of type `t` must not succeed while the instance may be in any
    /// state of `possible`: a reference that is no variable of the type, a variable that
    /// `settable` lets be set in none of the states.
    pub fn unsettable<S: StateList>(
        &self,
        t: VarType,
        vrs: &[Vr],
        possible: StateSet<S>,
        settable: fn(&Variable, S) -> bool,
    ) -> Vec<String> {
        let mut why = Vec::new();
        for &vr in vrs {
            match self.find(t, vr) {
                None => why.push(format!("value reference {vr} is no {t:?} variable")),
                Some(v) if !possible.states().any(|st| settable(&v.v, st)) => why.push(format!(
                    "{} ({}, {}) cannot be set in {:?}",
                    v.v.name,
                    v.v.causality,
                    v.v.variability,
                    possible.states().collect::<Vec<_>>()
                )),
                Some(_) => {}
            }
        }
        why
    }
}

/// Does the model description's text set the attribute `attr` to true?
pub fn declares(xml: &str, attr: &str) -> bool {
    xml.contains(&format!("{attr}=\"true\""))
}

/// The model of `key` (a target's model description), built by `build` the first time
/// (one per fuzz target; the tests run several in one thread).
pub fn model<M: 'static>(key: &'static str, build: impl FnOnce() -> M) -> &'static M {
    thread_local! {
        static MODELS: RefCell<HashMap<(usize, std::any::TypeId), &'static dyn Any>> =
            RefCell::new(HashMap::new());
    }
    let key = (key.as_ptr() as usize, std::any::TypeId::of::<M>());
    let found = MODELS.with(|m| m.borrow().get(&key).copied());
    let any = found.unwrap_or_else(|| {
        let made: &'static dyn Any = Box::leak(Box::new(build()));
        MODELS.with(|m| m.borrow_mut().insert(key, made));
        made
    });
    any.downcast_ref().expect("one model type per key")
}

// ---------------------------------------------------------------------------------------
// The instance and its saved FMU states

/// A saved FMU state and what the harness knew when it was saved.
pub struct Slot<P, K> {
    /// The FMU's state.
    pub state: FmuState,
    /// The states the instance might have been in.
    pub possible: P,
    /// What the harness knew besides.
    pub known: K,
}

/// The number of FMU-state slots an input addresses.
pub const SLOTS: usize = 4;

/// The instance under test, the oracle's view of it and the saved FMU states: `P` the set
/// of states it may be in, `K` what the harness knows besides (saved with a state).
pub struct Core<P, K> {
    /// The instance (null: none).
    pub instance: Instance,
    /// The states it may be in.
    pub possible: P,
    /// What the harness knows besides.
    pub known: K,
    /// The saved FMU states.
    pub slots: [Option<Slot<P, K>>; SLOTS],
}

impl<P, K> Core<P, K> {
    /// No instance yet, the oracle at `possible`, no saved states.
    pub fn new(possible: P, known: K) -> Self {
        Core {
            instance: std::ptr::null_mut(),
            possible,
            known,
            slots: Default::default(),
        }
    }
}

/// The FMU-state functions, of the same C signature in both versions.
pub struct StateFns {
    /// fmi2GetFMUstate, fmi3GetFMUState.
    pub get: unsafe extern "C" fn(Instance, *mut FmuState) -> Status,
    /// fmi2SetFMUstate, fmi3SetFMUState.
    pub set: unsafe extern "C" fn(Instance, FmuState) -> Status,
    /// fmi2FreeFMUstate, fmi3FreeFMUState.
    pub free: unsafe extern "C" fn(Instance, *mut FmuState) -> Status,
    /// fmi2FreeInstance, fmi3FreeInstance.
    pub free_instance: unsafe extern "C" fn(Instance),
    /// Their names, in this order.
    pub names: [&'static str; 4],
}

/// One version's driver: what it plugs into the shared bookkeeping of the instance and its
/// FMU states, and into the loop over an input's calls.
pub trait Harness {
    /// The set of states the oracle says the instance may be in.
    type Possible: Copy;
    /// What the harness knows of the instance beside its state.
    type Known: Clone;
    /// What the FMU logged during one call (nothing, where the version does not count).
    type Logged: Copy;
    /// One call of an input.
    type Op: Debug;

    /// The instance, the oracle's view and the saved states.
    fn core(&mut self) -> &mut Core<Self::Possible, Self::Known>;
    /// The FMU-state functions and the instance's freeing.
    fn state_fns(&self) -> &StateFns;
    /// Runs one call of the FMU and notes what it logged meanwhile.
    fn logged<R>(&self, f: impl FnOnce() -> R) -> (R, Self::Logged);
    /// Checks the logger's conduct during the call `name` (by default nothing).
    fn check_log(&self, _name: &str, _logged: Self::Logged) {}
    /// Checks the status of an FMU-state function against the oracle and moves it;
    /// `restored` for the set.
    fn check_state_call(
        &mut self,
        name: &str,
        s: Status,
        logged: Self::Logged,
        restored: Option<Self::Possible>,
    );
    /// A finding: panics with `what` and what the harness knows.
    fn fail(&self, what: &str) -> !;
    /// `call` returned `s` although `why`: a finding unless the status refuses.
    fn refuse(&self, call: &str, s: Status, why: &str);
    /// After the set of a saved state (not null) failed with `s` (by default nothing).
    fn state_set_failed(&mut self, _s: Status) {}
    /// After the free of a null state returned `s` (by default nothing).
    fn null_state_freed(&mut self, _s: Status) {}
    /// Applies one call; false when the input ends there (the instance freed).
    fn apply(&mut self, op: &Self::Op) -> bool;
    /// What the trace prints after each call.
    fn trace(&self) -> String;

    /// Saves the FMU state into slot `i` (updating the state there, if any).
    fn get_state(&mut self, i: usize) {
        let fns = self.state_fns();
        let (get, name) = (fns.get, fns.names[0]);
        let core = self.core();
        let mut p = core.slots[i]
            .as_ref()
            .map_or(std::ptr::null_mut(), |s| s.state);
        let instance = core.instance;
        // SAFETY: p is null or a state of this instance.
        let (s, l) = self.logged(|| unsafe { get(instance, &mut p) });
        if success(s) {
            if p.is_null() {
                self.fail(&format!("{name} succeeded without a state"));
            }
            let core = self.core();
            core.slots[i] = Some(Slot {
                state: p,
                possible: core.possible,
                known: core.known.clone(),
            });
        }
        self.check_state_call(name, s, l, None);
    }

    /// Sets the FMU state of slot `i` (null if empty).
    fn set_state(&mut self, i: usize) {
        let fns = self.state_fns();
        let (set, name) = (fns.set, fns.names[1]);
        let core = self.core();
        let (p, restored) = match &core.slots[i] {
            Some(s) => (s.state, Some(s.possible)),
            None => (std::ptr::null_mut(), None),
        };
        let instance = core.instance;
        // SAFETY: p is null or a state of this instance.
        let (s, l) = self.logged(|| unsafe { set(instance, p) });
        if p.is_null() {
            self.refuse(name, s, "the state is null");
        }
        if success(s) {
            if let Some(known) = self.core().slots[i].as_ref().map(|k| k.known.clone()) {
                self.core().known = known;
            }
        } else if !p.is_null() {
            self.state_set_failed(s);
        }
        let possible = self.core().possible;
        self.check_state_call(name, s, l, restored.or(Some(possible)));
    }

    /// Frees the FMU state of slot `i`, if there is one.
    fn free_state(&mut self, i: usize) {
        let fns = self.state_fns();
        let (free, name) = (fns.free, fns.names[2]);
        let core = self.core();
        let Some(slot) = core.slots[i].as_ref() else {
            return;
        };
        let mut p = slot.state;
        let instance = core.instance;
        // SAFETY: p is a state this instance returned.
        let (s, l) = self.logged(|| unsafe { free(instance, &mut p) });
        if success(s) {
            if !p.is_null() {
                self.fail(&format!("{name} succeeded and left the pointer set"));
            }
            self.core().slots[i] = None;
        }
        self.check_state_call(name, s, l, None);
    }

    /// Frees the FMU state of slot `i`, or a null state if the slot is empty.
    fn free_slot(&mut self, i: usize) {
        if self.core().slots[i].is_some() {
            return self.free_state(i);
        }
        let fns = self.state_fns();
        let (free, name) = (fns.free, fns.names[2]);
        let instance = self.core().instance;
        let mut p: FmuState = std::ptr::null_mut();
        // SAFETY: freeing a null state is ignored by the standard.
        let (s, l) = self.logged(|| unsafe { free(instance, &mut p) });
        self.null_state_freed(s);
        self.check_state_call(name, s, l, None);
    }

    /// Frees every saved state and the instance.
    fn release(&mut self) {
        for i in 0..SLOTS {
            self.free_state(i);
            // a state the FMU refused to free (a Fatal instance) is left to the process
            self.core().slots[i] = None;
        }
        let instance = self.core().instance;
        if !instance.is_null() {
            let fns = self.state_fns();
            let (free_instance, name) = (fns.free_instance, fns.names[3]);
            // SAFETY: the instance came from this API's instantiation.
            let ((), l) = self.logged(|| unsafe { free_instance(instance) });
            self.check_log(name, l);
            self.core().instance = std::ptr::null_mut();
        }
    }
}

/// Applies `ops` (at most [`MAX_OPS`]) to `h`, printing each call and its outcome with
/// `BOOMSIM_FUZZ_TRACE=1` (to read a finding), then frees everything unless a call ended
/// the input.
pub fn drive<H: Harness>(h: &mut H, ops: impl Iterator<Item = impl std::borrow::Borrow<H::Op>>) {
    let trace = std::env::var_os("BOOMSIM_FUZZ_TRACE").is_some();
    for op in ops.take(MAX_OPS) {
        let op = op.borrow();
        if trace {
            eprintln!("{op:?}");
        }
        let go_on = h.apply(op);
        if trace {
            eprintln!("  -> {}", h.trace());
        }
        if !go_on {
            return;
        }
    }
    h.release();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_version_picks_among_its_own_special_values() {
        // FMI 2.0 among 22 reals and 8 integers, FMI 3.0 among all: the corpora's inputs
        // keep their meaning
        assert_eq!(Real::Special(22).among(22), 0.0);
        assert_eq!(Real::Special(22).among(SPECIAL_REALS.len()), 1000.0);
        assert_eq!(Int::Special(8).among(8), 0);
        assert_eq!(Int::Special(8).among(SPECIAL_INTS.len()), 10);
        assert!(Real::Raw(f64::NAN).among(22).is_nan());
    }

    #[test]
    fn a_step_of_more_than_the_bound_of_internal_steps_is_not_made() {
        assert!(!too_long(1.0, None));
        assert!(!too_long(MAX_SUBSTEPS * 1e-3, Some(1e-3)));
        assert!(too_long(2.0 * MAX_SUBSTEPS * 1e-3, Some(1e-3)));
        // beyond 2·10⁹ internal steps the FMU refuses the step itself
        assert!(!too_long(3e9, Some(1.0)));
        assert!(!too_long(f64::INFINITY, Some(1.0)));
    }
}
