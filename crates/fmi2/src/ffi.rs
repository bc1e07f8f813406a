//! The FMI 2.0 common and co-simulation functions, generic over the model.
//!
//! [`crate::export_fmi2!`] emits one `#[no_mangle] extern "C"` symbol per
//! function that forwards to the function of the same name here. Every
//! function checks the instance pointer and the state, catches panics
//! (mapped to fmi2Fatal and state Fatal) and never reads outside the arrays
//! the host passed.

use std::ffi::{c_char, c_int};

use fmi_abi::step::{check_step, StepLimits};
use fmi_abi::{fmu_states, host};

use fmu_core::guard::guarded;

use crate::instance::{mask, parse_resource_location, settable, FmiState, Instance};
use crate::logger::host_logger;
pub use crate::types::*;
use crate::variables::{standard_log_categories, BaseType};
use crate::xml::guid;
use crate::{CoSimulation, Experiment, InstanceContext, StepOutcome};

/// Run `body` on the instance behind `c` if it is valid and `func` is
/// allowed in its state; a panic becomes fmi2Fatal and state Fatal.
///
/// # Safety
/// `c` must be NULL or a pointer to at least 8 readable bytes.
unsafe fn with_instance<M: CoSimulation>(
    c: fmi2Component,
    func: &str,
    mask: u16,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    // SAFETY: forwarded caller contract.
    let Some(inst) = (unsafe { Instance::<M>::from_ptr(c) }) else {
        return Status::Error;
    };
    let result = guarded(|| {
        if !inst.allowed(func, mask) {
            return Status::Error;
        }
        body(&mut *inst)
    });
    match result {
        Ok(s) => s,
        Err(panic) => {
            inst.state = FmiState::Fatal;
            let msg = format!("{func}: internal error (panic): {panic}");
            // Logging must not unwind into the host either.
            let _ = guarded(|| inst.logger.fatal(&msg));
            Status::Fatal
        }
    }
}

/// The state-machine state of the instance behind `c` (`None` for an
/// invalid pointer). A diagnostic for Rust-side tests; not an FMI function.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn instance_state<M: CoSimulation>(c: fmi2Component) -> Option<FmiState> {
    // SAFETY: forwarded caller contract.
    unsafe { Instance::<M>::from_ptr(c) }.map(|i| i.state)
}

/// `fmi2GetTypesPlatform`: `"default"`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`. Returns NULL (with a log message where a logger
/// exists) for NULL `functions`, NULL instance name or GUID, a type other
/// than fmi2CoSimulation, a GUID mismatch, or a panic in the model.
/// An unusable resource location is logged as a warning and passed to the
/// model as `None`.
///
/// # Safety
/// Pointer arguments must be NULL or valid as the FMI 2.0 standard says.
pub unsafe fn instantiate<M: CoSimulation>(
    instance_name: fmi2String,
    fmu_type: c_int,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: forwarded caller contract.
    unsafe {
        instantiate_with_guid::<M>(
            instance_name,
            fmu_type,
            fmu_guid,
            fmu_resource_location,
            functions,
            visible,
            logging_on,
            fresh_guid::<M>,
        )
    }
}

/// The model's GUID, computed afresh: its model description rendered and
/// hashed ([`guid`]; about 7 million instructions for the tether).
pub fn fresh_guid<M: CoSimulation>() -> String {
    guid(&M::model_info())
}

