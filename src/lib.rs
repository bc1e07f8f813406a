//! tether-fmu: the model of an extensible, massive tether between two end
//! bodies in orbit, as a co-simulation unit.
//!
//! - [`model`]: the physics (knows nothing of FMI);
//! - [`solver`]: the integrators (know nothing of tethers);
//! - [`interface`]: the variable table and the [`fmu_core::Model`] that
//!   runs a simulation behind it.
//!
//! The crate depends on the generic core (`fmu-core`) alone. The FMU's
//! binary is built by a face crate (`crates/fmus/fmi2-tether`: the FMI 2.0
//! C ABI of `crates/fmi2`, which owns all `unsafe` code); the packer
//! (`crates/packer`) writes its model description, documentation and
//! archive.

// Numerical kernels index several parallel arrays (nodes, masses, stages)
// by the same index; iterator zips would hide the structure of the equations.
#![allow(clippy::needless_range_loop)]

pub mod analysis;
pub mod interface;
pub mod model;
pub mod solver;

/// The tether as a co-simulation unit.
pub type Fmu = fmu_core::Component<interface::Tether>;
