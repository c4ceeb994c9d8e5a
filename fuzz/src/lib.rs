//! Shared code of boomsim's fuzz targets: the FMI call-sequence harnesses that drive one of
//! the project's FMUs through its C entry points ([`sequence`] for FMI 2.0, [`sequence3`]
//! for FMI 3.0, what they share in [`driver`]) and the independent models of the
//! standards' state machines they check every returned status against ([`oracle`],
//! [`oracle3`]).

pub mod driver;
pub mod oracle;
pub mod oracle3;
pub mod resources;
pub mod sequence;
pub mod sequence3;
pub mod states;

/// The FMU's `fmi2*` entry points as an [`sequence::Api`]: `fmi2_api!(fmu_boom::fmi2_entry_points)`.
#[macro_export]
macro_rules! fmi2_api {
    ($entry:path) => {{
        use $entry as e;
        $crate::sequence::Api {
            instantiate: e::fmi2Instantiate,
            set_debug_logging: e::fmi2SetDebugLogging,
            setup_experiment: e::fmi2SetupExperiment,
            enter_initialization_mode: e::fmi2EnterInitializationMode,
            exit_initialization_mode: e::fmi2ExitInitializationMode,
            terminate: e::fmi2Terminate,
            reset: e::fmi2Reset,
            get_real: e::fmi2GetReal,
            get_integer: e::fmi2GetInteger,
            get_boolean: e::fmi2GetBoolean,
            get_string: e::fmi2GetString,
            set_real: e::fmi2SetReal,
            set_integer: e::fmi2SetInteger,
            set_boolean: e::fmi2SetBoolean,
            set_string: e::fmi2SetString,
            states: $crate::driver::StateFns {
                get: e::fmi2GetFMUstate,
                set: e::fmi2SetFMUstate,
                free: e::fmi2FreeFMUstate,
                free_instance: e::fmi2FreeInstance,
                names: [
                    "fmi2GetFMUstate",
                    "fmi2SetFMUstate",
                    "fmi2FreeFMUstate",
                    "fmi2FreeInstance",
                ],
            },
            serialized_size: e::fmi2SerializedFMUstateSize,
            directional_derivative: e::fmi2GetDirectionalDerivative,
            set_input_derivatives: e::fmi2SetRealInputDerivatives,
            get_output_derivatives: e::fmi2GetRealOutputDerivatives,
            do_step: e::fmi2DoStep,
            cancel_step: e::fmi2CancelStep,
            get_status: e::fmi2GetStatus,
            get_real_status: e::fmi2GetRealStatus,
            get_integer_status: e::fmi2GetIntegerStatus,
            get_boolean_status: e::fmi2GetBooleanStatus,
            get_string_status: e::fmi2GetStringStatus,
        }
    }};
}

/// The call-sequence fuzz target of one FMU: its entry-point module, its model
/// description's text and the parameter bounding its internal step (if any).
#[macro_export]
macro_rules! fmi_target {
    ($entry:path, $xml:expr, $internal_step:expr) => {
        $crate::__target!(
            $crate::sequence::Target,
            $crate::fmi2_api!($entry),
            $xml,
            $internal_step
        );
        libfuzzer_sys::fuzz_target!(|ops: Vec<$crate::sequence::Op>| {
            $crate::sequence::run(target(), &ops)
        });
    };
}

/// The fuzz targets' `target()`: the FMU under test of type `$ty`, with the entry points
/// `$api`, made once.
#[doc(hidden)]
#[macro_export]
macro_rules! __target {
    ($ty:ty, $api:expr, $xml:expr, $internal_step:expr) => {
        fn target() -> &'static $ty {
            static T: std::sync::OnceLock<$ty> = std::sync::OnceLock::new();
            T.get_or_init(|| $crate::driver::Target {
                api: $api,
                model_description: $xml,
                internal_step: $internal_step,
            })
        }
    };
}

