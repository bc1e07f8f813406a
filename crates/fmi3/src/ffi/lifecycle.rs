//! Instantiation, initialization, termination, reset and debug logging,
//! and the modes this FMU does not have (configuration without structural
//! parameters, event mode).

use fmi_abi::host;
use fmi_abi::instance::Interface;
use fmu_core::guard::guarded;
use fmu_core::variables::{standard_log_categories, Causality};
use fmu_core::{CoSimulation, InstanceContext};

use super::with_instance;
use crate::instance::{parse_resource_path, with_time, Fmi3, Instance, Options};
use crate::logger::host_logger;
use crate::state::{mask, State};
use crate::types::*;

/// Why the event-mode functions are refused.
const NO_EVENT_MODE: &str =
    "the FMU has no event mode (hasEventMode = false), so eventModeUsed is false and the instance never enters Event Mode";

/// The instantiation token, computed afresh: the FMI 3.0 model description
/// rendered and hashed (`export_fmi3!` keeps it in a memo).
pub fn fresh_token<M: CoSimulation>() -> String {
    crate::xml::instantiation_token(&M::model_info())
}

/// What `fmi3InstantiateCoSimulation` passes besides the callbacks.
#[derive(Clone, Copy, Debug)]
pub struct CoSimulationRequest {
    /// `instanceName`.
    pub instance_name: fmi3String,
    /// `instantiationToken`.
    pub instantiation_token: fmi3String,
    /// `resourcePath`.
    pub resource_path: fmi3String,
    /// `loggingOn`.
    pub logging_on: fmi3Boolean,
    /// `eventModeUsed`.
    pub event_mode_used: fmi3Boolean,
    /// `earlyReturnAllowed`.
    pub early_return_allowed: fmi3Boolean,
    /// `nRequiredIntermediateVariables`.
    pub n_required_intermediate_variables: usize,
    /// `instanceEnvironment`.
    pub instance_environment: fmi3InstanceEnvironment,
    /// `logMessage`.
    pub log_message: fmi3LogMessageCallback,
}

/// `fmi3InstantiateCoSimulation`, with the expected token from
/// `expected_token`. Returns NULL, with a log message, for a NULL or blank
/// instance name, a NULL or wrong token, `eventModeUsed` (this FMU has no
/// event mode), required intermediate variables (it has none), or a panic
/// in the model. An unusable resource path is logged as a warning and
/// passed to the model as `None`.
///
/// # Safety
/// The request's pointers must be NULL or valid as the FMI 3.0 standard
/// says.
pub unsafe fn instantiate_co_simulation<M: CoSimulation>(
    request: CoSimulationRequest,
    expected_token: fn() -> String,
) -> fmi3Instance {
    let result = guarded(|| {
        // SAFETY: forwarded caller contract.
        unsafe { instantiate_inner::<M>(&request, expected_token) }
    });
    result.unwrap_or_else(|panic| {
        let _ = guarded(|| {
            let log = host_logger(
                request.log_message,
                request.instance_environment,
                &standard_log_categories(),
                false,
            );
            log.fatal(&format!(
                "fmi3InstantiateCoSimulation: internal error (panic): {panic}"
            ));
        });
        std::ptr::null_mut()
    })
}

/// The checks of `fmi3InstantiateCoSimulation` that need no model.
fn check_request(
    name: Option<&str>,
    received_token: Option<&str>,
    expected_token: &str,
    request: &CoSimulationRequest,
) -> Result<(), String> {
    if name.is_none_or(|n| n.trim().is_empty()) {
        return Err("instanceName is NULL or blank; FMI 3.0 requires a non-empty name".into());
    }
    match received_token {
        None => return Err("instantiationToken is NULL".into()),
        Some(t) if t != expected_token => {
            return Err(format!(
                "wrong instantiationToken: expected {expected_token}, received {t}"
            ))
        }
        Some(_) => {}
    }
    if boolean(request.event_mode_used) {
        return Err(format!("eventModeUsed is true, but {NO_EVENT_MODE}"));
    }
    if request.n_required_intermediate_variables > 0 {
        return Err(format!(
            "{} required intermediate variables were asked for, but this FMU provides no intermediate updates (providesIntermediateUpdate = false)",
            request.n_required_intermediate_variables
        ));
    }
    Ok(())
}

