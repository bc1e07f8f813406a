//! `fmi2DoStep` and the status functions (`fmi2Get{,Real,Integer,Boolean,String}Status`).

use std::ffi::c_int;

use super::with_instance;
use crate::instance::{mask, FmiState, Instance};
use crate::types::*;
use crate::{CoSimulation, StepOutcome};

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
/// `c` as in [`free_instance`](super::lifecycle::free_instance).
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
            if !inst.step_allowed(F, t, h, "fmi2SetupExperiment") {
                return Status::Error;
            }
            match inst.model.do_step(t, h, &inst.logger) {
                StepOutcome::Complete => {
                    inst.step_reached(t + h);
                    Status::Ok
                }
                StepOutcome::Discard {
                    last_successful_time,
                    message,
                } => {
                    inst.step_discarded(F, last_successful_time, &message);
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
/// `c` as in [`free_instance`](super::lifecycle::free_instance); `value` NULL or writable.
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
