//! reel-controller: `ReelController.fmu`, a co-simulation unit of a
//! Rupp-type deployment/retrieval controller for `Tether.fmu`
//! (docs/physics.md section 8).
//!
//! - [`law`]: the law and the nominal program's model (knows nothing of FMI);
//! - [`params`]: the parameters and inputs, in SI units;
//! - [`interface`]: the variable table and the [`fmu_core::Model`] behind
//!   it.
//!
//! The crate depends on `fmu-core` alone. Its FMU binaries are built by
//! the face crates (`crates/fmus/fmi2-reel-controller`,
//! `crates/fmus/fmi3-reel-controller`: the FMI 2.0 and 3.0 C ABIs of
//! `crates/fmi2` and `crates/fmi3`, which with `crates/fmi-abi` own all
//! `unsafe` code).

pub mod interface;
pub mod law;
pub mod params;

/// The controller as a co-simulation unit.
pub type Fmu = fmu_core::Component<interface::ReelController>;
