//! A mock model (1-DOF mass-spring) and a host harness for the tests.
#![allow(dead_code)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

use fmi2::ffi;
use fmi2::snapshot::{Reader, Writer};
use fmi2::types::*;
use fmi2::variables::*;
use fmi2::{CoSimulation, Experiment, InstanceContext, StepOutcome};
use fmi2::{FmiState, Logger};

pub const VR_M: u32 = 0;
pub const VR_K: u32 = 1;
pub const VR_F: u32 = 2;
pub const VR_X: u32 = 3;
pub const VR_V: u32 = 4;
pub const VR_X0: u32 = 5;
pub const VR_METHOD: u32 = 6;
pub const VR_STEPS: u32 = 7;
pub const VR_MOVING: u32 = 8;
pub const VR_PANIC_AT: u32 = 9;
pub const VR_DISCARD_AT: u32 = 10;
pub const VR_ERROR_AT: u32 = 11;
pub const VR_LABEL: u32 = 12;
pub const VR_OMEGA: u32 = 13;
pub const VR_C0: u32 = 14;
pub const VR_NSUB: u32 = 15;
pub const VR_DAMPED: u32 = 16;

/// Mass-spring `m x'' = F - k x`, sub-stepped with symplectic Euler
/// (method 1) or velocity Verlet (method 2).
#[derive(Clone, Debug, PartialEq)]
pub struct Mock {
    pub m: f64,
    pub k: f64,
    pub f: f64,
    pub x0: f64,
    pub method: i32,
    pub nsub: i32,
    pub panic_at: f64,
    pub discard_at: f64,
    pub error_at: f64,
    pub label: String,
    pub damped: bool,
    pub x: f64,
    pub v: f64,
    pub t: f64,
    pub steps: i32,
    pub tolerance: Option<f64>,
}

impl CoSimulation for Mock {
    const MAX_COMMUNICATION_STEP: f64 = 1e6;