/// [`instantiate`], with the expected GUID from `expected_guid`, which
/// `export_fmi2!` takes from a [`fmi_abi::token::TokenMemo`]: the GUID is a constant of the
/// build, and computing it was three quarters of an instantiation's cost.
///
/// # Safety
/// As [`instantiate`].
#[allow(clippy::too_many_arguments)] // the seven of fmi2Instantiate, and the GUID
pub unsafe fn instantiate_with_guid<M: CoSimulation>(
    instance_name: fmi2String,
    fmu_type: c_int,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
    expected_guid: fn() -> String,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-NULL; the host passes a valid struct. Copied because the
    // host may free it after this call.
    let cbs = unsafe { std::ptr::read(functions) };
    let result = guarded(|| {
        // SAFETY: forwarded caller contract.
        unsafe {
            instantiate_inner::<M>(
                instance_name,
                fmu_type,
                fmu_guid,
                fmu_resource_location,
                &cbs,
                logging_on != 0,
                expected_guid,
            )
        }
    });
    match result {
        Ok(p) => p,
        Err(panic) => {
            let _ = guarded(|| {
                // SAFETY: forwarded caller contract.
                let name = unsafe { host::string(instance_name) }.unwrap_or_else(|| "?".into());
                let log = host_logger(
                    cbs.logger,
                    cbs.component_environment,
                    &name,
                    &standard_log_categories(),
                    false,
                );
                log.fatal(&format!("fmi2Instantiate: internal error (panic): {panic}"));
            });
            std::ptr::null_mut()
        }
    }
}

/// `fmi2Instantiate`'s checks of the FMU type and the GUID.
fn check_type_and_guid(
    fmu_type: c_int,
    received: Option<&str>,
    expected: &str,
) -> Result<(), String> {
    if fmu_type != FMI2_CO_SIMULATION {
        let kind = if fmu_type == FMI2_MODEL_EXCHANGE {
            " (fmi2ModelExchange)"
        } else {
            ""
        };
        return Err(format!(
            "fmuType {fmu_type}{kind} is not supported; this FMU implements co-simulation only (fmi2CoSimulation = 1)"
        ));
    }
    match received {
        None => Err("fmuGUID is NULL".into()),
        Some(g) if g != expected => Err(format!("wrong GUID: expected {expected}, received {g}")),
        Some(_) => Ok(()),
    }
}

unsafe fn instantiate_inner<M: CoSimulation>(
    instance_name: fmi2String,
    fmu_type: c_int,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    cbs: &fmi2CallbackFunctions,
    logging_on: bool,
    expected_guid: fn() -> String,
) -> fmi2Component {
    let info = M::model_info().fmi2_view();
    let categories = info.all_log_categories();
    // SAFETY: NULL or NUL-terminated by the caller's contract.
    let name = unsafe { host::string(instance_name) };
    let logger = host_logger(
        cbs.logger,
        cbs.component_environment,
        name.as_deref().unwrap_or("?"),
        &categories,
        logging_on,
    );
    let Some(name) = name else {
        logger.error("fmi2Instantiate: instanceName is NULL");
        return std::ptr::null_mut();
    };
    let expected = expected_guid();
    // SAFETY: NULL or NUL-terminated by the caller's contract.
    let received = unsafe { host::string(fmu_guid) };
    if let Err(e) = check_type_and_guid(fmu_type, received.as_deref(), &expected) {
        logger.error(&format!("fmi2Instantiate: {e}"));
        return std::ptr::null_mut();
    }
    // SAFETY: NULL or NUL-terminated by the caller's contract.
    let resource_dir = match unsafe { host::string(fmu_resource_location) } {
        None => None,
        Some(uri) => match parse_resource_location(&uri) {
            Ok(dir) => dir,
            Err(e) => {
                logger.warning(&format!(
                    "fmi2Instantiate: {e}; continuing without resources"
                ));
                None
            }
        },
    };
    let ctx = InstanceContext {
        instance_name: name,
        resource_dir,
    };
    let model = M::instantiate(&ctx);
    match Instance::new(model, logger, ctx, expected, info.variables) {
        Ok(inst) => {
            inst.logger.event("fmi2Instantiate: instance created");
            Box::into_raw(Box::new(inst)) as fmi2Component
        }
        Err(e) => {
            // The logger moved into the failed constructor; log afresh.
            let log = host_logger(
                cbs.logger,
                cbs.component_environment,
                "?",
                &categories,
                false,
            );
            log.error(&format!("fmi2Instantiate: {e}"));
            std::ptr::null_mut()
        }
    }
}

