//! [`export_fmi3!`](crate::export_fmi3): the `#[no_mangle]` symbols of
//! every function of `fmi3Functions.h`, and their names
//! ([`EXPORTED_SYMBOLS`]). fmpy binds the whole function table by name
//! when it loads an FMI 3.0 binary, so every one must exist, the functions
//! of the interface types and features this FMU does not have included
//! (they refuse, saying why).
//!
//! Both come from one table, [`function_table!`](crate::function_table):
//! each C function's name and signature is written there once, with a
//! one-line body that forwards to the generic function in [`crate::ffi`].
//! `fmi_abi::extern_functions!` expands the table into the exported
//! functions, `fmi_abi::symbol_names!` into [`EXPORTED_SYMBOLS`]; the tests
//! of `crates/fmus/fmi3-*` check that the built binary exports exactly
//! that list.

/// Emit every FMI 3.0 function (`#[no_mangle] extern "C"`, unprefixed
/// names) for the model type `$model`, which must implement
/// [`fmu_core::CoSimulation`]. Invoke once per `cdylib`, at the crate root:
///
/// ```ignore
/// fmi3::export_fmi3!(fmu_core::Component<crate::interface::Tether>);
/// ```
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        mod __fmi3_exports {
            #[allow(unused_imports)]
            use super::*;
            #[allow(unused_imports)]
            use ::std::ffi::{c_char, c_int, c_void};
            #[allow(unused_imports)]
            use $crate::types::*;
            $crate::function_table!(extern_functions[$model]);
        }
    };
}

