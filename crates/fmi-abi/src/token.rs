//! The once-per-process memo of an FMU's GUID (FMI 2.0) or instantiation
//! token (FMI 3.0): a hash of its model description, a constant of the
//! build. Computing it was three quarters of an instantiation's cost.

use std::sync::OnceLock;

/// Length of a token as `fmu_xml` writes it: `{8-4-4-4-12}`.
const TOKEN_LEN: usize = 38;

/// A memo for a `static`. It holds the bytes inline, not on the heap, so
/// that a host that unloads the library (dlclose) loses no allocation to a
/// static that is never dropped (valgrind's memcheck of 1000 life cycles
/// reports one).
pub struct TokenMemo(OnceLock<Option<[u8; TOKEN_LEN]>>);

impl TokenMemo {
    /// An empty memo.
    pub const fn new() -> Self {
        Self(OnceLock::new())
    }

    /// The token: from the memo, or computed by `compute` and kept.
    pub fn get(&self, compute: impl Fn() -> String) -> String {
        let kept = self.0.get_or_init(|| compute().as_bytes().try_into().ok());
        match kept.and_then(|b| std::str::from_utf8(&b).ok().map(str::to_owned)) {
            Some(t) => t,
            // Not of the usual shape (never, by construction): no memo.
            None => compute(),
        }
    }
}

impl Default for TokenMemo {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn computed_once_and_kept() {
        let memo = TokenMemo::new();
        let token = "{01234567-89ab-cdef-0123-456789abcdef}";
        assert_eq!(memo.get(|| token.to_owned()), token);
        assert_eq!(memo.get(|| "other".to_owned()), token);
        let odd = TokenMemo::new();
        assert_eq!(odd.get(|| "short".to_owned()), "short");
    }
}