/// `fmi2FreeInstance`: frees the instance and every FMU state it still owns.
/// Accepted in every state; an invalid pointer is ignored.
///
/// # Safety
/// `c` must be NULL or a pointer to at least 8 readable bytes.
pub unsafe fn free_instance<M: CoSimulation>(c: fmi2Component) {
    // SAFETY: forwarded caller contract.
    let Some(inst) = (unsafe { Instance::<M>::from_ptr(c) }) else {
        return;
    };
    let _ = guarded(|| {
        inst.logger.event("fmi2FreeInstance");
        inst.fmu_states.free_all();
        inst.invalidate();
        // SAFETY: `c` was created by Box::into_raw in `instantiate`.
        drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
    });
}

/// `fmi2SetDebugLogging`; an unknown or NULL category is fmi2Error.
///
/// # Safety
/// `c` as in [`free_instance`]; `categories` NULL or `n_categories` strings.
pub unsafe fn set_debug_logging<M: CoSimulation>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> Status {
    const F: &str = "fmi2SetDebugLogging";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::SET_DEBUG_LOGGING, |inst| {
            let Some(ptrs) = host::slice(&inst.logger, F, "categories", categories, n_categories)
            else {
                return Status::Error;
            };
            let mut names = Vec::with_capacity(ptrs.len());
            for (i, &p) in ptrs.iter().enumerate() {
                match host::string(p) {
                    Some(s) => names.push(s),
                    None => {
                        inst.logger.error(&format!("{F}: categories[{i}] is NULL"));
                        return Status::Error;
                    }
                }
            }
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            match inst.logger.set_debug_logging(F, logging_on != 0, &refs) {
                Ok(()) => Status::Ok,
                Err(e) => {
                    inst.logger.error(&e);
                    Status::Error
                }
            }
        })
    }
}

/// `fmi2SetupExperiment`: stores the experiment, passes it to the model and
/// sets the current time to `start_time`.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn setup_experiment<M: CoSimulation>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> Status {
    const F: &str = "fmi2SetupExperiment";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::SETUP_EXPERIMENT, |inst| {
            let exp = Experiment {
                tolerance: (tolerance_defined != 0).then_some(tolerance),
                start_time,
                stop_time: (stop_time_defined != 0).then_some(stop_time),
            };
            if !start_time.is_finite() {
                inst.logger
                    .error(&format!("{F}: startTime = {start_time} is not finite"));
                return Status::Error;
            }
            if let Some(t) = exp.tolerance {
                if !(t.is_finite() && t > 0.0) {
                    inst.logger
                        .error(&format!("{F}: tolerance = {t} must be finite and > 0"));
                    return Status::Error;
                }
            }
            if let Some(t) = exp.stop_time {
                if t.is_nan() || t < start_time {
                    inst.logger.error(&format!(
                        "{F}: stopTime = {t} must not be less than startTime = {start_time}"
                    ));
                    return Status::Error;
                }
            }
            if inst.logger.debug_enabled(crate::variables::LOG_EVENTS) {
                inst.logger.event(&format!("{F}: {exp:?}"));
            }
            inst.experiment = Some(exp);
            inst.time = start_time;
            inst.last_successful_time = start_time;
            inst.model.setup_experiment(exp);
            Status::Ok
        })
    }
}

/// `fmi2EnterInitializationMode`. If the host skipped
/// `fmi2SetupExperiment`, the model gets start time 0 without tolerance or
/// stop time.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn enter_initialization_mode<M: CoSimulation>(c: fmi2Component) -> Status {
    const F: &str = "fmi2EnterInitializationMode";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::ENTER_INITIALIZATION_MODE, |inst| {
            if inst.experiment.is_none() {
                let exp = Experiment {
                    tolerance: None,
                    start_time: 0.0,
                    stop_time: None,
                };
                inst.experiment = Some(exp);
                inst.time = 0.0;
                inst.last_successful_time = 0.0;
                inst.model.setup_experiment(exp);
            }
            match inst.model.enter_initialization_mode(&inst.logger) {
                Ok(()) => {
                    inst.state = FmiState::InitializationMode;
                    inst.logger.event(&format!("{F}: state InitializationMode"));
                    Status::Ok
                }
                Err(e) => {
                    inst.logger.error(&format!("{F}: {e}"));
                    inst.state = FmiState::Error;
                    Status::Error
                }
            }
        })
    }
}

