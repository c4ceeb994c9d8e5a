//! One FMU instance of either FMI version, and the bodies of the calls that are alike in
//! both: the token check of instantiation, debug logging, entering and leaving
//! initialisation, the step, terminate, reset, the FMU-state copies and freeing.
//!
//! The C pointer (`fmi2Component`, `fmi3Instance`) points to an [`Instance`]. Every call
//! runs inside [`guard`], which checks the pointer and the version's state machine and
//! catches panics: a panic is logged and returned as the version's Fatal status, and the
//! instance then only accepts being freed. The per-version layers translate their C
//! arguments and call these functions.

use crate::logger::{Level, Logger};
use crate::session::{catch_panic, Failure, Phase, SavedStates, Session};
use crate::variables::{c_str, slice};
use crate::version::Version;
use crate::{Experiment, Model};
use std::ffi::{c_char, c_void, CString};

/// Everything an instance holds; the version's C instance pointer points to one of these.
/// The fields are public for the per-version layers (`fmi2-export`, `fmi3-export`), which
/// translate their C calls to it; a model crate never sees an instance, and the state
/// machine is kept by [`guard`] and the shell's calls, not by the fields.
pub struct Instance<M: Model, V: Version> {
    /// The environment's logger and what it asked to see.
    pub logger: Logger<V>,
    /// Where the instance is in its version's state machine.
    pub state: V::State,
    /// The model, its values and the time.
    pub session: Session<M>,
    /// What the version holds besides (the FMI 3.0 array table).
    pub view: V::View,
    /// Strings handed out by the string getter (valid until the next call).
    pub strings: Vec<CString>,
    /// The FMU states handed out and not freed (freed with the instance).
    pub states: SavedStates<M, V::State>,
}

/// An exported function as the guard sees it: its group in the state machine and its C
/// name, for messages.
#[derive(Debug, Clone, Copy)]
pub struct Call<F> {
    /// The state machine's group of the function.
    pub func: F,
    /// The C function's name (or its family's, e.g. `fmi2Get*`).
    pub name: &'static str,
}

/// Result of a call's body: status on success, the failure otherwise.
pub type Outcome<V> = Result<<V as Version>::Status, Failure>;

impl<M: Model, V: Version> Instance<M, V> {
    /// A freshly instantiated instance, as the C pointer the environment keeps.
    pub fn into_pointer(logger: Logger<V>, session: Session<M>, view: V::View) -> *mut c_void {
        let inst = Box::new(Instance {
            logger,
            state: V::INSTANTIATED,
            session,
            view,
            strings: Vec::new(),
            states: SavedStates::default(),
        });
        Box::into_raw(inst) as *mut c_void
    }

    /// Logs a refused or failed call. A refused call (bad arguments, wrong state) changes
    /// nothing; a failure inside the model moves the instance to its Error state.
    pub fn fail(&mut self, name: &str, failure: Failure) -> V::Status {
        let message = match failure {
            Failure::Refused(m) => m,
            Failure::Model(m) => {
                self.state = V::ERROR_STATE;
                m
            }
        };
        self.logger.log(Level::Error, &format!("{name}: {message}"));
        V::ERROR
    }

    /// Logs the model's pending warnings; the Warning status if there were any, else OK.
    pub fn report_warnings(&mut self) -> V::Status {
        if self.session.log_warnings(&self.logger) {
            V::WARNING
        } else {
            V::OK
        }
    }

    /// The state as far as setting values is concerned.
    pub fn phase(&self) -> Phase {
        match self.state {
            s if s == V::INSTANTIATED => Phase::Instantiated,
            s if s == V::INITIALIZATION_MODE => Phase::Initialization,
            s if s == V::STEPPING => Phase::Stepping,
            _ => Phase::Closed,
        }
    }
}

/// Runs `body` for the instance behind `c` if `call` is allowed in its state.
///
/// # Safety
/// `c` must be null or a pointer from [`Instance::into_pointer`] for the same `M` and `V`,
/// not freed.
pub unsafe fn guard<M: Model, V: Version>(
    c: *mut c_void,
    call: Call<V::Func>,
    body: impl FnOnce(&mut Instance<M, V>) -> Outcome<V>,
) -> V::Status {
    if c.is_null() {
        return V::ERROR;
    }
    // SAFETY: the caller guarantees `c` came from `Instance::<M, V>::into_pointer`.
    let inst = unsafe { &mut *(c as *mut Instance<M, V>) };
    if !V::allowed(call.func, inst.state) {
        let message = format!("not allowed in state {:?}", inst.state);
        return inst.fail(call.name, Failure::Refused(message));
    }
    if inst.logger.traces_calls() {
        inst.logger.log(Level::Call, call.name);
    }
    match catch_panic(|| body(&mut *inst)) {
        Ok(Ok(status)) => status,
        Ok(Err(failure)) => inst.fail(call.name, failure),
        Err(what) => {
            inst.logger.log(
                Level::Fatal,
                &format!("{}: internal error (panic): {what}", call.name),
            );
            inst.state = V::FATAL_STATE;
            V::FATAL
        }
    }
}

