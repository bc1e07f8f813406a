//! Regression tests for what the fuzz targets (fuzz/, see
//! docs/fuzzing.md) found. Each replays the minimised input's calls
//! through the FMI functions the exported C symbols forward to
//! (`fmi2::ffi::*::<tether_fmu::Fmu>`, one line each in `export_fmi2!`), with a
//! logger that records, and checks the fixed behaviour.

use std::cell::RefCell;
use std::ffi::{c_char, c_int, c_void, CStr, CString};

use fmi2::ffi;
use fmi2::types::*;
use fmu_core::CoSimulation;

type M = tether_fmu::Fmu;

/// Value reference of `reel.rate`.
const VR_REEL_RATE: u32 = 100;

#[derive(Default)]
struct Sink {
    messages: RefCell<Vec<(c_int, String)>>,
}

unsafe extern "C" fn record(
    env: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    _category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the Sink of the test that instantiated; message is a
    // NUL-terminated string from the FMU.
    let sink = unsafe { &*(env as *const Sink) };
    let msg = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    sink.messages.borrow_mut().push((status, msg));
}

/// The recording logger; Rust cannot define a C-variadic function on
/// stable, and the FMU never passes variadic arguments (it escapes `%`).
fn logger() -> fmi2CallbackLogger {
    type Fixed =
        unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
    // SAFETY: on the C ABIs Rust supports, a variadic call without variadic
    // arguments is an ordinary call.
    unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(record) }
}

/// One instance with a recording logger; freed on drop.
struct Host {
    c: fmi2Component,
    sink: Box<Sink>,
}

impl Host {
    fn new() -> Host {
        let sink = Box::<Sink>::default();
        let cbs = fmi2CallbackFunctions {
            logger: Some(logger()),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*sink as *const Sink as *mut c_void,
        };
        let guid = CString::new(fmi2::xml::guid(&M::model_info())).unwrap();
        // SAFETY: valid strings and callbacks; the sink outlives the instance.
        let c = unsafe {
            ffi::instantiate::<M>(
                c"regression".as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                c"".as_ptr(),
                &cbs,
                FMI2_FALSE,
                FMI2_FALSE,
            )
        };
        assert!(!c.is_null());
        Host { c, sink }
    }

    fn last_error(&self) -> String {
        self.sink
            .messages
            .borrow()
            .iter()
            .rev()
            .find(|(s, _)| *s >= Status::Error as c_int)
            .map(|(_, m)| m.clone())
            .unwrap_or_default()
    }

    fn set_real(&self, vr: u32, x: f64) -> Status {
        // SAFETY: one-element arrays.
        unsafe { ffi::set_real::<M>(self.c, [vr].as_ptr(), 1, [x].as_ptr()) }
    }

    fn set_param(&self, name: &str, x: f64) -> Status {
        self.set_real(vr_of(name), x)
    }

    fn get_real(&self, vr: u32) -> (Status, f64) {
        let mut x = [f64::NAN];
        // SAFETY: one-element arrays.
        let s = unsafe { ffi::get_real::<M>(self.c, [vr].as_ptr(), 1, x.as_mut_ptr()) };
        (s, x[0])
    }

    fn enter(&self) -> Status {
        // SAFETY: a live instance.
        unsafe { ffi::enter_initialization_mode::<M>(self.c) }
    }

    fn exit(&self) -> Status {
        // SAFETY: a live instance.
        unsafe { ffi::exit_initialization_mode::<M>(self.c) }
    }

    /// A new FMU state of the instance and its serialized bytes.
    fn serialized_state(&self) -> (fmi2FMUstate, Vec<u8>) {
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        let mut size = 0usize;
        // SAFETY: live instance; `st` and `size` are writable.
        unsafe {
            assert_eq!(ffi::get_fmu_state::<M>(self.c, &mut st), Status::Ok);
            assert_eq!(
                ffi::serialized_fmu_state_size::<M>(self.c, st, &mut size),
                Status::Ok
            );
        }
        let mut blob = vec![0u8; size];
        // SAFETY: `blob` is writable for `size` bytes; `st` is this instance's.
        let s = unsafe {
            ffi::serialize_fmu_state::<M>(self.c, st, blob.as_mut_ptr() as *mut fmi2Byte, size)
        };
        assert_eq!(s, Status::Ok);
        (st, blob)
    }

    fn do_step(&self, t: f64, h: f64) -> Status {
        // SAFETY: a live instance.
        unsafe { ffi::do_step::<M>(self.c, t, h, FMI2_TRUE) }
    }
}

impl Drop for Host {
    fn drop(&mut self) {
        // SAFETY: created by instantiate, freed once.
        unsafe { ffi::free_instance::<M>(self.c) };
    }
}

/// Value reference of the variable `name`.
fn vr_of(name: &str) -> u32 {
    M::model_info()
        .variables
        .iter()
        .find(|v| v.name == name)
        .map(|v| v.value_reference)
        .unwrap()
}