/// `fmi2ExitInitializationMode`; a model error gives fmi2Error and state Error.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn exit_initialization_mode<M: CoSimulation>(c: fmi2Component) -> Status {
    const F: &str = "fmi2ExitInitializationMode";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::EXIT_INITIALIZATION_MODE, |inst| {
            match inst.model.exit_initialization_mode(&inst.logger) {
                Ok(()) => {
                    inst.state = FmiState::StepComplete;
                    inst.logger.event(&format!("{F}: state StepComplete"));
                    Status::Ok
                }
                Err(e) => {
                    inst.logger.error(&format!("{F}: {e}"));
                    inst.state = FmiState::Error;
                    Status::Error
                }
            }
        })
    }
}

/// `fmi2Terminate`: calls the model's `terminate`, state Terminated.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn terminate<M: CoSimulation>(c: fmi2Component) -> Status {
    const F: &str = "fmi2Terminate";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::TERMINATE, |inst| {
            inst.model.terminate();
            inst.state = FmiState::Terminated;
            inst.logger.event(&format!("{F}: state Terminated"));
            Status::Ok
        })
    }
}

/// `fmi2Reset`: a fresh model with every start value, time 0, state
/// Instantiated; debug-logging settings and FMU states are kept.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn reset<M: CoSimulation>(c: fmi2Component) -> Status {
    const F: &str = "fmi2Reset";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::RESET, |inst| {
            inst.model = M::instantiate(&inst.ctx);
            inst.state = FmiState::Instantiated;
            inst.time = 0.0;
            inst.last_successful_time = 0.0;
            inst.terminated = false;
            inst.experiment = None;
            inst.strings.clear();
            inst.logger.event(&format!("{F}: state Instantiated"));
            Status::Ok
        })
    }
}

/// Shared body of the getters.
///
/// # Safety
/// `vr` and `value` NULL or arrays of `nvr` elements.
unsafe fn get_values<M: CoSimulation, T>(
    c: fmi2Component,
    func: &str,
    base: BaseType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    mut get: impl FnMut(&mut Instance<M>, u32, &mut T) -> Result<(), String>,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, func, mask::GET, |inst| {
            if nvr == 0 {
                return Status::Ok;
            }
            let Some(vrs) = host::slice(&inst.logger, func, "vr[]", vr, nvr) else {
                return Status::Error;
            };
            let Some(out) = host::slice_mut(&inst.logger, func, "value[]", value, nvr) else {
                return Status::Error;
            };
            for (&r, slot) in vrs.iter().zip(out.iter_mut()) {
                if inst.lookup_logged(func, r, base).is_none() {
                    return Status::Error;
                }
                if let Err(e) = get(inst, r, slot) {
                    inst.logger.error(&format!("{func}: {e}"));
                    return Status::Error;
                }
            }
            Status::Ok
        })
    }
}

