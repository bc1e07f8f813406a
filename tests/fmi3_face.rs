//! The FMI 3.0 face over the tether model, through the functions the
//! exported C symbols forward to (`fmi3::ffi::*::<tether_fmu::Fmu>`, one
//! line each in `export_fmi3!`): the state machine, the errors that send an
//! instance to Terminated and the recovery from them, the typed getters and
//! setters, FMU states, and the refusals of what this FMU does not have.
//! Each misuse must give fmi3Error with a message that says what was wrong,
//! never a crash.

use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

use fmi3::ffi::{fmu_state, lifecycle, refused, step, values};
use fmi3::types::*;
use fmi3::State;

type M = tether_fmu::Fmu;

const VR_TIME: u32 = 0;
const VR_GRAVITY_MODEL: u32 = 5; // Enumeration
const VR_TETHER_LENGTH: u32 = 16; // Float64, fixed parameter
const VR_SEGMENTS: u32 = 20; // Int32
const VR_EQUILIBRIUM: u32 = 26; // Boolean
const VR_REEL_RATE: u32 = 100; // Float64 input
const VR_TENSION_A: u32 = 200; // Float64 output
const VR_EXPORT_FILE: u32 = 74; // String

#[derive(Default)]
struct Sink {
    messages: Mutex<Vec<(Status, String)>>,
}

unsafe extern "C" fn record(
    env: *mut c_void,
    status: Status,
    _category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the Sink of the test that instantiated; message is a
    // NUL-terminated string from the FMU.
    let sink = unsafe { &*(env as *const Sink) };
    let msg = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    sink.messages.lock().unwrap().push((status, msg));
}

fn token() -> CString {
    CString::new(lifecycle::fresh_token::<M>()).unwrap()
}

fn request(sink: &Sink, token: &CString) -> lifecycle::CoSimulationRequest {
    lifecycle::CoSimulationRequest {
        instance_name: c"fmi3 face".as_ptr(),
        instantiation_token: token.as_ptr(),
        resource_path: std::ptr::null(),
        logging_on: FMI3_FALSE,
        event_mode_used: FMI3_FALSE,
        early_return_allowed: FMI3_FALSE,
        n_required_intermediate_variables: 0,
        instance_environment: sink as *const Sink as *mut c_void,
        log_message: Some(record),
    }
}

/// One instance with a recording logger; freed on drop.
struct Host {
    c: fmi3Instance,
    sink: Box<Sink>,
}

impl Host {
    fn new() -> Host {
        let sink = Box::<Sink>::default();
        let token = token();
        // SAFETY: valid strings and callback; the sink outlives the instance.
        let c = unsafe {
            lifecycle::instantiate_co_simulation::<M>(
                request(&sink, &token),
                lifecycle::fresh_token::<M>,
            )
        };
        assert!(!c.is_null(), "{:?}", sink.messages.lock().unwrap());
        Host { c, sink }
    }

