//! The FMI 2.0 common and co-simulation functions, generic over the model.
//!
//! [`crate::export_fmi2!`] emits one `#[no_mangle] extern "C"` symbol per
//! function that forwards to the function of the same name here (each
//! module's functions are re-exported at this level). Every function checks
//! the instance pointer and the state, catches panics (mapped to fmi2Fatal
//! and state Fatal) and never reads outside the arrays the host passed. The
//! layout is fmi3's:
//!
//! - [`lifecycle`]: instantiation, experiment, initialization, termination,
//!   reset and debug logging;
//! - [`values`]: `fmi2Get{Type}` and `fmi2Set{Type}`;
//! - [`fmu_state`]: getting, setting and serializing FMU states;
//! - [`step`]: `fmi2DoStep` and the status functions;
//! - [`refused`]: the functions of the features this FMU does not have
//!   (derivatives, asynchronous steps).

use std::ffi::c_char;

use crate::instance::{Fmi2, FmiState, Instance};
pub use crate::types::*;
use crate::CoSimulation;

pub mod fmu_state;
pub mod lifecycle;
pub mod refused;
pub mod step;
pub mod values;

pub use fmu_state::*;
pub use lifecycle::*;
pub use refused::*;
pub use step::*;
pub use values::*;

/// Run `body` on the instance behind `c` if it is valid and `func` is
/// allowed in its state; a panic becomes fmi2Fatal and state Fatal
/// (`fmi_abi::instance::with_instance` for FMI 2.0).
///
/// # Safety
/// `c` must be NULL or a pointer to at least 8 readable bytes.
pub(crate) unsafe fn with_instance<M: CoSimulation>(
    c: fmi2Component,
    func: &str,
    mask: u16,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { fmi_abi::instance::with_instance::<Fmi2, M>(c, func, mask, body) }
}

/// The state-machine state of the instance behind `c` (`None` for an
/// invalid pointer). A diagnostic for Rust-side tests; not an FMI function.
///
/// # Safety
/// `c` as in [`free_instance`].
pub unsafe fn instance_state<M: CoSimulation>(c: fmi2Component) -> Option<FmiState> {
    // SAFETY: forwarded caller contract.
    unsafe { fmi_abi::instance::state_of::<Fmi2, M>(c) }
}

/// `fmi2GetTypesPlatform`: `"default"`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}