/// Shared body of the setters: every value reference is checked (known,
/// of the call's type, settable in the current state) before any value is
/// passed to the model.
///
/// # Safety
/// `vr` and `value` NULL or arrays of `nvr` elements.
unsafe fn set_values<M: CoSimulation, T: Copy>(
    c: fmi2Component,
    func: &str,
    base: BaseType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    mut set: impl FnMut(&mut Instance<M>, u32, T) -> Result<(), String>,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, func, mask::SET, |inst| {
            if nvr == 0 {
                return Status::Ok;
            }
            let Some(vrs) = host::slice(&inst.logger, func, "vr[]", vr, nvr) else {
                return Status::Error;
            };
            let Some(vals) = host::slice(&inst.logger, func, "value[]", value, nvr) else {
                return Status::Error;
            };
            for &r in vrs {
                let Some(i) = inst.lookup_logged(func, r, base) else {
                    return Status::Error;
                };
                let v = &inst.variables[i];
                if !settable(v, inst.state) {
                    inst.logger.error(&format!(
                        "{func}: variable \"{}\" (vr {r}, causality {}, variability {}) cannot be set in state {}",
                        v.name,
                        v.causality,
                        v.variability,
                        inst.state.name()
                    ));
                    return Status::Error;
                }
            }
            for (&r, &x) in vrs.iter().zip(vals) {
                if let Err(e) = set(inst, r, x) {
                    inst.logger.error(&format!("{func}: {e}"));
                    return Status::Error;
                }
            }
            Status::Ok
        })
    }
}

/// `fmi2GetReal`.
///
/// # Safety
/// `c` as in [`free_instance`]; `vr`, `value` NULL or arrays of `nvr`.
pub unsafe fn get_real<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, _>(
            c,
            "fmi2GetReal",
            BaseType::Real,
            vr,
            nvr,
            value,
            |i, r, out| {
                *out = i.model.get_real(r)?;
                Ok(())
            },
        )
    }
}

/// `fmi2GetInteger` (Integer and Enumeration variables).
///
/// # Safety
/// As [`get_real`].
pub unsafe fn get_integer<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, _>(
            c,
            "fmi2GetInteger",
            BaseType::Integer,
            vr,
            nvr,
            value,
            |i, r, out| {
                *out = i.model.get_integer(r)?;
                Ok(())
            },
        )
    }
}

/// `fmi2GetBoolean`: writes 1 or 0.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn get_boolean<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, _>(
            c,
            "fmi2GetBoolean",
            BaseType::Boolean,
            vr,
            nvr,
            value,
            |i, r, out| {
                *out = if i.model.get_boolean(r)? {
                    FMI2_TRUE
                } else {
                    FMI2_FALSE
                };
                Ok(())
            },
        )
    }
}

/// `fmi2GetString`: the returned pointers stay valid until the next
/// `fmi2GetString`, `fmi2Reset` or `fmi2FreeInstance` of this instance.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn get_string<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> Status {
    // SAFETY: `c` as the caller's contract says; only read if valid.
    if let Some(inst) = unsafe { Instance::<M>::from_ptr(c) } {
        if inst.state.bit() & mask::GET != 0 && nvr > 0 {
            inst.strings.clear();
        }
    }
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, _>(
            c,
            "fmi2GetString",
            BaseType::String,
            vr,
            nvr,
            value,
            |i, r, out| {
                let s = i.model.get_string(r)?;
                *out = i.strings.keep(&s);
                Ok(())
            },
        )
    }
}

/// `fmi2SetReal`.
///
/// # Safety
/// `c` as in [`free_instance`]; `vr`, `value` NULL or arrays of `nvr`.
pub unsafe fn set_real<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, _>(
            c,
            "fmi2SetReal",
            BaseType::Real,
            vr,
            nvr,
            value,
            |i, r, x| i.model.set_real(r, x),
        )
    }
}

/// `fmi2SetInteger` (Integer and Enumeration variables).
///
/// # Safety
/// As [`set_real`].
pub unsafe fn set_integer<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, _>(
            c,
            "fmi2SetInteger",
            BaseType::Integer,
            vr,
            nvr,
            value,
            |i, r, x| i.model.set_integer(r, x),
        )
    }
}

/// `fmi2SetBoolean`: any nonzero value is true.
///
/// # Safety
/// As [`set_real`].
pub unsafe fn set_boolean<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, _>(
            c,
            "fmi2SetBoolean",
            BaseType::Boolean,
            vr,
            nvr,
            value,
            |i, r, x| i.model.set_boolean(r, x != 0),
        )
    }
}