    /// Instantiated, then initialized from `start` (s).
    fn initialized(start: f64) -> Host {
        let h = Host::new();
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                lifecycle::enter_initialization_mode::<M>(h.c, 0, 0.0, start, 0, 0.0),
                Status::Ok
            );
            assert_eq!(lifecycle::exit_initialization_mode::<M>(h.c), Status::Ok);
        }
        h
    }

    fn state(&self) -> Option<State> {
        // SAFETY: a live instance.
        unsafe { fmi3::ffi::instance_state::<M>(self.c) }
    }

    fn last_message(&self) -> String {
        let m = self.sink.messages.lock().unwrap();
        m.last().map(|(_, s)| s.clone()).unwrap_or_default()
    }

    fn get_f64(&self, vr: u32) -> (Status, f64) {
        let mut x = f64::NAN;
        // SAFETY: one value reference, one value.
        let s = unsafe { values::get_float64::<M>(self.c, &vr, 1, &mut x, 1) };
        (s, x)
    }

    fn set_f64(&self, vr: u32, x: f64) -> Status {
        // SAFETY: one value reference, one value.
        unsafe { values::set_float64::<M>(self.c, &vr, 1, &x, 1) }
    }

    /// One step; its status and out-arguments.
    fn step(&self, t: f64, h: f64) -> (Status, [u8; 3], f64) {
        let (mut event, mut terminate, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        // SAFETY: a live instance and writable out-arguments.
        let s = unsafe {
            step::do_step::<M>(
                self.c,
                t,
                h,
                FMI3_TRUE,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        (s, [event, terminate, early], last)
    }

    /// A serialized FMU state of the instance now.
    fn serialized(&self) -> Vec<u8> {
        let mut state: fmi3FMUState = std::ptr::null_mut();
        let mut size = 0usize;
        // SAFETY: a live instance; the buffer has the size asked for.
        unsafe {
            assert_eq!(
                fmu_state::get_fmu_state::<M>(self.c, &mut state),
                Status::Ok
            );
            assert_eq!(
                fmu_state::serialized_fmu_state_size::<M>(self.c, state, &mut size),
                Status::Ok
            );
            let mut buf = vec![0u8; size];
            assert_eq!(
                fmu_state::serialize_fmu_state::<M>(self.c, state, buf.as_mut_ptr(), size),
                Status::Ok
            );
            assert_eq!(
                fmu_state::free_fmu_state::<M>(self.c, &mut state),
                Status::Ok
            );
            assert!(state.is_null());
            buf
        }
    }

    /// Restore serialized bytes; the status.
    fn restore(&self, bytes: &[u8]) -> Status {
        let mut state: fmi3FMUState = std::ptr::null_mut();
        // SAFETY: a live instance; `bytes` is readable.
        unsafe {
            let s = fmu_state::deserialize_fmu_state::<M>(
                self.c,
                bytes.as_ptr(),
                bytes.len(),
                &mut state,
            );
            if s != Status::Ok {
                return s;
            }
            let s = fmu_state::set_fmu_state::<M>(self.c, state);
            fmu_state::free_fmu_state::<M>(self.c, &mut state);
            s
        }
    }
}

impl Drop for Host {
    fn drop(&mut self) {
        // SAFETY: created by instantiate, freed once.
        unsafe { lifecycle::free_instance::<M>(self.c) };
    }
}

/// What instantiation refuses (NULL, with the reason logged), and that
/// model exchange and scheduled execution are not offered.
#[test]
fn instantiation_refusals_say_why() {
    let good = token();
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    type Edit = fn(&mut lifecycle::CoSimulationRequest, &CString);
    let cases: [(&str, Edit); 5] = [
        ("wrong instantiationToken", |r, w| {
            r.instantiation_token = w.as_ptr()
        }),
        ("instantiationToken is NULL", |r, _| {
            r.instantiation_token = std::ptr::null()
        }),
        ("instanceName is NULL or blank", |r, _| {
            r.instance_name = c" ".as_ptr()
        }),
        ("eventModeUsed is true", |r, _| {
            r.event_mode_used = FMI3_TRUE
        }),
        ("no intermediate updates", |r, _| {
            r.n_required_intermediate_variables = 1
        }),
    ];
    for (expected, edit) in cases {
        let sink = Sink::default();
        let mut r = request(&sink, &good);
        edit(&mut r, &wrong);
        // SAFETY: valid or NULL strings; the sink outlives the call.
        let c =
            unsafe { lifecycle::instantiate_co_simulation::<M>(r, lifecycle::fresh_token::<M>) };
        assert!(c.is_null(), "{expected}");
        let m = sink.messages.lock().unwrap();
        assert!(
            m.iter()
                .any(|(s, msg)| *s == Status::Error && msg.contains(expected)),
            "{expected}: {m:?}"
        );
    }
    let sink = Sink::default();
    // SAFETY: the sink outlives the call.
    let c = unsafe {
        lifecycle::instantiate_other::<M>(
            "fmi3InstantiateModelExchange",
            &sink as *const Sink as *mut c_void,
            Some(record),
        )
    };
    assert!(c.is_null());
    assert!(sink.messages.lock().unwrap()[0]
        .1
        .contains("co-simulation only"));
    // fmi3FreeInstance(NULL) is ignored.
    // SAFETY: NULL is allowed.
    unsafe { lifecycle::free_instance::<M>(std::ptr::null_mut()) };
}

/// The life cycle: start values readable in Instantiated, `time` at value
/// reference 0 from the start time, the step's out-arguments, Terminate.
#[test]
fn life_cycle_and_step_out_arguments() {
    let h = Host::new();
    assert_eq!(h.state(), Some(State::Instantiated));
    assert_eq!(h.get_f64(VR_TETHER_LENGTH), (Status::Ok, 20e3));
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(
            lifecycle::enter_initialization_mode::<M>(h.c, 1, 1e-6, 100.0, 1, 200.0),
            Status::Ok
        );
        assert_eq!(lifecycle::exit_initialization_mode::<M>(h.c), Status::Ok);
    }
    assert_eq!(h.state(), Some(State::StepMode));
    assert_eq!(h.get_f64(VR_TIME), (Status::Ok, 100.0));
    let (s, flags, last) = h.step(100.0, 10.0);
    assert_eq!((s, flags, last), (Status::Ok, [0, 0, 0], 110.0));
    assert_eq!(h.get_f64(VR_TIME), (Status::Ok, 110.0));
    let (s, tension) = h.get_f64(VR_TENSION_A);
    assert!(s == Status::Ok && tension > 0.0, "{tension}");
    // SAFETY: a live instance.
    assert_eq!(unsafe { lifecycle::terminate::<M>(h.c) }, Status::Ok);
    assert_eq!(h.state(), Some(State::Terminated));
    assert_eq!(h.get_f64(VR_TIME), (Status::Ok, 110.0));
    // Past the stop time of fmi3EnterInitializationMode: refused.
    let h = Host::new();
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(
            lifecycle::enter_initialization_mode::<M>(h.c, 0, 0.0, 0.0, 1, 10.0),
            Status::Ok
        );
        assert_eq!(lifecycle::exit_initialization_mode::<M>(h.c), Status::Ok);
    }
    assert_eq!(h.step(0.0, 20.0).0, Status::Error);
    assert!(
        h.last_message().contains("past stopTime"),
        "{}",
        h.last_message()
    );
}

