//! The logger core: categories, filtering and the severity of messages,
//! independent of how an FMI version hands a message to the host.
//!
//! Rules:
//! - Messages of severity Warning, Discard, Error and Fatal are always
//!   passed to the host (when it gave a logger), whatever `loggingOn` says,
//!   unless the host explicitly disabled their category with
//!   `SetDebugLogging(false, ...)` naming it.
//! - Other messages (OK, Pending) are passed only when debug logging is on
//!   and their category is enabled.
//!
//! A face supplies the [`Sink`] that reaches the host's callback (and does
//! the escaping its FMI version needs).

use crate::variables::{LogCategory, LOG_EVENTS, LOG_SOLVER, LOG_STATUS_ERROR, LOG_STATUS_WARNING};

/// The severity of a message, as the FMI status it accompanies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Severity {
    /// Information (status OK).
    Ok,
    /// A warning.
    Warning,
    /// Why a step was discarded.
    Discard,
    /// An error: the call failed.
    Error,
    /// A fatal error: the instance is unusable.
    Fatal,
    /// Pending (FMI 2.0 asynchronous steps; never used here).
    Pending,
}

/// Where messages go: the host's logger callback, seen through a face.
pub trait Sink: Send {
    /// Hand one message to the host.
    fn write(&self, severity: Severity, category: &str, message: &str);
}

/// The logger handed to models.
pub struct Logger {
    sink: Option<Box<dyn Sink>>,
    debug: bool,
    categories: Vec<String>,
    enabled: Vec<bool>,
}

impl std::fmt::Debug for Logger {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Logger")
            .field("sink", &self.sink.is_some())
            .field("debug", &self.debug)
            .field("categories", &self.categories)
            .field("enabled", &self.enabled)
            .finish()
    }
}

/// Whether a category carries status messages (always on by default).
fn is_status_category(name: &str) -> bool {
    name.starts_with("logStatus")
}

impl Logger {
    /// A logger for one instance. `categories` are all declared categories
    /// ([`crate::variables::ModelInfo::all_log_categories`]); with
    /// `logging_on` every category is enabled.
    pub fn new(sink: Option<Box<dyn Sink>>, categories: &[LogCategory], logging_on: bool) -> Self {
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
            sink,
            debug: logging_on,
            categories: names,
            enabled,
        }
    }

    /// A logger that drops everything (no host callback).
    pub fn null() -> Self {
        Logger::new(None, &[], false)
    }

    /// Whether debug logging is on (`loggingOn` / `SetDebugLogging`).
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

    /// Whether an OK-severity message of `category` would reach the host,
    /// so a model can skip formatting expensive messages.
    pub fn debug_enabled(&self, category: &str) -> bool {
        self.sink.is_some() && self.debug && self.index(category).is_some_and(|i| self.enabled[i])
    }

    /// Whether a message of this severity and category would reach the host.
    pub fn would_log(&self, severity: Severity, category: &str) -> bool {
        if self.sink.is_none() {
            return false;
        }
        match severity {
            Severity::Warning | Severity::Discard | Severity::Error | Severity::Fatal => {
                // Undeclared categories are still passed on for problems.
                self.index(category).is_none_or(|i| self.enabled[i])
            }
            Severity::Ok | Severity::Pending => self.debug_enabled(category),
        }
    }

    /// Log `msg` with `severity` under `category` (see the module rules).
    pub fn log(&self, severity: Severity, category: &str, msg: &str) {
        if !self.would_log(severity, category) {
            return;
        }
        if let Some(sink) = &self.sink {
            sink.write(severity, category, msg);
        }
    }

    /// An event message (OK, category `logEvents`).
    pub fn event(&self, msg: &str) {
        self.log(Severity::Ok, LOG_EVENTS, msg);
    }

    /// A solver message (OK, category `logSolver`).
    pub fn solver(&self, msg: &str) {
        self.log(Severity::Ok, LOG_SOLVER, msg);
    }

    /// A warning (category `logStatusWarning`, always passed).
    pub fn warning(&self, msg: &str) {
        self.log(Severity::Warning, LOG_STATUS_WARNING, msg);
    }

    /// An error (category `logStatusError`, always passed).
    pub fn error(&self, msg: &str) {
        self.log(Severity::Error, LOG_STATUS_ERROR, msg);
    }

    /// A fatal error (category `logStatusError`, always passed).
    pub fn fatal(&self, msg: &str) {
        self.log(Severity::Fatal, LOG_STATUS_ERROR, msg);
    }

    /// A discard reason (category `logStatusWarning`).
    pub fn discard(&self, msg: &str) {
        self.log(Severity::Discard, LOG_STATUS_WARNING, msg);
    }

    /// `SetDebugLogging` semantics (FMI 2.0 and 3.0 alike):
    /// - `on`, no categories: debug on, every category enabled;
    /// - `off`, no categories: debug off; status categories stay enabled so
    ///   errors and warnings still reach the host;
    /// - `on`, categories: debug on, exactly the listed non-status categories
    ///   enabled (listed status categories are enabled too);
    /// - `off`, categories: the listed categories disabled.
    ///
    /// An unknown category is an error naming it and the declared ones; the
    /// settings are then unchanged. `function` names the FMI function in
    /// the message.
    pub fn set_debug_logging(
        &mut self,
        function: &str,
        on: bool,
        categories: &[&str],
    ) -> Result<(), String> {
        let mut idx = Vec::with_capacity(categories.len());
        for c in categories {
            match self.index(c) {
                Some(i) => idx.push(i),
                None => {
                    return Err(format!(
                        "{function}: unknown log category \"{c}\"; declared categories are: {}",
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
    use std::sync::{Arc, Mutex};

    struct Recorder(Arc<Mutex<Vec<(Severity, String, String)>>>);
    impl Sink for Recorder {
        fn write(&self, severity: Severity, category: &str, message: &str) {
            if let Ok(mut v) = self.0.lock() {
                v.push((severity, category.to_owned(), message.to_owned()));
            }
        }
    }

    #[test]
    fn debug_settings() {
        let mut l = Logger::new(None, &[], false);
        assert!(!l.debug_logging());
        let e = l
            .set_debug_logging("fmi2SetDebugLogging", true, &["logNope"])
            .unwrap_err();
        assert!(
            e.starts_with("fmi2SetDebugLogging: unknown log category \"logNope\""),
            "{e}"
        );
        assert!(!l.debug_logging());
        l.set_debug_logging("f", true, &["logEvents"]).unwrap();
        assert!(l.debug_logging());
        // No sink: nothing would reach a host.
        assert!(!l.debug_enabled("logEvents"));
        l.set_debug_logging("f", false, &["logEvents"]).unwrap();
        assert!(!l.debug_logging());
    }

    #[test]
    fn problems_always_pass_debug_messages_only_when_enabled() {
        let seen = Arc::new(Mutex::new(Vec::new()));
        let mut l = Logger::new(Some(Box::new(Recorder(seen.clone()))), &[], false);
        l.event("hidden");
        l.warning("w");
        l.error("e");
        l.set_debug_logging("f", true, &["logSolver"]).unwrap();
        l.event("still hidden");
        l.solver("shown");
        l.set_debug_logging("f", false, &["logStatusWarning"])
            .unwrap();
        l.warning("now hidden");
        let got: Vec<String> = seen.lock().unwrap().iter().map(|m| m.2.clone()).collect();
        assert_eq!(got, ["w", "e", "shown"]);
    }
}
