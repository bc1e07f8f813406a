//! Logging through the host's `fmi2CallbackLogger`, filtered by category.
//!
//! Rules:
//! - Messages of status Warning, Discard, Error and Fatal are always passed
//!   to the host (when it gave a logger), whatever `loggingOn` says, unless
//!   the host explicitly disabled their category with
//!   `fmi2SetDebugLogging(fmi2False, ...)` naming it.
//! - Other messages (OK, Pending) are passed only when debug logging is on
//!   and their category is enabled.
//! - Messages are formatted in Rust; `%` is escaped as `%%` (hosts run
//!   `vsnprintf` on the message) and `#` as `##` (FMI 2.0 variable-reference
//!   escapes). NUL bytes are replaced by `\0`.

use std::ffi::{c_int, CString};

use crate::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, Status};
use crate::variables::{LogCategory, LOG_EVENTS, LOG_SOLVER, LOG_STATUS_ERROR, LOG_STATUS_WARNING};

/// The logger handed to models. Holds a copy of the host's logger function
/// pointer, its `componentEnvironment` and the instance name.
#[derive(Debug)]
pub struct Logger {
    callback: Option<fmi2CallbackLogger>,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
    debug: bool,
    categories: Vec<String>,
    enabled: Vec<bool>,
}

// SAFETY: the logger only passes `env` back to the host's callback; the FMI
// standard lets the host call an instance from any thread (one at a time),
// and the callback must then accept being called from that thread.
unsafe impl Send for Logger {}

/// Whether a category carries status messages (always on by default).
fn is_status_category(name: &str) -> bool {
    name.starts_with("logStatus")
}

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

fn c_string(s: &str) -> CString {
    // After replacing NULs the conversion cannot fail.
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}

impl Logger {
    /// A logger for one instance. `categories` are all declared categories
    /// ([`crate::variables::ModelInfo::all_log_categories`]); with
    /// `logging_on` every category is enabled.
    pub fn new(
        callback: Option<fmi2CallbackLogger>,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        categories: &[LogCategory],
        logging_on: bool,
    ) -> Self {
        let mut names: Vec<String> = categories.iter().map(|c| c.name.clone()).collect();
        for std in [LOG_STATUS_ERROR, LOG_STATUS_WARNING, LOG_EVENTS, LOG_SOLVER] {
            if !names.iter().any(|n| n == std) {
                names.push(std.to_owned());
            }
        }
        let enabled = names
            .iter()
            .map(|n| logging_on || is_status_category(n))
            .collect();
        Logger {
            callback,
            env,
            instance_name: c_string(instance_name),
            debug: logging_on,
            categories: names,
            enabled,
        }
    }

    /// A logger that drops everything (no host callback).
    pub fn null() -> Self {
        Logger::new(None, std::ptr::null_mut(), "", &[], false)
    }

    /// The instance name.
    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// Whether debug logging is on (`loggingOn` / `fmi2SetDebugLogging`).
    pub fn debug_logging(&self) -> bool {
        self.debug
    }

    /// The declared categories.
    pub fn categories(&self) -> &[String] {
        &self.categories
    }

    fn index(&self, category: &str) -> Option<usize> {
        self.categories.iter().position(|c| c == category)
    }

    /// Whether an OK-status message of `category` would reach the host, so
    /// a model can skip formatting expensive messages.
    pub fn debug_enabled(&self, category: &str) -> bool {
        self.callback.is_some()
            && self.debug
            && self.index(category).is_some_and(|i| self.enabled[i])
    }

    /// Whether a message of this status and category would reach the host.
    pub fn would_log(&self, status: Status, category: &str) -> bool {
        if self.callback.is_none() {
            return false;
        }
        match status {
            Status::Warning | Status::Discard | Status::Error | Status::Fatal => {
                // Undeclared categories are still passed on for problems.
                self.index(category).is_none_or(|i| self.enabled[i])
            }
            Status::Ok | Status::Pending => self.debug_enabled(category),
        }
    }