/// FMI 3.0: an fmi3Error sends the instance to Terminated; restoring an
/// FMU state taken before brings back its state, and the continuation is
/// the one without the error, to the bit.
#[test]
fn an_error_terminates_and_an_fmu_state_recovers() {
    let h = Host::initialized(0.0);
    assert_eq!(h.step(0.0, 5.0).0, Status::Ok);
    let saved = h.serialized();
    // A step from the wrong time: an importer error.
    assert_eq!(h.step(1.0, 5.0).0, Status::Error);
    assert!(h.last_message().contains("differs from the current time"));
    assert_eq!(h.state(), Some(State::Terminated));
    assert_eq!(h.step(5.0, 5.0).0, Status::Error, "no step in Terminated");
    assert!(h.last_message().contains("called in state Terminated"));
    assert_eq!(h.set_f64(VR_REEL_RATE, 1.0), Status::Error);
    // Values stay readable, and the state comes back.
    assert_eq!(h.get_f64(VR_TIME), (Status::Ok, 5.0));
    assert_eq!(h.restore(&saved), Status::Ok);
    assert_eq!(h.state(), Some(State::StepMode));
    assert_eq!(h.step(5.0, 5.0).0, Status::Ok);
    let recovered = h.get_f64(VR_TENSION_A).1;
    let clean = Host::initialized(0.0);
    assert_eq!(clean.step(0.0, 5.0).0, Status::Ok);
    assert_eq!(clean.step(5.0, 5.0).0, Status::Ok);
    assert_eq!(clean.get_f64(VR_TENSION_A).1.to_bits(), recovered.to_bits());
    // A corrupted state is refused and changes nothing.
    let mut bad = saved.clone();
    let mid = bad.len() / 2;
    bad[mid] ^= 1;
    assert_eq!(h.restore(&bad), Status::Error);
    assert!(
        h.last_message().contains("checksum"),
        "{}",
        h.last_message()
    );
    // Reset: Instantiated again, with the start values.
    // SAFETY: a live instance.
    assert_eq!(unsafe { lifecycle::reset::<M>(h.c) }, Status::Ok);
    assert_eq!(h.state(), Some(State::Instantiated));
    assert_eq!(h.get_f64(VR_TIME), (Status::Ok, 0.0));
}

