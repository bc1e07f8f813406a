//! The host side shared by the fuzz targets: the FMI 2.0 C functions that
//! Tether's binary exports (declared here as a C host declares them and
//! linked from the `fmi2-tether` rlib, so every call goes through the real
//! `extern "C"` symbols), a logger callback that records every message, and checks that
//! every non-OK status came with a message.
//!
//! The harness may use `unsafe` (it plays the C host); the library may not.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use std::cell::RefCell;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::{LazyLock, OnceLock};

use fmu_core::table::{Access, Base};
use fmu_core::CoSimulation;
// Linked for its exported fmi2* symbols, declared below.
use tether_fmi2 as _;

pub mod fmi3;

pub use fmi2::types::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Component, fmi2FMUstate,
    fmi2Integer, fmi2Real, fmi2String, fmi2ValueReference, Status, FMI2_CO_SIMULATION, FMI2_FALSE,
    FMI2_LAST_SUCCESSFUL_TIME, FMI2_TRUE,
};
pub use fmu_core::table::Range;
pub use fmu_core::Value;

/// The FMI type of a parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    /// Integer or Enumeration.
    Integer,
    Boolean,
}

/// One parameter of Tether's variable table.
#[derive(Clone, Debug)]
pub struct ParamSpec {
    pub name: String,
    pub vr: u32,
    pub kind: Kind,
    /// Supported values (Booleans: [0, 1]).
    pub range: Range,
    pub default: Value,
}

/// The parameters, in value-reference order (the order the corpora's
/// parameter indices refer to).
pub static PARAMETERS: LazyLock<Vec<ParamSpec>> = LazyLock::new(|| {
    use fmu_core::variables::Causality;
    tether_fmu::interface::table()
        .rows()
        .iter()
        // Numeric and Boolean parameters: the String one (a file to write,
        // analysis.exportFile) has its cases in the misuse suite instead,
        // so that fuzzing writes no files.
        .filter(|r| {
            r.causality == Causality::Parameter && matches!(r.access, Access::Setting { .. })
        })
        .filter_map(|r| {
            let kind = match r.base() {
                Base::Real => Kind::Real,
                Base::Integer => Kind::Integer,
                Base::Boolean => Kind::Boolean,
                Base::String => return None,
            };
            Some(ParamSpec {
                name: r.name.clone(),
                vr: r.vr,
                kind,
                range: r.range.unwrap_or(Range::closed(0.0, 1.0)),
                default: r.start.unwrap_or(Value::Boolean(false)),
            })
        })
        .collect()
});

