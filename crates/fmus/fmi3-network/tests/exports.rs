//! The binary (`libnetwork_fmi3`) exports exactly the functions of its
//! face's table, `fmi3::exports::EXPORTED_SYMBOLS` (../exports_test.rs).

/// The cdylib's name.
const LIB: &str = "network_fmi3";
/// The face's function names.
const SYMBOLS: &[&str] = fmi3::exports::EXPORTED_SYMBOLS;

include!("../../exports_test.rs");