/// The typed calls: each variable through the call of its type only,
/// enumerations through Int64, `nValues` checked, `time` never settable,
/// fixed parameters not in Step Mode.
#[test]
fn typed_getters_and_setters() {
    let h = Host::new();
    let (mut i32v, mut i64v, mut b) = (0i32, 0i64, 9u8);
    // SAFETY: one value reference and one value each, or as stated.
    unsafe {
        assert_eq!(
            values::get_int32::<M>(h.c, &VR_SEGMENTS, 1, &mut i32v, 1),
            Status::Ok
        );
        assert_eq!(i32v, 20);
        assert_eq!(
            values::get_int64::<M>(h.c, &VR_GRAVITY_MODEL, 1, &mut i64v, 1),
            Status::Ok
        );
        assert_eq!(i64v, 1);
        assert_eq!(
            values::get_boolean::<M>(h.c, &VR_EQUILIBRIUM, 1, &mut b, 1),
            Status::Ok
        );
        assert_eq!(b, FMI3_TRUE);
        let two = 2i64;
        assert_eq!(
            values::set_int64::<M>(h.c, &VR_GRAVITY_MODEL, 1, &two, 1),
            Status::Ok
        );
        let mut s: fmi3String = std::ptr::null();
        assert_eq!(
            values::get_string::<M>(h.c, &VR_EXPORT_FILE, 1, &mut s, 1),
            Status::Ok
        );
        assert!(!s.is_null());
    }
    type Misuse<'a> = (&'static str, &'static str, Box<dyn Fn() -> Status + 'a>);
    let misuse: [Misuse; 7] = [
        (
            "Int32 call on an Enumeration",
            "not Int32",
            Box::new(|| {
                let x = 1i32;
                // SAFETY: as above.
                unsafe { values::set_int32::<M>(h.c, &VR_GRAVITY_MODEL, 1, &x, 1) }
            }),
        ),
        (
            "Enumeration beyond 32 bits",
            "not the value of any item",
            Box::new(|| {
                let x = 1i64 << 40;
                // SAFETY: as above.
                unsafe { values::set_int64::<M>(h.c, &VR_GRAVITY_MODEL, 1, &x, 1) }
            }),
        ),
        (
            "Float32 call",
            "not Float32",
            Box::new(|| {
                let mut x = 0f32;
                // SAFETY: as above.
                unsafe {
                    values::get_other::<M, f32>(
                        h.c,
                        "fmi3GetFloat32",
                        "Float32",
                        &VR_TETHER_LENGTH,
                        1,
                        &mut x,
                        1,
                    )
                }
            }),
        ),
        (
            "nValues mismatch",
            "nValues = 2",
            Box::new(|| {
                let mut x = [0.0; 2];
                // SAFETY: two writable values.
                unsafe { values::get_float64::<M>(h.c, &VR_TETHER_LENGTH, 1, x.as_mut_ptr(), 2) }
            }),
        ),
        (
            "unknown value reference",
            "unknown value reference 99999",
            Box::new(|| h.get_f64(99999).0),
        ),
        (
            "time is not settable",
            "cannot be set",
            Box::new(|| h.set_f64(VR_TIME, 1.0)),
        ),
        (
            "NULL values",
            "argument values is NULL",
            Box::new(|| {
                // SAFETY: NULL values with one reference: refused before any read.
                unsafe {
                    values::get_float64::<M>(h.c, &VR_TETHER_LENGTH, 1, std::ptr::null_mut(), 1)
                }
            }),
        ),
    ];
    for (case, expected, call) in misuse {
        // Each misuse terminates; a reset starts the next one clean.
        // SAFETY: a live instance.
        assert_eq!(unsafe { lifecycle::reset::<M>(h.c) }, Status::Ok);
        assert_eq!(call(), Status::Error, "{case}");
        assert!(
            h.last_message().contains(expected),
            "{case}: {}",
            h.last_message()
        );
        assert_eq!(h.state(), Some(State::Terminated), "{case}");
    }
    // A fixed parameter cannot change in Step Mode; an input can.
    let h = Host::initialized(0.0);
    assert_eq!(h.set_f64(VR_REEL_RATE, 0.5), Status::Ok);
    assert_eq!(h.set_f64(VR_TETHER_LENGTH, 1e3), Status::Error);
    assert!(h
        .last_message()
        .contains("cannot be set in state Step Mode"));
}

