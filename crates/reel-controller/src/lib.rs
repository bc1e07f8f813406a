//! reel-controller: `ReelController.fmu`, an FMI 2.0 co-simulation unit of a
//! Rupp-type deployment/retrieval controller for `Tether.fmu`
//! (PHYSICS.md section 8).
//!
//! - [`law`]: the law and the nominal program's model (knows nothing of FMI);
//! - [`params`]: the parameters with units, defaults and ranges;
//! - [`slave`]: the adapter to the generic FMI layer of the `fmi2` crate,
//!   which owns the C ABI and all `unsafe` code;
//! - [`documentation`]: the README table and the FMU's HTML page.

pub mod documentation;
pub mod law;
pub mod params;
pub mod slave;

fmi2::export_fmi2!(slave::ReelController);
