//! FMI 2.0 co-simulation export layer of the project's FMUs, over the version-neutral core
//! `fmu-export`: a translation between the C API and the core.
//!
//! A model implements `fmu_export::Model` and calls [`export_fmu!`] once in its cdylib
//! crate. This crate supplies every `fmi2*` entry point of FMI 2.0 co-simulation, the
//! standard's instance state machine ([`state`]), FMI 2.0 as the core's instance shell sees
//! it ([`version`]: the status codes, `fmi2CallbackLogger`) and the bodies of the calls
//! FMI 2.0 has in its own way ([`instance`]: instantiation, value-reference dispatch,
//! `fmi2GetStatus`). The shell catches every panic: no Rust panic crosses the C boundary;
//! it is logged and returned as `fmi2Fatal`.
//!
//! C types come from the `fmi-sys` crate (bindgen on the standard's headers); each exported
//! function's signature is checked at compile time against the header's `fmi2…TYPE`.

pub mod instance;
pub mod state;
pub mod version;

pub use fmi_sys::fmi2 as ffi;
pub use fmu_export;
pub use version::Fmi2;

/// Defines every FMI 2.0 co-simulation C entry point for the model type `$model`.
/// Invoke once, in the FMU's cdylib crate.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        /// The `fmi2*` C entry points, public so that Rust code (the fuzz targets) can
        /// call them through their C ABI as an importer would.
        #[allow(missing_docs)]
        pub mod fmi2_entry_points {
            use super::*;
            use $crate::ffi::*;
            use $crate::fmu_export::instance as shell;
            use $crate::fmu_export::logger::Logger;
            use $crate::fmu_export::variables::{Kind, Value};
            use $crate::instance as i;
            use $crate::state::Func;
            type M = $model;
            type V = $crate::Fmi2;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
                c"default".as_ptr()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
                c"2.0".as_ptr()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> fmi2Status {
                let call = Func::SetDebugLogging.call();
                let switch = Logger::switch_call_traces;
                unsafe { shell::set_debug_logging::<M, V>(c, call, on != 0, n, cats, switch) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: fmi2Type,
                guid: fmi2String,
                res: fmi2String,
                f: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging: fmi2Boolean,
            ) -> fmi2Component {
                unsafe { i::instantiate::<M>(name, ty, guid, res, f, visible, logging) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { shell::free::<M, V>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                _tol_defined: fmi2Boolean,
                _tol: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                unsafe { i::setup_experiment::<M>(c, start, stop_defined, stop) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                let call = Func::EnterInitializationMode.call();
                unsafe { shell::enter_initialization_mode::<M, V>(c, call, None) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe {
                    shell::exit_initialization_mode::<M, V>(c, Func::ExitInitializationMode.call())
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { shell::terminate::<M, V>(c, Func::Terminate.call()) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { shell::reset::<M, V>(c, Func::Reset.call()) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    i::get::<M, fmi2Real>(c, Kind::Real, vr, n, v, |x, _| match x {
                        Value::Real(x) => *x,
                        _ => f64::NAN,
                    })
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe {
                    i::get::<M, fmi2Integer>(c, Kind::Integer, vr, n, v, |x, _| match x {
                        Value::Integer(x) => *x,
                        _ => 0,
                    })
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe {
                    i::get::<M, fmi2Boolean>(c, Kind::Boolean, vr, n, v, |x, _| match x {
                        Value::Boolean(x) => *x as fmi2Boolean,
                        _ => 0,
                    })
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { i::get::<M, fmi2String>(c, Kind::String, vr, n, v, Value::as_c_string) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { i::set::<M, fmi2Real>(c, Kind::Real, vr, n, v, |x| Ok(Value::Real(x))) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                unsafe {
                    i::set::<M, fmi2Integer>(c, Kind::Integer, vr, n, v, |x| Ok(Value::Integer(x)))
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                unsafe {
                    i::set::<M, fmi2Boolean>(c, Kind::Boolean, vr, n, v, |x| {
                        Ok(Value::Boolean(x != 0))
                    })
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> fmi2Status {
                unsafe {
                    i::set::<M, fmi2String>(c, Kind::String, vr, n, v, |p| Value::from_c_string(p))
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { shell::get_fmu_state::<M, V>(c, Func::FmuState.call(), s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { shell::set_fmu_state::<M, V>(c, Func::FmuState.call(), s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { shell::free_fmu_state::<M, V>(c, Func::FmuState.call(), s) }
            }
            $crate::__fmi2_unsupported! {
                fmi2SerializedFMUstateSize(s: fmi2FMUstate, n: *mut usize)
                    => FmuState, "FMU state serialisation (canSerializeFMUstate=false)";
                fmi2SerializeFMUstate(s: fmi2FMUstate, b: *mut fmi2Byte, n: usize)
                    => FmuState, "FMU state serialisation (canSerializeFMUstate=false)";
                fmi2DeSerializeFMUstate(b: *const fmi2Byte, n: usize, s: *mut fmi2FMUstate)
                    => FmuState, "FMU state serialisation (canSerializeFMUstate=false)";
                fmi2GetDirectionalDerivative(u: *const fmi2ValueReference, nu: usize, z: *const fmi2ValueReference, nz: usize, dv: *const fmi2Real, dz: *mut fmi2Real)
                    => DirectionalDerivative, "directional derivatives (providesDirectionalDerivative=false)";
                fmi2SetRealInputDerivatives(vr: *const fmi2ValueReference, n: usize, o: *const fmi2Integer, v: *const fmi2Real)
                    => SetInputDerivatives, "input derivatives (canInterpolateInputs=false)";
                fmi2GetRealOutputDerivatives(vr: *const fmi2ValueReference, n: usize, o: *const fmi2Integer, v: *mut fmi2Real)
                    => GetOutputDerivatives, "output derivatives (maxOutputDerivativeOrder=0)";
                fmi2CancelStep() => CancelStep, "fmi2CancelStep (steps are synchronous)";
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                _no_prior: fmi2Boolean,
            ) -> fmi2Status {
                unsafe { shell::do_step::<M, V>(c, Func::DoStep.call(), t, h).0 }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Status,
            ) -> fmi2Status {
                unsafe { i::get_status::<M, fmi2Status>(c, k, v, |_, _| None) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    i::get_status::<M, fmi2Real>(c, k, v, |k, t| {
                        (k == fmi2StatusKind_fmi2LastSuccessfulTime).then_some(t)
                    })
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { i::get_status::<M, fmi2Integer>(c, k, v, |_, _| None) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe {
                    i::get_status::<M, fmi2Boolean>(c, k, v, |k, _| {
                        (k == fmi2StatusKind_fmi2Terminated).then_some(0)
                    })
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { i::get_status::<M, fmi2String>(c, k, v, |_, _| None) }
            }

            // every signature as the standard's header declares it
            const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
            const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);
            const _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
            const _: fmi2InstantiateTYPE = Some(fmi2Instantiate);
            const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
            const _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
            const _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
            const _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
            const _: fmi2TerminateTYPE = Some(fmi2Terminate);
            const _: fmi2ResetTYPE = Some(fmi2Reset);
            const _: fmi2GetRealTYPE = Some(fmi2GetReal);
            const _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);
            const _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
            const _: fmi2GetStringTYPE = Some(fmi2GetString);
            const _: fmi2SetRealTYPE = Some(fmi2SetReal);
            const _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);
            const _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
            const _: fmi2SetStringTYPE = Some(fmi2SetString);
            const _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
            const _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
            const _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
            const _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
            const _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
            const _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
            const _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
            const _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
            const _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
            const _: fmi2DoStepTYPE = Some(fmi2DoStep);
            const _: fmi2CancelStepTYPE = Some(fmi2CancelStep);
            const _: fmi2GetStatusTYPE = Some(fmi2GetStatus);
            const _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
            const _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
            const _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
            const _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
        }
    };
}

/// The functions of capabilities the FMUs do not provide, for [`export_fmu!`]: each logs
/// why and returns fmi2Error (in the states that admit its group `$func`).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_unsupported {
    ($($name:ident($($arg:ident: $t:ty),*) => $func:ident, $why:literal;)*) => { $(
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component $(, $arg: $t)*) -> fmi2Status {
            $(let _ = $arg;)*
            unsafe { i::unsupported::<M>(c, Func::$func, $why) }
        }
    )* };
}
