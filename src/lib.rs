//! tether-fmu: the model of an extensible, massive tether between two end
//! bodies in orbit, as a co-simulation unit.
//!
//! - [`model`]: the physics (knows nothing of FMI) and [`solver`]: the
//!   integrators (know nothing of tethers), both from the tether-model
//!   crate (`crates/model`);
//! - [`interface`]: the variable table and the [`fmu_core::Model`] that
//!   runs a simulation behind it;
//! - [`analysis`]: the linear analysis (modes, the state-space model).
//!
//! The crate depends on the generic core (`fmu-core`) and the model alone. The FMU's
//! binaries are built by the face crates (`crates/fmus/fmi2-tether`,
//! `crates/fmus/fmi3-tether`: the FMI 2.0 and 3.0 C ABIs of `crates/fmi2`
//! and `crates/fmi3`, which with `crates/fmi-abi` own all `unsafe` code);
//! the packer (`crates/packer`) writes their model descriptions,
//! documentation and archives. The physics is stated in docs/physics.md,
//! the interface contract in docs/interface.md.

// Numerical kernels index several parallel arrays (nodes, masses, stages)
// by the same index; iterator zips would hide the structure of the equations.
#![allow(clippy::needless_range_loop)]

pub mod analysis;
pub mod interface;
pub use tether_model::{model, solver};

/// The tether as a co-simulation unit.
pub type Fmu = fmu_core::Component<interface::Tether>;
