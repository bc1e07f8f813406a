//! The physics of the tether system, knowing nothing of FMI.
//!
//! - [`params`]: the parameters grouped by concern, with units and
//!   defaults (their names, supported ranges and the checks of their
//!   relations are the FMU's variable table's, `tether_fmu::interface`);
//! - [`end`]: the two ends of the tether, and data per end;
//! - [`gravity`]: central (with J2) and uniform gravity;
//! - [`environment`]: atmosphere and drag, magnetic field and the
//!   electrodynamic force;
//! - [`orbit`]: Kepler orbits, the reference trajectory of the state;
//! - [`frame`]: the reference frame of the state and its cache;
//! - [`tether`]: the tension law of a segment;
//! - [`system`]: the lumped-mass equations of motion (by concern: layout,
//!   masses, segments, slack switching, forces, Jacobian);
//! - [`error_norm`]: the scales of the integrator's error norm;
//! - [`init`]: the initial state;
//! - [`reel`]: the reel's limits on a step, its payout, node insertion and
//!   removal;
//! - [`rebase`]: re-basing the reference orbit and the attitudes;
//! - [`events`]: what happens between the integrator's steps (reel, break,
//!   remeshing, re-basing);
//! - [`outputs`]: derived quantities;
//! - [`simulation`]: one run and its saved state.

pub mod end;
pub mod environment;
pub mod error_norm;
pub mod events;
pub mod exact_jacobian;
pub mod frame;
pub mod gravity;
pub mod init;
pub mod inputs;
pub mod orbit;
pub mod outputs;
pub mod params;
pub mod problem;
pub mod rebase;
pub mod reel;
#[cfg(test)]
mod reel_tests;
pub mod rigid_body;
pub mod simulation;
pub mod system;
pub mod tether;

pub use end::{End, Ends};
pub use params::Params;
pub use simulation::Simulation;
