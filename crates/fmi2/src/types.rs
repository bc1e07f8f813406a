//! The C types of the FMI 2.0 headers (`fmi2TypesPlatform.h`,
//! `fmi2FunctionTypes.h`), with their C names.
#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// Pointer to an FMU instance.
pub type fmi2Component = *mut c_void;
/// Pointer to the host's environment, passed back to the logger.
pub type fmi2ComponentEnvironment = *mut c_void;
/// Pointer to a saved FMU state.
pub type fmi2FMUstate = *mut c_void;
/// Value reference.
pub type fmi2ValueReference = c_uint;
/// Real.
pub type fmi2Real = f64;
/// Integer.
pub type fmi2Integer = c_int;
/// Boolean (`fmi2True` = 1, `fmi2False` = 0; any nonzero value is read as true).
pub type fmi2Boolean = c_int;
/// Character.
pub type fmi2Char = c_char;
/// NUL-terminated string.
pub type fmi2String = *const c_char;
/// Byte of a serialized FMU state.
pub type fmi2Byte = c_char;

/// `fmi2True`.
pub const FMI2_TRUE: fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: fmi2Boolean = 0;

/// `fmi2Type::fmi2ModelExchange`.
pub const FMI2_MODEL_EXCHANGE: c_int = 0;
/// `fmi2Type::fmi2CoSimulation`.
pub const FMI2_CO_SIMULATION: c_int = 1;

/// `fmi2StatusKind::fmi2DoStepStatus`.
pub const FMI2_DO_STEP_STATUS: c_int = 0;
/// `fmi2StatusKind::fmi2PendingStatus`.
pub const FMI2_PENDING_STATUS: c_int = 1;
/// `fmi2StatusKind::fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: c_int = 2;
/// `fmi2StatusKind::fmi2Terminated`.
pub const FMI2_TERMINATED: c_int = 3;

/// `fmi2Status`, returned by every FMI function.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    /// `fmi2OK`.
    Ok = 0,
    /// `fmi2Warning`.
    Warning = 1,
    /// `fmi2Discard`.
    Discard = 2,
    /// `fmi2Error`.
    Error = 3,
    /// `fmi2Fatal`.
    Fatal = 4,
    /// `fmi2Pending`.
    Pending = 5,
}

impl Status {
    /// The C name, e.g. `"fmi2Error"`.
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }

    /// Decode a C value.
    pub fn from_c(v: c_int) -> Option<Status> {
        Some(match v {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            _ => return None,
        })
    }
}

/// `fmi2CallbackLogger`: `void logger(env, instanceName, status, category,
/// message, ...)`. The layer never passes variadic arguments: `message` is
/// pre-formatted with `%` and `#` escaped.
pub type fmi2CallbackLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, c_int, fmi2String, fmi2String, ...);
/// `fmi2CallbackAllocateMemory` (never used: canNotUseMemoryManagementFunctions).
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
/// `fmi2CallbackFreeMemory` (never used).
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
/// `fmi2StepFinished` (never used: no asynchronous steps).
pub type fmi2StepFinished = unsafe extern "C" fn(fmi2ComponentEnvironment, c_int);

/// `fmi2CallbackFunctions`. The layer copies what it needs at instantiate.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fmi2CallbackFunctions {
    /// Logger; NULL is tolerated (messages are dropped).
    pub logger: Option<fmi2CallbackLogger>,
    /// Unused.
    pub allocate_memory: Option<fmi2CallbackAllocateMemory>,
    /// Unused.
    pub free_memory: Option<fmi2CallbackFreeMemory>,
    /// Unused.
    pub step_finished: Option<fmi2StepFinished>,
    /// Passed back as the first logger argument.
    pub component_environment: fmi2ComponentEnvironment,
}
