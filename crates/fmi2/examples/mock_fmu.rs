//! The test mock as a real FMU binary: `cargo build -p fmi2 --example
//! mock_fmu` gives `libmock_fmu.so`; `cargo run -p fmi2 --example pack_mock
//! -- <that .so> Mock.fmu` packages it (for fmpy / fmutool checks).

#[path = "../tests/common/mod.rs"]
mod common;

fmi2::export_fmi2!(crate::common::Mock);
