//! The FMI 3.0 co-simulation face, beside the FMI 2.0 one (`fmi2`) on the
//! same generic core (`fmu-core`); the model crates are the same.
//!
//! [`export_fmi3!`] emits every function of `fmi3Functions.h` for a type
//! implementing [`fmu_core::CoSimulation`] (normally
//! `fmu_core::Component<Model>`) in a `cdylib`. This crate holds only what
//! is FMI 3.0: the C types ([`types`]), the table of exported functions
//! ([`exports`]), the state machine ([`state`]), what the shared skeleton
//! needs of FMI 3.0 ([`instance`]: `Access`, `Options`, `Fmi3`), the C
//! functions ([`ffi`]), the host logger ([`logger`]) and the FMI 3.0
//! `modelDescription.xml` with its instantiation token ([`xml`]). What
//! both faces' C ABIs share is in `fmi-abi`: the instance and the guard
//! every C function runs in (`fmi_abi::instance`, generic over
//! `fmi_abi::instance::Face`), the expansions of the export table, host
//! arrays and strings, FMU states.
//!
//! ```ignore
//! // in the cdylib's lib.rs
//! fmi3::export_fmi3!(fmu_core::Component<my_crate::MyModel>);
//! ```

#![warn(missing_docs)]

pub mod exports;
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod state;
pub mod types;
pub mod xml;

pub use fmi_abi as abi;
pub use fmu_core::variables::ModelInfo;
pub use state::State;
pub use types::Status;

/// Where an FMI 3.0 archive holds the binary of a platform tuple
/// (`x86_64-linux`, `x86_64-windows`, `aarch64-linux`):
/// `binaries/<tuple>/<model_identifier>.<so|dll>`.
pub fn binary_path(tuple: &str, model_identifier: &str) -> String {
    let ext = if tuple.ends_with("-windows") {
        "dll"
    } else {
        "so"
    };
    format!("binaries/{tuple}/{model_identifier}.{ext}")
}
