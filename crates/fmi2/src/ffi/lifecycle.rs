//! `fmi2Instantiate`, `fmi2FreeInstance`, `fmi2SetDebugLogging`,
//! `fmi2SetupExperiment`, the initialization mode, `fmi2Terminate` and
//! `fmi2Reset`.

use std::ffi::c_int;

use fmi_abi::host;
use fmi_abi::instance::Interface;
use fmu_core::guard::guarded;

use super::with_instance;
use crate::instance::{mask, parse_resource_location, Fmi2, FmiState, Instance};
use crate::logger::host_logger;
use crate::types::*;
use crate::variables::{standard_log_categories, LogCategory, ScalarVariable};
use crate::xml::guid;
use crate::{CoSimulation, Experiment, InstanceContext};
use fmu_core::Logger;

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
    // SAFETY: NULL or NUL-terminated by the caller's contract.
    let resources = || match unsafe { host::string(fmu_resource_location) } {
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
    // An interface read from the resources needs them before the GUID
    // check; the build's own is checked first.
    let interface = fmi_abi::instance::interface::<M>(
        &name,
        resources,
        || (expected_guid(), info.variables),
        |own| (guid(own), own.fmi2_view().variables),
    );
    let Interface {
        expected,
        variables,
        resource_dir: early_dir,
    } = match interface {
        Ok(i) => i,
        Err(e) => {
            logger.error(&format!("fmi2Instantiate: {e}"));
            return std::ptr::null_mut();
        }
    };
    // SAFETY: NULL or NUL-terminated by the caller's contract.
    let received = unsafe { host::string(fmu_guid) };
    if let Err(e) = check_type_and_guid(fmu_type, received.as_deref(), &expected) {
        logger.error(&format!("fmi2Instantiate: {e}"));
        return std::ptr::null_mut();
    }
    let ctx = InstanceContext {
        instance_name: name,
        resource_dir: early_dir.unwrap_or_else(resources),
    };
    create::<M>(ctx, logger, expected, variables, cbs, &categories)
}

/// The instance of `M` in `ctx`, served with `variables` and the GUID
/// `expected`, or NULL with a message on `cbs`' logger.
fn create<M: CoSimulation>(
    ctx: InstanceContext,
    logger: Logger,
    expected: String,
    variables: Vec<ScalarVariable>,
    cbs: &fmi2CallbackFunctions,
    categories: &[LogCategory],
) -> fmi2Component {
    let model = M::instantiate(&ctx);
    match Instance::new(model, logger, ctx, expected, variables, ()) {
        Ok(inst) => {
            inst.logger.event("fmi2Instantiate: instance created");
            inst.into_raw()
        }
        Err(e) => {
            // The logger moved into the failed constructor; log afresh.
            let log = host_logger(
                cbs.logger,
                cbs.component_environment,
                "?",
                categories,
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
    unsafe { fmi_abi::instance::free::<Fmi2, M>(c, "fmi2FreeInstance") }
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
            inst.set_debug_logging(F, logging_on != 0, categories, n_categories)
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
            let tolerance = (tolerance_defined != 0).then_some(tolerance);
            let stop_time = (stop_time_defined != 0).then_some(stop_time);
            if !inst.begin_experiment(F, tolerance, start_time, stop_time) {
                return Status::Error;
            }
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
                inst.start_experiment(exp);
            }
            let r = inst.model.enter_initialization_mode(&inst.logger);
            inst.mode_changed(F, r, FmiState::InitializationMode)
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
            let r = inst.model.exit_initialization_mode(&inst.logger);
            inst.mode_changed(F, r, FmiState::StepComplete)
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
    unsafe { with_instance::<M>(c, F, mask::TERMINATE, |inst| inst.terminate(F)) }
}

/// `fmi2Reset`: a fresh model with every start value, time 0, state
/// Instantiated; debug-logging settings and FMU states are kept.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn reset<M: CoSimulation>(c: fmi2Component) -> Status {
    const F: &str = "fmi2Reset";
    // SAFETY: forwarded caller contract.
    unsafe { with_instance::<M>(c, F, mask::RESET, |inst| inst.reset(F)) }
}
