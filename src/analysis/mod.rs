//! Linear analysis of the tether about its current state: the state
//! matrix of the simulated equations ([`linear`]) and its modes
//! ([`modes`]), the subject of seed 001 (PHYSICS.md section 9).

pub mod linear;
pub mod modes;