    fn model_info() -> ModelInfo {
        ModelInfo {
            model_name: "Mock".into(),
            model_identifier: "Mock".into(),
            description: "1-DOF mass-spring test model; 100% synthetic #1".into(),
            author: "fmi2 tests".into(),
            version: "1.0".into(),
            generation_tool: "fmi2 crate tests".into(),
            log_categories: vec![LogCategory::new("logMock", "mock messages")],
            default_experiment: Some(DefaultExperiment {
                start_time: 0.0,
                stop_time: 10.0,
                step_size: 0.1,
                tolerance: None,
            }),
            unit_definitions: vec![
                Unit::si("kg", [1, 0, 0, 0, 0, 0, 0, 0]),
                Unit::si("m", [0, 1, 0, 0, 0, 0, 0, 0]).with_display_unit("mm", 0.001, 0.0),
                Unit::si("m/s", [0, 1, -1, 0, 0, 0, 0, 0]),
                Unit::si("N", [1, 1, -2, 0, 0, 0, 0, 0]),
                Unit::si("N/m", [1, 0, -2, 0, 0, 0, 0, 0]),
                Unit::si("rad/s", [0, 0, -1, 0, 0, 0, 0, 1]),
                Unit::si("s", [0, 0, 1, 0, 0, 0, 0, 0]),
            ],
            type_definitions: vec![EnumerationType::new(
                "Method",
                &[
                    ("euler", 1, "symplectic Euler"),
                    ("verlet", 2, "velocity Verlet"),
                ],
            )],
            variables: vec![
                ScalarVariable::real("m", VR_M)
                    .causality(Causality::Parameter)
                    .variability(Variability::Fixed)
                    .unit("kg")
                    .min(0.0)
                    .start(1.0)
                    .description("mass"),
                ScalarVariable::real("k", VR_K)
                    .causality(Causality::Parameter)
                    .variability(Variability::Tunable)
                    .unit("N/m")
                    .start(4.0),
                ScalarVariable::real("F", VR_F)
                    .causality(Causality::Input)
                    .unit("N")
                    .start(0.0),
                ScalarVariable::real("x", VR_X)
                    .causality(Causality::Output)
                    .unit("m"),
                ScalarVariable::real("v", VR_V)
                    .causality(Causality::Output)
                    .unit("m/s"),
                ScalarVariable::real("x0", VR_X0)
                    .causality(Causality::Parameter)
                    .variability(Variability::Fixed)
                    .unit("m")
                    .display_unit("mm")
                    .start(1e-1),
                ScalarVariable::enumeration("method", VR_METHOD, "Method")
                    .causality(Causality::Parameter)
                    .variability(Variability::Fixed)
                    .start(1),
                ScalarVariable::integer("steps", VR_STEPS)
                    .causality(Causality::Output)
                    .variability(Variability::Discrete),
                ScalarVariable::boolean("moving", VR_MOVING)
                    .causality(Causality::Output)
                    .variability(Variability::Discrete),
                ScalarVariable::real("test.panicAt", VR_PANIC_AT)
                    .causality(Causality::Parameter)
                    .variability(Variability::Tunable)
                    .unit("s")
                    .start(-1.0),
                ScalarVariable::real("test.discardAt", VR_DISCARD_AT)
                    .causality(Causality::Parameter)
                    .variability(Variability::Tunable)
                    .unit("s")
                    .start(-1.0),
                ScalarVariable::real("test.errorAt", VR_ERROR_AT)
                    .causality(Causality::Parameter)
                    .variability(Variability::Tunable)
                    .unit("s")
                    .start(-1.0),
                ScalarVariable::string("label", VR_LABEL)
                    .causality(Causality::Parameter)
                    .variability(Variability::Fixed)
                    .start("mock"),
                ScalarVariable::real("omega", VR_OMEGA)
                    .causality(Causality::CalculatedParameter)
                    .variability(Variability::Fixed)
                    .unit("rad/s"),
                ScalarVariable::real("c0", VR_C0)
                    .causality(Causality::Output)
                    .variability(Variability::Constant)
                    .start(42.0),
                ScalarVariable::integer("nSub", VR_NSUB)
                    .causality(Causality::Parameter)
                    .variability(Variability::Fixed)
                    .min(1)
                    .start(10),
                ScalarVariable::boolean("damped", VR_DAMPED)
                    .causality(Causality::Parameter)
                    .variability(Variability::Fixed)
                    .start(false),
            ],
            might_return_early: false,
        }
    }

    fn instantiate(_ctx: &InstanceContext) -> Self {
        Mock {
            m: 1.0,
            k: 4.0,
            f: 0.0,
            x0: 0.1,
            method: 1,
            nsub: 10,
            panic_at: -1.0,
            discard_at: -1.0,
            error_at: -1.0,
            label: "mock".into(),
            damped: false,
            x: 0.0,
            v: 0.0,
            t: 0.0,
            steps: 0,
            tolerance: None,
        }
    }

    fn setup_experiment(&mut self, e: Experiment) {
        self.t = e.start_time;
        self.tolerance = e.tolerance;
    }

