//! `fmi3Get{Type}` and `fmi3Set{Type}`.
//!
//! The variables are Float64 (Real variables and `time`), Int32 (Integer),
//! Int64 (Enumeration: FMI 3.0 reads and writes enumerations through the
//! 64-bit calls), Boolean and String, all scalars: `nValues` must equal
//! `nValueReferences`. The calls of the other types (Float32, the other
//! integer widths, Binary, Clock) accept no value reference, since no
//! variable has their type.

use fmi_abi::host;
use fmu_core::variables::Causality;
use fmu_core::CoSimulation;

use super::with_instance;
use crate::instance::{Access, Instance};
use crate::state::mask;
use crate::types::*;

/// `nValues` against the element count of the value references: one per
/// scalar, an array's length (its structural parameter's value) per array.
/// Unknown value references count one here; their lookup fails after.
fn check_count<M: CoSimulation>(
    inst: &Instance<M>,
    func: &str,
    vrs: &[fmi3ValueReference],
    n_values: usize,
) -> Result<(), String> {
    let elements: usize = vrs.iter().map(|&r| inst.model.element_count(r)).sum();
    if n_values == elements {
        Ok(())
    } else {
        Err(format!(
            "{func}: nValues = {n_values}, but the {} value references have {elements} elements",
            vrs.len()
        ))
    }
}

/// Shared body of the getters: `get` fills one value of the variable at
/// the given position.
///
/// # Safety
/// `vr` NULL or `nvr` value references; `value` NULL or `n_values`
/// writable elements.
#[allow(clippy::too_many_arguments)]
unsafe fn get_values<M: CoSimulation, T>(
    c: fmi3Instance,
    func: &str,
    access: Access,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut T,
    n_values: usize,
    mut get: impl FnMut(&mut Instance<M>, usize, u32, &mut [T]) -> Result<(), String>,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, func, mask::GET, |inst| {
            let Some(vrs) = host::slice(&inst.logger, func, "valueReferences", vr, nvr) else {
                return Status::Error;
            };
            if let Err(e) = check_count(inst, func, vrs, n_values) {
                inst.logger.error(&e);
                return Status::Error;
            }
            let Some(out) = host::slice_mut(&inst.logger, func, "values", value, n_values) else {
                return Status::Error;
            };
            let mut next = 0;
            for &r in vrs {
                let Some(i) = inst.lookup_logged(func, r, access) else {
                    return Status::Error;
                };
                let n = inst.model.element_count(r);
                if let Err(e) = get(inst, i, r, &mut out[next..next + n]) {
                    inst.logger.error(&format!("{func}: {e}"));
                    return Status::Error;
                }
                next += n;
            }
            Status::Ok
        })
    }
}

/// Fill `out` with the elements of `vr` that `read` appends: exactly as
/// many as `out` holds.
fn fill<T: Copy>(
    out: &mut [T],
    vr: u32,
    read: impl FnOnce(&mut Vec<T>) -> Result<(), String>,
) -> Result<(), String> {
    let mut values = Vec::with_capacity(out.len());
    read(&mut values)?;
    if values.len() != out.len() {
        return Err(format!(
            "value reference {vr} gave {} values where {} were expected",
            values.len(),
            out.len()
        ));
    }
    out.copy_from_slice(&values);
    Ok(())
}

/// Shared body of the setters: every value reference is checked (known,
/// of the call's type, settable in the current state) before any value is
/// passed to the model.
///
/// # Safety
/// `vr` NULL or `nvr` value references; `value` NULL or `n_values`
/// elements.
#[allow(clippy::too_many_arguments)]
unsafe fn set_values<M: CoSimulation, T: Copy>(
    c: fmi3Instance,
    func: &str,
    access: Access,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const T,
    n_values: usize,
    mut set: impl FnMut(&mut Instance<M>, u32, T) -> Result<(), String>,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        with_instance::<M>(c, func, mask::SET, |inst| {
            let Some(vrs) = host::slice(&inst.logger, func, "valueReferences", vr, nvr) else {
                return Status::Error;
            };
            if let Err(e) = check_count(inst, func, vrs, n_values) {
                inst.logger.error(&e);
                return Status::Error;
            }
            let Some(vals) = host::slice(&inst.logger, func, "values", value, n_values) else {
                return Status::Error;
            };
            inst.set_checked(func, access, vrs, vals, &mut set)
        })
    }
}