unsafe fn instantiate_inner<M: CoSimulation>(
    request: &CoSimulationRequest,
    expected_token: fn() -> String,
) -> fmi3Instance {
    const F: &str = "fmi3InstantiateCoSimulation";
    let info = M::model_info().fmi3_view();
    let logger = host_logger(
        request.log_message,
        request.instance_environment,
        &info.all_log_categories(),
        boolean(request.logging_on),
    );
    // SAFETY: NULL or NUL-terminated by the caller's contract.
    let name = unsafe { host::string(request.instance_name) };
    // SAFETY: as above.
    let received = unsafe { host::string(request.instantiation_token) };
    // SAFETY: NULL or NUL-terminated by the caller's contract.
    let resources = || match unsafe { host::string(request.resource_path) } {
        None => None,
        Some(path) => parse_resource_path(&path).unwrap_or_else(|e| {
            logger.warning(&format!("{F}: {e}; continuing without resources"));
            None
        }),
    };
    // An interface read from the resources needs them before the token
    // check; the build's own is checked first.
    let interface = fmi_abi::instance::interface::<M>(
        name.as_deref().unwrap_or_default(),
        resources,
        || (expected_token(), info.variables),
        |own| {
            (
                crate::xml::instantiation_token(own),
                own.fmi3_view().variables,
            )
        },
    );
    let Interface {
        expected,
        variables,
        resource_dir: early_dir,
    } = match interface {
        Ok(i) => i,
        Err(e) => {
            logger.error(&format!("{F}: {e}"));
            return std::ptr::null_mut();
        }
    };
    if let Err(e) = check_request(name.as_deref(), received.as_deref(), &expected, request) {
        logger.error(&format!("{F}: {e}"));
        return std::ptr::null_mut();
    }
    let resource_dir = early_dir.unwrap_or_else(resources);
    let ctx = InstanceContext {
        instance_name: name.unwrap_or_default(),
        resource_dir,
    };
    let options = Options {
        early_return_allowed: boolean(request.early_return_allowed),
    };
    let model = M::instantiate(&ctx);
    // The logger moves into the instance; a second one reports a failure.
    let failure_log = host_logger(
        request.log_message,
        request.instance_environment,
        &standard_log_categories(),
        false,
    );
    match Instance::new(model, logger, ctx, expected, with_time(variables), options) {
        Ok(inst) => {
            inst.logger.event(&format!("{F}: instance created"));
            inst.into_raw()
        }
        Err(e) => {
            failure_log.error(&format!("{F}: {e}"));
            std::ptr::null_mut()
        }
    }
}

/// `fmi3InstantiateModelExchange` and `fmi3InstantiateScheduledExecution`:
/// this FMU implements co-simulation only, so NULL, with a log message.
///
/// # Safety
/// `log_message` NULL or the host's callback.
pub unsafe fn instantiate_other<M: CoSimulation>(
    func: &str,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = guarded(|| {
        let log = host_logger(
            log_message,
            instance_environment,
            &standard_log_categories(),
            false,
        );
        log.error(&format!(
            "{func}: this FMU implements co-simulation only (fmi3InstantiateCoSimulation)"
        ));
    });
    std::ptr::null_mut()
}

/// `fmi3FreeInstance`: frees the instance and every FMU state it still
/// owns, in any state. NULL and invalid pointers are ignored.
///
/// # Safety
/// `c` must be NULL or a pointer to at least 8 readable bytes.
pub unsafe fn free_instance<M: CoSimulation>(c: fmi3Instance) {
    // SAFETY: forwarded caller contract.
    unsafe { fmi_abi::instance::free::<Fmi3, M>(c, "fmi3FreeInstance") }
}

/// `fmi3SetDebugLogging`; an unknown or NULL category is fmi3Error.
///
/// # Safety
/// `c` as in [`free_instance`]; `categories` NULL or `n_categories` strings.
pub unsafe fn set_debug_logging<M: CoSimulation>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> Status {
    const F: &str = "fmi3SetDebugLogging";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::SETABLE, |inst| {
            inst.set_debug_logging(F, boolean(logging_on), categories, n_categories)
        })
    }
}

/// `fmi3EnterInitializationMode`: takes the experiment (tolerance, start
/// and stop time; FMI 2.0's `fmi2SetupExperiment`), sets the communication
/// time to the start time, state Initialization Mode.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn enter_initialization_mode<M: CoSimulation>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> Status {
    const F: &str = "fmi3EnterInitializationMode";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::ENTER_INITIALIZATION_MODE, |inst| {
            let tolerance = boolean(tolerance_defined).then_some(tolerance);
            let stop_time = boolean(stop_time_defined).then_some(stop_time);
            if !inst.begin_experiment(F, tolerance, start_time, stop_time) {
                return Status::Error;
            }
            let r = inst.model.enter_initialization_mode(&inst.logger);
            inst.mode_changed(F, r, State::InitializationMode)
        })
    }
}

