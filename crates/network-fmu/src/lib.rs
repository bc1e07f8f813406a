//! tether-network-fmu: a network of tethers as a co-simulation unit. One
//! generic binary serves every FMU generated from a network file: at
//! instantiation it reads the file from the FMU's resources and builds
//! its variables ([`interface`]) and its model ([`model`]) from it.
//!
//! The binaries are built by the face crates
//! (`crates/fmus/fmi2-network`, `crates/fmus/fmi3-network`); the `tether-network` command
//! (`crates/network-packer`) writes the FMUs (docs/network-fmu.md).

pub mod interface;
pub mod model;

/// A generated network FMU's unit.
pub type Fmu = fmu_core::Component<model::NetworkModel>;
