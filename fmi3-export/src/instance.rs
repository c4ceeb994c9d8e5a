//! The bodies of the exported `fmi3*` functions that FMI 3.0 has in its own way, over the
//! shared instance shell (`fmu_export::instance`).
//!
//! The [`crate::export_fmu3`] macro defines the C symbols and forwards to these functions,
//! or to the shell's for the calls alike in both versions. Every body runs inside the
//! shell's guard, which checks the instance pointer and the state machine and catches
//! panics: a panic is logged and returned as `fmi3Fatal`, and the instance then only
//! accepts `fmi3FreeInstance`. The model, its values and the time are the session the FMI
//! 2.0 layer uses too.

use crate::state::{Func, State};
use crate::variables::{Entry, Index, Target, Variable3};
use crate::version::Fmi3;
use fmi_sys::fmi3 as ffi;
use fmu_export::instance::{self as shell, Call, Outcome};
use fmu_export::logger::{Level, Logger};
use fmu_export::packaged::starts_for;
use fmu_export::session::{catch_panic, Session};
use fmu_export::variables::{c_str, slice};
use fmu_export::{Context, Kind, Model, Value, Version};
use std::ffi::{CStr, CString};

const OK: ffi::fmi3Status = Fmi3::OK;

/// An FMI 3.0 instance; `fmi3Instance` points to one of these.
pub type Instance<M> = shell::Instance<M, Fmi3>;

/// Runs `body` for the instance behind `c` if `func` is allowed in its state (the shell's
/// guard); `name` is the C function's name, for messages.
///
/// # Safety
/// `c` must be null or a pointer returned by [`instantiate`] for the same `M` and not freed.
pub unsafe fn guard<M: Model>(
    c: ffi::fmi3Instance,
    func: Func,
    name: &'static str,
    body: impl FnOnce(&mut Instance<M>) -> Outcome<Fmi3>,
) -> ffi::fmi3Status {
    unsafe { shell::guard::<M, Fmi3>(c, Call { func, name }, body) }
}

/// FMI 3.0 hands the resource folder over as a path; the model reads a `file:` URI (as
/// FMI 2.0 gives it), so the path is percent-encoded into one. `\` separators (Windows)
/// become `/`, and a drive letter gets the URI's leading slash (`file:///C:/a/`).
/// The path's bytes are encoded as they are, so a path that is not UTF-8 survives too.
pub fn path_to_file_uri(path: &[u8]) -> String {
    let mut uri = String::from(if path.first() == Some(&b'/') {
        "file://"
    } else {
        "file:///"
    });
    for &b in path {
        match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'.' | b'_' | b'~' | b'/' | b':' => {
                uri.push(b as char)
            }
            b'\\' => uri.push('/'),
            _ => uri.push_str(&format!("%{b:02X}")),
        }
    }
    uri
}

/// An instance's logger: with `logging_on` errors and warnings go out, without it nothing
/// does; call traces only once fmi3SetDebugLogging asks for them.
fn logger(
    callback: ffi::fmi3LogMessageCallback,
    environment: ffi::fmi3InstanceEnvironment,
    logging_on: bool,
) -> Logger<Fmi3> {
    Logger::new(callback, environment, "", logging_on, false)
}

/// The arguments of fmi3InstantiateCoSimulation that this layer reads.
pub struct Instantiation {
    /// instanceName.
    pub instance_name: ffi::fmi3String,
    /// instantiationToken.
    pub token: ffi::fmi3String,
    /// resourcePath.
    pub resource_path: ffi::fmi3String,
    /// loggingOn.
    pub logging_on: bool,
    /// eventModeUsed.
    pub event_mode_used: bool,
    /// instanceEnvironment.
    pub environment: ffi::fmi3InstanceEnvironment,
    /// logMessage.
    pub log_message: ffi::fmi3LogMessageCallback,
}

