//! tether-network: networks of tethers, points and bodies.
//!
//! - [`matrix`]: the Newton matrix of a network (block-tridiagonal chains
//!   bordered by junctions, reels and attitudes) and its factorisation by
//!   block Thomas and a Schur complement on the border;
//! - [`network`]: a network as a second-order system for the integrators
//!   (lumped masses, each segment on its material's tension law).
//!
//! The network file and the plan of the state's blocks are the topology
//! crate's (`crates/topology`; docs/network-file.md,
//! docs/network-layout.md).

// Numerical kernels index several parallel arrays by the same index.
#![allow(clippy::needless_range_loop)]

pub mod matrix;
pub mod network;