/// The table of every function of `fmi3Functions.h`: its C name and
/// signature, and the call of [`crate::ffi`] it forwards to (`M` is the
/// model type). `$emit` is `extern_functions` or `symbol_names` of
/// `fmi_abi`, which receives the bracket and the entries.
#[doc(hidden)]
#[macro_export]
macro_rules! function_table {
    ($emit:ident [$($ctx:tt)*]) => {
        $crate::abi::$emit! {
        [$($ctx)*]
        /// `fmi3GetVersion`.
        safe extern "C" fn fmi3GetVersion() -> *const c_char {
            $crate::ffi::get_version()
        }
        /// `fmi3SetDebugLogging`.
        unsafe extern "C" fn fmi3SetDebugLogging(
            instance: fmi3Instance,
            logging_on: fmi3Boolean,
            n_categories: usize,
            categories: *const fmi3String,
        ) -> Status {
            unsafe {
                $crate::ffi::lifecycle::set_debug_logging::<M>(
                    instance,
                    logging_on,
                    n_categories,
                    categories,
                )
            }
        }
        /// `fmi3InstantiateModelExchange`.
        unsafe extern "C" fn fmi3InstantiateModelExchange(
            _instance_name: fmi3String,
            _instantiation_token: fmi3String,
            _resource_path: fmi3String,
            _visible: fmi3Boolean,
            _logging_on: fmi3Boolean,
            instance_environment: fmi3InstanceEnvironment,
            log_message: fmi3LogMessageCallback,
        ) -> fmi3Instance {
            unsafe {
                $crate::ffi::lifecycle::instantiate_other::<M>(
                    "fmi3InstantiateModelExchange",
                    instance_environment,
                    log_message,
                )
            }
        }
        /// `fmi3InstantiateCoSimulation`.
        unsafe extern "C" fn fmi3InstantiateCoSimulation(
            instance_name: fmi3String,
            instantiation_token: fmi3String,
            resource_path: fmi3String,
            _visible: fmi3Boolean,
            logging_on: fmi3Boolean,
            event_mode_used: fmi3Boolean,
            early_return_allowed: fmi3Boolean,
            _required_intermediate_variables: *const fmi3ValueReference,
            n_required_intermediate_variables: usize,
            instance_environment: fmi3InstanceEnvironment,
            log_message: fmi3LogMessageCallback,
            _intermediate_update: fmi3IntermediateUpdateCallback,
        ) -> fmi3Instance {
            /// The token, computed at the first instantiation: a constant
            /// of the build (a write-once memo, not state any instance
            /// can change).
            fn expected_token() -> String {
                static TOKEN: $crate::abi::token::TokenMemo =
                    $crate::abi::token::TokenMemo::new();
                TOKEN.get($crate::ffi::lifecycle::fresh_token::<M>)
            }
            let request = $crate::ffi::lifecycle::CoSimulationRequest {
                instance_name,
                instantiation_token,
                resource_path,
                logging_on,
                event_mode_used,
                early_return_allowed,
                n_required_intermediate_variables,
                instance_environment,
                log_message,
            };
            unsafe {
                $crate::ffi::lifecycle::instantiate_co_simulation::<M>(request, expected_token)
            }
        }
        /// `fmi3InstantiateScheduledExecution`.
        unsafe extern "C" fn fmi3InstantiateScheduledExecution(
            _instance_name: fmi3String,
            _instantiation_token: fmi3String,
            _resource_path: fmi3String,
            _visible: fmi3Boolean,
            _logging_on: fmi3Boolean,
            instance_environment: fmi3InstanceEnvironment,
            log_message: fmi3LogMessageCallback,
            _clock_update: *const c_void,
            _lock_preemption: *const c_void,
            _unlock_preemption: *const c_void,
        ) -> fmi3Instance {
            unsafe {
                $crate::ffi::lifecycle::instantiate_other::<M>(
                    "fmi3InstantiateScheduledExecution",
                    instance_environment,
                    log_message,
                )
            }
        }
        /// `fmi3FreeInstance`.
        unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
            unsafe { $crate::ffi::lifecycle::free_instance::<M>(instance) }
        }
        /// `fmi3EnterInitializationMode`.
        unsafe extern "C" fn fmi3EnterInitializationMode(
            instance: fmi3Instance,
            tolerance_defined: fmi3Boolean,
            tolerance: fmi3Float64,
            start_time: fmi3Float64,
            stop_time_defined: fmi3Boolean,
            stop_time: fmi3Float64,
        ) -> Status {
            unsafe {
                $crate::ffi::lifecycle::enter_initialization_mode::<M>(
                    instance,
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }
        }
        /// `fmi3ExitInitializationMode`.
        unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> Status {
            unsafe { $crate::ffi::lifecycle::exit_initialization_mode::<M>(instance) }
        }
        /// `fmi3EnterEventMode`.
        unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> Status {
            unsafe {
                $crate::ffi::lifecycle::refuse_event_mode::<M>(instance, "fmi3EnterEventMode")
            }
        }
        /// `fmi3Terminate`.
        unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> Status {
            unsafe { $crate::ffi::lifecycle::terminate::<M>(instance) }
        }
        /// `fmi3Reset`.
        unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> Status {
            unsafe { $crate::ffi::lifecycle::reset::<M>(instance) }
        }
        /// `fmi3GetFloat32`.
        unsafe extern "C" fn fmi3GetFloat32(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut fmi3Float32,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::get_other::<M, fmi3Float32>(
                    instance,
                    "fmi3GetFloat32",
                    "Float32",
                    vr,
                    nvr,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetFloat64`.
        unsafe extern "C" fn fmi3GetFloat64(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut fmi3Float64,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::get_float64::<M>(instance, vr, nvr, values, n_values)
            }
        }
        /// `fmi3GetInt8`.
        unsafe extern "C" fn fmi3GetInt8(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut fmi3Int8,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::get_other::<M, fmi3Int8>(
                    instance,
                    "fmi3GetInt8",
                    "Int8",
                    vr,
                    nvr,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetUInt8`.
        unsafe extern "C" fn fmi3GetUInt8(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut fmi3UInt8,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::get_other::<M, fmi3UInt8>(
                    instance,
                    "fmi3GetUInt8",
                    "UInt8",
                    vr,
                    nvr,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetInt16`.
        unsafe extern "C" fn fmi3GetInt16(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut fmi3Int16,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::get_other::<M, fmi3Int16>(
                    instance,
                    "fmi3GetInt16",
                    "Int16",
                    vr,
                    nvr,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetUInt16`.
        unsafe extern "C" fn fmi3GetUInt16(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut fmi3UInt16,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::get_other::<M, fmi3UInt16>(
                    instance,
                    "fmi3GetUInt16",
                    "UInt16",
                    vr,
                    nvr,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetInt32`.
        unsafe extern "C" fn fmi3GetInt32(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut fmi3Int32,
            n_values: usize,
        ) -> Status {
            unsafe { $crate::ffi::values::get_int32::<M>(instance, vr, nvr, values, n_values) }
        }
        /// `fmi3GetUInt32`.
        unsafe extern "C" fn fmi3GetUInt32(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut fmi3UInt32,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::get_other::<M, fmi3UInt32>(
                    instance,
                    "fmi3GetUInt32",
                    "UInt32",
                    vr,
                    nvr,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetInt64`.
        unsafe extern "C" fn fmi3GetInt64(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut fmi3Int64,
            n_values: usize,
        ) -> Status {
            unsafe { $crate::ffi::values::get_int64::<M>(instance, vr, nvr, values, n_values) }
        }
        /// `fmi3GetUInt64`.
        unsafe extern "C" fn fmi3GetUInt64(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut fmi3UInt64,
            n_values: usize,
        ) -> Status {
            unsafe { $crate::ffi::values::get_uint64::<M>(instance, vr, nvr, values, n_values) }
        }
        /// `fmi3GetBoolean`.
        unsafe extern "C" fn fmi3GetBoolean(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut fmi3Boolean,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::get_boolean::<M>(instance, vr, nvr, values, n_values)
            }
        }
        /// `fmi3GetString`.
        unsafe extern "C" fn fmi3GetString(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut fmi3String,
            n_values: usize,
        ) -> Status {
            unsafe { $crate::ffi::values::get_string::<M>(instance, vr, nvr, values, n_values) }
        }
        /// `fmi3GetBinary`.
        unsafe extern "C" fn fmi3GetBinary(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _value_sizes: *mut usize,
            values: *mut fmi3Binary,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::get_other::<M, fmi3Binary>(
                    instance,
                    "fmi3GetBinary",
                    "Binary",
                    vr,
                    nvr,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetClock`.
        unsafe extern "C" fn fmi3GetClock(
            instance: fmi3Instance,
            _vr: *const fmi3ValueReference,
            _nvr: usize,
            _values: *mut fmi3Clock,
        ) -> Status {
            unsafe { $crate::ffi::refused::clocks::<M>(instance, "fmi3GetClock") }
        }
        /// `fmi3SetFloat32`.
        unsafe extern "C" fn fmi3SetFloat32(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const fmi3Float32,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::set_other::<M, fmi3Float32>(
                    instance,
                    "fmi3SetFloat32",
                    "Float32",
                    vr,
                    nvr,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetFloat64`.
        unsafe extern "C" fn fmi3SetFloat64(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const fmi3Float64,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::set_float64::<M>(instance, vr, nvr, values, n_values)
            }
        }
        /// `fmi3SetInt8`.
        unsafe extern "C" fn fmi3SetInt8(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const fmi3Int8,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::set_other::<M, fmi3Int8>(
                    instance,
                    "fmi3SetInt8",
                    "Int8",
                    vr,
                    nvr,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetUInt8`.
        unsafe extern "C" fn fmi3SetUInt8(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const fmi3UInt8,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::set_other::<M, fmi3UInt8>(
                    instance,
                    "fmi3SetUInt8",
                    "UInt8",
                    vr,
                    nvr,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetInt16`.
        unsafe extern "C" fn fmi3SetInt16(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const fmi3Int16,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::set_other::<M, fmi3Int16>(
                    instance,
                    "fmi3SetInt16",
                    "Int16",
                    vr,
                    nvr,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetUInt16`.
        unsafe extern "C" fn fmi3SetUInt16(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const fmi3UInt16,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::set_other::<M, fmi3UInt16>(
                    instance,
                    "fmi3SetUInt16",
                    "UInt16",
                    vr,
                    nvr,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetInt32`.
        unsafe extern "C" fn fmi3SetInt32(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const fmi3Int32,
            n_values: usize,
        ) -> Status {
            unsafe { $crate::ffi::values::set_int32::<M>(instance, vr, nvr, values, n_values) }
        }
        /// `fmi3SetUInt32`.
        unsafe extern "C" fn fmi3SetUInt32(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const fmi3UInt32,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::set_other::<M, fmi3UInt32>(
                    instance,
                    "fmi3SetUInt32",
                    "UInt32",
                    vr,
                    nvr,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetInt64`.
        unsafe extern "C" fn fmi3SetInt64(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const fmi3Int64,
            n_values: usize,
        ) -> Status {
            unsafe { $crate::ffi::values::set_int64::<M>(instance, vr, nvr, values, n_values) }
        }
        /// `fmi3SetUInt64`.
        unsafe extern "C" fn fmi3SetUInt64(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const fmi3UInt64,
            n_values: usize,
        ) -> Status {
            unsafe { $crate::ffi::values::set_uint64::<M>(instance, vr, nvr, values, n_values) }
        }
        /// `fmi3SetBoolean`.
        unsafe extern "C" fn fmi3SetBoolean(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const fmi3Boolean,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::set_boolean::<M>(instance, vr, nvr, values, n_values)
            }
        }
        /// `fmi3SetString`.
        unsafe extern "C" fn fmi3SetString(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const fmi3String,
            n_values: usize,
        ) -> Status {
            unsafe { $crate::ffi::values::set_string::<M>(instance, vr, nvr, values, n_values) }
        }
        /// `fmi3SetBinary`.
        unsafe extern "C" fn fmi3SetBinary(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _value_sizes: *const usize,
            values: *const fmi3Binary,
            n_values: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::values::set_other::<M, fmi3Binary>(
                    instance,
                    "fmi3SetBinary",
                    "Binary",
                    vr,
                    nvr,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetClock`.
        unsafe extern "C" fn fmi3SetClock(
            instance: fmi3Instance,
            _vr: *const fmi3ValueReference,
            _nvr: usize,
            _values: *const fmi3Clock,
        ) -> Status {
            unsafe { $crate::ffi::refused::clocks::<M>(instance, "fmi3SetClock") }
        }
        /// `fmi3GetNumberOfVariableDependencies`.
        unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
            instance: fmi3Instance,
            value_reference: fmi3ValueReference,
            n_dependencies: *mut usize,
        ) -> Status {
            unsafe {
                $crate::ffi::step::get_number_of_variable_dependencies::<M>(
                    instance,
                    value_reference,
                    n_dependencies,
                )
            }
        }
        /// `fmi3GetVariableDependencies`.
        unsafe extern "C" fn fmi3GetVariableDependencies(
            instance: fmi3Instance,
            dependent: fmi3ValueReference,
            _element_indices_of_dependent: *mut usize,
            _independents: *mut fmi3ValueReference,
            _element_indices_of_independents: *mut usize,
            _dependency_kinds: *mut c_int,
            n_dependencies: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::step::get_variable_dependencies::<M>(
                    instance,
                    dependent,
                    n_dependencies,
                )
            }
        }
        /// `fmi3GetFMUState`.
        unsafe extern "C" fn fmi3GetFMUState(
            instance: fmi3Instance,
            state: *mut fmi3FMUState,
        ) -> Status {
            unsafe { $crate::ffi::fmu_state::get_fmu_state::<M>(instance, state) }
        }
        /// `fmi3SetFMUState`.
        unsafe extern "C" fn fmi3SetFMUState(
            instance: fmi3Instance,
            state: fmi3FMUState,
        ) -> Status {
            unsafe { $crate::ffi::fmu_state::set_fmu_state::<M>(instance, state) }
        }
        /// `fmi3FreeFMUState`.
        unsafe extern "C" fn fmi3FreeFMUState(
            instance: fmi3Instance,
            state: *mut fmi3FMUState,
        ) -> Status {
            unsafe { $crate::ffi::fmu_state::free_fmu_state::<M>(instance, state) }
        }
        /// `fmi3SerializedFMUStateSize`.
        unsafe extern "C" fn fmi3SerializedFMUStateSize(
            instance: fmi3Instance,
            state: fmi3FMUState,
            size: *mut usize,
        ) -> Status {
            unsafe {
                $crate::ffi::fmu_state::serialized_fmu_state_size::<M>(instance, state, size)
            }
        }
        /// `fmi3SerializeFMUState`.
        unsafe extern "C" fn fmi3SerializeFMUState(
            instance: fmi3Instance,
            state: fmi3FMUState,
            serialized_state: *mut fmi3Byte,
            size: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::fmu_state::serialize_fmu_state::<M>(
                    instance,
                    state,
                    serialized_state,
                    size,
                )
            }
        }
        /// `fmi3DeserializeFMUState`.
        unsafe extern "C" fn fmi3DeserializeFMUState(
            instance: fmi3Instance,
            serialized_state: *const fmi3Byte,
            size: usize,
            state: *mut fmi3FMUState,
        ) -> Status {
            unsafe {
                $crate::ffi::fmu_state::deserialize_fmu_state::<M>(
                    instance,
                    serialized_state,
                    size,
                    state,
                )
            }
        }
        /// `fmi3GetDirectionalDerivative`.
        unsafe extern "C" fn fmi3GetDirectionalDerivative(
            instance: fmi3Instance,
            _unknowns: *const fmi3ValueReference,
            _n_unknowns: usize,
            _knowns: *const fmi3ValueReference,
            _n_knowns: usize,
            _seed: *const fmi3Float64,
            _n_seed: usize,
            _sensitivity: *mut fmi3Float64,
            _n_sensitivity: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::step::refuse_derivatives::<M>(
                    instance,
                    "fmi3GetDirectionalDerivative",
                )
            }
        }
        /// `fmi3GetAdjointDerivative`.
        unsafe extern "C" fn fmi3GetAdjointDerivative(
            instance: fmi3Instance,
            _unknowns: *const fmi3ValueReference,
            _n_unknowns: usize,
            _knowns: *const fmi3ValueReference,
            _n_knowns: usize,
            _seed: *const fmi3Float64,
            _n_seed: usize,
            _sensitivity: *mut fmi3Float64,
            _n_sensitivity: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::step::refuse_derivatives::<M>(instance, "fmi3GetAdjointDerivative")
            }
        }
        /// `fmi3EnterConfigurationMode`.
        unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> Status {
            unsafe { $crate::ffi::lifecycle::enter_configuration_mode::<M>(instance) }
        }
        /// `fmi3ExitConfigurationMode`.
        unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> Status {
            unsafe { $crate::ffi::lifecycle::exit_configuration_mode::<M>(instance) }
        }
        /// `fmi3GetIntervalDecimal`.
        unsafe extern "C" fn fmi3GetIntervalDecimal(
            instance: fmi3Instance,
            _vr: *const fmi3ValueReference,
            _nvr: usize,
            _intervals: *mut fmi3Float64,
            _qualifiers: *mut c_int,
        ) -> Status {
            unsafe { $crate::ffi::refused::clocks::<M>(instance, "fmi3GetIntervalDecimal") }
        }
        /// `fmi3GetIntervalFraction`.
        unsafe extern "C" fn fmi3GetIntervalFraction(
            instance: fmi3Instance,
            _vr: *const fmi3ValueReference,
            _nvr: usize,
            _counters: *mut fmi3UInt64,
            _resolutions: *mut fmi3UInt64,
            _qualifiers: *mut c_int,
        ) -> Status {
            unsafe { $crate::ffi::refused::clocks::<M>(instance, "fmi3GetIntervalFraction") }
        }
        /// `fmi3GetShiftDecimal`.
        unsafe extern "C" fn fmi3GetShiftDecimal(
            instance: fmi3Instance,
            _vr: *const fmi3ValueReference,
            _nvr: usize,
            _shifts: *mut fmi3Float64,
        ) -> Status {
            unsafe { $crate::ffi::refused::clocks::<M>(instance, "fmi3GetShiftDecimal") }
        }
        /// `fmi3GetShiftFraction`.
        unsafe extern "C" fn fmi3GetShiftFraction(
            instance: fmi3Instance,
            _vr: *const fmi3ValueReference,
            _nvr: usize,
            _counters: *mut fmi3UInt64,
            _resolutions: *mut fmi3UInt64,
        ) -> Status {
            unsafe { $crate::ffi::refused::clocks::<M>(instance, "fmi3GetShiftFraction") }
        }
        /// `fmi3SetIntervalDecimal`.
        unsafe extern "C" fn fmi3SetIntervalDecimal(
            instance: fmi3Instance,
            _vr: *const fmi3ValueReference,
            _nvr: usize,
            _intervals: *const fmi3Float64,
        ) -> Status {
            unsafe { $crate::ffi::refused::clocks::<M>(instance, "fmi3SetIntervalDecimal") }
        }
        /// `fmi3SetIntervalFraction`.
        unsafe extern "C" fn fmi3SetIntervalFraction(
            instance: fmi3Instance,
            _vr: *const fmi3ValueReference,
            _nvr: usize,
            _counters: *const fmi3UInt64,
            _resolutions: *const fmi3UInt64,
        ) -> Status {
            unsafe { $crate::ffi::refused::clocks::<M>(instance, "fmi3SetIntervalFraction") }
        }
        /// `fmi3SetShiftDecimal`.
        unsafe extern "C" fn fmi3SetShiftDecimal(
            instance: fmi3Instance,
            _vr: *const fmi3ValueReference,
            _nvr: usize,
            _shifts: *const fmi3Float64,
        ) -> Status {
            unsafe { $crate::ffi::refused::clocks::<M>(instance, "fmi3SetShiftDecimal") }
        }
        /// `fmi3SetShiftFraction`.
        unsafe extern "C" fn fmi3SetShiftFraction(
            instance: fmi3Instance,
            _vr: *const fmi3ValueReference,
            _nvr: usize,
            _counters: *const fmi3UInt64,
            _resolutions: *const fmi3UInt64,
        ) -> Status {
            unsafe { $crate::ffi::refused::clocks::<M>(instance, "fmi3SetShiftFraction") }
        }
        /// `fmi3EvaluateDiscreteStates`.
        unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> Status {
            unsafe {
                $crate::ffi::lifecycle::refuse_event_mode::<M>(
                    instance,
                    "fmi3EvaluateDiscreteStates",
                )
            }
        }
        /// `fmi3UpdateDiscreteStates`.
        unsafe extern "C" fn fmi3UpdateDiscreteStates(
            instance: fmi3Instance,
            _discrete_states_need_update: *mut fmi3Boolean,
            _terminate_simulation: *mut fmi3Boolean,
            _nominals_of_continuous_states_changed: *mut fmi3Boolean,
            _values_of_continuous_states_changed: *mut fmi3Boolean,
            _next_event_time_defined: *mut fmi3Boolean,
            _next_event_time: *mut fmi3Float64,
        ) -> Status {
            unsafe {
                $crate::ffi::lifecycle::refuse_event_mode::<M>(
                    instance,
                    "fmi3UpdateDiscreteStates",
                )
            }
        }
        /// `fmi3EnterContinuousTimeMode`.
        unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> Status {
            unsafe {
                $crate::ffi::refused::model_exchange::<M>(
                    instance,
                    "fmi3EnterContinuousTimeMode",
                )
            }
        }
        /// `fmi3CompletedIntegratorStep`.
        unsafe extern "C" fn fmi3CompletedIntegratorStep(
            instance: fmi3Instance,
            _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
            _enter_event_mode: *mut fmi3Boolean,
            _terminate_simulation: *mut fmi3Boolean,
        ) -> Status {
            unsafe {
                $crate::ffi::refused::model_exchange::<M>(
                    instance,
                    "fmi3CompletedIntegratorStep",
                )
            }
        }
        /// `fmi3SetTime`.
        unsafe extern "C" fn fmi3SetTime(
            instance: fmi3Instance,
            _time: fmi3Float64,
        ) -> Status {
            unsafe { $crate::ffi::refused::model_exchange::<M>(instance, "fmi3SetTime") }
        }
        /// `fmi3SetContinuousStates`.
        unsafe extern "C" fn fmi3SetContinuousStates(
            instance: fmi3Instance,
            _continuous_states: *const fmi3Float64,
            _n_continuous_states: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::refused::model_exchange::<M>(instance, "fmi3SetContinuousStates")
            }
        }
        /// `fmi3GetContinuousStateDerivatives`.
        unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
            instance: fmi3Instance,
            _derivatives: *mut fmi3Float64,
            _n_continuous_states: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::refused::model_exchange::<M>(
                    instance,
                    "fmi3GetContinuousStateDerivatives",
                )
            }
        }
        /// `fmi3GetEventIndicators`.
        unsafe extern "C" fn fmi3GetEventIndicators(
            instance: fmi3Instance,
            _event_indicators: *mut fmi3Float64,
            _n_event_indicators: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::refused::model_exchange::<M>(instance, "fmi3GetEventIndicators")
            }
        }
        /// `fmi3GetContinuousStates`.
        unsafe extern "C" fn fmi3GetContinuousStates(
            instance: fmi3Instance,
            _continuous_states: *mut fmi3Float64,
            _n_continuous_states: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::refused::model_exchange::<M>(instance, "fmi3GetContinuousStates")
            }
        }
        /// `fmi3GetNominalsOfContinuousStates`.
        unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
            instance: fmi3Instance,
            _nominals: *mut fmi3Float64,
            _n_continuous_states: usize,
        ) -> Status {
            unsafe {
                $crate::ffi::refused::model_exchange::<M>(
                    instance,
                    "fmi3GetNominalsOfContinuousStates",
                )
            }
        }
        /// `fmi3GetNumberOfEventIndicators`.
        unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
            instance: fmi3Instance,
            _n_event_indicators: *mut usize,
        ) -> Status {
            unsafe {
                $crate::ffi::refused::model_exchange::<M>(
                    instance,
                    "fmi3GetNumberOfEventIndicators",
                )
            }
        }
        /// `fmi3GetNumberOfContinuousStates`.
        unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
            instance: fmi3Instance,
            _n_continuous_states: *mut usize,
        ) -> Status {
            unsafe {
                $crate::ffi::refused::model_exchange::<M>(
                    instance,
                    "fmi3GetNumberOfContinuousStates",
                )
            }
        }
        /// `fmi3EnterStepMode`.
        unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> Status {
            unsafe {
                $crate::ffi::lifecycle::refuse_event_mode::<M>(instance, "fmi3EnterStepMode")
            }
        }
        /// `fmi3GetOutputDerivatives`.
        unsafe extern "C" fn fmi3GetOutputDerivatives(
            instance: fmi3Instance,
            _vr: *const fmi3ValueReference,
            _nvr: usize,
            _orders: *const fmi3Int32,
            _values: *mut fmi3Float64,
            _n_values: usize,
        ) -> Status {
            unsafe { $crate::ffi::step::get_output_derivatives::<M>(instance) }
        }
        /// `fmi3DoStep`.
        unsafe extern "C" fn fmi3DoStep(
            instance: fmi3Instance,
            current_communication_point: fmi3Float64,
            communication_step_size: fmi3Float64,
            no_set_fmu_state_prior_to_current_point: fmi3Boolean,
            event_handling_needed: *mut fmi3Boolean,
            terminate_simulation: *mut fmi3Boolean,
            early_return: *mut fmi3Boolean,
            last_successful_time: *mut fmi3Float64,
        ) -> Status {
            unsafe {
                $crate::ffi::step::do_step::<M>(
                    instance,
                    current_communication_point,
                    communication_step_size,
                    no_set_fmu_state_prior_to_current_point,
                    event_handling_needed,
                    terminate_simulation,
                    early_return,
                    last_successful_time,
                )
            }
        }
        /// `fmi3ActivateModelPartition`.
        unsafe extern "C" fn fmi3ActivateModelPartition(
            instance: fmi3Instance,
            _clock_reference: fmi3ValueReference,
            _activation_time: fmi3Float64,
        ) -> Status {
            unsafe {
                $crate::ffi::refused::scheduled_execution::<M>(
                    instance,
                    "fmi3ActivateModelPartition",
                )
            }
        }
        }
    };
}

crate::function_table!(symbol_names[]);