/// `fmi3GetFloat64`: Real variables, and `time` (the communication time).
///
/// # Safety
/// `c` NULL or at least 8 readable bytes; the arrays as in the standard.
pub unsafe fn get_float64<M: CoSimulation>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3Float64,
    n_values: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, _>(
            c,
            "fmi3GetFloat64",
            Access::Float64,
            vr,
            nvr,
            value,
            n_values,
            |inst, i, r, out| {
                if inst.variables[i].causality == Causality::Independent {
                    out[0] = inst.time;
                    return Ok(());
                }
                fill(out, r, |v| inst.model.get_real_elements(r, v))
            },
        )
    }
}

/// `fmi3GetInt32`: Integer variables.
///
/// # Safety
/// As [`get_float64`].
pub unsafe fn get_int32<M: CoSimulation>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3Int32,
    n_values: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, _>(
            c,
            "fmi3GetInt32",
            Access::Int32,
            vr,
            nvr,
            value,
            n_values,
            |inst, _, r, out| fill(out, r, |v| inst.model.get_integer_elements(r, v)),
        )
    }
}

/// `fmi3GetInt64`: Enumeration variables.
///
/// # Safety
/// As [`get_float64`].
pub unsafe fn get_int64<M: CoSimulation>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3Int64,
    n_values: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, _>(
            c,
            "fmi3GetInt64",
            Access::Int64,
            vr,
            nvr,
            value,
            n_values,
            |inst, _, r, out| {
                out[0] = i64::from(inst.model.get_integer(r)?);
                Ok(())
            },
        )
    }
}

/// `fmi3GetBoolean`: writes 1 or 0.
///
/// # Safety
/// As [`get_float64`].
pub unsafe fn get_boolean<M: CoSimulation>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3Boolean,
    n_values: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, _>(
            c,
            "fmi3GetBoolean",
            Access::Boolean,
            vr,
            nvr,
            value,
            n_values,
            |inst, _, r, out| {
                out[0] = if inst.model.get_boolean(r)? {
                    FMI3_TRUE
                } else {
                    FMI3_FALSE
                };
                Ok(())
            },
        )
    }
}

/// `fmi3GetString`: the returned pointers stay valid until the next
/// `fmi3GetString`, `fmi3Reset` or `fmi3FreeInstance` of this instance.
///
/// # Safety
/// As [`get_float64`].
pub unsafe fn get_string<M: CoSimulation>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3String,
    n_values: usize,
) -> Status {
    // The strings of the previous call are released by this one.
    // SAFETY: `c` as the caller's contract says; only used if valid.
    if let Some(inst) = unsafe { Instance::<M>::from_ptr(c) } {
        if inst.state.bit() & mask::GET != 0 && nvr > 0 {
            inst.strings.clear();
        }
    }
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, _>(
            c,
            "fmi3GetString",
            Access::String,
            vr,
            nvr,
            value,
            n_values,
            |inst, _, r, out| {
                let s = inst.model.get_string(r)?;
                out[0] = inst.strings.keep(&s);
                Ok(())
            },
        )
    }
}

/// `fmi3SetFloat64`.
///
/// # Safety
/// As [`get_float64`], with `value` readable.
pub unsafe fn set_float64<M: CoSimulation>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3Float64,
    n_values: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, _>(
            c,
            "fmi3SetFloat64",
            Access::Float64,
            vr,
            nvr,
            value,
            n_values,
            |inst, r, x| inst.model.set_real(r, x),
        )
    }
}

/// `fmi3SetInt32`.
///
/// # Safety
/// As [`set_float64`].
pub unsafe fn set_int32<M: CoSimulation>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3Int32,
    n_values: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, _>(
            c,
            "fmi3SetInt32",
            Access::Int32,
            vr,
            nvr,
            value,
            n_values,
            |inst, r, x| inst.model.set_integer(r, x),
        )
    }
}