// The symbols `fmi2::export_fmi2!` emits in crates/fmus/fmi2-tether.
unsafe extern "C" {
    pub fn fmi2GetTypesPlatform() -> *const c_char;
    pub fn fmi2GetVersion() -> *const c_char;
    pub fn fmi2SetDebugLogging(
        c: fmi2Component,
        on: fmi2Boolean,
        n: usize,
        cats: *const fmi2String,
    ) -> Status;
    pub fn fmi2Instantiate(
        name: fmi2String,
        fmu_type: c_int,
        guid: fmi2String,
        resources: fmi2String,
        functions: *const fmi2CallbackFunctions,
        visible: fmi2Boolean,
        logging_on: fmi2Boolean,
    ) -> fmi2Component;
    pub fn fmi2FreeInstance(c: fmi2Component);
    pub fn fmi2SetupExperiment(
        c: fmi2Component,
        tol_defined: fmi2Boolean,
        tol: fmi2Real,
        start: fmi2Real,
        stop_defined: fmi2Boolean,
        stop: fmi2Real,
    ) -> Status;
    pub fn fmi2EnterInitializationMode(c: fmi2Component) -> Status;
    pub fn fmi2ExitInitializationMode(c: fmi2Component) -> Status;
    pub fn fmi2Terminate(c: fmi2Component) -> Status;
    pub fn fmi2Reset(c: fmi2Component) -> Status;
    pub fn fmi2GetReal(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        v: *mut fmi2Real,
    ) -> Status;
    pub fn fmi2GetInteger(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        v: *mut fmi2Integer,
    ) -> Status;
    pub fn fmi2GetBoolean(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        v: *mut fmi2Boolean,
    ) -> Status;
    pub fn fmi2GetString(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        v: *mut fmi2String,
    ) -> Status;
    pub fn fmi2SetReal(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        v: *const fmi2Real,
    ) -> Status;
    pub fn fmi2SetInteger(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        v: *const fmi2Integer,
    ) -> Status;
    pub fn fmi2SetBoolean(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        v: *const fmi2Boolean,
    ) -> Status;
    pub fn fmi2SetString(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        v: *const fmi2String,
    ) -> Status;
    pub fn fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> Status;
    pub fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> Status;
    pub fn fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> Status;
    pub fn fmi2SerializedFMUstateSize(
        c: fmi2Component,
        s: fmi2FMUstate,
        size: *mut usize,
    ) -> Status;
    pub fn fmi2SerializeFMUstate(
        c: fmi2Component,
        s: fmi2FMUstate,
        buf: *mut fmi2Byte,
        size: usize,
    ) -> Status;
    pub fn fmi2DeSerializeFMUstate(
        c: fmi2Component,
        buf: *const fmi2Byte,
        size: usize,
        s: *mut fmi2FMUstate,
    ) -> Status;
    pub fn fmi2GetDirectionalDerivative(
        c: fmi2Component,
        vu: *const fmi2ValueReference,
        nu: usize,
        vk: *const fmi2ValueReference,
        nk: usize,
        dvk: *const fmi2Real,
        dvu: *mut fmi2Real,
    ) -> Status;
    pub fn fmi2SetRealInputDerivatives(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        order: *const fmi2Integer,
        v: *const fmi2Real,
    ) -> Status;
    pub fn fmi2GetRealOutputDerivatives(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        order: *const fmi2Integer,
        v: *mut fmi2Real,
    ) -> Status;
    pub fn fmi2DoStep(
        c: fmi2Component,
        t: fmi2Real,
        h: fmi2Real,
        no_set_prior: fmi2Boolean,
    ) -> Status;
    pub fn fmi2CancelStep(c: fmi2Component) -> Status;
    pub fn fmi2GetStatus(c: fmi2Component, kind: c_int, v: *mut c_int) -> Status;
    pub fn fmi2GetRealStatus(c: fmi2Component, kind: c_int, v: *mut fmi2Real) -> Status;
    pub fn fmi2GetIntegerStatus(c: fmi2Component, kind: c_int, v: *mut fmi2Integer) -> Status;
    pub fn fmi2GetBooleanStatus(c: fmi2Component, kind: c_int, v: *mut fmi2Boolean) -> Status;
    pub fn fmi2GetStringStatus(c: fmi2Component, kind: c_int, v: *mut fmi2String) -> Status;
}

/// The model's GUID (as in its modelDescription.xml).
pub fn guid() -> &'static CStr {
    static G: OnceLock<CString> = OnceLock::new();
    G.get_or_init(|| {
        CString::new(fmi2::xml::guid(&tether_fmu::Fmu::model_info())).expect("GUID has no NUL")
    })
}

/// One variable of the model, as the modelDescription lists it.
#[derive(Clone, Debug)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub base: fmi2::variables::BaseType,
    pub output: bool,
    pub input: bool,
}

/// Every variable of the model.
pub fn variables() -> &'static [Var] {
    static V: OnceLock<Vec<Var>> = OnceLock::new();
    V.get_or_init(|| {
        use fmi2::variables::Causality;
        tether_fmu::Fmu::model_info()
            .variables
            .iter()
            .map(|v| Var {
                name: v.name.clone(),
                vr: v.value_reference,
                base: v.base_type(),
                output: v.causality == Causality::Output,
                input: v.causality == Causality::Input,
            })
            .collect()
    })
}

/// The value references of the outputs of one base type.
pub fn outputs_of(base: fmi2::variables::BaseType) -> Vec<u32> {
    variables()
        .iter()
        .filter(|v| v.output && v.base == base)
        .map(|v| v.vr)
        .collect()
}