    fn exit_initialization_mode(&mut self, log: &Logger) -> Result<(), String> {
        if self.m.is_nan() || self.m <= 0.0 {
            return Err(format!(
                "m = {} must be > 0 (allowed range (0, inf))",
                self.m
            ));
        }
        if self.nsub < 1 {
            return Err(format!("nSub = {} must be >= 1", self.nsub));
        }
        self.x = self.x0;
        self.v = 0.0;
        log.event("mock initialized");
        Ok(())
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        Ok(match vr {
            VR_M => self.m,
            VR_K => self.k,
            VR_F => self.f,
            VR_X => self.x,
            VR_V => self.v,
            VR_X0 => self.x0,
            VR_PANIC_AT => self.panic_at,
            VR_DISCARD_AT => self.discard_at,
            VR_ERROR_AT => self.error_at,
            VR_OMEGA => (self.k / self.m).sqrt(),
            VR_C0 => 42.0,
            _ => return Err(format!("no Real {vr}")),
        })
    }

    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        match vr {
            VR_METHOD => Ok(self.method),
            VR_STEPS => Ok(self.steps),
            VR_NSUB => Ok(self.nsub),
            _ => Err(format!("no Integer {vr}")),
        }
    }

    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        match vr {
            VR_MOVING => Ok(self.v != 0.0),
            VR_DAMPED => Ok(self.damped),
            _ => Err(format!("no Boolean {vr}")),
        }
    }

    fn get_string(&mut self, vr: u32) -> Result<String, String> {
        match vr {
            VR_LABEL => Ok(self.label.clone()),
            _ => Err(format!("no String {vr}")),
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        if value.is_nan() {
            return Err(format!("value reference {vr}: NaN is not allowed"));
        }
        match vr {
            VR_M => self.m = value,
            VR_K => self.k = value,
            VR_F => self.f = value,
            VR_X0 => self.x0 = value,
            VR_PANIC_AT => self.panic_at = value,
            VR_DISCARD_AT => self.discard_at = value,
            VR_ERROR_AT => self.error_at = value,
            _ => return Err(format!("cannot set Real {vr}")),
        }
        Ok(())
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        match vr {
            VR_METHOD if value == 1 || value == 2 => self.method = value,
            VR_METHOD => return Err(format!("method = {value} must be 1 or 2")),
            VR_NSUB => self.nsub = value,
            _ => return Err(format!("cannot set Integer {vr}")),
        }
        Ok(())
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        match vr {
            VR_DAMPED => self.damped = value,
            _ => return Err(format!("cannot set Boolean {vr}")),
        }
        Ok(())
    }

    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), String> {
        match vr {
            VR_LABEL => self.label = value.to_owned(),
            _ => return Err(format!("cannot set String {vr}")),
        }
        Ok(())
    }

    fn do_step(&mut self, current_time: f64, step: f64, log: &Logger) -> StepOutcome {
        if self.panic_at >= 0.0 && current_time >= self.panic_at {
            panic!("mock panic at t = {current_time}");
        }
        if self.error_at >= 0.0 && current_time >= self.error_at {
            return StepOutcome::Error(format!("mock error at t = {current_time}"));
        }
        if self.discard_at >= 0.0 && current_time >= self.discard_at {
            return StepOutcome::Discard {
                last_successful_time: current_time,
                message: "mock discard".into(),
            };
        }
        let h = step / self.nsub as f64;
        let c = if self.damped { 0.5 } else { 0.0 };
        for _ in 0..self.nsub {
            let a = |x: f64, v: f64| (self.f - self.k * x - c * v) / self.m;
            if self.method == 1 {
                self.v += h * a(self.x, self.v);
                self.x += h * self.v;
            } else {
                let a0 = a(self.x, self.v);
                self.x += h * self.v + 0.5 * h * h * a0;
                let a1 = a(self.x, self.v);
                self.v += 0.5 * h * (a0 + a1);
            }
        }
        self.t = current_time + step;
        self.steps += 1;
        if log.debug_enabled("logSolver") {
            log.solver(&format!("step {} done, x = {}", self.steps, self.x));
        }
        StepOutcome::Complete
    }

    fn save_state(&self, w: &mut Writer) {
        for x in [
            self.m,
            self.k,
            self.f,
            self.x0,
            self.panic_at,
            self.discard_at,
            self.error_at,
            self.x,
            self.v,
            self.t,
        ] {
            w.f64(x);
        }
        w.opt_f64(self.tolerance);
        for i in [self.method, self.nsub, self.steps] {
            w.i32(i);
        }
        w.bool(self.damped);
        w.bytes(self.label.as_bytes());
    }

    fn load_state(&mut self, r: &mut Reader) -> Result<(), String> {
        let mut f = [0.0; 10];
        for x in f.iter_mut() {
            *x = r.f64()?;
        }
        let tolerance = r.opt_f64()?;
        let (method, nsub, steps) = (r.i32()?, r.i32()?, r.i32()?);
        let damped = r.bool()?;
        let label = std::str::from_utf8(r.bytes()?)
            .map_err(|_| "mock state label is not UTF-8".to_owned())?;
        let [m, k, f, x0, panic_at, discard_at, error_at, x, v, t] = f;
        *self = Mock {
            m,
            k,
            f,
            x0,
            panic_at,
            discard_at,
            error_at,
            x,
            v,
            t,
            tolerance,
            method,
            nsub,
            steps,
            damped,
            label: label.to_owned(),
        };
        Ok(())
    }
}

