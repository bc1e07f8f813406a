//! The generic FMI functions driven through raw pointers, as a host would.

mod common;

use std::ffi::{c_char, c_int, CStr, CString};
use std::ptr::{null, null_mut};

use common::*;
use fmi2::ffi;
use fmi2::types::*;
use fmi2::CoSimulation;
use fmi2::FmiState;

// ---------------------------------------------------------------- instantiate

#[test]
fn instantiate_checks_arguments() {
    let sink = Sink::default();
    let g = guid();

    let c = try_instantiate(
        &sink,
        Some("a"),
        FMI2_CO_SIMULATION,
        Some("{wrong}"),
        None,
        false,
    );
    assert!(c.is_null());
    let msg = sink.lines.lock().unwrap().last().unwrap().clone();
    assert_eq!(msg.status, Status::Error as c_int);
    assert_eq!(msg.category, "logStatusError");
    assert!(
        msg.message.contains("{wrong}") && msg.message.contains(&g),
        "{msg:?}"
    );

    assert!(try_instantiate(&sink, None, FMI2_CO_SIMULATION, Some(&g), None, false).is_null());
    assert!(sink
        .lines
        .lock()
        .unwrap()
        .last()
        .unwrap()
        .message
        .contains("instanceName is NULL"));

    assert!(try_instantiate(&sink, Some("a"), FMI2_CO_SIMULATION, None, None, false).is_null());
    assert!(sink
        .lines
        .lock()
        .unwrap()
        .last()
        .unwrap()
        .message
        .contains("GUID is NULL"));

    assert!(
        try_instantiate(&sink, Some("a"), FMI2_MODEL_EXCHANGE, Some(&g), None, false).is_null()
    );
    assert!(sink
        .lines
        .lock()
        .unwrap()
        .last()
        .unwrap()
        .message
        .contains("fmi2ModelExchange"));

    let name = CString::new("a").unwrap();
    let gc = CString::new(g.clone()).unwrap();
    let c = unsafe {
        ffi::instantiate::<Mock>(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            gc.as_ptr(),
            null(),
            null(),
            0,
            0,
        )
    };
    assert!(c.is_null(), "NULL functions must be rejected");
}

#[test]
fn resource_locations_never_fail_instantiation() {
    let g = guid();
    for uri in [
        None,
        Some(""),
        Some("file:/tmp/x"),
        Some("file:///tmp/x/"),
        Some("file://localhost/tmp/a%20b"),
    ] {
        let sink = Sink::default();
        let c = try_instantiate(&sink, Some("a"), FMI2_CO_SIMULATION, Some(&g), uri, false);
        assert!(!c.is_null());
        assert!(sink.lines.lock().unwrap().is_empty(), "{uri:?}");
        unsafe { ffi::free_instance::<Mock>(c) };
    }
    for uri in ["http://example.com/r", "garbage", "file:///bad%zz"] {
        let sink = Sink::default();
        let c = try_instantiate(
            &sink,
            Some("a"),
            FMI2_CO_SIMULATION,
            Some(&g),
            Some(uri),
            false,
        );
        assert!(!c.is_null());
        let lines = sink.lines.lock().unwrap().clone();
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert_eq!(lines[0].status, Status::Warning as c_int);
        assert_eq!(lines[0].category, "logStatusWarning");
        unsafe { ffi::free_instance::<Mock>(c) };
    }
}

#[test]
fn null_logger_function_is_tolerated() {
    let sink = Sink::default();
    let cb = callbacks(&sink, false);
    let name = CString::new("quiet").unwrap();
    let g = CString::new(guid()).unwrap();
    let c = unsafe {
        ffi::instantiate::<Mock>(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            g.as_ptr(),
            null(),
            &cb,
            0,
            1,
        )
    };
    assert!(!c.is_null());
    // Errors are dropped silently.
    assert_eq!(
        unsafe { ffi::do_step::<Mock>(c, 0.0, 1.0, 1) },
        Status::Error
    );
    assert_eq!(
        unsafe { ffi::enter_initialization_mode::<Mock>(c) },
        Status::Ok
    );
    unsafe { ffi::free_instance::<Mock>(c) };
}

#[test]
fn invalid_instance_pointers() {
    assert_eq!(
        unsafe { ffi::do_step::<Mock>(null_mut(), 0.0, 1.0, 1) },
        Status::Error
    );
    assert_eq!(unsafe { ffi::reset::<Mock>(null_mut()) }, Status::Error);
    unsafe { ffi::free_instance::<Mock>(null_mut()) };
    // Readable memory that is not an instance.
    let mut garbage = vec![0x5au64; 64];
    let p = garbage.as_mut_ptr() as fmi2Component;
    assert_eq!(
        unsafe { ffi::enter_initialization_mode::<Mock>(p) },
        Status::Error
    );
    let mut x = [0.0];
    assert_eq!(
        unsafe { ffi::get_real::<Mock>(p, [3u32].as_ptr(), 1, x.as_mut_ptr()) },
        Status::Error
    );
    unsafe { ffi::free_instance::<Mock>(p) };
    assert!(garbage.iter().all(|&w| w == 0x5a));
}

