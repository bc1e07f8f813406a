//! The panic guard of the FMI 3.0 face, on fmi2's mock model (a mass on a
//! spring whose step panics from `test.panicAt` on), its value references
//! moved up by 100 ([`Shifted`]: the mock's `m` has 0, FMI 3.0's `time`):
//! a panic inside the model is fmi3Fatal with a message, never an abort,
//! and leaves the instance in Fatal, where every call but fmi3FreeInstance
//! is refused.

#[path = "../../fmi2/tests/common/mod.rs"]
mod common;

use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

use common::Mock;
use fmi3::ffi::{lifecycle, step, values};
use fmi3::types::*;
use fmi3::State;
use fmu_core::snapshot::{Reader, Writer};
use fmu_core::variables::ModelInfo;
use fmu_core::{CoSimulation, Experiment, InstanceContext, Logger, StepOutcome};

const SHIFT: u32 = 100;
const VR_PANIC_AT: u32 = common::VR_PANIC_AT + SHIFT;
const VR_X: u32 = common::VR_X + SHIFT;

/// [`Mock`] with every value reference plus [`SHIFT`].
struct Shifted(Mock);

impl CoSimulation for Shifted {
    fn model_info() -> ModelInfo {
        let mut info = Mock::model_info();
        for v in &mut info.variables {
            v.value_reference += SHIFT;
        }
        info
    }
    fn instantiate(ctx: &InstanceContext) -> Self {
        Shifted(Mock::instantiate(ctx))
    }
    fn setup_experiment(&mut self, e: Experiment) {
        self.0.setup_experiment(e)
    }
    fn exit_initialization_mode(&mut self, log: &Logger) -> Result<(), String> {
        self.0.exit_initialization_mode(log)
    }
    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        self.0.get_real(vr - SHIFT)
    }
    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        self.0.get_integer(vr - SHIFT)
    }
    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        self.0.get_boolean(vr - SHIFT)
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        self.0.set_real(vr - SHIFT, value)
    }
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        self.0.set_integer(vr - SHIFT, value)
    }
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        self.0.set_boolean(vr - SHIFT, value)
    }
    fn do_step(&mut self, t: f64, h: f64, log: &Logger) -> StepOutcome {
        self.0.do_step(t, h, log)
    }
    fn save_state(&self, w: &mut Writer) {
        self.0.save_state(w)
    }
    fn load_state(&mut self, r: &mut Reader) -> Result<(), String> {
        self.0.load_state(r)
    }
}

#[derive(Default)]
struct Sink {
    messages: Mutex<Vec<(Status, String)>>,
}

unsafe extern "C" fn record(env: *mut c_void, status: Status, _c: *const c_char, m: *const c_char) {
    // SAFETY: env is the test's Sink; m a NUL-terminated message.
    let sink = unsafe { &*(env as *const Sink) };
    let m = unsafe { CStr::from_ptr(m) }.to_string_lossy().into_owned();
    sink.messages.lock().unwrap().push((status, m));
}

fn step(c: fmi3Instance, t: f64, h: f64) -> Status {
    let (mut e, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
    // SAFETY: a live (or Fatal) instance, writable out-arguments.
    unsafe { step::do_step::<Shifted>(c, t, h, 1, &mut e, &mut term, &mut early, &mut last) }
}

#[test]
fn a_panic_in_a_step_is_fatal_not_an_abort() {
    let sink = Box::<Sink>::default();
    let token = CString::new(lifecycle::fresh_token::<Shifted>()).unwrap();
    let request = lifecycle::CoSimulationRequest {
        instance_name: c"panic".as_ptr(),
        instantiation_token: token.as_ptr(),
        resource_path: std::ptr::null(),
        logging_on: FMI3_FALSE,
        event_mode_used: FMI3_FALSE,
        early_return_allowed: FMI3_FALSE,
        n_required_intermediate_variables: 0,
        instance_environment: &*sink as *const Sink as *mut c_void,
        log_message: Some(record),
    };
    // SAFETY: valid strings and callback; the sink outlives the instance.
    let c = unsafe {
        lifecycle::instantiate_co_simulation::<Shifted>(request, lifecycle::fresh_token::<Shifted>)
    };
    assert!(!c.is_null(), "{:?}", sink.messages.lock().unwrap());
    // SAFETY: a live instance, one value reference and value each.
    unsafe {
        assert_eq!(
            values::set_float64::<Shifted>(c, &VR_PANIC_AT, 1, &0.1, 1),
            Status::Ok
        );
        assert_eq!(
            lifecycle::enter_initialization_mode::<Shifted>(c, 0, 0.0, 0.0, 0, 0.0),
            Status::Ok
        );
        assert_eq!(
            lifecycle::exit_initialization_mode::<Shifted>(c),
            Status::Ok
        );
    }
    assert_eq!(step(c, 0.0, 0.1), Status::Ok);
    assert_eq!(step(c, 0.1, 0.1), Status::Fatal);
    let (status, message) = sink.messages.lock().unwrap().last().cloned().unwrap();
    assert_eq!(status, Status::Fatal);
    assert!(
        message.contains("fmi3DoStep: internal error (panic): mock panic"),
        "{message}"
    );
    // SAFETY: the instance is still allocated (Fatal).
    assert_eq!(
        unsafe { fmi3::ffi::instance_state::<Shifted>(c) },
        Some(State::Fatal)
    );
    let mut x = 0.0;
    // SAFETY: as above.
    unsafe {
        assert_eq!(
            values::get_float64::<Shifted>(c, &VR_X, 1, &mut x, 1),
            Status::Error
        );
        assert_eq!(lifecycle::reset::<Shifted>(c), Status::Error);
    }
    assert_eq!(step(c, 0.2, 0.1), Status::Error);
    assert!(sink
        .messages
        .lock()
        .unwrap()
        .last()
        .unwrap()
        .1
        .contains("Fatal"));
    // SAFETY: freed once.
    unsafe { lifecycle::free_instance::<Shifted>(c) };
}