/// What this FMU does not have is refused with the reason (fmi3Error),
/// and the dependencies are those the model structure declares.
#[test]
fn refusals_and_dependencies() {
    type Call = fn(fmi3Instance) -> Status;
    let refusals: [(&str, &str, Call); 6] = [
        ("fmi3EnterEventMode", "no event mode", |c| unsafe {
            // SAFETY: a live instance (all of these).
            lifecycle::refuse_event_mode::<M>(c, "fmi3EnterEventMode")
        }),
        ("fmi3UpdateDiscreteStates", "no event mode", |c| unsafe {
            lifecycle::refuse_event_mode::<M>(c, "fmi3UpdateDiscreteStates")
        }),
        ("fmi3GetClock", "no clocks", |c| unsafe {
            refused::clocks::<M>(c, "fmi3GetClock")
        }),
        ("fmi3SetTime", "co-simulation only", |c| unsafe {
            refused::model_exchange::<M>(c, "fmi3SetTime")
        }),
        (
            "fmi3GetDirectionalDerivative",
            "providesDirectionalDerivatives",
            |c| unsafe { step::refuse_derivatives::<M>(c, "fmi3GetDirectionalDerivative") },
        ),
        (
            "fmi3EnterConfigurationMode",
            "called in state",
            |c| unsafe { lifecycle::enter_configuration_mode::<M>(c) },
        ),
    ];
    for (func, why, call) in refusals {
        let h = Host::initialized(0.0);
        assert_eq!(call(h.c), Status::Error, "{func}");
        let m = h.last_message();
        assert!(m.contains(func) && m.contains(why), "{func}: {m}");
    }
    let h = Host::initialized(0.0);
    let mut n = 7usize;
    // SAFETY: a live instance, a writable count.
    unsafe {
        assert_eq!(
            step::get_number_of_variable_dependencies::<M>(h.c, VR_TENSION_A, &mut n),
            Status::Ok
        );
        assert_eq!(n, 0);
        assert_eq!(
            step::get_variable_dependencies::<M>(h.c, VR_TENSION_A, 0),
            Status::Ok
        );
        assert_eq!(
            step::get_number_of_variable_dependencies::<M>(h.c, VR_REEL_RATE, &mut n),
            Status::Error
        );
    }
    assert!(h.last_message().contains("not an unknown"));
}

/// An FMU state serialized in one instance continues in another to the bit.
#[test]
fn serialized_state_continues_bit_for_bit_in_another_instance() {
    let a = Host::initialized(0.0);
    assert_eq!(a.set_f64(VR_REEL_RATE, 0.5), Status::Ok);
    assert_eq!(a.step(0.0, 50.0).0, Status::Ok);
    let bytes = a.serialized();
    assert_eq!(a.step(50.0, 50.0).0, Status::Ok);
    let b = Host::new();
    assert_eq!(b.restore(&bytes), Status::Ok);
    assert_eq!(b.state(), Some(State::StepMode));
    assert_eq!(b.step(50.0, 50.0).0, Status::Ok);
    for vr in [VR_TIME, VR_TENSION_A] {
        assert_eq!(a.get_f64(vr).1.to_bits(), b.get_f64(vr).1.to_bits());
    }
}