// ---------------------------------------------------------------- state machine

#[test]
fn wrong_state_calls_are_errors_and_logged() {
    let h = Host::new(false);
    assert_eq!(h.do_step(0.0, 1.0), Status::Error);
    assert!(
        h.last().contains("fmi2DoStep called in state Instantiated"),
        "{}",
        h.last()
    );
    assert_eq!(h.state(), Some(FmiState::Instantiated));
    assert_eq!(
        unsafe { ffi::exit_initialization_mode::<Mock>(h.c) },
        Status::Error
    );
    assert!(h
        .last()
        .contains("fmi2ExitInitializationMode called in state Instantiated"));
    assert_eq!(h.get_real(&[VR_X]), Err(Status::Error));
    assert!(h
        .last()
        .contains("fmi2GetReal called in state Instantiated"));
    assert_eq!(unsafe { ffi::terminate::<Mock>(h.c) }, Status::Error);
    assert_eq!(h.state(), Some(FmiState::Instantiated));

    // The instance still works normally.
    assert_eq!(h.setup(0.0), Status::Ok);
    assert_eq!(
        unsafe { ffi::enter_initialization_mode::<Mock>(h.c) },
        Status::Ok
    );
    assert_eq!(h.setup(0.0), Status::Error);
    assert!(h
        .last()
        .contains("fmi2SetupExperiment called in state InitializationMode"));
    assert_eq!(
        unsafe { ffi::exit_initialization_mode::<Mock>(h.c) },
        Status::Ok
    );
    assert_eq!(h.state(), Some(FmiState::StepComplete));
    assert_eq!(
        unsafe { ffi::enter_initialization_mode::<Mock>(h.c) },
        Status::Error
    );
    assert!(h.last().contains("called in state StepComplete"));
    assert_eq!(h.do_step(0.0, 0.5), Status::Ok);
    assert_eq!(unsafe { ffi::terminate::<Mock>(h.c) }, Status::Ok);
    assert_eq!(h.state(), Some(FmiState::Terminated));
    assert_eq!(h.do_step(0.5, 0.5), Status::Error);
    assert!(h.last().contains("fmi2DoStep called in state Terminated"));
    // Getters stay allowed after terminate.
    assert!(h.get_real(&[VR_X]).is_ok());
    assert_eq!(unsafe { ffi::reset::<Mock>(h.c) }, Status::Ok);
    assert_eq!(h.state(), Some(FmiState::Instantiated));
}

#[test]
fn exit_initialization_error_sets_error_state() {
    let h = Host::new(false);
    assert_eq!(h.set_real(&[VR_M], &[-1.0]), Status::Ok);
    assert_eq!(
        unsafe { ffi::enter_initialization_mode::<Mock>(h.c) },
        Status::Ok
    );
    assert_eq!(
        unsafe { ffi::exit_initialization_mode::<Mock>(h.c) },
        Status::Error
    );
    assert!(h.last().contains("m = -1 must be > 0"), "{}", h.last());
    assert_eq!(h.lines().last().unwrap().category, "logStatusError");
    assert_eq!(h.state(), Some(FmiState::Error));
    assert_eq!(h.get_real(&[VR_M]).unwrap(), vec![-1.0]);
    assert_eq!(h.do_step(0.0, 1.0), Status::Error);
    assert_eq!(unsafe { ffi::reset::<Mock>(h.c) }, Status::Ok);
    assert_eq!(h.state(), Some(FmiState::Instantiated));
}

// ---------------------------------------------------------------- get / set

#[test]
fn zero_length_and_null_arrays() {
    let h = Host::initialized();
    unsafe {
        assert_eq!(
            ffi::get_real::<Mock>(h.c, null(), 0, null_mut()),
            Status::Ok
        );
        assert_eq!(
            ffi::get_integer::<Mock>(h.c, null(), 0, null_mut()),
            Status::Ok
        );
        assert_eq!(
            ffi::get_boolean::<Mock>(h.c, null(), 0, null_mut()),
            Status::Ok
        );
        assert_eq!(
            ffi::get_string::<Mock>(h.c, null(), 0, null_mut()),
            Status::Ok
        );
        assert_eq!(ffi::set_real::<Mock>(h.c, null(), 0, null()), Status::Ok);
        assert_eq!(ffi::set_integer::<Mock>(h.c, null(), 0, null()), Status::Ok);
        assert_eq!(ffi::set_boolean::<Mock>(h.c, null(), 0, null()), Status::Ok);
        assert_eq!(ffi::set_string::<Mock>(h.c, null(), 0, null()), Status::Ok);
        let mut x = [0.0];
        assert_eq!(
            ffi::get_real::<Mock>(h.c, null(), 1, x.as_mut_ptr()),
            Status::Error
        );
        assert!(h.last().contains("vr[] is NULL"));
        assert_eq!(
            ffi::get_real::<Mock>(h.c, [VR_X].as_ptr(), 1, null_mut()),
            Status::Error
        );
        assert!(h.last().contains("value[] is NULL"));
        assert_eq!(
            ffi::set_real::<Mock>(h.c, [VR_F].as_ptr(), 1, null()),
            Status::Error
        );
        assert_eq!(
            ffi::set_boolean::<Mock>(h.c, null(), 2, [1, 0].as_ptr()),
            Status::Error
        );
    }
    assert_eq!(h.state(), Some(FmiState::StepComplete));
}