/// One logged message.
#[derive(Clone, Debug)]
pub struct Message {
    pub status: c_int,
    pub category: String,
    pub message: String,
}

/// Where the logger records; passed as `componentEnvironment`.
#[derive(Default, Debug)]
pub struct Sink {
    pub messages: RefCell<Vec<Message>>,
}

impl Sink {
    pub fn len(&self) -> usize {
        self.messages.borrow().len()
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Messages logged since `mark` (a previous [`Sink::len`]).
    pub fn since(&self, mark: usize) -> Vec<Message> {
        let m = self.messages.borrow();
        m.get(mark..).unwrap_or(&m[..]).to_vec()
    }
    /// Keep the sink small across long sequences.
    pub fn clear(&self) {
        self.messages.borrow_mut().clear();
    }
}

unsafe fn string(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".to_string()
    } else {
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The logger. Rust cannot define a C-variadic function on stable, so this
/// takes the five fixed arguments and is cast to the variadic type (the FMU
/// escapes `%`, so it never passes variadic arguments; on x86-64 a variadic
/// call without them is a plain call).
unsafe extern "C" fn record(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    assert!(
        !env.is_null(),
        "logger called with a NULL componentEnvironment"
    );
    assert!(
        !instance.is_null(),
        "logger called with a NULL instance name"
    );
    assert!(!message.is_null(), "logger called with a NULL message");
    let sink = unsafe { &*(env as *const Sink) };
    let m = Message {
        status,
        category: unsafe { string(category) },
        message: unsafe { string(message) },
    };
    assert!(
        (0..=5).contains(&status),
        "logger called with status {status}: {m:?}"
    );
    let mut v = sink.messages.borrow_mut();
    if v.len() > 10_000 {
        v.clear();
    }
    v.push(m);
}

/// The recording logger as the FMI callback type.
pub fn logger() -> fmi2CallbackLogger {
    type Fixed =
        unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
    // SAFETY: see `record`.
    unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(record) }
}

/// Callbacks with the recording logger writing into `sink`.
pub fn callbacks(sink: &Sink, with_logger: bool) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: with_logger.then(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: sink as *const Sink as *mut c_void,
    }
}

/// Instantiate a co-simulation instance with the right GUID.
pub unsafe fn instantiate(
    name: &CStr,
    cbs: &fmi2CallbackFunctions,
    logging_on: bool,
) -> fmi2Component {
    unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid().as_ptr(),
            c"".as_ptr(),
            cbs,
            FMI2_FALSE,
            if logging_on { FMI2_TRUE } else { FMI2_FALSE },
        )
    }
}

/// Check the rule "every status other than fmi2OK comes with a message":
/// `status` was returned by `func` while the sink grew from `mark`.
/// `expect_messages` is false when the host cannot receive any (no logger,
/// or it disabled a status category).
pub fn check_message(sink: &Sink, mark: usize, func: &str, status: Status, expect_messages: bool) {
    if status == Status::Ok || !expect_messages {
        return;
    }
    let msgs = sink.since(mark);
    assert!(
        msgs.iter().any(|m| m.status != 0),
        "{func} returned {} without logging a message of a non-OK status (messages: {msgs:?})",
        status.name()
    );
    if status >= Status::Error {
        assert!(
            msgs.iter().any(|m| m.status >= Status::Error as c_int),
            "{func} returned {} but logged no error message (messages: {msgs:?})",
            status.name()
        );
    }
}

/// Serialize an FMU state through the C functions; `None` on an error.
pub unsafe fn serialize(c: fmi2Component, s: fmi2FMUstate) -> Option<Vec<u8>> {
    let mut size = 0usize;
    if unsafe { fmi2SerializedFMUstateSize(c, s, &mut size) } != Status::Ok {
        return None;
    }
    let mut buf = vec![0u8; size];
    match unsafe { fmi2SerializeFMUstate(c, s, buf.as_mut_ptr() as *mut fmi2Byte, size) } {
        Status::Ok => Some(buf),
        _ => None,
    }
}

