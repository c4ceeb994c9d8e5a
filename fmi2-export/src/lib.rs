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
//! C types come from the `fmi-sys` crate (bindgen on the standard's headers).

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
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                _s: fmi2FMUstate,
                _n: *mut usize,
            ) -> fmi2Status {
                unsafe {
                    i::unsupported::<M>(
                        c,
                        Func::FmuState,
                        "FMU state serialisation (canSerializeFMUstate=false)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                _s: fmi2FMUstate,
                _b: *mut fmi2Byte,
                _n: usize,
            ) -> fmi2Status {
                unsafe {
                    i::unsupported::<M>(
                        c,
                        Func::FmuState,
                        "FMU state serialisation (canSerializeFMUstate=false)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                _b: *const fmi2Byte,
                _n: usize,
                _s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe {
                    i::unsupported::<M>(
                        c,
                        Func::FmuState,
                        "FMU state serialisation (canSerializeFMUstate=false)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _u: *const fmi2ValueReference,
                _nu: usize,
                _z: *const fmi2ValueReference,
                _nz: usize,
                _dv: *const fmi2Real,
                _dz: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    i::unsupported::<M>(
                        c,
                        Func::DirectionalDerivative,
                        "directional derivatives (providesDirectionalDerivative=false)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *const fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    i::unsupported::<M>(
                        c,
                        Func::SetInputDerivatives,
                        "input derivatives (canInterpolateInputs=false)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    i::unsupported::<M>(
                        c,
                        Func::GetOutputDerivatives,
                        "output derivatives (maxOutputDerivativeOrder=0)",
                    )
                }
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
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe {
                    i::unsupported::<M>(
                        c,
                        Func::CancelStep,
                        "fmi2CancelStep (steps are synchronous)",
                    )
                }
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
        }
    };
}