#[test]
fn unknown_and_mistyped_value_references() {
    let h = Host::initialized();
    assert_eq!(h.get_real(&[VR_X, 999]), Err(Status::Error));
    assert!(
        h.last()
            .contains("fmi2GetReal: unknown value reference 999"),
        "{}",
        h.last()
    );
    assert_eq!(h.get_real(&[VR_STEPS]), Err(Status::Error));
    assert!(h
        .last()
        .contains("value reference 7 is variable \"steps\" of type Integer, not Real"));
    assert_eq!(h.get_integer(&[VR_X]), Err(Status::Error));
    assert_eq!(h.set_real(&[999], &[1.0]), Status::Error);
    assert!(h
        .last()
        .contains("fmi2SetReal: unknown value reference 999"));
    assert_eq!(h.set_boolean(&[VR_F], &[1]), Status::Error);
    assert!(h.last().contains("\"F\" of type Real, not Boolean"));
    // Enumerations go through the Integer calls.
    assert_eq!(h.get_integer(&[VR_METHOD, VR_NSUB]).unwrap(), vec![1, 10]);
}

#[test]
fn set_rules_per_state() {
    let h = Host::new(false);
    // Instantiated: exact/approx non-constants and inputs.
    assert_eq!(
        h.set_real(&[VR_M, VR_K, VR_F, VR_X0], &[2.0, 8.0, 0.5, 0.2]),
        Status::Ok
    );
    assert_eq!(h.set_integer(&[VR_METHOD, VR_NSUB], &[2, 20]), Status::Ok);
    assert_eq!(h.set_real(&[VR_X], &[1.0]), Status::Error);
    assert!(
        h.last().contains("variable \"x\" (vr 3, causality output, variability continuous) cannot be set in state Instantiated"),
        "{}",
        h.last()
    );
    assert_eq!(h.set_real(&[VR_C0], &[1.0]), Status::Error);
    assert!(h.last().contains("\"c0\""));
    assert_eq!(h.set_real(&[VR_OMEGA], &[1.0]), Status::Error);
    assert!(h.last().contains("\"omega\""));
    // A rejected call sets nothing, even the legal values before the bad one.
    assert_eq!(h.set_real(&[VR_K, VR_X], &[99.0, 1.0]), Status::Error);

    assert_eq!(h.setup(0.0), Status::Ok);
    assert_eq!(
        unsafe { ffi::enter_initialization_mode::<Mock>(h.c) },
        Status::Ok
    );
    assert_eq!(h.get_real(&[VR_K]).unwrap(), vec![8.0]);
    assert_eq!(h.set_real(&[VR_M, VR_F], &[3.0, 0.0]), Status::Ok);
    assert_eq!(h.set_real(&[VR_V], &[1.0]), Status::Error);
    assert!(h
        .last()
        .contains("cannot be set in state InitializationMode"));
    assert_eq!(
        unsafe { ffi::exit_initialization_mode::<Mock>(h.c) },
        Status::Ok
    );

    // StepComplete: inputs and tunable parameters only.
    assert_eq!(h.set_real(&[VR_M], &[1.0]), Status::Error);
    assert!(h.last().contains("variable \"m\" (vr 0, causality parameter, variability fixed) cannot be set in state StepComplete"));
    assert_eq!(h.set_integer(&[VR_METHOD], &[1]), Status::Error);
    assert_eq!(h.set_real(&[VR_K, VR_F], &[5.0, 1.0]), Status::Ok);
    assert_eq!(
        h.get_real(&[VR_M, VR_K, VR_F]).unwrap(),
        vec![3.0, 5.0, 1.0]
    );
}

#[test]
fn model_value_errors_pass_through() {
    let h = Host::initialized();
    assert_eq!(h.set_real(&[VR_F], &[f64::NAN]), Status::Error);
    assert!(h
        .last()
        .contains("fmi2SetReal: value reference 2: NaN is not allowed"));
    assert_eq!(h.state(), Some(FmiState::StepComplete));
}