/// fmi3InstantiateCoSimulation: checks the name, the token and that event mode is not
/// asked for; returns null (after logging) on any problem. Early return is never used
/// (allowed, not required); intermediate variables are not provided
/// (`providesIntermediateUpdate="false"`), so their list is not read.
///
/// # Safety
/// Pointer arguments must follow the FMI 3.0 standard (NUL-terminated strings or null).
pub unsafe fn instantiate<M: Model>(
    tables: &[&'static [Variable3]],
    args: Instantiation,
) -> ffi::fmi3Instance {
    catch_panic(|| {
        let logger = logger(args.log_message, args.environment, args.logging_on);
        let refuse = |message: String| {
            logger.log(
                Level::Error,
                &format!("fmi3InstantiateCoSimulation: {message}"),
            );
            std::ptr::null_mut()
        };
        let name = unsafe { c_str(args.instance_name) }.unwrap_or("");
        if name.trim().is_empty() {
            return refuse("instanceName must be a non-empty string".into());
        }
        if args.event_mode_used {
            return refuse(format!(
                "eventModeUsed = true: {} has no event mode (hasEventMode=\"false\")",
                M::MODEL_IDENTIFIER
            ));
        }
        let resource_location = (!args.resource_path.is_null())
            .then(|| path_to_file_uri(unsafe { CStr::from_ptr(args.resource_path) }.to_bytes()));
        let (description, start_values) = match starts_for::<M>(
            "instantiationToken",
            unsafe { c_str(args.token) },
            resource_location.as_deref(),
        ) {
            Ok(s) => s,
            Err(e) => return refuse(e),
        };
        let context = Context {
            instance_name: name.to_string(),
            resource_location,
            start_values,
            description,
        };
        let built = Session::<M>::new(context).and_then(|session| {
            let table = tables.get(session.context.description).ok_or_else(|| {
                format!(
                    "the binary has no FMI 3.0 table for model description {}",
                    session.context.description
                )
            })?;
            let index = Index::new(table, &session.store)?;
            Ok((session, index))
        });
        let (session, index) = match built {
            Ok(b) => b,
            Err(e) => return refuse(e),
        };
        Instance::<M>::into_pointer(logger, session, index)
    })
    .unwrap_or(std::ptr::null_mut())
}

/// An instantiation function of an interface this FMU does not provide: logs and returns
/// null.
///
/// # Safety
/// `log_message` null or valid, as the standard requires.
pub unsafe fn instantiate_unsupported(
    name: &str,
    logging_on: bool,
    environment: ffi::fmi3InstanceEnvironment,
    log_message: ffi::fmi3LogMessageCallback,
) -> ffi::fmi3Instance {
    let _ = catch_panic(|| {
        logger(log_message, environment, logging_on).log(
            Level::Error,
            &format!("{name}: this FMU provides co-simulation only"),
        )
    });
    std::ptr::null_mut()
}

/// A get or set call's value references and its type: `kind` is `None` for a type of
/// which the FMU has no variables (every reference is then unknown).
pub struct Access {
    /// The C function's name, for messages.
    pub name: &'static str,
    /// The FMI 3.0 type's name (`Float64`), for messages.
    pub type_name: &'static str,
    /// The store's kind of that type.
    pub kind: Option<Kind>,
    /// valueReferences.
    pub vrs: *const ffi::fmi3ValueReference,
    /// nValueReferences.
    pub nvr: usize,
    /// nValues.
    pub n_values: usize,
}

/// The entries of every variable an access transfers, in order, checked (the references
/// and the value count) and without allocating.
fn targets<'a>(
    index: &'a Index,
    a: &Access,
) -> Result<impl Iterator<Item = &'a Entry> + Clone + 'a, String> {
    // SAFETY: `vrs` holds `nvr` references per the standard.
    let Some(vrs) = (unsafe { slice::<u32>(a.vrs, a.nvr) }) else {
        return Err("valueReferences is NULL with nValueReferences > 0".into());
    };
    match (a.kind, vrs.first()) {
        (Some(kind), _) => index.resolve(kind, a.type_name, vrs, a.n_values),
        (None, Some(r)) => Err(format!(
            "unknown {} value reference {r} (this FMU has no {} variables)",
            a.type_name, a.type_name
        )),
        (None, None) if a.n_values > 0 => Err(format!("nValues = {} for no variables", a.n_values)),
        // no references: nothing to transfer
        (None, None) => index.resolve(Kind::Real, a.type_name, &[], 0),
    }
}

/// fmi3Get{Type}/fmi3Set{Type} of a type of which the FMU has no variables: `fmi3OK` for no
/// value references, else `fmi3Error` naming the first.
///
/// # Safety
/// As [`guard`].
pub unsafe fn no_variables<M: Model>(
    c: ffi::fmi3Instance,
    func: Func,
    a: Access,
) -> ffi::fmi3Status {
    unsafe {
        guard::<M>(c, func, a.name, |inst| {
            targets(&inst.view, &a).map(drop)?;
            Ok(OK)
        })
    }
}

/// fmi3Get{Type}: writes `n_values` values to `out`, arrays flattened in order.
///
/// # Safety
/// As [`guard`]; `out` holds `n_values` elements.
pub unsafe fn get<M: Model, T>(
    c: ffi::fmi3Instance,
    a: Access,
    out: *mut T,
    convert: impl Fn(&Value, &mut Vec<CString>) -> T,
    time: impl Fn(f64) -> Option<T>,
) -> ffi::fmi3Status {
    unsafe {
        guard::<M>(c, Func::Get, a.name, |inst| {
            let Instance {
                view: index,
                session,
                strings,
                state,
                ..
            } = inst;
            // the references are checked before the model computes anything
            let entries = targets(index, &a)?;
            if *state == State::InitializationMode && a.nvr > 0 {
                session.refresh_outputs()?;
            }
            if a.n_values > 0 && out.is_null() {
                return Err("values is NULL with nValues > 0".to_string().into());
            }
            strings.clear();
            let mut i = 0;
            for e in entries {
                match &e.target {
                    Target::Time => {
                        let v = time(session.time)
                            .ok_or_else(|| format!("time is not a {}", a.type_name))?;
                        *out.add(i) = v;
                        i += 1;
                    }
                    Target::Values(positions) => {
                        for &p in positions {
                            *out.add(i) = convert(session.store.value_at(p), strings);
                            i += 1;
                        }
                    }
                }
            }
            Ok(OK)
        })
    }
}

