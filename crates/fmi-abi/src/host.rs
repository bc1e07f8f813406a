//! Arrays and strings from host pointers.
//!
//! A host may pass NULL where it passes no elements, and may pass garbage
//! where the standard says it must not: every reader checks what it can
//! (NULL with a non-zero count, a count no array can have) and logs the
//! function and argument before refusing.

use std::ffi::{c_char, CStr, CString};

use fmu_core::Logger;

/// Why a count cannot describe an array of `T`.
fn impossible_length<T>(n: usize) -> bool {
    n > isize::MAX as usize / std::mem::size_of::<T>().max(1)
}

/// A slice over a host array; `None` (logged as `func: argument what ...`)
/// for NULL with `n > 0` or an impossible length. Any pointer gives the
/// empty slice for `n == 0`.
///
/// # Safety
/// When non-NULL and `n > 0`, `p` must point to `n` valid elements that
/// outlive `'a` and are not written while the slice lives.
pub unsafe fn slice<'a, T>(
    log: &Logger,
    func: &str,
    what: &str,
    p: *const T,
    n: usize,
) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if p.is_null() {
        log.error(&format!("{func}: argument {what} is NULL (n = {n})"));
        return None;
    }
    if impossible_length::<T>(n) {
        log.error(&format!("{func}: impossible array length {n}"));
        return None;
    }
    // SAFETY: non-NULL, length checked; validity is the host's contract.
    Some(unsafe { std::slice::from_raw_parts(p, n) })
}

/// Mutable counterpart of [`slice`].
///
/// # Safety
/// When non-NULL and `n > 0`, `p` must point to `n` writable elements that
/// outlive `'a` and are not otherwise accessed while the slice lives.
pub unsafe fn slice_mut<'a, T>(
    log: &Logger,
    func: &str,
    what: &str,
    p: *mut T,
    n: usize,
) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if p.is_null() {
        log.error(&format!("{func}: argument {what} is NULL (n = {n})"));
        return None;
    }
    if impossible_length::<T>(n) {
        log.error(&format!("{func}: impossible array length {n}"));
        return None;
    }
    // SAFETY: non-NULL, length checked; validity is the host's contract.
    Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A host string, lossily decoded from UTF-8; `None` for NULL.
///
/// # Safety
/// When non-NULL, `p` must be a NUL-terminated string.
pub unsafe fn string(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: NUL-terminated by the caller's contract.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

/// A C string of `s` for the host, NUL bytes written as `\0`.
pub fn c_string(s: &str) -> CString {
    // After replacing NULs the conversion cannot fail.
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}

/// Where a writer puts the pointer of each C string it hands out: they stay
/// valid until the next call that clears the store (FMI: the next string
/// getter, a reset or the end of the instance).
#[derive(Debug, Default)]
pub struct StringStore(Vec<CString>);

impl StringStore {
    /// Forget the strings handed out so far.
    pub fn clear(&mut self) {
        self.0.clear();
    }

    /// Keep a C string of `s` and return its pointer.
    pub fn keep(&mut self, s: &str) -> *const c_char {
        let cs = c_string(s);
        let p = cs.as_ptr();
        // Moving the CString does not move its heap buffer.
        self.0.push(cs);
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn null_and_impossible_arrays_are_refused() {
        let log = Logger::null();
        let data = [1.0f64, 2.0];
        // SAFETY: NULL, or a live local array of the given length.
        unsafe {
            assert_eq!(
                slice::<f64>(&log, "f", "x", std::ptr::null(), 0),
                Some(&[][..])
            );
            assert_eq!(slice::<f64>(&log, "f", "x", std::ptr::null(), 1), None);
            assert_eq!(slice(&log, "f", "x", data.as_ptr(), usize::MAX), None);
            assert_eq!(slice(&log, "f", "x", data.as_ptr(), 2), Some(&data[..]));
            assert_eq!(string(std::ptr::null()), None);
            assert_eq!(string(c"a".as_ptr()).as_deref(), Some("a"));
        }
    }

    #[test]
    fn kept_strings_survive_further_strings() {
        let mut store = StringStore::default();
        let a = store.keep("a\0b");
        for i in 0..100 {
            store.keep(&i.to_string());
        }
        // SAFETY: `a` is kept alive by `store`.
        assert_eq!(unsafe { CStr::from_ptr(a) }.to_str(), Ok("a\\0b"));
    }
}
