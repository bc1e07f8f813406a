//! The host side of the FMI 3.0 fuzz target (`fmi3_calls`): the FMI 3.0
//! C functions that Tether-fmi3's binary exports (declared as a C host
//! declares them, linked from the `fmi3-tether` rlib), a recording
//! `logMessage`, and the instantiation token.

use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::OnceLock;

pub use fmi3::types::{
    fmi3Boolean, fmi3Byte, fmi3FMUState, fmi3Float64, fmi3Instance, fmi3InstanceEnvironment,
    fmi3Int32, fmi3Int64, fmi3String, fmi3UInt64, fmi3ValueReference, Status as Status3,
};
// Linked for its exported fmi3* symbols, declared below.
use tether_fmi3 as _;

use crate::{Message, Sink};

/// `fmi3LogMessageCallback` as a C host declares it.
pub type LogMessage =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, Status3, fmi3String, fmi3String)>;

// The symbols `fmi3::export_fmi3!` emits in crates/fmus/fmi3-tether.
unsafe extern "C" {
    pub fn fmi3InstantiateCoSimulation(
        name: fmi3String,
        token: fmi3String,
        resource_path: fmi3String,
        visible: fmi3Boolean,
        logging_on: fmi3Boolean,
        event_mode_used: fmi3Boolean,
        early_return_allowed: fmi3Boolean,
        required: *const fmi3ValueReference,
        n_required: usize,
        env: fmi3InstanceEnvironment,
        log: LogMessage,
        intermediate: *const c_void,
    ) -> fmi3Instance;
    pub fn fmi3FreeInstance(c: fmi3Instance);
    pub fn fmi3SetDebugLogging(
        c: fmi3Instance,
        on: fmi3Boolean,
        n: usize,
        categories: *const fmi3String,
    ) -> Status3;
    pub fn fmi3EnterConfigurationMode(c: fmi3Instance) -> Status3;
    pub fn fmi3ExitConfigurationMode(c: fmi3Instance) -> Status3;
    pub fn fmi3EnterInitializationMode(
        c: fmi3Instance,
        tol_defined: fmi3Boolean,
        tol: fmi3Float64,
        start: fmi3Float64,
        stop_defined: fmi3Boolean,
        stop: fmi3Float64,
    ) -> Status3;
    pub fn fmi3ExitInitializationMode(c: fmi3Instance) -> Status3;
    pub fn fmi3Terminate(c: fmi3Instance) -> Status3;
    pub fn fmi3Reset(c: fmi3Instance) -> Status3;
    pub fn fmi3GetFloat64(
        c: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        v: *mut fmi3Float64,
        n: usize,
    ) -> Status3;
    pub fn fmi3SetFloat64(
        c: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        v: *const fmi3Float64,
        n: usize,
    ) -> Status3;
    pub fn fmi3GetInt32(
        c: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        v: *mut fmi3Int32,
        n: usize,
    ) -> Status3;
    pub fn fmi3SetInt32(
        c: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        v: *const fmi3Int32,
        n: usize,
    ) -> Status3;
    pub fn fmi3SetInt64(
        c: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        v: *const fmi3Int64,
        n: usize,
    ) -> Status3;
    pub fn fmi3GetUInt64(
        c: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        v: *mut fmi3UInt64,
        n: usize,
    ) -> Status3;
    pub fn fmi3SetUInt64(
        c: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        v: *const fmi3UInt64,
        n: usize,
    ) -> Status3;
    pub fn fmi3GetBoolean(
        c: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        v: *mut fmi3Boolean,
        n: usize,
    ) -> Status3;
    pub fn fmi3SetBoolean(
        c: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        v: *const fmi3Boolean,
        n: usize,
    ) -> Status3;
    pub fn fmi3DoStep(
        c: fmi3Instance,
        t: fmi3Float64,
        h: fmi3Float64,
        no_prior: fmi3Boolean,
        event_handling_needed: *mut fmi3Boolean,
        terminate: *mut fmi3Boolean,
        early_return: *mut fmi3Boolean,
        last_successful_time: *mut fmi3Float64,
    ) -> Status3;
    pub fn fmi3GetFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> Status3;
    pub fn fmi3SetFMUState(c: fmi3Instance, s: fmi3FMUState) -> Status3;
    pub fn fmi3FreeFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> Status3;
    pub fn fmi3SerializedFMUStateSize(c: fmi3Instance, s: fmi3FMUState, n: *mut usize) -> Status3;
    pub fn fmi3SerializeFMUState(
        c: fmi3Instance,
        s: fmi3FMUState,
        bytes: *mut fmi3Byte,
        n: usize,
    ) -> Status3;
    pub fn fmi3DeserializeFMUState(
        c: fmi3Instance,
        bytes: *const fmi3Byte,
        n: usize,
        s: *mut fmi3FMUState,
    ) -> Status3;
    pub fn fmi3EnterEventMode(c: fmi3Instance) -> Status3;
    pub fn fmi3EnterStepMode(c: fmi3Instance) -> Status3;
    pub fn fmi3GetNumberOfVariableDependencies(
        c: fmi3Instance,
        vr: fmi3ValueReference,
        n: *mut usize,
    ) -> Status3;
}

/// The instantiation token of Tether-fmi3 (as in its modelDescription.xml).
pub fn token() -> &'static CStr {
    static T: OnceLock<CString> = OnceLock::new();
    T.get_or_init(|| {
        CString::new(fmi3::ffi::lifecycle::fresh_token::<tether_fmu::Fmu>())
            .expect("the token has no NUL")
    })
}

/// The recording `logMessage`: every message into the [`Sink`] passed as
/// `instanceEnvironment`, with its arguments checked.
pub unsafe extern "C" fn record3(
    env: fmi3InstanceEnvironment,
    status: Status3,
    category: fmi3String,
    message: fmi3String,
) {
    assert!(!env.is_null(), "logMessage with a NULL instanceEnvironment");
    assert!(!message.is_null(), "logMessage with a NULL message");
    assert!(!category.is_null(), "logMessage with a NULL category");
    // SAFETY: env is the harness's Sink; the strings are NUL-terminated.
    let sink = unsafe { &*(env as *const Sink) };
    let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    sink.messages.borrow_mut().push(Message {
        status: status as i32,
        category: text(category),
        message: text(message),
    });
}

/// Serialize an FMU state through the C functions; `None` on an error.
///
/// # Safety
/// `c` a live instance, `s` NULL or one of its states.
pub unsafe fn serialize3(c: fmi3Instance, s: fmi3FMUState) -> Option<Vec<u8>> {
    let mut size = 0usize;
    // SAFETY: forwarded contract; a buffer of the size the FMU reports.
    unsafe {
        if fmi3SerializedFMUStateSize(c, s, &mut size) != Status3::Ok {
            return None;
        }
        let mut buf = vec![0u8; size];
        (fmi3SerializeFMUState(c, s, buf.as_mut_ptr(), size) == Status3::Ok).then_some(buf)
    }
}