#[test]
fn booleans_and_strings() {
    let h = Host::new(false);
    assert_eq!(h.set_boolean(&[VR_DAMPED], &[5]), Status::Ok);
    let label = CString::new("spring 100%").unwrap();
    let s =
        unsafe { ffi::set_string::<Mock>(h.c, [VR_LABEL].as_ptr(), 1, [label.as_ptr()].as_ptr()) };
    assert_eq!(s, Status::Ok);
    let s = unsafe {
        ffi::set_string::<Mock>(h.c, [VR_LABEL].as_ptr(), 1, [null::<c_char>()].as_ptr())
    };
    assert_eq!(s, Status::Error);
    let s = unsafe { ffi::set_string::<Mock>(h.c, [77].as_ptr(), 1, [label.as_ptr()].as_ptr()) };
    assert_eq!(s, Status::Error);
    assert!(h.last().contains("unknown value reference 77"));
    assert_eq!(h.setup(0.0), Status::Ok);
    assert_eq!(
        unsafe { ffi::enter_initialization_mode::<Mock>(h.c) },
        Status::Ok
    );
    assert_eq!(h.get_boolean(&[VR_DAMPED, VR_MOVING]).unwrap(), vec![1, 0]);
    let mut out: [fmi2String; 1] = [null()];
    let s = unsafe { ffi::get_string::<Mock>(h.c, [VR_LABEL].as_ptr(), 1, out.as_mut_ptr()) };
    assert_eq!(s, Status::Ok);
    assert_eq!(
        unsafe { CStr::from_ptr(out[0]) }.to_str().unwrap(),
        "spring 100%"
    );
}

// ---------------------------------------------------------------- do step

