//! tether-fmu: an FMI 2.0 co-simulation unit of an extensible, massive tether
//! between two end bodies in orbit.
//!
//! - [`model`]: the physics (knows nothing of FMI);
//! - [`solver`]: the integrators (know nothing of tethers);
//! - [`slave`]: the adapter from the model to the generic FMI layer of the
//!   `fmi2` crate, which owns the C ABI.

pub mod documentation;
pub mod model;
pub mod slave;
pub mod solver;

fmi2::export_fmi2!(slave::TetherSlave);