    /// Log `msg` with `status` under `category` (see the module rules).
    pub fn log(&self, status: Status, category: &str, msg: &str) {
        if !self.would_log(status, category) {
            return;
        }
        let Some(cb) = self.callback else { return };
        let category = c_string(category);
        let message = c_string(&escape_message(msg));
        // SAFETY: `cb` is the host's logger; all strings are valid
        // NUL-terminated strings that outlive the call, and the escaped
        // message contains no conversion specifications, so no variadic
        // arguments are read.
        unsafe {
            cb(
                self.env,
                self.instance_name.as_ptr(),
                status as c_int,
                category.as_ptr(),
                message.as_ptr(),
            );
        }
    }

    /// An event message (status OK, category `logEvents`).
    pub fn event(&self, msg: &str) {
        self.log(Status::Ok, LOG_EVENTS, msg);
    }

    /// A solver message (status OK, category `logSolver`).
    pub fn solver(&self, msg: &str) {
        self.log(Status::Ok, LOG_SOLVER, msg);
    }

    /// A warning (status Warning, category `logStatusWarning`, always passed).
    pub fn warning(&self, msg: &str) {
        self.log(Status::Warning, LOG_STATUS_WARNING, msg);
    }

    /// An error (status Error, category `logStatusError`, always passed).
    pub fn error(&self, msg: &str) {
        self.log(Status::Error, LOG_STATUS_ERROR, msg);
    }

    /// A fatal error (status Fatal, category `logStatusError`, always passed).
    pub fn fatal(&self, msg: &str) {
        self.log(Status::Fatal, LOG_STATUS_ERROR, msg);
    }

    /// A discard reason (status Discard, category `logStatusWarning`).
    pub fn discard(&self, msg: &str) {
        self.log(Status::Discard, LOG_STATUS_WARNING, msg);
    }

    /// `fmi2SetDebugLogging` semantics:
    /// - `on`, no categories: debug on, every category enabled;
    /// - `off`, no categories: debug off; status categories stay enabled so
    ///   errors and warnings still reach the host;
    /// - `on`, categories: debug on, exactly the listed non-status categories
    ///   enabled (listed status categories are enabled too);
    /// - `off`, categories: the listed categories disabled.
    ///
    /// An unknown category is an error naming it and the declared ones; the
    /// settings are then unchanged.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        let mut idx = Vec::with_capacity(categories.len());
        for c in categories {
            match self.index(c) {
                Some(i) => idx.push(i),
                None => {
                    return Err(format!(
                        "fmi2SetDebugLogging: unknown log category \"{c}\"; declared categories are: {}",
                        self.categories.join(", ")
                    ))
                }
            }
        }
        if idx.is_empty() {
            self.debug = on;
            for (e, name) in self.enabled.iter_mut().zip(&self.categories) {
                *e = on || is_status_category(name);
            }
        } else if on {
            self.debug = true;
            for (i, name) in self.categories.iter().enumerate() {
                if !is_status_category(name) {
                    self.enabled[i] = false;
                }
            }
            for i in idx {
                self.enabled[i] = true;
            }
        } else {
            for i in idx {
                self.enabled[i] = false;
            }
            self.debug = self
                .categories
                .iter()
                .zip(&self.enabled)
                .any(|(n, e)| *e && !is_status_category(n));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaping() {
        assert_eq!(escape_message("100% #1"), "100%% ##1");
        assert_eq!(escape_message("a\0b"), "a\\0b");
    }

    #[test]
    fn debug_settings() {
        let mut l = Logger::new(None, std::ptr::null_mut(), "x", &[], false);
        assert!(!l.debug_logging());
        assert!(l.set_debug_logging(true, &["logNope"]).is_err());
        assert!(!l.debug_logging());
        l.set_debug_logging(true, &["logEvents"]).unwrap();
        assert!(l.debug_logging());
        // No callback: nothing would reach a host.
        assert!(!l.debug_enabled("logEvents"));
        l.set_debug_logging(false, &["logEvents"]).unwrap();
        assert!(!l.debug_logging());
    }
}