/// FNV-1a checksum as the FMU-state framing uses it (fmu_core::snapshot).
pub fn fix_checksum(blob: &mut [u8]) {
    if blob.len() >= 8 {
        let n = blob.len() - 8;
        let sum = fmi2::snapshot::fnv1a64(&blob[..n]);
        blob[n..].copy_from_slice(&sum.to_le_bytes());
    }
}

/// The time field of a serialized FMU state (the first field of the
/// payload, after magic, layout version, GUID and payload length; see
/// fmu_core::snapshot::seal and fmi_abi::fmu_states::encode), or `None`
/// when the bytes are too short to hold it.
pub fn state_time(blob: &[u8]) -> Option<f64> {
    let mut r = fmu_core::snapshot::Reader::new(blob);
    r.take(12).ok()?;
    r.bytes().ok()?;
    let payload = r.bytes().ok()?;
    fmu_core::snapshot::Reader::new(payload).f64().ok()
}

/// Replace the GUID of a serialized FMU state's frame (magic, layout
/// version, GUID length u64, GUID, ...) by `guid`, leaving the checksum
/// stale; does nothing when the bytes are too short to hold the GUID.
pub fn set_guid(blob: &mut Vec<u8>, guid: &[u8]) {
    let Some(len) = blob.get(12..20) else {
        return;
    };
    let len = u64::from_le_bytes(len.try_into().expect("8 bytes"));
    let Some(end) = usize::try_from(len).ok().and_then(|n| n.checked_add(20)) else {
        return;
    };
    if end > blob.len() {
        return;
    }
    let mut head = blob[..12].to_vec();
    head.extend_from_slice(&(guid.len() as u64).to_le_bytes());
    head.extend_from_slice(guid);
    blob.splice(..end, head);
}

/// A Real value as a fuzzer picks it: raw bits, special values, or a
/// compact decimal (so that ordinary magnitudes are easy to reach).
#[derive(arbitrary::Arbitrary, Debug, Clone, Copy)]
pub enum Real {
    Raw(f64),
    Nan,
    Inf,
    NegInf,
    Zero,
    NegZero,
    /// `m * 10^(e mod 41 - 20)`.
    Dec(i16, u8),
    Max,
    MinPositive,
    Subnormal,
}

impl Real {
    pub fn get(self) -> f64 {
        match self {
            Real::Raw(x) => x,
            Real::Nan => f64::NAN,
            Real::Inf => f64::INFINITY,
            Real::NegInf => f64::NEG_INFINITY,
            Real::Zero => 0.0,
            Real::NegZero => -0.0,
            Real::Dec(m, e) => f64::from(m) * 10f64.powi(i32::from(e % 41) - 20),
            Real::Max => f64::MAX,
            Real::MinPositive => f64::MIN_POSITIVE,
            Real::Subnormal => 5e-324,
        }
    }
}

/// A value for one parameter: its default, a point inside its range
/// (log-spaced for wide ranges), a boundary, just outside it, or anything.
#[derive(arbitrary::Arbitrary, Debug, Clone, Copy)]
pub enum ParamValue {
    Default,
    Inside(u16),
    Min,
    Max,
    BelowMin,
    AboveMax,
    Any(Real),
}

