//! `fmi3DoStep`, the variable dependencies, and the derivative functions
//! this FMU does not provide.

use fmu_core::variables::Causality;
use fmu_core::{CoSimulation, StepOutcome};

use super::with_instance;
use crate::instance::Instance;
use crate::state::mask;
use crate::types::*;

/// The out-arguments of `fmi3DoStep`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepReport {
    /// `eventHandlingNeeded`: never, without event mode.
    pub event_handling_needed: bool,
    /// `terminateSimulation`: the model cannot go on.
    pub terminate_simulation: bool,
    /// `earlyReturn`: the step ended before its end.
    pub early_return: bool,
    /// `lastSuccessfulTime` (s).
    pub last_successful_time: f64,
}

/// One checked step of the model.
fn step<M: CoSimulation>(inst: &mut Instance<M>, t: f64, h: f64) -> (Status, StepReport) {
    const F: &str = "fmi3DoStep";
    let mut report = StepReport {
        event_handling_needed: false,
        terminate_simulation: false,
        early_return: false,
        last_successful_time: inst.time,
    };
    if !inst.step_allowed(F, t, h, "fmi3EnterInitializationMode") {
        return (Status::Error, report);
    }
    let outcome = if inst.options.early_return_allowed {
        inst.model.do_step_returning_early(t, h, &inst.logger)
    } else {
        inst.model.do_step(t, h, &inst.logger)
    };
    match outcome {
        StepOutcome::EarlyReturn { time, reason } if time > t && time < t + h => {
            inst.logger
                .event(&format!("{F}: early return at t = {time:?} s: {reason}"));
            inst.step_reached(time);
            report.early_return = true;
            report.last_successful_time = time;
            (Status::Ok, report)
        }
        StepOutcome::EarlyReturn { time, reason } => {
            inst.logger.error(&format!(
                "{F}: internal error: an early return at t = {time:?} s ({reason}) outside the step from {t:?} s over {h:?} s"
            ));
            (Status::Error, report)
        }
        StepOutcome::Complete => {
            inst.step_reached(t + h);
            report.last_successful_time = inst.time;
            (Status::Ok, report)
        }
        StepOutcome::Discard {
            last_successful_time,
            message,
        } => {
            inst.step_discarded(F, last_successful_time, &message);
            report.terminate_simulation = true;
            report.last_successful_time = last_successful_time;
            (Status::Discard, report)
        }
        StepOutcome::Error(message) => {
            inst.logger.error(&format!("{F}: {message}"));
            (Status::Error, report)
        }
    }
}

/// `fmi3DoStep` from `current_communication_point` over
/// `communication_step_size`.
///
/// - Complete: fmi3OK, `lastSuccessfulTime` the end of the step.
/// - The model could not complete the step: fmi3Discard, the instance at
///   the time it reached, `terminateSimulation` true and
///   `lastSuccessfulTime` that time (the state stays Step Mode: the values
///   there can be read, and an FMU state restored).
/// - Bad arguments (`fmi_abi::step::check_step`) or a model error:
///   fmi3Error.
///
/// - With `earlyReturnAllowed`, the model may end the step at an event
///   inside it (the tether's break, the reel reaching its minimum length):
///   fmi3OK with `earlyReturn` true and `lastSuccessfulTime` the event's
///   time, which is the communication time from then on.
///
/// `eventHandlingNeeded` is always false (no event mode). Every
/// out-argument must be non-NULL.
///
/// # Safety
/// `c` NULL or at least 8 readable bytes; the out-arguments NULL or
/// writable.
#[allow(clippy::too_many_arguments)] // the eight of fmi3DoStep
pub unsafe fn do_step<M: CoSimulation>(
    c: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> Status {
    const F: &str = "fmi3DoStep";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::DO_STEP, |inst| {
            let outs = [
                ("eventHandlingNeeded", event_handling_needed.is_null()),
                ("terminateSimulation", terminate_simulation.is_null()),
                ("earlyReturn", early_return.is_null()),
                ("lastSuccessfulTime", last_successful_time.is_null()),
            ];
            if let Some((name, _)) = outs.iter().find(|(_, null)| *null) {
                inst.logger.error(&format!("{F}: argument {name} is NULL"));
                return Status::Error;
            }
            let (status, report) = step(inst, current_communication_point, communication_step_size);
            let flag = |b: bool| if b { FMI3_TRUE } else { FMI3_FALSE };
            *event_handling_needed = flag(report.event_handling_needed);
            *terminate_simulation = flag(report.terminate_simulation);
            *early_return = flag(report.early_return);
            *last_successful_time = report.last_successful_time;
            status
        })
    }
}

