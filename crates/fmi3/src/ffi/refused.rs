//! The functions of the interface types and features this FMU does not
//! have. Each logs why and returns fmi3Error (state Terminated), in any
//! state but Fatal; none reads its other arguments.

use fmu_core::CoSimulation;

use super::refuse;
use crate::types::{fmi3Instance, Status};

/// Model-exchange functions (`fmi3EnterContinuousTimeMode`,
/// `fmi3CompletedIntegratorStep`, `fmi3SetTime`, the continuous-state and
/// event-indicator functions).
///
/// # Safety
/// `c` NULL or at least 8 readable bytes.
pub unsafe fn model_exchange<M: CoSimulation>(c: fmi3Instance, func: &str) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        refuse::<M>(
            c,
            func,
            "this FMU implements co-simulation only (no <ModelExchange> element)",
        )
    }
}

/// Clock functions (`fmi3GetClock`, `fmi3SetClock`, the interval and
/// shift functions).
///
/// # Safety
/// As [`model_exchange`].
pub unsafe fn clocks<M: CoSimulation>(c: fmi3Instance, func: &str) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { refuse::<M>(c, func, "the FMU has no clocks") }
}

/// `fmi3ActivateModelPartition`.
///
/// # Safety
/// As [`model_exchange`].
pub unsafe fn scheduled_execution<M: CoSimulation>(c: fmi3Instance, func: &str) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        refuse::<M>(
            c,
            func,
            "this FMU implements co-simulation only (no <ScheduledExecution> element)",
        )
    }
}