/// One recorded log call.
#[derive(Clone, Debug, PartialEq)]
pub struct LogLine {
    pub instance: String,
    pub status: c_int,
    pub category: String,
    /// The raw message (a printf format string, `%` and `#` escaped).
    pub message: String,
}

/// Where the test logger records; passed as componentEnvironment.
#[derive(Default)]
pub struct Sink {
    pub lines: Mutex<Vec<LogLine>>,
}

unsafe fn string(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".into()
    } else {
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The test logger. Rust cannot define C-variadic functions on stable, so
/// this has the five fixed parameters and is cast to the variadic type;
/// on the C ABIs Rust supports, a variadic call with no variadic arguments
/// is compatible with it (and the layer never passes any).
unsafe extern "C" fn record(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let sink = unsafe { &*(env as *const Sink) };
    let line = unsafe {
        LogLine {
            instance: string(instance),
            status,
            category: string(category),
            message: string(message),
        }
    };
    sink.lines.lock().unwrap().push(line);
}

pub fn test_logger() -> fmi2CallbackLogger {
    type Fixed =
        unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
    // SAFETY: see `record`.
    unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(record) }
}

/// A host driving one instance through the generic functions.
pub struct Host {
    pub sink: Box<Sink>,
    pub c: fmi2Component,
}

pub fn guid() -> String {
    fmi2::xml::guid(&Mock::model_info())
}

pub fn callbacks(sink: &Sink, with_logger: bool) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: with_logger.then(test_logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: sink as *const Sink as *mut c_void,
    }
}

/// Instantiate with the given arguments; `None` for NULL pointers.
pub fn try_instantiate(
    sink: &Sink,
    name: Option<&str>,
    fmu_type: c_int,
    guid: Option<&str>,
    resources: Option<&str>,
    logging_on: bool,
) -> fmi2Component {
    let name = name.map(|s| CString::new(s).unwrap());
    let guid = guid.map(|s| CString::new(s).unwrap());
    let res = resources.map(|s| CString::new(s).unwrap());
    let cb = Box::new(callbacks(sink, true));
    let p = |s: &Option<CString>| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr());
    let c = unsafe {
        ffi::instantiate::<Mock>(
            p(&name),
            fmu_type,
            p(&guid),
            p(&res),
            &*cb,
            FMI2_FALSE,
            if logging_on { FMI2_TRUE } else { FMI2_FALSE },
        )
    };
    // The host may free its callback struct right away.
    drop(cb);
    c
}

impl Host {
    pub fn new(logging_on: bool) -> Host {
        let sink = Box::<Sink>::default();
        let c = try_instantiate(
            &sink,
            Some("inst"),
            FMI2_CO_SIMULATION,
            Some(&guid()),
            Some("file:///tmp/res"),
            logging_on,
        );
        assert!(!c.is_null(), "{:?}", sink.lines.lock().unwrap());
        Host { sink, c }
    }

    /// Instantiated, set up at t0 = 0, initialized: state StepComplete.
    pub fn initialized() -> Host {
        let h = Host::new(false);
        assert_eq!(h.setup(0.0), Status::Ok);
        assert_eq!(
            unsafe { ffi::enter_initialization_mode::<Mock>(h.c) },
            Status::Ok
        );
        assert_eq!(
            unsafe { ffi::exit_initialization_mode::<Mock>(h.c) },
            Status::Ok
        );
        h
    }