/// `fmi2SetString`; a NULL string is an error.
///
/// # Safety
/// As [`set_real`]; each string NULL or NUL-terminated.
pub unsafe fn set_string<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, _>(
            c,
            "fmi2SetString",
            BaseType::String,
            vr,
            nvr,
            value,
            |i, r, p| {
                // SAFETY: NULL or NUL-terminated by the caller's contract.
                match host::string(p) {
                    Some(s) => i.model.set_string(r, &s),
                    None => Err(format!("value for value reference {r} is NULL")),
                }
            },
        )
    }
}

/// The status of an FMU-state call.
fn status(r: Result<(), fmu_states::Logged>) -> Status {
    match r {
        Ok(()) => Status::Ok,
        Err(fmu_states::Logged) => Status::Error,
    }
}

/// `fmi2GetFMUstate`: a new state, or the host's `*state` overwritten when
/// it is a state of this instance.
///
/// # Safety
/// `c` as in [`free_instance`]; `state` NULL or writable.
pub unsafe fn get_fmu_state<M: CoSimulation>(c: fmi2Component, state: *mut fmi2FMUstate) -> Status {
    const F: &str = "fmi2GetFMUstate";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::FMU_STATE, |inst| {
            status(fmu_states::get(inst, F, state))
        })
    }
}

/// `fmi2SetFMUstate`: validates the state fully (magic, version, GUID,
/// checksum, model data) before anything changes; on error the instance is
/// unchanged.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn set_fmu_state<M: CoSimulation>(c: fmi2Component, state: fmi2FMUstate) -> Status {
    const F: &str = "fmi2SetFMUstate";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::FMU_STATE, |inst| {
            let r = fmu_states::set(inst, F, state);
            if r.is_ok() {
                inst.logger
                    .event(&format!("{F}: restored, state {}", inst.state.name()));
            }
            status(r)
        })
    }
}

/// `fmi2FreeFMUstate`: NULL `state` or `*state` is a no-op; sets
/// `*state = NULL`.
///
/// # Safety
/// `c` as in [`free_instance`]; `state` NULL or writable.
pub unsafe fn free_fmu_state<M: CoSimulation>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> Status {
    const F: &str = "fmi2FreeFMUstate";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::FMU_STATE, |inst| {
            status(fmu_states::free(inst, F, state))
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` as in [`free_instance`]; `size` NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: CoSimulation>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::FMU_STATE, |inst| {
            status(fmu_states::size(inst, F, state, size))
        })
    }
}

/// `fmi2SerializeFMUstate`: a buffer smaller than the serialized size is an
/// error.
///
/// # Safety
/// `c` as in [`free_instance`]; `buf` NULL or `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: CoSimulation>(
    c: fmi2Component,
    state: fmi2FMUstate,
    buf: *mut fmi2Byte,
    size: usize,
) -> Status {
    const F: &str = "fmi2SerializeFMUstate";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::FMU_STATE, |inst| {
            status(fmu_states::serialize(inst, F, state, buf as *mut u8, size))
        })
    }
}

/// `fmi2DeSerializeFMUstate`: validates the bytes fully (framing, GUID,
/// checksum, and the model's `load_state` on a scratch model) before
/// creating or overwriting `*state`. Reads exactly `size` bytes.
///
/// # Safety
/// `c` as in [`free_instance`]; `buf` NULL or `size` readable bytes;
/// `state` NULL or writable.
pub unsafe fn de_serialize_fmu_state<M: CoSimulation>(
    c: fmi2Component,
    buf: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::FMU_STATE, |inst| {
            status(fmu_states::deserialize(
                inst,
                F,
                buf as *const u8,
                size,
                state,
            ))
        })
    }
}

fn not_supported<M: CoSimulation>(inst: &Instance<M>, func: &str, why: &str) -> Status {
    inst.logger
        .error(&format!("{func} is not supported: {why}"));
    Status::Error
}