/// The FMU's `fmi3*` entry points as an [`sequence3::Api3`]:
/// `fmi3_api!(fmu_boom::fmi3_entry_points)`. The functions of the other variable types and
/// of the capabilities the FMUs lack are wrapped with small valid arrays.
#[macro_export]
macro_rules! fmi3_api {
    ($entry:path) => {{
        use fmi_sys::fmi3 as f;
        use $crate::oracle3::Call;
        use $crate::sequence3::OtherType;
        use $entry as e;
        $crate::sequence3::Api3 {
            get_version: e::fmi3GetVersion,
            instantiate: e::fmi3InstantiateCoSimulation,
            instantiate_me: e::fmi3InstantiateModelExchange,
            instantiate_se: e::fmi3InstantiateScheduledExecution,
            set_debug_logging: e::fmi3SetDebugLogging,
            enter_initialization_mode: e::fmi3EnterInitializationMode,
            exit_initialization_mode: e::fmi3ExitInitializationMode,
            terminate: e::fmi3Terminate,
            reset: e::fmi3Reset,
            get_float64: e::fmi3GetFloat64,
            get_int32: e::fmi3GetInt32,
            get_boolean: e::fmi3GetBoolean,
            get_string: e::fmi3GetString,
            set_float64: e::fmi3SetFloat64,
            set_int32: e::fmi3SetInt32,
            set_boolean: e::fmi3SetBoolean,
            set_string: e::fmi3SetString,
            do_step: e::fmi3DoStep,
            states: $crate::driver::StateFns {
                get: e::fmi3GetFMUState,
                set: e::fmi3SetFMUState,
                free: e::fmi3FreeFMUState,
                free_instance: e::fmi3FreeInstance,
                names: [
                    "fmi3GetFMUState",
                    "fmi3SetFMUState",
                    "fmi3FreeFMUState",
                    "fmi3FreeInstance",
                ],
            },
            other: vec![
                $crate::__fmi3_other!(e, "Float32", fmi3GetFloat32, fmi3SetFloat32, f32),
                $crate::__fmi3_other!(e, "Int8", fmi3GetInt8, fmi3SetInt8, i8),
                $crate::__fmi3_other!(e, "UInt8", fmi3GetUInt8, fmi3SetUInt8, u8),
                $crate::__fmi3_other!(e, "Int16", fmi3GetInt16, fmi3SetInt16, i16),
                $crate::__fmi3_other!(e, "UInt16", fmi3GetUInt16, fmi3SetUInt16, u16),
                $crate::__fmi3_other!(e, "UInt32", fmi3GetUInt32, fmi3SetUInt32, u32),
                $crate::__fmi3_other!(e, "Int64", fmi3GetInt64, fmi3SetInt64, i64),
                $crate::__fmi3_other!(e, "UInt64", fmi3GetUInt64, fmi3SetUInt64, u64),
                OtherType {
                    name: "Binary",
                    call_get: Call::Get,
                    call_set: Call::Set,
                    get: |c, v, n, buf, nv| {
                        let mut sizes = vec![0usize; nv];
                        unsafe {
                            e::fmi3GetBinary(
                                c,
                                v,
                                n,
                                sizes.as_mut_ptr(),
                                buf as *mut f::fmi3Binary,
                                nv,
                            )
                        }
                    },
                    set: |c, v, n, buf, nv| {
                        // every value a one-byte binary: the first byte of the buffer
                        let sizes = vec![1usize; nv];
                        let ptrs = vec![buf as *const u8; nv];
                        unsafe { e::fmi3SetBinary(c, v, n, sizes.as_ptr(), ptrs.as_ptr(), nv) }
                    },
                },
                OtherType {
                    name: "Clock",
                    call_get: Call::Clocks,
                    call_set: Call::Clocks,
                    get: |c, v, n, buf, _| unsafe { e::fmi3GetClock(c, v, n, buf as *mut bool) },
                    set: |c, v, n, buf, _| {
                        // clock values as the C ABI's bool: 0 or 1
                        let values = vec![false; n];
                        let _ = buf;
                        unsafe { e::fmi3SetClock(c, v, n, values.as_ptr()) }
                    },
                },
            ],
            unsupported: vec![
                $crate::__fmi3_plain!(e, fmi3EnterEventMode, EnterEventMode),
                $crate::__fmi3_plain!(e, fmi3EnterConfigurationMode, EnterConfigurationMode),
                $crate::__fmi3_plain!(e, fmi3ExitConfigurationMode, ExitConfigurationMode),
                $crate::__fmi3_plain!(e, fmi3EvaluateDiscreteStates, EvaluateDiscreteStates),
                $crate::__fmi3_with!(e, fmi3UpdateDiscreteStates, UpdateDiscreteStates, |c, s| (
                    c,
                    s.b.as_mut_ptr(),
                    s.b.as_mut_ptr().add(1),
                    s.b.as_mut_ptr().add(2),
                    s.b.as_mut_ptr().add(3),
                    s.b.as_mut_ptr().add(4),
                    s.x.as_mut_ptr(),
                )),
                $crate::__fmi3_plain!(e, fmi3EnterContinuousTimeMode, ModelExchange),
                $crate::__fmi3_with!(e, fmi3CompletedIntegratorStep, ModelExchange, |c, s| (
                    c,
                    false,
                    s.b.as_mut_ptr(),
                    s.b.as_mut_ptr().add(1),
                )),
                $crate::__fmi3_with!(e, fmi3SetTime, ModelExchange, |c, s| (c, 0.5)),
                $crate::__fmi3_with!(e, fmi3SetContinuousStates, ModelExchange, |c, s| (
                    c,
                    s.x.as_ptr(),
                    1
                )),
                $crate::__fmi3_with!(
                    e,
                    fmi3GetContinuousStateDerivatives,
                    ModelExchange,
                    |c, s| (c, s.x.as_mut_ptr(), 1)
                ),
                $crate::__fmi3_with!(e, fmi3GetEventIndicators, ModelExchange, |c, s| (
                    c,
                    s.x.as_mut_ptr(),
                    1
                )),
                $crate::__fmi3_with!(e, fmi3GetContinuousStates, ModelExchange, |c, s| (
                    c,
                    s.x.as_mut_ptr(),
                    1
                )),
                $crate::__fmi3_with!(
                    e,
                    fmi3GetNominalsOfContinuousStates,
                    ModelExchange,
                    |c, s| (c, s.x.as_mut_ptr(), 1)
                ),
                $crate::__fmi3_with!(e, fmi3GetNumberOfEventIndicators, ModelExchange, |c, s| (
                    c, &mut s.n
                )),
                $crate::__fmi3_with!(e, fmi3GetNumberOfContinuousStates, ModelExchange, |c, s| (
                    c, &mut s.n
                )),
                $crate::__fmi3_plain!(e, fmi3EnterStepMode, EnterStepMode),
                $crate::__fmi3_with!(e, fmi3GetOutputDerivatives, GetOutputDerivatives, |c, s| (
                    c,
                    s.v.as_ptr(),
                    1,
                    s.i32s.as_ptr(),
                    s.x.as_mut_ptr(),
                    1,
                )),
                $crate::__fmi3_with!(e, fmi3ActivateModelPartition, ScheduledExecution, |c, s| (
                    c, s.v[0], 0.0
                )),
                $crate::__fmi3_with!(
                    e,
                    fmi3GetNumberOfVariableDependencies,
                    VariableDependencies,
                    |c, s| (c, s.v[0], &mut s.n,)
                ),
                $crate::__fmi3_with!(
                    e,
                    fmi3GetVariableDependencies,
                    VariableDependencies,
                    |c, s| (
                        c,
                        s.v[0],
                        s.z.as_mut_ptr(),
                        s.r.as_mut_ptr(),
                        s.z2.as_mut_ptr(),
                        s.k.as_mut_ptr(),
                        1,
                    )
                ),
                $crate::__fmi3_with!(e, fmi3SerializedFMUStateSize, SerializeFmuState, |c, s| (
                    c, s.st, &mut s.n
                )),
                $crate::__fmi3_with!(e, fmi3SerializeFMUState, SerializeFmuState, |c, s| (
                    c,
                    s.st,
                    s.bytes.as_mut_ptr(),
                    8,
                )),
                $crate::__fmi3_with!(e, fmi3DeserializeFMUState, SerializeFmuState, |c, s| (
                    c,
                    s.bytes.as_ptr(),
                    8,
                    &mut s.st,
                )),
                $crate::__fmi3_with!(
                    e,
                    fmi3GetDirectionalDerivative,
                    DirectionalDerivative,
                    |c, s| (
                        c,
                        s.v.as_ptr(),
                        1,
                        s.v.as_ptr(),
                        1,
                        s.x2.as_ptr(),
                        1,
                        s.x.as_mut_ptr(),
                        1,
                    )
                ),
                $crate::__fmi3_with!(e, fmi3GetAdjointDerivative, AdjointDerivative, |c, s| (
                    c,
                    s.v.as_ptr(),
                    1,
                    s.v.as_ptr(),
                    1,
                    s.x2.as_ptr(),
                    1,
                    s.x.as_mut_ptr(),
                    1,
                )),
                $crate::__fmi3_with!(e, fmi3GetIntervalDecimal, Clocks, |c, s| (
                    c,
                    s.v.as_ptr(),
                    1,
                    s.x.as_mut_ptr(),
                    s.q.as_mut_ptr(),
                )),
                $crate::__fmi3_with!(e, fmi3GetIntervalFraction, Clocks, |c, s| (
                    c,
                    s.v.as_ptr(),
                    1,
                    s.u.as_mut_ptr(),
                    s.u2.as_mut_ptr(),
                    s.q.as_mut_ptr(),
                )),
                $crate::__fmi3_with!(e, fmi3GetShiftDecimal, Clocks, |c, s| (
                    c,
                    s.v.as_ptr(),
                    1,
                    s.x.as_mut_ptr()
                )),
                $crate::__fmi3_with!(e, fmi3GetShiftFraction, Clocks, |c, s| (
                    c,
                    s.v.as_ptr(),
                    1,
                    s.u.as_mut_ptr(),
                    s.u2.as_mut_ptr(),
                )),
                $crate::__fmi3_with!(e, fmi3SetIntervalDecimal, Clocks, |c, s| (
                    c,
                    s.v.as_ptr(),
                    1,
                    s.x.as_ptr()
                )),
                $crate::__fmi3_with!(e, fmi3SetIntervalFraction, Clocks, |c, s| (
                    c,
                    s.v.as_ptr(),
                    1,
                    s.u.as_ptr(),
                    s.u2.as_ptr(),
                )),
                $crate::__fmi3_with!(e, fmi3SetShiftDecimal, Clocks, |c, s| (
                    c,
                    s.v.as_ptr(),
                    1,
                    s.x.as_ptr()
                )),
                $crate::__fmi3_with!(e, fmi3SetShiftFraction, Clocks, |c, s| (
                    c,
                    s.v.as_ptr(),
                    1,
                    s.u.as_ptr(),
                    s.u2.as_ptr(),
                )),
                $crate::__fmi3_with!(e, fmi3GetClock, Clocks, |c, s| (
                    c,
                    s.v.as_ptr(),
                    1,
                    s.b.as_mut_ptr()
                )),
                $crate::__fmi3_with!(e, fmi3SetClock, Clocks, |c, s| (
                    c,
                    s.v.as_ptr(),
                    1,
                    s.b.as_ptr()
                )),
            ],
        }
    }};
}