    pub fn setup(&self, t0: f64) -> Status {
        unsafe { ffi::setup_experiment::<Mock>(self.c, FMI2_FALSE, 0.0, t0, FMI2_TRUE, 10.0) }
    }

    pub fn lines(&self) -> Vec<LogLine> {
        self.sink.lines.lock().unwrap().clone()
    }

    pub fn clear(&self) {
        self.sink.lines.lock().unwrap().clear();
    }

    /// Whether some message contains `needle`.
    pub fn logged(&self, needle: &str) -> bool {
        self.lines().iter().any(|l| l.message.contains(needle))
    }

    pub fn last(&self) -> String {
        self.lines()
            .last()
            .map(|l| l.message.clone())
            .unwrap_or_default()
    }

    pub fn get_real(&self, vrs: &[u32]) -> Result<Vec<f64>, Status> {
        let mut out = vec![0.0; vrs.len()];
        match unsafe { ffi::get_real::<Mock>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) } {
            Status::Ok => Ok(out),
            s => Err(s),
        }
    }

    pub fn set_real(&self, vrs: &[u32], vals: &[f64]) -> Status {
        unsafe { ffi::set_real::<Mock>(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }

    pub fn get_integer(&self, vrs: &[u32]) -> Result<Vec<i32>, Status> {
        let mut out = vec![0; vrs.len()];
        match unsafe { ffi::get_integer::<Mock>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
        {
            Status::Ok => Ok(out),
            s => Err(s),
        }
    }

    pub fn set_integer(&self, vrs: &[u32], vals: &[i32]) -> Status {
        unsafe { ffi::set_integer::<Mock>(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }

    pub fn get_boolean(&self, vrs: &[u32]) -> Result<Vec<i32>, Status> {
        let mut out = vec![7; vrs.len()];
        match unsafe { ffi::get_boolean::<Mock>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
        {
            Status::Ok => Ok(out),
            s => Err(s),
        }
    }

    pub fn set_boolean(&self, vrs: &[u32], vals: &[i32]) -> Status {
        unsafe { ffi::set_boolean::<Mock>(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }

    pub fn do_step(&self, t: f64, h: f64) -> Status {
        unsafe { ffi::do_step::<Mock>(self.c, t, h, FMI2_TRUE) }
    }

    pub fn get_state(&self, state: &mut fmi2FMUstate) -> Status {
        unsafe { ffi::get_fmu_state::<Mock>(self.c, state) }
    }

    pub fn set_state(&self, state: fmi2FMUstate) -> Status {
        unsafe { ffi::set_fmu_state::<Mock>(self.c, state) }
    }

    pub fn free_state(&self, state: &mut fmi2FMUstate) -> Status {
        unsafe { ffi::free_fmu_state::<Mock>(self.c, state) }
    }

    pub fn serialize(&self, state: fmi2FMUstate) -> Result<Vec<u8>, Status> {
        let mut size = 0usize;
        let s = unsafe { ffi::serialized_fmu_state_size::<Mock>(self.c, state, &mut size) };
        if s != Status::Ok {
            return Err(s);
        }
        let mut buf = vec![0u8; size];
        let s = unsafe {
            ffi::serialize_fmu_state::<Mock>(self.c, state, buf.as_mut_ptr() as *mut fmi2Byte, size)
        };
        if s != Status::Ok {
            return Err(s);
        }
        Ok(buf)
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, Status> {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        match unsafe {
            ffi::de_serialize_fmu_state::<Mock>(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut state,
            )
        } {
            Status::Ok => Ok(state),
            s => Err(s),
        }
    }

    pub fn state(&self) -> Option<FmiState> {
        unsafe { ffi::instance_state::<Mock>(self.c) }
    }
}

impl Drop for Host {
    fn drop(&mut self) {
        unsafe { ffi::free_instance::<Mock>(self.c) };
    }
}