/// With early return allowed, a retrieval step ends where the reel
/// reaches `reel.minLength` (1000 m at 5 m/s to 900 m: 20 s); without, the
/// step is whole.
#[test]
fn early_return_at_the_reel_floor_only_when_allowed() {
    const VR_MIN_LENGTH: u32 = 29;
    for allowed in [true, false] {
        let sink = Box::<Sink>::default();
        let token = token();
        let mut r = request(&sink, &token);
        r.early_return_allowed = u8::from(allowed);
        // SAFETY: valid strings and callback; the sink outlives the instance.
        let c =
            unsafe { lifecycle::instantiate_co_simulation::<M>(r, lifecycle::fresh_token::<M>) };
        let h = Host { c, sink };
        assert_eq!(h.set_f64(VR_TETHER_LENGTH, 1000.0), Status::Ok);
        assert_eq!(h.set_f64(VR_MIN_LENGTH, 900.0), Status::Ok);
        assert_eq!(h.set_f64(VR_REEL_RATE, -5.0), Status::Ok);
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                lifecycle::enter_initialization_mode::<M>(h.c, 0, 0.0, 0.0, 0, 0.0),
                Status::Ok
            );
            assert_eq!(lifecycle::exit_initialization_mode::<M>(h.c), Status::Ok);
        }
        let (s, [_, terminate, early], last) = h.step(0.0, 50.0);
        assert_eq!((s, terminate), (Status::Ok, FMI3_FALSE));
        if allowed {
            assert_eq!(early, FMI3_TRUE);
            assert!((last - 20.0).abs() < 1e-9, "{last}");
            assert_eq!(h.get_f64(VR_TIME).1, last);
            assert_eq!(h.step(last, 50.0 - last).0, Status::Ok);
        } else {
            assert_eq!((early, last), (FMI3_FALSE, 50.0));
        }
    }
}

const VR_PROFILE_POINTS: u32 = 77; // UInt64 structural parameter
const VR_MODES_COUNT: u32 = 78; // UInt64 structural parameter
const VR_TENSION_B: u32 = 201;
const VR_TENSION_PROFILE: u32 = 334; // Float64[profile.points]

impl Host {
    /// Instantiated, with `profile.points` set in Configuration Mode.
    fn configured(points: u64) -> Host {
        let h = Host::new();
        // SAFETY: a live instance; one value reference, one value.
        unsafe {
            assert_eq!(lifecycle::enter_configuration_mode::<M>(h.c), Status::Ok);
            assert_eq!(h.state(), Some(State::ConfigurationMode));
            let s = values::set_uint64::<M>(h.c, &VR_PROFILE_POINTS, 1, &points, 1);
            assert_eq!(s, Status::Ok, "{}", h.last_message());
            assert_eq!(lifecycle::exit_configuration_mode::<M>(h.c), Status::Ok);
        }
        assert_eq!(h.state(), Some(State::Instantiated));
        h
    }

    /// `fmi3GetFloat64` of `vrs` into `n_values` values.
    fn get_f64s(&self, vrs: &[u32], n_values: usize) -> (Status, Vec<f64>) {
        let mut x = vec![f64::NAN; n_values];
        // SAFETY: `vrs.len()` value references, `n_values` writable values.
        let s = unsafe {
            values::get_float64::<M>(self.c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr(), n_values)
        };
        (s, x)
    }

    fn get_u64(&self, vr: u32) -> u64 {
        let mut n = 0u64;
        // SAFETY: one value reference, one value.
        let s = unsafe { values::get_uint64::<M>(self.c, &vr, 1, &mut n, 1) };
        assert_eq!(s, Status::Ok, "{}", self.last_message());
        n
    }

    fn enter_and_exit_initialization(&self) {
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                lifecycle::enter_initialization_mode::<M>(self.c, 0, 0.0, 0.0, 0, 0.0),
                Status::Ok
            );
            assert_eq!(lifecycle::exit_initialization_mode::<M>(self.c), Status::Ok);
        }
    }
}