/// `fmi2GetDirectionalDerivative`: not supported (fmi2Error).
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn get_directional_derivative<M: CoSimulation>(
    c: fmi2Component,
    _v_unknown_ref: *const fmi2ValueReference,
    _n_unknown: usize,
    _v_known_ref: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::GET_DIRECTIONAL_DERIVATIVE, |inst| {
            not_supported(inst, F, "providesDirectionalDerivative is false")
        })
    }
}

/// `fmi2SetRealInputDerivatives`: not supported (fmi2Error).
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn set_real_input_derivatives<M: CoSimulation>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::SET_REAL_INPUT_DERIVATIVES, |inst| {
            not_supported(inst, F, "canInterpolateInputs is false")
        })
    }
}

/// `fmi2GetRealOutputDerivatives`: not supported (fmi2Error).
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn get_real_output_derivatives<M: CoSimulation>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> Status {
    const F: &str = "fmi2GetRealOutputDerivatives";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::GET_REAL_OUTPUT_DERIVATIVES, |inst| {
            not_supported(inst, F, "maxOutputDerivativeOrder is 0")
        })
    }
}

/// `fmi2DoStep`. Rejects (fmi2Error, state unchanged) a step that is not
/// finite and positive, longer than [`CoSimulation::MAX_COMMUNICATION_STEP`] or
/// too short to change the time (`t + h == t`, a silent no-op otherwise), a
/// `current_communication_point` that is not the current time within
/// `1e-9 * max(1, |t|)`, and a step that would end after the stop time of
/// `fmi2SetupExperiment` (stopTimeDefined; FMI 2.0 section 2.1.6: "if the
/// environment tries to compute past stopTime the FMU has to return
/// fmi2Error"), beyond `1e-8 * max(1, |stopTime|)` so that an importer's
/// rounding of the last step (fmpy's isclose, 1e-9) passes. Complete: fmi2OK; Discard:
/// fmi2Discard, state StepFailed, Terminated true and LastSuccessfulTime
/// set; Error: fmi2Error, state Error.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn do_step<M: CoSimulation>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> Status {
    const F: &str = "fmi2DoStep";
    let t = current_communication_point;
    let h = communication_step_size;
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::DO_STEP, |inst| {
            let limits = StepLimits {
                now: inst.time,
                max_step: M::MAX_COMMUNICATION_STEP,
                stop_time: inst.experiment.and_then(|e| e.stop_time),
                stop_set_by: "fmi2SetupExperiment",
            };
            if let Err(e) = check_step(limits, t, h) {
                inst.logger.error(&format!("{F}: {e}"));
                return Status::Error;
            }
            if inst.logger.debug_enabled(crate::variables::LOG_EVENTS) {
                inst.logger.event(&format!("{F}: t = {t:?}, h = {h:?}"));
            }
            match inst.model.do_step(t, h, &inst.logger) {
                StepOutcome::Complete => {
                    inst.time = t + h;
                    inst.last_successful_time = inst.time;
                    Status::Ok
                }
                StepOutcome::Discard {
                    last_successful_time,
                    message,
                } => {
                    inst.logger.discard(&format!(
                        "{F}: step discarded at t = {last_successful_time:?}: {message}"
                    ));
                    inst.terminated = true;
                    inst.last_successful_time = last_successful_time;
                    inst.time = last_successful_time;
                    inst.state = FmiState::StepFailed;
                    Status::Discard
                }
                StepOutcome::Error(message) => {
                    inst.logger.error(&format!("{F}: {message}"));
                    inst.state = FmiState::Error;
                    Status::Error
                }
                // FMI 2.0 has no early return, and never asks for one.
                StepOutcome::EarlyReturn { time, reason } => {
                    inst.logger.error(&format!(
                        "{F}: internal error: the model ended the step at t = {time:?} s ({reason}) without an early return asked for"
                    ));
                    inst.state = FmiState::Error;
                    Status::Error
                }
            }
        })
    }
}

