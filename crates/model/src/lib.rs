//! tether-model: the physics of an extensible, massive tether between two
//! end bodies in orbit, and the integrators that run it.
//!
//! - [`model`]: the physics (knows nothing of FMI);
//! - [`solver`]: the integrators (know nothing of tethers).
//!
//! The FMU's variable table and the linear analysis are the tether-fmu
//! crate's (the repository's root), which re-exports both modules. The
//! physics is stated in docs/physics.md.

// Numerical kernels index several parallel arrays (nodes, masses, stages)
// by the same index; iterator zips would hide the structure of the equations.
#![allow(clippy::needless_range_loop)]

pub mod model;
pub mod solver;
