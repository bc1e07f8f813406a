//! The FMI 2.0 side of logging: a [`fmu_core::logger::Sink`] that calls the
//! host's `fmi2CallbackLogger`.
//!
//! Messages are formatted in Rust; `%` is escaped as `%%` (hosts run
//! `vsnprintf` on the message) and `#` as `##` (FMI 2.0 variable-reference
//! escapes). NUL bytes are replaced by `\0`.

use std::ffi::{c_int, CString};

use fmi_abi::host::c_string;

pub use fmu_core::logger::{Logger, Severity, Sink};

use crate::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, Status};
use crate::variables::LogCategory;

/// Escape a message for use as a printf format string in FMI 2.0.
pub fn escape_message(msg: &str) -> String {
    let mut out = String::with_capacity(msg.len() + 8);
    for ch in msg.chars() {
        match ch {
            '%' => out.push_str("%%"),
            '#' => out.push_str("##"),
            '\0' => out.push_str("\\0"),
            c => out.push(c),
        }
    }
    out
}

/// The FMI 2.0 status that accompanies a message of `severity`.
pub fn status_of(severity: Severity) -> Status {
    match severity {
        Severity::Ok => Status::Ok,
        Severity::Warning => Status::Warning,
        Severity::Discard => Status::Discard,
        Severity::Error => Status::Error,
        Severity::Fatal => Status::Fatal,
        Severity::Pending => Status::Pending,
    }
}

/// The host's logger function, its `componentEnvironment` and the instance
/// name, copied at `fmi2Instantiate` (the host may free its own copies).
struct CallbackSink {
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
}

// SAFETY: the sink only passes `env` back to the host's callback; the FMI
// standard lets the host call an instance from any thread (one at a time),
// and the callback must then accept being called from that thread.
unsafe impl Send for CallbackSink {}

impl Sink for CallbackSink {
    fn write(&self, severity: Severity, category: &str, msg: &str) {
        let category = c_string(category);
        let message = c_string(&escape_message(msg));
        // SAFETY: `callback` is the host's logger; all strings are valid
        // NUL-terminated strings that outlive the call, and the escaped
        // message contains no conversion specifications, so no variadic
        // arguments are read.
        unsafe {
            (self.callback)(
                self.env,
                self.instance_name.as_ptr(),
                status_of(severity) as c_int,
                category.as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// A logger that reaches the host through `callback` (messages are dropped
/// when it is `None`). `categories` are all declared categories; with
/// `logging_on` every category is enabled.
pub fn host_logger(
    callback: Option<fmi2CallbackLogger>,
    env: fmi2ComponentEnvironment,
    instance_name: &str,
    categories: &[LogCategory],
    logging_on: bool,
) -> Logger {
    let sink = callback.map(|callback| {
        Box::new(CallbackSink {
            callback,
            env,
            instance_name: c_string(instance_name),
        }) as Box<dyn Sink>
    });
    Logger::new(sink, categories, logging_on)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaping() {
        assert_eq!(escape_message("100% #1"), "100%% ##1");
        assert_eq!(escape_message("a\0b"), "a\\0b");
    }
}
