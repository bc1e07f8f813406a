//! `fmi2GetFMUstate`, `fmi2SetFMUstate`, `fmi2FreeFMUstate` and the
//! serialization functions, over `fmi_abi::fmu_states`.

use fmi_abi::fmu_states;
use fmi_abi::instance::Face;

use super::with_instance;
use crate::instance::mask;
use crate::instance::Fmi2;
use crate::types::*;
use crate::CoSimulation;

/// `fmi2GetFMUstate`: a new state, or the host's `*state` overwritten when
/// it is a state of this instance.
///
/// # Safety
/// `c` as in [`free_instance`](super::lifecycle::free_instance); `state` NULL or writable.
pub unsafe fn get_fmu_state<M: CoSimulation>(c: fmi2Component, state: *mut fmi2FMUstate) -> Status {
    const F: &str = "fmi2GetFMUstate";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::FMU_STATE, |inst| {
            Fmi2::status_of(fmu_states::get(inst, F, state))
        })
    }
}

/// `fmi2SetFMUstate`: validates the state fully (magic, version, GUID,
/// checksum, model data) before anything changes; on error the instance is
/// unchanged.
///
/// # Safety
/// `c` as in [`free_instance`](super::lifecycle::free_instance).
pub unsafe fn set_fmu_state<M: CoSimulation>(c: fmi2Component, state: fmi2FMUstate) -> Status {
    const F: &str = "fmi2SetFMUstate";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::FMU_STATE, |inst| {
            inst.restore_fmu_state(F, state)
        })
    }
}

/// `fmi2FreeFMUstate`: NULL `state` or `*state` is a no-op; sets
/// `*state = NULL`.
///
/// # Safety
/// `c` as in [`free_instance`](super::lifecycle::free_instance); `state` NULL or writable.
pub unsafe fn free_fmu_state<M: CoSimulation>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> Status {
    const F: &str = "fmi2FreeFMUstate";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::FMU_STATE, |inst| {
            Fmi2::status_of(fmu_states::free(inst, F, state))
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` as in [`free_instance`](super::lifecycle::free_instance); `size` NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: CoSimulation>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::FMU_STATE, |inst| {
            Fmi2::status_of(fmu_states::size(inst, F, state, size))
        })
    }
}

/// `fmi2SerializeFMUstate`: a buffer smaller than the serialized size is an
/// error.
///
/// # Safety
/// `c` as in [`free_instance`](super::lifecycle::free_instance); `buf` NULL or `size` writable bytes.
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
            Fmi2::status_of(fmu_states::serialize(inst, F, state, buf as *mut u8, size))
        })
    }
}

/// `fmi2DeSerializeFMUstate`: validates the bytes fully (framing, GUID,
/// checksum, and the model's `load_state` on a scratch model) before
/// creating or overwriting `*state`. Reads exactly `size` bytes.
///
/// # Safety
/// `c` as in [`free_instance`](super::lifecycle::free_instance); `buf` NULL or `size` readable bytes;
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
            Fmi2::status_of(fmu_states::deserialize(
                inst,
                F,
                buf as *const u8,
                size,
                state,
            ))
        })
    }
}
