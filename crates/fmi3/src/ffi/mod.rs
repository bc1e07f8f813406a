//! The FMI 3.0 functions, generic over the model.
//!
//! [`crate::export_fmi3!`] emits one `#[no_mangle] extern "C"` symbol per
//! function of `fmi3Functions.h` that forwards to the function of the same
//! name here. Every function checks the instance pointer and the state,
//! catches panics (fmi3Fatal, state Fatal) and never reads outside the
//! arrays the host passed. An fmi3Error from any function sends the
//! instance to Terminated, as FMI 3.0 says; a function this FMU does not
//! provide (model exchange, scheduled execution, clocks, event mode,
//! derivatives) logs why and returns fmi3Error.
//!
//! - [`lifecycle`]: instantiation, initialization, termination, reset,
//!   debug logging, and the modes this FMU does not have;
//! - [`values`]: `fmi3Get{Type}` and `fmi3Set{Type}`;
//! - [`fmu_state`]: getting, setting and serializing FMU states;
//! - [`step`]: `fmi3DoStep`, dependencies and the derivative functions;
//! - [`refused`]: the functions of the interface types and features this
//!   FMU does not have.

use std::ffi::c_char;

use fmu_core::CoSimulation;

use crate::instance::{Fmi3, Instance};
use crate::state::State;
pub use crate::types::*;

pub mod fmu_state;
pub mod lifecycle;
pub mod refused;
pub mod step;
pub mod values;

/// Run `body` on the instance behind `c` if it is valid and `func` is
/// allowed in its state. An fmi3Error (including a call in the wrong
/// state) sends the instance to Terminated; a panic becomes fmi3Fatal and
/// state Fatal (`fmi_abi::instance::with_instance` for FMI 3.0).
///
/// # Safety
/// `c` must be NULL or a pointer to at least 8 readable bytes.
unsafe fn with_instance<M: CoSimulation>(
    c: fmi3Instance,
    func: &str,
    mask: u8,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { fmi_abi::instance::with_instance::<Fmi3, M>(c, func, mask, body) }
}

/// Refuse `func` on the instance behind `c` in any state but Fatal,
/// saying why (fmi3Error, state Terminated).
///
/// # Safety
/// `c` as in [`with_instance`].
unsafe fn refuse<M: CoSimulation>(c: fmi3Instance, func: &str, why: &str) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, func, crate::state::mask::SETABLE, |inst| {
            inst.not_supported(func, why)
        })
    }
}

/// The state-machine state of the instance behind `c` (`None` for an
/// invalid pointer). A diagnostic for Rust-side tests; not an FMI function.
///
/// # Safety
/// `c` must be NULL or a pointer to at least 8 readable bytes.
pub unsafe fn instance_state<M: CoSimulation>(c: fmi3Instance) -> Option<State> {
    // SAFETY: forwarded caller contract.
    unsafe { fmi_abi::instance::state_of::<Fmi3, M>(c) }
}

/// `fmi3GetVersion`: `"3.0"`.
pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}