/// `fmi3ExitInitializationMode`: validates the parameters and builds the
/// initial state; state Step Mode. A model error is fmi3Error (state
/// Terminated).
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn exit_initialization_mode<M: CoSimulation>(c: fmi3Instance) -> Status {
    const F: &str = "fmi3ExitInitializationMode";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::EXIT_INITIALIZATION_MODE, |inst| {
            let r = inst.model.exit_initialization_mode(&inst.logger);
            inst.mode_changed(F, r, State::StepMode)
        })
    }
}

/// `fmi3EnterConfigurationMode` from Instantiated: state Configuration
/// Mode, where the structural parameters (the array sizes) can be set.
/// Refused for a model without structural parameters.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn enter_configuration_mode<M: CoSimulation>(c: fmi3Instance) -> Status {
    const F: &str = "fmi3EnterConfigurationMode";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::ENTER_CONFIGURATION_MODE, |inst| {
            let structural = inst
                .variables
                .iter()
                .any(|v| v.causality == Causality::StructuralParameter);
            if !structural {
                return inst.not_supported(F, "the FMU has no structural parameters");
            }
            inst.state = State::ConfigurationMode;
            inst.logger.event(&format!("{F}: state Configuration Mode"));
            Status::Ok
        })
    }
}

/// `fmi3ExitConfigurationMode`: back to Instantiated, with the arrays
/// sized by the structural parameters set.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn exit_configuration_mode<M: CoSimulation>(c: fmi3Instance) -> Status {
    const F: &str = "fmi3ExitConfigurationMode";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::EXIT_CONFIGURATION_MODE, |inst| {
            inst.state = State::Instantiated;
            Status::Ok
        })
    }
}

/// `fmi3Terminate`: calls the model's `terminate`; state Terminated.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn terminate<M: CoSimulation>(c: fmi3Instance) -> Status {
    const F: &str = "fmi3Terminate";
    // SAFETY: forwarded caller contract.
    unsafe { with_instance::<M>(c, F, mask::TERMINATE, |inst| inst.terminate(F)) }
}

/// `fmi3Reset`: a fresh model with every start value, time 0, state
/// Instantiated; debug-logging settings and FMU states are kept.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn reset<M: CoSimulation>(c: fmi3Instance) -> Status {
    const F: &str = "fmi3Reset";
    // SAFETY: forwarded caller contract.
    unsafe { with_instance::<M>(c, F, mask::SETABLE, |inst| inst.reset(F)) }
}

/// `fmi3EnterEventMode`, `fmi3EnterStepMode`, `fmi3UpdateDiscreteStates`
/// and `fmi3EvaluateDiscreteStates`: this FMU has no event mode
/// (`hasEventMode = false`), so the importer may not call them; refused
/// with the reason (fmi3Error).
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn refuse_event_mode<M: CoSimulation>(c: fmi3Instance, func: &str) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { super::refuse::<M>(c, func, NO_EVENT_MODE) }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn request() -> CoSimulationRequest {
        CoSimulationRequest {
            instance_name: std::ptr::null(),
            instantiation_token: std::ptr::null(),
            resource_path: std::ptr::null(),
            logging_on: 0,
            event_mode_used: 0,
            early_return_allowed: 0,
            n_required_intermediate_variables: 0,
            instance_environment: std::ptr::null_mut(),
            log_message: None,
        }
    }

    #[test]
    fn instantiation_checks() {
        let r = request();
        assert!(check_request(Some("a"), Some("{t}"), "{t}", &r).is_ok());
        assert!(check_request(None, Some("{t}"), "{t}", &r).is_err());
        assert!(check_request(Some("  "), Some("{t}"), "{t}", &r).is_err());
        assert!(check_request(Some("a"), None, "{t}", &r).is_err());
        let e = check_request(Some("a"), Some("{u}"), "{t}", &r).unwrap_err();
        assert!(e.contains("expected {t}, received {u}"), "{e}");
        let events = CoSimulationRequest {
            event_mode_used: 1,
            ..r
        };
        assert!(check_request(Some("a"), Some("{t}"), "{t}", &events)
            .unwrap_err()
            .contains("eventModeUsed"));
        let intermediate = CoSimulationRequest {
            n_required_intermediate_variables: 2,
            ..r
        };
        assert!(check_request(Some("a"), Some("{t}"), "{t}", &intermediate).is_err());
    }
}
