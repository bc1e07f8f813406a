//! The functions of the features this FMU does not have: directional
//! derivatives, input and output derivatives, asynchronous steps
//! (fmi2Error, saying why).

use super::with_instance;
use crate::instance::mask;
use crate::types::*;
use crate::CoSimulation;

/// `fmi2GetDirectionalDerivative`: not supported (fmi2Error).
///
/// # Safety
/// `c` as in [`free_instance`](super::lifecycle::free_instance).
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
            inst.not_supported(F, "providesDirectionalDerivative is false")
        })
    }
}

/// `fmi2SetRealInputDerivatives`: not supported (fmi2Error).
///
/// # Safety
/// `c` as in [`free_instance`](super::lifecycle::free_instance).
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
            inst.not_supported(F, "canInterpolateInputs is false")
        })
    }
}

/// `fmi2GetRealOutputDerivatives`: not supported (fmi2Error).
///
/// # Safety
/// `c` as in [`free_instance`](super::lifecycle::free_instance).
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
            inst.not_supported(F, "maxOutputDerivativeOrder is 0")
        })
    }
}

/// `fmi2CancelStep`: steps are never asynchronous, so there is nothing to
/// cancel (fmi2Error).
///
/// # Safety
/// `c` as in [`free_instance`](super::lifecycle::free_instance).
pub unsafe fn cancel_step<M: CoSimulation>(c: fmi2Component) -> Status {
    const F: &str = "fmi2CancelStep";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::ALL_BUT_FATAL, |inst| {
            inst.not_supported(F, "fmi2DoStep never runs asynchronously")
        })
    }
}
