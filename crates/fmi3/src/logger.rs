//! The FMI 3.0 side of logging: a [`fmu_core::logger::Sink`] that calls the
//! host's `fmi3LogMessageCallback`.
//!
//! FMI 3.0 passes a finished message (no format string), so only `#` is
//! escaped, as `##` (`#<valueReference>#` names a variable). NUL bytes are
//! written as `\0`. The callback has no instance-name argument; the
//! instance environment identifies the instance to the host.

use fmi_abi::host::c_string;
pub use fmu_core::logger::{Logger, Severity, Sink};
use fmu_core::variables::LogCategory;

use crate::types::{fmi3InstanceEnvironment, fmi3LogMessageCallback, Status};

/// Escape a message for FMI 3.0: `#` becomes `##`.
pub fn escape_message(msg: &str) -> String {
    msg.replace('#', "##")
}

/// The FMI 3.0 status that accompanies a message of `severity` (FMI 3.0
/// has no Pending; it never occurs here).
pub fn status_of(severity: Severity) -> Status {
    match severity {
        Severity::Ok | Severity::Pending => Status::Ok,
        Severity::Warning => Status::Warning,
        Severity::Discard => Status::Discard,
        Severity::Error => Status::Error,
        Severity::Fatal => Status::Fatal,
    }
}

/// The host's callback and its instance environment, from instantiation.
struct CallbackSink {
    callback: unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        Status,
        *const std::ffi::c_char,
        *const std::ffi::c_char,
    ),
    env: fmi3InstanceEnvironment,
}

// SAFETY: the sink only passes `env` back to the host's callback; the FMI
// standard lets the host call an instance from any thread (one at a time),
// and the callback must then accept being called from that thread.
unsafe impl Send for CallbackSink {}

impl Sink for CallbackSink {
    fn write(&self, severity: Severity, category: &str, msg: &str) {
        let category = c_string(category);
        let message = c_string(&escape_message(msg));
        // SAFETY: `callback` is the host's logger; both strings are valid
        // NUL-terminated strings that outlive the call.
        unsafe {
            (self.callback)(
                self.env,
                status_of(severity),
                category.as_ptr(),
                message.as_ptr(),
            )
        };
    }
}

/// A logger that reaches the host through `callback` (messages are dropped
/// when it is NULL). `categories` are all declared categories; with
/// `logging_on` every category is enabled.
pub fn host_logger(
    callback: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    categories: &[LogCategory],
    logging_on: bool,
) -> Logger {
    let sink = callback.map(|callback| Box::new(CallbackSink { callback, env }) as Box<dyn Sink>);
    Logger::new(sink, categories, logging_on)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaping() {
        assert_eq!(escape_message("100% #1"), "100% ##1");
        assert_eq!(status_of(Severity::Discard), Status::Discard);
    }
}