/// [`fmi3_api!`]'s get and set of a type without variables.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_other {
    ($e:ident, $name:literal, $get:ident, $set:ident, $t:ty) => {
        $crate::sequence3::OtherType {
            name: $name,
            call_get: $crate::oracle3::Call::Get,
            call_set: $crate::oracle3::Call::Set,
            get: |c, v, n, buf, nv| unsafe { $e::$get(c, v, n, buf as *mut $t, nv) },
            set: |c, v, n, buf, nv| unsafe { $e::$set(c, v, n, buf as *const $t, nv) },
        }
    };
}

/// [`fmi3_api!`]'s unsupported function of the instance alone.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_plain {
    ($e:ident, $name:ident, $call:ident) => {
        $crate::sequence3::Unsupported {
            name: stringify!($name),
            call: $crate::oracle3::Call::$call,
            f: |c, _| unsafe { $e::$name(c) },
        }
    };
}

/// [`fmi3_api!`]'s unsupported function with arguments from a [`sequence3::Scratch`].
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_with {
    ($e:ident, $name:ident, $call:ident, |$c:ident, $s:ident| ($($arg:expr),* $(,)?)) => {
        $crate::sequence3::Unsupported {
            name: stringify!($name),
            call: $crate::oracle3::Call::$call,
            #[allow(unused_variables)]
            f: |$c, $s| unsafe { $e::$name($($arg),*) },
        }
    };
}

/// The FMI 3.0 call-sequence fuzz target of one FMU: its entry-point module, its FMI 3.0
/// model description's text and the parameter bounding its internal step (if any).
#[macro_export]
macro_rules! fmi3_target {
    ($entry:path, $xml:expr, $internal_step:expr) => {
        $crate::__target!(
            $crate::sequence3::Target3,
            $crate::fmi3_api!($entry),
            $xml,
            $internal_step
        );
        libfuzzer_sys::fuzz_target!(|data: &[u8]| { $crate::sequence3::run(target(), data) });
    };
}
