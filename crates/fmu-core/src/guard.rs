//! The panic guard: no panic ever unwinds into the host.
//!
//! Since Rust 1.81 a panic that reaches an `extern "C"` boundary aborts the
//! host process. Every FMI entry point runs its body through [`guarded`],
//! which turns a panic into a message the face reports as a fatal error.

use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The text of a panic payload.
pub fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_owned()
    }
}

/// Run `body`; a panic becomes `Err(message)`.
///
/// The state `body` touched may be inconsistent after a panic: the caller
/// must treat the instance as unusable (FMI's Fatal state).
pub fn guarded<T>(body: impl FnOnce() -> T) -> Result<T, String> {
    catch_unwind(AssertUnwindSafe(body)).map_err(|p| panic_message(&*p))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panics_become_messages() {
        assert_eq!(guarded(|| 3), Ok(3));
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let e = guarded(|| -> u8 { panic!("boom {}", 7) });
        let s = guarded(|| -> u8 { std::panic::panic_any(5u32) });
        std::panic::set_hook(hook);
        assert_eq!(e, Err("boom 7".to_owned()));
        assert_eq!(s, Err("unknown panic payload".to_owned()));
    }
}