/// fuzz/parameters, finding 1: `reel.rate` = f64::MAX (a finite value, so
/// accepted) at initialization made B start at 1.8e308 m/s, and
/// fmi2ExitInitializationMode returned fmi2OK with NaN libration angles and
/// an infinite energy. Now the input is refused with its range (and an
/// initial state with non-finite outputs fails initialization, see
/// `interface::tests`).
#[test]
fn huge_reel_rate_at_initialization_is_an_error_not_nan() {
    // Since the misuse suite's input ranges, such a rate is refused when set.
    let h = Host::new();
    assert_eq!(h.set_real(VR_REEL_RATE, f64::MAX), Status::Error);
    assert!(
        h.last_error().contains("outside the allowed range"),
        "{}",
        h.last_error()
    );

    // A large but representable rate still initializes, with finite outputs.
    let h = Host::new();
    assert_eq!(h.set_real(VR_REEL_RATE, 100.0), Status::Ok);
    assert_eq!(h.enter(), Status::Ok);
    assert_eq!(h.exit(), Status::Ok);
    let (s, pitch) = h.get_real(vr_of("libration.pitch"));
    assert_eq!(s, Status::Ok);
    assert!(pitch.is_finite());
    assert!(matches!(h.do_step(0.0, 1e-3), Status::Ok | Status::Discard));
}

/// fuzz/parameters, finding 2: `planet.mu` = 2.2e-308 (inside its range
/// (0, 1e22]) makes the CM's velocity underflow, the orbital frame NaN, and
/// nalgebra's unbounded iterative rotation extraction never returned:
/// fmi2ExitInitializationMode hung. Now it is fmi2Error with a message.
#[test]
fn tiny_planet_mu_is_an_error_not_a_hang() {
    for mu in [f64::MIN_POSITIVE, 5e-324, 1.26e-321] {
        let h = Host::new();
        assert_eq!(h.set_param("planet.mu", mu), Status::Ok);
        assert_eq!(h.enter(), Status::Ok);
        let s = h.exit();
        if s == Status::Ok {
            // If some tiny mu still gives a usable frame, it must step.
            let (s, x) = h.get_real(vr_of("libration.pitch"));
            assert_eq!(s, Status::Ok);
            assert!(x.is_finite());
        } else {
            assert_eq!(s, Status::Error);
            assert!(
                h.last_error().contains("orbital frame") && h.last_error().contains("planet.mu"),
                "{}",
                h.last_error()
            );
        }
    }
}

/// fuzz/parameters, finding 3: an input thrust of 3.1e19 N on A (finite,
/// so accepted) held the implicit integrator at 6e-12 s steps, so one 1 ms
/// fmi2DoStep ground on for minutes towards the 5e6-step limit: a hang for
/// the host. Now inputs have ranges, and every step has a budget of
/// attempts (solver.maxSteps) that ends it with fmi2Discard and a message.
#[test]
fn absurd_thrust_step_is_discarded_quickly_not_a_hang() {
    // The fuzzer's 3.1e19 N is refused when set since the input ranges;
    // the largest allowed thrust still holds the integrator at tiny steps,
    // and the step budget (solver.maxSteps) ends such a step.
    let h = Host::new();
    assert_eq!(h.set_real(VR_REEL_RATE + 3, 3.1354e19), Status::Error);
    assert_eq!(h.set_real(VR_REEL_RATE + 3, 1e12), Status::Ok);
    assert_eq!(h.enter(), Status::Ok);
    assert_eq!(h.exit(), Status::Ok);
    let start = std::time::Instant::now();
    let status = h.do_step(0.0, 1e-3);
    eprintln!("{status:?} after {:.2} s", start.elapsed().as_secs_f64());
    if status == Status::Discard {
        let msgs = h.sink.messages.borrow();
        let discard = msgs
            .iter()
            .find(|(s, _)| *s == Status::Discard as c_int)
            .map(|(_, m)| m.as_str())
            .unwrap_or("");
        assert!(discard.contains("solver.maxSteps"), "{discard}");
        drop(msgs);
        let mut t = f64::NAN;
        // SAFETY: live instance, writable value.
        let s = unsafe { ffi::get_real_status::<M>(h.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) };
        assert_eq!(s, Status::Ok);
        assert!((0.0..1e-3).contains(&t), "{t}");
    } else {
        assert_eq!(status, Status::Ok);
    }
}

