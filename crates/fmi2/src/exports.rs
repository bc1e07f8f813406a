//! [`export_fmi2!`](crate::export_fmi2): the `#[no_mangle]` symbols of
//! every FMI 2.0 common and co-simulation function, and their names
//! ([`EXPORTED_SYMBOLS`]).
//!
//! Both come from one table, [`function_table!`](crate::function_table):
//! each C function's name and signature is written there once, with a
//! one-line body that forwards to the generic function of the same name in
//! [`crate::ffi`]. `fmi_abi::extern_functions!` expands the table into the
//! exported functions, `fmi_abi::symbol_names!` into [`EXPORTED_SYMBOLS`];
//! the tests of `crates/fmus/fmi2-*` check that the built binary exports
//! exactly that list.

/// Emit every FMI 2.0 common and co-simulation function (`#[no_mangle]
/// extern "C"`, unprefixed names) for the model type `$model`, which must
/// implement [`CoSimulation`](crate::CoSimulation). Invoke once per
/// `cdylib`, at the crate root:
///
/// ```ignore
/// fmi2::export_fmi2!(fmu_core::Component<crate::interface::Tether>);
/// ```
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod __fmi2_exports {
            #[allow(unused_imports)]
            use super::*;
            use ::std::ffi::{c_char, c_int};
            use $crate::types::{
                fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate,
                fmi2Integer, fmi2Real, fmi2String, fmi2ValueReference, Status,
            };
            $crate::function_table!(extern_functions[$model]);
        }
    };
}

