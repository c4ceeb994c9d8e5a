//! Shared code of boomsim's fuzz targets: the FMI call-sequence harness that drives one of
//! the project's FMUs through its C entry points ([`sequence`]) and the independent model of
//! the FMI 2.0 state machine it checks every returned status against ([`oracle`]).

pub mod oracle;
pub mod sequence;

/// The FMU's `fmi2*` entry points as an [`sequence::Api`]: `fmi2_api!(fmu_boom::fmi2_entry_points)`.
#[macro_export]
macro_rules! fmi2_api {
    ($entry:path) => {{
        use $entry as e;
        $crate::sequence::Api {
            instantiate: e::fmi2Instantiate,
            free_instance: e::fmi2FreeInstance,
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
            get_fmu_state: e::fmi2GetFMUstate,
            set_fmu_state: e::fmi2SetFMUstate,
            free_fmu_state: e::fmi2FreeFMUstate,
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
        fn target() -> &'static $crate::sequence::Target {
            static T: std::sync::OnceLock<$crate::sequence::Target> = std::sync::OnceLock::new();
            T.get_or_init(|| $crate::sequence::Target {
                api: $crate::fmi2_api!($entry),
                model_description: $xml,
                internal_step: $internal_step,
            })
        }
        libfuzzer_sys::fuzz_target!(|ops: Vec<$crate::sequence::Op>| {
            $crate::sequence::run(target(), &ops)
        });
    };
}