#[test]
fn do_step_argument_checks_keep_state() {
    let h = Host::initialized();
    for (t, dt) in [
        (0.0, 0.0),
        (0.0, -1.0),
        (0.0, f64::NAN),
        (0.0, f64::INFINITY),
        (f64::NAN, 1.0),
    ] {
        assert_eq!(h.do_step(t, dt), Status::Error, "{t} {dt}");
        assert_eq!(h.state(), Some(FmiState::StepComplete));
    }
    assert_eq!(h.do_step(0.5, 0.1), Status::Error);
    assert!(
        h.last()
            .contains("currentCommunicationPoint = 0.5 (received) differs from the current time 0.0 (expected)"),
        "{}",
        h.last()
    );
    assert_eq!(h.do_step(0.0, 0.1), Status::Ok);
    // Within 1e-9 relative: accepted.
    assert_eq!(h.do_step(0.1 + 1e-12, 0.1), Status::Ok);
    assert_eq!(h.get_integer(&[VR_STEPS]).unwrap(), vec![2]);
    let mut t = 0.0;
    assert_eq!(
        unsafe { ffi::get_real_status::<Mock>(h.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
        Status::Ok
    );
    assert!((t - 0.2).abs() < 1e-9);
}

#[test]
fn do_step_refuses_too_long_steps_and_steps_past_the_stop_time() {
    let h = Host::initialized();
    assert_eq!(h.do_step(0.0, 1e300), Status::Error);
    assert!(h.last().contains("longer than 1e6 s"), "{}", h.last());
    assert_eq!(h.do_step(0.0, 1e6 * (1.0 + 1e-15)), Status::Error);
    assert_eq!(h.state(), Some(FmiState::StepComplete));
    assert_eq!(h.do_step(0.0, 0.5), Status::Ok);
    assert_eq!(h.do_step(0.5, 1e-17), Status::Error);
    assert!(h.last().contains("below the resolution"), "{}", h.last());

    let h = Host::new(false);
    let s = unsafe { ffi::setup_experiment::<Mock>(h.c, 0, 0.0, 0.0, 1, 1.0) };
    assert_eq!(s, Status::Ok);
    assert_eq!(
        unsafe { ffi::enter_initialization_mode::<Mock>(h.c) },
        Status::Ok
    );
    assert_eq!(
        unsafe { ffi::exit_initialization_mode::<Mock>(h.c) },
        Status::Ok
    );
    assert_eq!(h.do_step(0.0, 1.5), Status::Error);
    assert!(h.last().contains("past stopTime = 1.0 s"), "{}", h.last());
    assert_eq!(h.state(), Some(FmiState::StepComplete));
    assert_eq!(h.do_step(0.0, 0.6), Status::Ok);
    // Rounding of the last step (1e-9 relative, fmpy's isclose) is accepted.
    assert_eq!(h.do_step(0.6, 0.4 * (1.0 + 1e-9)), Status::Ok);
    assert_eq!(h.do_step(1.0, 0.1), Status::Error);
}

#[test]
fn setup_experiment_sets_start_time() {
    let h = Host::new(false);
    assert_eq!(h.setup(5.0), Status::Ok);
    assert_eq!(
        unsafe { ffi::enter_initialization_mode::<Mock>(h.c) },
        Status::Ok
    );
    assert_eq!(
        unsafe { ffi::exit_initialization_mode::<Mock>(h.c) },
        Status::Ok
    );
    assert_eq!(h.do_step(0.0, 1.0), Status::Error);
    assert_eq!(h.do_step(5.0, 1.0), Status::Ok);
    let h2 = Host::new(false);
    let s = unsafe { ffi::setup_experiment::<Mock>(h2.c, 1, -1.0, 0.0, 0, 0.0) };
    assert_eq!(s, Status::Error);
    let s = unsafe { ffi::setup_experiment::<Mock>(h2.c, 0, 0.0, 2.0, 1, 1.0) };
    assert_eq!(s, Status::Error);
}

#[test]
fn discard_sets_terminated_and_last_successful_time() {
    let h = Host::initialized();
    assert_eq!(h.set_real(&[VR_DISCARD_AT], &[0.2]), Status::Ok);
    assert_eq!(h.do_step(0.0, 0.1), Status::Ok);
    assert_eq!(h.do_step(0.1, 0.1), Status::Ok);
    h.clear();
    assert_eq!(h.do_step(0.2, 0.1), Status::Discard);
    let l = h.lines().last().unwrap().clone();
    assert_eq!(l.status, Status::Discard as c_int);
    assert!(l.message.contains("mock discard"));
    assert_eq!(h.state(), Some(FmiState::StepFailed));
    let mut b = 0;
    assert_eq!(
        unsafe { ffi::get_boolean_status::<Mock>(h.c, FMI2_TERMINATED, &mut b) },
        Status::Ok
    );
    assert_eq!(b, 1);
    let mut t = -1.0;
    assert_eq!(
        unsafe { ffi::get_real_status::<Mock>(h.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
        Status::Ok
    );
    assert!((t - 0.2).abs() < 1e-12, "{t}");
    assert_eq!(h.do_step(0.2, 0.1), Status::Error);
    assert!(h.get_real(&[VR_X]).is_ok());
    assert_eq!(unsafe { ffi::terminate::<Mock>(h.c) }, Status::Ok);
}

#[test]
fn model_error_in_step_sets_error_state() {
    let h = Host::initialized();
    assert_eq!(h.set_real(&[VR_ERROR_AT], &[0.0]), Status::Ok);
    assert_eq!(h.do_step(0.0, 0.1), Status::Error);
    assert!(h.last().contains("mock error at t = 0"));
    assert_eq!(h.state(), Some(FmiState::Error));
    assert!(h.get_real(&[VR_X]).is_ok());
    assert_eq!(h.set_real(&[VR_F], &[0.0]), Status::Error);
    assert_eq!(h.do_step(0.0, 0.1), Status::Error);
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(h.get_state(&mut st), Status::Ok);
    assert_eq!(h.free_state(&mut st), Status::Ok);
    assert_eq!(unsafe { ffi::reset::<Mock>(h.c) }, Status::Ok);
    assert_eq!(h.state(), Some(FmiState::Instantiated));
    // Reset restores every start value.
    assert_eq!(h.setup(0.0), Status::Ok);
    assert_eq!(
        unsafe { ffi::enter_initialization_mode::<Mock>(h.c) },
        Status::Ok
    );
    assert_eq!(h.get_real(&[VR_ERROR_AT, VR_K]).unwrap(), vec![-1.0, 4.0]);
}

#[test]
fn panic_in_step_is_fatal_not_abort() {
    let h = Host::initialized();
    assert_eq!(h.set_real(&[VR_PANIC_AT], &[0.1]), Status::Ok);
    assert_eq!(h.do_step(0.0, 0.1), Status::Ok);
    assert_eq!(h.do_step(0.1, 0.1), Status::Fatal);
    let l = h.lines().last().unwrap().clone();
    assert_eq!(l.status, Status::Fatal as c_int);
    assert!(
        l.message
            .contains("fmi2DoStep: internal error (panic): mock panic at t = 0.1"),
        "{l:?}"
    );
    assert_eq!(h.state(), Some(FmiState::Fatal));
    assert_eq!(h.get_real(&[VR_X]), Err(Status::Error));
    assert_eq!(unsafe { ffi::reset::<Mock>(h.c) }, Status::Error);
    assert!(h.last().contains("called in state Fatal"));
    // Dropping the host frees the instance.
}

// ---------------------------------------------------------------- FMU state

fn outputs(h: &Host) -> Vec<u64> {
    let mut v: Vec<u64> = h
        .get_real(&[VR_X, VR_V])
        .unwrap()
        .iter()
        .map(|x| x.to_bits())
        .collect();
    v.push(h.get_integer(&[VR_STEPS]).unwrap()[0] as u64);
    v
}

/// The time a host reaches by adding `dt` `n` times.
fn end_time(t0: f64, n: usize, dt: f64) -> f64 {
    (0..n).fold(t0, |t, _| t + dt)
}

fn run(h: &Host, t0: f64, n: usize, dt: f64) -> Vec<Vec<u64>> {
    let mut t = t0;
    let mut out = Vec::new();
    for i in 0..n {
        #[allow(clippy::disallowed_methods)] // a test input, not model code
        let input = (i as f64 * 0.3).sin();
        assert_eq!(h.set_real(&[VR_F], &[input]), Status::Ok);
        assert_eq!(h.do_step(t, dt), Status::Ok);
        t += dt;
        out.push(outputs(h));
    }
    out
}

#[test]
fn fmu_state_round_trip_is_bit_exact() {
    let h = Host::initialized();
    run(&h, 0.0, 7, 0.1);
    let t = end_time(0.0, 7, 0.1);
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(h.get_state(&mut st), Status::Ok);
    assert!(!st.is_null());
    let first = run(&h, t, 10, 0.1);

    assert_eq!(h.set_state(st), Status::Ok);
    assert_eq!(run(&h, t, 10, 0.1), first);

    // Reuse of *FMUstate: same pointer, new content (the state at t2).
    let t2 = end_time(t, 10, 0.1);
    let before = st;
    assert_eq!(h.get_state(&mut st), Status::Ok);
    assert_eq!(st, before);
    let second = run(&h, t2, 5, 0.1);

    // Serialize / deserialize into a second instance of the same FMU.
    let bytes = h.serialize(st).unwrap();
    let h2 = Host::new(false);
    let st2 = h2.deserialize(&bytes).unwrap();
    assert_eq!(h2.set_state(st2), Status::Ok);
    assert_eq!(h2.state(), Some(FmiState::StepComplete));
    assert_eq!(run(&h2, t2, 5, 0.1), second);
    assert_eq!(h2.serialize(st2).unwrap(), bytes);
    assert_eq!(h.set_state(st), Status::Ok);
    assert_eq!(run(&h, t2, 5, 0.1), second);

    let mut st2m = st2;
    assert_eq!(h2.free_state(&mut st2m), Status::Ok);
    assert!(st2m.is_null());
    assert_eq!(h.free_state(&mut st), Status::Ok);
    assert!(st.is_null());
    // Freeing NULL (and a NULL pointer-to-state) is a no-op.
    assert_eq!(h.free_state(&mut st), Status::Ok);
    assert_eq!(
        unsafe { ffi::free_fmu_state::<Mock>(h.c, null_mut()) },
        Status::Ok
    );
}

#[test]
fn corrupted_or_truncated_states_are_rejected() {
    let h = Host::initialized();
    run(&h, 0.0, 3, 0.25);
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(h.get_state(&mut st), Status::Ok);
    let bytes = h.serialize(st).unwrap();
    for n in 0..bytes.len() {
        assert_eq!(
            h.deserialize(&bytes[..n]).err(),
            Some(Status::Error),
            "truncated to {n}"
        );
    }
    for i in 0..bytes.len() {
        let mut b = bytes.clone();
        b[i] ^= 0x01;
        assert_eq!(
            h.deserialize(&b).err(),
            Some(Status::Error),
            "byte {i} flipped"
        );
    }
    let mut longer = bytes.clone();
    longer.push(0);
    assert_eq!(h.deserialize(&longer).err(), Some(Status::Error));
    assert!(h.last().contains("trailing"));
    let mut b = bytes.clone();
    b[3] = b'X';
    assert!(h.deserialize(&b).is_err());
    assert!(h.last().contains("magic"), "{}", h.last());
    let mut b = bytes.clone();
    let n = b.len();
    b[n - 1] ^= 0xff;
    assert!(h.deserialize(&b).is_err());
    assert!(h.last().contains("checksum"), "{}", h.last());

    // Buffer too small.
    let mut small = vec![0u8; bytes.len() - 1];
    let s = unsafe {
        ffi::serialize_fmu_state::<Mock>(h.c, st, small.as_mut_ptr() as *mut fmi2Byte, small.len())
    };
    assert_eq!(s, Status::Error);
    assert!(h.last().contains("too small"));

    // Foreign pointers are never dereferenced as states.
    let mut fake = [0u64; 8];
    let fake_p = fake.as_mut_ptr() as fmi2FMUstate;
    assert_eq!(h.set_state(fake_p), Status::Error);
    assert_eq!(h.set_state(null_mut()), Status::Error);
    let mut fp = fake_p;
    assert_eq!(h.free_state(&mut fp), Status::Error);
    assert_eq!(h.get_state(&mut fp), Status::Error);
    assert_eq!(fake, [0u64; 8]);

    // A state of another instance is not accepted directly.
    let h2 = Host::initialized();
    assert_eq!(h2.set_state(st), Status::Error);

    // The instance is unchanged by the failed calls.
    let before = outputs(&h);
    assert_eq!(h.do_step(end_time(0.0, 3, 0.25), 0.25), Status::Ok);
    assert_ne!(outputs(&h), before);
    assert_eq!(h.set_state(st), Status::Ok);
    assert_eq!(outputs(&h), before);
}

#[test]
fn model_payload_rejection_leaves_instance_unchanged() {
    // A state whose framing is valid but whose model payload the model
    // rejects: built by hand with the public framing of a valid state.
    let h = Host::initialized();
    run(&h, 0.0, 2, 0.5);
    let before = outputs(&h);
    let mut st: fmi2FMUstate = null_mut();
    assert_eq!(h.get_state(&mut st), Status::Ok);
    assert!(h.serialize(st).is_ok());
    // The face's fields (time, terminated, last successful time, state,
    // no experiment) and no model data, sealed in a valid frame.
    let mut payload = Vec::new();
    let mut w = fmi2::snapshot::Writer::new(&mut payload);
    w.f64(1.0);
    w.bool(false);
    w.f64(1.0);
    w.u8(FmiState::StepComplete as u8);
    w.bool(false);
    let b = fmi2::snapshot::seal(&fmi2::instance::STATE_MAGIC, &guid(), &payload);
    assert_eq!(h.deserialize(&b).err(), Some(Status::Error));
    assert!(
        h.last().contains("the model rejected the FMU state"),
        "{}",
        h.last()
    );
    assert_eq!(outputs(&h), before);
}

// ---------------------------------------------------------------- status

#[test]
fn status_functions() {
    let h = Host::new(false);
    let mut st = 0;
    assert_eq!(
        unsafe { ffi::get_status::<Mock>(h.c, FMI2_DO_STEP_STATUS, &mut st) },
        Status::Error
    );
    drop(h);
    let h = Host::initialized();
    assert_eq!(
        unsafe { ffi::get_status::<Mock>(h.c, FMI2_DO_STEP_STATUS, &mut st) },
        Status::Ok
    );
    assert_eq!(st, Status::Ok as c_int);
    assert_eq!(
        unsafe { ffi::get_status::<Mock>(h.c, FMI2_DO_STEP_STATUS, null_mut()) },
        Status::Error
    );
    let mut s: fmi2String = null();
    assert_eq!(
        unsafe { ffi::get_string_status::<Mock>(h.c, FMI2_PENDING_STATUS, &mut s) },
        Status::Discard
    );
    let mut i = 0;
    assert_eq!(
        unsafe { ffi::get_integer_status::<Mock>(h.c, FMI2_DO_STEP_STATUS, &mut i) },
        Status::Discard
    );
    let mut r = 0.0;
    assert_eq!(
        unsafe { ffi::get_real_status::<Mock>(h.c, FMI2_TERMINATED, &mut r) },
        Status::Discard
    );
    let mut b = 7;
    assert_eq!(
        unsafe { ffi::get_boolean_status::<Mock>(h.c, FMI2_TERMINATED, &mut b) },
        Status::Ok
    );
    assert_eq!(b, 0);
    assert_eq!(
        unsafe { ffi::get_boolean_status::<Mock>(h.c, FMI2_TERMINATED, null_mut()) },
        Status::Error
    );
}

#[test]
fn unsupported_functions_exist_and_fail() {
    let h = Host::initialized();
    let mut out = [0.0];
    unsafe {
        let s = ffi::get_directional_derivative::<Mock>(
            h.c,
            [VR_X].as_ptr(),
            1,
            [VR_F].as_ptr(),
            1,
            [1.0].as_ptr(),
            out.as_mut_ptr(),
        );
        assert_eq!(s, Status::Error);
        assert!(h
            .last()
            .contains("fmi2GetDirectionalDerivative is not supported"));
        let s = ffi::set_real_input_derivatives::<Mock>(
            h.c,
            [VR_F].as_ptr(),
            1,
            [1].as_ptr(),
            [0.0].as_ptr(),
        );
        assert_eq!(s, Status::Error);
        assert!(h.last().contains("not supported"));
        let s = ffi::get_real_output_derivatives::<Mock>(
            h.c,
            [VR_X].as_ptr(),
            1,
            [1].as_ptr(),
            out.as_mut_ptr(),
        );
        assert_eq!(s, Status::Error);
        assert_eq!(ffi::cancel_step::<Mock>(h.c), Status::Error);
        assert!(h.last().contains("fmi2CancelStep is not supported"));
    }
    assert_eq!(h.state(), Some(FmiState::StepComplete));
    assert_eq!(
        unsafe { CStr::from_ptr(ffi::get_version()) }
            .to_str()
            .unwrap(),
        "2.0"
    );
    assert_eq!(
        unsafe { CStr::from_ptr(ffi::get_types_platform()) }
            .to_str()
            .unwrap(),
        "default"
    );
}

// ---------------------------------------------------------------- logging

fn set_debug(h: &Host, on: bool, cats: &[&str]) -> Status {
    let cs: Vec<CString> = cats.iter().map(|c| CString::new(*c).unwrap()).collect();
    let ps: Vec<fmi2String> = cs.iter().map(|c| c.as_ptr()).collect();
    unsafe {
        ffi::set_debug_logging::<Mock>(
            h.c,
            on as c_int,
            ps.len(),
            if ps.is_empty() { null() } else { ps.as_ptr() },
        )
    }
}

#[test]
fn debug_logging_filters_categories() {
    // Debug off: events are not logged, errors are.
    let h = Host::initialized();
    assert!(h.lines().is_empty(), "{:?}", h.lines());
    assert_eq!(h.do_step(1.0, 0.1), Status::Error);
    assert_eq!(h.lines().len(), 1);

    // Unknown category: error with a message; settings unchanged.
    assert_eq!(set_debug(&h, true, &["logNope 50%"]), Status::Error);
    assert!(
        h.last().contains("unknown log category \"logNope 50%%\""),
        "{}",
        h.last()
    );
    let n = unsafe { ffi::set_debug_logging::<Mock>(h.c, 1, 2, null()) };
    assert_eq!(n, Status::Error);

    // Only logSolver.
    h.clear();
    assert_eq!(set_debug(&h, true, &["logSolver"]), Status::Ok);
    assert_eq!(h.do_step(0.0, 0.1), Status::Ok);
    let lines = h.lines();
    assert!(!lines.is_empty());
    assert!(
        lines
            .iter()
            .all(|l| l.category == "logSolver" && l.status == 0),
        "{lines:?}"
    );
    assert!(lines.iter().all(|l| l.instance == "inst"));

    // Everything.
    h.clear();
    assert_eq!(set_debug(&h, true, &[]), Status::Ok);
    assert_eq!(h.do_step(0.1, 0.1), Status::Ok);
    assert!(h.lines().iter().any(|l| l.category == "logEvents"));
    assert!(h.lines().iter().any(|l| l.category == "logSolver"));

    // Off again: errors still reach the host.
    assert_eq!(set_debug(&h, false, &[]), Status::Ok);
    h.clear();
    assert_eq!(h.do_step(0.2, 0.1), Status::Ok);
    assert!(h.lines().is_empty());
    assert_eq!(h.do_step(9.0, 0.1), Status::Error);
    assert_eq!(h.lines().len(), 1);
}

#[test]
fn logging_on_at_instantiate_enables_all() {
    let h = Host::new(true);
    assert!(h.logged("fmi2Instantiate: instance created"));
    assert_eq!(h.setup(0.0), Status::Ok);
    assert_eq!(
        unsafe { ffi::enter_initialization_mode::<Mock>(h.c) },
        Status::Ok
    );
    assert_eq!(
        unsafe { ffi::exit_initialization_mode::<Mock>(h.c) },
        Status::Ok
    );
    assert!(h.logged("mock initialized"));
    // Reset keeps debug settings.
    assert_eq!(unsafe { ffi::reset::<Mock>(h.c) }, Status::Ok);
    assert!(h.logged("fmi2Reset: state Instantiated"));
}

#[test]
fn percent_and_hash_are_escaped() {
    let sink = Sink::default();
    let log = fmi2::logger::host_logger(
        Some(test_logger()),
        &sink as *const Sink as *mut _,
        "esc",
        &Mock::model_info().all_log_categories(),
        true,
    );
    log.error("100% of #3 %s %n");
    log.log(fmi2::logger::Severity::Ok, "logMock", "50%");
    assert!(log.debug_enabled("logMock"));
    assert!(!log.debug_enabled("logUnknown"));
    let lines = sink.lines.lock().unwrap().clone();
    assert_eq!(lines[0].message, "100%% of ##3 %%s %%n");
    assert_eq!(lines[0].category, "logStatusError");
    assert_eq!(lines[1].message, "50%%");
    assert_eq!(lines[1].category, "logMock");
}

// ---------------------------------------------------------------- threads

#[test]
fn instances_run_in_parallel_threads() {
    let reference = {
        let h = Host::initialized();
        run(&h, 0.0, 50, 0.05)
    };
    let handles: Vec<_> = (0..4)
        .map(|_| {
            std::thread::spawn(|| {
                let h = Host::initialized();
                run(&h, 0.0, 50, 0.05)
            })
        })
        .collect();
    for th in handles {
        assert_eq!(th.join().unwrap(), reference);
    }
}

/// `export_fmi2!`'s GUID memo gives the GUID of the model description, on
/// the first call and after.
#[test]
fn the_guid_memo_gives_the_model_description_guid() {
    let memo = fmi2::abi::token::TokenMemo::new();
    let fresh = fmi2::xml::guid(&Mock::model_info());
    assert_eq!(fresh.len(), 38);
    assert_eq!(memo.get(ffi::fresh_guid::<Mock>), fresh);
    assert_eq!(memo.get(ffi::fresh_guid::<Mock>), fresh);
    assert_eq!(ffi::fresh_guid::<Mock>(), fresh);
}