/// Frees the instance (with the FMU states it handed out).
///
/// # Safety
/// `c` null or from [`Instance::into_pointer`] for `M` and `V`, not used afterwards.
pub unsafe fn free<M: Model, V: Version>(c: *mut c_void) {
    if !c.is_null() {
        let _ = catch_panic(|| drop(unsafe { Box::from_raw(c as *mut Instance<M, V>) }));
    }
}

/// How a version's set-debug-logging call switches the logger: `on`, for the named
/// categories ([`Logger::switch_call_traces`], [`Logger::switch_categories`]).
pub type Switch<V> = fn(&mut Logger<V>, bool, &[String]) -> Result<(), String>;

/// Set debug logging: reads the `n` category names and hands them to `switch` (the
/// version's way of switching the logger's categories).
///
/// # Safety
/// As [`guard`]; `categories` holds `n` C strings.
pub unsafe fn set_debug_logging<M: Model, V: Version>(
    c: *mut c_void,
    call: Call<V::Func>,
    on: bool,
    n: usize,
    categories: *const *const c_char,
    switch: Switch<V>,
) -> V::Status {
    unsafe {
        guard::<M, V>(c, call, |inst| {
            let Some(list) = slice(categories, n) else {
                return Err("categories is NULL with nCategories > 0".to_string().into());
            };
            let list: Vec<String> = list
                .iter()
                .map(|&p| c_str(p).unwrap_or("").to_string())
                .collect();
            switch(&mut inst.logger, on, &list)?;
            Ok(V::OK)
        })
    }
}

/// Enters initialisation mode, first recording the experiment where the version sets it up
/// here (FMI 3.0; FMI 2.0 has fmi2SetupExperiment before).
///
/// # Safety
/// As [`guard`].
pub unsafe fn enter_initialization_mode<M: Model, V: Version>(
    c: *mut c_void,
    call: Call<V::Func>,
    experiment: Option<Experiment>,
) -> V::Status {
    unsafe {
        guard::<M, V>(c, call, |inst| {
            if let Some(e) = experiment {
                inst.session.set_experiment(e.start_time, e.stop_time)?;
            }
            inst.session.outputs_current = false;
            inst.state = V::INITIALIZATION_MODE;
            Ok(V::OK)
        })
    }
}

/// Leaves initialisation mode: the model checks its parameters and computes the outputs;
/// then the stepping state.
///
/// # Safety
/// As [`guard`].
pub unsafe fn exit_initialization_mode<M: Model, V: Version>(
    c: *mut c_void,
    call: Call<V::Func>,
) -> V::Status {
    unsafe {
        guard::<M, V>(c, call, |inst| {
            inst.session.initialize()?;
            inst.state = V::STEPPING;
            Ok(inst.report_warnings())
        })
    }
}

/// A communication step from `t` by `h` (s, > 0); `t` must be the instance's current time.
/// Returns the status and the time reached: `t + h`, the unchanged time if the step failed,
/// NaN if the call was refused before the step or the step panicked.
///
/// # Safety
/// As [`guard`].
pub unsafe fn do_step<M: Model, V: Version>(
    c: *mut c_void,
    call: Call<V::Func>,
    t: f64,
    h: f64,
) -> (V::Status, f64) {
    let mut reached = f64::NAN;
    let status = unsafe {
        guard::<M, V>(c, call, |inst| {
            let result = inst.session.step(t, h);
            reached = inst.session.time;
            result?;
            Ok(inst.report_warnings())
        })
    };
    (status, reached)
}

/// Terminate.
///
/// # Safety
/// As [`guard`].
pub unsafe fn terminate<M: Model, V: Version>(c: *mut c_void, call: Call<V::Func>) -> V::Status {
    unsafe {
        guard::<M, V>(c, call, |inst| {
            inst.state = V::TERMINATED;
            Ok(V::OK)
        })
    }
}

