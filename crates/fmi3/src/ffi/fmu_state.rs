//! Getting, setting, freeing and serializing FMU states, in every state but
//! Fatal (the super state "FMU State Setable"). Restoring a state also
//! restores the state-machine state it was taken in: after an fmi3Error
//! (state Terminated) a host can go back to a state taken in Step Mode and
//! continue.

use fmi_abi::fmu_states;
use fmi_abi::instance::Face;
use fmu_core::CoSimulation;

use super::with_instance;
use crate::instance::Fmi3;
use crate::state::mask;
use crate::types::*;

/// `fmi3GetFMUState`: a new state, or the host's `*state` overwritten when
/// it is a state of this instance.
///
/// # Safety
/// `c` NULL or at least 8 readable bytes; `state` NULL or writable.
pub unsafe fn get_fmu_state<M: CoSimulation>(c: fmi3Instance, state: *mut fmi3FMUState) -> Status {
    const F: &str = "fmi3GetFMUState";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::SETABLE, |inst| {
            Fmi3::status_of(fmu_states::get(inst, F, state))
        })
    }
}

/// `fmi3SetFMUState`: checked completely (magic, version, token,
/// checksum, model data) before anything changes.
///
/// # Safety
/// `c` as in [`get_fmu_state`].
pub unsafe fn set_fmu_state<M: CoSimulation>(c: fmi3Instance, state: fmi3FMUState) -> Status {
    const F: &str = "fmi3SetFMUState";
    // SAFETY: forwarded caller contract.
    unsafe { with_instance::<M>(c, F, mask::SETABLE, |inst| inst.restore_fmu_state(F, state)) }
}

/// `fmi3FreeFMUState`: NULL `state` or `*state` is a no-op; sets `*state`
/// to NULL.
///
/// # Safety
/// `c` as in [`get_fmu_state`]; `state` NULL or writable.
pub unsafe fn free_fmu_state<M: CoSimulation>(c: fmi3Instance, state: *mut fmi3FMUState) -> Status {
    const F: &str = "fmi3FreeFMUState";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::SETABLE, |inst| {
            Fmi3::status_of(fmu_states::free(inst, F, state))
        })
    }
}

/// `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// `c` as in [`get_fmu_state`]; `size` NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: CoSimulation>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> Status {
    const F: &str = "fmi3SerializedFMUStateSize";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::SETABLE, |inst| {
            Fmi3::status_of(fmu_states::size(inst, F, state, size))
        })
    }
}

/// `fmi3SerializeFMUState`: a buffer smaller than the serialized size is
/// an error.
///
/// # Safety
/// `c` as in [`get_fmu_state`]; `buf` NULL or `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: CoSimulation>(
    c: fmi3Instance,
    state: fmi3FMUState,
    buf: *mut fmi3Byte,
    size: usize,
) -> Status {
    const F: &str = "fmi3SerializeFMUState";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::SETABLE, |inst| {
            Fmi3::status_of(fmu_states::serialize(inst, F, state, buf, size))
        })
    }
}

/// `fmi3DeserializeFMUState`: the bytes are checked completely before
/// `*state` is created or overwritten. Reads exactly `size` bytes.
///
/// # Safety
/// `c` as in [`get_fmu_state`]; `buf` NULL or `size` readable bytes;
/// `state` NULL or writable.
pub unsafe fn deserialize_fmu_state<M: CoSimulation>(
    c: fmi3Instance,
    buf: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> Status {
    const F: &str = "fmi3DeserializeFMUState";
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, F, mask::SETABLE, |inst| {
            Fmi3::status_of(fmu_states::deserialize(inst, F, buf, size, state))
        })
    }
}
