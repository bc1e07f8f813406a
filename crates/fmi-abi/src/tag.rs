//! The tag that marks a live instance behind the opaque pointer a host
//! passes back (`fmi2Component`, `fmi3Instance`).
//!
//! An instance type is `#[repr(C)]` with a [`Tag`] as its first field. A
//! pointer is taken as an instance only when it is non-NULL, aligned and
//! carries the tag's value; freeing clears the tag, so that a host calling
//! a freed or foreign pointer gets an error rather than a use of whatever
//! is there (as far as reading the first eight bytes allows).

use std::ffi::c_void;

/// The first field of a tagged type.
#[repr(transparent)]
#[derive(Debug)]
pub struct Tag(u64);

impl Tag {
    /// A live tag of value `magic` (eight ASCII bytes by convention).
    pub const fn new(magic: u64) -> Self {
        Tag(magic)
    }

    /// Clear the tag before the memory is released.
    pub fn clear(&mut self) {
        // SAFETY: writing our own field; volatile so that the write is not
        // dropped as dead before the deallocation.
        unsafe { std::ptr::write_volatile(&mut self.0, 0) };
    }
}

/// The `T` behind `p`, if `p` is non-NULL, aligned for `T` and begins with
/// a [`Tag`] of value `magic`.
///
/// # Safety
/// `p` must be NULL or point to at least 8 readable bytes. Every value that
/// carries the tag `magic` must be a live `T` that is `#[repr(C)]` with its
/// [`Tag`] first, and must not be used elsewhere while the result lives.
pub unsafe fn tagged<'a, T>(p: *mut c_void, magic: u64) -> Option<&'a mut T> {
    if p.is_null() || !p.cast::<T>().is_aligned() {
        return None;
    }
    // SAFETY: non-NULL and aligned; readable by the caller's contract.
    let found = unsafe { std::ptr::read_volatile(p as *const u64) };
    if found != magic {
        return None;
    }
    // SAFETY: the tag says this is a live `T` (the caller's contract).
    Some(unsafe { &mut *(p as *mut T) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[repr(C)]
    struct Thing {
        tag: Tag,
        x: u32,
    }

    const MAGIC: u64 = u64::from_le_bytes(*b"TESTTHNG");

    #[test]
    fn only_tagged_pointers_are_taken() {
        let mut t = Thing {
            tag: Tag::new(MAGIC),
            x: 7,
        };
        let p = &mut t as *mut Thing as *mut c_void;
        // SAFETY: `p` points to a live Thing; NULL is allowed.
        unsafe {
            assert_eq!(tagged::<Thing>(p, MAGIC).map(|t| t.x), Some(7));
            assert!(tagged::<Thing>(p, MAGIC + 1).is_none());
            assert!(tagged::<Thing>(std::ptr::null_mut(), MAGIC).is_none());
        }
        t.tag.clear();
        let p = &mut t as *mut Thing as *mut c_void;
        // SAFETY: as above.
        assert!(unsafe { tagged::<Thing>(p, MAGIC) }.is_none());
    }
}
