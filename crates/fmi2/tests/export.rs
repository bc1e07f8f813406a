//! `export_fmi2!` expands in a test crate and its symbols work end to end.

mod common;

use std::ffi::{c_int, CStr, CString};
use std::ptr::null_mut;

use common::*;
use fmi2::types::*;

fmi2::export_fmi2!(common::Mock);

// The unmangled C symbols, resolved by the linker like a host's dlsym would.
extern "C" {
    #[link_name = "fmi2GetVersion"]
    fn c_get_version() -> *const std::ffi::c_char;
    #[link_name = "fmi2DoStep"]
    fn c_do_step(c: fmi2Component, t: f64, h: f64, no_set: fmi2Boolean) -> Status;
}

#[test]
fn exported_symbols_drive_an_instance() {
    use __fmi2_exports::*;
    assert_eq!(
        unsafe { CStr::from_ptr(fmi2GetVersion()) }
            .to_str()
            .unwrap(),
        "2.0"
    );
    assert_eq!(
        unsafe { CStr::from_ptr(c_get_version()) }.to_str().unwrap(),
        "2.0"
    );
    assert_eq!(
        unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) }
            .to_str()
            .unwrap(),
        "default"
    );
    let sink = Sink::default();
    let cb = callbacks(&sink, true);
    let name = CString::new("exported").unwrap();
    let guid = CString::new(guid()).unwrap();
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Status::Ok);
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), Status::Ok);
        assert_eq!(c_do_step(c, 0.5, 0.5, 1), Status::Ok);
        let mut x = [0.0; 2];
        assert_eq!(
            fmi2GetReal(c, [VR_X, VR_V].as_ptr(), 2, x.as_mut_ptr()),
            Status::Ok
        );
        assert!(x[0] != 0.1 && x[1] != 0.0);
        let mut st: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut st), Status::Ok);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, st, &mut size), Status::Ok);
        assert!(size > 0);
        assert_eq!(fmi2FreeFMUstate(c, &mut st), Status::Ok);
        let mut b: c_int = 1;
        assert_eq!(fmi2GetBooleanStatus(c, FMI2_TERMINATED, &mut b), Status::Ok);
        assert_eq!(b, 0);
        assert_eq!(fmi2Terminate(c), Status::Ok);
        fmi2FreeInstance(c);
    }
    assert!(sink.lines.lock().unwrap().is_empty());
}

#[test]
fn every_symbol_is_listed() {
    assert_eq!(fmi2::EXPORTED_SYMBOLS.len(), 34);
    let set: std::collections::HashSet<_> = fmi2::EXPORTED_SYMBOLS.iter().collect();
    assert_eq!(set.len(), 34);
}