/// The table of every FMI 2.0 common and co-simulation function: its C
/// name and signature, and the call of [`crate::ffi`] it forwards to (`M`
/// is the model type). `$emit` is `extern_functions` or `symbol_names` of
/// `fmi_abi`, which receives the bracket and the entries.
#[doc(hidden)]
#[macro_export]
macro_rules! function_table {
    ($emit:ident [$($ctx:tt)*]) => {
        $crate::abi::$emit! {
        [$($ctx)*]
        /// `fmi2GetTypesPlatform`.
        safe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
            $crate::ffi::get_types_platform()
        }
        /// `fmi2GetVersion`.
        safe extern "C" fn fmi2GetVersion() -> *const c_char {
            $crate::ffi::get_version()
        }
        /// `fmi2SetDebugLogging`.
        unsafe extern "C" fn fmi2SetDebugLogging(
            c: fmi2Component,
            logging_on: fmi2Boolean,
            n: usize,
            categories: *const fmi2String,
        ) -> Status {
            unsafe { $crate::ffi::set_debug_logging::<M>(c, logging_on, n, categories) }
        }
        /// `fmi2Instantiate`.
        unsafe extern "C" fn fmi2Instantiate(
            instance_name: fmi2String,
            fmu_type: c_int,
            guid: fmi2String,
            resource_location: fmi2String,
            functions: *const fmi2CallbackFunctions,
            visible: fmi2Boolean,
            logging_on: fmi2Boolean,
        ) -> fmi2Component {
            /// The GUID, computed at the first instantiation: a constant
            /// of the build (a write-once memo, not state any instance
            /// can change).
            fn expected_guid() -> String {
                static GUID: $crate::abi::token::TokenMemo =
                    $crate::abi::token::TokenMemo::new();
                GUID.get($crate::ffi::fresh_guid::<M>)
            }
            unsafe {
                $crate::ffi::instantiate_with_guid::<M>(
                    instance_name,
                    fmu_type,
                    guid,
                    resource_location,
                    functions,
                    visible,
                    logging_on,
                    expected_guid,
                )
            }
        }
        /// `fmi2FreeInstance`.
        unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
            unsafe { $crate::ffi::free_instance::<M>(c) }
        }
        /// `fmi2SetupExperiment`.
        unsafe extern "C" fn fmi2SetupExperiment(
            c: fmi2Component,
            tolerance_defined: fmi2Boolean,
            tolerance: fmi2Real,
            start_time: fmi2Real,
            stop_time_defined: fmi2Boolean,
            stop_time: fmi2Real,
        ) -> Status {
            unsafe {
                $crate::ffi::setup_experiment::<M>(
                    c,
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }
        }
        /// `fmi2EnterInitializationMode`.
        unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> Status {
            unsafe { $crate::ffi::enter_initialization_mode::<M>(c) }
        }
        /// `fmi2ExitInitializationMode`.
        unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> Status {
            unsafe { $crate::ffi::exit_initialization_mode::<M>(c) }
        }
        /// `fmi2Terminate`.
        unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> Status {
            unsafe { $crate::ffi::terminate::<M>(c) }
        }
        /// `fmi2Reset`.
        unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> Status {
            unsafe { $crate::ffi::reset::<M>(c) }
        }
        /// `fmi2GetReal`.
        unsafe extern "C" fn fmi2GetReal(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut fmi2Real,
        ) -> Status {
            unsafe { $crate::ffi::get_real::<M>(c, vr, nvr, value) }
        }
        /// `fmi2GetInteger`.
        unsafe extern "C" fn fmi2GetInteger(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut fmi2Integer,
        ) -> Status {
            unsafe { $crate::ffi::get_integer::<M>(c, vr, nvr, value) }
        }
        /// `fmi2GetBoolean`.
        unsafe extern "C" fn fmi2GetBoolean(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut fmi2Boolean,
        ) -> Status {
            unsafe { $crate::ffi::get_boolean::<M>(c, vr, nvr, value) }
        }
        /// `fmi2GetString`.
        unsafe extern "C" fn fmi2GetString(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut fmi2String,
        ) -> Status {
            unsafe { $crate::ffi::get_string::<M>(c, vr, nvr, value) }
        }
        /// `fmi2SetReal`.
        unsafe extern "C" fn fmi2SetReal(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const fmi2Real,
        ) -> Status {
            unsafe { $crate::ffi::set_real::<M>(c, vr, nvr, value) }
        }
        /// `fmi2SetInteger`.
        unsafe extern "C" fn fmi2SetInteger(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const fmi2Integer,
        ) -> Status {
            unsafe { $crate::ffi::set_integer::<M>(c, vr, nvr, value) }
        }
        /// `fmi2SetBoolean`.
        unsafe extern "C" fn fmi2SetBoolean(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const fmi2Boolean,
        ) -> Status {
            unsafe { $crate::ffi::set_boolean::<M>(c, vr, nvr, value) }
        }
        /// `fmi2SetString`.
        unsafe extern "C" fn fmi2SetString(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const fmi2String,
        ) -> Status {
            unsafe { $crate::ffi::set_string::<M>(c, vr, nvr, value) }
        }
        /// `fmi2GetFMUstate`.
        unsafe extern "C" fn fmi2GetFMUstate(
            c: fmi2Component,
            state: *mut fmi2FMUstate,
        ) -> Status {
            unsafe { $crate::ffi::get_fmu_state::<M>(c, state) }
        }
        /// `fmi2SetFMUstate`.
        unsafe extern "C" fn fmi2SetFMUstate(
            c: fmi2Component,
            state: fmi2FMUstate,
        ) -> Status {
            unsafe { $crate::ffi::set_fmu_state::<M>(c, state) }
        }
        /// `fmi2FreeFMUstate`.
        unsafe extern "C" fn fmi2FreeFMUstate(
            c: fmi2Component,
            state: *mut fmi2FMUstate,
        ) -> Status {
            unsafe { $crate::ffi::free_fmu_state::<M>(c, state) }
        }
        /// `fmi2SerializedFMUstateSize`.
        unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: fmi2Component,
            state: fmi2FMUstate,
            size: *mut usize,
        ) -> Status {
            unsafe { $crate::ffi::serialized_fmu_state_size::<M>(c, state, size) }
        }
        /// `fmi2SerializeFMUstate`.
        unsafe extern "C" fn fmi2SerializeFMUstate(
            c: fmi2Component,
            state: fmi2FMUstate,
            buf: *mut fmi2Byte,
            size: usize,
        ) -> Status {
            unsafe { $crate::ffi::serialize_fmu_state::<M>(c, state, buf, size) }
        }
        /// `fmi2DeSerializeFMUstate`.
        unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: fmi2Component,
            buf: *const fmi2Byte,
            size: usize,
            state: *mut fmi2FMUstate,
        ) -> Status {
            unsafe { $crate::ffi::de_serialize_fmu_state::<M>(c, buf, size, state) }
        }
        /// `fmi2GetDirectionalDerivative`.
        unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: fmi2Component,
            v_unknown_ref: *const fmi2ValueReference,
            n_unknown: usize,
            v_known_ref: *const fmi2ValueReference,
            n_known: usize,
            dv_known: *const fmi2Real,
            dv_unknown: *mut fmi2Real,
        ) -> Status {
            unsafe {
                $crate::ffi::get_directional_derivative::<M>(
                    c,
                    v_unknown_ref,
                    n_unknown,
                    v_known_ref,
                    n_known,
                    dv_known,
                    dv_unknown,
                )
            }
        }
        /// `fmi2SetRealInputDerivatives`.
        unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            order: *const fmi2Integer,
            value: *const fmi2Real,
        ) -> Status {
            unsafe { $crate::ffi::set_real_input_derivatives::<M>(c, vr, nvr, order, value) }
        }
        /// `fmi2GetRealOutputDerivatives`.
        unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            order: *const fmi2Integer,
            value: *mut fmi2Real,
        ) -> Status {
            unsafe { $crate::ffi::get_real_output_derivatives::<M>(c, vr, nvr, order, value) }
        }
        /// `fmi2DoStep`.
        unsafe extern "C" fn fmi2DoStep(
            c: fmi2Component,
            current_communication_point: fmi2Real,
            communication_step_size: fmi2Real,
            no_set_fmu_state_prior_to_current_point: fmi2Boolean,
        ) -> Status {
            unsafe {
                $crate::ffi::do_step::<M>(
                    c,
                    current_communication_point,
                    communication_step_size,
                    no_set_fmu_state_prior_to_current_point,
                )
            }
        }
        /// `fmi2CancelStep`.
        unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> Status {
            unsafe { $crate::ffi::cancel_step::<M>(c) }
        }
        /// `fmi2GetStatus`.
        unsafe extern "C" fn fmi2GetStatus(
            c: fmi2Component,
            kind: c_int,
            value: *mut c_int,
        ) -> Status {
            unsafe { $crate::ffi::get_status::<M>(c, kind, value) }
        }
        /// `fmi2GetRealStatus`.
        unsafe extern "C" fn fmi2GetRealStatus(
            c: fmi2Component,
            kind: c_int,
            value: *mut fmi2Real,
        ) -> Status {
            unsafe { $crate::ffi::get_real_status::<M>(c, kind, value) }
        }
        /// `fmi2GetIntegerStatus`.
        unsafe extern "C" fn fmi2GetIntegerStatus(
            c: fmi2Component,
            kind: c_int,
            value: *mut fmi2Integer,
        ) -> Status {
            unsafe { $crate::ffi::get_integer_status::<M>(c, kind, value) }
        }
        /// `fmi2GetBooleanStatus`.
        unsafe extern "C" fn fmi2GetBooleanStatus(
            c: fmi2Component,
            kind: c_int,
            value: *mut fmi2Boolean,
        ) -> Status {
            unsafe { $crate::ffi::get_boolean_status::<M>(c, kind, value) }
        }
        /// `fmi2GetStringStatus`.
        unsafe extern "C" fn fmi2GetStringStatus(
            c: fmi2Component,
            kind: c_int,
            value: *mut fmi2String,
        ) -> Status {
            unsafe { $crate::ffi::get_string_status::<M>(c, kind, value) }
        }
        }
    };
}

crate::function_table!(symbol_names[]);
