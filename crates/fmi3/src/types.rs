//! The C types of the FMI 3.0 API (`fmi3PlatformTypes.h`,
//! `fmi3FunctionTypes.h`), as the face's functions will take them.
//!
//! What differs from FMI 2.0 and matters at the ABI: `fmi3Boolean` is C's
//! `bool` (one byte; FMI 2.0's was an `int`), the logger takes the instance
//! environment and a status but no format string (the message is already
//! formatted), there is no callback struct, and the integer types come in
//! every width.

#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_void};

/// An FMU instance (`fmi3Instance`).
pub type fmi3Instance = *mut c_void;
/// The host's pointer passed back to its callbacks (`fmi3InstanceEnvironment`).
pub type fmi3InstanceEnvironment = *mut c_void;
/// A saved FMU state (`fmi3FMUState`).
pub type fmi3FMUState = *mut c_void;
/// `fmi3ValueReference`.
pub type fmi3ValueReference = u32;
/// `fmi3Float32`.
pub type fmi3Float32 = f32;
/// `fmi3Float64`.
pub type fmi3Float64 = f64;
/// `fmi3Int8`.
pub type fmi3Int8 = i8;
/// `fmi3UInt8`.
pub type fmi3UInt8 = u8;
/// `fmi3Int16`.
pub type fmi3Int16 = i16;
/// `fmi3UInt16`.
pub type fmi3UInt16 = u16;
/// `fmi3Int32`.
pub type fmi3Int32 = i32;
/// `fmi3UInt32`.
pub type fmi3UInt32 = u32;
/// `fmi3Int64`.
pub type fmi3Int64 = i64;
/// `fmi3UInt64`.
pub type fmi3UInt64 = u64;
/// `fmi3Boolean`: C's `bool`. Taken from the host as a byte, since a host
/// may pass any byte value and a Rust `bool` other than 0 or 1 is undefined
/// behaviour; [`boolean`] reads it.
pub type fmi3Boolean = u8;
/// `fmi3Char`.
pub type fmi3Char = c_char;
/// `fmi3String`: a NUL-terminated UTF-8 string.
pub type fmi3String = *const fmi3Char;
/// `fmi3Byte`.
pub type fmi3Byte = u8;
/// `fmi3Binary`: a pointer to bytes, with a separate size.
pub type fmi3Binary = *const fmi3Byte;
/// `fmi3Clock`: C's `bool`, as [`fmi3Boolean`].
pub type fmi3Clock = u8;

/// `fmi3True`.
pub const FMI3_TRUE: fmi3Boolean = 1;
/// `fmi3False`.
pub const FMI3_FALSE: fmi3Boolean = 0;

/// A host's boolean: C's `bool` is true for any non-zero byte.
pub fn boolean(b: fmi3Boolean) -> bool {
    b != FMI3_FALSE
}

/// `fmi3Status`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// `fmi3OK`.
    Ok = 0,
    /// `fmi3Warning`.
    Warning = 1,
    /// `fmi3Discard`.
    Discard = 2,
    /// `fmi3Error`.
    Error = 3,
    /// `fmi3Fatal`.
    Fatal = 4,
}

/// `fmi3LogMessageCallback`: the host's logger. The message is complete
/// (no format string, unlike FMI 2.0's).
pub type fmi3LogMessageCallback = Option<
    unsafe extern "C" fn(
        instance_environment: fmi3InstanceEnvironment,
        status: Status,
        category: fmi3String,
        message: fmi3String,
    ),
>;

/// `fmi3IntermediateUpdateCallback`: how a co-simulation FMU that provides
/// intermediate updates (this one does not) reports inside a step.
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        instance_environment: fmi3InstanceEnvironment,
        intermediate_update_time: fmi3Float64,
        intermediate_variable_set_requested: fmi3Boolean,
        intermediate_variable_get_allowed: fmi3Boolean,
        intermediate_step_finished: fmi3Boolean,
        can_return_early: fmi3Boolean,
        early_return_requested: *mut fmi3Boolean,
        early_return_time: *mut fmi3Float64,
    ),
>;

#[cfg(test)]
mod tests {
    use super::*;
    use std::mem::size_of;

    /// The sizes the C headers give: bool one byte, enums an int, the
    /// callbacks one pointer (Option of a function pointer is nullable).
    #[test]
    fn abi_sizes_match_the_headers() {
        assert_eq!(size_of::<fmi3Boolean>(), 1);
        assert_eq!(size_of::<fmi3Clock>(), 1);
        assert_eq!(size_of::<Status>(), size_of::<std::ffi::c_int>());
        assert_eq!(
            size_of::<fmi3LogMessageCallback>(),
            size_of::<*const c_void>()
        );
        assert_eq!(
            size_of::<fmi3IntermediateUpdateCallback>(),
            size_of::<*const c_void>()
        );
        assert_eq!(size_of::<fmi3ValueReference>(), 4);
        assert!(boolean(2) && boolean(FMI3_TRUE) && !boolean(FMI3_FALSE));
    }
}