/// fmi3Set{Type}: reads `n_values` values, checks each against the state machine, its
/// variable's range and finiteness, and writes them all or none.
///
/// # Safety
/// As [`guard`]; `values` holds `n_values` elements.
pub unsafe fn set<M: Model, T: Copy>(
    c: ffi::fmi3Instance,
    a: Access,
    values: *const T,
    convert: impl Fn(T) -> Result<Value, String>,
) -> ffi::fmi3Status {
    unsafe {
        guard::<M>(c, Func::Set, a.name, |inst| {
            let (phase, state) = (inst.phase(), inst.state);
            let Instance {
                view: index,
                session,
                ..
            } = inst;
            let entries = targets(index, &a)?;
            let Some(values) = slice(values, a.n_values) else {
                return Err("values is NULL with nValues > 0".to_string().into());
            };
            let mut accepted = Vec::with_capacity(values.len());
            let mut next = values.iter();
            for e in entries.clone() {
                let Target::Values(positions) = &e.target else {
                    return Err("time (causality independent) cannot be set"
                        .to_string()
                        .into());
                };
                for (i, &p) in positions.iter().enumerate() {
                    let x = *next.next().expect("counts were checked");
                    let value = convert(x)
                        .map_err(|why| format!("{} {why}", element_name(e.variable, i)))?;
                    accepted.push((p, value));
                }
            }
            // value k's name, for a refusal: its variable's element
            let name = |mut k: usize| {
                for e in entries.clone() {
                    if k < e.count() {
                        return element_name(e.variable, k);
                    }
                    k -= e.count();
                }
                unreachable!("k < the values' count")
            };
            session.set(&accepted, phase, name, &state)?;
            Ok(OK)
        })
    }
}

/// How messages name value `i` of a 3.0 variable: the variable, or its element `x[i+1]`
/// (1-based, as FMI 3.0 numbers them).
fn element_name(v: Variable3, i: usize) -> String {
    match v.elements.len() {
        1 => v.name.to_string(),
        _ => format!("{}[{}]", v.name, i + 1),
    }
}

/// The out-arguments of fmi3DoStep.
pub struct StepNews {
    /// eventHandlingNeeded.
    pub event_handling_needed: *mut bool,
    /// terminateSimulation.
    pub terminate_simulation: *mut bool,
    /// earlyReturn.
    pub early_return: *mut bool,
    /// lastSuccessfulTime.
    pub last_successful_time: *mut f64,
}

/// fmi3DoStep: advances from `t` by `h` (s, > 0). Every call writes all four out-arguments
/// (those not NULL): no event, no termination, no early return, and the time reached
/// (`t + h`, or the unchanged time if the step failed).
///
/// # Safety
/// As [`guard`]; the out-arguments null or valid for one write.
pub unsafe fn do_step<M: Model>(
    c: ffi::fmi3Instance,
    t: f64,
    h: f64,
    news: StepNews,
) -> ffi::fmi3Status {
    let call = Func::DoStep.named("fmi3DoStep");
    let (status, reached) = unsafe { shell::do_step::<M, Fmi3>(c, call, t, h) };
    // SAFETY: each out-argument null or valid for one write, per the caller.
    unsafe {
        for p in [
            news.event_handling_needed,
            news.terminate_simulation,
            news.early_return,
        ] {
            if !p.is_null() {
                *p = false;
            }
        }
        if !news.last_successful_time.is_null() {
            *news.last_successful_time = reached;
        }
    }
    status
}

/// A function of an interface or capability this FMU does not provide: `fmi3Error` after
/// logging `name` and why.
///
/// # Safety
/// As [`guard`].
pub unsafe fn unsupported<M: Model>(
    c: ffi::fmi3Instance,
    name: &'static str,
    why: &'static str,
) -> ffi::fmi3Status {
    unsafe {
        guard::<M>(c, Func::Unsupported, name, |_| {
            Err(format!("not supported by this FMU: {why}").into())
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::instance::path_to_file_uri;

    #[test]
    fn resource_paths_become_file_uris() {
        assert_eq!(path_to_file_uri(b"/tmp/a b/res/"), "file:///tmp/a%20b/res/");
        assert_eq!(
            path_to_file_uri("C:\\x\\résumé\\".as_bytes()),
            "file:///C:/x/r%C3%A9sum%C3%A9/"
        );
        assert_eq!(path_to_file_uri(b"/a+b%/"), "file:///a%2Bb%25/");
        // a path that is not UTF-8 keeps its bytes
        assert_eq!(path_to_file_uri(b"/x/\xff/"), "file:///x/%FF/");
    }
}