/// Reset: back to the freshly instantiated state with the start values.
///
/// # Safety
/// As [`guard`].
pub unsafe fn reset<M: Model, V: Version>(c: *mut c_void, call: Call<V::Func>) -> V::Status {
    unsafe {
        guard::<M, V>(c, call, |inst| {
            inst.session.reset()?;
            inst.state = V::INSTANTIATED;
            Ok(V::OK)
        })
    }
}

/// Get FMU state: a deep copy of the instance's evolving data (into a new state if `*out`
/// is NULL, else into the one it points to, which must be this instance's).
///
/// # Safety
/// As [`guard`]; `out` null or valid for one read and write.
pub unsafe fn get_fmu_state<M: Model, V: Version>(
    c: *mut c_void,
    call: Call<V::Func>,
    out: *mut *mut c_void,
) -> V::Status {
    unsafe {
        guard::<M, V>(c, call, |inst| {
            inst.states.save(out, inst.state, &inst.session)?;
            Ok(V::OK)
        })
    }
}

/// Set FMU state: restores a copy made by [`get_fmu_state`] of this instance (also leaves
/// the Error state); any other pointer is refused.
///
/// # Safety
/// As [`guard`] (`s` is only compared with the instance's states).
pub unsafe fn set_fmu_state<M: Model, V: Version>(
    c: *mut c_void,
    call: Call<V::Func>,
    s: *mut c_void,
) -> V::Status {
    unsafe {
        guard::<M, V>(c, call, |inst| {
            (inst.state, inst.session) = inst.states.restore(s)?;
            Ok(V::OK)
        })
    }
}

/// Free FMU state: frees a state of this instance and sets the pointer to NULL (a NULL
/// state is ignored, any other pointer refused).
///
/// # Safety
/// As [`guard`]; `s` null or valid for one read and write.
pub unsafe fn free_fmu_state<M: Model, V: Version>(
    c: *mut c_void,
    call: Call<V::Func>,
    s: *mut *mut c_void,
) -> V::Status {
    unsafe {
        guard::<M, V>(c, call, |inst| {
            inst.states.free(s)?;
            Ok(V::OK)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::toy::Toy;
    use crate::Context;
    use std::cell::RefCell;
    use std::ffi::CStr;

    thread_local! {
        static LOG: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
    }

    /// A version whose states are letters and whose calls are allowed or not.
    struct Letters;

    impl Version for Letters {
        type Status = u8;
        const OK: u8 = 0;
        const WARNING: u8 = 1;
        const ERROR: u8 = 3;
        const FATAL: u8 = 4;
        type State = char;
        const INSTANTIATED: char = 'i';
        const INITIALIZATION_MODE: char = 'n';
        const STEPPING: char = 's';
        const TERMINATED: char = 't';
        const ERROR_STATE: char = 'e';
        const FATAL_STATE: char = 'f';
        type Func = bool;
        fn allowed(func: bool, state: char) -> bool {
            func && state != 'f'
        }
        type View = ();
        type Callback = ();
        unsafe fn send(_: (), _: *mut c_void, _: &CStr, status: u8, category: &CStr, m: &str) {
            LOG.with(|l| l.borrow_mut().push(format!("{status} {category:?} {m}")));
        }
    }

    fn instance() -> *mut c_void {
        let logger = Logger::<Letters>::new((), std::ptr::null_mut(), "t", true, false);
        let context = Context {
            instance_name: "t".into(),
            resource_location: None,
            start_values: Vec::new(),
            description: 0,
        };
        Instance::into_pointer(logger, Session::<Toy>::new(context).unwrap(), ())
    }

    #[test]
    fn a_refused_call_keeps_the_state_and_a_panic_is_fatal() {
        let c = instance();
        let refused = Call {
            func: false,
            name: "refused",
        };
        let step = Call {
            func: true,
            name: "step",
        };
        unsafe {
            assert_eq!(reset::<Toy, Letters>(c, refused), 3);
            assert_eq!(exit_initialization_mode::<Toy, Letters>(c, step), 0);
            let (status, reached) = do_step::<Toy, Letters>(c, step, 0.0, 1.0);
            assert_eq!(status, 4);
            assert!(reached.is_nan());
            assert_eq!(terminate::<Toy, Letters>(c, step), 3);
            free::<Toy, Letters>(c);
        }
        let log = LOG.with(|l| l.take());
        assert_eq!(
            log,
            [
                "3 \"logStatusError\" refused: not allowed in state 'i'",
                "4 \"logStatusError\" step: internal error (panic): the toy broke",
                "3 \"logStatusError\" step: not allowed in state 'f'",
            ]
        );
    }
}