/// Whether the variable at `i` is an unknown of the model structure (an
/// output or a calculated parameter), which declares no dependencies.
fn declared_unknown<M: CoSimulation>(inst: &Instance<M>, func: &str, vr: u32) -> bool {
    let found = inst.variables.iter().find(|v| v.value_reference == vr);
    match found {
        None => {
            inst.logger
                .error(&format!("{func}: unknown value reference {vr}"));
            false
        }
        Some(v)
            if matches!(
                v.causality,
                Causality::Output | Causality::CalculatedParameter
            ) =>
        {
            true
        }
        Some(v) => {
            inst.logger.error(&format!(
                "{func}: variable \"{}\" (vr {vr}, causality {}) is not an unknown of the model structure (an output or a calculated parameter), so it has no dependencies",
                v.name, v.causality
            ));
            false
        }
    }
}

/// `fmi3GetNumberOfVariableDependencies`: 0 for every output and
/// calculated parameter, as the model structure declares them
/// (`dependencies=""`: none on inputs or parameters at the same instant).
///
/// # Safety
/// `c` as in [`do_step`]; `n` NULL or writable.
pub unsafe fn get_number_of_variable_dependencies<M: CoSimulation>(
    c: fmi3Instance,
    value_reference: fmi3ValueReference,
    n: *mut usize,
) -> Status {
    const F: &str = "fmi3GetNumberOfVariableDependencies";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::DEPENDENCIES, |inst| {
            if n.is_null() {
                inst.logger
                    .error(&format!("{F}: argument nDependencies is NULL"));
                return Status::Error;
            }
            if !declared_unknown(inst, F, value_reference) {
                return Status::Error;
            }
            *n = 0;
            Status::Ok
        })
    }
}

/// `fmi3GetVariableDependencies`: every unknown has none, so only
/// `nDependencies = 0` is accepted (the arrays are not touched).
///
/// # Safety
/// `c` as in [`do_step`].
pub unsafe fn get_variable_dependencies<M: CoSimulation>(
    c: fmi3Instance,
    dependent: fmi3ValueReference,
    n_dependencies: usize,
) -> Status {
    const F: &str = "fmi3GetVariableDependencies";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::DEPENDENCIES, |inst| {
            if !declared_unknown(inst, F, dependent) {
                return Status::Error;
            }
            if n_dependencies != 0 {
                inst.logger.error(&format!(
                    "{F}: nDependencies = {n_dependencies}, but value reference {dependent} has 0 dependencies (fmi3GetNumberOfVariableDependencies)"
                ));
                return Status::Error;
            }
            Status::Ok
        })
    }
}

/// `fmi3GetDirectionalDerivative` and `fmi3GetAdjointDerivative`: not
/// provided (`providesDirectionalDerivatives` and
/// `providesAdjointDerivatives` are false).
///
/// # Safety
/// `c` as in [`do_step`].
pub unsafe fn refuse_derivatives<M: CoSimulation>(c: fmi3Instance, func: &str) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, func, mask::DERIVATIVES, |inst| {
            inst.not_supported(
                func,
                "providesDirectionalDerivatives and providesAdjointDerivatives are false",
            )
        })
    }
}

/// `fmi3GetOutputDerivatives`: not provided (`maxOutputDerivativeOrder` is
/// 0).
///
/// # Safety
/// `c` as in [`do_step`].
pub unsafe fn get_output_derivatives<M: CoSimulation>(c: fmi3Instance) -> Status {
    const F: &str = "fmi3GetOutputDerivatives";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::OUTPUT_DERIVATIVES, |inst| {
            inst.not_supported(F, "maxOutputDerivativeOrder is 0")
        })
    }
}
