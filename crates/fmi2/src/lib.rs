//! The FMI 2.0 co-simulation face.
//!
//! [`export_fmi2!`] emits every FMI 2.0 common and co-simulation C function
//! for a type implementing [`fmu_core::CoSimulation`] (normally
//! `fmu_core::Component<Model>`) in a `cdylib`. This crate holds only what
//! is FMI 2.0, in the layout of `fmi3`: the C types ([`types`]), the table
//! of exported functions ([`exports`]), the C functions with their argument
//! checks ([`ffi`]: `lifecycle`, `values`, `fmu_state`, `step`, `refused`),
//! the state machine and what the shared skeleton needs of FMI 2.0
//! ([`instance`]: `FmiState`, its masks, `Fmi2`), the host logger callback
//! ([`logger`]) and the 2.0 `modelDescription.xml` schema with the GUID
//! ([`xml`]). The instance, the guard every C function runs in and the
//! checks both faces share are `fmi_abi::instance`, generic over
//! `fmi_abi::instance::Face`; everything model-generic (the variable
//! table, units, the logger core, the FMU-state encoding, the panic guard,
//! packaging) is in `fmu-core`. All `unsafe` code of an FMU lives in this
//! crate, `fmi-abi` and the expansion of [`export_fmi2!`].
//!
//! ```ignore
//! // in the cdylib's lib.rs
//! fmi2::export_fmi2!(fmu_core::Component<my_crate::MyModel>);
//! ```

#![warn(missing_docs)]

pub mod exports;
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod types;
pub mod xml;

pub use exports::EXPORTED_SYMBOLS;
pub use fmi_abi as abi;
pub use fmu_core::{cosim, snapshot, variables};
pub use fmu_core::{CoSimulation, Experiment, InstanceContext, StepOutcome};
pub use instance::FmiState;
pub use logger::Logger;
pub use types::Status;
pub use variables::ModelInfo;

/// Where an FMI 2.0 archive holds the Linux 64-bit binary:
/// `binaries/linux64/<model_identifier>.so`.
pub fn linux64_binary_path(model_identifier: &str) -> String {
    format!("binaries/linux64/{model_identifier}.so")
}