/// `fmi3SetInt64`: Enumeration variables; a value outside the 32-bit
/// range of every item value is refused before the model sees it.
///
/// # Safety
/// As [`set_float64`].
pub unsafe fn set_int64<M: CoSimulation>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3Int64,
    n_values: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, _>(
            c,
            "fmi3SetInt64",
            Access::Int64,
            vr,
            nvr,
            value,
            n_values,
            |inst, r, x| {
                match i32::try_from(x) {
                Ok(v) => inst.model.set_integer(r, v),
                Err(_) => Err(format!(
                    "value {x} for value reference {r} is not the value of any item of its enumeration"
                )),
            }
            },
        )
    }
}

/// `fmi3SetBoolean`: any non-zero byte is true.
///
/// # Safety
/// As [`set_float64`].
pub unsafe fn set_boolean<M: CoSimulation>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3Boolean,
    n_values: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, _>(
            c,
            "fmi3SetBoolean",
            Access::Boolean,
            vr,
            nvr,
            value,
            n_values,
            |inst, r, x| inst.model.set_boolean(r, boolean(x)),
        )
    }
}

/// `fmi3SetString`; a NULL string is an error.
///
/// # Safety
/// As [`set_float64`]; each string NULL or NUL-terminated.
pub unsafe fn set_string<M: CoSimulation>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3String,
    n_values: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, _>(
            c,
            "fmi3SetString",
            Access::String,
            vr,
            nvr,
            value,
            n_values,
            |inst, r, p| {
                // SAFETY: NULL or NUL-terminated by the caller's contract.
                match host::string(p) {
                    Some(s) => inst.model.set_string(r, &s),
                    None => Err(format!("value for value reference {r} is NULL")),
                }
            },
        )
    }
}

/// `fmi3GetUInt64`: the structural parameters (held by the model as
/// Integers).
///
/// # Safety
/// As [`get_float64`].
pub unsafe fn get_uint64<M: CoSimulation>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3UInt64,
    n_values: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, _>(
            c,
            "fmi3GetUInt64",
            Access::UInt64,
            vr,
            nvr,
            value,
            n_values,
            |inst, _, r, out| {
                let v = inst.model.get_integer(r)?;
                out[0] = u64::try_from(v).map_err(|_| format!("value reference {r} holds {v}"))?;
                Ok(())
            },
        )
    }
}

/// `fmi3SetUInt64`: the structural parameters, in Configuration Mode; a
/// value beyond the model's Integer range is refused before the model sees
/// it (the model then checks its own range).
///
/// # Safety
/// As [`set_float64`].
pub unsafe fn set_uint64<M: CoSimulation>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3UInt64,
    n_values: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, _>(
            c,
            "fmi3SetUInt64",
            Access::UInt64,
            vr,
            nvr,
            value,
            n_values,
            |inst, r, x| match i32::try_from(x) {
                Ok(v) => inst.model.set_integer(r, v),
                Err(_) => {
                    let name = inst
                        .variables
                        .iter()
                        .find(|v| v.value_reference == r)
                        .map_or("?", |v| v.name.as_str());
                    Err(format!(
                        "{name} = {x} (value reference {r}) is beyond any supported size"
                    ))
                }
            },
        )
    }
}

/// The getters of a type no variable has (`fmi3GetFloat32`, the integer
/// widths but 32 and 64, `fmi3GetBinary`): no value reference is known to
/// them; with none, fmi3OK.
///
/// # Safety
/// As [`get_float64`], for elements of `T`.
pub unsafe fn get_other<M: CoSimulation, T>(
    c: fmi3Instance,
    func: &'static str,
    type_name: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut T,
    n_values: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        get_values::<M, T>(
            c,
            func,
            Access::Other(type_name),
            vr,
            nvr,
            value,
            n_values,
            |_, _, _, _| Ok(()),
        )
    }
}

/// The setters of a type no variable has: as [`get_other`].
///
/// # Safety
/// As [`set_float64`], for elements of `T`.
pub unsafe fn set_other<M: CoSimulation, T: Copy>(
    c: fmi3Instance,
    func: &'static str,
    type_name: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const T,
    n_values: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        set_values::<M, T>(
            c,
            func,
            Access::Other(type_name),
            vr,
            nvr,
            value,
            n_values,
            |_, _, _| Ok(()),
        )
    }
}