impl ParamValue {
    /// The Real value for a parameter of range `r` and default `d`.
    #[allow(clippy::disallowed_methods)] // the harness's value spacing, not model code
    pub fn real(self, r: &Range, d: f64) -> f64 {
        match self {
            ParamValue::Default => d,
            ParamValue::Inside(u) => {
                let f = f64::from(u) / f64::from(u16::MAX);
                if r.min >= 0.0 && r.max / r.min.max(1e-300) > 1e6 {
                    // log-spaced from max * 1e-12 (or the minimum) to max
                    let lo = if r.min > 0.0 { r.min } else { r.max * 1e-12 };
                    (lo.ln() + f * (r.max.ln() - lo.ln())).exp().min(r.max)
                } else {
                    r.min + f * (r.max - r.min)
                }
            }
            ParamValue::Min => {
                if r.min_open {
                    r.min + f64::EPSILON * r.max.abs().max(1.0) * 1e-6
                } else {
                    r.min
                }
            }
            ParamValue::Max => {
                if r.max_open {
                    r.max - f64::EPSILON * r.max.abs().max(1.0)
                } else {
                    r.max
                }
            }
            ParamValue::BelowMin => r.min - r.min.abs().max(1.0) * 1e-3,
            ParamValue::AboveMax => r.max + r.max.abs().max(1.0) * 1e-3,
            ParamValue::Any(x) => x.get(),
        }
    }

    /// The Integer value (Integer and Enumeration parameters).
    pub fn integer(self, r: &Range, d: i32) -> i32 {
        match self {
            ParamValue::Default => d,
            ParamValue::Any(Real::Raw(x)) => x.to_bits() as i32,
            ParamValue::Any(Real::Dec(m, _)) => i32::from(m),
            v => {
                let x = v.real(r, f64::from(d));
                if x.is_finite() {
                    x.round() as i32
                } else {
                    d
                }
            }
        }
    }

    /// The Boolean value (as `fmi2Boolean`: any integer).
    pub fn boolean(self, d: bool) -> fmi2Boolean {
        match self {
            ParamValue::Default => fmi2Boolean::from(d),
            ParamValue::Inside(u) => fmi2Boolean::from(u & 1 == 1),
            ParamValue::Min => 0,
            ParamValue::Max => 1,
            ParamValue::BelowMin => -1,
            ParamValue::AboveMax => 2,
            ParamValue::Any(Real::Raw(x)) => x.to_bits() as fmi2Boolean,
            ParamValue::Any(_) => 1,
        }
    }
}

/// Value reference of the parameter at index `i` of [`PARAMETERS`].
pub fn param_vr(i: usize) -> u32 {
    PARAMETERS[i].vr
}

/// Value reference of input `k` (from `reel.rate` = 100, in value-reference
/// order).
pub fn input_vr(k: usize) -> u32 {
    100 + k as u32
}

/// Read every output; panics on a non-finite Real after fmi2OK.
pub unsafe fn check_outputs_finite(c: fmi2Component, sink: &Sink, context: &str) -> Status {
    use fmi2::variables::BaseType;
    let vrs = outputs_of(BaseType::Real);
    let mut vals = vec![0.0; vrs.len()];
    let mark = sink.len();
    let s = unsafe { fmi2GetReal(c, vrs.as_ptr(), vrs.len(), vals.as_mut_ptr()) };
    check_message(sink, mark, "fmi2GetReal(outputs)", s, true);
    if s == Status::Ok {
        for (vr, x) in vrs.iter().zip(&vals) {
            if !x.is_finite() {
                let name = variables()
                    .iter()
                    .find(|v| v.vr == *vr)
                    .map_or("?", |v| v.name.as_str());
                panic!("{context}: output {name} (vr {vr}) = {x} after fmi2OK");
            }
        }
    }
    let ivrs = outputs_of(BaseType::Integer);
    let mut ivals = vec![0; ivrs.len()];
    let mark = sink.len();
    let si = unsafe { fmi2GetInteger(c, ivrs.as_ptr(), ivrs.len(), ivals.as_mut_ptr()) };
    check_message(sink, mark, "fmi2GetInteger(outputs)", si, true);
    let bvrs = outputs_of(BaseType::Boolean);
    let mut bvals = vec![0; bvrs.len()];
    let mark = sink.len();
    let sb = unsafe { fmi2GetBoolean(c, bvrs.as_ptr(), bvrs.len(), bvals.as_mut_ptr()) };
    check_message(sink, mark, "fmi2GetBoolean(outputs)", sb, true);
    if sb == Status::Ok {
        assert!(
            bvals.iter().all(|&b| b == 0 || b == 1),
            "{context}: booleans {bvals:?}"
        );
    }
    s
}
