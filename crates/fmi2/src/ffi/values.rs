//! `fmi2Get{Real,Integer,Boolean,String}` and
//! `fmi2Set{Real,Integer,Boolean,String}`: scalars, one value per value
//! reference.

use fmi_abi::host;

use super::with_instance;
use crate::instance::{mask, Instance};
use crate::types::*;
use crate::variables::BaseType;
use crate::CoSimulation;

/// Shared body of the getters.
///
/// # Safety
/// `vr` and `value` NULL or arrays of `nvr` elements.
unsafe fn get_values<M: CoSimulation, T>(
    c: fmi2Component,
    func: &str,
    base: BaseType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    mut get: impl FnMut(&mut Instance<M>, u32, &mut T) -> Result<(), String>,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, func, mask::GET, |inst| {
            if nvr == 0 {
                return Status::Ok;
            }
            let Some(vrs) = host::slice(&inst.logger, func, "vr[]", vr, nvr) else {
                return Status::Error;
            };
            let Some(out) = host::slice_mut(&inst.logger, func, "value[]", value, nvr) else {
                return Status::Error;
            };
            for (&r, slot) in vrs.iter().zip(out.iter_mut()) {
                if inst.lookup_logged(func, r, base).is_none() {
                    return Status::Error;
                }
                if let Err(e) = get(inst, r, slot) {
                    inst.logger.error(&format!("{func}: {e}"));
                    return Status::Error;
                }
            }
            Status::Ok
        })
    }
}

/// Shared body of the setters: every value reference is checked (known,
/// of the call's type, settable in the current state) before any value is
/// passed to the model.
///
/// # Safety
/// `vr` and `value` NULL or arrays of `nvr` elements.
unsafe fn set_values<M: CoSimulation, T: Copy>(
    c: fmi2Component,
    func: &str,
    base: BaseType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    mut set: impl FnMut(&mut Instance<M>, u32, T) -> Result<(), String>,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, func, mask::SET, |inst| {
            if nvr == 0 {
                return Status::Ok;
            }
            let Some(vrs) = host::slice(&inst.logger, func, "vr[]", vr, nvr) else {
                return Status::Error;
            };
            let Some(vals) = host::slice(&inst.logger, func, "value[]", value, nvr) else {
                return Status::Error;
            };
            inst.set_checked(func, base, vrs, vals, &mut set)
        })
    }
}

/// `fmi2GetReal`.
///
/// # Safety
/// `c` as in [`free_instance`](super::lifecycle::free_instance); `vr`, `value` NULL or arrays of `nvr`.
pub unsafe fn get_real<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, _>(
            c,
            "fmi2GetReal",
            BaseType::Real,
            vr,
            nvr,
            value,
            |i, r, out| {
                *out = i.model.get_real(r)?;
                Ok(())
            },
        )
    }
}

/// `fmi2GetInteger` (Integer and Enumeration variables).
///
/// # Safety
/// As [`get_real`].
pub unsafe fn get_integer<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, _>(
            c,
            "fmi2GetInteger",
            BaseType::Integer,
            vr,
            nvr,
            value,
            |i, r, out| {
                *out = i.model.get_integer(r)?;
                Ok(())
            },
        )
    }
}

/// `fmi2GetBoolean`: writes 1 or 0.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn get_boolean<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, _>(
            c,
            "fmi2GetBoolean",
            BaseType::Boolean,
            vr,
            nvr,
            value,
            |i, r, out| {
                *out = if i.model.get_boolean(r)? {
                    FMI2_TRUE
                } else {
                    FMI2_FALSE
                };
                Ok(())
            },
        )
    }
}

/// `fmi2GetString`: the returned pointers stay valid until the next
/// `fmi2GetString`, `fmi2Reset` or `fmi2FreeInstance` of this instance.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn get_string<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> Status {
    // SAFETY: `c` as the caller's contract says; only read if valid.
    if let Some(inst) = unsafe { Instance::<M>::from_ptr(c) } {
        if inst.state.bit() & mask::GET != 0 && nvr > 0 {
            inst.strings.clear();
        }
    }
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, _>(
            c,
            "fmi2GetString",
            BaseType::String,
            vr,
            nvr,
            value,
            |i, r, out| {
                let s = i.model.get_string(r)?;
                *out = i.strings.keep(&s);
                Ok(())
            },
        )
    }
}

/// `fmi2SetReal`.
///
/// # Safety
/// `c` as in [`free_instance`](super::lifecycle::free_instance); `vr`, `value` NULL or arrays of `nvr`.
pub unsafe fn set_real<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, _>(
            c,
            "fmi2SetReal",
            BaseType::Real,
            vr,
            nvr,
            value,
            |i, r, x| i.model.set_real(r, x),
        )
    }
}

/// `fmi2SetInteger` (Integer and Enumeration variables).
///
/// # Safety
/// As [`set_real`].
pub unsafe fn set_integer<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, _>(
            c,
            "fmi2SetInteger",
            BaseType::Integer,
            vr,
            nvr,
            value,
            |i, r, x| i.model.set_integer(r, x),
        )
    }
}

/// `fmi2SetBoolean`: any nonzero value is true.
///
/// # Safety
/// As [`set_real`].
pub unsafe fn set_boolean<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, _>(
            c,
            "fmi2SetBoolean",
            BaseType::Boolean,
            vr,
            nvr,
            value,
            |i, r, x| i.model.set_boolean(r, x != 0),
        )
    }
}

/// `fmi2SetString`; a NULL string is an error.
///
/// # Safety
/// As [`set_real`]; each string NULL or NUL-terminated.
pub unsafe fn set_string<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, _>(
            c,
            "fmi2SetString",
            BaseType::String,
            vr,
            nvr,
            value,
            |i, r, p| {
                // SAFETY: NULL or NUL-terminated by the caller's contract.
                match host::string(p) {
                    Some(s) => i.model.set_string(r, &s),
                    None => Err(format!("value for value reference {r} is NULL")),
                }
            },
        )
    }
}