/// `fmi2CancelStep`: steps are never asynchronous, so there is nothing to
/// cancel (fmi2Error).
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn cancel_step<M: CoSimulation>(c: fmi2Component) -> Status {
    const F: &str = "fmi2CancelStep";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::ALL_BUT_FATAL, |inst| {
            not_supported(inst, F, "fmi2DoStep never runs asynchronously")
        })
    }
}

fn unavailable<M: CoSimulation>(inst: &Instance<M>, func: &str, kind: c_int) -> Status {
    inst.logger.discard(&format!(
        "{func}: status kind {kind} is not available from this FMU"
    ));
    Status::Discard
}

/// `fmi2GetStatus`: fmi2DoStepStatus answers fmi2OK (steps are never
/// asynchronous); other kinds fmi2Discard.
///
/// # Safety
/// `c` as in [`free_instance`]; `value` NULL or writable.
pub unsafe fn get_status<M: CoSimulation>(
    c: fmi2Component,
    kind: c_int,
    value: *mut c_int,
) -> Status {
    const F: &str = "fmi2GetStatus";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::GET_STATUS, |inst| {
            if value.is_null() {
                inst.logger.error(&format!("{F}: argument value is NULL"));
                return Status::Error;
            }
            if kind == FMI2_DO_STEP_STATUS {
                *value = Status::Ok as c_int;
                Status::Ok
            } else {
                unavailable(inst, F, kind)
            }
        })
    }
}

/// `fmi2GetRealStatus`: fmi2LastSuccessfulTime; other kinds fmi2Discard.
///
/// # Safety
/// As [`get_status`].
pub unsafe fn get_real_status<M: CoSimulation>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Real,
) -> Status {
    const F: &str = "fmi2GetRealStatus";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::GET_STATUS, |inst| {
            if value.is_null() {
                inst.logger.error(&format!("{F}: argument value is NULL"));
                return Status::Error;
            }
            if kind == FMI2_LAST_SUCCESSFUL_TIME {
                *value = inst.last_successful_time;
                Status::Ok
            } else {
                unavailable(inst, F, kind)
            }
        })
    }
}

/// `fmi2GetIntegerStatus`: no Integer status kind exists (fmi2Discard).
///
/// # Safety
/// As [`get_status`].
pub unsafe fn get_integer_status<M: CoSimulation>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Integer,
) -> Status {
    const F: &str = "fmi2GetIntegerStatus";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::GET_STATUS, |inst| {
            if value.is_null() {
                inst.logger.error(&format!("{F}: argument value is NULL"));
                return Status::Error;
            }
            unavailable(inst, F, kind)
        })
    }
}

/// `fmi2GetBooleanStatus`: fmi2Terminated; other kinds fmi2Discard.
///
/// # Safety
/// As [`get_status`].
pub unsafe fn get_boolean_status<M: CoSimulation>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Boolean,
) -> Status {
    const F: &str = "fmi2GetBooleanStatus";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::GET_STATUS, |inst| {
            if value.is_null() {
                inst.logger.error(&format!("{F}: argument value is NULL"));
                return Status::Error;
            }
            if kind == FMI2_TERMINATED {
                *value = if inst.terminated {
                    FMI2_TRUE
                } else {
                    FMI2_FALSE
                };
                Status::Ok
            } else {
                unavailable(inst, F, kind)
            }
        })
    }
}

/// `fmi2GetStringStatus`: fmi2PendingStatus is unavailable since steps are
/// never asynchronous (fmi2Discard).
///
/// # Safety
/// As [`get_status`].
pub unsafe fn get_string_status<M: CoSimulation>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2String,
) -> Status {
    const F: &str = "fmi2GetStringStatus";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::GET_STATUS, |inst| {
            if value.is_null() {
                inst.logger.error(&format!("{F}: argument value is NULL"));
                return Status::Error;
            }
            unavailable(inst, F, kind)
        })
    }
}
