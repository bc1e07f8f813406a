//! The FMI 3.0 co-simulation face (issue 15), growing beside the FMI 2.0
//! one (`fmi2`) on the same generic core (`fmu-core`).
//!
//! So far: the FMI 3.0 `modelDescription.xml` of a [`ModelInfo`] ([`xml`]),
//! with its instantiation token, and the C types of the API ([`types`]).
//! The C functions, the state machine and the arrays come next; the model
//! crates stay untouched.

#![warn(missing_docs)]

pub mod types;
pub mod xml;

pub use fmu_core::variables::ModelInfo;
