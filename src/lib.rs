//! tether-fmu: an FMI 2.0 co-simulation unit of an extensible, massive tether
//! between two end bodies in orbit.
//!
//! - [`model`]: the physics (knows nothing of FMI);
//! - [`solver`]: the integrators (know nothing of tethers);
//! - [`slave`]: the adapter from the model to the generic FMI layer of the
//!   `fmi2` crate, which owns the C ABI and all `unsafe` code;
//! - [`documentation`]: the README table and the FMU's HTML page, generated
//!   from the variable table.

// Numerical kernels index several parallel arrays (nodes, masses, stages)
// by the same index; iterator zips would hide the structure of the equations.
#![allow(clippy::needless_range_loop)]

pub mod documentation;
pub mod model;
pub mod slave;
pub mod solver;

fmi2::export_fmi2!(slave::TetherSlave);
