//! What the FMI faces' C ABIs share, whatever the FMI version.
//!
//! Each face (`fmi2`, `fmi3`) keeps its own C types, state machine and
//! function table; the pieces below are the same in both, and hold the
//! unsafe code both need to read what a host passes:
//!
//! - [`exports`]: the expansions of a face's table of C functions;
//! - [`host`]: arrays and strings from host pointers, checked for NULL and
//!   impossible lengths;
//! - [`instance`]: the instance both faces share, generic over a [`instance::Face`]
//!   (status, state, masks, lookup), and the guard every C function runs in;
//! - [`tag`]: the tag that marks a live instance behind an opaque pointer;
//! - [`fmu_states`]: the FMU states an instance hands out, and the frame
//!   of their serialized bytes;
//! - [`value_refs`]: value reference to variable, with the messages of a
//!   failed lookup;
//! - [`step`]: the checks of a communication step's arguments;
//! - [`token`]: the once-per-process memo of the GUID or instantiation
//!   token.

#![warn(missing_docs)]

pub mod exports;
pub mod fmu_states;
pub mod host;
pub mod instance;
pub mod step;
pub mod tag;
pub mod token;
pub mod value_refs;