/// fuzz/state_bytes, finding 4: a serialized state (checksum recomputed,
/// so it passes the framing) whose carried SDIRK4 data gives the Jacobian's
/// block counts as 1e300: `as usize` saturates and `n_chain + n_extra`
/// overflowed, a panic in a build with overflow checks (fmi2Fatal) and a
/// wrapped sum in a release build. Now the sum (and the matrix sizes in
/// `BorderedMatrix::from_flat`) are checked, and the state is refused with
/// fmi2Error.
#[test]
fn saved_state_with_huge_block_counts_is_refused() {
    // The fuzzer's input was a state of an earlier build, whose layout has
    // moved on; the same corruption is made here on a state of this build:
    // the carried integrator data's chain block count set to 1e300.
    let h = Host::new();
    assert_eq!(h.enter(), Status::Ok);
    assert_eq!(h.exit(), Status::Ok);
    assert_eq!(h.do_step(0.0, 10.0), Status::Ok);
    let (mut st, mut blob) = h.serialized_state();
    // SAFETY: `st` is this instance's live state.
    unsafe { assert_eq!(ffi::free_fmu_state::<M>(h.c, &mut st), Status::Ok) };
    // The carried data starts [jacobian 1, start acceleration 1, blocks 22,
    // h, age, chain blocks 22, extra blocks 0] (20 segments, point ends).
    let f = |x: f64| x.to_le_bytes();
    let head: Vec<u8> = [f(1.0), f(1.0), f(22.0)].concat();
    let at = blob
        .windows(head.len())
        .rposition(|w| w == head.as_slice())
        .expect("the carried integrator data");
    let chain = at + 5 * 8;
    assert_eq!(blob[chain..chain + 8], f(22.0));
    blob[chain..chain + 8].copy_from_slice(&f(1e300));
    let n = blob.len() - 8;
    let sum = fmi2::snapshot::fnv1a64(&blob[..n]);
    blob[n..].copy_from_slice(&sum.to_le_bytes());
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: `blob` is readable for its length; `st` is writable.
    let s = unsafe {
        ffi::de_serialize_fmu_state::<M>(h.c, blob.as_ptr() as *const fmi2Byte, blob.len(), &mut st)
    };
    assert_eq!(s, Status::Error);
    assert!(st.is_null());
    assert!(
        h.last_error().contains("integrator state is inconsistent"),
        "{}",
        h.last_error()
    );
    // The instance is still usable.
    assert_eq!(h.do_step(10.0, 10.0), Status::Ok);
}

/// FMU-state layouts since 2 (one encoding throughout, issue 11): a state saved
/// by the build before it (layout 1, 4 segments after a 1 s step; the
/// fixture was serialized by that build's Tether.fmu) is refused with
/// fmi2Error and a message that names both layout versions, and the
/// instance stays usable.
#[test]
fn a_state_of_the_previous_layout_is_refused_with_a_clear_message() {
    let old = include_bytes!("fixtures/tether_state_layout1.bin");
    let h = Host::new();
    assert_eq!(h.enter(), Status::Ok);
    assert_eq!(h.exit(), Status::Ok);
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: `old` is readable for its length; `st` is writable.
    let s = unsafe {
        ffi::de_serialize_fmu_state::<M>(h.c, old.as_ptr() as *const fmi2Byte, old.len(), &mut st)
    };
    assert_eq!(s, Status::Error);
    assert!(st.is_null());
    let e = h.last_error();
    assert!(
        e.contains("layout version 1")
            && e.contains(&format!(
                "reads layout version {}",
                fmu_core::snapshot::LAYOUT_VERSION
            )),
        "{e}"
    );
    assert_eq!(h.do_step(0.0, 1.0), Status::Ok);
}

/// fuzz/state_bytes, finding 6: a saved state's communication time (the
/// FMI layer's) and the model's time were not compared, so a state forged
/// to say 196608 s while the model stood at 3 s restored with fmi2OK, and
/// the next fmi2DoStep integrated from 3 s to 196608 s. Now such a state
/// is refused with fmi2Error naming both times.
#[test]
fn a_state_whose_two_times_differ_is_refused() {
    let h = Host::new();
    assert_eq!(h.enter(), Status::Ok);
    assert_eq!(h.exit(), Status::Ok);
    for k in 0..3 {
        assert_eq!(h.do_step(f64::from(k), 1.0), Status::Ok);
    }
    let (mut st, blob) = h.serialized_state();
    let guid = fmi2::xml::guid(&M::model_info());
    let magic = fmi2::instance::STATE_MAGIC;
    let mut payload = fmi2::snapshot::open(&blob, &magic, &guid).unwrap().to_vec();
    assert_eq!(
        payload[..8],
        3.0f64.to_le_bytes(),
        "the face's time comes first"
    );
    payload[..8].copy_from_slice(&196608.0f64.to_le_bytes());
    let forged = fmi2::snapshot::seal(&magic, &guid, &payload);
    let mut bad: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: `forged` is readable for its length; `bad` is writable.
    let s = unsafe {
        ffi::de_serialize_fmu_state::<M>(
            h.c,
            forged.as_ptr() as *const fmi2Byte,
            forged.len(),
            &mut bad,
        )
    };
    assert_eq!(s, Status::Error);
    assert!(bad.is_null());
    assert!(
        h.last_error()
            .contains("communication time is 196608 s but the model's time is 3 s"),
        "{}",
        h.last_error()
    );
    // The genuine state still restores, and the instance steps on.
    // SAFETY: `st` is this instance's live state.
    unsafe {
        assert_eq!(ffi::set_fmu_state::<M>(h.c, st), Status::Ok);
        assert_eq!(ffi::free_fmu_state::<M>(h.c, &mut st), Status::Ok);
    }
    assert_eq!(h.do_step(3.0, 1.0), Status::Ok);
}
