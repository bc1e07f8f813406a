//! The binary (`libnetwork_fmi2`) exports exactly the functions of its
//! face's table, `fmi2::EXPORTED_SYMBOLS` (../exports_test.rs).

/// The cdylib's name.
const LIB: &str = "network_fmi2";
/// The face's function names.
const SYMBOLS: &[&str] = fmi2::EXPORTED_SYMBOLS;

include!("../../exports_test.rs");