/// `profile.points`, set in Configuration Mode, sizes `tension.profile`:
/// 21 points read with `tension.A` and `tension.B` in one call, the ends
/// equal to them and every second point equal to the default 11-point
/// profile's to the bit (the same arc positions: `L k / 20` and
/// `L (k/2) / 10` round to the same double, and the dynamics do not depend
/// on how many points are reported).
#[test]
fn profile_points_size_the_tension_profile() {
    let eleven = Host::initialized(0.0);
    let fine = Host::configured(21);
    assert_eq!(fine.get_u64(VR_PROFILE_POINTS), 21);
    assert_eq!(fine.get_u64(VR_MODES_COUNT), 8);
    fine.enter_and_exit_initialization();
    for h in [&eleven, &fine] {
        assert_eq!(h.step(0.0, 200.0).0, Status::Ok);
    }
    let (s, coarse) = eleven.get_f64s(&[VR_TENSION_PROFILE], 11);
    assert_eq!(s, Status::Ok, "{}", eleven.last_message());
    let (s, all) = fine.get_f64s(&[VR_TENSION_A, VR_TENSION_PROFILE, VR_TENSION_B], 23);
    assert_eq!(s, Status::Ok, "{}", fine.last_message());
    let profile = &all[1..22];
    assert_eq!(profile[0].to_bits(), all[0].to_bits());
    assert_eq!(profile[20].to_bits(), all[22].to_bits());
    for (k, c) in coarse.iter().enumerate() {
        assert_eq!(profile[2 * k].to_bits(), c.to_bits(), "point {}", 2 * k);
    }
    // The tether is in tension along its length (gravity gradient), not a
    // profile of zeros that would match trivially.
    assert!(profile.iter().all(|&t| t > 0.0), "{profile:?}");
}

/// The arrays' misuse: a count that is not the arrays' length, a
/// structural parameter set outside Configuration Mode, out of its range,
/// or through another type, and Configuration Mode after initialization.
/// Each is fmi3Error with a message naming what was wrong.
#[test]
fn structural_parameter_misuse_is_refused() {
    type Case = (&'static str, fn(&Host) -> Status);
    let cases: [Case; 5] = [
        (
            "nValues = 11, but the 1 value references have 21 elements",
            |h| h.get_f64s(&[VR_TENSION_PROFILE], 11).0,
        ),
        ("cannot be set in state Instantiated", |h| {
            // SAFETY: one value reference, one value.
            unsafe { values::set_uint64::<M>(h.c, &VR_PROFILE_POINTS, 1, &5, 1) }
        }),
        ("not Float64", |h| h.set_f64(VR_PROFILE_POINTS, 5.0)),
        ("profile.points", |h| {
            // SAFETY: a live instance; one value reference, one value.
            unsafe {
                assert_eq!(lifecycle::enter_configuration_mode::<M>(h.c), Status::Ok);
                values::set_uint64::<M>(h.c, &VR_PROFILE_POINTS, 1, &1002, 1)
            }
        }),
        ("beyond any supported size", |h| {
            // SAFETY: a live instance; one value reference, one value.
            unsafe {
                assert_eq!(lifecycle::enter_configuration_mode::<M>(h.c), Status::Ok);
                values::set_uint64::<M>(h.c, &VR_MODES_COUNT, 1, &u64::MAX, 1)
            }
        }),
    ];
    for (why, call) in cases {
        let h = Host::configured(21);
        assert_eq!(call(&h), Status::Error, "{why}");
        let m = h.last_message();
        assert!(m.contains(why), "{why}: {m}");
    }
    // The range message names the value and the allowed range.
    let h = Host::new();
    // SAFETY: a live instance; one value reference, one value.
    unsafe {
        assert_eq!(lifecycle::enter_configuration_mode::<M>(h.c), Status::Ok);
        assert_eq!(
            values::set_uint64::<M>(h.c, &VR_PROFILE_POINTS, 1, &1, 1),
            Status::Error
        );
    }
    let m = h.last_message();
    assert!(
        m.contains("profile.points") && m.contains('1') && m.contains("1001"),
        "{m}"
    );
}
