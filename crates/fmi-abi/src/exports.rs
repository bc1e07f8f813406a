//! The two expansions of a face's function table: the `#[no_mangle]
//! extern "C"` functions ([`extern_functions!`](crate::extern_functions))
//! and the list of their names ([`symbol_names!`](crate::symbol_names)).
//!
//! Each face (`fmi2`, `fmi3`) writes every C function of its header once,
//! in one `macro_rules!` table (`fmi2::function_table!`,
//! `fmi3::function_table!`), as
//!
//! ```text
//! /// `fmi3Reset`.
//! unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> Status {
//!     unsafe { $crate::ffi::lifecycle::reset::<M>(instance) }
//! }
//! ```
//!
//! (`safe extern "C" fn` for a function without pointer arguments). The
//! table hands its entries to one of the two macros here: the face's
//! export macro (`export_fmi3!`) expands them into the exported functions
//! for a model type `M`, and the face crate expands the same table into
//! its `EXPORTED_SYMBOLS`. A function added to the table is therefore both
//! exported and listed; the tests of `crates/fmus/*` check that the built
//! binary exports exactly that list.

/// The `#[no_mangle] extern "C"` functions of a face's table, for the model
/// type in brackets (named `M` in the bodies).
#[macro_export]
macro_rules! extern_functions {
    ([$model:ty]
     $(
         $(#[$doc:meta])*
         $safety:ident extern "C" fn $name:ident ($($arg:ident : $ty:ty),* $(,)?)
             $(-> $ret:ty)? $body:block
     )*
    ) => {
        /// The model type behind the exported functions.
        type M = $model;
        $(
            $crate::extern_function! {
                $safety [$(#[$doc])*] $name ($($arg: $ty),*) ($(-> $ret)?) $body
            }
        )*
    };
}

/// One function of [`extern_functions!`](crate::extern_functions):
/// `unsafe` or `safe`.
#[doc(hidden)]
#[macro_export]
macro_rules! extern_function {
    (unsafe [$($doc:tt)*] $name:ident ($($arg:ident : $ty:ty),*) ($($ret:tt)*) $body:block) => {
        $($doc)*
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name($($arg: $ty),*) $($ret)* $body
    };
    (safe [$($doc:tt)*] $name:ident ($($arg:ident : $ty:ty),*) ($($ret:tt)*) $body:block) => {
        $($doc)*
        #[unsafe(no_mangle)]
        pub extern "C" fn $name($($arg: $ty),*) $($ret)* $body
    };
}

/// `pub const EXPORTED_SYMBOLS: &[&str]`: the names of the functions of a
/// face's table, in its order (the bracket is empty).
#[macro_export]
macro_rules! symbol_names {
    ([]
     $(
         $(#[$doc:meta])*
         $safety:ident extern "C" fn $name:ident ($($arg:ident : $ty:ty),* $(,)?)
             $(-> $ret:ty)? $body:block
     )*
    ) => {
        /// The names of every function the face's export macro emits, from
        /// the same table (the built binaries' exports are checked against
        /// it).
        pub const EXPORTED_SYMBOLS: &[&str] = &[$(stringify!($name)),*];
    };
}
